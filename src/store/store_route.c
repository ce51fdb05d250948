/*
 * store_route.c: the route kept in a store (vibra/store/store.h,
 * vb_store_route): meta.route_text, the bytes of the route file given to
 * `vibra store init`, parsed again with vb_route_parse, so a store needs no
 * file beside it. Errors are labelled with the store's file name and the
 * original route file's (file "store.db: route 'route.yaml'", line, key); the
 * route read names the original file in route->file.
 */
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/util_internal.h"
#include "store/store_impl.h"
#include "vibra/io/route.h"

int vb_store_route(vb_store *s, vb_route **out, vb_error *err)
{
    *out = NULL;
    if (!s || !s->db) return vb_error_set(err, VB_EINVAL, "no store");
    sqlite3_stmt *q = NULL;
    if (sqlite3_prepare_v2(s->db,
                           "SELECT (SELECT value FROM meta WHERE key = 'route_text'), "
                           "(SELECT value FROM meta WHERE key = 'route_file')",
                           -1, &q, NULL) != SQLITE_OK)
        return store_fail(s, "reading the route", err);
    int rc = sqlite3_step(q);
    const char *text = rc == SQLITE_ROW ? (const char *)sqlite3_column_text(q, 0) : NULL;
    size_t len = text ? (size_t)sqlite3_column_bytes(q, 0) : 0;
    const char *file = rc == SQLITE_ROW ? (const char *)sqlite3_column_text(q, 1) : NULL;
    if (rc != SQLITE_ROW) {
        sqlite3_finalize(q);
        return store_fail(s, "reading the route", err);
    }
    if (!text) {
        sqlite3_finalize(q);
        vb_error_set(err, VB_EINVAL, "'%s' holds no route (meta.route_text)", s->path);
        vb_error_locate(err, s->path, 0, 0, "route_text");
        return VB_EINVAL;
    }
    char name[VB_ERROR_FILE_MAX];
    snprintf(name, sizeof name, "%s: route '%s'", s->path, file && file[0] ? file : "route");
    int st = vb_route_parse(text, len, name, out, err);
    if (st == VB_OK && file && file[0]) {
        /* errors name the store; the route itself names the file it was read from */
        char *f = vb_util_strdup(file);
        if (!f) {
            vb_route_free(*out);
            *out = NULL;
            st = vb_error_set(err, VB_ENOMEM, "out of memory");
        } else {
            free((*out)->file);
            (*out)->file = f;
        }
    }
    sqlite3_finalize(q);
    return st;
}
