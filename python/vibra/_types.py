"""ctypes mirrors of the C structs of libvibra that the Python interface uses.

Each class names the header it mirrors and must match it field for field; the
test python/tests/test_abi.py compiles a small C program that prints sizeof and
offsetof of every field listed here and compares them with ctypes, so a change
to a C struct that is not repeated here fails the tests instead of corrupting
memory. Structs that Python only reads through a pointer the library allocated
(vb_model, vb_dof) mirror a leading prefix of the fields (``_prefix_ = True``):
only their offsets are checked, not their size.

C enums are ``int`` (c_int) on every ABI vibra builds for.
"""
import ctypes as C

c_enum = C.c_int
# double * as a bare address (an int, or None for NULL): a NumPy array passes its data
# address without a ctypes object in between, and results are copied from the address
# in one memmove (vibra/__init__.py, _copy). It is the fastest route ctypes offers.
c_double_p = C.c_void_p


class _Struct(C.Structure):
    """A mirror of a C struct: _cname_ is its C name, _prefix_ says that only
    a leading part of the fields is mirrored."""

    _cname_ = None
    _prefix_ = False


# ---- include/vibra/base/error.h -------------------------------------------
VB_ERROR_MESSAGE_MAX = 512
VB_ERROR_FILE_MAX = 512
VB_ERROR_KEY_MAX = 128


class vb_error(_Struct):
    _cname_ = "vb_error"
    _fields_ = [
        ("status", C.c_int),
        ("message", C.c_char * VB_ERROR_MESSAGE_MAX),
        ("file", C.c_char * VB_ERROR_FILE_MAX),
        ("key", C.c_char * VB_ERROR_KEY_MAX),
        ("line", C.c_long),
        ("column", C.c_long),
        ("offset_bytes", C.c_longlong),
    ]


# ---- include/vibra/model/model.h (read through pointers: prefixes) -----------
class vb_dof(_Struct):
    _cname_ = "vb_dof"
    _fields_ = [
        ("name", C.c_char_p),
        ("kind", c_enum),
        ("mass", C.c_double),
        ("line", C.c_long),
    ]


class vb_element(_Struct):
    _cname_ = "vb_element"
    _fields_ = [
        ("kind", c_enum),
        ("label", C.c_char_p),
        ("a", C.c_long),
        ("b", C.c_long),
        ("value", C.c_double),
        ("torsional", C.c_int),
        ("line", C.c_long),
        ("n_segments", C.c_size_t),
        ("segments", C.c_void_p),
    ]


class vb_damping(_Struct):
    _cname_ = "vb_damping"
    _fields_ = [
        ("kind", c_enum),
        ("alpha", C.c_double),
        ("beta", C.c_double),
        ("n_zeta", C.c_size_t),
        ("zeta", c_double_p),
        ("loss_factor", C.c_double),
        ("line", C.c_long),
    ]


class vb_gear(_Struct):
    _cname_ = "vb_gear"
    _fields_ = [
        ("a", C.c_long),
        ("b", C.c_long),
        ("teeth_a", C.c_long),
        ("teeth_b", C.c_long),
        ("internal", C.c_int),
        ("mesh_stiffness", C.c_double),
        ("radius_a", C.c_double),
        ("radius_b", C.c_double),
        ("line", C.c_long),
    ]


class vb_model(_Struct):
    _cname_ = "vb_model"
    _prefix_ = True
    _fields_ = [
        ("name", C.c_char_p),
        ("source", C.c_char_p),
        ("n_dofs", C.c_size_t),
        ("dofs", C.POINTER(vb_dof)),
        ("n_elements", C.c_size_t),
        ("elements", C.POINTER(vb_element)),
        ("damping", vb_damping),
        ("n_gears", C.c_size_t),
        ("gears", C.POINTER(vb_gear)),
        ("n_blocks", C.c_size_t),
        ("blocks", C.c_void_p),
        ("n_nonlinear", C.c_size_t),
        ("nonlinear", C.c_void_p),
        ("matrices", C.c_void_p),
    ]


VB_DOF_UNSET, VB_DOF_TRANSLATION, VB_DOF_ROTATION = 0, 1, 2
VB_ELEMENT_SPRING, VB_ELEMENT_DAMPER = 0, 1
VB_DAMPING_NONE, VB_DAMPING_RAYLEIGH, VB_DAMPING_MODAL = 0, 1, 2
VB_GROUND = -1


# ---- include/vibra/model/system.h ------------------------------------------
class vb_system(_Struct):
    _cname_ = "vb_system"
    _fields_ = [
        ("n", C.c_size_t),
        ("n_full", C.c_size_t),
        ("dof", C.POINTER(C.c_size_t)),
        ("kind", C.POINTER(c_enum)),
        ("M", c_double_p),
        ("C", c_double_p),
        ("K", c_double_p),
        ("n_massless", C.c_size_t),
        ("massless", C.POINTER(C.c_size_t)),
        ("R", c_double_p),
        ("r", c_double_p),
        ("n_geared", C.c_size_t),
        ("geared", C.POINTER(C.c_size_t)),
        ("gear_root", C.POINTER(C.c_size_t)),
        ("gear_ratio", c_double_p),
        ("has_damping", C.c_int),
        ("damping_model_modal", C.c_int),
        ("loss_factor", C.c_double),
    ]


class vb_sparse_system(_Struct):
    _cname_ = "vb_sparse_system"
    _fields_ = [
        ("n", C.c_size_t),
        ("n_full", C.c_size_t),
        ("dof", C.POINTER(C.c_size_t)),
        ("kind", C.POINTER(c_enum)),
        ("M", C.c_void_p),  # vb_csc *, never read from Python
        ("K", C.c_void_p),
        ("C", C.c_void_p),
        ("r", c_double_p),
        ("n_massless", C.c_size_t),
        ("has_damping", C.c_int),
        ("n_zeta_modal", C.c_size_t),
        ("zeta_modal", c_double_p),
        ("loss_factor", C.c_double),
    ]


# ---- include/vibra/base/progress.h -----------------------------------------
vb_progress_fn = C.CFUNCTYPE(None, C.c_void_p, C.c_double, C.c_double)


class vb_progress(_Struct):
    _cname_ = "vb_progress"
    _fields_ = [("fn", vb_progress_fn), ("user", C.c_void_p)]


# ---- include/vibra/modal/modal.h -------------------------------------------
class vb_modal_opts(_Struct):
    _cname_ = "vb_modal_opts"
    _fields_ = [("rigid_rtol", C.c_double), ("damped", C.c_int)]


class vb_modes(_Struct):
    _cname_ = "vb_modes"
    _fields_ = [
        ("n", C.c_size_t),
        ("n_full", C.c_size_t),
        ("kind", C.POINTER(c_enum)),
        ("lambda_", c_double_p),
        ("omega_rad_s", c_double_p),
        ("freq_hz", c_double_p),
        ("period_s", c_double_p),
        ("shape", c_double_p),
        ("shape_full", c_double_p),
        ("participation", c_double_p),
        ("effective_mass", c_double_p),
        ("total_mass", C.c_double),
        ("damped", C.c_int),
        ("damped_kind", C.POINTER(c_enum)),
        ("zeta", c_double_p),
        ("damped_omega_n_rad_s", c_double_p),
        ("damped_freq_hz", c_double_p),
        ("proportional", C.c_int),
    ]


# ---- include/vibra/modal/modes_sparse.h ------------------------------------
class vb_modes_sparse_opts(_Struct):
    _cname_ = "vb_modes_sparse_opts"
    _fields_ = [
        ("n_modes", C.c_size_t),
        ("use_band", C.c_int),
        ("band_hz", C.c_double * 2),
        ("ncv", C.c_size_t),
        ("max_iter", C.c_size_t),
        ("tol", C.c_double),
        ("shift_rel", C.c_double),
        ("residual_tol", C.c_double),
        ("rigid_rtol", C.c_double),
        ("progress", vb_progress),
    ]


class vb_modes_sparse(_Struct):
    _cname_ = "vb_modes_sparse"
    _fields_ = [
        ("n_modes", C.c_size_t),
        ("n", C.c_size_t),
        ("kind", C.POINTER(c_enum)),
        ("lambda_", c_double_p),
        ("omega_rad_s", c_double_p),
        ("freq_hz", c_double_p),
        ("period_s", c_double_p),
        ("shape", c_double_p),
        ("participation", c_double_p),
        ("effective_mass", c_double_p),
        ("residual", c_double_p),
        ("total_mass", C.c_double),
        ("sigma", C.c_double),
        ("band", C.c_int),
        ("band_hz", C.c_double * 2),
        ("sturm_count", C.c_size_t),
        ("iterations", C.c_size_t),
        ("op_applications", C.c_size_t),
        ("factor_bytes", C.c_size_t),
        ("ncv", C.c_size_t),
    ]


# ---- include/vibra/response/frf.h ------------------------------------------
class vb_frf_opts(_Struct):
    _cname_ = "vb_frf_opts"
    _fields_ = [
        ("quantity", c_enum),
        ("method", c_enum),
        ("from_hz", C.c_double),
        ("to_hz", C.c_double),
        ("points", C.c_size_t),
        ("log_spacing", C.c_int),
        ("refine", C.c_int),
    ]


# ---- include/vibra/response/frf_sparse.h -----------------------------------
class vb_frf_sparse_opts(_Struct):
    _cname_ = "vb_frf_sparse_opts"
    _fields_ = [("quantity", c_enum), ("threads", C.c_int), ("progress", vb_progress)]


# ---- include/vibra/model/load.h --------------------------------------------
class vb_load(_Struct):
    _cname_ = "vb_load"
    _fields_ = [
        ("kind", c_enum),
        ("dof", C.c_long),
        ("amplitude", C.c_double),
        ("freq_hz", C.c_double),
        ("phase_rad", C.c_double),
        ("t0_s", C.c_double),
        ("t1_s", C.c_double),
        ("rate", C.c_double),
        ("duration_s", C.c_double),
        ("shape", c_enum),
        ("n_samples", C.c_size_t),
        ("t_s", c_double_p),
        ("value", c_double_p),
        ("line", C.c_long),
    ]


class vb_initial(_Struct):
    _cname_ = "vb_initial"
    _fields_ = [("dof", C.c_long), ("x", C.c_double), ("v", C.c_double), ("line", C.c_long)]


class vb_loads(_Struct):
    _cname_ = "vb_loads"
    _fields_ = [
        ("n", C.c_size_t),
        ("load", C.POINTER(vb_load)),
        ("n_initial", C.c_size_t),
        ("initial", C.POINTER(vb_initial)),
        ("cap", C.c_size_t),
        ("cap_initial", C.c_size_t),
    ]


LOAD_KINDS = {"harmonic": 0, "step": 1, "ramp": 2, "impulse": 3, "pulse": 4, "table": 5,
              "unbalance": 6, "ground_acceleration": 7}
PULSE_SHAPES = {"half-sine": 0, "rectangular": 1, "triangular": 2}


# ---- include/vibra/response/transient.h ------------------------------------
class vb_transient_opts(_Struct):
    _cname_ = "vb_transient_opts"
    _fields_ = [
        ("method", c_enum),
        ("duration_s", C.c_double),
        ("dt_s", C.c_double),
        ("beta", C.c_double),
        ("gamma", C.c_double),
        ("alpha", C.c_double),
        ("rtol", C.c_double),
        ("atol", C.c_double),
        ("adaptive", C.c_int),
        ("max_steps", C.c_size_t),
        ("steps_per_period", C.c_double),
        ("progress", vb_progress),
    ]


class vb_transient_sparse_opts(_Struct):
    _cname_ = "vb_transient_sparse_opts"  # include/vibra/response/transient_sparse.h
    _fields_ = [
        ("method", c_enum),
        ("duration_s", C.c_double),
        ("dt_s", C.c_double),
        ("beta", C.c_double),
        ("gamma", C.c_double),
        ("alpha", C.c_double),
        ("steps_per_period", C.c_double),
        ("n_out", C.c_size_t),
        ("out_dofs", C.POINTER(C.c_long)),
        ("progress", vb_progress),
    ]


vb_transient_sink = C.CFUNCTYPE(C.c_int, C.c_void_p, C.c_double, C.c_size_t, c_double_p,
                                c_double_p, c_double_p)


# ---- include/vibra/spectra/rspec.h -----------------------------------------
VB_RSPEC_ALL = 0xFF
RSPEC_QUANTITIES = ["sd_m", "sv_m_s", "sa_m_s2", "psv_m_s", "psa_m_s2", "t_sd_s", "t_sv_s",
                    "t_sa_s"]  # bit i of vb_rspec.quantities


class vb_rspec_opts(_Struct):
    _cname_ = "vb_rspec_opts"
    _fields_ = [
        ("n_damping", C.c_size_t),
        ("damping", c_double_p),
        ("n_periods", C.c_size_t),
        ("period_s", c_double_p),
        ("max_dt_ratio", C.c_double),
        ("threads", C.c_int),
        ("quantities", C.c_uint),
        ("isa", c_enum),
    ]


class vb_rspec(_Struct):
    _cname_ = "vb_rspec"
    _fields_ = [
        ("n_damping", C.c_size_t),
        ("n_periods", C.c_size_t),
        ("damping", c_double_p),
        ("period_s", c_double_p),
    ] + [(q, c_double_p) for q in RSPEC_QUANTITIES] + [
        ("resample", C.c_void_p),  # unsigned *, an address as c_double_p
        ("quantities", C.c_uint),
        ("isa", c_enum),
    ]


# ---- include/vibra/spectra/srs.h -------------------------------------------
SRS_QUANTITIES = {"absolute-acceleration": 0, "pseudo-velocity": 1, "relative-displacement": 2}


class vb_srs_opts(_Struct):
    _cname_ = "vb_srs_opts"
    _fields_ = [("zeta", C.c_double), ("quantity", c_enum), ("pulse_end_s", C.c_double)]


class vb_srs(_Struct):
    _cname_ = "vb_srs"
    _fields_ = [
        ("n", C.c_size_t),
        ("freq_hz", c_double_p),
        ("quantity", c_enum),
        ("zeta", C.c_double),
        ("primary_pos", c_double_p),
        ("primary_neg", c_double_p),
        ("residual_pos", c_double_p),
        ("residual_neg", c_double_p),
        ("n_undersampled", C.c_size_t),
    ]


# ---- include/vibra/spectra/record.h, include/vibra/io/record_read.h ------------
VB_RECORD_TITLE_MAX = 256
ACCEL_UNITS = {"auto": 0, "g": 1, "m/s2": 2, "gal": 3}
RECORD_FORMATS = {"auto": 0, "AT2": 1, "ESM": 2, "SMC": 3, "text": 4}


class vb_record(_Struct):
    _cname_ = "vb_record"
    _fields_ = [
        ("n", C.c_size_t),
        ("dt_s", C.c_double),
        ("accel_m_s2", c_double_p),
        ("file_units", c_enum),
        ("format", c_enum),
        ("title", C.c_char * VB_RECORD_TITLE_MAX),
    ]


class vb_record_opts(_Struct):
    _cname_ = "vb_record_opts"
    _fields_ = [
        ("format", c_enum),
        ("units", c_enum),
        ("dt_s", C.c_double),
        ("column", C.c_size_t),
        ("column_name", C.c_char_p),
    ]


# ---- include/vibra/spectra/gm.h --------------------------------------------
class vb_gm_opts(_Struct):
    _cname_ = "vb_gm_opts"
    _fields_ = [
        ("baseline_order", C.c_int),
        ("integration", c_enum),
        ("tp_zeta", C.c_double),
        ("tp_min_s", C.c_double),
        ("tp_max_s", C.c_double),
    ]


GM_FIELDS = ["pga_m_s2", "t_pga_s", "pgv_m_s", "t_pgv_s", "pgd_m", "t_pgd_s", "arias_m_s",
             "cav_m_s", "d5_95_s", "t5_s", "t95_s", "predominant_period_s"]


class vb_gm(_Struct):
    _cname_ = "vb_gm"
    _fields_ = [(f, C.c_double) for f in GM_FIELDS] + [
        ("baseline_order", C.c_int),
        ("integration", c_enum),
    ]


# ---- include/vibra/signal/signal.h, include/vibra/io/signal_io.h ---------------
VB_SIGNAL_UNIT_MAX = 32


class vb_signal(_Struct):
    _cname_ = "vb_signal"
    _fields_ = [
        ("n_samples", C.c_size_t),
        ("n_channels", C.c_size_t),
        ("fs_hz", C.c_double),
        ("data", c_double_p),
        ("names", C.POINTER(C.c_char_p)),
        ("unit", C.c_char * VB_SIGNAL_UNIT_MAX),
    ]


class vb_signal_read_opts(_Struct):
    _cname_ = "vb_signal_read_opts"
    _fields_ = [
        ("format", C.c_char_p),
        ("channel", C.c_char_p),
        ("fs_hz", C.c_double),
        ("calibration", C.c_double),
        ("unit", C.c_char_p),
    ]


# ---- include/vibra/signal/window.h, include/vibra/signal/spectrum.h --------------
class vb_window(_Struct):
    _cname_ = "vb_window"
    _fields_ = [("kind", c_enum), ("beta", C.c_double)]


SCALINGS = {"peak": 0, "rms": 1, "psd": 2, "asd": 3}
AVERAGES = {"linear": 0, "peak-hold": 1, "exponential": 2}


class vb_spectrum_opts(_Struct):
    _cname_ = "vb_spectrum_opts"
    _fields_ = [
        ("window", vb_window),
        ("nfft", C.c_size_t),
        ("overlap", C.c_double),
        ("average", c_enum),
        ("exp_count", C.c_double),
        ("scaling", c_enum),
        ("detrend", C.c_int),
        ("measure", C.c_int),
    ]


class vb_spectrum(_Struct):
    _cname_ = "vb_spectrum"
    _fields_ = [
        ("n_bins", C.c_size_t),
        ("df_hz", C.c_double),
        ("freq_hz", c_double_p),
        ("value", c_double_p),
        ("scaling", c_enum),
        ("n_averages", C.c_size_t),
        ("nfft", C.c_size_t),
        ("fs_hz", C.c_double),
        ("coherent_gain", C.c_double),
        ("enbw_bins", C.c_double),
        ("enbw_hz", C.c_double),
        ("integrated", C.c_int),
        ("f_low_cut_hz", C.c_double),
    ]


# ---- include/vibra/signal/levels.h -----------------------------------------
class vb_stats(_Struct):
    _cname_ = "vb_stats"
    _fields_ = [
        ("n", C.c_size_t),
        ("mean", C.c_double),
        ("m2", C.c_double),
        ("m3", C.c_double),
        ("m4", C.c_double),
        ("sum_sq", C.c_double),
        ("min", C.c_double),
        ("max", C.c_double),
    ]


STATS_FIELDS = ["mean", "rms", "std", "peak", "peak_to_peak", "crest", "kurtosis", "skewness"]


class vb_stats_result(_Struct):
    _cname_ = "vb_stats_result"
    _fields_ = [("n", C.c_size_t)] + [(f, C.c_double) for f in STATS_FIELDS]


class vb_iso_zone(_Struct):
    _cname_ = "vb_iso_zone"
    _fields_ = [
        ("zone", C.c_char),
        ("ab_mm_s", C.c_double),
        ("bc_mm_s", C.c_double),
        ("cd_mm_s", C.c_double),
        ("meaning", C.c_char_p),
    ]


# ---- include/vibra/signal/damping_id.h -------------------------------------
class vb_logdec_opts(_Struct):
    _cname_ = "vb_logdec_opts"
    _fields_ = [("min_ratio", C.c_double), ("skip", C.c_size_t)]


LOGDEC_FIELDS = ["zeta", "delta", "delta_n_cycle", "zeta_n_cycle", "delta_spread", "freq_hz",
                 "damped_freq_hz"]


class vb_logdec(_Struct):
    _cname_ = "vb_logdec"
    _fields_ = [(f, C.c_double) for f in LOGDEC_FIELDS] + [("n_peaks", C.c_size_t)]


HALFPOWER_FIELDS = ["zeta", "zeta_simple", "freq_hz", "peak_freq_hz", "peak_value", "f1_hz",
                    "f2_hz"]


class vb_halfpower(_Struct):
    _cname_ = "vb_halfpower"
    _fields_ = [(f, C.c_double) for f in HALFPOWER_FIELDS]


DECAY_FIELDS = ["zeta", "freq_hz", "damped_freq_hz", "sigma_1_s", "rms_residual"]


class vb_decay_fit(_Struct):
    _cname_ = "vb_decay_fit"
    _fields_ = [(f, C.c_double) for f in DECAY_FIELDS]


# ---- include/vibra/signal/envelope.h, include/vibra/signal/diagnose.h ------------
VB_LABEL_MAX = 32


class vb_envelope_opts(_Struct):
    _cname_ = "vb_envelope_opts"
    _fields_ = [
        ("f_lo_hz", C.c_double),
        ("f_hi_hz", C.c_double),
        ("min_bandwidth_hz", C.c_double),
        ("min_freq_hz", C.c_double),
        ("nfft", C.c_size_t),
    ]


class vb_envelope(_Struct):
    _cname_ = "vb_envelope"
    _fields_ = [
        ("f_lo_hz", C.c_double),
        ("f_hi_hz", C.c_double),
        ("by_kurtosis", C.c_int),
        ("kurtosis", C.c_double),
        ("spectrum", vb_spectrum),
    ]


class vb_bearing_orders(_Struct):
    _cname_ = "vb_bearing_orders"
    _fields_ = [("bpfo", C.c_double), ("bpfi", C.c_double), ("bsf", C.c_double),
                ("ftf", C.c_double)]


class vb_bearing_geometry(_Struct):
    _cname_ = "vb_bearing_geometry"
    _fields_ = [
        ("n_elements", C.c_int),
        ("element_diameter", C.c_double),
        ("pitch_diameter", C.c_double),
        ("contact_angle_deg", C.c_double),
    ]


class vb_diagnose_opts(_Struct):
    _cname_ = "vb_diagnose_opts"
    _fields_ = [
        ("shaft_hz", C.c_double),
        ("gear_teeth", C.c_int * 2),
        ("has_bearing", C.c_int),
        ("bearing", vb_bearing_orders),
        ("envelope", vb_envelope_opts),
        ("nfft", C.c_size_t),
        ("snr_min", C.c_double),
        ("min_order_mm_s", C.c_double),
    ]


class vb_line(_Struct):
    _cname_ = "vb_line"
    _fields_ = [
        ("label", C.c_char * VB_LABEL_MAX),
        ("expected_hz", C.c_double),
        ("found", C.c_int),
        ("freq_hz", C.c_double),
        ("amplitude", C.c_double),
        ("snr", C.c_double),
        ("claimed_by", C.c_char * VB_LABEL_MAX),
    ]


class vb_finding(_Struct):
    _cname_ = "vb_finding"
    _fields_ = [
        ("fault", C.c_char * VB_LABEL_MAX),
        ("evidence", C.c_char * 200),
        ("freq_hz", C.c_double),
        ("amplitude", C.c_double),
        ("amplitude_unit", C.c_char_p),
        ("score", C.c_double),
    ]


class vb_diagnosis(_Struct):
    _cname_ = "vb_diagnosis"
    _fields_ = [
        ("shaft_hz", C.c_double),
        ("shaft_estimated", C.c_int),
        ("velocity_rms_mm_s", C.c_double),
        ("accel_rms", C.c_double),
        ("velocity", vb_spectrum),
        ("envelope", vb_envelope),
        ("lines", C.POINTER(vb_line)),
        ("n_lines", C.c_size_t),
        ("env_lines", C.POINTER(vb_line)),
        ("n_env_lines", C.c_size_t),
        ("findings", C.POINTER(vb_finding)),
        ("n_findings", C.c_size_t),
    ]


def all_structs():
    """Every mirrored struct class, for the ABI test."""
    return [v for v in globals().values()
            if isinstance(v, type) and issubclass(v, _Struct) and v._cname_]
