/*
 * cmd_store.c: `vibra store init|add|import|check|backup`: the condition-
 * monitoring measurement store (docs/store.md).
 *
 *   init DB --route ROUTE      a new store holding the route
 *   add DB SIGNAL --machine M --point P --taken TIME
 *                              analyse one measurement and store it
 *   import DB FOLDER --pattern '{machine}/{point}/{taken}.csv'
 *                              every matching file of a folder, each in its own
 *                              transaction; a summary at the end
 *   check DB                   integrity, foreign keys, schema version
 *   backup DB FILE             an online copy
 *
 * A measurement is read with the library reader, analysed with the point's
 * parameters (vb_measure_analyze) and stored with vb_store_add; the same file
 * (by SHA-256 of its bytes) is stored once. Exit 0 ok, 2 bad input (a machine
 * or point not on the route, a bad time stamp, units that do not match the
 * point, a damaged or newer store, any file an import refused), 3 I/O.
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "commands.h"
#include "progress_line.h"
#include "signal_cli.h"
#include "vibra/base/alloc.h"
#include "vibra/io/route.h"
#include "vibra/io/signal_io.h"
#include "vibra/store/measure.h"
#include "vibra/store/store.h"

static struct {
    const char *route, *machine, *point, *taken, *keep, *channel, *pattern;
    double rpm;
} opt;

static void opt_reset(void)
{
    memset(&opt, 0, sizeof opt);
    opt.keep = "reference";
}

/* clang-format off */
#define OPT_KEEP                                                                               \
    {"keep", CLI_CHOICE, &opt.keep, NULL, "raw|reference",                                     \
     "store the samples in the database (raw) or only the file's path and hash "             \
     "(reference, the default)"}
#define OPT_CHANNEL                                                                            \
    {"channel", CLI_STRING, &opt.channel, "C", NULL,                                           \
     "column name or 1-based number (default: the point's channel, else the first)"}
#define OPT_RPM                                                                                \
    {"rpm", CLI_DOUBLE, &opt.rpm, "R", NULL,                                                   \
     "running speed during the measurement (default: the machine's, else estimated)"}
/* clang-format on */

/* ---- one measurement ------------------------------------------------------ */

/* The counts of an import and the worst exit status of a refused file. */
typedef struct tally {
    long added, duplicates, refused, skipped;
    int worst; /* highest exit status of a refused file */
} tally;

/* Samples of channel c in SI units (m/s^2 or m/s): the file's unit when it is
 * physical, else volts (or no unit) through the point's sensitivity. The
 * analysis has already refused a unit that does not fit the point. */
static double *si_samples(const vb_signal *sig, size_t c, const vb_route_point *p)
{
    double k = 1, kp = 1;
    if (!cli_is_accel(sig->unit, &k) && !cli_is_velocity(sig->unit, &k)) {
        k = strcmp(sig->unit, "mV") == 0 ? 1e-3 : 1.0;
        k /= p->sensitivity;
        if (cli_is_accel(p->units, &kp) || cli_is_velocity(p->units, &kp)) k *= kp;
    }
    double *x = vb_malloc(sig->n_samples * sizeof *x + 1);
    if (!x) return NULL;
    const double *y = vb_signal_channel(sig, c);
    for (size_t i = 0; i < sig->n_samples; i++)
        x[i] = y[i] * k;
    return x;
}

/* What one add needs besides the store. */
typedef struct add_args {
    const char *path, *machine, *point, *taken;
    double rpm;
    int keep_raw;
    const char *channel;
} add_args;

static int analyse_and_store(vb_store *s, const vb_route_machine *m, const vb_route_point *p,
                             const add_args *a, const char *sha, int *stored, long long *id,
                             vb_error *err)
{
    vb_signal_read_opts ro = vb_signal_read_opts_default();
    ro.channel = a->channel ? a->channel : p->channel;
    vb_signal *sig = NULL;
    int st = vb_signal_read(a->path, &ro, &sig, err);
    if (st) return st;
    if (sig->n_channels > 1)
        cli_warn("store: '%s' has %zu channels: the first, '%s', is taken (name one with "
                 "'channel:' on the route or --channel)",
                 a->path, sig->n_channels, sig->names[0]);
    vb_measure r;
    memset(&r, 0, sizeof r);
    if ((st = vb_measure_analyze(sig, 0, m, p, a->rpm, &r, err))) {
        vb_signal_free(sig);
        return st;
    }
    double *x = a->keep_raw ? si_samples(sig, 0, p) : NULL;
    if (a->keep_raw && !x) st = vb_error_set(err, VB_ENOMEM, "out of memory");
    vb_store_entry e = {a->machine, a->point, a->taken, a->rpm, a->path, "", a->keep_raw, x, &r};
    memcpy(e.sha256, sha, 65);
    if (!st) st = vb_store_add(s, &e, stored, id, err);
    free(x);
    vb_measure_free(&r);
    vb_signal_free(sig);
    return st;
}

/* The names of the route's machines, or of machine m's points, into buf. */
static void route_names(const vb_route *route, const vb_route_machine *m, char *buf, size_t n)
{
    size_t used = 0, k = m ? m->n_points : route->n_machines;
    buf[0] = '\0';
    for (size_t i = 0; i < k && used + 1 < n; i++) {
        int w = snprintf(buf + used, n - used, "%s%s", i ? ", " : "",
                         m ? m->points[i].name : route->machines[i].name);
        used += w > 0 && (size_t)w < n - used ? (size_t)w : n - used - 1;
    }
}

/* Look up, hash, analyse, store one file. VB_OK with *stored 0 for a
 * duplicate. err names the file. */
static int add_file(vb_store *s, const char *db, const vb_route *route, const add_args *a,
                    int *stored, long long *id, vb_error *err)
{
    *stored = 0;
    *id = 0;
    const vb_route_machine *m = vb_route_find_machine(route, a->machine);
    const vb_route_point *p = m ? vb_route_find_point(m, a->point) : NULL;
    int st = VB_OK;
    long long t;
    char sha[65], names[256];
    if (!m || !p) {
        route_names(route, m, names, sizeof names);
        if (!m)
            st = vb_error_set(err, VB_EINVAL,
                              "machine '%s' is not on the route of store '%s' (machines: %s)",
                              a->machine, db, names[0] ? names : "none");
        else
            st = vb_error_set(err, VB_EINVAL,
                              "point '%s' is not on machine '%s' of store '%s' (points: %s)",
                              a->point, a->machine, db, names[0] ? names : "none");
        vb_error_locate(err, NULL, 0, 0, m ? "point" : "machine");
    } else if (vb_time_parse(a->taken, &t, NULL, err)) {
        st = VB_EINVAL;
        vb_error_locate(err, NULL, 0, 0, "taken");
    }
    if (!st) st = vb_sha256_file(a->path, sha, err);
    if (!st) st = vb_store_find_sha256(s, sha, id, err); /* known: no analysis */
    if (!st && !*id) st = analyse_and_store(s, m, p, a, sha, stored, id, err);
    if (st && !err->file[0]) vb_error_locate(err, a->path, 0, 0, NULL); /* keeps the key */
    return st;
}

/* Open the store for writing and get its route; an exit status on failure. */
static int open_store(const char *db, vb_store **s, vb_route **route)
{
    vb_error err;
    vb_error_clear(&err);
    *route = NULL;
    if (vb_store_open(db, 0, s, &err)) return cli_report(&err);
    if (vb_store_route(*s, route, &err)) {
        vb_store_close(*s);
        *s = NULL;
        if (!err.file[0]) vb_error_locate(&err, db, 0, 0, NULL);
        return cli_report(&err);
    }
    return 0;
}

/* ---- init ------------------------------------------------------------------ */

static const cli_option init_options[] = {
    {"route", CLI_STRING, &opt.route, "ROUTE", NULL,
     "the route file (machines, points, bearings, limits; docs/route.md)"},
};

static int read_whole(const char *path, char **text, size_t *len, vb_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        vb_error_set(err, VB_EIO, "cannot open '%s': %s", path, strerror(errno));
        return VB_EIO;
    }
    size_t cap = 4096, n = 0;
    char *b = vb_malloc(cap);
    size_t got;
    while (b && (got = fread(b + n, 1, cap - n - 1, f)) > 0) {
        n += got;
        if (cap - n - 1 == 0) {
            char *nb = vb_realloc(b, cap * 2);
            if (!nb) free(b);
            b = nb;
            cap *= 2;
        }
    }
    int bad = ferror(f);
    fclose(f);
    if (!b) return vb_error_set(err, VB_ENOMEM, "out of memory");
    if (bad) {
        free(b);
        return vb_error_set(err, VB_EIO, "cannot read '%s'", path);
    }
    b[n] = '\0';
    *text = b;
    *len = n;
    return VB_OK;
}

static int run_init(int argc, char **argv);
static const cli_command cmd_store_init = {
    .name = "store init",
    .run = run_init,
    .summary = "create a measurement store holding a route",
    .usage = "DB --route ROUTE",
    .details = "DB must not exist. The route file's text is kept in the store, so the\n"
               "store is self-contained; the route cannot be changed afterwards.",
    .options = init_options,
    .n_options = sizeof init_options / sizeof init_options[0],
};

static int run_init(int argc, char **argv)
{
    opt_reset();
    const char *pos[1];
    size_t npos;
    int s = cli_parse(&cmd_store_init, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "store init: give the store file DB");
    if (!opt.route) return cli_fail(2, "store init: give --route ROUTE");
    vb_error err;
    vb_error_clear(&err);
    char *text = NULL;
    size_t len = 0;
    vb_route *route = NULL;
    if ((s = read_whole(opt.route, &text, &len, &err)) == VB_OK)
        s = vb_route_parse(text, len, opt.route, &route, &err);
    if (!s) s = vb_store_create(pos[0], text, len, opt.route, &err);
    size_t np = 0;
    for (size_t i = 0; !s && i < route->n_machines; i++)
        np += route->machines[i].n_points;
    if (!s)
        printf("store '%s': %zu machines, %zu points from route '%s'\n", pos[0], route->n_machines,
               np, opt.route);
    vb_route_free(route);
    free(text);
    return s ? cli_report(&err) : 0;
}

/* ---- add -------------------------------------------------------------------- */

static const cli_option add_options[] = {
    {"machine", CLI_STRING, &opt.machine, "M", NULL, "machine name on the route"},
    {"point", CLI_STRING, &opt.point, "P", NULL, "measurement point of the machine"},
    {"taken", CLI_STRING, &opt.taken, "TIME", NULL,
     "when it was measured, ISO 8601: 2026-03-15T10:00:00 (or 10-00-00; a date alone is "
     "midnight)"},
    OPT_RPM,
    OPT_KEEP,
    OPT_CHANNEL,
};

static int run_add(int argc, char **argv);
static const cli_command cmd_store_add = {
    .name = "store add",
    .run = run_add,
    .summary = "analyse one measurement and store it",
    .usage = "DB SIGNAL --machine M --point P --taken TIME [options]",
    .details = "The same file (by the SHA-256 of its bytes) is stored once: adding it again\n"
               "prints a note and exits 0 without a new row. The whole measurement is one\n"
               "transaction: it is stored completely or not at all.",
    .options = add_options,
    .n_options = sizeof add_options / sizeof add_options[0],
};

static int run_add(int argc, char **argv)
{
    opt_reset();
    const char *pos[2];
    size_t npos;
    int s = cli_parse(&cmd_store_add, argc, argv, pos, 2, &npos);
    if (s >= 0) return s;
    if (npos != 2) return cli_fail(2, "store add: give the store DB and the SIGNAL file");
    if (!opt.machine || !opt.point) return cli_fail(2, "store add: give --machine M and --point P");
    if (!opt.taken)
        return cli_fail(2, "store add: give --taken TIME (when the measurement was taken, "
                           "e.g. 2026-03-15T10:00:00)");
    if (opt.rpm < 0) return cli_fail(2, "store add: --rpm must be positive");
    vb_store *st;
    vb_route *route;
    if ((s = open_store(pos[0], &st, &route))) return s;
    add_args a = {pos[1],     opt.machine, opt.point,
                  opt.taken,  opt.rpm,     strcmp(opt.keep, "raw") == 0,
                  opt.channel};
    vb_error err;
    vb_error_clear(&err);
    int stored;
    long long id;
    s = add_file(st, pos[0], route, &a, &stored, &id, &err);
    vb_route_free(route);
    vb_store_close(st);
    if (s) return cli_report(&err);
    if (stored)
        printf("stored '%s' as measurement %lld\n", pos[1], id);
    else
        fprintf(stderr,
                "vibra: note: '%s' is already stored as measurement %lld; not stored "
                "again\n",
                pos[1], id);
    return 0;
}

/* ---- import ----------------------------------------------------------------- */

/* The fields a pattern may hold. */
enum { F_MACHINE, F_POINT, F_TAKEN, N_FIELDS };
static const char *const field_names[N_FIELDS] = {"machine", "point", "taken"};

/* Check a pattern: literal text and {machine}, {point}, {taken}, each at most
 * once, two fields never side by side. Returns 0 or 2 after printing. */
static int pattern_check(const char *pat, int seen[N_FIELDS])
{
    memset(seen, 0, N_FIELDS * sizeof seen[0]);
    int prev_field = 0;
    for (const char *c = pat; *c; c++) {
        if (*c == '}') return cli_fail(2, "store import: --pattern: a '}' without its '{'");
        if (*c != '{') {
            prev_field = 0;
            continue;
        }
        const char *e = strchr(c, '}');
        if (!e) return cli_fail(2, "store import: --pattern: a '{' without its '}'");
        int f = -1;
        for (int i = 0; i < N_FIELDS; i++)
            if ((size_t)(e - c - 1) == strlen(field_names[i]) &&
                strncmp(c + 1, field_names[i], (size_t)(e - c - 1)) == 0)
                f = i;
        if (f < 0)
            return cli_fail(2,
                            "store import: --pattern: unknown field '%.*s' (fields: {machine}, "
                            "{point}, {taken})",
                            (int)(e - c + 1), c);
        if (seen[f])
            return cli_fail(2, "store import: --pattern: {%s} appears twice", field_names[f]);
        if (prev_field)
            return cli_fail(2, "store import: --pattern: two fields side by side cannot be told "
                               "apart; put text between them");
        seen[f] = 1;
        prev_field = 1;
        c = e;
    }
    return 0;
}

/* Match a relative path against the pattern: a field takes one or more
 * characters other than '/', the shortest that lets the rest match. On a
 * match the fields' text is copied into val[f] (each of n bytes). */
static int pattern_match(const char *pat, const char *path, char val[N_FIELDS][256], size_t n)
{
    if (!*pat) return !*path;
    if (*pat != '{') return *pat == *path && pattern_match(pat + 1, path + 1, val, n);
    const char *e = strchr(pat, '}');
    int f = 0;
    while (f < N_FIELDS && strncmp(pat + 1, field_names[f], strlen(field_names[f])) != 0)
        f++;
    for (size_t len = 1; path[len - 1] && path[len - 1] != '/'; len++) {
        if (len >= n) return 0;
        if (pattern_match(e + 1, path + len, val, n)) {
            memcpy(val[f], path, len);
            val[f][len] = '\0';
            return 1;
        }
    }
    return 0;
}

/* The regular files under dir (relative paths, hidden names skipped), sorted. */
typedef struct file_list {
    char **path;
    size_t n, cap;
} file_list;

static int list_add(file_list *l, const char *rel)
{
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 64;
        char **p = vb_realloc_array(l->path, cap, sizeof *p);
        if (!p) return VB_ENOMEM;
        l->path = p, l->cap = cap;
    }
    char *c = vb_malloc(strlen(rel) + 1);
    if (!c) return VB_ENOMEM;
    strcpy(c, rel);
    l->path[l->n++] = c;
    return VB_OK;
}

static int walk(const char *root, const char *rel, file_list *l, vb_error *err)
{
    char dir[4096];
    snprintf(dir, sizeof dir, "%s%s%s", root, rel[0] ? "/" : "", rel);
    DIR *d = opendir(dir);
    if (!d) return vb_error_set(err, VB_EIO, "cannot read folder '%s': %s", dir, strerror(errno));
    int st = VB_OK;
    struct dirent *de;
    while (!st && (de = readdir(d))) {
        if (de->d_name[0] == '.') continue;
        char sub[4096], full[4096 + 256];
        snprintf(sub, sizeof sub, "%s%s%s", rel, rel[0] ? "/" : "", de->d_name);
        snprintf(full, sizeof full, "%s/%s", root, sub);
        struct stat sb;
        if (lstat(full, &sb) != 0) continue;
        if (S_ISLNK(sb.st_mode) && (stat(full, &sb) != 0 || S_ISDIR(sb.st_mode)))
            continue; /* links to files are followed, to folders not (no loops) */
        if (S_ISDIR(sb.st_mode))
            st = walk(root, sub, l, err);
        else if (S_ISREG(sb.st_mode) && list_add(l, sub))
            st = vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    closedir(d);
    return st;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static void list_free(file_list *l)
{
    for (size_t i = 0; i < l->n; i++)
        free(l->path[i]);
    free(l->path);
}

static const cli_option import_options[] = {
    {"pattern", CLI_STRING, &opt.pattern, "PATTERN", NULL,
     "file names relative to FOLDER with fields {machine}, {point}, {taken}, e.g. "
     "'{machine}/{point}/{taken}.csv' (default)"},
    {"machine", CLI_STRING, &opt.machine, "M", NULL,
     "the machine when the pattern has no "
     "{machine}"},
    {"point", CLI_STRING, &opt.point, "P", NULL, "the point when the pattern has no {point}"},
    OPT_RPM,
    OPT_KEEP,
    OPT_CHANNEL,
};

static int run_import(int argc, char **argv);
static const cli_command cmd_store_import = {
    .name = "store import",
    .run = run_import,
    .summary = "analyse and store every measurement file of a folder",
    .usage = "DB FOLDER [--pattern PATTERN] [options]",
    .details = "Files are taken in sorted order; each one is its own transaction. {taken}\n"
               "is an ISO 8601 time stamp, with '-' for ':' as file names need\n"
               "(2026-03-15T10-00-00). Files that do not match the pattern are skipped and\n"
               "counted. Files already stored (same bytes) are counted as duplicates. A\n"
               "file refused (machine or point not on the route, bad time stamp, units\n"
               "that do not fit the point, unreadable) is reported and the others are\n"
               "still stored; the exit status is then 2 (3 when a file could not be read).",
    .options = import_options,
    .n_options = sizeof import_options / sizeof import_options[0],
};

static void import_one(vb_store *s, const char *db, const vb_route *route, const char *folder,
                       const char *rel, tally *t)
{
    char val[N_FIELDS][256];
    if (!pattern_match(opt.pattern, rel, val, sizeof val[0])) {
        t->skipped++;
        return;
    }
    char path[4096 + 256];
    snprintf(path, sizeof path, "%s/%s", folder, rel);
    int seen[N_FIELDS];
    pattern_check(opt.pattern, seen);
    add_args a = {path,
                  seen[F_MACHINE] ? val[F_MACHINE] : opt.machine,
                  seen[F_POINT] ? val[F_POINT] : opt.point,
                  val[F_TAKEN],
                  opt.rpm,
                  strcmp(opt.keep, "raw") == 0,
                  opt.channel};
    vb_error err;
    vb_error_clear(&err);
    int stored;
    long long id;
    int st = add_file(s, db, route, &a, &stored, &id, &err);
    if (st) {
        int code = cli_report(&err);
        t->refused++;
        if (code > t->worst) t->worst = code;
    } else if (stored) {
        t->added++;
    } else {
        t->duplicates++;
    }
}

static int run_import(int argc, char **argv)
{
    opt_reset();
    opt.pattern = "{machine}/{point}/{taken}.csv";
    const char *pos[2];
    size_t npos;
    int s = cli_parse(&cmd_store_import, argc, argv, pos, 2, &npos);
    if (s >= 0) return s;
    if (npos != 2) return cli_fail(2, "store import: give the store DB and the FOLDER");
    int seen[N_FIELDS];
    if ((s = pattern_check(opt.pattern, seen))) return s;
    if (!seen[F_TAKEN])
        return cli_fail(2, "store import: --pattern needs {taken}: each file's time stamp "
                           "comes from its name");
    if ((!seen[F_MACHINE] && !opt.machine) || (!seen[F_POINT] && !opt.point))
        return cli_fail(2, "store import: --pattern has no {%s}: give --%s",
                        seen[F_MACHINE] ? "point" : "machine",
                        seen[F_MACHINE] ? "point" : "machine");
    if (opt.rpm < 0) return cli_fail(2, "store import: --rpm must be positive");
    vb_error err;
    vb_error_clear(&err);
    file_list l = {NULL, 0, 0};
    if (walk(pos[1], "", &l, &err)) {
        list_free(&l);
        return cli_report(&err);
    }
    qsort(l.path, l.n, sizeof l.path[0], by_name);
    vb_store *st;
    vb_route *route;
    if ((s = open_store(pos[0], &st, &route))) {
        list_free(&l);
        return s;
    }
    tally t = {0, 0, 0, 0, 0};
    cli_progress pr;
    cli_progress_begin(&pr, "store import", (double)l.n, "files");
    for (size_t i = 0; i < l.n; i++) {
        import_one(st, pos[0], route, pos[1], l.path[i], &t);
        cli_progress_update(&pr, (double)(i + 1));
    }
    cli_progress_end(&pr);
    printf("import '%s': %ld added, %ld duplicates (already stored), %ld refused, %ld skipped "
           "(not matching '%s')\n",
           pos[1], t.added, t.duplicates, t.refused, t.skipped, opt.pattern);
    vb_route_free(route);
    vb_store_close(st);
    list_free(&l);
    return t.worst;
}

/* ---- check and backup -------------------------------------------------------- */

static int run_check(int argc, char **argv);
static const cli_command cmd_store_check = {
    .name = "store check",
    .run = run_check,
    .summary = "check a store: integrity, foreign keys, schema version",
    .usage = "DB",
    .details = "Opens the store for writing, so an older schema is migrated first.\n"
               "Exit 0 when clean, 2 with the first problem otherwise.",
    .options = NULL,
    .n_options = 0,
};

static int run_check(int argc, char **argv)
{
    const char *pos[1];
    size_t npos;
    int s = cli_parse(&cmd_store_check, argc, argv, pos, 1, &npos);
    if (s >= 0) return s;
    if (npos != 1) return cli_fail(2, "store check: give the store DB");
    vb_error err;
    vb_error_clear(&err);
    vb_store *st;
    if (vb_store_open(pos[0], 0, &st, &err)) return cli_report(&err);
    s = vb_store_check(st, &err);
    if (!s) printf("store '%s': schema version %d: ok\n", pos[0], vb_store_schema_version(st));
    vb_store_close(st);
    return s ? cli_report(&err) : 0;
}

static int run_backup(int argc, char **argv);
static const cli_command cmd_store_backup = {
    .name = "store backup",
    .run = run_backup,
    .summary = "copy a store while it is in use (SQLite's online backup)",
    .usage = "DB FILE",
    .details = "FILE must not exist; it appears only once the copy is complete.",
    .options = NULL,
    .n_options = 0,
};

static int run_backup(int argc, char **argv)
{
    const char *pos[2];
    size_t npos;
    int s = cli_parse(&cmd_store_backup, argc, argv, pos, 2, &npos);
    if (s >= 0) return s;
    if (npos != 2) return cli_fail(2, "store backup: give the store DB and the new FILE");
    vb_error err;
    vb_error_clear(&err);
    vb_store *st;
    if (vb_store_open(pos[0], VB_STORE_READ_ONLY, &st, &err)) return cli_report(&err);
    s = vb_store_backup(st, pos[1], &err);
    vb_store_close(st);
    if (s) return cli_report(&err);
    printf("store '%s' copied to '%s'\n", pos[0], pos[1]);
    return 0;
}

/* ---- the command -------------------------------------------------------------- */

static const cli_command *const subs[] = {&cmd_store_init, &cmd_store_add, &cmd_store_import,
                                          &cmd_store_check, &cmd_store_backup};
#define N_SUBS (sizeof subs / sizeof subs[0])

static int run(int argc, char **argv)
{
    if (argc < 2) return cli_fail(2, "store: give a subcommand (see 'vibra store --help')");
    const char *a = argv[1];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
        cli_print_help(stdout, &cmd_store);
        printf("\nsubcommands:\n");
        for (size_t i = 0; i < N_SUBS; i++)
            printf("  vibra %s %s\n      %s\n", subs[i]->name, subs[i]->usage, subs[i]->summary);
        return 0;
    }
    for (size_t i = 0; i < N_SUBS; i++)
        if (strcmp(a, subs[i]->name + strlen("store ")) == 0)
            return subs[i]->run(argc - 1, argv + 1);
    return cli_fail(2, "store: unknown subcommand '%s' (init, add, import, check, backup)", a);
}

const cli_command cmd_store = {
    .name = "store",
    .run = run,
    .summary = "the measurement store: init, add, import, check, backup",
    .usage = "SUBCOMMAND [args]",
    .details = "A route's measurements in one SQLite file (docs/store.md):\n"
               "  init DB --route ROUTE\n"
               "  add DB SIGNAL --machine M --point P --taken TIME\n"
               "  import DB FOLDER --pattern '{machine}/{point}/{taken}.csv'\n"
               "  check DB\n"
               "  backup DB FILE\n"
               "'vibra store SUBCOMMAND --help' shows a subcommand's options.",
    .options = NULL,
    .n_options = 0,
};
