/*
 * signal_uff.c: Universal File Format dataset 58 (ASCII) and 58b (binary)
 * time records as a signal (rules in vibra/signal_io.h).
 *
 * Layout of a dataset 58 record (I-DEAS / SDRC UFF documentation, "Universal
 * Dataset Number 58, Function at Nodal DOF"): line "    -1", line "    58"
 * (or "    58b  order fpfmt nlines nbytes ..." for binary), five ID lines,
 * record 6 (function type: 1 = time response, ...), record 7 (ordinate data
 * type 2/4 = real single/double, 5/6 complex; number of points; abscissa
 * spacing 1 = even; x min; dx), records 8-11 (axis labels and units), then the
 * data: ASCII in fixed fields (E13.5, 6 a line for single, E20.12, 4 a line
 * for double; partly filled last lines allowed) or, for 58b, nbytes of IEEE
 * floats in the byte order the header states, right after the 11th line.
 * Records that are not time responses are skipped. The file is read whole
 * (UFF files are small next to their data); ASCII errors give the line and
 * binary errors the byte offset.
 */
#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/file_impl.h"
#include "io/signal_impl.h"
#include "io/uff58_internal.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"

typedef uff_cursor cursor;

typedef struct record {
    uff58_header h;
    double *y;
} record;

static int is_real(const record *r)
{
    return r->h.ord_type == 2 || r->h.ord_type == 4;
}

/* Points declared in record 7 against the bytes left: an ASCII value takes
 * at least 1 byte, a binary one 4 or 8, so a 1 KB file declaring 1e11
 * points is refused before anything is allocated. */
static int check_points(cursor *c, const record *r, int binary, size_t nbytes)
{
    size_t size = r->h.ord_type == 2 ? 4 : 8, room = binary ? nbytes / size : c->len - c->pos;
    if (r->h.n <= room) return VB_OK;
    if (c->err) c->err->offset_bytes = (long long)c->pos;
    vb_signal_fail_line(c->err, VB_EPARSE, c->path, r->h.line7, NULL,
                        "record 7 states %zu points, the %zu bytes of data left hold at most %zu",
                        r->h.n, binary ? nbytes : c->len - c->pos, room);
    return VB_EPARSE;
}

/* One dataset 58/58b starting after its "58" line s[0..n). kept: 1 if r holds data. */
static int read_58(cursor *c, const char *s, size_t n, record *r, int *kept)
{
    *kept = 0;
    int binary = n > 6 && s[6] == 'b', order = 0;
    double nb = 0;
    size_t nbytes = 0;
    int s_ = binary ? uff58_binary_info(c, s, n, &order, &nb) : VB_OK;
    if (s_) return s_;
    if ((s_ = uff58_read_header(c, &r->h))) return s_;
    if (binary && (s_ = uff58_binary_size(c, nb, &nbytes))) return s_;
    if (binary && order != 1 && order != 2)
        return uff_fail(c, "%s",
                        "58b header: byte order must be 1 (little endian) or 2 (big endian)");
    if (r->h.func_type != 1 || !is_real(r) || !r->h.even) {
        c->pos += nbytes;
        uff_skip_dataset(c);
        return VB_OK;
    }
    if (!(r->h.dx > 0)) return uff_fail(c, "%s", "record 7: abscissa increment must be > 0");
    if ((s_ = check_points(c, r, binary, nbytes))) return s_;
    if (!(r->y = vb_malloc(r->h.n * sizeof(double))))
        return vb_error_set(c->err, VB_ENOMEM, "out of memory");
    int size = r->h.ord_type == 2 ? 4 : 8;
    s_ = binary ? uff_read_binary(c, size, order, nbytes, r->h.n, r->y)
                : uff_read_ascii(c, r->h.ord_type == 2 ? 13 : 20, r->h.n, r->y);
    if (s_) return s_;
    c->pos += nbytes;
    uff_skip_dataset(c);
    *kept = 1;
    return VB_OK;
}

/* Records (growing array) into one signal: equal length and spacing. */
static int to_signal(cursor *c, record *rec, size_t nrec, vb_signal **out)
{
    for (size_t k = 1; k < nrec; k++)
        if (rec[k].h.n != rec[0].h.n || fabs(rec[k].h.dx - rec[0].h.dx) > 1e-9 * rec[0].h.dx)
            return vb_signal_fail_line(c->err, VB_EPARSE, c->path, 0, rec[k].h.name,
                                       "time record %zu differs in length or spacing from the "
                                       "first",
                                       k + 1);
    int s = vb_signal_create(rec[0].h.n, nrec, 1.0 / rec[0].h.dx, out, c->err);
    for (size_t k = 0; !s && k < nrec; k++) {
        memcpy(vb_signal_channel(*out, k), rec[k].y, rec[0].h.n * sizeof(double));
        s = vb_signal_set_name(*out, k, rec[k].h.name, c->err);
    }
    if (!s) snprintf((*out)->unit, sizeof(*out)->unit, "%s", rec[0].h.unit);
    return s;
}

static int parse(cursor *c, vb_signal **out)
{
    record *rec = NULL;
    size_t nrec = 0, cap = 0;
    const char *s;
    size_t n;
    int st = VB_OK;
    while (!st && uff_next_58(c, &s, &n)) {
        if (vb_util_grow((void **)&rec, &cap, nrec + 1, sizeof *rec)) {
            st = vb_error_set(c->err, VB_ENOMEM, "out of memory");
            break;
        }
        memset(&rec[nrec], 0, sizeof *rec);
        int kept = 0;
        st = read_58(c, s, n, &rec[nrec], &kept);
        if (kept || st) nrec++;
    }
    if (!st && nrec == 0)
        st = vb_signal_fail_line(c->err, VB_EPARSE, c->path, 0, NULL,
                                 "no dataset 58 time record (function type 1, real, even)");
    if (!st) st = to_signal(c, rec, nrec, out);
    for (size_t k = 0; k < nrec; k++)
        free(rec[k].y);
    free(rec);
    return st;
}

static int uff_open(vb_signal_reader *r, const char *path, const vb_signal_read_opts *o,
                    vb_error *err)
{
    (void)o;
    char *buf = NULL;
    size_t len = 0;
    int s = vb_file_read(path, &buf, &len, err);
    cursor c = {buf, len, 0, 0, path, err};
    vb_signal *sig = NULL;
    if (!s) s = parse(&c, &sig);
    free(buf);
    if (!s)
        s = vb_signal_reader_adopt(r, sig, err);
    else
        vb_signal_free(sig);
    return s;
}

const vb_signal_backend vb_signal_backend_uff = {
    "uff", ".uff.unv", uff_open, vb_signal_mem_read, NULL, 0,
};
