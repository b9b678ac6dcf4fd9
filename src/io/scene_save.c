/* Effective scene JSON: parse, apply overrides, print with the numbers as written. */
#include "io/scene_save.h"

#include <stdio.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "core/alloc.h"
#include "io/did_you_mean.h"
#include "io/io_text.h"
#include "io/json_alloc.h"
#include "io/json_lines.h"
#include "io/json_path.h"
#include "io/scene_overrides.h"

#define LINE_WIDTH 88
#define MAX_SIBLINGS 64

/* ---- a growable string ---- */

typedef struct {
    char *p;
    size_t n, cap;
    int nomem;
} sbuf;

static void sb_put(sbuf *b, const char *s, size_t len)
{
    if (b->nomem) return;
    if (b->n + len + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 256;
        while (cap < b->n + len + 1) cap *= 2;
        char *q = ancf_malloc(cap);
        if (!q) {
            b->nomem = 1;
            return;
        }
        if (b->n) memcpy(q, b->p, b->n);
        ancf_free(b->p);
        b->p = q;
        b->cap = cap;
    }
    memcpy(b->p + b->n, s, len);
    b->n += len;
    b->p[b->n] = '\0';
}

static void sb_str(sbuf *b, const char *s) { sb_put(b, s, strlen(s)); }

static void sb_indent(sbuf *b, int n)
{
    for (int i = 0; i < n; i++) sb_put(b, " ", 1);
}

static void sb_json_string(sbuf *b, const char *s)
{
    sb_put(b, "\"", 1);
    for (; *s; s++) {
        const unsigned char ch = (unsigned char)*s;
        char esc[8];
        if (ch == '"' || ch == '\\') {
            esc[0] = '\\';
            esc[1] = (char)ch;
            sb_put(b, esc, 2);
        } else if (ch == '\n') {
            sb_str(b, "\\n");
        } else if (ch == '\t') {
            sb_str(b, "\\t");
        } else if (ch < 0x20) {
            snprintf(esc, sizeof esc, "\\u%04x", ch);
            sb_str(b, esc);
        } else {
            sb_put(b, s, 1);
        }
    }
    sb_put(b, "\"", 1);
}

/* ---- the effective tree ---- */

typedef struct {
    cJSON *root;
    jl_map map;
    int have_map;
} tree;

static void tree_free(tree *t)
{
    if (t->have_map) jl_free(&t->map);
    cJSON_Delete(t->root);
}

static ancf_status tree_build(tree *t, const char *text, const char *source,
                              const char *const *overrides, int n, char *err, size_t errlen)
{
    int line = 1;
    memset(t, 0, sizeof *t);
    if (!source) source = "<string>";
    if (!text) {
        io_errf(err, errlen, "%s: no scene text", source);
        return ANCF_ERR_INVALID;
    }
    io_json_begin();
    t->root = cJSON_ParseWithLengthOpts(text, strlen(text) + 1, NULL, 0);
    if (!t->root && io_json_out_of_memory()) {
        io_errf(err, errlen, "%s: out of memory", source);
        return ANCF_ERR_NOMEM;
    }
    if (!t->root) {
        io_errf(err, errlen, "%s: syntax error (load the scene for the details)", source);
        return ANCF_ERR_INVALID;
    }
    if (jl_init(&t->map) != JL_OK) {
        io_errf(err, errlen, "%s: out of memory", source);
        return ANCF_ERR_NOMEM;
    }
    t->have_map = 1;
    jl_result jr = jl_scan(&t->map, 0, text, strlen(text), -1, 0, &line);
    if (jr != JL_OK) {
        io_errf(err, errlen, "%s:%d: cannot scan the scene", source, line);
        return jr == JL_NOMEM ? ANCF_ERR_NOMEM : ANCF_ERR_INVALID;
    }
    if (n > 0) {
        if (!cJSON_IsObject(t->root)) {
            io_errf(err, errlen, "%s: the scene is not a JSON object", source);
            return ANCF_ERR_INVALID;
        }
        return io_apply_overrides(t->root, &t->map, overrides, n, err, errlen);
    }
    return ANCF_OK;
}

/* The map node of child v (member or element i) of map node `node`, or -1. */
static int map_child(const jl_map *m, int node, const cJSON *v, long i)
{
    jpath_comp c;
    if (node < 0) return -1;
    if (v->string) {
        c.key = v->string;
        c.key_len = strlen(v->string);
        c.index = -1;
    } else {
        c.key = NULL;
        c.key_len = 0;
        c.index = i;
    }
    return jl_child(m, node, &c);
}

/* ---- printing ---- */

static void emit_scalar(sbuf *b, const tree *t, int node, const cJSON *v)
{
    if (cJSON_IsNumber(v)) {
        const jl_node *nd = node >= 0 ? &t->map.nodes[node] : NULL;
        if (nd && nd->num && nd->num_len > 0) {
            sb_put(b, nd->num, nd->num_len);
        } else {
            char num[40];
            io_format_number(num, sizeof num, v->valuedouble);
            sb_str(b, num);
        }
    } else if (cJSON_IsString(v)) {
        sb_json_string(b, v->valuestring ? v->valuestring : "");
    } else if (cJSON_IsTrue(v)) {
        sb_str(b, "true");
    } else if (cJSON_IsFalse(v)) {
        sb_str(b, "false");
    } else {
        sb_str(b, "null");
    }
}

static void emit_inline(sbuf *b, const tree *t, int node, const cJSON *v)
{
    const int obj = cJSON_IsObject(v);
    if (!obj && !cJSON_IsArray(v)) {
        emit_scalar(b, t, node, v);
        return;
    }
    sb_str(b, obj ? "{" : "[");
    long i = 0;
    for (const cJSON *c = v->child; c; c = c->next, i++) {
        if (i) sb_str(b, ", ");
        if (obj) {
            sb_json_string(b, c->string);
            sb_str(b, ": ");
        }
        emit_inline(b, t, map_child(&t->map, node, c, i), c);
    }
    sb_str(b, obj ? "}" : "]");
}

/* Emits v at column col (where its first character goes), indented by indent. */
static void emit_value(sbuf *b, const tree *t, int node, const cJSON *v, int indent, int col, int top)
{
    const int obj = cJSON_IsObject(v);
    if (!obj && !cJSON_IsArray(v)) {
        emit_scalar(b, t, node, v);
        return;
    }
    if (!v->child) {
        sb_str(b, obj ? "{}" : "[]");
        return;
    }
    if (!top) {
        sbuf one = {0};
        emit_inline(&one, t, node, v);
        if (one.nomem) b->nomem = 1;
        if (one.p && (size_t)col + one.n + 1 <= LINE_WIDTH) {
            sb_put(b, one.p, one.n);
            ancf_free(one.p);
            return;
        }
        ancf_free(one.p);
    }
    sb_str(b, obj ? "{\n" : "[\n");
    long i = 0;
    for (const cJSON *c = v->child; c; c = c->next, i++) {
        int ccol = indent + 2;
        sb_indent(b, indent + 2);
        if (obj) {
            const size_t before = b->n;
            sb_json_string(b, c->string);
            sb_str(b, ": ");
            ccol += (int)(b->n - before);
        }
        emit_value(b, t, map_child(&t->map, node, c, i), c, indent + 2, ccol, 0);
        sb_str(b, c->next ? ",\n" : "\n");
    }
    sb_indent(b, indent);
    sb_str(b, obj ? "}" : "]");
}

/* Finds the value at path; on a miss writes the message. */
static const cJSON *find_path(const tree *t, const char *path, int *node, char *err, size_t errlen)
{
    const char *p = path, *end = path + strlen(path);
    const cJSON *cur = t->root;
    char done[JPATH_MAX] = "", next[JPATH_MAX];
    jpath_comp c;
    int r;
    *node = 0;
    while ((r = jpath_next(&p, path, end, &c)) == 1) {
        const cJSON *child = NULL;
        if (c.index >= 0) {
            jpath_index(next, sizeof next, done, c.index);
            if (!cJSON_IsArray(cur)) {
                io_errf(err, errlen, "%s: %s is not an array", next, done[0] ? done : "the scene");
                return NULL;
            }
            const int size = cJSON_GetArraySize(cur);
            if (c.index >= size) {
                io_errf(err, errlen, "%s: not in the scene (%s has %d element%s)", next, done, size,
                        size == 1 ? "" : "s");
                return NULL;
            }
            child = cJSON_GetArrayItem(cur, (int)c.index);
        } else {
            char key[JPATH_MAX];
            const size_t kl = c.key_len < sizeof key ? c.key_len : sizeof key - 1;
            memcpy(key, c.key, kl);
            key[kl] = '\0';
            jpath_key(next, sizeof next, done, key, kl);
            if (!cJSON_IsObject(cur)) {
                io_errf(err, errlen, "%s: %s is not an object", next, done[0] ? done : "the scene");
                return NULL;
            }
            child = cJSON_GetObjectItemCaseSensitive(cur, key);
            if (!child) {
                const char *names[MAX_SIBLINGS + 1];
                int k = 0;
                for (const cJSON *s = cur->child; s && k < MAX_SIBLINGS; s = s->next) names[k++] = s->string;
                names[k] = NULL;
                const char *best = io_did_you_mean(key, names);
                if (best)
                    io_errf(err, errlen, "%s: not in the scene (did you mean '%s%s%s'?)", next, done,
                            done[0] ? "." : "", best);
                else
                    io_errf(err, errlen, "%s: not in the scene", next);
                return NULL;
            }
        }
        *node = map_child(&t->map, *node, child, c.index);
        cur = child;
        strcpy(done, next);
    }
    if (r < 0) {
        char clipped[IO_CLIP + 8];
        io_clip(clipped, sizeof clipped, path, strlen(path), IO_CLIP);
        io_errf(err, errlen,
                "%s: malformed path (expected keys joined by '.' and [i] for array elements, e.g. "
                "loads[0].value)",
                clipped);
        return NULL;
    }
    return cur;
}

ancf_status ancf_scene_emit(const char *text, const char *source, const char *const *overrides,
                            int n_overrides, const char *path, char **out, char *err,
                            size_t errlen)
{
    tree t;
    *out = NULL;
    ancf_status st = tree_build(&t, text, source, overrides, n_overrides, err, errlen);
    if (st != ANCF_OK) {
        tree_free(&t);
        return st;
    }
    int node = 0;
    const cJSON *v = t.root;
    if (path && path[0]) v = find_path(&t, path, &node, err, errlen);
    if (!v) {
        tree_free(&t);
        return ANCF_ERR_INVALID;
    }
    sbuf b = {0};
    emit_value(&b, &t, node, v, 0, 0, v == t.root);
    sb_str(&b, "\n");
    tree_free(&t);
    if (b.nomem) {
        ancf_free(b.p);
        io_errf(err, errlen, "%s: out of memory", source ? source : "<string>");
        return ANCF_ERR_NOMEM;
    }
    *out = b.p;
    return ANCF_OK;
}

static void walk(const cJSON *v, const char *path, void (*fn)(void *, const char *, int), void *user)
{
    long i = 0;
    for (const cJSON *c = v->child; c; c = c->next, i++) {
        char sub[JPATH_MAX];
        const int ok = c->string ? jpath_key(sub, sizeof sub, path, c->string, strlen(c->string))
                                 : jpath_index(sub, sizeof sub, path, i);
        if (!ok) continue;
        const int container = cJSON_IsObject(c) || cJSON_IsArray(c);
        fn(user, sub, container);
        if (container) walk(c, sub, fn, user);
    }
}

ancf_status ancf_scene_paths(const char *text, const char *const *overrides, int n_overrides,
                             void (*fn)(void *user, const char *path, int is_container),
                             void *user)
{
    tree t;
    char err[8];
    ancf_status st = tree_build(&t, text, NULL, overrides, n_overrides, err, sizeof err);
    if (st == ANCF_OK) {
        char root[JPATH_MAX] = "";
        walk(t.root, root, fn, user);
    }
    tree_free(&t);
    return st;
}
