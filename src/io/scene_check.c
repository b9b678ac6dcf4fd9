/* Validation context and typed value checks shared by the scene schema files. */
/* Every failure becomes one "SOURCE:LINE: json.path: message" or "--set json.path: message". */
#include "io/scene_check.h"

#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "io/did_you_mean.h"

#define MSG_MAX 768

static void emit(sc_ctx *c, int node, const char *print_path, const char *msg)
{
    const jl_node *nd = &c->lines->nodes[node];
    c->failed = 1;
    if (nd->origin >= 0)
        io_errf(c->err, c->errlen, "--set %s: %s", print_path, msg);
    else if (print_path[0])
        io_errf(c->err, c->errlen, "%s:%d: %s: %s", c->source, nd->line, print_path, msg);
    else
        io_errf(c->err, c->errlen, "%s:%d: %s", c->source, nd->line, msg);
}

int sc_fail(sc_ctx *c, const char *path, const char *fmt, ...)
{
    char msg[MSG_MAX];
    va_list ap;
    int exact;
    if (c->failed) return 0;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    emit(c, jl_lookup(c->lines, path, &exact), path, msg);
    return 0;
}

int sc_fail_member(sc_ctx *c, const char *parent, const char *key, int nth, const char *fmt,
                   ...)
{
    char msg[MSG_MAX], clipped[IO_CLIP + 8], path[JPATH_MAX];
    va_list ap;
    int exact, node;
    if (c->failed) return 0;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    node = jl_lookup(c->lines, parent, &exact);
    if (exact) {
        int member = jl_member_nth(c->lines, node, key, nth);
        if (member >= 0) node = member;
    }
    io_clip(clipped, sizeof clipped, key, strlen(key), IO_CLIP);
    sc_path_key(path, parent, clipped);
    emit(c, node, path, msg);
    return 0;
}

void sc_got(const sc_ctx *c, const char *path, const cJSON *v, char *buf, size_t n)
{
    if (cJSON_IsNumber(v)) {
        int exact, node = jl_lookup(c->lines, path, &exact);
        const jl_node *nd = &c->lines->nodes[node];
        if (exact && nd->num)
            io_clip(buf, n, nd->num, nd->num_len, IO_CLIP);
        else
            io_format_number(buf, n, v->valuedouble);
    } else if (cJSON_IsString(v)) {
        char s[IO_CLIP + 8];
        io_clip(s, sizeof s, v->valuestring, strlen(v->valuestring), IO_CLIP);
        snprintf(buf, n, "the string \"%s\"", s);
    } else if (cJSON_IsTrue(v)) {
        snprintf(buf, n, "true");
    } else if (cJSON_IsFalse(v)) {
        snprintf(buf, n, "false");
    } else if (cJSON_IsNull(v)) {
        snprintf(buf, n, "null");
    } else if (cJSON_IsArray(v)) {
        snprintf(buf, n, v->child ? "an array" : "an empty array");
    } else if (cJSON_IsObject(v)) {
        snprintf(buf, n, "an object");
    } else {
        snprintf(buf, n, "an unexpected value");
    }
}

static int expected(sc_ctx *c, const cJSON *v, const char *path, const char *what)
{
    char got[IO_CLIP + 32];
    sc_got(c, path, v, got, sizeof got);
    return sc_fail(c, path, "expected %s, got %s", what, got);
}

int sc_object(sc_ctx *c, const cJSON *v, const char *path)
{
    return cJSON_IsObject(v) ? 1 : expected(c, v, path, "an object");
}

int sc_array(sc_ctx *c, const cJSON *v, const char *path)
{
    return cJSON_IsArray(v) ? 1 : expected(c, v, path, "an array");
}

void sc_list_names(char *buf, size_t n, const char *const *names, const char *quote,
                   const char *last_sep)
{
    size_t used = 0;
    int i, count = 0;
    buf[0] = '\0';
    while (names[count]) count++;
    for (i = 0; i < count && used < n; i++) {
        const char *sep = i == 0 ? "" : (i == count - 1 ? last_sep : ", ");
        int w = snprintf(buf + used, n - used, "%s%s%s%s", sep, quote, names[i], quote);
        if (w < 0) break;
        used += (size_t)w;
    }
}

int sc_keys(sc_ctx *c, const cJSON *obj, const char *path, const char *const *keys,
            const char *what)
{
    unsigned long seen = 0;
    const cJSON *m;
    for (m = obj->child; m; m = m->next) {
        const char *key = m->string ? m->string : "";
        int i;
        for (i = 0; keys[i]; i++)
            if (strcmp(keys[i], key) == 0) break;
        if (!keys[i]) {
            char clipped[IO_CLIP + 8], list[256];
            const char *hint = io_did_you_mean(key, keys);
            io_clip(clipped, sizeof clipped, key, strlen(key), IO_CLIP);
            if (hint)
                return sc_fail_member(c, path, key, 0, "unknown key '%s'%s%s (did you mean '%s'?)",
                                      clipped, what ? " for " : "", what ? what : "", hint);
            sc_list_names(list, sizeof list, keys, "", ", ");
            return sc_fail_member(c, path, key, 0, "unknown key '%s'%s%s (known keys: %s)",
                                  clipped, what ? " for " : "", what ? what : "", list);
        }
        if (i < (int)(8 * sizeof seen)) {
            if (seen & (1UL << i))
                return sc_fail_member(c, path, key, 1, "duplicate key '%s'", key);
            seen |= 1UL << i;
        }
    }
    return 1;
}

const cJSON *sc_member(const cJSON *obj, const char *key)
{
    return cJSON_GetObjectItemCaseSensitive(obj, key);
}

int sc_require(sc_ctx *c, const cJSON *obj, const char *path, const char *key,
               const cJSON **out)
{
    *out = sc_member(obj, key);
    if (!*out) return sc_fail(c, path, "missing required key '%s'", key);
    return 1;
}

void sc_path_key(char *out, const char *parent, const char *key)
{
    jpath_key(out, JPATH_MAX, parent, key, strlen(key));
}

void sc_path_index(char *out, const char *parent, long i)
{
    jpath_index(out, JPATH_MAX, parent, i);
}

int sc_number(sc_ctx *c, const cJSON *v, const char *path, const char *expect, double *out)
{
    if (!cJSON_IsNumber(v)) return expected(c, v, path, expect);
    if (!isfinite(v->valuedouble)) return expected(c, v, path, "a finite number");
    *out = v->valuedouble;
    return 1;
}

int sc_positive(sc_ctx *c, const cJSON *v, const char *path, double *out)
{
    if (!sc_number(c, v, path, "a positive number", out)) return 0;
    if (!(*out > 0)) return expected(c, v, path, "a positive number");
    return 1;
}

int sc_int(sc_ctx *c, const cJSON *v, const char *path, long lo, long hi, long cap,
           const char *expect, int *out)
{
    char text[96];
    double x;
    long limit = cap > 0 && cap < INT_MAX ? cap : INT_MAX;
    if (!expect) {
        if (hi >= lo)
            snprintf(text, sizeof text, "an integer from %ld to %ld", lo, hi);
        else
            snprintf(text, sizeof text, "an integer >= %ld", lo);
        expect = text;
    }
    if (!cJSON_IsNumber(v)) return expected(c, v, path, expect);
    x = v->valuedouble;
    const int overflow = x == HUGE_VAL && hi < lo; /* 1e999: above any limit, say so */
    if (!overflow && (!isfinite(x) || x != floor(x) || x < (double)lo || (hi >= lo && x > (double)hi)))
        return expected(c, v, path, expect);
    if (overflow || x > (double)limit) {
        char got[IO_CLIP + 32];
        sc_got(c, path, v, got, sizeof got);
        return sc_fail(c, path, "too large: %s (the limit is %ld)", got, limit);
    }
    *out = (int)x;
    return 1;
}

int sc_string(sc_ctx *c, const cJSON *v, const char *path, char *buf, size_t n)
{
    size_t len;
    if (!cJSON_IsString(v)) return expected(c, v, path, "a string");
    len = strlen(v->valuestring);
    if (len >= n)
        return sc_fail(c, path, "too long: %zu bytes (the limit is %zu)", len, n - 1);
    memcpy(buf, v->valuestring, len + 1);
    return 1;
}

int sc_enum(sc_ctx *c, const cJSON *v, const char *path, const char *noun,
            const char *const *names, int *out)
{
    char list[256], clipped[IO_CLIP + 8];
    const char *hint;
    int i;
    sc_list_names(list, sizeof list, names, "'", " or ");
    if (!cJSON_IsString(v)) return expected(c, v, path, list);
    for (i = 0; names[i]; i++) {
        if (strcmp(names[i], v->valuestring) == 0) {
            *out = i;
            return 1;
        }
    }
    io_clip(clipped, sizeof clipped, v->valuestring, strlen(v->valuestring), IO_CLIP);
    hint = io_did_you_mean(v->valuestring, names);
    if (hint) return sc_fail(c, path, "unknown %s '%s' (did you mean '%s'?)", noun, clipped, hint);
    return sc_fail(c, path, "unknown %s '%s' (expected %s)", noun, clipped, list);
}

int sc_vec2(sc_ctx *c, const cJSON *v, const char *path, const char *shape, double out[2])
{
    char what[64], p[JPATH_MAX];
    const cJSON *e;
    int n, i;
    snprintf(what, sizeof what, "an array of 2 numbers %s", shape);
    if (!cJSON_IsArray(v)) return expected(c, v, path, what);
    n = cJSON_GetArraySize(v);
    if (n != 2) {
        if (n == 0) return expected(c, v, path, what);
        return sc_fail(c, path, "expected %s, got an array of %d element%s", what, n,
                       n == 1 ? "" : "s");
    }
    for (i = 0, e = v->child; e; e = e->next, i++) {
        sc_path_index(p, path, i);
        if (!sc_number(c, e, p, "a number", &out[i])) return 0;
    }
    return 1;
}
