/*
 * batch_study.c: the study part of a batch task (batch_run.h): the model
 * written from the template with the sample's values, and the quantities
 * collected from the command's JSON output.
 *
 * Every ${name} in the template is replaced by the parameter's value printed
 * with %.17g (so the model holds exactly the sampled double); a ${...} that
 * names no parameter is bad input. The model file is written next to the
 * template (so paths inside it still resolve), named
 * .<template>.<task-id>.XXXXXX.yaml, and removed when the task ends.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "batch_run.h"
#include "vibra/base/alloc.h"

static char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    char *b = NULL;
    size_t cap = 0, n = 0;
    for (;;) {
        if (n + 4096 > cap) {
            char *nb = vb_realloc(b, cap = 2 * cap + 8192);
            if (!nb) break;
            b = nb;
        }
        size_t k = fread(b + n, 1, cap - n - 1, f);
        n += k;
        if (k == 0) {
            b[n] = '\0';
            *len = n;
            fclose(f);
            return b;
        }
    }
    free(b);
    fclose(f);
    return NULL;
}

/* The template with its placeholders replaced, into the open stream out. */
static int substitute(const char *text, const vb_batch_study *s, const double *x, FILE *out,
                      char *message, size_t size)
{
    for (const char *p = text; *p;) {
        const char *d = strstr(p, "${");
        if (!d) {
            fputs(p, out);
            break;
        }
        fwrite(p, 1, (size_t)(d - p), out);
        const char *e = strchr(d, '}');
        size_t n = e ? (size_t)(e - d - 2) : 0;
        size_t j = 0;
        while (j < s->n_params &&
               !(strlen(s->params[j].name) == n && strncmp(s->params[j].name, d + 2, n) == 0))
            j++;
        if (!e || j == s->n_params) {
            snprintf(message, size, "template '%s': '%.*s' names no parameter of study '%s'",
                     s->template_path, e ? (int)(n + 3) : 2, d, s->id);
            return -1;
        }
        fprintf(out, "%.17g", x[j]);
        p = e + 1;
    }
    return 0;
}

int batch_study_write_model(const vb_batch_manifest *m, const vb_batch_task *t, char **path,
                            char *message, size_t size)
{
    const vb_batch_study *s = &m->studies[t->study];
    size_t len = 0;
    char *text = read_all(s->template_path, &len);
    if (!text) {
        snprintf(message, size, "template '%s': %s", s->template_path,
                 strerror(errno ? errno : ENOMEM));
        return -1;
    }
    const char *slash = strrchr(s->template_path, '/');
    int dn = slash ? (int)(slash - s->template_path + 1) : 0;
    size_t plen = strlen(s->template_path) + strlen(t->id) + 32;
    char *p = vb_malloc(plen);
    int fd = -1;
    if (p) {
        snprintf(p, plen, "%.*s.%s.%s.XXXXXX.yaml", dn, s->template_path,
                 slash ? slash + 1 : s->template_path, t->id);
        fd = mkostemps(p, 5, O_CLOEXEC);
    }
    if (fd < 0) {
        snprintf(message, size, "cannot write the model of '%s' next to its template: %s", t->id,
                 strerror(p ? errno : ENOMEM));
        free(text);
        free(p);
        return -1;
    }
    FILE *f = fdopen(fd, "w");
    int st = f ? substitute(text, s, s->samples + t->sample * s->n_params, f, message, size) : -1;
    if (!f) close(fd);
    if ((f && fclose(f) != 0 && st == 0) || (!f && st == 0)) {
        snprintf(message, size, "writing the model of '%s' failed: %s", t->id, strerror(errno));
        st = -1;
    }
    free(text);
    if (st) {
        unlink(p);
        free(p);
        return -1;
    }
    *path = p;
    return 0;
}

int batch_study_collect(const vb_batch_manifest *m, const vb_batch_task *t, const char *json,
                        size_t len, batch_row *r, char *message, size_t size)
{
    const vb_batch_study *s = &m->studies[t->study];
    size_t n = s->n_params + s->n_collect;
    if (!r->values) {
        r->values = vb_calloc(n ? n : 1, sizeof *r->values);
        r->has = vb_calloc(n ? n : 1, 1);
        if (!r->values || !r->has) return -2;
        r->n_values = n;
    }
    for (size_t j = 0; j < s->n_params; j++) {
        r->values[j] = s->samples[t->sample * s->n_params + j];
        r->has[j] = 1;
    }
    if (!json) return 0;
    for (size_t j = 0; j < s->n_collect; j++) {
        vb_error err;
        vb_error_clear(&err);
        double v = 0;
        if (vb_batch_json_number(json, len, s->collect[j].path, &v, &err) != VB_OK) {
            snprintf(message, size, "%s", err.status == VB_ENOMEM ? "out of memory" : err.message);
            return err.status == VB_ENOMEM ? -2 : -1;
        }
        r->values[s->n_params + j] = v;
        r->has[s->n_params + j] = 1;
    }
    return 0;
}
