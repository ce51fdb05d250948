/*
 * signal_sndfile.c: WAV, FLAC, AIFF and the other formats libsndfile reads.
 *
 * Frames are streamed with sf_readf_double, so files of any length are read
 * in bounded memory. Integer PCM is normalised by libsndfile to full scale 1
 * (its default), and the generic layer multiplies by the calibration factor
 * to reach physical units. Built only when libsndfile is found.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/signal_impl.h"

#ifdef VIBRA_HAVE_SNDFILE
#include <sndfile.h>
#include "vibra/base/alloc.h"

struct snd_state {
    SNDFILE *sf;
    SF_INFO info;
};

static int snd_open(vb_signal_reader *r, const char *path, const vb_signal_read_opts *o,
                    vb_error *err)
{
    (void)o;
    if (!(r->snd = vb_calloc(1, sizeof *r->snd))) return vb_error_set(err, VB_ENOMEM, "out of memory");
    r->snd->sf = sf_open(path, SFM_READ, &r->snd->info);
    if (!r->snd->sf)
        return vb_signal_fail_line(err, VB_EIO, path, 0, NULL, "cannot read as a sound file: %s",
                                   sf_strerror(NULL));
    if (r->snd->info.channels < 1 || r->snd->info.samplerate < 1)
        return vb_signal_fail_line(err, VB_EPARSE, path, 0, NULL, "no channels or no sample rate");
    r->fs_hz = (double)r->snd->info.samplerate;
    if (r->snd->info.frames == 0)
        return vb_signal_fail_line(err, VB_EPARSE, path, 0, NULL, "the file holds no samples");
    return vb_signal_reader_alloc_names(r, (size_t)r->snd->info.channels, err);
}

static int snd_read(vb_signal_reader *r, size_t max_frames, double *frames, size_t *n_read,
                    vb_error *err)
{
    sf_count_t got = sf_readf_double(r->snd->sf, frames, (sf_count_t)max_frames);
    if (got < 0 || (got == 0 && sf_error(r->snd->sf)))
        return vb_signal_fail_line(err, VB_EIO, r->path, 0, NULL, "read failed: %s",
                                   sf_strerror(r->snd->sf));
    *n_read = (size_t)got;
    return VB_OK;
}

static void snd_close(vb_signal_reader *r)
{
    if (!r->snd) return;
    if (r->snd->sf) sf_close(r->snd->sf);
    free(r->snd);
    r->snd = NULL;
}

#else

static int snd_open(vb_signal_reader *r, const char *path, const vb_signal_read_opts *o,
                    vb_error *err)
{
    (void)r;
    (void)o;
    return vb_signal_fail_line(err, VB_EUNSUPPORTED, path, 0, NULL,
                               "built without libsndfile: sound files cannot be read");
}
#define snd_read  vb_signal_mem_read
#define snd_close NULL

#endif

const vb_signal_backend vb_signal_backend_sndfile = {
    "sndfile", ".wav.flac.aif.aiff.au.snd.w64.rf64.caf.ogg", snd_open, snd_read, snd_close, 0,
};
