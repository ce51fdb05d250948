/*
 * file_impl.h: the one way the readers of src/io/ open and read input files
 * (not installed).
 *
 * Every reader goes through these functions, so every reader treats hostile
 * input the same way:
 *   - "-" names standard input;
 *   - a regular file is read whole, up to VB_FILE_MAX_BYTES (1 GiB);
 *   - a pipe, a FIFO, a socket or /dev/fd/N is read up to the same limit,
 *     and a FIFO that no process writes to gives end of file at once (the
 *     file is opened with O_NONBLOCK, then checked with fstat), never a wait;
 *   - a terminal is read like a pipe (standard input typed by hand);
 *   - a folder, a block device or any other character device (/dev/zero,
 *     /dev/urandom) is refused before a byte is read.
 * Errors are VB_EIO naming the file and the reason, and VB_ERANGE for input
 * over the limit. Standard input is read once per process and kept, so a
 * model given as "-" can be read by the model and the loads readers both.
 */
#ifndef VIBRA_FILE_IMPL_H
#define VIBRA_FILE_IMPL_H

#include <stddef.h>
#include <stdio.h>

#include "vibra/base/error.h"

/* Largest input a reader accepts, bytes (1 GiB). */
#define VB_FILE_MAX_BYTES ((size_t)1 << 30)
/* Longest line the streaming readers accept, bytes (1 MiB). */
#define VB_FILE_MAX_LINE ((size_t)1 << 20)

/* Read all of path ("-": standard input) into a malloc'ed buffer with a NUL
 * after the last byte; *len excludes it. The caller frees *text. */
int vb_file_read(const char *path, char **text, size_t *len, vb_error *err);

/* Open path ("-": standard input) for streaming, with the checks above. The
 * caller closes *f with vb_file_close. */
int vb_file_open(const char *path, FILE **f, vb_error *err);
void vb_file_close(FILE *f);

/* Next line of f into *buf (grown as needed, NUL-terminated, line end kept),
 * as getline. Returns its length, 0 at end of file; VB_ERANGE (with err set,
 * naming path and line) for a line over VB_FILE_MAX_LINE, VB_EIO on a read
 * error. line is the 1-based number of the line being read. */
long vb_file_getline(FILE *f, char **buf, size_t *cap, const char *path, long line, vb_error *err);

/* 1 if path names a regular file (not "-"), with its size in *size; else 0.
 * For the readers whose library opens the file itself and seeks in it. */
int vb_file_is_regular(const char *path, long long *size);

#endif
