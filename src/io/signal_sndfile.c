/*
 * signal_sndfile.c: WAV, FLAC, AIFF and the other formats libsndfile reads.
 *
 * Frames are streamed with sf_readf_double, so files of any length are read
 * in bounded memory. Integer PCM is normalised by libsndfile to full scale 1
 * (its default), and the generic layer multiplies by the calibration factor
 * to reach physical units. A regular file is opened by libsndfile; standard
 * input ("-") and pipes are read whole first (vb_file_read, up to its limit)
 * and handed to libsndfile from memory, since libsndfile seeks. Built only
 * when libsndfile is found.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/signal_impl.h"

#ifdef VIBRA_HAVE_SNDFILE
#include <sndfile.h>
#include "io/file_impl.h"
#include "vibra/base/alloc.h"

struct snd_state {
    SNDFILE *sf;
    SF_INFO info;
    char *mem; /* the whole input, for a pipe or standard input */
    sf_count_t len, pos;
};

static sf_count_t mem_length(void *user)
{
    return ((struct snd_state *)user)->len;
}

static sf_count_t mem_seek(sf_count_t offset, int whence, void *user)
{
    struct snd_state *s = user;
    sf_count_t at = whence == SEEK_SET   ? offset
                    : whence == SEEK_CUR ? s->pos + offset
                                         : s->len + offset;
    if (at < 0 || at > s->len) return -1;
    return s->pos = at;
}

static sf_count_t mem_read(void *ptr, sf_count_t count, void *user)
{
    struct snd_state *s = user;
    if (count > s->len - s->pos) count = s->len - s->pos;
    if (count > 0) memcpy(ptr, s->mem + s->pos, (size_t)count);
    s->pos += count > 0 ? count : 0;
    return count > 0 ? count : 0;
}

static sf_count_t mem_write(const void *ptr, sf_count_t count, void *user)
{
    (void)ptr, (void)count, (void)user;
    return 0;
}

static sf_count_t mem_tell(void *user)
{
    return ((struct snd_state *)user)->pos;
}

/* libsndfile over the file, or over its bytes in memory for a pipe. */
static int snd_start(vb_signal_reader *r, const char *path, vb_error *err)
{
    struct snd_state *st = r->snd;
    long long size = 0;
    if (vb_file_is_regular(path, &size)) {
        st->sf = sf_open(path, SFM_READ, &st->info);
    } else {
        static SF_VIRTUAL_IO vio = {mem_length, mem_seek, mem_read, mem_write, mem_tell};
        size_t len = 0;
        int s = vb_file_read(path, &st->mem, &len, err);
        if (s) return s;
        st->len = (sf_count_t)len;
        st->sf = sf_open_virtual(&vio, SFM_READ, &st->info, st);
    }
    if (!st->sf)
        return vb_signal_fail_line(err, VB_EIO, path, 0, NULL, "cannot read as a sound file: %s",
                                   sf_strerror(NULL));
    return VB_OK;
}

static int snd_open(vb_signal_reader *r, const char *path, const vb_signal_read_opts *o,
                    vb_error *err)
{
    (void)o;
    if (!(r->snd = vb_calloc(1, sizeof *r->snd)))
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    int s = snd_start(r, path, err);
    if (s) return s;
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
    free(r->snd->mem);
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
