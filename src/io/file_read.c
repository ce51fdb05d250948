/*
 * file_read.c: opening and reading input files for every reader, with the
 * checks and limits of file_impl.h.
 *
 * The file is opened with O_NONBLOCK so that opening a FIFO without a writer
 * returns at once; fstat then says what was opened, and O_NONBLOCK is cleared
 * before reading, so a pipe with a slow writer is waited for as any pipe, and
 * a FIFO without a writer reads as empty.
 */
#define _POSIX_C_SOURCE 200809L
#include "io/file_impl.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "vibra/base/alloc.h"

static int io_fail(vb_error *err, int status, const char *path, const char *fmt, const char *why)
{
    vb_error_set(err, status, fmt, why);
    vb_error_locate(err, path, 0, 0, NULL);
    return status;
}

/* What kind of input st is: NULL if it may be read, else why not. */
static const char *refusal(const struct stat *st, int fd)
{
    if (S_ISREG(st->st_mode) || S_ISFIFO(st->st_mode) || S_ISSOCK(st->st_mode)) return NULL;
    if (S_ISCHR(st->st_mode) && isatty(fd)) return NULL;
    if (S_ISDIR(st->st_mode)) return "is a folder, not a file";
    if (S_ISCHR(st->st_mode)) return "is a device (such as /dev/zero), not a file";
    return "is not a regular file or a pipe";
}

/* Open path, or take standard input for "-"; check what it is. */
static int open_checked(const char *path, int *fd, vb_error *err)
{
    int std = strcmp(path, "-") == 0;
    *fd = std ? STDIN_FILENO : open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (*fd < 0) return io_fail(err, VB_EIO, path, "cannot open: %s", strerror(errno));
    struct stat st;
    const char *why = fstat(*fd, &st) ? strerror(errno) : refusal(&st, *fd);
    if (!why && S_ISREG(st.st_mode) && (unsigned long long)st.st_size > VB_FILE_MAX_BYTES)
        why = "is larger than the input limit of 1 GiB";
    if (!why && !std) {
        int fl = fcntl(*fd, F_GETFL);
        if (fl < 0 || fcntl(*fd, F_SETFL, fl & ~O_NONBLOCK) < 0) why = strerror(errno);
    }
    if (why) {
        if (!std) close(*fd);
        *fd = -1;
        return io_fail(err, strstr(why, "limit") ? VB_ERANGE : VB_EIO, path, "%s", why);
    }
    return VB_OK;
}

/* Read fd to its end into a new buffer, at most VB_FILE_MAX_BYTES. */
static int read_fd(int fd, const char *path, char **text, size_t *len, vb_error *err)
{
    size_t cap = 0, n = 0;
    char *buf = NULL;
    for (;;) {
        if (cap - n < 2) {
            size_t grow = cap ? 2 * cap : 65536;
            if (grow > VB_FILE_MAX_BYTES + 2) grow = VB_FILE_MAX_BYTES + 2;
            char *p = grow > cap ? vb_realloc(buf, grow) : NULL;
            if (!p) {
                free(buf);
                if (grow <= cap)
                    return io_fail(err, VB_ERANGE, path, "%s",
                                   "holds more than the input limit of 1 GiB");
                return io_fail(err, VB_ENOMEM, path, "%s", "out of memory reading the file");
            }
            buf = p;
            cap = grow;
        }
        ssize_t got = read(fd, buf + n, cap - n - 1);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) {
            free(buf);
            return io_fail(err, VB_EIO, path, "read failed: %s", strerror(errno));
        }
        if (got == 0) break;
        n += (size_t)got;
    }
    if (n > VB_FILE_MAX_BYTES) {
        free(buf);
        return io_fail(err, VB_ERANGE, path, "%s", "holds more than the input limit of 1 GiB");
    }
    buf[n] = '\0';
    *text = buf;
    *len = n;
    return VB_OK;
}

/* Standard input, read once and kept for the life of the process. */
static pthread_mutex_t stdin_lock = PTHREAD_MUTEX_INITIALIZER;
static char *stdin_text;
static size_t stdin_len;
static int stdin_read;

static int read_stdin(char **text, size_t *len, vb_error *err)
{
    int s = VB_OK, fd;
    pthread_mutex_lock(&stdin_lock);
    if (!stdin_read && !(s = open_checked("-", &fd, err)) &&
        !(s = read_fd(fd, "-", &stdin_text, &stdin_len, err)))
        stdin_read = 1;
    if (!s && !(*text = vb_malloc(stdin_len + 1)))
        s = io_fail(err, VB_ENOMEM, "-", "%s", "out of memory");
    if (!s) {
        memcpy(*text, stdin_text, stdin_len + 1);
        *len = stdin_len;
    }
    pthread_mutex_unlock(&stdin_lock);
    return s;
}

int vb_file_read(const char *path, char **text, size_t *len, vb_error *err)
{
    *text = NULL;
    *len = 0;
    if (strcmp(path, "-") == 0) return read_stdin(text, len, err);
    int fd;
    int s = open_checked(path, &fd, err);
    if (s) return s;
    s = read_fd(fd, path, text, len, err);
    close(fd);
    return s;
}

int vb_file_open(const char *path, FILE **f, vb_error *err)
{
    *f = NULL;
    int fd;
    int s = open_checked(path, &fd, err);
    if (s) return s;
    if (fd == STDIN_FILENO) {
        *f = stdin;
        return VB_OK;
    }
    if (!(*f = fdopen(fd, "r"))) {
        close(fd);
        return io_fail(err, VB_EIO, path, "cannot open: %s", strerror(errno));
    }
    return VB_OK;
}

void vb_file_close(FILE *f)
{
    if (f && f != stdin) fclose(f);
}

long vb_file_getline(FILE *f, char **buf, size_t *cap, const char *path, long line, vb_error *err)
{
    size_t n = 0;
    int c;
    while ((c = getc_unlocked(f)) != EOF) { /* one reader per stream */
        if (n + 2 > *cap) {
            size_t grow = *cap ? 2 * *cap : 256;
            char *p = vb_realloc(*buf, grow);
            if (!p) return io_fail(err, VB_ENOMEM, path, "%s", "out of memory");
            *buf = p;
            *cap = grow;
        }
        (*buf)[n++] = (char)c;
        if (c == '\n') break;
        if (n > VB_FILE_MAX_LINE) {
            vb_error_set(err, VB_ERANGE, "line longer than the limit of 1 MiB");
            vb_error_locate(err, path, line, 0, NULL);
            return VB_ERANGE;
        }
    }
    if (ferror(f)) return io_fail(err, VB_EIO, path, "read failed: %s", strerror(errno));
    if (n) (*buf)[n] = '\0';
    return (long)n;
}

int vb_file_is_regular(const char *path, long long *size)
{
    struct stat st;
    if (strcmp(path, "-") == 0 || stat(path, &st) != 0 || !S_ISREG(st.st_mode)) return 0;
    *size = (long long)st.st_size;
    return 1;
}
