/*
 * json_write.c: streaming JSON writer (see vibra/json.h).
 *
 * Output is indented by two spaces per level, one item per line, so diffs
 * of results stay readable. Numbers are written with the fewest digits that
 * read back to the same double (vb_numconv_format: 0.1, not
 * 0.10000000000000001), several times faster than printf's %.17g.
 *
 * Speed: a large result (the 4 M mode-shape members of a 2000-DOF model) is
 * millions of items, so each item (separator, newline, indent, key, value)
 * is assembled in a buffer on the stack and goes to the stream in one
 * fwrite; the number is formatted straight into that buffer. Keys are
 * scanned once for characters that need escaping (", \ and the controls
 * below 0x20); a key that has one, or is longer than KEY_FAST bytes, takes
 * the general path (the same text, written piece by piece). Nothing is kept
 * between calls but the nesting in the caller's vb_json, so the stream may
 * be written between calls as before.
 */
#include "vibra/write/json.h"
#include "vibra/base/error.h"
#include "vibra/base/numconv.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Keys up to this many bytes are copied into the item's buffer. */
#define KEY_FAST 256
/* ",\n", the deepest indent, a quoted key with ": ", and the value. */
#define ITEM_BUF (2 + 2 * VB_JSON_MAX_DEPTH + KEY_FAST + 4 + VB_NUMCONV_BUF)

void vb_json_init(vb_json *j, FILE *out)
{
    j->out = out;
    j->depth = 0;
    j->count[0] = 0;
    j->nonfinite = 0;
}

static int needs_escape(unsigned char c)
{
    return c < 0x20 || c == '"' || c == '\\';
}

/* Quoted, escaped s, written piece by piece (the general path). */
static void write_string(FILE *f, const char *s)
{
    const unsigned char *p = (const unsigned char *)s, *run = p;
    fputc('"', f);
    for (; *p; p++) {
        if (!needs_escape(*p)) continue;
        fwrite(run, 1, (size_t)(p - run), f);
        run = p + 1;
        switch (*p) {
        case '"':
            fputs("\\\"", f);
            break;
        case '\\':
            fputs("\\\\", f);
            break;
        case '\n':
            fputs("\\n", f);
            break;
        case '\r':
            fputs("\\r", f);
            break;
        case '\t':
            fputs("\\t", f);
            break;
        default:
            fprintf(f, "\\u%04x", *p);
        }
    }
    fwrite(run, 1, (size_t)(p - run), f);
    fputc('"', f);
}

/* Into b: the separator, newline and indent before an item, then "key": when
 * given; returns the length. A key that needs escaping or is long is written
 * to the stream with what came before it, and 0 is returned (b is empty). */
static size_t item_head(vb_json *j, const char *key, char *b)
{
    size_t n = 0;
    if (j->count[j->depth]++ > 0) b[n++] = ',';
    if (j->depth > 0) {
        size_t indent = 2 * (size_t)j->depth;
        b[n++] = '\n';
        memset(b + n, ' ', indent);
        n += indent;
    }
    if (!key) return n;
    size_t k = 0;
    while (k < KEY_FAST && key[k] && !needs_escape((unsigned char)key[k]))
        k++;
    if (key[k]) { /* the general path */
        fwrite(b, 1, n, j->out);
        write_string(j->out, key);
        fwrite(": ", 1, 2, j->out);
        return 0;
    }
    b[n++] = '"';
    memcpy(b + n, key, k);
    n += k;
    memcpy(b + n, "\": ", 3);
    return n + 3;
}

/* An item whose value is the text v[0..len) (len < VB_NUMCONV_BUF). */
static void item_text(vb_json *j, const char *key, const char *v, size_t len)
{
    char b[ITEM_BUF];
    size_t n = item_head(j, key, b);
    memcpy(b + n, v, len);
    fwrite(b, 1, n + len, j->out);
}

static void open_level(vb_json *j, const char *key, char bracket)
{
    item_text(j, key, &bracket, 1);
    if (j->depth + 1 < VB_JSON_MAX_DEPTH) j->count[++j->depth] = 0;
}

static void close_level(vb_json *j, char bracket)
{
    char b[2 + 2 * VB_JSON_MAX_DEPTH];
    size_t n = 0;
    int had_items = j->count[j->depth] > 0;
    if (j->depth > 0) j->depth--;
    if (had_items) {
        b[n++] = '\n';
        memset(b + n, ' ', 2 * (size_t)j->depth);
        n += 2 * (size_t)j->depth;
    }
    b[n++] = bracket;
    fwrite(b, 1, n, j->out);
}

void vb_json_object_begin(vb_json *j, const char *key)
{
    open_level(j, key, '{');
}
void vb_json_object_end(vb_json *j)
{
    close_level(j, '}');
}
void vb_json_array_begin(vb_json *j, const char *key)
{
    open_level(j, key, '[');
}
void vb_json_array_end(vb_json *j)
{
    close_level(j, ']');
}

void vb_json_number(vb_json *j, const char *key, double value)
{
    char b[ITEM_BUF];
    size_t n = item_head(j, key, b);
    if (isfinite(value)) {
        n += vb_numconv_format(value, b + n);
    } else {
        memcpy(b + n, "null", 4);
        n += 4;
        j->nonfinite++;
    }
    fwrite(b, 1, n, j->out);
}

void vb_json_optional(vb_json *j, const char *key, double value)
{
    if (isnan(value)) {
        vb_json_null(j, key);
        return;
    }
    vb_json_number(j, key, value);
}

void vb_json_integer(vb_json *j, const char *key, long long value)
{
    char v[VB_NUMCONV_BUF];
    int len = snprintf(v, sizeof v, "%lld", value);
    item_text(j, key, v, (size_t)len);
}

void vb_json_string(vb_json *j, const char *key, const char *value)
{
    if (!value) {
        item_text(j, key, "null", 4);
        return;
    }
    char b[ITEM_BUF];
    size_t n = item_head(j, key, b);
    fwrite(b, 1, n, j->out);
    write_string(j->out, value);
}

void vb_json_bool(vb_json *j, const char *key, int value)
{
    item_text(j, key, value ? "true" : "false", value ? 4 : 5);
}

void vb_json_null(vb_json *j, const char *key)
{
    item_text(j, key, "null", 4);
}

void vb_json_finish(vb_json *j)
{
    fputc('\n', j->out);
}

int vb_json_status(const vb_json *j)
{
    if (ferror(j->out)) return VB_EIO;
    return j->nonfinite ? VB_ERANGE : VB_OK;
}
