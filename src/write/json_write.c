/*
 * json_write.c: streaming JSON writer (see vibra/json.h).
 *
 * Output is indented by two spaces per level, one item per line, so diffs
 * of results stay readable. Numbers are written with the fewest digits that
 * read back to the same double (vb_numconv_format: 0.1, not
 * 0.10000000000000001), several times faster than printf's %.17g; a number
 * in an array (the bulk of a large result: mode shapes, histories) goes out
 * with its separator and indent in one fwrite.
 */
#include "vibra/write/json.h"
#include "vibra/base/error.h"
#include "vibra/base/numconv.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void vb_json_init(vb_json *j, FILE *out)
{
    j->out = out;
    j->depth = 0;
    j->count[0] = 0;
    j->nonfinite = 0;
}

/* Quoted, escaped s. Plain strings (the usual case) go out in one fwrite. */
static void write_string(FILE *f, const char *s)
{
    size_t n = strcspn(s, "\"\\\x01\x02\x03\x04\x05\x06\x07\x08\t\n\x0b\x0c\r\x0e\x0f\x10\x11"
                          "\x12\x13\x14\x15\x16\x17\x18\x19\x1a\x1b\x1c\x1d\x1e\x1f");
    fputc('"', f);
    fwrite(s, 1, n, f);
    for (const unsigned char *p = (const unsigned char *)s + n; *p; p++) {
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
            if (*p < 0x20)
                fprintf(f, "\\u%04x", *p);
            else
                fputc(*p, f);
        }
    }
    fputc('"', f);
}

/* Separator, newline and indent before an item, then "key": when given. */
static void item_start(vb_json *j, const char *key)
{
    static const char spaces[] =
        "\n                                                                ";
    if (j->count[j->depth]++ > 0) fputc(',', j->out);
    if (j->depth > 0) {
        size_t indent = 2 * (size_t)j->depth, max = sizeof spaces - 2;
        fwrite(spaces, 1, 1 + (indent < max ? indent : max), j->out);
    }
    if (key) {
        write_string(j->out, key);
        fwrite(": ", 1, 2, j->out);
    }
}

static void open_level(vb_json *j, const char *key, char bracket)
{
    item_start(j, key);
    fputc(bracket, j->out);
    if (j->depth + 1 < VB_JSON_MAX_DEPTH) j->count[++j->depth] = 0;
}

static void close_level(vb_json *j, char bracket)
{
    int had_items = j->count[j->depth] > 0;
    if (j->depth > 0) j->depth--;
    if (had_items) {
        fputc('\n', j->out);
        for (int i = 0; i < j->depth; i++)
            fputs("  ", j->out);
    }
    fputc(bracket, j->out);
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

/* ",\n" and the indent of an array item at the current depth, then value. */
static void array_number(vb_json *j, double value)
{
    char buf[2 + 2 * VB_JSON_MAX_DEPTH + VB_NUMCONV_BUF];
    size_t n = 0, indent = 2 * (size_t)j->depth;
    if (j->count[j->depth]++ > 0) buf[n++] = ',';
    buf[n++] = '\n';
    memset(buf + n, ' ', indent);
    n += indent;
    n += vb_numconv_format(value, buf + n);
    fwrite(buf, 1, n, j->out);
}

void vb_json_number(vb_json *j, const char *key, double value)
{
    if (!key && j->depth > 0 && isfinite(value)) {
        array_number(j, value);
        return;
    }
    item_start(j, key);
    if (isfinite(value)) {
        char buf[VB_NUMCONV_BUF];
        fwrite(buf, 1, vb_numconv_format(value, buf), j->out);
    } else {
        fputs("null", j->out);
        j->nonfinite++;
    }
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
    item_start(j, key);
    fprintf(j->out, "%lld", value);
}

void vb_json_string(vb_json *j, const char *key, const char *value)
{
    item_start(j, key);
    if (value)
        write_string(j->out, value);
    else
        fputs("null", j->out);
}

void vb_json_bool(vb_json *j, const char *key, int value)
{
    item_start(j, key);
    fputs(value ? "true" : "false", j->out);
}

void vb_json_null(vb_json *j, const char *key)
{
    item_start(j, key);
    fputs("null", j->out);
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
