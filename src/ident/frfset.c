/*
 * frfset.c: the vb_frfset container (frfset.h): creation, checks, bands,
 * reciprocity, labels.
 */
#include "vibra/ident/frfset.h"
#include "vibra/base/alloc.h"

#include <stdlib.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#define GRID_RTOL 1e-6

int vb_frfset_create(size_t n_freq, size_t n_out, size_t n_ref, vb_frfset **out, vb_error *err)
{
    *out = NULL;
    if (n_freq == 0 || n_out == 0 || n_ref == 0)
        return vb_error_set(err, VB_EINVAL, "an FRF set needs at least one line, response and reference");
    size_t n_frf = n_out * n_ref;
    if (n_frf / n_ref != n_out || n_frf > ((size_t)-1) / sizeof(double) / n_freq)
        return vb_error_set(err, VB_EINVAL, "FRF set too large: %zu x %zu x %zu", n_out, n_ref,
                            n_freq);
    vb_frfset *s = vb_calloc(1, sizeof *s);
    if (!s) return vb_error_set(err, VB_ENOMEM, "out of memory");
    s->n_freq = n_freq;
    s->n_out = n_out;
    s->n_ref = n_ref;
    s->kind = VB_FRF_KIND_UNKNOWN;
    s->freq_hz = vb_calloc(n_freq, sizeof(double));
    s->re = vb_calloc(n_frf * n_freq, sizeof(double));
    s->im = vb_calloc(n_frf * n_freq, sizeof(double));
    s->out = vb_calloc(n_out, sizeof *s->out);
    s->ref = vb_calloc(n_ref, sizeof *s->ref);
    if (!s->freq_hz || !s->re || !s->im || !s->out || !s->ref) {
        vb_frfset_free(s);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    *out = s;
    return VB_OK;
}

void vb_frfset_free(vb_frfset *set)
{
    if (!set) return;
    free(set->freq_hz);
    free(set->re);
    free(set->im);
    free(set->coherence);
    free(set->out);
    free(set->ref);
    free(set);
}

size_t vb_frfset_index(const vb_frfset *set, size_t o, size_t r)
{
    return (r * set->n_out + o) * set->n_freq;
}

static int same_dof(const vb_dof_label *a, const vb_dof_label *b)
{
    return a->dir == b->dir && strcmp(a->point, b->point) == 0;
}

static int check_grid(const vb_frfset *s, vb_error *err)
{
    const double *f = s->freq_hz;
    for (size_t k = 0; k < s->n_freq; k++)
        if (!isfinite(f[k]) || f[k] < 0)
            return vb_error_set(err, VB_EINVAL, "frequency %zu is %g Hz: must be finite and >= 0",
                                k + 1, f[k]);
    if (s->n_freq < 2) return VB_OK;
    double df = (f[s->n_freq - 1] - f[0]) / (double)(s->n_freq - 1);
    if (!(df > 0))
        return vb_error_set(err, VB_EINVAL, "frequencies must increase (%g Hz to %g Hz)", f[0],
                            f[s->n_freq - 1]);
    for (size_t k = 1; k < s->n_freq; k++) {
        double step = f[k] - f[k - 1];
        if (fabs(step - df) > GRID_RTOL * df + 1e-12 * fabs(f[k]))
            return vb_error_set(err, VB_EINVAL,
                                "frequency grid is not uniform at line %zu (%.9g Hz after %.9g "
                                "Hz; spacing %.9g Hz expected)",
                                k + 1, f[k], f[k - 1], df);
    }
    return VB_OK;
}

static int check_values(const vb_frfset *s, vb_error *err)
{
    for (size_t r = 0; r < s->n_ref; r++)
        for (size_t o = 0; o < s->n_out; o++) {
            size_t i0 = vb_frfset_index(s, o, r);
            for (size_t k = 0; k < s->n_freq; k++) {
                double c = s->coherence ? s->coherence[i0 + k] : 0;
                if (isfinite(s->re[i0 + k]) && isfinite(s->im[i0 + k]) && isfinite(c)) continue;
                char a[VB_DOF_NAME_MAX + 8], b[VB_DOF_NAME_MAX + 8];
                vb_dof_label_format(&s->out[o], a, sizeof a);
                vb_dof_label_format(&s->ref[r], b, sizeof b);
                return vb_error_set(err, VB_EINVAL, "FRF %s/%s is not finite at %g Hz", a, b,
                                    s->freq_hz[k]);
            }
        }
    return VB_OK;
}

static int check_labels(const vb_dof_label *d, size_t n, const char *what, vb_error *err)
{
    for (size_t i = 0; i < n; i++) {
        if (d[i].dir < -6 || d[i].dir > 6)
            return vb_error_set(err, VB_EINVAL, "%s %zu: direction code %d is not in -6..6", what,
                                i + 1, d[i].dir);
        for (size_t j = 0; j < i; j++)
            if (same_dof(&d[i], &d[j])) {
                char a[VB_DOF_NAME_MAX + 8];
                vb_dof_label_format(&d[i], a, sizeof a);
                return vb_error_set(err, VB_EINVAL, "%s DOF %s appears twice in the FRF set", what,
                                    a);
            }
    }
    return VB_OK;
}

int vb_frfset_check(const vb_frfset *set, vb_error *err)
{
    int rc = check_grid(set, err);
    if (!rc) rc = check_labels(set->out, set->n_out, "response", err);
    if (!rc) rc = check_labels(set->ref, set->n_ref, "reference", err);
    if (!rc) rc = check_values(set, err);
    return rc;
}

int vb_frfset_band(const vb_frfset *set, double lo_hz, double hi_hz, size_t min_lines,
                   size_t *k_lo, size_t *k_hi, vb_error *err)
{
    const double *f = set->freq_hz;
    double hi = hi_hz > 0 ? hi_hz : f[set->n_freq - 1];
    size_t a = 0, b = set->n_freq;
    while (a < set->n_freq && f[a] < lo_hz) a++;
    while (b > a && f[b - 1] > hi) b--;
    if (!(lo_hz >= 0) || !(hi >= lo_hz) || b - a < (min_lines ? min_lines : 1))
        return vb_error_set(err, VB_EINVAL,
                            "band %g:%g Hz holds %zu lines of the set (%g..%g Hz); at least %zu "
                            "needed",
                            lo_hz, hi, b - a, f[0], f[set->n_freq - 1], min_lines ? min_lines : 1);
    *k_lo = a;
    *k_hi = b;
    return VB_OK;
}

int vb_frfset_transpose(const vb_frfset *set, vb_frfset **out, vb_error *err)
{
    vb_frfset *t;
    int rc = vb_frfset_create(set->n_freq, set->n_ref, set->n_out, &t, err);
    if (rc) return rc;
    if (set->coherence && !(t->coherence = vb_calloc(set->n_out * set->n_ref * set->n_freq,
                                                     sizeof(double)))) {
        vb_frfset_free(t);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    memcpy(t->freq_hz, set->freq_hz, set->n_freq * sizeof(double));
    memcpy(t->out, set->ref, set->n_ref * sizeof *t->out);
    memcpy(t->ref, set->out, set->n_out * sizeof *t->ref);
    t->kind = set->kind;
    memcpy(t->unit, set->unit, sizeof t->unit);
    for (size_t r = 0; r < set->n_ref; r++)
        for (size_t o = 0; o < set->n_out; o++) {
            size_t from = vb_frfset_index(set, o, r), to = vb_frfset_index(t, r, o);
            memcpy(t->re + to, set->re + from, set->n_freq * sizeof(double));
            memcpy(t->im + to, set->im + from, set->n_freq * sizeof(double));
            if (set->coherence)
                memcpy(t->coherence + to, set->coherence + from, set->n_freq * sizeof(double));
        }
    *out = t;
    return VB_OK;
}

static const char *const AXES[] = {"", "X", "Y", "Z", "RX", "RY", "RZ"};

void vb_dof_label_format(const vb_dof_label *d, char *buf, size_t cap)
{
    int a = d->dir < 0 ? -d->dir : d->dir;
    if (d->dir == 0 || a > 6)
        snprintf(buf, cap, "%s", d->point);
    else
        snprintf(buf, cap, "%s%c%s", d->point, d->dir < 0 ? '-' : '+', AXES[a]);
}

int vb_dof_dir_parse(const char *s, int *dir, vb_error *err)
{
    int sign = 1;
    const char *p = s;
    if (*p == '+' || *p == '-') sign = *p++ == '-' ? -1 : 1;
    if (*p == '\0' && p == s) {
        *dir = 0;
        return VB_OK;
    }
    if (p[0] >= '1' && p[0] <= '6' && p[1] == '\0') {
        *dir = sign * (p[0] - '0');
        return VB_OK;
    }
    for (int a = 1; a <= 6; a++)
        if (strcasecmp(p, AXES[a]) == 0) {
            *dir = sign * a;
            return VB_OK;
        }
    return vb_error_set(err, VB_EINVAL,
                        "direction '%s' is not one of +X, -X, +Y, -Y, +Z, -Z, RX, RY, RZ (or "
                        "1..6 with a sign)",
                        s);
}

void vb_frfset_power_sum(const vb_frfset *set, double *out)
{
    for (size_t k = 0; k < set->n_freq; k++) out[k] = 0;
    size_t n_frf = set->n_out * set->n_ref;
    for (size_t j = 0; j < n_frf; j++) {
        const double *re = set->re + j * set->n_freq, *im = set->im + j * set->n_freq;
        for (size_t k = 0; k < set->n_freq; k++) out[k] += re[k] * re[k] + im[k] * im[k];
    }
}
