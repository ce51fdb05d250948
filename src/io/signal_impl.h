/*
 * signal_impl.h: the reader state and the per-format backend table, shared by
 * src/io/signal_*.c only.
 *
 * A backend fills n_channels, fs_hz, names and unit at open and then either
 * streams frames (read) or loads everything into mem at open (mem_read is
 * then its read function). The generic layer (signal_io.c) picks the channel,
 * applies the calibration and checks samples are finite.
 */
#ifndef VIBRA_SIGNAL_IMPL_H
#define VIBRA_SIGNAL_IMPL_H

#include "vibra/io/signal_io.h"

struct csv_state;
struct snd_state;

typedef struct vb_signal_backend {
    const char *name;
    const char *extensions; /* ".wav.flac": matched case-insensitively */
    int (*open)(vb_signal_reader *r, const char *path, const vb_signal_read_opts *o, vb_error *err);
    int (*read)(vb_signal_reader *r, size_t max_frames, double *frames, size_t *n_read,
                vb_error *err);
    void (*close)(vb_signal_reader *r);
    int selects_channel; /* the backend applies opts.channel itself (mat) */
} vb_signal_backend;

struct vb_signal_reader {
    const vb_signal_backend *be;
    char *path;
    size_t n_channels; /* what the backend delivers per frame */
    double fs_hz;      /* 0 until known */
    char **names;      /* n_channels */
    char unit[VB_SIGNAL_UNIT_MAX];
    /* channel selection and calibration (generic layer) */
    int has_sel;
    size_t sel;
    double cal;
    double *buf;
    size_t buf_cap;
    /* time column kept for vb_signal_read (csv) */
    int keep_times;
    double *times;
    size_t n_times, cap_times;
    /* backend state */
    struct csv_state *csv;
    struct snd_state *snd;
    vb_signal *mem; /* whole record for mat/uff */
    size_t mem_pos;
};

extern const vb_signal_backend vb_signal_backend_csv;
extern const vb_signal_backend vb_signal_backend_sndfile;
extern const vb_signal_backend vb_signal_backend_mat;
extern const vb_signal_backend vb_signal_backend_uff;

/* Allocate r->names for n channels named "ch1".. (VB_ENOMEM). */
int vb_signal_reader_alloc_names(vb_signal_reader *r, size_t n, vb_error *err);
/* read function of the in-memory backends: frames from r->mem. */
int vb_signal_mem_read(vb_signal_reader *r, size_t max_frames, double *frames, size_t *n_read,
                       vb_error *err);
/* Take ownership of sig as the whole record (copies names, fs and unit). */
int vb_signal_reader_adopt(vb_signal_reader *r, vb_signal *sig, vb_error *err);
/* Error located at path and line (line 0: unknown). Returns status. */
int vb_signal_fail_line(vb_error *err, int status, const char *path, long line, const char *key,
                        const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 7)))
#endif
    ;

#endif
