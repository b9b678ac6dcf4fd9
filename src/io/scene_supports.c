/* supports: clamped (slope direction or vector), pinned, or a list of fixed coordinates. */
#include <stdio.h>

#include "io/scene_schema.h"

static const char *const support_types[] = {"clamped", "pinned", "fix", NULL};
static const char *const all_keys[] = {"at", "type", "slope", "fix", NULL};
static const char *const clamped_keys[] = {"at", "type", "slope", NULL};
static const char *const pinned_keys[] = {"at", "type", NULL};
static const char *const fix_keys[] = {"at", "type", "fix", NULL};
static const char *const slope_modes[] = {"direction", "vector", NULL};
/* In the order of the ANCF_FIX_* bits. */
static const char *const coordinates[] = {"x", "y", "slope_x", "slope_y", NULL};

static int parse_fix(sc_ctx *c, const cJSON *v, const char *path, unsigned *mask)
{
    char p[JPATH_MAX];
    const cJSON *e;
    long i = 0;
    if (!cJSON_IsArray(v) || !v->child) {
        char got[IO_CLIP + 32];
        sc_got(c, path, v, got, sizeof got);
        return sc_fail(c, path,
                       "expected a non-empty array of 'x', 'y', 'slope_x', 'slope_y', got %s", got);
    }
    *mask = 0;
    for (e = v->child; e; e = e->next, i++) {
        int k;
        sc_path_index(p, path, i);
        if (!sc_enum(c, e, p, "coordinate", coordinates, &k)) return 0;
        if (*mask & (1u << k)) return sc_fail(c, p, "'%s' is listed twice", coordinates[k]);
        *mask |= 1u << k;
    }
    return 1;
}

static int parse_support(sc_ctx *c, const cJSON *v, const char *path, ancf_support_def *out)
{
    static const char *const *const keysets[] = {clamped_keys, pinned_keys, fix_keys};
    static const char *const what[] = {"a 'clamped' support", "a 'pinned' support",
                                       "a 'fix' support"};
    char p[JPATH_MAX];
    const cJSON *m;
    int t;
    if (!sc_object(c, v, path) || !sc_keys(c, v, path, all_keys, NULL)) return 0;
    if ((m = sc_member(v, "type"))) {
        sc_path_key(p, path, "type");
        if (!sc_enum(c, m, p, "support type", support_types, &t)) return 0;
    } else if (sc_member(v, "fix")) {
        t = 2; /* {"at": ..., "fix": [...]} needs no type */
    } else {
        return sc_fail(c, path, "missing required key 'type'");
    }
    if (!sc_keys(c, v, path, keysets[t], what[t])) return 0;
    if (!sc_require(c, v, path, "at", &m)) return 0;
    sc_path_key(p, path, "at");
    if (!sc_parse_at(c, m, p, &out->at)) return 0;
    out->slope_vector = 0;
    out->fix_mask = 0;
    if (t == 0) {
        out->type = ANCF_SUPPORT_CLAMPED;
        if ((m = sc_member(v, "slope"))) {
            int k;
            sc_path_key(p, path, "slope");
            if (!sc_enum(c, m, p, "slope mode", slope_modes, &k)) return 0;
            out->slope_vector = k == 1;
        }
    } else if (t == 1) {
        out->type = ANCF_SUPPORT_PINNED;
    } else {
        out->type = ANCF_SUPPORT_FIX;
        if (!sc_require(c, v, path, "fix", &m)) return 0;
        sc_path_key(p, path, "fix");
        if (!parse_fix(c, m, p, &out->fix_mask)) return 0;
    }
    return 1;
}

int sc_parse_supports(sc_ctx *c, const cJSON *v, const char *path)
{
    char p[JPATH_MAX];
    const cJSON *e;
    int n, i = 0;
    if (!sc_array(c, v, path)) return 0;
    n = cJSON_GetArraySize(v);
    if (n > ANCF_MAX_SUPPORTS)
        return sc_fail(c, path, "too many supports: %d (the limit is %d)", n, ANCF_MAX_SUPPORTS);
    for (e = v->child; e; e = e->next, i++) {
        sc_path_index(p, path, i);
        if (!parse_support(c, e, p, &c->def->supports[i])) return 0;
    }
    c->def->n_supports = n;
    return 1;
}
