"""vibra: mechanical-vibration analysis from Python, over the C library libvibra.

The package calls libvibra.so through ctypes. Arrays go in without a copy when
they are C-contiguous float64 NumPy arrays (their data pointer is passed to C);
anything else array-like (lists, float32, integer or strided arrays) is
converted once to a contiguous float64 array. Results are copied once from the
C result struct into new NumPy arrays and the C struct is freed at once, so
every array a function returns belongs to Python alone.

Units follow the C API and are part of the names: ``freq_hz``, ``omega_rad_s``,
``dt_s``, ``acc_m_s2``, ``sd_m``. Every nonzero status of a C call raises
:class:`VibraError` with the file, line, column and key the library reported;
wrong argument types raise TypeError and wrong shapes or values that the
wrapper can see raise ValueError, before any C call.

Example::

    import vibra
    model = vibra.Model.from_yaml("examples/three-storey.yaml")
    modes = model.modes()
    print(modes.freq_hz)

Thread safety is the C library's: functions on distinct data may run in
parallel threads (ctypes releases the GIL during each C call); a Model may be
shared between threads for reading (modes, frf, simulate), its assembled
system is built once under a lock.
"""
import ctypes as C
import functools
import math
import numbers
import os
import threading

import numpy as np

from . import _types as T
from ._lib import lib, libc
from ._lib import path as library_path

__all__ = ["VibraError", "Result", "Model", "Signal", "rspec", "srs", "srs_freqs_octave", "gm",
           "spectrum", "levels", "analyze", "damping", "read_signal", "read_record",
           "library_path"]



# ---- errors ------------------------------------------------------------------
class VibraError(Exception):
    """An error reported by libvibra (a nonzero vb_status).

    Attributes: ``status`` (the negative VB_E* code), ``status_name`` (its
    meaning, vb_strerror), ``message`` (what went wrong, without the location),
    ``file`` (the file at fault or None), ``line``, ``column`` (1-based, 0 when
    unknown), ``key`` (the key or field at fault or None), ``exit_code`` (the
    exit status the CLI gives for it: 1 numerical failure, 2 bad input, 3 I/O).
    """

    _EXIT = {-1: 2, -2: 1, -3: 3, -4: 2, -5: 2, -6: 1, -7: 1, -8: 1, -9: 1, -10: 1, -11: 2,
             -12: 2}

    def __init__(self, status, message, file=None, line=0, column=0, key=None):
        self.status = status
        self.status_name = lib.vb_strerror(status).decode()
        self.message = message or self.status_name
        self.file = file or None
        self.line = line
        self.column = column
        self.key = key or None
        self.exit_code = self._EXIT.get(status, 1)
        super().__init__(self._text())

    def _text(self):
        where = ""
        if self.file:
            where = "'%s'" % self.file
            if self.line:
                where += " line %d" % self.line
            where += ": "
        key = "%s: " % self.key if self.key and self.key not in self.message else ""
        return where + key + self.message

    @classmethod
    def _from(cls, status, err):
        return cls(status, err.message.decode(errors="replace"),
                   err.file.decode(errors="replace"), err.line, err.column,
                   err.key.decode(errors="replace"))


def _check(status, err):
    if status:
        raise VibraError._from(status, err)


def _new_err():
    return T.vb_error()  # zero-filled by ctypes: the state vb_error_clear leaves


# ---- arrays --------------------------------------------------------------------
def _as_f64(x, name, ndim=1, min_len=1):
    """x as a C-contiguous float64 array (no copy if it already is one)."""
    a = x if isinstance(x, np.ndarray) else np.asarray(x)
    if a.dtype.kind not in "fiu":
        raise TypeError("%s: expected real numbers, got an array of dtype %s" % (name, a.dtype))
    if a.ndim != ndim:
        raise ValueError("%s: expected a %d-D array, got shape %s" % (name, ndim, a.shape))
    if a.shape[0] < min_len:
        raise ValueError("%s: needs at least %d values, got %d" % (name, min_len, a.shape[0]))
    return np.ascontiguousarray(a, dtype=np.float64)


def _ptr(a):
    """The data address of a contiguous array, as the C functions take it (no copy)."""
    return a.__array_interface__["data"][0]


def _copy(addr, n, dtype=np.float64):
    """A new NumPy array holding n values at address addr (None for NULL)."""
    if not addr:
        return None
    if n == 0:
        return np.empty(0, dtype)
    ctype = C.c_uint if dtype == np.uint32 else C.c_double
    return np.frombuffer((ctype * n).from_address(addr), dtype=dtype).copy()


def _finite(value, name):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError("%s: expected a real number, got %r" % (name, value))
    v = float(value)
    if not math.isfinite(v):
        raise ValueError("%s: must be finite, got %r" % (name, value))
    return v


def _choice(value, table, name):
    if not isinstance(value, str):
        raise TypeError("%s: expected one of %s, got %r" % (name, ", ".join(table), value))
    if value not in table:
        raise ValueError("%s: unknown value %r (choices: %s)" % (name, value, ", ".join(table)))
    return table[value]


def _parse(fn, text, name):
    """An enum parsed by the library's own vb_*_parse (its message names the choices)."""
    if not isinstance(text, str):
        raise TypeError("%s: expected a string, got %r" % (name, text))
    v, err = C.c_int(), _new_err()
    _check(fn(text.encode(), C.byref(v), C.byref(err)), err)
    return v.value


def _progress_cb(progress):
    """A vb_progress_fn calling progress(done, total), or None; the caller keeps it alive
    for the duration of the C call."""
    if progress is None:
        return None
    if not callable(progress):
        raise TypeError("progress: expected a callable(done, total)")
    return T.vb_progress_fn(lambda user, done, total: progress(done, total))


@functools.lru_cache(maxsize=None)
def _mode_kind(k):
    return lib.vb_mode_kind_name(k).decode()


class Result(dict):
    """A dict whose keys are also attributes: ``r["freq_hz"]`` is ``r.freq_hz``."""

    def __getattr__(self, k):
        try:
            return self[k]
        except KeyError:
            raise AttributeError(k) from None

    def __dir__(self):
        return list(self.keys()) + list(dict.__dir__(self))


# ---- models ----------------------------------------------------------------------
class Model:
    """A lumped-parameter model (vb_model): named DOFs, springs, dampers, damping.

    Make one with :meth:`from_yaml` (a model file, docs/model-format.md),
    :meth:`from_yaml_string` or :meth:`from_dict`. The C model is freed when the
    object is garbage-collected (or at once by :meth:`close`).
    """

    def __init__(self, ptr, source=None):
        if not ptr:
            raise ValueError("Model needs a model pointer; use Model.from_yaml or from_dict")
        self._ptr = ptr
        self._source = source
        self._sys = None
        self._lock = threading.Lock()

    @classmethod
    def from_yaml(cls, path):
        """Read and validate the model file at ``path`` (vb_model_read_yaml).

        Raises VibraError naming the file, line and key of the first error.
        """
        if not isinstance(path, (str, os.PathLike)):
            raise TypeError("path: expected a file name, got %r" % (path,))
        path = os.fspath(path)
        ptr, err = C.POINTER(T.vb_model)(), _new_err()
        _check(lib.vb_model_read_yaml(path.encode(), C.byref(ptr), C.byref(err)), err)
        return cls(ptr, path)

    @classmethod
    def from_yaml_string(cls, text, source="<string>"):
        """Parse a model from YAML text; ``source`` names it in error messages."""
        if not isinstance(text, str):
            raise TypeError("text: expected a str, got %r" % type(text).__name__)
        b = text.encode()
        ptr, err = C.POINTER(T.vb_model)(), _new_err()
        _check(lib.vb_model_parse_yaml(b, len(b), source.encode(), C.byref(ptr), C.byref(err)),
               err)
        return cls(ptr, None)

    @classmethod
    def from_dict(cls, d):
        """Build a model through the C API (vb_model_add_dof, vb_model_add_element).

        ``d`` has the keys of a model file (docs/model-format.md)::

            {"name": "two storeys",
             "masses": [{"dof": "f1", "m": 2.0e5}, {"dof": "f2", "m": 1.0e5}],
             "springs": [{"between": ["ground", "f1"], "k": 1.8e8},
                         {"between": ["f1", "f2"], "k": 1.2e8}],
             "dampers": [{"between": ["ground", "f1"], "c": 1.0e5}],
             "damping": {"modal": 0.05}}   # or {"rayleigh": {"alpha": a, "beta": b}},
                                          # {"rayleigh": {"zeta": z, "freqs_hz": [f1, f2]}},
                                          # {"loss_factor": eta} (with either)

        A mass is ``{"dof", "m"}`` (translation, kg) or ``{"dof", "J"}``
        (rotation, kg·m²); a DOF named only by springs and dampers is massless
        and condensed out. The model is validated (vb_model_validate); errors
        raise VibraError with the entry as ``key`` (e.g. ``springs[2].k``).
        """
        if not isinstance(d, dict):
            raise TypeError("from_dict: expected a dict, got %r" % type(d).__name__)
        known = {"name", "masses", "springs", "dampers", "damping"}
        extra = set(d) - known
        if extra:
            raise ValueError("from_dict: unknown key(s) %s (known: %s)"
                             % (", ".join(sorted(extra)), ", ".join(sorted(known))))
        name = d.get("name")
        ptr = lib.vb_model_create(name.encode() if name else None)
        if not ptr:
            raise MemoryError("vb_model_create")
        model = cls(ptr, None)
        err = _new_err()
        for i, m in enumerate(d.get("masses", [])):
            key = "masses[%d]" % (i + 1)
            if not isinstance(m, dict) or "dof" not in m or ("m" in m) == ("J" in m):
                raise ValueError("%s: expected {dof, m} or {dof, J}, got %r" % (key, m))
            kind = T.VB_DOF_TRANSLATION if "m" in m else T.VB_DOF_ROTATION
            mass = _finite(m.get("m", m.get("J")), key + (".m" if "m" in m else ".J"))
            idx = C.c_long()
            s = lib.vb_model_add_dof(ptr, str(m["dof"]).encode(), kind, mass, 0, C.byref(idx),
                                     C.byref(err))
            model._located(s, err, key)
        for group, kind, vkey in (("springs", T.VB_ELEMENT_SPRING, "k"),
                                  ("dampers", T.VB_ELEMENT_DAMPER, "c")):
            for i, e in enumerate(d.get(group, [])):
                key = "%s[%d]" % (group, i + 1)
                if not isinstance(e, dict) or vkey not in e or "between" not in e:
                    raise ValueError("%s: expected {between: [a, b], %s}, got %r"
                                     % (key, vkey, e))
                ends = e["between"]
                if not isinstance(ends, (list, tuple)) or len(ends) != 2:
                    raise ValueError("%s.between: expected two DOF names, got %r" % (key, ends))
                a, b = (model._node(str(x), key, err) for x in ends)
                label = e.get("name")
                s = lib.vb_model_add_element(ptr, kind, label.encode() if label else None, a, b,
                                             _finite(e[vkey], "%s.%s" % (key, vkey)), 0, 0,
                                             C.byref(err))
                model._located(s, err, key)
        if "damping" in d:
            model._set_damping(d["damping"], err)
        model._located(lib.vb_model_validate(ptr, C.byref(err)), err, None)
        return model

    def _located(self, status, err, key):
        if status:
            if key and not err.key:
                err.key = key.encode()
            _check(status, err)

    def _node(self, name, key, err):
        if name == "ground":
            return T.VB_GROUND
        i = lib.vb_model_find_dof(self._ptr, name.encode())
        if i >= 0:
            return i
        idx = C.c_long()  # named only by elements: a massless node (as the YAML reader does)
        s = lib.vb_model_add_dof(self._ptr, name.encode(), T.VB_DOF_UNSET, 0.0, 0, C.byref(idx),
                                 C.byref(err))
        self._located(s, err, key)
        return idx.value

    def _set_damping(self, dd, err):
        if not isinstance(dd, dict):
            raise TypeError("damping: expected a dict, got %r" % (dd,))
        extra = set(dd) - {"modal", "rayleigh", "loss_factor"}
        if extra:
            raise ValueError("damping: unknown key(s) %s (known: modal, rayleigh, loss_factor)"
                             % ", ".join(sorted(extra)))
        if "modal" in dd and "rayleigh" in dd:
            raise ValueError("damping: give modal or rayleigh, not both")
        dmp = self._ptr.contents.damping
        if "modal" in dd:
            z = np.atleast_1d(_as_f64(np.atleast_1d(dd["modal"]), "damping.modal"))
            if not np.all(np.isfinite(z)) or np.any(z < 0):
                raise ValueError("damping.modal: ratios must be finite and >= 0")
            buf = lib.vb_malloc(z.size * 8)  # owned by the model: vb_model_free frees it
            if not buf:
                raise MemoryError("damping.modal")
            C.memmove(buf, z.ctypes.data, z.size * 8)
            dmp.kind, dmp.n_zeta = T.VB_DAMPING_MODAL, z.size
            dmp.zeta = buf
        elif "rayleigh" in dd:
            r = dd["rayleigh"]
            if not isinstance(r, dict):
                raise TypeError("damping.rayleigh: expected a dict")
            if "zeta" in r:
                f = r.get("freqs_hz")
                if not isinstance(f, (list, tuple)) or len(f) != 2:
                    raise ValueError("damping.rayleigh.freqs_hz: expected [f1, f2]")
                a, b = C.c_double(), C.c_double()
                s = lib.vb_rayleigh_from_zeta(_finite(r["zeta"], "damping.rayleigh.zeta"),
                                              _finite(f[0], "damping.rayleigh.freqs_hz"),
                                              _finite(f[1], "damping.rayleigh.freqs_hz"),
                                              C.byref(a), C.byref(b), C.byref(err))
                self._located(s, err, "damping.rayleigh")
                alpha, beta = a.value, b.value
            else:
                alpha = _finite(r.get("alpha", 0.0), "damping.rayleigh.alpha")
                beta = _finite(r.get("beta", 0.0), "damping.rayleigh.beta")
            if alpha < 0 or beta < 0:
                raise ValueError("damping.rayleigh: alpha and beta must be >= 0")
            dmp.kind, dmp.alpha, dmp.beta = T.VB_DAMPING_RAYLEIGH, alpha, beta
        if "loss_factor" in dd:
            eta = _finite(dd["loss_factor"], "damping.loss_factor")
            if eta < 0:
                raise ValueError("damping.loss_factor: must be >= 0")
            dmp.loss_factor = eta

    def close(self):
        """Free the C model and its assembled system now."""
        if getattr(self, "_sys", None) is not None:
            lib.vb_system_free(C.byref(self._sys))
            self._sys = None
        if getattr(self, "_ptr", None):
            lib.vb_model_free(self._ptr)
            self._ptr = None

    def __del__(self):
        self.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _model(self):
        if not self._ptr:
            raise ValueError("the model was closed")
        return self._ptr

    @property
    def name(self):
        """The model's name ('' if none)."""
        n = self._model().contents.name
        return n.decode() if n else ""

    @property
    def source(self):
        """The file the model was read from, None if built in code."""
        return self._source

    @property
    def dof_names(self):
        """Names of the model's DOFs in model order (massless ones included); a new list
        each time (the names are read once, the model does not change)."""
        if getattr(self, "_names", None) is None:
            m = self._model().contents
            self._names = [m.dofs[i].name.decode() for i in range(m.n_dofs)]
        return list(self._names)

    @property
    def dof_kinds(self):
        """'translation' or 'rotation' per DOF, in model order."""
        m = self._model().contents
        names = {T.VB_DOF_TRANSLATION: "translation", T.VB_DOF_ROTATION: "rotation",
                 T.VB_DOF_UNSET: "unset"}
        return [names[m.dofs[i].kind] for i in range(m.n_dofs)]

    def dof_index(self, name):
        """Index of the DOF called name in model order; ValueError if there is none."""
        if isinstance(name, (int, np.integer)) and not isinstance(name, bool):
            if not 0 <= name < len(self.dof_names):
                raise ValueError("DOF index %d out of range" % name)
            return int(name)
        if not isinstance(name, str):
            raise TypeError("DOF: expected a name or an index, got %r" % (name,))
        i = lib.vb_model_find_dof(self._model(), name.encode())
        if i < 0:
            raise ValueError("no DOF named %r (DOFs: %s)" % (name, ", ".join(self.dof_names)))
        return i

    def _system(self):
        with self._lock:
            if self._sys is None:
                sys, err = T.vb_system(), _new_err()
                s = lib.vb_model_assemble(self._model(), C.byref(sys), C.byref(err))
                if s:
                    lib.vb_system_free(C.byref(sys))
                    _check(s, err)
                self._sys = sys
            return self._sys

    def matrices(self):
        """The assembled M, C, K (dense n×n over the DOFs with mass, massless ones
        condensed out by Guyan reduction), as a Result with ``M``, ``C``, ``K``
        and ``dof_names`` (the retained DOFs)."""
        s = self._system()
        n = s.n
        names = self.dof_names
        out = Result(dof_names=[names[s.dof[i]] for i in range(n)])
        for k in ("M", "C", "K"):
            out[k] = _copy(getattr(s, k), n * n).reshape((n, n), order="F")
        return out

    SPARSE_THRESHOLD = 2000  # DOFs above which modes() takes the sparse path, as the CLI

    def modes(self, n_modes=None, band_hz=None, sparse=None, max_iter=None, progress=None,
              rigid_rtol=None, damped=True):
        """Natural frequencies, mode shapes, damping and participation.

        Dense path (vb_modal_solve, every mode; the lowest ``n_modes`` if given)
        for models up to 2000 DOFs; sparse path (vb_modes_sparse_solve:
        shift-invert Lanczos, ARPACK on CHOLMOD factors; undamped modes only)
        above that, or when ``band_hz`` or ``max_iter`` is given, or with
        ``sparse=True`` (``sparse=False`` forces the dense path), as ``vibra
        modes`` decides. Sparse: the lowest ``n_modes`` (default 10), or every
        mode with a natural frequency in ``band_hz`` = (lo, hi) Hz (complete by
        Sturm counts); ``progress(done, total)`` is called as the Lanczos loop
        runs (done = solves with the factor, total 0 = unknown).

        Returns a Result with, for m modes ascending: ``freq_hz``, ``omega_rad_s``,
        ``period_s``, ``lambda_rad2_s2`` (ω²), ``kind`` (elastic, rigid or
        unstable; an unstable mode has omega_rad_s = growth rate and freq_hz 0),
        ``shape`` (n_dofs × m, every model DOF in dof_names order, mass-normalised,
        largest entry positive), ``participation``, ``effective_mass_kg``,
        ``total_mass_kg``, ``sparse`` (the path taken). Dense only:
        ``shape_retained`` (the DOFs with mass, ``dof_names_retained``) and, for a
        damped model, ``zeta``, ``damped_freq_hz``, ``damped_omega_n_rad_s``,
        ``damped_kind``, ``proportional``. Sparse only: ``residual`` (scaled
        residual per mode), ``sigma_rad2_s2`` (the shift), ``band_hz``,
        ``sturm_count``, ``iterations``, ``op_applications``, ``factor_bytes``,
        ``ncv``.
        """
        if n_modes is not None and band_hz is not None:
            raise ValueError("modes: give n_modes or band_hz, not both")
        if n_modes is not None and (isinstance(n_modes, bool) or
                                    not isinstance(n_modes, (int, np.integer)) or n_modes < 1):
            raise ValueError("modes: n_modes must be a whole number >= 1, got %r" % (n_modes,))
        mdl = self._model().contents
        rigid_gears = any(not mdl.gears[i].mesh_stiffness > 0 for i in range(mdl.n_gears))
        big = mdl.n_dofs > self.SPARSE_THRESHOLD and not rigid_gears
        use_sparse = sparse is True or (sparse is None and (big or band_hz is not None or
                                                            max_iter is not None))
        if use_sparse:
            return self._modes_sparse(n_modes, band_hz, max_iter, progress, rigid_rtol)
        if band_hz is not None or max_iter is not None:
            raise ValueError("modes: band_hz and max_iter belong to the sparse path")
        out = self._modes_dense(rigid_rtol, damped)
        if n_modes is not None and n_modes < len(out.freq_hz):
            for k, v in list(out.items()):
                if isinstance(v, np.ndarray) and k not in ("shape", "shape_retained"):
                    out[k] = v[:n_modes]
                elif isinstance(v, list) and k in ("kind", "damped_kind"):
                    out[k] = v[:n_modes]
            out["shape"] = out.shape[:, :n_modes]
            out["shape_retained"] = out.shape_retained[:, :n_modes]
        return out

    def _modes_sparse(self, n_modes, band_hz, max_iter, progress, rigid_rtol):
        o = lib.vb_modes_sparse_opts_default()
        if n_modes is not None:
            o.n_modes = int(n_modes)
        if band_hz is not None:
            lo, hi = band_hz
            o.use_band = 1
            o.band_hz[0], o.band_hz[1] = _finite(lo, "band_hz"), _finite(hi, "band_hz")
        if max_iter is not None:
            o.max_iter = int(max_iter)
        if rigid_rtol is not None:
            o.rigid_rtol = _finite(rigid_rtol, "rigid_rtol")
        cb = _progress_cb(progress)
        if cb is not None:
            o.progress.fn = cb
        sys, err = self._sparse_system(), _new_err()
        m = T.vb_modes_sparse()
        try:
            _check(lib.vb_modes_sparse_solve(C.byref(sys), C.byref(o), C.byref(m), C.byref(err)),
                   err)
            k, n, nf = m.n_modes, m.n, sys.n_full
            shape = np.zeros((nf, k))
            shape[np.ctypeslib.as_array(sys.dof, shape=(n,)).astype(np.intp)] = \
                _copy(m.shape, n * k).reshape((n, k), order="F")
            out = Result(
                dof_names=self.dof_names, sparse=True,
                kind=[_mode_kind(m.kind[j]) for j in range(k)],
                lambda_rad2_s2=_copy(m.lambda_, k), omega_rad_s=_copy(m.omega_rad_s, k),
                freq_hz=_copy(m.freq_hz, k), period_s=_copy(m.period_s, k), shape=shape,
                participation=_copy(m.participation, k),
                effective_mass_kg=_copy(m.effective_mass, k), residual=_copy(m.residual, k),
                total_mass_kg=m.total_mass, sigma_rad2_s2=m.sigma,
                band_hz=(m.band_hz[0], m.band_hz[1]) if m.band else None,
                sturm_count=m.sturm_count if m.band else None, iterations=m.iterations,
                op_applications=m.op_applications, factor_bytes=m.factor_bytes, ncv=m.ncv,
                damped=False)
            return out
        finally:
            lib.vb_modes_sparse_free(C.byref(m))
            lib.vb_sparse_system_free(C.byref(sys))

    def _modes_dense(self, rigid_rtol, damped):
        sys = self._system()
        opts = lib.vb_modal_opts_default()
        if rigid_rtol is not None:
            opts.rigid_rtol = _finite(rigid_rtol, "rigid_rtol")
        opts.damped = 1 if damped else 0
        m, err = T.vb_modes(), _new_err()
        s = lib.vb_modal_solve(C.byref(sys), C.byref(opts), C.byref(m), C.byref(err))
        try:
            _check(s, err)
            n, nf = m.n, m.n_full
            names = self.dof_names
            out = Result(
                dof_names=names,
                dof_names_retained=[names[sys.dof[i]] for i in range(sys.n)],
                kind=[_mode_kind(m.kind[j]) for j in range(n)],
                lambda_rad2_s2=_copy(m.lambda_, n),
                omega_rad_s=_copy(m.omega_rad_s, n),
                freq_hz=_copy(m.freq_hz, n),
                period_s=_copy(m.period_s, n),
                shape=_copy(m.shape_full, nf * n).reshape((nf, n), order="F"),
                shape_retained=_copy(m.shape, n * n).reshape((n, n), order="F"),
                participation=_copy(m.participation, n),
                effective_mass_kg=_copy(m.effective_mass, n),
                total_mass_kg=m.total_mass,
                damped=bool(m.damped), sparse=False)
            if m.damped:
                out.update(zeta=_copy(m.zeta, n), damped_freq_hz=_copy(m.damped_freq_hz, n),
                           damped_omega_n_rad_s=_copy(m.damped_omega_n_rad_s, n),
                           damped_kind=[lib.vb_damped_kind_name(m.damped_kind[j]).decode()
                                        for j in range(n)],
                           proportional=bool(m.proportional))
            return out
        finally:
            lib.vb_modes_free(C.byref(m))

    def frf(self, freq_hz, excitation=None, response=None, quantity="receptance",
            method="direct", sparse=None, threads=0, progress=None):
        """Frequency response H(f) at the given frequencies (vb_frf_eval).

        ``excitation`` and ``response`` are DOF names (or indices): the DOF where
        the force acts (not needed for the base transmissibilities) and the DOF
        whose response is measured (not needed for force-transmissibility);
        ``quantity`` is receptance (m/N), mobility, accelerance,
        transmissibility, relative-transmissibility or force-transmissibility;
        ``method`` direct (complex solve per frequency) or modal. The dynamic
        stiffness is K(1 + iη) + iωC − ω²M. Returns a complex128 array, one
        value per frequency (Hz, >= 0).

        Large models (more than 2000 DOFs, or ``sparse=True``) take the sparse
        direct path (vb_frf_sparse_eval: one UMFPACK complex LU per frequency,
        ``threads`` OpenMP threads over the frequencies, 0 = the OpenMP default;
        ``progress(done, total)`` counts frequencies); ``method`` must then be
        direct, and modal damping ratios are not supported there.
        """
        f = _as_f64(freq_hz, "freq_hz")
        q = _parse(lib.vb_frf_quantity_parse, quantity, "quantity")
        meth = _parse(lib.vb_frf_method_parse, method, "method")
        base = quantity in ("transmissibility", "relative-transmissibility")
        if excitation is None and not base:
            raise ValueError("frf: give excitation (the DOF where the force acts)")
        if response is None and quantity != "force-transmissibility":
            raise ValueError("frf: give response (the DOF whose response is measured)")
        a = -1 if excitation is None or base else self.dof_index(excitation)
        b = -1 if response is None else self.dof_index(response)
        if sparse is True or (sparse is None and
                              self._model().contents.n_dofs > self.SPARSE_THRESHOLD):
            if method != "direct":
                raise ValueError("frf: the sparse path is direct only (method='direct')")
            return self._frf_sparse(f, a, b, q, threads, progress)
        sys = self._system()
        opts = lib.vb_frf_opts_default()
        opts.quantity, opts.method = q, meth
        re, im, err = np.empty(f.size), np.empty(f.size), _new_err()
        _check(lib.vb_frf_eval(C.byref(sys), a, b, C.byref(opts), f.size, _ptr(f), _ptr(re),
                               _ptr(im), C.byref(err)), err)
        return re + 1j * im

    def _sparse_system(self):
        sys, err = T.vb_sparse_system(), _new_err()
        s = lib.vb_model_assemble_sparse(self._model(), C.byref(sys), C.byref(err))
        if s:
            lib.vb_sparse_system_free(C.byref(sys))
            _check(s, err)
        return sys

    def _frf_sparse(self, f, a, b, q, threads, progress):
        o = lib.vb_frf_sparse_opts_default()
        o.quantity, o.threads = q, int(threads)
        cb = _progress_cb(progress)
        if cb is not None:
            o.progress.fn = cb
        sys = self._sparse_system()
        try:
            re, im, err = np.empty(f.size), np.empty(f.size), _new_err()
            ia, ib = C.c_long(a), C.c_long(b)
            _check(lib.vb_frf_sparse_eval(C.byref(sys), 1, C.byref(ia), 1, C.byref(ib),
                                          C.byref(o), f.size, _ptr(f), _ptr(re), _ptr(im),
                                          C.byref(err)), err)
            return re + 1j * im
        finally:
            lib.vb_sparse_system_free(C.byref(sys))

    def simulate(self, duration_s, dt_s=None, method=None, loads=None, initial=None,
                 sparse=None, dofs=None, progress=None, **options):
        """Time response (vb_transient_solve; vb_transient_sparse_solve for large models).

        ``loads``: None takes the loads and initial conditions of the model file
        (vb_loads_read_yaml; a model from from_dict has none then); otherwise a
        list of dicts as the file's ``loads`` entries take them through
        vb_loads_add: ``{"kind": "harmonic", "dof": "m1", "amplitude": 100.0,
        "freq_hz": 5.0, "phase_rad": 0.0}``, step/impulse (``t0_s``), ramp
        (``t0_s``, ``t1_s``, ``rate``), pulse (``t0_s``, ``duration_s``,
        ``shape``: half-sine, rectangular, triangular), table (``t_s``,
        ``value`` arrays), ground_acceleration (``t_s``, ``value`` in m/s²).
        ``initial``: a list of ``{"dof", "x", "v"}``. ``dt_s`` defaults to
        duration_s/1000 (as the CLI). ``dofs``: the DOFs to return (names or
        indices; default every model DOF).

        Dense path (models up to 2000 DOFs): ``method`` exact (default), newmark,
        hht, rk45 or analytic; other options (beta, gamma, alpha, rtol, atol,
        adaptive, max_steps, steps_per_period) are the fields of
        vb_transient_opts. Sparse path (above 2000 DOFs, or ``sparse=True``):
        newmark (default) or hht on the sparse matrices, one factorisation per
        step size; options beta, gamma, alpha, steps_per_period;
        ``progress(done, total)`` counts steps.

        Returns a Result with ``t_s`` (n_t), ``x``, ``v``, ``a`` (n_t × the DOFs
        returned; relative to the ground under ground acceleration) and
        ``dof_names`` (those DOFs).
        """
        use_sparse = sparse is True or (sparse is None and
                                        self._model().contents.n_dofs > self.SPARSE_THRESHOLD)
        cols = None if dofs is None else [self.dof_index(d) for d in dofs]
        if use_sparse:
            opts = lib.vb_transient_sparse_opts_default()
            allowed = ("beta", "gamma", "alpha", "steps_per_period")
            method = method or "newmark"
        else:
            opts = lib.vb_transient_opts_default()
            allowed = ("beta", "gamma", "alpha", "rtol", "atol", "adaptive", "max_steps",
                       "steps_per_period")
            method = method or "exact"
            if progress is not None:
                raise ValueError("simulate: progress is reported on the sparse path only")
        opts.method = _parse(lib.vb_transient_method_parse, method, "method")
        opts.duration_s = _finite(duration_s, "duration_s")
        opts.dt_s = opts.duration_s / 1000 if dt_s is None else _finite(dt_s, "dt_s")
        for k, v in options.items():
            if k not in allowed:
                raise TypeError("simulate: unknown option %r (%s path: %s)"
                                % (k, "sparse" if use_sparse else "dense", ", ".join(allowed)))
            setattr(opts, k, v if k in ("adaptive", "max_steps") else _finite(v, k))
        ld, err = T.vb_loads(), _new_err()
        lib.vb_loads_init(C.byref(ld))
        keep = []
        try:
            if loads is None and initial is None and self._source:
                _check(lib.vb_loads_read_yaml(self._source.encode(), self._model(), C.byref(ld),
                                              C.byref(err)), err)
            else:
                self._add_loads(ld, loads or [], initial or [], keep, err)
            if use_sparse:
                return self._integrate_sparse(ld, opts, cols, progress, err)
            out = self._integrate(self._system(), ld, opts, err)
            if cols is not None:
                for key in ("x", "v", "a"):
                    out[key] = np.ascontiguousarray(out[key][:, cols])
                out["dof_names"] = [self.dof_names[c] for c in cols]
            return out
        finally:
            lib.vb_loads_free(C.byref(ld))

    @staticmethod
    def _history_sink(cap, n):
        """A buffer of cap samples × n values and the sink that fills it."""
        buf = {"t": np.empty(cap), "x": np.empty((cap, n)), "v": np.empty((cap, n)),
               "a": np.empty((cap, n)), "k": 0}

        def sink(user, t, nn, x, v, a):
            k = buf["k"]
            if k == buf["t"].size:  # adaptive rk45 may give more outputs: grow
                for key in ("t", "x", "v", "a"):
                    buf[key] = np.concatenate([buf[key], np.empty_like(buf[key])])
            buf["t"][k] = t
            for key, p in (("x", x), ("v", v), ("a", a)):
                C.memmove(buf[key][k].ctypes.data, p, nn * 8)
            buf["k"] = k + 1
            return 0

        return buf, T.vb_transient_sink(sink)

    def _integrate(self, sys, ld, opts, err):
        buf, cb = self._history_sink(int(math.ceil(opts.duration_s / opts.dt_s)) + 2, sys.n)
        _check(lib.vb_transient_solve(C.byref(sys), C.byref(ld), C.byref(opts), cb, None,
                                      C.byref(err)), err)
        k, nf = buf["k"], sys.n_full
        out = Result(t_s=buf["t"][:k].copy(), dof_names=self.dof_names)
        for key in ("x", "v", "a"):
            X = np.ascontiguousarray(buf[key][:k])  # k×n row-major = n×k column-major
            Y = np.empty((k, nf))
            lib.vb_system_expand(C.byref(sys), k, _ptr(X), _ptr(Y))
            out[key] = Y
        return out

    def _integrate_sparse(self, ld, opts, cols, progress, err):
        names = self.dof_names
        if cols is None:  # every DOF, in model order
            cols = list(range(len(names)))
        idx = np.array(cols, dtype=np.int64 if C.sizeof(C.c_long) == 8 else np.int32)
        opts.n_out, opts.out_dofs = idx.size, idx.ctypes.data_as(C.POINTER(C.c_long))
        pcb = _progress_cb(progress)
        if pcb is not None:
            opts.progress.fn = pcb
        sys = self._sparse_system()
        try:
            if sys.n_zeta_modal:  # the sparse integrators have no modal damping: refuse
                raise ValueError("simulate: the sparse path does not support modal damping "
                                 "ratios (damping: modal); use Rayleigh damping or sparse=False")
            buf, cb = self._history_sink(int(math.ceil(opts.duration_s / opts.dt_s)) + 2,
                                         idx.size)
            _check(lib.vb_transient_sparse_solve(C.byref(sys), C.byref(ld), C.byref(opts), cb,
                                                 None, C.byref(err)), err)
        finally:
            lib.vb_sparse_system_free(C.byref(sys))
        k = buf["k"]
        out = Result(t_s=buf["t"][:k].copy(), dof_names=[names[c] for c in cols])
        for key in ("x", "v", "a"):
            out[key] = buf[key][:k].copy()
        return out

    def _add_loads(self, ld, loads, initial, keep, err):
        for i, d in enumerate(loads):
            key = "loads[%d]" % (i + 1)
            if not isinstance(d, dict) or "kind" not in d:
                raise ValueError("%s: expected a dict with a kind, got %r" % (key, d))
            L = T.vb_load()
            L.kind = _choice(d["kind"], T.LOAD_KINDS, key + ".kind")
            L.dof = -1 if L.kind == T.LOAD_KINDS["ground_acceleration"] else \
                self.dof_index(d.get("dof"))
            for f in ("amplitude", "freq_hz", "phase_rad", "t0_s", "t1_s", "rate", "duration_s"):
                if f in d:
                    setattr(L, f, _finite(d[f], "%s.%s" % (key, f)))
            if "shape" in d:
                L.shape = _choice(d["shape"], T.PULSE_SHAPES, key + ".shape")
            if "t_s" in d or "value" in d:
                t = _as_f64(d.get("t_s", []), key + ".t_s")
                v = _as_f64(d.get("value", []), key + ".value")
                if t.size != v.size:
                    raise ValueError("%s: t_s and value differ in length" % key)
                keep += [t, v]
                L.n_samples, L.t_s, L.value = t.size, _ptr(t), _ptr(v)
            extra = set(d) - {"kind", "dof", "amplitude", "freq_hz", "phase_rad", "t0_s", "t1_s",
                              "rate", "duration_s", "shape", "t_s", "value"}
            if extra:
                raise ValueError("%s: unknown key(s) %s" % (key, ", ".join(sorted(extra))))
            self._located(lib.vb_loads_add(C.byref(ld), C.byref(L), C.byref(err)), err, key)
        for i, d in enumerate(initial):
            key = "initial[%d]" % (i + 1)
            ic = T.vb_initial(dof=self.dof_index(d.get("dof")),
                              x=_finite(d.get("x", 0.0), key + ".x"),
                              v=_finite(d.get("v", 0.0), key + ".v"))
            self._located(lib.vb_loads_add_initial(C.byref(ld), C.byref(ic), C.byref(err)), err,
                          key)

    def _integrate(self, sys, ld, opts, err):
        n = sys.n
        cap = int(math.ceil(opts.duration_s / opts.dt_s)) + 2
        buf = {"t": np.empty(cap), "x": np.empty((cap, n)), "v": np.empty((cap, n)),
               "a": np.empty((cap, n)), "k": 0}

        def sink(user, t, nn, x, v, a):
            k = buf["k"]
            if k == buf["t"].size:  # adaptive rk45 may give more outputs: grow
                for key in ("t", "x", "v", "a"):
                    buf[key] = np.concatenate([buf[key], np.empty_like(buf[key])])
            buf["t"][k] = t
            for key, p in (("x", x), ("v", v), ("a", a)):
                C.memmove(buf[key][k].ctypes.data, p, nn * 8)
            buf["k"] = k + 1
            return 0

        cb = T.vb_transient_sink(sink)
        _check(lib.vb_transient_solve(C.byref(sys), C.byref(ld), C.byref(opts), cb, None,
                                      C.byref(err)), err)
        k, nf = buf["k"], sys.n_full
        out = Result(t_s=buf["t"][:k].copy(), dof_names=self.dof_names)
        for key in ("x", "v", "a"):
            X = np.ascontiguousarray(buf[key][:k])  # k×n row-major = n×k column-major
            Y = np.empty((k, nf))
            lib.vb_system_expand(C.byref(sys), k, _ptr(X), _ptr(Y))
            out[key] = Y
        return out

    def __repr__(self):
        return "vibra.Model(%r, %d DOFs)" % (self.name, len(self.dof_names))


# ---- signals ---------------------------------------------------------------------
class Signal:
    """A signal read from a file: ``data`` (n_channels × n_samples), ``names``,
    ``fs_hz``, ``unit``; ``x`` is the first (or only) channel."""

    def __init__(self, data, names, fs_hz, unit):
        self.data, self.names, self.fs_hz, self.unit = data, names, fs_hz, unit

    @property
    def x(self):
        """The first channel, 1-D."""
        return self.data[0]

    def channel(self, name):
        """The channel called name (or 1-based number), 1-D."""
        if isinstance(name, int):
            return self.data[name - 1]
        return self.data[self.names.index(name)]

    def __repr__(self):
        return "vibra.Signal(%d channels × %d samples, fs_hz=%g, unit=%r)" % (
            self.data.shape[0], self.data.shape[1], self.fs_hz, self.unit)


def read_signal(path, channel=None, fs_hz=None, calibration=1.0, unit=None, format=None):
    """Read a signal file (vb_signal_read): CSV, WAV and other sound files, MAT, UFF58.

    ``channel``: a column name or 1-based number (None: every channel);
    ``fs_hz``: the sample rate when the file does not give it (or to override);
    ``calibration``: physical units per file unit; ``unit``: the unit after
    calibration; ``format``: csv, sndfile, mat or uff (None: by extension).
    Returns a :class:`Signal`.
    """
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError("path: expected a file name, got %r" % (path,))
    o = lib.vb_signal_read_opts_default()
    enc = lambda s: None if s is None else str(s).encode()  # noqa: E731
    o.format, o.channel, o.unit = enc(format), enc(channel), enc(unit)
    o.fs_hz = 0.0 if fs_hz is None else _finite(fs_hz, "fs_hz")
    o.calibration = _finite(calibration, "calibration")
    ptr, err = C.POINTER(T.vb_signal)(), _new_err()
    _check(lib.vb_signal_read(os.fspath(path).encode(), C.byref(o), C.byref(ptr), C.byref(err)),
           err)
    try:
        s = ptr.contents
        data = _copy(s.data, s.n_samples * s.n_channels).reshape((s.n_channels, s.n_samples))
        names = [s.names[c].decode() for c in range(s.n_channels)]
        return Signal(data, names, s.fs_hz, s.unit.decode())
    finally:
        lib.vb_signal_free(ptr)


def read_record(path, units=None, dt_s=None, column=None, format=None):
    """Read a ground-motion record (vb_record_read): PEER AT2, ESM, USGS SMC, or
    one- or multi-column text/CSV (time first).

    ``units``: g, m/s2 or gal to override the file's header; ``dt_s``: the step of
    a one-column file; ``column``: the value column after the time column, a
    1-based number or a header name; ``format``: AT2, ESM, SMC or text (None:
    detected). Returns a Result with ``accel_m_s2`` (converted to m/s²),
    ``dt_s``, ``title``, ``format`` and ``file_units``.
    """
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError("path: expected a file name, got %r" % (path,))
    o = lib.vb_record_opts_default()
    if units is not None:
        o.units = _choice(units, T.ACCEL_UNITS, "units")
    if format is not None:
        o.format = _choice(format, T.RECORD_FORMATS, "format")
    if dt_s is not None:
        o.dt_s = _finite(dt_s, "dt_s")
    if isinstance(column, str):
        o.column_name = column.encode()
    elif column is not None:
        o.column = int(column)
    r, err = T.vb_record(), _new_err()
    s = lib.vb_record_read(os.fspath(path).encode(), C.byref(o), C.byref(r), C.byref(err))
    try:
        _check(s, err)
        return Result(accel_m_s2=_copy(r.accel_m_s2, r.n), dt_s=r.dt_s, title=r.title.decode(),
                      format={v: k for k, v in T.RECORD_FORMATS.items()}[r.format],
                      file_units={v: k for k, v in T.ACCEL_UNITS.items()}[r.file_units])
    finally:
        lib.vb_record_free(C.byref(r))


# ---- response spectra, shock spectra, ground-motion measures ---------------------
def rspec(acc_m_s2, dt_s, damping=None, periods_s=None, quantities=None, max_dt_ratio=None,
          threads=0):
    """Elastic response spectra of a ground-acceleration record (vb_rspec_solve).

    ``acc_m_s2``: samples (m/s²) at step ``dt_s``; ``damping``: ratios
    (default [0.05]); ``periods_s`` (default 200 log-spaced, 0.01..10 s);
    ``quantities``: names among sd_m, sv_m_s, sa_m_s2, psv_m_s, psa_m_s2,
    t_sd_s, t_sv_s, t_sa_s (default all); ``max_dt_ratio``: resample when
    dt > ratio·T (default 0.1); ``threads``: OpenMP threads (0: default).

    Returns a Result with ``damping``, ``period_s``, one (n_damping × n_periods)
    array per quantity asked for, ``resample`` (interpolation factor per period)
    and ``isa`` (the kernel copy that ran).
    """
    a = _as_f64(acc_m_s2, "acc_m_s2", min_len=2)
    o = lib.vb_rspec_opts_default()
    o.threads = int(threads)
    keep = []
    if damping is not None:
        z = _as_f64(np.atleast_1d(damping), "damping")
        keep.append(z)
        o.n_damping, o.damping = z.size, _ptr(z)
    if periods_s is not None:
        p = _as_f64(np.atleast_1d(periods_s), "periods_s")
        keep.append(p)
        o.n_periods, o.period_s = p.size, _ptr(p)
    if max_dt_ratio is not None:
        o.max_dt_ratio = _finite(max_dt_ratio, "max_dt_ratio")
    if quantities is not None:
        if isinstance(quantities, str):
            quantities = [quantities]
        bits = 0
        for q in quantities:
            bits |= 1 << _choice(q, {k: i for i, k in enumerate(T.RSPEC_QUANTITIES)},
                                 "quantities")
        o.quantities = bits
    r, err = T.vb_rspec(), _new_err()
    s = lib.vb_rspec_solve(a.size, _finite(dt_s, "dt_s"), _ptr(a), C.byref(o), C.byref(r),
                           C.byref(err))
    try:
        _check(s, err)
        nd, npd = r.n_damping, r.n_periods
        out = Result(damping=_copy(r.damping, nd), period_s=_copy(r.period_s, npd),
                     resample=_copy(r.resample, npd, np.uint32),
                     isa=lib.vb_rspec_isa_name(r.isa).decode())
        for i, q in enumerate(T.RSPEC_QUANTITIES):
            if r.quantities & (1 << i):
                out[q] = _copy(getattr(r, q), nd * npd).reshape((nd, npd))
        return out
    finally:
        lib.vb_rspec_free(C.byref(r))


def srs_freqs_octave(f0_hz, f1_hz, per_octave=6):
    """Frequencies f0·2^(k/per_octave) up to f1 (vb_srs_freqs_octave), as an array."""
    p, n, err = C.c_void_p(), C.c_size_t(), _new_err()
    _check(lib.vb_srs_freqs_octave(_finite(f0_hz, "f0_hz"), _finite(f1_hz, "f1_hz"),
                                   _finite(per_octave, "per_octave"), C.byref(p), C.byref(n),
                                   C.byref(err)), err)
    try:
        return _copy(p.value, n.value)
    finally:
        libc.free(p)


def srs(x, fs_hz, freq_hz, zeta=0.05, quantity="absolute-acceleration", pulse_end_s=None):
    """Shock response spectrum of a base acceleration (vb_srs_solve).

    ``x``: samples at ``fs_hz``; ``freq_hz``: natural frequencies (0 < f < fs/2;
    see :func:`srs_freqs_octave`); ``zeta``: damping ratio (Q = 1/2ζ);
    ``quantity``: absolute-acceleration, pseudo-velocity or relative-displacement;
    ``pulse_end_s``: end of the primary interval (default: the last sample).

    Returns a Result with ``freq_hz``, ``primary_pos``, ``primary_neg``,
    ``residual_pos``, ``residual_neg`` (all >= 0), and the combinations
    ``maximax``, ``primary``, ``residual``, ``positive``, ``negative``, and
    ``n_undersampled`` (frequencies above fs/10).
    """
    a = _as_f64(x, "x", min_len=2)
    f = _as_f64(freq_hz, "freq_hz")
    o = lib.vb_srs_opts_default()
    o.zeta = _finite(zeta, "zeta")
    o.quantity = _choice(quantity, T.SRS_QUANTITIES, "quantity")
    if pulse_end_s is not None:
        o.pulse_end_s = _finite(pulse_end_s, "pulse_end_s")
    r, err = T.vb_srs(), _new_err()
    s = lib.vb_srs_solve(a.size, _finite(fs_hz, "fs_hz"), _ptr(a), f.size, _ptr(f), C.byref(o),
                         C.byref(r), C.byref(err))
    try:
        _check(s, err)
        n = r.n
        out = Result(freq_hz=_copy(r.freq_hz, n), zeta=r.zeta, quantity=quantity,
                     n_undersampled=r.n_undersampled)
        for k in ("primary_pos", "primary_neg", "residual_pos", "residual_neg"):
            out[k] = _copy(getattr(r, k), n)
        out["primary"] = np.maximum(out.primary_pos, out.primary_neg)
        out["residual"] = np.maximum(out.residual_pos, out.residual_neg)
        out["positive"] = np.maximum(out.primary_pos, out.residual_pos)
        out["negative"] = np.maximum(out.primary_neg, out.residual_neg)
        out["maximax"] = np.maximum(out.primary, out.residual)
        return out
    finally:
        lib.vb_srs_free(C.byref(r))


def gm(acc_m_s2, dt_s, baseline_order=None, integration=None, tp_zeta=None, tp_min_s=None,
       tp_max_s=None):
    """Ground-motion measures of an acceleration record (vb_gm_solve).

    Returns a Result of floats: ``pga_m_s2``, ``t_pga_s``, ``pgv_m_s``, ``t_pgv_s``,
    ``pgd_m``, ``t_pgd_s``, ``arias_m_s``, ``cav_m_s``, ``d5_95_s``, ``t5_s``,
    ``t95_s``, ``predominant_period_s``, and ``baseline_order``, ``integration``
    as used. Options: ``baseline_order`` 0..3 (default 2) for PGV and PGD;
    ``integration`` samples or linear; ``tp_zeta``, ``tp_min_s``, ``tp_max_s`` for
    the predominant period.
    """
    a = _as_f64(acc_m_s2, "acc_m_s2", min_len=2)
    o = lib.vb_gm_opts_default()
    if baseline_order is not None:
        o.baseline_order = int(baseline_order)
    if integration is not None:
        o.integration = _choice(integration, {"samples": 0, "linear": 1}, "integration")
    for k, v in (("tp_zeta", tp_zeta), ("tp_min_s", tp_min_s), ("tp_max_s", tp_max_s)):
        if v is not None:
            setattr(o, k, _finite(v, k))
    r, err = T.vb_gm(), _new_err()
    _check(lib.vb_gm_solve(a.size, _finite(dt_s, "dt_s"), _ptr(a), C.byref(o), C.byref(r),
                           C.byref(err)), err)
    out = Result((k, getattr(r, k)) for k in T.GM_FIELDS)
    out["baseline_order"] = r.baseline_order
    out["integration"] = ["samples", "linear"][r.integration]
    return out


# ---- signal analysis ---------------------------------------------------------------
def _spectrum_opts(nfft, window, overlap, scaling, average, exp_count, detrend):
    o = lib.vb_spectrum_opts_default()
    if nfft is not None:
        o.nfft = int(nfft)
    if window is not None:
        if not isinstance(window, str):
            raise TypeError("window: expected a name such as 'hann', got %r" % (window,))
        err = _new_err()
        _check(lib.vb_window_parse(window.encode(), C.byref(o.window), C.byref(err)), err)
    if overlap is not None:
        o.overlap = _finite(overlap, "overlap")
    if scaling is not None:
        o.scaling = _choice(scaling, T.SCALINGS, "scaling")
    if average is not None:
        o.average = _choice(average, T.AVERAGES, "average")
    if exp_count is not None:
        o.exp_count = _finite(exp_count, "exp_count")
    if detrend is not None:
        o.detrend = 1 if detrend else 0
    return o


def _spectrum_result(sp):
    n = sp.n_bins
    return Result(freq_hz=_copy(sp.freq_hz, n), value=_copy(sp.value, n),
                  scaling={v: k for k, v in T.SCALINGS.items()}[sp.scaling], df_hz=sp.df_hz,
                  n_averages=sp.n_averages, nfft=sp.nfft, fs_hz=sp.fs_hz,
                  coherent_gain=sp.coherent_gain, enbw_bins=sp.enbw_bins, enbw_hz=sp.enbw_hz)


def spectrum(x, fs_hz, nfft=None, window=None, overlap=None, scaling=None, average=None,
             exp_count=None, detrend=None):
    """Averaged one-sided spectrum (Welch) of x sampled at fs_hz (vb_spectrum_compute).

    Defaults are vb_spectrum_opts_default's: nfft 4096, Hann window, overlap 0.5,
    linear averaging, PSD scaling (unit²/Hz, ENBW-corrected, as
    scipy.signal.welch(scaling='density')), segment mean removed. ``scaling``:
    peak, rms (coherent-gain corrected amplitudes), psd, asd; ``window``: rect,
    hann, hamming, flattop, blackman-harris, kaiser:B.

    Returns a Result with ``freq_hz``, ``value`` (n_bins = nfft/2+1), ``scaling``,
    ``df_hz``, ``n_averages``, ``nfft``, ``coherent_gain``, ``enbw_bins``, ``enbw_hz``.
    """
    a = _as_f64(x, "x")
    o = _spectrum_opts(nfft, window, overlap, scaling, average, exp_count, detrend)
    sp, err = T.vb_spectrum(), _new_err()
    s = lib.vb_spectrum_compute(a.size, _ptr(a), _finite(fs_hz, "fs_hz"), C.byref(o),
                                C.byref(sp), C.byref(err))
    try:
        _check(s, err)
        return _spectrum_result(sp)
    finally:
        lib.vb_spectrum_free(C.byref(sp))


def _pow2_floor(n):
    return 1 << (int(n).bit_length() - 1)


def levels(x, fs_hz, band_hz=(10.0, 1000.0), group=None, foundation="rigid", nfft=8192,
           velocity=False):
    """Overall levels of an acceleration (m/s²) or, with ``velocity=True``, a
    velocity (m/s) signal: statistics (vb_stats), the velocity RMS in ``band_hz``
    from a PSD (vb_levels_band_rms: acceleration integrated once in frequency),
    and with ``group`` (1 or 2) its ISO 10816-3 zone (vb_iso10816_zone).

    The PSD uses a Hann window with ``nfft`` points (default 8192, or the
    largest power of two the record holds when it is shorter, as ``vibra
    levels``); the band's top is cut to the Nyquist frequency.

    Returns a Result with ``n``, ``mean``, ``rms``, ``std``, ``peak``,
    ``peak_to_peak``, ``crest``, ``kurtosis``, ``skewness`` (signal units),
    ``band_hz``, ``velocity_rms_mm_s``, and ``zone``, ``zone_meaning``,
    ``zone_limits_mm_s`` when a group is given.
    """
    a = _as_f64(x, "x", min_len=2)
    fs = _finite(fs_hz, "fs_hz")
    st, res, err = T.vb_stats(), T.vb_stats_result(), _new_err()
    lib.vb_stats_init(C.byref(st))
    lib.vb_stats_push(C.byref(st), a.size, _ptr(a))
    _check(lib.vb_stats_result_get(C.byref(st), C.byref(res), C.byref(err)), err)
    out = Result(n=res.n)
    for k in T.STATS_FIELDS:
        out[k] = getattr(res, k)
    lo, hi = (_finite(v, "band_hz") for v in band_hz)
    hi = min(hi, fs / 2)
    o = _spectrum_opts(min(int(nfft), _pow2_floor(a.size)), "hann", None, "psd", None, None,
                       None)
    sp = T.vb_spectrum()
    s = lib.vb_spectrum_compute(a.size, _ptr(a), fs, C.byref(o), C.byref(sp), C.byref(err))
    try:
        _check(s, err)
        rms = C.c_double()
        _check(lib.vb_levels_band_rms(C.byref(sp), lo, hi, 0 if velocity else 1, C.byref(rms),
                                      C.byref(err)), err)
    finally:
        lib.vb_spectrum_free(C.byref(sp))
    out["band_hz"] = (lo, hi)
    out["velocity_rms_mm_s"] = rms.value * 1000
    if group is not None:
        fnd = _parse(lib.vb_iso_foundation_parse, foundation, "foundation")
        z = T.vb_iso_zone()
        _check(lib.vb_iso10816_zone(out.velocity_rms_mm_s, int(group), fnd, C.byref(z),
                                    C.byref(err)), err)
        out.update(zone=z.zone.decode(), zone_meaning=z.meaning.decode(),
                   zone_limits_mm_s=(z.ab_mm_s, z.bc_mm_s, z.cd_mm_s))
    return out


def _line(ln):
    return {"label": ln.label.decode(), "expected_hz": ln.expected_hz, "found": bool(ln.found),
            "freq_hz": ln.freq_hz if ln.found else None, "amplitude": ln.amplitude,
            "snr": ln.snr, "claimed_by": ln.claimed_by.decode() or None}


def analyze(acc_m_s2, fs_hz, rpm=None, shaft_hz=None, gear_teeth=None, bearing=None,
            bearing_geometry=None, env_band_hz=None, nfft=None, snr_min=None,
            min_order_mm_s=None):
    """Machine diagnosis of an acceleration signal (vb_diagnose): the shaft orders,
    gear mesh and bearing-defect lines and the findings they support.

    ``rpm`` or ``shaft_hz``: running speed (None: estimated); ``gear_teeth``:
    (Z1, Z2); ``bearing``: defect orders {bpfo, bpfi, bsf, ftf}, or
    ``bearing_geometry``: {n_elements, element_diameter, pitch_diameter,
    contact_angle_deg} (vb_bearing_orders_from_geometry); ``env_band_hz``: the
    envelope band-pass (lo, hi) in Hz (None: chosen by spectral kurtosis).

    Returns a Result with ``shaft_hz``, ``shaft_estimated``, ``velocity_rms_mm_s``,
    ``accel_rms_m_s2``, ``lines`` and ``env_lines`` (lists of dicts: label,
    expected_hz, found, freq_hz, amplitude, snr, claimed_by), ``findings`` (list of
    dicts: fault, evidence, freq_hz, amplitude, amplitude_unit, score; strongest
    first), ``velocity`` (the velocity spectrum, mm/s RMS per line: freq_hz,
    value) and ``envelope`` (band and spectrum, None without bearing data).
    """
    a = _as_f64(acc_m_s2, "acc_m_s2", min_len=8)
    o = lib.vb_diagnose_opts_default()
    if rpm is not None and shaft_hz is not None:
        raise ValueError("give rpm or shaft_hz, not both")
    if rpm is not None:
        o.shaft_hz = _finite(rpm, "rpm") / 60
    if shaft_hz is not None:
        o.shaft_hz = _finite(shaft_hz, "shaft_hz")
    if gear_teeth is not None:
        z1, z2 = gear_teeth
        o.gear_teeth[0], o.gear_teeth[1] = int(z1), int(z2)
    err = _new_err()
    if bearing is not None and bearing_geometry is not None:
        raise ValueError("give bearing or bearing_geometry, not both")
    if bearing is not None:
        o.has_bearing = 1
        for k in ("bpfo", "bpfi", "bsf", "ftf"):
            setattr(o.bearing, k, _finite(bearing[k], "bearing." + k))
    if bearing_geometry is not None:
        g = T.vb_bearing_geometry(**bearing_geometry)
        _check(lib.vb_bearing_orders_from_geometry(C.byref(g), C.byref(o.bearing), C.byref(err)),
               err)
        o.has_bearing = 1
    if env_band_hz is not None:
        lo, hi = env_band_hz
        o.envelope.f_lo_hz, o.envelope.f_hi_hz = _finite(lo, "env_band_hz"), _finite(hi,
                                                                                   "env_band_hz")
    if nfft is not None:
        o.nfft = int(nfft)
    if snr_min is not None:
        o.snr_min = _finite(snr_min, "snr_min")
    if min_order_mm_s is not None:
        o.min_order_mm_s = _finite(min_order_mm_s, "min_order_mm_s")
    d = T.vb_diagnosis()
    s = lib.vb_diagnose(a.size, _ptr(a), _finite(fs_hz, "fs_hz"), C.byref(o), C.byref(d),
                        C.byref(err))
    try:
        _check(s, err)
        out = Result(shaft_hz=d.shaft_hz, shaft_estimated=bool(d.shaft_estimated),
                     velocity_rms_mm_s=d.velocity_rms_mm_s, accel_rms_m_s2=d.accel_rms,
                     lines=[_line(d.lines[i]) for i in range(d.n_lines)],
                     env_lines=[_line(d.env_lines[i]) for i in range(d.n_env_lines)],
                     velocity=_spectrum_result(d.velocity), envelope=None)
        out["findings"] = [
            {"fault": f.fault.decode(), "evidence": f.evidence.decode(), "freq_hz": f.freq_hz,
             "amplitude": f.amplitude,
             "amplitude_unit": f.amplitude_unit.decode() if f.amplitude_unit else "",
             "score": f.score} for f in (d.findings[i] for i in range(d.n_findings))]
        if d.envelope.spectrum.n_bins:
            e = d.envelope
            out["envelope"] = Result(f_lo_hz=e.f_lo_hz, f_hi_hz=e.f_hi_hz,
                                     by_kurtosis=bool(e.by_kurtosis), kurtosis=e.kurtosis,
                                     spectrum=_spectrum_result(e.spectrum))
        return out
    finally:
        lib.vb_diagnosis_free(C.byref(d))


def damping(x=None, fs_hz=None, method="logdec", freq_hz=None, mag=None, f_min_hz=0.0,
            f_max_hz=0.0, min_ratio=None, skip=None):
    """Damping identification (include/vibra/signal/damping_id.h).

    ``method="logdec"``: logarithmic decrement of a free decay ``x`` at
    ``fs_hz`` (vb_damping_logdec; options ``min_ratio``, ``skip``) → zeta, delta,
    delta_n_cycle, zeta_n_cycle, delta_spread, freq_hz, damped_freq_hz, n_peaks.
    ``method="fit"``: linear-prediction (Prony) fit of one damped sinusoid
    (vb_damping_fit) → zeta, freq_hz, damped_freq_hz, sigma_1_s, rms_residual.
    ``method="halfpower"``: half-power bandwidth of the largest peak of ``mag``
    (|H| or an amplitude spectrum) at ``freq_hz`` within [f_min_hz, f_max_hz]
    (vb_damping_halfpower) → zeta, zeta_simple, freq_hz, peak_freq_hz,
    peak_value, f1_hz, f2_hz.
    """
    err = _new_err()
    if method == "halfpower":
        f = _as_f64(freq_hz, "freq_hz", min_len=3)
        m = _as_f64(mag, "mag", min_len=3)
        if f.size != m.size:
            raise ValueError("freq_hz and mag differ in length (%d, %d)" % (f.size, m.size))
        r = T.vb_halfpower()
        _check(lib.vb_damping_halfpower(f.size, _ptr(f), _ptr(m), _finite(f_min_hz, "f_min_hz"),
                                        _finite(f_max_hz, "f_max_hz"), C.byref(r),
                                        C.byref(err)), err)
        return Result((k, getattr(r, k)) for k in T.HALFPOWER_FIELDS)
    a = _as_f64(x, "x", min_len=3)
    fs = _finite(fs_hz, "fs_hz")
    if method == "logdec":
        o = lib.vb_logdec_opts_default()
        if min_ratio is not None:
            o.min_ratio = _finite(min_ratio, "min_ratio")
        if skip is not None:
            o.skip = int(skip)
        r = T.vb_logdec()
        _check(lib.vb_damping_logdec(a.size, _ptr(a), fs, C.byref(o), C.byref(r), C.byref(err)),
               err)
        out = Result((k, getattr(r, k)) for k in T.LOGDEC_FIELDS)
        out["n_peaks"] = r.n_peaks
        return out
    if method == "fit":
        r = T.vb_decay_fit()
        _check(lib.vb_damping_fit(a.size, _ptr(a), fs, C.byref(r), C.byref(err)), err)
        return Result((k, getattr(r, k)) for k in T.DECAY_FIELDS)
    raise ValueError("method: unknown value %r (choices: logdec, fit, halfpower)" % (method,))
