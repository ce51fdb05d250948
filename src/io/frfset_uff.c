/*
 * frfset_uff.c: FRF sets from Universal File dataset 58 / 58b records of
 * function type 4 (vibra/io/frfset_io.h; header layout in uff58_internal.h).
 *
 * Each FRF record must have an even abscissa (record 7 spacing 1) and
 * complex ordinates (type 5 single, 6 double: ASCII E13.5 six a line or
 * E20.12 four a line, as real-imaginary pairs; 58b: IEEE floats in the
 * stated byte order). Records of other function types (time responses,
 * spectra, PSDs, coherences ...) are skipped and counted; a file with no FRF
 * is refused saying which function types it holds. The FRFs are placed in
 * the set by their (response, reference) labels: responses and references
 * in order of first appearance; a set that is not rectangular lists the
 * pairs it lacks. The kind comes from records 9 and 10: numerator specific
 * data type 8 displacement, 11 velocity, 12 acceleration over a
 * denominator 13 (excitation force) or 9 (reaction force).
 */
#include "io/file_impl.h"
#include "io/frfset_impl.h"
#include "io/uff58_internal.h"
#include "base/util_internal.h"
#include "vibra/base/alloc.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct frf_rec {
    uff58_header h;
    double *y; /* 2 n: re, im pairs */
} frf_rec;

static const char *func_name(int t)
{
    static const char *const names[] = {"general",
                                        "time response",
                                        "auto spectrum",
                                        "cross spectrum",
                                        "FRF",
                                        "transmissibility",
                                        "coherence",
                                        "auto correlation",
                                        "cross correlation",
                                        "PSD",
                                        "CSD",
                                        "ESD",
                                        "PDF",
                                        "spectrum"};
    return t >= 0 && t < (int)(sizeof names / sizeof names[0]) ? names[t] : "other";
}

static int read_frf(uff_cursor *c, const char *s, size_t n, frf_rec *r, vb_frfset_read_info *info,
                    int *kept)
{
    *kept = 0;
    int binary = n > 6 && s[6] == 'b', order = 0;
    double nb = 0;
    size_t nbytes = 0;
    int st = binary ? uff58_binary_info(c, s, n, &order, &nb) : VB_OK;
    if (!st) st = uff58_read_header(c, &r->h);
    if (!st && binary) st = uff58_binary_size(c, nb, &nbytes);
    if (!st && binary && order != 1 && order != 2)
        st =
            uff_fail(c, "%s", "58b header: byte order must be 1 (little endian) or 2 (big endian)");
    if (st) return st;
    if (r->h.func_type != 4) {
        if (info && info->n_skipped++ == 0) info->skipped_type = r->h.func_type;
        c->pos += nbytes;
        uff_skip_dataset(c);
        return VB_OK;
    }
    long l7 = r->h.line7;
    if (r->h.ord_type != 5 && r->h.ord_type != 6)
        return frfset_fail(c->err, VB_EUNSUPPORTED, c->path, l7, "record 7",
                           "FRF record '%s' has real ordinates (type %d): an FRF needs complex "
                           "ones (type 5 or 6)",
                           r->h.name, r->h.ord_type);
    if (!r->h.even)
        return frfset_fail(c->err, VB_EUNSUPPORTED, c->path, l7, "record 7",
                           "FRF record '%s' has an uneven abscissa: FRF sets need a uniform grid",
                           r->h.name);
    if (!(r->h.dx > 0) || !(r->h.x0 >= 0))
        return frfset_fail(c->err, VB_EPARSE, c->path, l7, "record 7",
                           "abscissa start %g and increment %g Hz: need start >= 0, increment > 0",
                           r->h.x0, r->h.dx);
    if (r->h.resp_dir < -6 || r->h.resp_dir > 6 || r->h.ref_dir < -6 || r->h.ref_dir > 6 ||
        !r->h.resp_node[0] || !r->h.ref_node[0])
        return frfset_fail(c->err, VB_EPARSE, c->path, r->h.line6, "record 6",
                           "record 6 of '%s' does not give response and reference nodes with "
                           "directions -6..6",
                           r->h.name);
    int size = r->h.ord_type == 5 ? 4 : 8;
    size_t vals = 2 * r->h.n, room = binary ? nbytes / (size_t)size : c->len - c->pos;
    if (vals > room)
        return frfset_fail(c->err, VB_EPARSE, c->path, l7, "record 7",
                           "record 7 states %zu points, the data left hold at most %zu", r->h.n,
                           room / 2);
    if (!(r->y = vb_malloc(vals * sizeof(double))))
        return vb_error_set(c->err, VB_ENOMEM, "out of memory");
    st = binary ? uff_read_binary(c, size, order, nbytes, vals, r->y)
                : uff_read_ascii(c, size == 4 ? 13 : 20, vals, r->y);
    if (st) return st;
    c->pos += nbytes;
    uff_skip_dataset(c);
    *kept = 1;
    return VB_OK;
}

static vb_frf_kind rec_kind(const uff58_header *h)
{
    if (h->den_type != 13 && h->den_type != 9) return VB_FRF_KIND_UNKNOWN;
    return h->num_type == 8    ? VB_FRF_KIND_RECEPTANCE
           : h->num_type == 11 ? VB_FRF_KIND_MOBILITY
           : h->num_type == 12 ? VB_FRF_KIND_ACCELERANCE
                               : VB_FRF_KIND_UNKNOWN;
}

static size_t find_or_add(vb_dof_label *list, size_t *n, const char *node, int dir)
{
    for (size_t i = 0; i < *n; i++)
        if (list[i].dir == dir && strcmp(list[i].point, node) == 0) return i;
    snprintf(list[*n].point, sizeof list[*n].point, "%s", node);
    list[*n].dir = dir;
    return (*n)++;
}

/* The records into a rectangular set. */
static int assemble(uff_cursor *c, frf_rec *rec, size_t nrec, const vb_frfset_read_opts *o,
                    vb_frfset **out)
{
    vb_dof_label *outs = vb_calloc(nrec, sizeof *outs), *refs = vb_calloc(nrec, sizeof *refs);
    size_t *oi = vb_calloc(nrec, sizeof *oi), *ri = vb_calloc(nrec, sizeof *ri), no = 0, nr = 0;
    int st = outs && refs && oi && ri ? VB_OK : vb_error_set(c->err, VB_ENOMEM, "out of memory");
    for (size_t k = 0; !st && k < nrec; k++) {
        const uff58_header *h = &rec[k].h, *h0 = &rec[0].h;
        if (h->n != h0->n || fabs(h->dx - h0->dx) > 1e-9 * h0->dx ||
            fabs(h->x0 - h0->x0) > 1e-9 * h0->dx)
            st = frfset_fail(c->err, VB_EINVAL, c->path, h->line7, "record 7",
                             "FRF '%s' is on a grid of %zu lines from %g Hz step %g Hz, the first "
                             "FRF '%s' on %zu lines from %g Hz step %g Hz",
                             h->name, h->n, h->x0, h->dx, h0->name, h0->n, h0->x0, h0->dx);
        oi[k] = find_or_add(outs, &no, h->resp_node, h->resp_dir);
        ri[k] = find_or_add(refs, &nr, h->ref_node, h->ref_dir);
    }
    vb_frfset *set = NULL;
    if (!st) st = vb_frfset_create(rec[0].h.n, no, nr, &set, c->err);
    char *have = st ? NULL : vb_calloc(no * nr, 1);
    if (!st && !have) st = vb_error_set(c->err, VB_ENOMEM, "out of memory");
    for (size_t k = 0; !st && k < nrec; k++) {
        size_t j = ri[k] * no + oi[k];
        if (have[j]++) {
            char a[VB_DOF_NAME_MAX + 8], b[VB_DOF_NAME_MAX + 8];
            vb_dof_label_format(&outs[oi[k]], a, sizeof a);
            vb_dof_label_format(&refs[ri[k]], b, sizeof b);
            st = frfset_fail(c->err, VB_EINVAL, c->path, rec[k].h.line6, "record 6",
                             "FRF %s/%s appears twice", a, b);
            break;
        }
        size_t i0 = vb_frfset_index(set, oi[k], ri[k]);
        for (size_t i = 0; i < rec[0].h.n; i++) {
            set->re[i0 + i] = rec[k].y[2 * i];
            set->im[i0 + i] = rec[k].y[2 * i + 1];
        }
    }
    for (size_t j = 0; !st && j < no * nr; j++)
        if (!have[j]) {
            char a[VB_DOF_NAME_MAX + 8], b[VB_DOF_NAME_MAX + 8];
            vb_dof_label_format(&outs[j % no], a, sizeof a);
            vb_dof_label_format(&refs[j / no], b, sizeof b);
            st = frfset_fail(c->err, VB_EINVAL, c->path, 0, NULL,
                             "the FRF set is not rectangular: %zu responses x %zu references "
                             "need %zu FRFs, the file has %zu (missing %s/%s, the first)",
                             no, nr, no * nr, nrec, a, b);
        }
    if (!st) {
        memcpy(set->out, outs, no * sizeof *outs);
        memcpy(set->ref, refs, nr * sizeof *refs);
        for (size_t i = 0; i < rec[0].h.n; i++)
            set->freq_hz[i] = rec[0].h.x0 + (double)i * rec[0].h.dx;
        set->kind = o && o->kind != VB_FRF_KIND_UNKNOWN ? o->kind : rec_kind(&rec[0].h);
        if (rec[0].h.unit[0] || rec[0].h.den_unit[0])
            snprintf(set->unit, sizeof set->unit, "(%s)/(%s)", rec[0].h.unit, rec[0].h.den_unit);
        *out = set;
    } else
        vb_frfset_free(set);
    free(have);
    free(outs);
    free(refs);
    free(oi);
    free(ri);
    return st;
}

static int parse(uff_cursor *c, const vb_frfset_read_opts *o, vb_frfset **out,
                 vb_frfset_read_info *info, long *grid_line)
{
    frf_rec *rec = NULL;
    size_t nrec = 0, cap = 0, n58 = 0;
    const char *s;
    size_t n;
    int st = VB_OK;
    while (!st && uff_next_58(c, &s, &n)) {
        n58++;
        if (vb_util_grow((void **)&rec, &cap, nrec + 1, sizeof *rec)) {
            st = vb_error_set(c->err, VB_ENOMEM, "out of memory");
            break;
        }
        memset(&rec[nrec], 0, sizeof *rec);
        int kept = 0;
        st = read_frf(c, s, n, &rec[nrec], info, &kept);
        if (kept || st) nrec++;
    }
    if (!st && nrec == 0) {
        if (n58 && info && info->n_skipped)
            st = frfset_fail(c->err, VB_EUNSUPPORTED, c->path, 0, NULL,
                             "no FRF (function type 4) among its %zu dataset 58 records: the "
                             "first is a %s (function type %d)",
                             n58, func_name(info->skipped_type), info->skipped_type);
        else
            st = frfset_fail(c->err, VB_EPARSE, c->path, 0, NULL,
                             "no dataset 58 record holding an FRF (function type 4)");
    }
    if (!st) st = assemble(c, rec, nrec, o, out);
    if (!st) *grid_line = rec[0].h.line7;
    for (size_t k = 0; k < nrec; k++)
        free(rec[k].y);
    free(rec);
    return st;
}

int frfset_uff_read(const char *path, const vb_frfset_read_opts *o, vb_frfset **out,
                    vb_frfset_read_info *info, frfset_lines *lines, vb_error *err)
{
    *out = NULL;
    vb_frfset_read_info local;
    memset(&local, 0, sizeof local);
    if (!info) info = &local;
    char *buf = NULL;
    size_t len = 0;
    int st = vb_file_read(path, &buf, &len, err);
    uff_cursor c = {buf, len, 0, 0, path, err};
    long grid_line = 0;
    if (!st) st = parse(&c, o, out, info, &grid_line);
    if (lines) { /* record 7 of the first FRF defines the grid */
        lines->first = grid_line;
        lines->per_row = 0;
    }
    free(buf);
    return st;
}

int vb_frfset_read_uff(const char *path, const vb_frfset_read_opts *opts, vb_frfset **out,
                       vb_frfset_read_info *info, vb_error *err)
{
    return frfset_uff_read(path, opts, out, info, NULL, err);
}
