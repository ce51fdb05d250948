/*
 * signal.c: the vb_signal container: creation, channel lookup, checks.
 *
 * Only memory and bookkeeping live here; readers are in src/io/signal_*.c and
 * the analyses (spectrum, levels, diagnosis) take plain arrays.
 */
#include "vibra/signal/signal.h"
#include "vibra/base/alloc.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"

int vb_signal_create(size_t n_samples, size_t n_channels, double fs_hz, vb_signal **out,
                     vb_error *err)
{
    *out = NULL;
    if (!(fs_hz > 0) || !isfinite(fs_hz))
        return vb_error_set(err, VB_EINVAL, "sample rate must be > 0 and finite, not %g", fs_hz);
    if (n_channels == 0) return vb_error_set(err, VB_EINVAL, "a signal needs at least one channel");
    vb_signal *s = vb_calloc(1, sizeof *s);
    if (!s) return vb_error_set(err, VB_ENOMEM, "out of memory");
    s->n_samples = n_samples;
    s->n_channels = n_channels;
    s->fs_hz = fs_hz;
    s->data = vb_calloc(n_samples * n_channels + 1, sizeof(double));
    s->names = vb_calloc(n_channels, sizeof(char *));
    if (!s->data || !s->names) goto nomem;
    for (size_t c = 0; c < n_channels; c++) {
        char name[32];
        snprintf(name, sizeof name, "ch%zu", c + 1);
        if (!(s->names[c] = vb_util_strdup(name))) goto nomem;
    }
    *out = s;
    return VB_OK;
nomem:
    vb_signal_free(s);
    return vb_error_set(err, VB_ENOMEM, "out of memory");
}

void vb_signal_free(vb_signal *sig)
{
    if (!sig) return;
    if (sig->names)
        for (size_t c = 0; c < sig->n_channels; c++)
            free(sig->names[c]);
    free(sig->names);
    free(sig->data);
    free(sig);
}

double *vb_signal_channel(const vb_signal *sig, size_t c)
{
    return sig->data + c * sig->n_samples;
}

int vb_signal_set_name(vb_signal *sig, size_t c, const char *name, vb_error *err)
{
    char *d = vb_util_strdup(name ? name : "");
    if (!d) return vb_error_set(err, VB_ENOMEM, "out of memory");
    free(sig->names[c]);
    sig->names[c] = d;
    return VB_OK;
}

int vb_signal_find_channel(const vb_signal *sig, const char *which, size_t *c, vb_error *err)
{
    for (size_t i = 0; i < sig->n_channels; i++)
        if (strcmp(sig->names[i], which) == 0) {
            *c = i;
            return VB_OK;
        }
    char *end = NULL;
    errno = 0;
    long k = strtol(which, &end, 10);
    if (end != which && *end == '\0' && errno == 0 && k >= 1 && (size_t)k <= sig->n_channels) {
        *c = (size_t)k - 1;
        return VB_OK;
    }
    char list[256] = "";
    size_t used = 0;
    for (size_t i = 0; i < sig->n_channels && used + 1 < sizeof list; i++)
        used += (size_t)snprintf(list + used, sizeof list - used, "%s'%s'", i ? ", " : "",
                                 sig->names[i]);
    vb_error_set(err, VB_EINVAL, "no channel '%s' (channels: %s, or 1..%zu)", which, list,
                 sig->n_channels);
    return VB_EINVAL;
}

int vb_signal_extract(const vb_signal *sig, size_t c, vb_signal **out, vb_error *err)
{
    int s = vb_signal_create(sig->n_samples, 1, sig->fs_hz, out, err);
    if (s) return s;
    memcpy((*out)->data, vb_signal_channel(sig, c), sig->n_samples * sizeof(double));
    memcpy((*out)->unit, sig->unit, sizeof sig->unit);
    return vb_signal_set_name(*out, 0, sig->names[c], err);
}

int vb_signal_check(const vb_signal *sig, vb_error *err)
{
    if (sig->n_samples == 0) return vb_error_set(err, VB_EINVAL, "the signal has no samples");
    for (size_t c = 0; c < sig->n_channels; c++) {
        const double *x = vb_signal_channel(sig, c);
        for (size_t i = 0; i < sig->n_samples; i++)
            if (!isfinite(x[i]))
                return vb_error_set(err, VB_EINVAL, "channel '%s' sample %zu is not finite",
                                    sig->names[c], i + 1);
    }
    return VB_OK;
}
