/*
 * vibra/io/signal_io.h: reading measured signals from files.
 *
 * Formats (chosen by opts.format, else by the file name's extension):
 *   "csv"  text with one or more numeric columns (.csv .txt .dat .tsv, and any
 *          unknown extension): separated by commas, semicolons, tabs or blanks;
 *          lines starting with '#' are comments. An optional header row names
 *          the columns; a first column named t, time or time_s (any case, any
 *          "[unit]" suffix) is the time column and gives fs (seconds). Without a
 *          time column, opts.fs_hz is required. Errors name the line. The
 *          unit is opts.unit, else the one the chosen column's name states
 *          (vb_column_unit: acc_g, vel_mm_s, ...), else, when every channel
 *          is read, the one all their names state; else none ("").
 *   "sndfile" WAV/FLAC/AIFF/... via libsndfile (.wav .flac .aif .aiff .au .w64
 *          .rf64 .caf .ogg): samples as libsndfile normalises them (full scale
 *          = 1 for integer PCM), times opts.calibration. fs from the file.
 *   "mat"  MATLAB .mat (v4, v5, v7.3 when libmatio has HDF5) via libmatio:
 *          opts.channel names a variable, "name" at top level or "struct.field"
 *          (CWRU "X097_DE_time", MFPT "bearing.gs"); without it the first numeric
 *          vector (at top level or one struct level down) is taken. fs from
 *          opts.fs_hz, else from a scalar sibling named sr, fs, Fs or
 *          sample_rate (MFPT's bearing.sr). A matrix gives one channel per
 *          column.
 *   "uff"  Universal File Format dataset 58 (ASCII) and 58b (binary), .uff
 *          .unv: every time-domain (function type 1) record of equal length and
 *          spacing becomes a channel named after its ID line; errors give the
 *          line (ASCII) or the byte offset (binary).
 *
 * Every format reads "-" as standard input (MAT files excepted: libmatio
 * seeks), pipes and FIFOs up to 1 GiB, and refuses folders and devices such
 * as /dev/zero (src/io/file_impl.h). A sample rate, from the file or the
 * caller, must lie in [VB_SIGNAL_FS_MIN_HZ, VB_SIGNAL_FS_MAX_HZ].
 *
 * Two ways in: vb_signal_read loads a whole record into a vb_signal; the
 * streaming reader (open -> info -> read frames -> close, as libsndfile) hands
 * out blocks of frames, so a CSV or sound file of any length is processed in
 * bounded memory (MAT and UFF files are loaded at open). The caller frees what
 * it opens (vb_signal_reader_close) and what it reads (vb_signal_free).
 */
#ifndef VIBRA_SIGNAL_IO_H
#define VIBRA_SIGNAL_IO_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/signal/signal.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* The sample rates a reader accepts, Hz. */
#define VB_SIGNAL_FS_MIN_HZ 1e-6
#define VB_SIGNAL_FS_MAX_HZ 1e9

typedef struct vb_signal_read_opts {
    const char *format;  /* "csv", "sndfile", "mat", "uff" or NULL (by extension); NULL */
    const char *channel; /* a column name, a 1-based channel number, or a .mat variable;
                            NULL = every channel; NULL */
    double fs_hz;        /* sample rate, > 0; 0 = from the file (then the file must give
                            it); when both are known the given value wins; 0 */
    double calibration;  /* physical units per file unit, finite and != 0; 1 */
    const char *unit;    /* physical unit after calibration; NULL keeps the file's; NULL */
} vb_signal_read_opts;

vb_signal_read_opts vb_signal_read_opts_default(void);

typedef struct vb_signal_reader vb_signal_reader;

/* Open path. VB_EIO (unreadable, naming the file), VB_EPARSE (bad content, with
 * line or byte offset), VB_EINVAL (no such channel, no fs), VB_EUNSUPPORTED
 * (format not built in). */
int vb_signal_reader_open(const char *path, const vb_signal_read_opts *opts, vb_signal_reader **out,
                          vb_error *err);
/* Header information, valid after open. names[c] lives as long as the reader.
 * For a CSV time column fs comes from the first 1024 rows (vb_signal_read
 * refines it over the whole record). */
size_t vb_signal_reader_n_channels(const vb_signal_reader *r);
double vb_signal_reader_fs_hz(const vb_signal_reader *r);
const char *vb_signal_reader_name(const vb_signal_reader *r, size_t c);
const char *vb_signal_reader_unit(const vb_signal_reader *r);
/* Read up to max_frames frames (fewer when a frame is wide: at most 2^20
 * values of the file per call; keep calling until *n_read = 0), interleaved (frame after frame,
 * n_channels values each, calibrated) into frames; *n_read = 0 at the end. Non-finite samples are
 * an error (VB_EPARSE with line or offset). */
int vb_signal_reader_read(vb_signal_reader *r, size_t max_frames, double *frames, size_t *n_read,
                          vb_error *err);
void vb_signal_reader_close(vb_signal_reader *r);

/* The whole record. VB_EPARSE for an empty file (no samples); for a CSV time
 * column, fs = (n - 1) / (t_last - t_first) and every time must lie within a
 * quarter of a sample of the uniform grid. */
int vb_signal_read(const char *path, const vb_signal_read_opts *opts, vb_signal **out,
                   vb_error *err);

/* The unit a column name states in vibra's style: its last '_'-separated
 * parts spell a unit, as in acc_m_s2 (m/s^2), acc_cm_s2 (cm/s^2), acc_gal
 * (gal), acc_g (g), vel_m_s (m/s), vel_mm_s (mm/s), vel_in_s (in/s), disp_m
 * (m), disp_mm, disp_um, p_pa (Pa), f_n (N), t_n_m (N*m), th_rad (rad),
 * w_rad_s (rad/s), a_rad_s2 (rad/s^2); case-insensitive, and something must
 * come before the '_'. Writes the unit as vibra spells it into unit[0..n) and
 * returns 1; returns 0 (unit "") when the name states none. The CSV reader
 * takes a channel's unit from its name this way; vibra's writers name their
 * columns so. */
int vb_column_unit(const char *name, char *unit, size_t n);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
