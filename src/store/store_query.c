/*
 * store_query.c: the read-only queries of the fleet report (vibra/store/query.h):
 * points with their first and latest measurement, stored spectra (float32
 * little-endian blobs, decoded byte by byte so the host's order does not
 * matter), the baseline median spectrum and findings with their first
 * appearance. Every statement binds its parameters; none writes.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "store_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/store/query.h"

static void copy_text(char *dst, size_t n, sqlite3_stmt *q, int col)
{
    const unsigned char *t = sqlite3_column_text(q, col);
    snprintf(dst, n, "%s", t ? (const char *)t : "");
}

static int prepare(vb_store *s, const char *sql, sqlite3_stmt **q, vb_error *err)
{
    if (sqlite3_prepare_v2(s->db, sql, -1, q, NULL) != SQLITE_OK)
        return store_fail(s, "preparing a query", err);
    return VB_OK;
}

/* ---- points ------------------------------------------------------------- */

static const char points_sql[] =
    "SELECT p.id, m.name, m.type, p.name, p.location, p.direction, p.bearing, m.rpm, "
    "m.iso_group, m.foundation, "
    "(SELECT COUNT(*) FROM measurement x WHERE x.point_id = p.id), "
    "(SELECT x.id FROM measurement x WHERE x.point_id = p.id ORDER BY x.taken_s, x.id LIMIT 1), "
    "(SELECT x.id FROM measurement x WHERE x.point_id = p.id ORDER BY x.taken_s DESC, x.id DESC "
    "LIMIT 1) "
    "FROM point p JOIN machine m ON m.id = p.machine_id "
    "WHERE ?1 IS NULL OR m.name = ?1 ORDER BY m.id, p.id";

static int measurement_facts(vb_store *s, long long id, long long *taken_s, char *zone,
                             double *shaft_hz, vb_error *err)
{
    sqlite3_stmt *q = NULL;
    int st = prepare(s, "SELECT taken_s, zone, shaft_hz FROM measurement WHERE id = ?", &q, err);
    if (st) return st;
    sqlite3_bind_int64(q, 1, id);
    if (sqlite3_step(q) == SQLITE_ROW) {
        *taken_s = sqlite3_column_int64(q, 0);
        const unsigned char *z = sqlite3_column_text(q, 1);
        if (zone) *zone = z && z[0] >= 'A' && z[0] <= 'D' ? (char)z[0] : 0;
        if (shaft_hz) *shaft_hz = sqlite3_column_double(q, 2);
    } else
        st = store_fail(s, "reading a measurement", err);
    sqlite3_finalize(q);
    return st;
}

static void point_row(sqlite3_stmt *q, vb_store_point_info *p)
{
    memset(p, 0, sizeof *p);
    p->point_id = sqlite3_column_int64(q, 0);
    copy_text(p->machine, sizeof p->machine, q, 1);
    copy_text(p->machine_type, sizeof p->machine_type, q, 2);
    copy_text(p->point, sizeof p->point, q, 3);
    copy_text(p->location, sizeof p->location, q, 4);
    copy_text(p->direction, sizeof p->direction, q, 5);
    copy_text(p->bearing, sizeof p->bearing, q, 6);
    p->rpm = sqlite3_column_double(q, 7);
    p->iso_group = sqlite3_column_int(q, 8);
    copy_text(p->foundation, sizeof p->foundation, q, 9);
    p->n_measurements = (size_t)sqlite3_column_int64(q, 10);
    p->first_id = sqlite3_column_int64(q, 11);
    p->latest_id = sqlite3_column_int64(q, 12);
}

static int machine_known(vb_store *s, const char *machine, vb_error *err)
{
    sqlite3_stmt *q = NULL;
    int st = prepare(s, "SELECT name FROM machine ORDER BY id", &q, err);
    if (st) return st;
    char have[512] = "";
    int found = 0;
    while (sqlite3_step(q) == SQLITE_ROW) {
        const char *name = (const char *)sqlite3_column_text(q, 0);
        if (name && strcmp(name, machine) == 0) found = 1;
        size_t len = strlen(have);
        if (name && len + strlen(name) + 3 < sizeof have)
            snprintf(have + len, sizeof have - len, "%s%s", len ? ", " : "", name);
    }
    sqlite3_finalize(q);
    if (found) return VB_OK;
    return vb_error_set(err, VB_EINVAL, "store '%s': no machine '%s' (it has: %s)", s->path,
                        machine, have[0] ? have : "none");
}

int vb_store_points(vb_store *s, const char *machine, vb_store_point_info **out, size_t *n,
                    vb_error *err)
{
    *out = NULL;
    *n = 0;
    int st = machine ? machine_known(s, machine, err) : VB_OK;
    sqlite3_stmt *q = NULL;
    if (!st) st = prepare(s, points_sql, &q, err);
    if (st) return st;
    if (machine) sqlite3_bind_text(q, 1, machine, -1, SQLITE_TRANSIENT);
    vb_store_point_info *p = NULL;
    size_t np = 0, cap = 0;
    int rc;
    while (!st && (rc = sqlite3_step(q)) == SQLITE_ROW) {
        if (np == cap) {
            cap = cap ? 2 * cap : 16;
            vb_store_point_info *g = vb_realloc(p, cap * sizeof *p);
            if (!g) {
                st = vb_error_set(err, VB_ENOMEM, "out of memory");
                break;
            }
            p = g;
        }
        point_row(q, &p[np++]);
    }
    if (!st && rc != SQLITE_DONE) st = store_fail(s, "listing points", err);
    sqlite3_finalize(q);
    for (size_t i = 0; !st && i < np; i++) {
        if (!p[i].first_id) continue;
        st = measurement_facts(s, p[i].first_id, &p[i].first_s, NULL, NULL, err);
        if (!st)
            st = measurement_facts(s, p[i].latest_id, &p[i].latest_s, &p[i].latest_zone,
                                   &p[i].latest_shaft_hz, err);
    }
    if (st) {
        free(p);
        return st;
    }
    *out = p;
    *n = np;
    return VB_OK;
}

void vb_store_points_free(vb_store_point_info *p)
{
    free(p);
}

/* ---- spectra ------------------------------------------------------------ */

static double f32le(const unsigned char *b)
{
    uint32_t u = (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
    float f;
    memcpy(&f, &u, sizeof f);
    return (double)f;
}

/* The spectrum row of a measurement into out (amplitude allocated). 1 when
 * the measurement has none. */
static int read_spectrum(vb_store *s, long long id, vb_store_spectrum *out, vb_error *err)
{
    sqlite3_stmt *q = NULL;
    int st = prepare(s, "SELECT f0_hz, df_hz, n, amplitude FROM spectrum WHERE measurement_id = ?",
                     &q, err);
    if (st) return st;
    sqlite3_bind_int64(q, 1, id);
    int rc = sqlite3_step(q);
    if (rc == SQLITE_ROW) {
        long long n = sqlite3_column_int64(q, 2);
        const unsigned char *b = sqlite3_column_blob(q, 3);
        int bytes = sqlite3_column_bytes(q, 3);
        if (n < 1 || !b || (long long)bytes != 4 * n) {
            st = vb_error_set(err, VB_EINVAL,
                              "store '%s': measurement %lld: spectrum of %lld lines holds %d "
                              "bytes, not 4 per line",
                              s->path, id, n, bytes);
        } else if (!(out->amplitude = vb_malloc((size_t)n * sizeof *out->amplitude))) {
            st = vb_error_set(err, VB_ENOMEM, "out of memory");
        } else {
            out->measurement_id = id;
            out->n_used = 1;
            out->f0_hz = sqlite3_column_double(q, 0);
            out->df_hz = sqlite3_column_double(q, 1);
            out->n = (size_t)n;
            for (size_t i = 0; i < out->n; i++)
                out->amplitude[i] = f32le(b + 4 * i);
        }
    } else if (rc == SQLITE_DONE)
        st = 1;
    else
        st = store_fail(s, "reading a spectrum", err);
    sqlite3_finalize(q);
    return st;
}

int vb_store_spectrum_get(vb_store *s, long long measurement_id, vb_store_spectrum *out,
                          vb_error *err)
{
    memset(out, 0, sizeof *out);
    int st = read_spectrum(s, measurement_id, out, err);
    if (st == 1)
        return vb_error_set(err, VB_EINVAL, "store '%s': measurement %lld has no stored spectrum",
                            s->path, measurement_id);
    return st;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Line-by-line median of k spectra of n lines each (rows of all, k x n). */
static void median_lines(size_t k, size_t n, double *all, double *col, double *out)
{
    for (size_t i = 0; i < n; i++) {
        for (size_t j = 0; j < k; j++)
            col[j] = all[j * n + i];
        qsort(col, k, sizeof *col, cmp_double);
        out[i] = k % 2 ? col[k / 2] : 0.5 * (col[k / 2 - 1] + col[k / 2]);
    }
}

/* The ids of the point's first count measurements that have a spectrum. */
static int first_ids(vb_store *s, long long point_id, size_t count, long long *ids, size_t *k,
                     vb_error *err)
{
    sqlite3_stmt *q = NULL;
    int st = prepare(s,
                     "SELECT m.id FROM measurement m JOIN spectrum p ON p.measurement_id = m.id "
                     "WHERE m.point_id = ? ORDER BY m.taken_s, m.id LIMIT ?",
                     &q, err);
    if (st) return st;
    sqlite3_bind_int64(q, 1, point_id);
    sqlite3_bind_int64(q, 2, (sqlite3_int64)count);
    *k = 0;
    int rc = SQLITE_DONE;
    while (*k < count && (rc = sqlite3_step(q)) == SQLITE_ROW)
        ids[(*k)++] = sqlite3_column_int64(q, 0);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) st = store_fail(s, "reading the baseline", err);
    sqlite3_finalize(q);
    return st;
}

/* Collect the spectra of ids sharing the first one's grid into all (k x n) and
 * their median into first->amplitude. */
static int baseline_median(vb_store *s, const long long *ids, size_t k, vb_store_spectrum *first,
                           vb_error *err)
{
    size_t n = first->n;
    double *all = vb_calloc(k * n, sizeof *all), *col = vb_calloc(k, sizeof *col);
    if (!all || !col) {
        free(all), free(col);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    memcpy(all, first->amplitude, n * sizeof *all);
    size_t used = 1;
    int st = VB_OK;
    for (size_t j = 1; !st && j < k; j++) {
        vb_store_spectrum o = {0};
        st = read_spectrum(s, ids[j], &o, err);
        if (st == 1)
            st = VB_OK;
        else if (!st && o.n == n && o.f0_hz == first->f0_hz && o.df_hz == first->df_hz)
            memcpy(all + used++ * n, o.amplitude, n * sizeof *all);
        free(o.amplitude);
    }
    if (!st) median_lines(used, n, all, col, first->amplitude);
    first->n_used = used;
    free(all);
    free(col);
    return st;
}

int vb_store_baseline_spectrum(vb_store *s, long long point_id, size_t count,
                               vb_store_spectrum *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    if (count < 1) return vb_error_set(err, VB_EINVAL, "baseline spectrum: count must be >= 1");
    long long *ids = vb_calloc(count, sizeof *ids);
    if (!ids) return vb_error_set(err, VB_ENOMEM, "out of memory");
    size_t k = 0;
    int st = first_ids(s, point_id, count, ids, &k, err);
    if (!st && k == 0)
        st = vb_error_set(err, VB_EINVAL, "store '%s': point %lld has no stored spectrum", s->path,
                          point_id);
    if (!st) st = read_spectrum(s, ids[0], out, err);
    if (!st) st = baseline_median(s, ids, k, out, err);
    free(ids);
    if (st) vb_store_spectrum_free(out);
    return st;
}

void vb_store_spectrum_free(vb_store_spectrum *sp)
{
    if (!sp) return;
    free(sp->amplitude);
    sp->amplitude = NULL;
    sp->n = 0;
}

/* ---- findings ----------------------------------------------------------- */

/* Per fault: first and latest time, count, the rank in the latest measurement
 * (NULL when absent there), and the latest finding's details. */
static const char findings_sql[] =
    "WITH f AS (SELECT x.fault, x.rank, x.freq_hz, x.amplitude, x.unit, x.evidence, m.id AS mid, "
    "  m.taken_s FROM finding x JOIN measurement m ON m.id = x.measurement_id "
    "  WHERE m.point_id = ?1), "
    "latest AS (SELECT id FROM measurement WHERE point_id = ?1 ORDER BY taken_s DESC, id DESC "
    "  LIMIT 1) "
    "SELECT f.fault, MIN(f.taken_s), MAX(f.taken_s), COUNT(DISTINCT f.mid), "
    "  (SELECT g.rank FROM f g WHERE g.fault = f.fault AND g.mid = (SELECT id FROM latest)), "
    "  (SELECT g.freq_hz FROM f g WHERE g.fault = f.fault ORDER BY g.taken_s DESC, g.rank LIMIT "
    "1), "
    "  (SELECT g.amplitude FROM f g WHERE g.fault = f.fault ORDER BY g.taken_s DESC, g.rank "
    "   LIMIT 1), "
    "  (SELECT g.unit FROM f g WHERE g.fault = f.fault ORDER BY g.taken_s DESC, g.rank LIMIT 1), "
    "  (SELECT g.evidence FROM f g WHERE g.fault = f.fault ORDER BY g.taken_s DESC, g.rank "
    "   LIMIT 1) "
    "FROM f GROUP BY f.fault "
    "ORDER BY (SELECT g.rank FROM f g WHERE g.fault = f.fault AND g.mid = (SELECT id FROM latest)) "
    "  IS NULL, (SELECT g.rank FROM f g WHERE g.fault = f.fault AND g.mid = (SELECT id FROM "
    "  latest)), MAX(f.taken_s) DESC, f.fault";

/* The start of the latest unbroken run of measurements holding fault: the
 * first holding it after the latest one without it. */
static const char since_sql[] =
    "SELECT MIN(m.taken_s) FROM measurement m WHERE m.point_id = ?1 "
    "AND EXISTS (SELECT 1 FROM finding x WHERE x.measurement_id = m.id AND x.fault = ?2) "
    "AND m.taken_s > COALESCE((SELECT MAX(n.taken_s) FROM measurement n WHERE n.point_id = ?1 "
    "  AND NOT EXISTS (SELECT 1 FROM finding y WHERE y.measurement_id = n.id AND y.fault = ?2)), "
    "  -9223372036854775807)";

static void finding_row(sqlite3_stmt *q, vb_store_finding_info *f)
{
    memset(f, 0, sizeof *f);
    copy_text(f->fault, sizeof f->fault, q, 0);
    f->first_s = sqlite3_column_int64(q, 1);
    f->latest_s = sqlite3_column_int64(q, 2);
    f->n_measurements = (size_t)sqlite3_column_int64(q, 3);
    f->in_latest = sqlite3_column_type(q, 4) != SQLITE_NULL;
    f->freq_hz = sqlite3_column_double(q, 5);
    f->amplitude = sqlite3_column_double(q, 6);
    copy_text(f->unit, sizeof f->unit, q, 7);
    copy_text(f->evidence, sizeof f->evidence, q, 8);
}

static int finding_since(vb_store *s, long long point_id, vb_store_finding_info *f, vb_error *err)
{
    sqlite3_stmt *q = NULL;
    int st = prepare(s, since_sql, &q, err);
    if (st) return st;
    sqlite3_bind_int64(q, 1, point_id);
    sqlite3_bind_text(q, 2, f->fault, -1, SQLITE_TRANSIENT);
    if (sqlite3_step(q) == SQLITE_ROW && sqlite3_column_type(q, 0) != SQLITE_NULL)
        f->since_s = sqlite3_column_int64(q, 0);
    else
        st = store_fail(s, "reading findings", err);
    sqlite3_finalize(q);
    return st;
}

int vb_store_findings(vb_store *s, long long point_id, vb_store_finding_info **out, size_t *n,
                      vb_error *err)
{
    *out = NULL;
    *n = 0;
    sqlite3_stmt *q = NULL;
    int st = prepare(s, findings_sql, &q, err);
    if (st) return st;
    sqlite3_bind_int64(q, 1, point_id);
    vb_store_finding_info *f = NULL;
    size_t nf = 0, cap = 0;
    int rc;
    while ((rc = sqlite3_step(q)) == SQLITE_ROW) {
        if (nf == cap) {
            cap = cap ? 2 * cap : 8;
            vb_store_finding_info *g = vb_realloc(f, cap * sizeof *f);
            if (!g) {
                st = vb_error_set(err, VB_ENOMEM, "out of memory");
                break;
            }
            f = g;
        }
        finding_row(q, &f[nf++]);
    }
    if (!st && rc != SQLITE_DONE) st = store_fail(s, "reading findings", err);
    sqlite3_finalize(q);
    for (size_t i = 0; !st && i < nf; i++)
        if (f[i].in_latest) st = finding_since(s, point_id, &f[i], err);
    if (st) {
        free(f);
        return st;
    }
    *out = f;
    *n = nf;
    return VB_OK;
}

void vb_store_findings_free(vb_store_finding_info *f)
{
    free(f);
}
