/*
 * vibra/ident/frfset.h: a set of measured frequency response functions, the
 * input of experimental modal analysis (ema.h).
 *
 * A set is rectangular: n_out response DOFs by n_ref reference (excitation)
 * DOFs, every pair measured once, all on one frequency grid. The FRF of
 * response o to reference r at line k is
 *     H[(r * n_out + o) * n_freq + k] = re[...] + i im[...]
 * (reference after reference, each a block of n_out FRFs). A roving-hammer
 * test (one response, many references) is made a roving-response one by
 * reciprocity, H_or = H_ro: vb_frfset_transpose.
 *
 * A DOF is a point name and a direction. Directions use the Universal File
 * coding: +1..+3 = +X, +Y, +Z, +4..+6 = rotation about X, Y, Z, negative for
 * the negative axis, 0 for a scalar (no direction given).
 *
 * The grid is uniform (k * df + f0, df > 0); the readers (vibra/io/frfset_io.h)
 * and vb_frfset_check refuse anything else, since the time-domain and z-domain
 * methods need it. The caller frees a set with vb_frfset_free.
 */
#ifndef VIBRA_FRFSET_H
#define VIBRA_FRFSET_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

#define VB_DOF_NAME_MAX 48

typedef struct vb_dof_label {
    char point[VB_DOF_NAME_MAX]; /* point name ("12", "tip") */
    int dir;                     /* -6..6, Universal File coding; 0: scalar */
} vb_dof_label;

/* What the FRFs are, per unit force: the power p of i omega that turns a
 * receptance into them (H = (i omega)^p H_receptance). */
typedef enum vb_frf_kind {
    VB_FRF_KIND_UNKNOWN = -1, /* fitted as receptance; shapes are then defined
                                 up to a complex scale per mode, which MAC ignores */
    VB_FRF_KIND_RECEPTANCE = 0,   /* displacement / force */
    VB_FRF_KIND_MOBILITY = 1,     /* velocity / force */
    VB_FRF_KIND_ACCELERANCE = 2   /* acceleration / force */
} vb_frf_kind;

typedef struct vb_frfset {
    size_t n_freq, n_out, n_ref;
    double *freq_hz;      /* n_freq, uniform, increasing, >= 0 */
    double *re, *im;      /* n_ref * n_out * n_freq, layout above */
    double *coherence;    /* same layout, or NULL when not measured */
    vb_dof_label *out;    /* n_out response DOFs */
    vb_dof_label *ref;    /* n_ref reference DOFs */
    vb_frf_kind kind;
    char unit[32];        /* ordinate unit as read ("m/N", "(m/s^2)/N", "" unknown) */
} vb_frfset;

/* A zeroed set (coherence NULL, labels empty, kind unknown). All sizes >= 1.
 * VB_EINVAL, VB_ENOMEM. */
int vb_frfset_create(size_t n_freq, size_t n_out, size_t n_ref, vb_frfset **out, vb_error *err);
void vb_frfset_free(vb_frfset *set);

/* Index of FRF (o, r) in the arrays: (r * n_out + o) * n_freq. */
size_t vb_frfset_index(const vb_frfset *set, size_t o, size_t r);

/* VB_EINVAL naming the first problem: a grid that is not uniform (relative
 * spacing error > 1e-6) or not increasing, a negative frequency, a non-finite
 * value (FRF by its labels and the frequency), two FRFs with the same
 * (response, reference) pair. */
int vb_frfset_check(const vb_frfset *set, vb_error *err);

/* The lines [*k_lo, *k_hi) with lo_hz <= f <= hi_hz. hi_hz <= 0 means up to the
 * last line. VB_EINVAL "band A:B Hz holds no line of the set (C..D Hz)" when
 * fewer than min_lines lines fall inside. */
int vb_frfset_band(const vb_frfset *set, double lo_hz, double hi_hz, size_t min_lines,
                   size_t *k_lo, size_t *k_hi, vb_error *err);

/* A new set with responses and references exchanged (reciprocity). */
int vb_frfset_transpose(const vb_frfset *set, vb_frfset **out, vb_error *err);

/* "12+Z", "tip-X", "3" (scalar): the label as the writers print it; buf of at
 * least VB_DOF_NAME_MAX + 4 bytes. */
void vb_dof_label_format(const vb_dof_label *d, char *buf, size_t cap);

/* Parse a direction "+X", "x", "-Z", "RZ", "+RY", "1".."6", "-3", "" (0).
 * VB_EINVAL when it is none of these. */
int vb_dof_dir_parse(const char *s, int *dir, vb_error *err);

/* The mode indicator functions a stabilisation diagram is drawn over: for each
 * line, the sum over FRFs of |H|^2 (sum_out) . out: n_freq. */
void vb_frfset_power_sum(const vb_frfset *set, double *out);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
