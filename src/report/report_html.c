/*
 * report_html.c: the HTML report document (vibra/report.h).
 *
 * Content is appended to a growing body string as it comes; sections are
 * remembered for the contents list; vb_report_write wraps body and contents
 * in a page with its style sheet inline. Figures come from vb_plot_svg; the
 * cairo SVG surface names its glyphs and clip paths "glyph0-1", "clip1", ...
 * in every file, so each inlined SVG gets its ids (and the references to
 * them) prefixed "fN-" to keep several figures apart in one page.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "base/util_internal.h"
#include "vibra/write/outfile.h"
#include "vibra/report/report.h"
#include "vibra/version.h"
#include "vibra/base/alloc.h"

typedef struct strbuf {
    char *s;
    size_t len, cap;
    int failed; /* out of memory at some point */
} strbuf;

struct vb_report {
    char *title, *subtitle;
    strbuf body;
    strbuf toc;
    size_t n_sections, n_figures, n_tables;
    int in_section;
};

static void sb_grow(strbuf *b, size_t extra)
{
    if (b->failed || b->len + extra + 1 <= b->cap) return;
    size_t cap = b->cap ? b->cap : 4096;
    while (cap < b->len + extra + 1)
        cap *= 2;
    char *s = vb_realloc(b->s, cap);
    if (!s) {
        b->failed = 1;
        return;
    }
    b->s = s;
    b->cap = cap;
}

static void sb_put(strbuf *b, const char *s, size_t n)
{
    sb_grow(b, n);
    if (b->failed) return;
    memcpy(b->s + b->len, s, n);
    b->len += n;
    b->s[b->len] = '\0';
}

static void sb_puts(strbuf *b, const char *s)
{
    sb_put(b, s, strlen(s));
}

static void sb_printf(strbuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void sb_printf(strbuf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0) return;
    sb_grow(b, (size_t)n);
    if (b->failed) return;
    va_start(ap, fmt);
    vsnprintf(b->s + b->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    b->len += (size_t)n;
}

/* s with &, <, >, " escaped. */
static void sb_text(strbuf *b, const char *s)
{
    for (const char *p = s ? s : ""; *p; p++) {
        switch (*p) {
        case '&':
            sb_puts(b, "&amp;");
            break;
        case '<':
            sb_puts(b, "&lt;");
            break;
        case '>':
            sb_puts(b, "&gt;");
            break;
        case '"':
            sb_puts(b, "&quot;");
            break;
        default:
            sb_put(b, p, 1);
        }
    }
}

static int nomem(const vb_report *rep, vb_error *err)
{
    if (rep->body.failed || rep->toc.failed) return vb_error_set(err, VB_ENOMEM, "out of memory");
    return VB_OK;
}

int vb_report_create(const char *title, const char *subtitle, vb_report **rep, vb_error *err)
{
    *rep = vb_calloc(1, sizeof **rep);
    if (!*rep) return vb_error_set(err, VB_ENOMEM, "out of memory");
    (*rep)->title = vb_util_strdup(title ? title : "vibra report");
    (*rep)->subtitle = subtitle ? vb_util_strdup(subtitle) : NULL;
    if (!(*rep)->title || (subtitle && !(*rep)->subtitle)) {
        vb_report_free(*rep);
        *rep = NULL;
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    return VB_OK;
}

void vb_report_free(vb_report *rep)
{
    if (!rep) return;
    free(rep->title);
    free(rep->subtitle);
    free(rep->body.s);
    free(rep->toc.s);
    free(rep);
}

int vb_report_section(vb_report *rep, const char *heading, vb_error *err)
{
    size_t k = ++rep->n_sections;
    if (rep->in_section) sb_puts(&rep->body, "</section>\n");
    sb_printf(&rep->body, "<section id=\"s%zu\">\n<h2><span class=\"num\">%zu</span>", k, k);
    sb_text(&rep->body, heading);
    sb_puts(&rep->body, "</h2>\n");
    sb_printf(&rep->toc, "<li><a href=\"#s%zu\">", k);
    sb_text(&rep->toc, heading);
    sb_puts(&rep->toc, "</a></li>\n");
    rep->in_section = 1;
    return nomem(rep, err);
}

int vb_report_paragraph(vb_report *rep, const char *text, vb_error *err)
{
    sb_puts(&rep->body, "<p>");
    sb_text(&rep->body, text);
    sb_puts(&rep->body, "</p>\n");
    return nomem(rep, err);
}

int vb_report_facts(vb_report *rep, size_t n, const char *const *keys, const char *const *values,
                    vb_error *err)
{
    sb_puts(&rep->body, "<dl class=\"facts\">\n");
    for (size_t i = 0; i < n; i++) {
        sb_puts(&rep->body, "<dt>");
        sb_text(&rep->body, keys[i]);
        sb_puts(&rep->body, "</dt><dd>");
        sb_text(&rep->body, values[i]);
        sb_puts(&rep->body, "</dd>\n");
    }
    sb_puts(&rep->body, "</dl>\n");
    return nomem(rep, err);
}

static const char *col_class(const vb_report_table *t, size_t c)
{
    return t->numeric && t->numeric[c] ? " class=\"num\"" : "";
}

/* "" or the class attribute of a cell in a state (numeric column too). */
static void cell_open(strbuf *b, const vb_report_table *t, size_t c, vb_report_state st)
{
    static const char *const names[] = {"", "good", "fair", "alert", "danger"};
    int num = t->numeric && t->numeric[c];
    if (st > VB_REPORT_STATE_NONE && st <= VB_REPORT_STATE_DANGER)
        sb_printf(b, "<td class=\"st-%s%s\">", names[st], num ? " num" : "");
    else
        sb_printf(b, "<td%s>", col_class(t, c));
}

int vb_report_table_add(vb_report *rep, const vb_report_table *t, vb_error *err)
{
    return vb_report_table_states(rep, t, NULL, err);
}

int vb_report_table_states(vb_report *rep, const vb_report_table *t,
                           const vb_report_state *states, vb_error *err)
{
    if (!t || t->n_cols == 0 || !t->header || (t->n_rows && !t->cells))
        return vb_error_set(err, VB_EINVAL, "report table needs columns and cells");
    strbuf *b = &rep->body;
    /* the caption sits above the table, not in <caption>, so a narrow table does
     * not squeeze it into several lines */
    sb_puts(b, "<div class=\"table\">\n");
    if (t->caption) {
        sb_printf(b, "<p class=\"tcap\" id=\"table%zu\">Table %zu: ", rep->n_tables + 1,
                  rep->n_tables + 1);
        rep->n_tables++;
        sb_text(b, t->caption);
        sb_puts(b, "</p>\n");
    }
    sb_puts(b, "<table>\n");
    sb_puts(b, "<thead><tr>");
    for (size_t c = 0; c < t->n_cols; c++) {
        sb_printf(b, "<th scope=\"col\"%s>", col_class(t, c));
        sb_text(b, t->header[c]);
        sb_puts(b, "</th>");
    }
    sb_puts(b, "</tr></thead>\n<tbody>\n");
    for (size_t r = 0; r < t->n_rows; r++) {
        sb_puts(b, "<tr>");
        for (size_t c = 0; c < t->n_cols; c++) {
            cell_open(b, t, c, states ? states[r * t->n_cols + c] : VB_REPORT_STATE_NONE);
            sb_text(b, t->cells[r * t->n_cols + c]);
            sb_puts(b, "</td>");
        }
        sb_puts(b, "</tr>\n");
    }
    sb_puts(b, "</tbody></table></div>\n");
    return nomem(rep, err);
}

/* svg without its XML declaration, with an accessible <title>, and its ids and
 * the references to them prefixed "fN-". One pass over the text. */
static void inline_svg(strbuf *b, const char *svg, size_t figure, const char *title)
{
    const char *p = strstr(svg, "<svg"), *open_end = p ? strchr(p, '>') : NULL;
    if (!open_end) return;
    sb_put(b, p, (size_t)(open_end - p));
    sb_puts(b, " role=\"img\"><title>");
    sb_text(b, title ? title : "figure");
    sb_puts(b, "</title>");
    char prefix[32];
    snprintf(prefix, sizeof prefix, "f%zu-", figure);
    static const char *const keys[] = {"id=\"", "href=\"#", "url(#"};
    const char *run = open_end + 1;
    for (const char *q = run; *q; q++) {
        if (*q != 'i' && *q != 'h' && *q != 'u') continue;
        for (size_t k = 0; k < 3; k++) {
            size_t klen = strlen(keys[k]);
            if (strncmp(q, keys[k], klen) != 0) continue;
            sb_put(b, run, (size_t)(q - run) + klen);
            sb_puts(b, prefix);
            run = q + klen;
            q = run - 1;
            break;
        }
    }
    sb_puts(b, run);
}

int vb_report_figure(vb_report *rep, const vb_figure *fig, const char *caption, vb_error *err)
{
    char *svg = NULL;
    size_t len = 0;
    int s = vb_plot_svg(fig, &svg, &len, err);
    if (s) return s;
    size_t k = ++rep->n_figures;
    sb_printf(&rep->body, "<figure id=\"fig%zu\">\n", k);
    inline_svg(&rep->body, svg, k, caption ? caption : fig->title);
    free(svg);
    if (caption) {
        sb_printf(&rep->body, "<figcaption><strong>Figure %zu:</strong> ", k);
        sb_text(&rep->body, caption);
        sb_puts(&rep->body, "</figcaption>\n");
    }
    sb_puts(&rep->body, "</figure>\n");
    return nomem(rep, err);
}

static const char style_sheet[] =
    ":root{--ink:#1b1f24;--muted:#5b636e;--rule:#d8dde3;--accent:#0072b2;--band:#f5f7f9}\n"
    "*{box-sizing:border-box}\n"
    "html{-webkit-text-size-adjust:100%}\n"
    "body{margin:0;background:#fff;color:var(--ink);font:16px/1.55 system-ui,-apple-system,"
    "\"Segoe UI\",Roboto,\"Noto Sans\",\"DejaVu Sans\",\"Helvetica Neue\",Arial,sans-serif}\n"
    ".page{max-width:60rem;margin:0 auto;padding:2.5rem 1.5rem 3rem}\n"
    "header{border-bottom:3px solid var(--accent);padding-bottom:1rem;margin-bottom:1.5rem}\n"
    "h1{font-size:1.9rem;line-height:1.2;margin:0 0 .35rem;font-weight:650;"
    "letter-spacing:-.01em}\n"
    ".sub{margin:0;color:var(--ink);font-size:1.05rem}\n"
    ".meta{margin:.3rem 0 0;font-size:.85rem;color:var(--muted)}\n"
    "nav{background:var(--band);border-radius:6px;padding:.75rem 1.25rem;margin:0 0 1rem}\n"
    "nav h2{font-size:.8rem;text-transform:uppercase;letter-spacing:.08em;color:var(--muted);"
    "margin:0 0 .3rem;border:0;padding:0}\n"
    "nav ol{margin:0;padding-left:1.3rem;columns:2}\n"
    "a{color:var(--accent);text-decoration:none}a:hover{text-decoration:underline}\n"
    "h2{font-size:1.35rem;margin:2.5rem 0 .8rem;padding-bottom:.3rem;"
    "border-bottom:1px solid var(--rule);font-weight:620}\n"
    "h2 .num{color:var(--accent);margin-right:.6rem;font-variant-numeric:tabular-nums}\n"
    "p{margin:.5rem 0 1rem;max-width:46rem}\n"
    ".table{overflow-x:auto;margin:.5rem 0 1.75rem}\n"
    "table{border-collapse:collapse;font-size:.92rem;font-variant-numeric:tabular-nums}\n"
    ".tcap{font-weight:600;font-size:.92rem;margin:0 0 .5rem;max-width:none}\n"
    "th,td{padding:.38rem .85rem;border-bottom:1px solid var(--rule);text-align:left;"
    "vertical-align:top}\n"
    "thead th{border-bottom:2px solid var(--ink);font-weight:600;white-space:nowrap}\n"
    "td.num,th.num{text-align:right;white-space:nowrap}\n"
    "tbody tr:nth-child(even){background:var(--band)}\n"
    "td.st-good{background:#cdebd3}td.st-fair{background:#e8f4c4}"
    "td.st-alert{background:#ffd89a}td.st-danger{background:#f6a6a0}\n"
    "dl.facts{display:grid;grid-template-columns:max-content 1fr;gap:.35rem 2rem;"
    "margin:.5rem 0 1.75rem}\n"
    "dl.facts dt{color:var(--muted)}\n"
    "dl.facts dd{margin:0;font-variant-numeric:tabular-nums}\n"
    "figure{margin:1rem 0 2rem}\n"
    "figure svg{display:block;width:100%;height:auto;border:1px solid var(--rule);"
    "border-radius:4px}\n"
    "figcaption{font-size:.9rem;color:var(--muted);margin-top:.5rem}\n"
    "footer{margin-top:3rem;border-top:1px solid var(--rule);padding-top:.75rem;"
    "font-size:.8rem;color:var(--muted)}\n"
    "@media print{.page{max-width:none;padding:0}nav{display:none}"
    "section{break-inside:avoid-page}}\n";

/* Everything before the body: document head, page header, contents. */
static void page_head(strbuf *h, const vb_report *rep)
{
    char when[64] = "";
    time_t now = time(NULL);
    struct tm tmv;
    if (gmtime_r(&now, &tmv)) strftime(when, sizeof when, "%Y-%m-%d %H:%M UTC", &tmv);
    sb_puts(h, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
               "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
               "<title>");
    sb_text(h, rep->title);
    sb_printf(h,
              "</title>\n<style>\n%s</style>\n</head>\n<body>\n<div class=\"page\">\n"
              "<header>\n<h1>",
              style_sheet);
    sb_text(h, rep->title);
    sb_puts(h, "</h1>\n");
    if (rep->subtitle) {
        sb_puts(h, "<p class=\"sub\">");
        sb_text(h, rep->subtitle);
        sb_puts(h, "</p>\n");
    }
    sb_printf(h,
              "<p class=\"meta\">Generated by vibra %s on %s. SI units throughout.</p>\n"
              "</header>\n",
              VB_VERSION_STRING, when);
    if (rep->n_sections)
        sb_printf(h, "<nav>\n<h2>Contents</h2>\n<ol>\n%s</ol>\n</nav>\n<main>\n",
                  rep->toc.s ? rep->toc.s : "");
}

/* The page into f; VB_ENOMEM if the head could not be built. */
static int write_page(FILE *f, const vb_report *rep)
{
    strbuf h = {0};
    page_head(&h, rep);
    int failed = h.failed;
    if (!failed) fputs(h.s, f);
    free(h.s);
    if (failed) return VB_ENOMEM;
    if (rep->body.s) fputs(rep->body.s, f);
    if (rep->in_section) fputs("</section>\n", f);
    if (rep->n_sections) fputs("</main>\n", f);
    fprintf(f,
            "<footer>vibra %s — mechanical-vibration analysis of lumped models. Frequencies "
            "in Hz, angular frequencies in rad/s, masses in kg.</footer>\n</div>\n</body>\n"
            "</html>\n",
            VB_VERSION_STRING);
    return VB_OK;
}

int vb_report_write(const vb_report *rep, const char *path, vb_error *err)
{
    int s = nomem(rep, err);
    if (s) return s;
    vb_outfile o;
    if ((s = vb_outfile_open(&o, path, err))) return s;
    if (write_page(o.f, rep)) {
        vb_outfile_abort(&o);
        return vb_error_set(err, VB_ENOMEM, "out of memory");
    }
    return vb_outfile_commit(&o, err);
}
