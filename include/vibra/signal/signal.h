/*
 * vibra/signal/signal.h: a sampled, uniformly spaced, possibly multi-channel record.
 *
 * A vb_signal holds n_channels channels of n_samples samples each, as doubles
 * in physical units (after any calibration), sampled at fs_hz. Samples are
 * stored channel after channel (column-major, like a n_samples x n_channels
 * matrix): channel c is data[c * n_samples .. c * n_samples + n_samples - 1].
 * Each channel has a name; the record has one physical unit string (e.g.
 * "m/s^2", "g", "Pa", or "" when unknown).
 *
 * The caller owns a vb_signal made by vb_signal_create (or a reader) and frees
 * it with vb_signal_free.
 */
#ifndef VIBRA_SIGNAL_H
#define VIBRA_SIGNAL_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

#define VB_SIGNAL_UNIT_MAX 32

typedef struct vb_signal {
    size_t n_samples;  /* samples per channel */
    size_t n_channels; /* >= 1 */
    double fs_hz;      /* sample rate, > 0 */
    double *data;      /* n_samples * n_channels, channel after channel */
    char **names;      /* n_channels malloc'ed names */
    char unit[VB_SIGNAL_UNIT_MAX];
} vb_signal;

/* A zero-filled signal with channels named "ch1", "ch2", ...; fs_hz > 0 and
 * finite, n_channels >= 1 (n_samples may be 0). VB_EINVAL or VB_ENOMEM. */
int vb_signal_create(size_t n_samples, size_t n_channels, double fs_hz, vb_signal **out,
                     vb_error *err);
void vb_signal_free(vb_signal *sig);

/* Pointer to channel c (0-based) of sig. */
double *vb_signal_channel(const vb_signal *sig, size_t c);

/* Rename channel c (copied). VB_ENOMEM. */
int vb_signal_set_name(vb_signal *sig, size_t c, const char *name, vb_error *err);

/* Find the channel a user names: an exact channel name, or a 1-based number.
 * VB_EINVAL (message lists what exists) when neither matches. */
int vb_signal_find_channel(const vb_signal *sig, const char *which, size_t *c, vb_error *err);

/* A new one-channel signal holding a copy of channel c. */
int vb_signal_extract(const vb_signal *sig, size_t c, vb_signal **out, vb_error *err);

/* VB_EINVAL naming the first non-finite sample (channel, 1-based index), or
 * when there are no samples. */
int vb_signal_check(const vb_signal *sig, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
