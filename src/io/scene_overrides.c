/* --set overrides: "json.path=value" strings applied to the parsed tree before validation. */
#include "io/scene_overrides.h"

#include <string.h>

#include "io/io_text.h"
#include "io/json_alloc.h"
#include "io/json_path.h"

static const char *kind_of(const cJSON *v)
{
    if (cJSON_IsObject(v)) return "an object";
    if (cJSON_IsArray(v)) return "an array";
    if (cJSON_IsString(v)) return "a string";
    if (cJSON_IsNumber(v)) return "a number";
    if (cJSON_IsBool(v)) return "a boolean";
    return "null";
}

static int only_space(const char *s, size_t from, size_t len)
{
    for (; from < len; from++)
        if ((unsigned char)s[from] > 32) return 0;
    return 1;
}

/* The value as a cJSON item: JSON when it parses, else the text as a string. *is_json says
   which; NULL with *st and err set on failure. */
static cJSON *parse_value(const char *text, const char *path, int *is_json, ancf_status *st,
                          char *err, size_t errlen)
{
    size_t len = strlen(text), i = 0;
    const char *end = NULL;
    io_json_begin();
    cJSON *item = cJSON_ParseWithLengthOpts(text, len + 1, &end, 0);
    if (!item && io_json_out_of_memory()) {
        io_errf(err, errlen, "--set %s: out of memory", path);
        *st = ANCF_ERR_NOMEM;
        return NULL;
    }
    if (item && end && !only_space(text, (size_t)(end - text), len)) {
        cJSON_Delete(item);
        item = NULL;
    }
    *is_json = item != NULL;
    if (item) return item;
    while (i < len && (unsigned char)text[i] <= 32) i++;
    if (i < len && (text[i] == '{' || text[i] == '[' || text[i] == '"')) {
        char near[IO_CLIP + 8];
        size_t at = end && end >= text && (size_t)(end - text) < len ? (size_t)(end - text) : len;
        if (at == len) {
            io_errf(err, errlen, "--set %s: invalid JSON value (unexpected end)", path);
        } else {
            io_clip(near, sizeof near, text + at, strlen(text + at), 20);
            io_errf(err, errlen, "--set %s: invalid JSON value near '%s'", path, near);
        }
        *st = ANCF_ERR_INVALID;
        return NULL;
    }
    item = cJSON_CreateString(text);
    if (!item) {
        io_errf(err, errlen, "--set %s: out of memory", path);
        *st = ANCF_ERR_NOMEM;
    }
    return item;
}

static ancf_status nomem(char *err, size_t errlen, const char *path)
{
    io_errf(err, errlen, "--set %s: out of memory", path);
    return ANCF_ERR_NOMEM;
}

static ancf_status apply_one(cJSON *root, jl_map *m, const char *s, int k, char *err,
                             size_t errlen)
{
    jpath_comp comps[JL_MAX_DEPTH];
    char full[JPATH_MAX], prefix[JPATH_MAX], key[JPATH_MAX], clipped[IO_CLIP + 8];
    const char *eq = strchr(s, '='), *p = s;
    cJSON *cur = root, *item;
    int nc = 0, r, i, node = 0, is_json;
    ancf_status st = ANCF_OK;

    if (!eq) {
        io_clip(clipped, sizeof clipped, s, strlen(s), IO_CLIP);
        io_errf(err, errlen, "--set %s: malformed override (expected json.path=value)", clipped);
        return ANCF_ERR_INVALID;
    }
    while ((r = jpath_next(&p, s, eq, &comps[nc])) == 1)
        if (++nc == JL_MAX_DEPTH) break;
    if (r != 0 || nc == 0) {
        io_clip(clipped, sizeof clipped, s, strlen(s), IO_CLIP);
        io_errf(err, errlen,
                "--set %s: malformed path (expected keys joined by '.' and [i] for array "
                "elements, e.g. loads[0].value=[0, -1])",
                clipped);
        return ANCF_ERR_INVALID;
    }
    io_clip(clipped, sizeof clipped, s, (size_t)(eq - s), IO_CLIP);
    if ((size_t)(eq - s) >= JPATH_MAX) {
        io_errf(err, errlen, "--set %s: path too long", clipped);
        return ANCF_ERR_INVALID;
    }
    full[0] = '\0';
    for (i = 0; i < nc; i++) {
        strcpy(prefix, full);
        if (comps[i].index >= 0)
            jpath_index(full, sizeof full, prefix, comps[i].index);
        else
            jpath_key(full, sizeof full, prefix, comps[i].key, comps[i].key_len);
    }

    item = parse_value(eq + 1, full, &is_json, &st, err, errlen);
    if (!item) return st;

    prefix[0] = '\0';
    for (i = 0; i < nc; i++) {
        const jpath_comp *c = &comps[i];
        const char *where = prefix[0] ? prefix : "the scene";
        cJSON *child = NULL;
        int last = i == nc - 1, mchild, ok;
        if (c->index < 0) {
            if (!cJSON_IsObject(cur)) {
                io_errf(err, errlen, "--set %s: %s is %s, not an object", full, where,
                        kind_of(cur));
                cJSON_Delete(item);
                return ANCF_ERR_INVALID;
            }
            memcpy(key, c->key, c->key_len);
            key[c->key_len] = '\0';
            child = cJSON_GetObjectItemCaseSensitive(cur, key);
        } else {
            int size;
            if (!cJSON_IsArray(cur)) {
                io_errf(err, errlen, "--set %s: %s is %s, not an array", full, where,
                        kind_of(cur));
                cJSON_Delete(item);
                return ANCF_ERR_INVALID;
            }
            size = cJSON_GetArraySize(cur);
            if (c->index > size) {
                io_errf(err, errlen,
                        "--set %s: index %ld is past the end of %s (%d element%s; [%d] appends)",
                        full, c->index, where, size, size == 1 ? "" : "s", size);
                cJSON_Delete(item);
                return ANCF_ERR_INVALID;
            }
            if (c->index < size) child = cJSON_GetArrayItem(cur, (int)c->index);
        }
        mchild = child ? jl_child(m, node, c) : -1;
        if (last) {
            if (child)
                ok = c->index < 0 ? cJSON_ReplaceItemInObjectCaseSensitive(cur, key, item)
                                  : cJSON_ReplaceItemViaPointer(cur, child, item);
            else
                ok = c->index < 0 ? cJSON_AddItemToObject(cur, key, item)
                                  : cJSON_AddItemToArray(cur, item);
            if (!ok) {
                cJSON_Delete(item);
                return nomem(err, errlen, full);
            }
            /* cJSON 1.7.15 replaces an object member even when copying its key failed: the
               item is then in the tree without a name (the caller deletes the tree) */
            if (child && c->index < 0 && !item->string) return nomem(err, errlen, full);
            if (mchild < 0 && (mchild = jl_add_child(m, node, c, k)) < 0)
                return nomem(err, errlen, full);
            jl_reset(m, mchild, k);
            if (is_json) {
                const char *text = eq + 1;
                int line = 0;
                jl_result jr = jl_scan(m, mchild, text, strlen(text), k, nc, &line);
                if (jr == JL_TOO_DEEP) {
                    io_errf(err, errlen, "--set %s: nesting deeper than %d levels", full,
                            JL_MAX_DEPTH);
                    return ANCF_ERR_INVALID;
                }
                if (jr != JL_OK) return nomem(err, errlen, full);
            }
            return ANCF_OK;
        }
        if (!child) {
            child = comps[i + 1].index < 0 ? cJSON_CreateObject() : cJSON_CreateArray();
            ok = child && (c->index < 0 ? cJSON_AddItemToObject(cur, key, child)
                                        : cJSON_AddItemToArray(cur, child));
            if (!ok) {
                cJSON_Delete(child);
                cJSON_Delete(item);
                return nomem(err, errlen, full);
            }
        }
        if (mchild < 0 && (mchild = jl_add_child(m, node, c, k)) < 0) {
            cJSON_Delete(item);
            return nomem(err, errlen, full);
        }
        cur = child;
        node = mchild;
        {
            char next[JPATH_MAX];
            if (c->index >= 0)
                jpath_index(next, sizeof next, prefix, c->index);
            else
                jpath_key(next, sizeof next, prefix, c->key, c->key_len);
            strcpy(prefix, next);
        }
    }
    cJSON_Delete(item); /* not reached: the last component returns */
    return ANCF_OK;
}

ancf_status io_apply_overrides(cJSON *root, jl_map *m, const char *const *overrides, int n,
                               char *err, size_t errlen)
{
    int k;
    for (k = 0; k < n; k++) {
        ancf_status st;
        if (!overrides[k]) {
            io_errf(err, errlen, "--set (null): malformed override (expected json.path=value)");
            return ANCF_ERR_INVALID;
        }
        st = apply_one(root, m, overrides[k], k, err, errlen);
        if (st != ANCF_OK) return st;
    }
    return ANCF_OK;
}
