"""Loading libvibra.so and declaring the C functions the package calls.

Search order (the first that loads wins):
  1. the file named by the environment variable VIBRA_LIBRARY;
  2. the build tree next to the package: <source>/build/libvibra.so, for
     ``PYTHONPATH=python`` after ``make build``;
  3. the library directory recorded at install time (_config.py, written by
     ``make install``);
  4. ctypes.util.find_library("vibra"), i.e. the dynamic linker's search path.

Every function gets its argtypes and restype here, so a wrong argument type is
a ctypes.ArgumentError rather than a crash.
"""
import ctypes as C
import ctypes.util
import os

from . import _types as T

_HERE = os.path.dirname(os.path.abspath(__file__))


def _candidates():
    env = os.environ.get("VIBRA_LIBRARY")
    if env:
        yield env
        return  # an explicit choice is never silently replaced
    yield os.path.join(_HERE, "..", "..", "build", "libvibra.so")
    try:
        from . import _config  # written by make install
        yield os.path.join(_config.LIBDIR, "libvibra.so")
    except ImportError:
        pass
    found = ctypes.util.find_library("vibra")
    if found:
        yield found


def _load():
    tried = []
    for path in _candidates():
        if os.path.sep in path and not os.path.exists(path):
            tried.append(path + " (absent)")
            continue
        try:
            return C.CDLL(path), path
        except OSError as e:
            tried.append("%s (%s)" % (path, e))
    raise ImportError("vibra: libvibra.so not found; tried: " + "; ".join(tried) +
                      ". Build it (make build) or set VIBRA_LIBRARY to its path.")


lib, path = _load()

P = C.POINTER
_d, _dp, _sz, _i, _l = C.c_double, T.c_double_p, C.c_size_t, C.c_int, C.c_long
_err = P(T.vb_error)
_cp = C.c_char_p

_PROTOS = {
    # base/error.h
    "vb_error_clear": (None, [_err]),
    "vb_strerror": (_cp, [_i]),
    # model/model.h, io/model_io.h, model/system.h
    "vb_model_create": (P(T.vb_model), [_cp]),
    "vb_model_free": (None, [P(T.vb_model)]),
    "vb_model_find_dof": (_l, [P(T.vb_model), _cp]),
    "vb_model_add_dof": (_i, [P(T.vb_model), _cp, _i, _d, _l, P(_l), _err]),
    "vb_model_add_element": (_i, [P(T.vb_model), _i, _cp, _l, _l, _d, _i, _l, _err]),
    "vb_model_validate": (_i, [P(T.vb_model), _err]),
    "vb_model_read_yaml": (_i, [_cp, P(P(T.vb_model)), _err]),
    "vb_model_parse_yaml": (_i, [_cp, _sz, _cp, P(P(T.vb_model)), _err]),
    "vb_model_assemble": (_i, [P(T.vb_model), P(T.vb_system), _err]),
    "vb_system_free": (None, [P(T.vb_system)]),
    "vb_system_expand": (None, [P(T.vb_system), _sz, _dp, _dp]),
    "vb_rayleigh_from_zeta": (_i, [_d, _d, _d, _dp, _dp, _err]),
    # modal/modal.h
    "vb_modal_opts_default": (T.vb_modal_opts, []),
    "vb_modal_solve": (_i, [P(T.vb_system), P(T.vb_modal_opts), P(T.vb_modes), _err]),
    "vb_modes_free": (None, [P(T.vb_modes)]),
    "vb_mode_kind_name": (_cp, [_i]),
    "vb_damped_kind_name": (_cp, [_i]),
    "vb_model_assemble_sparse": (_i, [P(T.vb_model), P(T.vb_sparse_system), _err]),
    "vb_sparse_system_free": (None, [P(T.vb_sparse_system)]),
    "vb_modes_sparse_opts_default": (T.vb_modes_sparse_opts, []),
    "vb_modes_sparse_solve": (_i, [P(T.vb_sparse_system), P(T.vb_modes_sparse_opts),
                                   P(T.vb_modes_sparse), _err]),
    "vb_modes_sparse_free": (None, [P(T.vb_modes_sparse)]),
    # response/frf.h
    "vb_frf_opts_default": (T.vb_frf_opts, []),
    "vb_frf_eval": (_i, [P(T.vb_system), _l, _l, P(T.vb_frf_opts), _sz, _dp, _dp, _dp, _err]),
    "vb_frf_quantity_parse": (_i, [_cp, P(_i), _err]),
    "vb_frf_method_parse": (_i, [_cp, P(_i), _err]),
    "vb_frf_sparse_opts_default": (T.vb_frf_sparse_opts, []),
    "vb_frf_sparse_eval": (_i, [P(T.vb_sparse_system), _sz, P(_l), _sz, P(_l),
                                P(T.vb_frf_sparse_opts), _sz, _dp, _dp, _dp, _err]),
    # model/load.h, io/load_io.h, response/transient.h
    "vb_loads_init": (None, [P(T.vb_loads)]),
    "vb_loads_free": (None, [P(T.vb_loads)]),
    "vb_loads_add": (_i, [P(T.vb_loads), P(T.vb_load), _err]),
    "vb_loads_add_initial": (_i, [P(T.vb_loads), P(T.vb_initial), _err]),
    "vb_loads_read_yaml": (_i, [_cp, P(T.vb_model), P(T.vb_loads), _err]),
    "vb_transient_opts_default": (T.vb_transient_opts, []),
    "vb_transient_method_parse": (_i, [_cp, P(_i), _err]),
    "vb_transient_solve": (_i, [P(T.vb_system), P(T.vb_loads), P(T.vb_transient_opts),
                                T.vb_transient_sink, C.c_void_p, _err]),
    "vb_transient_sparse_opts_default": (T.vb_transient_sparse_opts, []),
    "vb_transient_sparse_solve": (_i, [P(T.vb_sparse_system), P(T.vb_loads),
                                       P(T.vb_transient_sparse_opts), T.vb_transient_sink,
                                       C.c_void_p, _err]),
    # spectra/rspec.h, srs.h, gm.h
    "vb_rspec_opts_default": (T.vb_rspec_opts, []),
    "vb_rspec_solve": (_i, [_sz, _d, _dp, P(T.vb_rspec_opts), P(T.vb_rspec), _err]),
    "vb_rspec_free": (None, [P(T.vb_rspec)]),
    "vb_rspec_isa_name": (_cp, [_i]),
    "vb_srs_opts_default": (T.vb_srs_opts, []),
    "vb_srs_solve": (_i, [_sz, _d, _dp, _sz, _dp, P(T.vb_srs_opts), P(T.vb_srs), _err]),
    "vb_srs_free": (None, [P(T.vb_srs)]),
    "vb_srs_freqs_octave": (_i, [_d, _d, _d, P(_dp), P(_sz), _err]),
    "vb_record_opts_default": (T.vb_record_opts, []),
    "vb_record_read": (_i, [_cp, P(T.vb_record_opts), P(T.vb_record), _err]),
    "vb_record_free": (None, [P(T.vb_record)]),
    "vb_gm_opts_default": (T.vb_gm_opts, []),
    "vb_gm_solve": (_i, [_sz, _d, _dp, P(T.vb_gm_opts), P(T.vb_gm), _err]),
    "vb_gm_integration_from_name": (_i, [_cp]),
    # signal/*.h, io/signal_io.h
    "vb_signal_read_opts_default": (T.vb_signal_read_opts, []),
    "vb_signal_read": (_i, [_cp, P(T.vb_signal_read_opts), P(P(T.vb_signal)), _err]),
    "vb_signal_free": (None, [P(T.vb_signal)]),
    "vb_spectrum_opts_default": (T.vb_spectrum_opts, []),
    "vb_spectrum_compute": (_i, [_sz, _dp, _d, P(T.vb_spectrum_opts), P(T.vb_spectrum), _err]),
    "vb_spectrum_free": (None, [P(T.vb_spectrum)]),
    "vb_window_parse": (_i, [_cp, P(T.vb_window), _err]),
    "vb_stats_init": (None, [P(T.vb_stats)]),
    "vb_stats_push": (None, [P(T.vb_stats), _sz, _dp]),
    "vb_stats_result_get": (_i, [P(T.vb_stats), P(T.vb_stats_result), _err]),
    "vb_levels_band_rms": (_i, [P(T.vb_spectrum), _d, _d, _i, _dp, _err]),
    "vb_iso10816_zone": (_i, [_d, _i, _i, P(T.vb_iso_zone), _err]),
    "vb_iso_foundation_parse": (_i, [_cp, P(_i), _err]),
    "vb_logdec_opts_default": (T.vb_logdec_opts, []),
    "vb_damping_logdec": (_i, [_sz, _dp, _d, P(T.vb_logdec_opts), P(T.vb_logdec), _err]),
    "vb_damping_halfpower": (_i, [_sz, _dp, _dp, _d, _d, P(T.vb_halfpower), _err]),
    "vb_damping_fit": (_i, [_sz, _dp, _d, P(T.vb_decay_fit), _err]),
    "vb_diagnose_opts_default": (T.vb_diagnose_opts, []),
    "vb_diagnose": (_i, [_sz, _dp, _d, P(T.vb_diagnose_opts), P(T.vb_diagnosis), _err]),
    "vb_diagnosis_free": (None, [P(T.vb_diagnosis)]),
    "vb_bearing_orders_from_geometry": (_i, [P(T.vb_bearing_geometry), P(T.vb_bearing_orders),
                                             _err]),
    "vb_malloc": (C.c_void_p, [_sz]),
}

for _name, (_res, _args) in _PROTOS.items():
    _f = getattr(lib, _name)
    _f.restype = _res
    _f.argtypes = _args

# Memory the library returns as a bare array (vb_srs_freqs_octave) is released with free().
libc = C.CDLL(None)
libc.free.restype = None
libc.free.argtypes = [C.c_void_p]
