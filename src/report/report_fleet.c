/*
 * report_fleet.c: the fleet report of a measurement store
 * (vibra/report/report_fleet.h): the state of every point, the alarms with
 * their projections, and per machine the trends, the latest spectrum beside
 * the baseline spectrum and the findings with their first appearance.
 *
 * Everything comes from the store's own answers: the points and spectra and
 * findings from vibra/store/query.h, the trends, alarm states and projections
 * from vibra/store/trend.h, so the page shows what `vibra trend` and
 * `vibra alarms` say, by construction. Cells are formatted here (4
 * significant digits, the unit in the column header).
 */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_fleet_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/report/report_fleet.h"

#define CELL       160
#define MAX_TRENDS 4 /* panels per point: velocity_rms and up to 3 quantities in alarm */

typedef struct fleet {
    vb_store *s;
    vb_store_point_info *pts;
    size_t np;
    vb_alarm *alarms;
    size_t na;
    vb_trend *velocity; /* per point; n = 0 when it has none */
} fleet;

/* A table of n_rows x n_cols CELL-byte strings with a state per cell. */
typedef struct grid {
    size_t rows, cols;
    char *text;
    const char **cells;
    vb_report_state *states;
} grid;

static int grid_init(grid *g, size_t rows, size_t cols, vb_error *err)
{
    size_t n = rows * cols > 0 ? rows * cols : 1;
    g->rows = rows, g->cols = cols;
    g->text = vb_calloc(n, CELL);
    g->cells = vb_calloc(n, sizeof *g->cells);
    g->states = vb_calloc(n, sizeof *g->states);
    if (!g->text || !g->cells || !g->states) {
        free(g->text), free(g->cells), free(g->states);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    for (size_t i = 0; i < n; i++)
        g->cells[i] = g->text + i * CELL;
    return VB_OK;
}

static char *cell(grid *g, size_t r, size_t c)
{
    return g->text + (r * g->cols + c) * CELL;
}

/* Add the grid as a table and free it. */
static int grid_add(vb_report *rep, grid *g, const char *caption, const char *const *header,
                    const int *numeric, vb_error *err)
{
    vb_report_table t = {caption, g->cols, g->rows, header, g->cells, numeric};
    int st = vb_report_table_states(rep, &t, g->states, err);
    free(g->text), free(g->cells), free(g->states);
    return st;
}

static void stamp(char *buf, size_t n, long long s)
{
    char t[20];
    vb_time_format(s, t);
    snprintf(buf, n, "%s", t);
}

static vb_report_state zone_state(char zone)
{
    return zone == 'A'   ? VB_REPORT_STATE_GOOD
           : zone == 'B' ? VB_REPORT_STATE_FAIR
           : zone == 'C' ? VB_REPORT_STATE_ALERT
           : zone == 'D' ? VB_REPORT_STATE_DANGER
                         : VB_REPORT_STATE_NONE;
}

static const char *state_name(vb_alarm_state st)
{
    return st == VB_ALARM_DANGER ? "danger" : st == VB_ALARM_ALERT ? "alert" : "ok";
}

static const char *rule_name(unsigned by)
{
    return by == (VB_ALARM_BY_ABSOLUTE | VB_ALARM_BY_BASELINE) ? "absolute and baseline"
           : by & VB_ALARM_BY_ABSOLUTE                         ? "absolute"
           : by & VB_ALARM_BY_BASELINE                         ? "baseline"
                                                               : "";
}

static int same_point(const vb_alarm *a, const vb_store_point_info *p)
{
    return strcmp(a->machine, p->machine) == 0 && strcmp(a->point, p->point) == 0;
}

/* ---- section Points ----------------------------------------------------- */

static void point_row(const fleet *f, size_t i, grid *g)
{
    const vb_store_point_info *p = &f->pts[i];
    const vb_trend *v = &f->velocity[i];
    snprintf(cell(g, i, 0), CELL, "%s", p->machine);
    snprintf(cell(g, i, 1), CELL, "%s", p->point);
    snprintf(cell(g, i, 2), CELL, "%zu", p->n_measurements);
    if (!p->latest_id) {
        snprintf(cell(g, i, 3), CELL, "none yet");
        return;
    }
    stamp(cell(g, i, 3), CELL, p->latest_s);
    if (v->n) snprintf(cell(g, i, 4), CELL, "%.3g", v->samples[v->n - 1].value);
    snprintf(cell(g, i, 5), CELL, "%s", p->latest_zone ? (char[2]){p->latest_zone, 0} : "-");
    g->states[i * g->cols + 5] = zone_state(p->latest_zone);
    const vb_alarm *worst = NULL;
    size_t more = 0;
    for (size_t k = 0; k < f->na; k++)
        if (same_point(&f->alarms[k], p)) {
            if (!worst)
                worst = &f->alarms[k];
            else
                more++;
        }
    if (!worst) {
        snprintf(cell(g, i, 6), CELL, "ok");
        g->states[i * g->cols + 6] = VB_REPORT_STATE_GOOD;
        return;
    }
    if (more)
        snprintf(cell(g, i, 6), CELL, "%s: %s (+%zu more)", state_name(worst->state),
                 worst->quantity, more);
    else
        snprintf(cell(g, i, 6), CELL, "%s: %s", state_name(worst->state), worst->quantity);
    g->states[i * g->cols + 6] =
        worst->state == VB_ALARM_DANGER ? VB_REPORT_STATE_DANGER : VB_REPORT_STATE_ALERT;
    stamp(cell(g, i, 7), CELL, worst->since_s);
}

static int points_section(vb_report *rep, const fleet *f, vb_error *err)
{
    static const char *const header[] = {
        "machine",  "point", "measurements", "latest", "velocity (mm/s rms)",
        "ISO zone", "alarm", "alarm since"};
    static const int numeric[] = {0, 0, 1, 0, 1, 0, 0, 0};
    int st = vb_report_section(rep, "Points", err);
    if (!st)
        st = vb_report_paragraph(
            rep,
            "The state of every point at its latest measurement. ISO zone: the overall velocity "
            "(10-1000 Hz) against ISO 10816-3 for the machine's group and foundation (A green, "
            "B light green, C amber, D red). Alarm: the worst quantity of the point by the ratio "
            "of its latest value to its danger limit, with the date the alarm first held (the "
            "first measurement of its latest unbroken run at or above alert).",
            err);
    grid g;
    if (!st) st = grid_init(&g, f->np, 8, err);
    if (st) return st;
    for (size_t i = 0; i < f->np; i++)
        point_row(f, i, &g);
    return grid_add(rep, &g, "Points and their state", header, numeric, err);
}

/* ---- section Alarms ----------------------------------------------------- */

/* The quantity cell (with the trend's unit) and the projection cell of an alarm. */
static int trend_cells(vb_store *s, const vb_alarm *a, char *quantity, char *projection,
                       vb_error *err)
{
    vb_trend t;
    int st = vb_trend_query(s, a->machine, a->point, a->quantity, LLONG_MIN, &t, err);
    if (st) return st;
    snprintf(quantity, CELL, "%s (%s)", a->quantity, t.unit ? t.unit : "");
    const vb_trend_projection *p = &t.projection;
    if (a->state == VB_ALARM_DANGER) {
        snprintf(projection, CELL, "reached");
    } else if (!p->valid) {
        snprintf(projection, CELL, "no projection (not rising)");
    } else {
        char d[20], e[20], l[20];
        vb_time_format(p->danger_s, d);
        vb_time_format(p->danger_early_s, e);
        if (p->danger_late_s == LLONG_MAX)
            snprintf(l, sizeof l, "open");
        else
            vb_time_format(p->danger_late_s, l);
        snprintf(projection, CELL, "%.10s (90 %%: %.10s to %.10s; %zu points)", d, e, l, p->n_fit);
    }
    vb_trend_free(&t);
    return VB_OK;
}

static int alarm_rows(vb_store *s, const vb_alarm *a, size_t n, grid *g, vb_error *err)
{
    int st = VB_OK;
    for (size_t i = 0; !st && i < n; i++) {
        snprintf(cell(g, i, 0), CELL, "%s", a[i].machine);
        snprintf(cell(g, i, 1), CELL, "%s", a[i].point);
        snprintf(cell(g, i, 3), CELL, "%s", state_name(a[i].state));
        g->states[i * g->cols + 3] =
            a[i].state == VB_ALARM_DANGER ? VB_REPORT_STATE_DANGER : VB_REPORT_STATE_ALERT;
        snprintf(cell(g, i, 4), CELL, "%.4g", a[i].value);
        snprintf(cell(g, i, 5), CELL, "%.4g", a[i].danger);
        snprintf(cell(g, i, 6), CELL, "%.3f", a[i].ratio);
        snprintf(cell(g, i, 7), CELL, "%s", rule_name(a[i].by));
        stamp(cell(g, i, 8), CELL, a[i].since_s);
        st = trend_cells(s, &a[i], cell(g, i, 2), cell(g, i, 9), err);
    }
    return st;
}

static int alarms_section(vb_report *rep, const fleet *f, vb_error *err)
{
    static const char *const header[] = {"machine", "point",           "quantity (unit)", "state",
                                         "latest",  "danger",          "latest/danger",   "rule",
                                         "since",   "danger projected"};
    static const int numeric[] = {0, 0, 0, 0, 1, 1, 1, 0, 0, 0};
    int st = vb_report_section(rep, "Alarms", err);
    if (st) return st;
    if (f->na == 0) return vb_report_paragraph(rep, "No point is in alert or danger.", err);
    st = vb_report_paragraph(
        rep,
        "Points in alert or danger at their latest measurement, worst first. Absolute rule: the "
        "route's limit, or the ISO 10816-3 zone boundaries for the overall velocity (alert at "
        "B/C, danger at C/D); baseline rule: a factor times the median of the point's first "
        "measurements. Danger projected: where a straight line through the latest measurements "
        "reaches the danger level, with the interval from the slope's 90 % confidence "
        "interval; an estimate that assumes linear growth, not a prediction of failure.",
        err);
    grid g;
    if (!st) st = grid_init(&g, f->na, 10, err);
    if (st) return st;
    st = alarm_rows(f->s, f->alarms, f->na, &g, err);
    if (st) {
        free(g.text), free(g.cells), free(g.states);
        return st;
    }
    return grid_add(rep, &g, "Alarms, worst first", header, numeric, err);
}

/* ---- machine sections --------------------------------------------------- */

static int findings_table(vb_report *rep, vb_store *s, const vb_store_point_info *p, vb_error *err)
{
    vb_store_finding_info *fi = NULL;
    size_t n = 0;
    int st = vb_store_findings(s, p->point_id, &fi, &n, err);
    if (st) return st;
    if (n == 0) {
        vb_store_findings_free(fi);
        return vb_report_paragraph(rep, "No finding in any measurement of this point.", err);
    }
    static const char *const header[] = {"finding",        "first found",  "in the latest",
                                         "unbroken since", "measurements", "latest amplitude",
                                         "latest evidence"};
    static const int numeric[] = {0, 0, 0, 0, 1, 1, 0};
    grid g;
    if ((st = grid_init(&g, n, 7, err))) {
        vb_store_findings_free(fi);
        return st;
    }
    for (size_t i = 0; i < n; i++) {
        snprintf(cell(&g, i, 0), CELL, "%s", fi[i].fault);
        stamp(cell(&g, i, 1), CELL, fi[i].first_s);
        snprintf(cell(&g, i, 2), CELL, "%s", fi[i].in_latest ? "yes" : "no");
        if (fi[i].in_latest) stamp(cell(&g, i, 3), CELL, fi[i].since_s);
        snprintf(cell(&g, i, 4), CELL, "%zu", fi[i].n_measurements);
        snprintf(cell(&g, i, 5), CELL, "%.4g %s", fi[i].amplitude, fi[i].unit);
        snprintf(cell(&g, i, 6), CELL, "%s", fi[i].evidence);
    }
    vb_store_findings_free(fi);
    char cap[200];
    snprintf(cap, sizeof cap, "Findings at %s %s, those of the latest measurement first",
             p->machine, p->point);
    return grid_add(rep, &g, cap, header, numeric, err);
}

static int spectra_figure(vb_report *rep, vb_store *s, const vb_store_point_info *p,
                          size_t baseline_count, vb_error *err)
{
    vb_store_spectrum latest, base;
    vb_error e2;
    if (vb_store_spectrum_get(s, p->latest_id, &latest, &e2))
        return vb_report_paragraph(rep, "The latest measurement has no stored spectrum.", err);
    int st =
        vb_store_baseline_spectrum(s, p->point_id, baseline_count ? baseline_count : 1, &base, err);
    char label[64], cap[300];
    stamp(label, sizeof label, p->latest_s);
    snprintf(cap, sizeof cap,
             "Velocity spectrum of %s %s: the latest measurement (%s) over the baseline, the "
             "line-by-line median of the first %zu measurements' spectra; mm/s rms per line, up "
             "to 1000 Hz.",
             p->machine, p->point, label, base.n_used);
    if (!st) st = fleet_spectrum_figure(rep, &latest, &base, label, cap, err);
    vb_store_spectrum_free(&latest);
    vb_store_spectrum_free(&base);
    return st;
}

/* velocity_rms and the quantities of the point in alarm (worst first). */
static int point_trends(vb_report *rep, const fleet *f, size_t i, vb_error *err)
{
    const vb_store_point_info *p = &f->pts[i];
    vb_trend t[MAX_TRENDS];
    size_t n = 0;
    int st = VB_OK;
    if (f->velocity[i].n) t[n++] = f->velocity[i];
    for (size_t k = 0; !st && k < f->na && n < MAX_TRENDS; k++) {
        const vb_alarm *a = &f->alarms[k];
        if (!same_point(a, p) || strcmp(a->quantity, "velocity_rms") == 0) continue;
        st = vb_trend_query(f->s, p->machine, p->point, a->quantity, LLONG_MIN, &t[n], err);
        if (!st) n++;
    }
    char cap[300];
    snprintf(cap, sizeof cap,
             "Trends at %s %s, one dot per measurement: the overall velocity%s; behind them "
             "the ISO 10816-3 zones (for a machine with a group), the route limits, the "
             "baseline median with its alert and danger levels dashed, and the projection "
             "where the trend rises.",
             p->machine, p->point, n > 1 ? " and the quantities in alarm" : "");
    if (!st) st = fleet_trend_figure(rep, t, n, cap, err);
    for (size_t k = f->velocity[i].n ? 1 : 0; k < n; k++)
        vb_trend_free(&t[k]);
    return st;
}

static int point_part(vb_report *rep, const fleet *f, size_t i, vb_error *err)
{
    const vb_store_point_info *p = &f->pts[i];
    char text[400], a[20] = "", b[20] = "";
    if (p->latest_id) stamp(a, sizeof a, p->first_s), stamp(b, sizeof b, p->latest_s);
    snprintf(text, sizeof text, "Point %s: %s%s%s%s%s; %zu measurement%s%s%s%s%s.", p->point,
             p->location, p->location[0] ? ", " : "", p->direction,
             p->bearing[0] ? ", bearing " : "", p->bearing, p->n_measurements,
             p->n_measurements == 1 ? "" : "s", p->latest_id ? " from " : "", a,
             p->latest_id ? " to " : "", b);
    int st = vb_report_paragraph(rep, text, err);
    if (st || !p->latest_id) return st;
    size_t count = f->velocity[i].limits.baseline_count;
    if ((st = point_trends(rep, f, i, err)) || (st = spectra_figure(rep, f->s, p, count, err)))
        return st;
    return findings_table(rep, f->s, p, err);
}

static int machine_section(vb_report *rep, const fleet *f, size_t first, size_t end, vb_error *err)
{
    const vb_store_point_info *p = &f->pts[first];
    char heading[100], v[4][CELL];
    snprintf(heading, sizeof heading, "Machine %s", p->machine);
    snprintf(v[0], CELL, "%s", p->machine_type[0] ? p->machine_type : "-");
    if (p->rpm > 0)
        snprintf(v[1], CELL, "%.6g rpm (%.5g Hz)", p->rpm, p->rpm / 60);
    else
        snprintf(v[1], CELL, "per measurement");
    if (p->iso_group)
        snprintf(v[2], CELL, "group %d, %s foundation", p->iso_group, p->foundation);
    else
        snprintf(v[2], CELL, "none (no group on the route)");
    snprintf(v[3], CELL, "%zu", end - first);
    const char *keys[] = {"type", "running speed", "ISO 10816-3", "points"};
    const char *vals[] = {v[0], v[1], v[2], v[3]};
    int st = vb_report_section(rep, heading, err);
    if (!st) st = vb_report_facts(rep, 4, keys, vals, err);
    for (size_t i = first; !st && i < end; i++)
        st = point_part(rep, f, i, err);
    return st;
}

static int machine_sections(vb_report *rep, const fleet *f, vb_error *err)
{
    int st = VB_OK;
    for (size_t i = 0; !st && i < f->np;) {
        size_t j = i + 1;
        while (j < f->np && strcmp(f->pts[j].machine, f->pts[i].machine) == 0)
            j++;
        st = machine_section(rep, f, i, j, err);
        i = j;
    }
    return st;
}

/* ---- the whole ---------------------------------------------------------- */

static int load(fleet *f, const char *machine, vb_error *err)
{
    int st = vb_store_points(f->s, machine, &f->pts, &f->np, err);
    if (!st) st = vb_alarms_current(f->s, machine, &f->alarms, &f->na, err);
    if (!st && !(f->velocity = vb_calloc(f->np ? f->np : 1, sizeof *f->velocity)))
        st = vb_error_set(err, VB_ENOMEM, "out of memory");
    for (size_t i = 0; !st && i < f->np; i++) {
        if (!f->pts[i].latest_id) continue;
        st = vb_trend_query(f->s, f->pts[i].machine, f->pts[i].point, "velocity_rms", LLONG_MIN,
                            &f->velocity[i], err);
        if (st == VB_EINVAL) { /* no velocity stored at this point: no velocity trend */
            memset(&f->velocity[i], 0, sizeof f->velocity[i]);
            vb_error_clear(err);
            st = VB_OK;
        }
    }
    return st;
}

static void unload(fleet *f)
{
    for (size_t i = 0; f->velocity && i < f->np; i++)
        if (f->velocity[i].samples || f->velocity[i].n) vb_trend_free(&f->velocity[i]);
    free(f->velocity);
    vb_alarms_free(f->alarms);
    vb_store_points_free(f->pts);
}

int vb_report_fleet(vb_report *rep, vb_store *store, const char *machine, vb_error *err)
{
    fleet f;
    memset(&f, 0, sizeof f);
    f.s = store;
    int st = load(&f, machine, err);
    if (!st) st = points_section(rep, &f, err);
    if (!st) st = alarms_section(rep, &f, err);
    if (!st) st = machine_sections(rep, &f, err);
    unload(&f);
    return st;
}
