/*
 * signal_io.c: the format-independent part of the signal readers: choosing a
 * backend, channel selection, calibration, finiteness checks, and loading a
 * whole record (vibra/signal_io.h).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "io/signal_impl.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"

static const vb_signal_backend *const backends[] = {
    &vb_signal_backend_sndfile, &vb_signal_backend_mat, &vb_signal_backend_uff,
    &vb_signal_backend_csv, /* last: takes every other extension */
};
#define N_BACKENDS (sizeof backends / sizeof backends[0])

vb_signal_read_opts vb_signal_read_opts_default(void)
{
    vb_signal_read_opts o = {NULL, NULL, 0.0, 1.0, NULL};
    return o;
}

int vb_signal_fail_line(vb_error *err, int status, const char *path, long line, const char *key,
                        const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vb_error_vset(err, status, fmt, ap);
    va_end(ap);
    vb_error_locate(err, path, line, 0, key);
    return status;
}

static int ext_matches(const char *path, const char *list)
{
    const char *dot = strrchr(path, '.');
    if (!dot || strchr(dot, '/')) return 0;
    size_t n = strlen(dot);
    for (const char *p = list; (p = strchr(p, '.')) != NULL; p++) {
        const char *next = strchr(p + 1, '.');
        size_t len = next ? (size_t)(next - p) : strlen(p);
        if (len == n && strncasecmp(p, dot, n) == 0) return 1;
    }
    return 0;
}

static const vb_signal_backend *pick_backend(const char *path, const char *format)
{
    for (size_t i = 0; i < N_BACKENDS; i++) {
        if (format && strcmp(format, backends[i]->name) == 0) return backends[i];
        if (!format && ext_matches(path, backends[i]->extensions)) return backends[i];
    }
    return format ? NULL : &vb_signal_backend_csv;
}

int vb_signal_reader_alloc_names(vb_signal_reader *r, size_t n, vb_error *err)
{
    r->names = vb_calloc(n ? n : 1, sizeof(char *));
    if (!r->names) return vb_error_set(err, VB_ENOMEM, "out of memory");
    r->n_channels = n;
    for (size_t c = 0; c < n; c++) {
        char name[32];
        snprintf(name, sizeof name, "ch%zu", c + 1);
        if (!(r->names[c] = vb_util_strdup(name)))
            return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    return VB_OK;
}

int vb_signal_reader_adopt(vb_signal_reader *r, vb_signal *sig, vb_error *err)
{
    r->mem = sig;
    r->mem_pos = 0;
    if (r->fs_hz <= 0) r->fs_hz = sig->fs_hz;
    if (!r->unit[0]) memcpy(r->unit, sig->unit, sizeof r->unit);
    int s = vb_signal_reader_alloc_names(r, sig->n_channels, err);
    for (size_t c = 0; !s && c < sig->n_channels; c++) {
        free(r->names[c]);
        if (!(r->names[c] = vb_util_strdup(sig->names[c])))
            s = vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    return s;
}

int vb_signal_mem_read(vb_signal_reader *r, size_t max_frames, double *frames, size_t *n_read,
                       vb_error *err)
{
    (void)err;
    const vb_signal *m = r->mem;
    size_t n = m->n_samples - r->mem_pos;
    if (n > max_frames) n = max_frames;
    for (size_t i = 0; i < n; i++)
        for (size_t c = 0; c < m->n_channels; c++)
            frames[i * m->n_channels + c] = vb_signal_channel(m, c)[r->mem_pos + i];
    r->mem_pos += n;
    *n_read = n;
    return VB_OK;
}

static int select_channel(vb_signal_reader *r, const char *which, vb_error *err)
{
    vb_signal view = {0};
    view.n_channels = r->n_channels;
    view.names = r->names;
    int s = vb_signal_find_channel(&view, which, &r->sel, err);
    if (s) {
        vb_error_locate(err, r->path, 0, 0, "channel");
        return s;
    }
    r->has_sel = r->n_channels > 1;
    return VB_OK;
}

static int check_opts(const char *path, const vb_signal_read_opts *o, vb_error *err)
{
    if (o->fs_hz < 0 || !isfinite(o->fs_hz))
        return vb_signal_fail_line(err, VB_EINVAL, path, 0, "fs",
                                   "sample rate must be > 0 and finite, not %g", o->fs_hz);
    if (o->calibration == 0 || !isfinite(o->calibration))
        return vb_signal_fail_line(err, VB_EINVAL, path, 0, "calibration",
                                   "calibration factor must be finite and non-zero");
    return VB_OK;
}

/* The unit the delivered channels' names state (vb_column_unit): the chosen
 * one's, or the one every channel states; "" when they state none or differ. */
static void unit_from_names(vb_signal_reader *r)
{
    size_t first = r->has_sel ? r->sel : 0, last = r->has_sel ? r->sel + 1 : r->n_channels;
    char u[VB_SIGNAL_UNIT_MAX], v[VB_SIGNAL_UNIT_MAX];
    if (first >= last || !vb_column_unit(r->names[first], u, sizeof u)) return;
    for (size_t c = first + 1; c < last; c++)
        if (!vb_column_unit(r->names[c], v, sizeof v) || strcmp(u, v) != 0) return;
    memcpy(r->unit, u, sizeof u);
}

/* A sample rate from the file or the caller must be a normal number in
 * [VB_SIGNAL_FS_MIN_HZ, VB_SIGNAL_FS_MAX_HZ]: a subnormal or absurd rate (a UFF
 * dx of 1e300, a MAT fs of 1.3e-321) would give non-finite frequencies. */
static int check_fs(const char *path, double fs, int given, vb_error *err)
{
    if (fs >= VB_SIGNAL_FS_MIN_HZ && fs <= VB_SIGNAL_FS_MAX_HZ) return VB_OK;
    return vb_signal_fail_line(err, given ? VB_EINVAL : VB_EPARSE, path, 0, given ? "fs" : NULL,
                               "%s sample rate %g Hz is outside %g .. %g Hz",
                               given ? "the" : "the file's", fs, VB_SIGNAL_FS_MIN_HZ,
                               VB_SIGNAL_FS_MAX_HZ);
}

static int finish_open(vb_signal_reader *r, const vb_signal_read_opts *o, vb_error *err)
{
    if (o->fs_hz > 0) r->fs_hz = o->fs_hz;
    if (r->fs_hz <= 0)
        return vb_signal_fail_line(err, VB_EINVAL, r->path, 0, NULL,
                                   "the file gives no sample rate: give one (--fs)");
    int s = check_fs(r->path, r->fs_hz, o->fs_hz > 0, err);
    if (s) return s;
    s = o->channel && !r->be->selects_channel ? select_channel(r, o->channel, err) : VB_OK;
    if (o->unit)
        snprintf(r->unit, sizeof r->unit, "%s", o->unit);
    else if (!r->unit[0])
        unit_from_names(r);
    return s;
}

int vb_signal_reader_open(const char *path, const vb_signal_read_opts *opts, vb_signal_reader **out,
                          vb_error *err)
{
    vb_signal_read_opts o = opts ? *opts : vb_signal_read_opts_default();
    *out = NULL;
    int s = check_opts(path, &o, err);
    if (s) return s;
    const vb_signal_backend *be = pick_backend(path, o.format);
    if (!be)
        return vb_signal_fail_line(err, VB_EUNSUPPORTED, path, 0, NULL, "unknown format '%s'",
                                   o.format);
    vb_signal_reader *r = vb_calloc(1, sizeof *r);
    if (!r || !(r->path = vb_util_strdup(path))) {
        free(r);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    r->be = be;
    r->cal = o.calibration;
    s = be->open(r, path, &o, err);
    if (!s) s = finish_open(r, &o, err);
    if (s) {
        vb_signal_reader_close(r);
        return s;
    }
    *out = r;
    return VB_OK;
}

size_t vb_signal_reader_n_channels(const vb_signal_reader *r)
{
    return r->has_sel ? 1 : r->n_channels;
}

double vb_signal_reader_fs_hz(const vb_signal_reader *r)
{
    return r->fs_hz;
}

const char *vb_signal_reader_name(const vb_signal_reader *r, size_t c)
{
    return r->names[r->has_sel ? r->sel : c];
}

const char *vb_signal_reader_unit(const vb_signal_reader *r)
{
    return r->unit;
}

/* Calibrate (and select) the n frames in buf into frames. */
static int deliver(vb_signal_reader *r, const double *buf, size_t n, double *frames, vb_error *err)
{
    size_t nc = r->n_channels, out_nc = vb_signal_reader_n_channels(r);
    for (size_t i = 0; i < n; i++)
        for (size_t c = 0; c < out_nc; c++) {
            double v = buf[i * nc + (r->has_sel ? r->sel : c)] * r->cal;
            if (!isfinite(v))
                return vb_signal_fail_line(err, VB_EPARSE, r->path, 0, vb_signal_reader_name(r, c),
                                           "sample is not finite after calibration");
            frames[i * out_nc + c] = v;
        }
    return VB_OK;
}

/* Values one read asks of a backend, at most (8 MB): a header declaring
 * 1024 channels must not make a request for 65536 frames cost 512 MB
 * (libsndfile fills the whole request). */
#define READ_VALUES_MAX ((size_t)1 << 20)

int vb_signal_reader_read(vb_signal_reader *r, size_t max_frames, double *frames, size_t *n_read,
                          vb_error *err)
{
    *n_read = 0;
    size_t per_call = READ_VALUES_MAX / (r->n_channels ? r->n_channels : 1);
    if (max_frames > per_call) max_frames = per_call ? per_call : 1;
    if (!r->has_sel) {
        int s = r->be->read(r, max_frames, frames, n_read, err);
        return s ? s : deliver(r, frames, *n_read, frames, err);
    }
    if (vb_util_grow((void **)&r->buf, &r->buf_cap, max_frames * r->n_channels, sizeof(double)))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    int s = r->be->read(r, max_frames, r->buf, n_read, err);
    return s ? s : deliver(r, r->buf, *n_read, frames, err);
}

void vb_signal_reader_close(vb_signal_reader *r)
{
    if (!r) return;
    if (r->be && r->be->close) r->be->close(r);
    if (r->names)
        for (size_t c = 0; c < r->n_channels; c++)
            free(r->names[c]);
    free(r->names);
    vb_signal_free(r->mem);
    free(r->buf);
    free(r->times);
    free(r->path);
    free(r);
}

/* fs from the whole time column, and every time within dt/4 of the grid. */
static int refine_fs(vb_signal_reader *r, vb_signal *sig, vb_error *err)
{
    size_t n = r->n_times;
    if (n < 2) return VB_OK;
    double t0 = r->times[0], dt = (r->times[n - 1] - t0) / (double)(n - 1);
    if (!(dt > 0))
        return vb_signal_fail_line(err, VB_EPARSE, r->path, 0, "time",
                                   "time column does not increase");
    for (size_t i = 0; i < n; i++)
        if (fabs(r->times[i] - (t0 + (double)i * dt)) > 0.25 * dt)
            return vb_signal_fail_line(err, VB_EPARSE, r->path, 0, "time",
                                       "sample %zu: time %g s is off the uniform grid "
                                       "(dt %g s): resample first",
                                       i + 1, r->times[i], dt);
    sig->fs_hz = 1.0 / dt;
    return check_fs(r->path, sig->fs_hz, 0, err);
}

/* Read every frame of r into a new signal, in blocks of about 512 KiB of
 * frames as the backend delivers them (a file declaring 1024 channels must
 * not cost 65536 frames of 1024 channels before a byte of it is read). */
static int read_all(vb_signal_reader *r, vb_signal **out, vb_error *err)
{
    size_t nc = vb_signal_reader_n_channels(r), n = 0, cap = 0, got = 0;
    size_t block = 65536 / (r->n_channels ? r->n_channels : 1);
    if (block < 16) block = 16;
    double *all = NULL;
    int s = VB_OK;
    do {
        if (vb_util_grow((void **)&all, &cap, (n + block) * nc, sizeof(double))) {
            s = vb_error_set(err, VB_ENOMEM, "out of memory");
            break;
        }
        s = vb_signal_reader_read(r, block, all + n * nc, &got, err);
        n += got;
    } while (!s && got > 0);
    if (!s && n == 0)
        s = vb_signal_fail_line(err, VB_EPARSE, r->path, 0, NULL, "the file holds no samples");
    if (!s) s = vb_signal_create(n, nc, r->fs_hz, out, err);
    for (size_t c = 0; !s && c < nc; c++) {
        double *x = vb_signal_channel(*out, c);
        for (size_t i = 0; i < n; i++)
            x[i] = all[i * nc + c];
        s = vb_signal_set_name(*out, c, vb_signal_reader_name(r, c), err);
    }
    free(all);
    return s;
}

int vb_signal_read(const char *path, const vb_signal_read_opts *opts, vb_signal **out,
                   vb_error *err)
{
    *out = NULL;
    vb_signal_reader *r = NULL;
    int s = vb_signal_reader_open(path, opts, &r, err);
    if (s) return s;
    r->keep_times = !(opts && opts->fs_hz > 0);
    s = read_all(r, out, err);
    if (!s) {
        memcpy((*out)->unit, r->unit, sizeof r->unit);
        s = refine_fs(r, *out, err);
    }
    if (s) {
        vb_signal_free(*out);
        *out = NULL;
    }
    vb_signal_reader_close(r);
    return s;
}
