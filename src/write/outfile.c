/*
 * outfile.c: write-to-temporary-then-rename output files (vibra/outfile.h).
 *
 * The temporary file is created with mkstemp in the target's directory, so the
 * final rename(2) stays on one file system and is atomic. A target that
 * exists and is not a regular file (a device such as /dev/null, a FIFO) is
 * written directly: renaming over it would replace the device.
 */
#define _POSIX_C_SOURCE 200809L
#include "vibra/write/outfile.h"
#include "vibra/base/alloc.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/util_internal.h"

static int io_error(vb_error *err, const char *path, const char *what)
{
    vb_error_set(err, VB_EIO, "%s: %s", what, strerror(errno));
    vb_error_locate(err, path, 0, 0, NULL);
    return VB_EIO;
}

int vb_outfile_open(vb_outfile *o, const char *path, vb_error *err)
{
    memset(o, 0, sizeof *o);
    if (strcmp(path, "-") == 0) {
        o->f = stdout;
        return VB_OK;
    }
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
        /* a device or FIFO (/dev/null, /dev/stdout): write to it, never rename over it */
        if (!(o->path = vb_util_strdup(path))) return vb_error_set(err, VB_ENOMEM, "out of memory");
        if (!(o->f = fopen(path, "w"))) {
            int s = io_error(err, path, "cannot open the output");
            vb_outfile_abort(o);
            return s;
        }
        return VB_OK;
    }
    size_t n = strlen(path);
    o->path = vb_util_strdup(path);
    o->tmp_path = vb_malloc(n + 16);
    if (!o->path || !o->tmp_path) {
        vb_outfile_abort(o);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    snprintf(o->tmp_path, n + 16, "%s.tmp.XXXXXX", path);
    int fd = mkstemp(o->tmp_path);
    if (fd < 0) {
        free(o->tmp_path);
        o->tmp_path = NULL;
        int s = io_error(err, path, "cannot create the output file");
        vb_outfile_abort(o);
        return s;
    }
    fchmod(fd, 0644);
    if (!(o->f = fdopen(fd, "w"))) {
        close(fd);
        int s = io_error(err, path, "cannot open the output file");
        vb_outfile_abort(o);
        return s;
    }
    return VB_OK;
}

int vb_outfile_commit(vb_outfile *o, vb_error *err)
{
    if (!o->tmp_path) { /* stdout or a device: written directly */
        errno = 0;
        int bad = o->f && (fflush(o->f) != 0 || ferror(o->f));
        if (o->f && o->f != stdout && fclose(o->f) != 0) bad = 1;
        if (bad && !errno) errno = EIO;
        o->f = NULL;
        int s = VB_OK;
        if (bad && o->path)
            s = io_error(err, o->path, "write failed");
        else if (bad)
            s = vb_error_set(err, VB_EIO, "write to standard output failed: %s", strerror(errno));
        free(o->path);
        o->path = NULL;
        return s;
    }
    errno = 0;
    int bad = fflush(o->f) != 0 || ferror(o->f) != 0;
    if (fclose(o->f) != 0) bad = 1;
    if (bad && !errno) errno = EIO;
    o->f = NULL;
    if (bad || rename(o->tmp_path, o->path) != 0) {
        int s = io_error(err, o->path, bad ? "write failed" : "cannot rename into place");
        vb_outfile_abort(o);
        return s;
    }
    free(o->tmp_path);
    free(o->path);
    o->tmp_path = o->path = NULL;
    return VB_OK;
}

void vb_outfile_abort(vb_outfile *o)
{
    if (o->f && o->f != stdout) fclose(o->f);
    if (o->tmp_path) remove(o->tmp_path);
    free(o->tmp_path);
    free(o->path);
    memset(o, 0, sizeof *o);
}
