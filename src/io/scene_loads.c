/* loads: a point force [Fx, Fy], a point torque, or gravity [gx, gy] over the whole beam. */
#include "io/scene_schema.h"

static const char *const load_types[] = {"force", "torque", "gravity", NULL};
static const char *const all_keys[] = {"type", "at", "value", NULL};
static const char *const point_keys[] = {"type", "at", "value", NULL};
static const char *const gravity_keys[] = {"type", "value", NULL};

static int parse_load(sc_ctx *c, const cJSON *v, const char *path, ancf_load_def *out)
{
    static const char *const *const keysets[] = {point_keys, point_keys, gravity_keys};
    static const char *const what[] = {"a 'force' load", "a 'torque' load", "a 'gravity' load"};
    char p[JPATH_MAX];
    const cJSON *m;
    int t;
    if (!sc_object(c, v, path) || !sc_keys(c, v, path, all_keys, NULL)) return 0;
    if (!sc_require(c, v, path, "type", &m)) return 0;
    sc_path_key(p, path, "type");
    if (!sc_enum(c, m, p, "load type", load_types, &t)) return 0;
    if (!sc_keys(c, v, path, keysets[t], what[t])) return 0;
    out->type = t == 0 ? ANCF_LOAD_FORCE : t == 1 ? ANCF_LOAD_TORQUE : ANCF_LOAD_GRAVITY;
    if (t != 2) {
        if (!sc_require(c, v, path, "at", &m)) return 0;
        sc_path_key(p, path, "at");
        if (!sc_parse_at(c, m, p, &out->at)) return 0;
    }
    if (!sc_require(c, v, path, "value", &m)) return 0;
    sc_path_key(p, path, "value");
    out->value[0] = out->value[1] = 0;
    if (t == 0) return sc_vec2(c, m, p, "[Fx, Fy]", out->value);
    if (t == 1) return sc_number(c, m, p, "a number (torque)", &out->value[0]);
    if (!sc_vec2(c, m, p, "[gx, gy]", out->value)) return 0;
    if (!(c->def->section.rhoA > 0))
        return sc_fail(c, path,
                       "gravity needs the beam's mass: give beam.section.density (or rhoA)");
    return 1;
}

int sc_parse_loads(sc_ctx *c, const cJSON *v, const char *path)
{
    char p[JPATH_MAX];
    const cJSON *e;
    int n, i = 0;
    if (!sc_array(c, v, path)) return 0;
    n = cJSON_GetArraySize(v);
    if (n > ANCF_MAX_LOADS)
        return sc_fail(c, path, "too many loads: %d (the limit is %d)", n, ANCF_MAX_LOADS);
    for (e = v->child; e; e = e->next, i++) {
        sc_path_index(p, path, i);
        if (!parse_load(c, e, p, &c->def->loads[i])) return 0;
    }
    c->def->n_loads = n;
    return 1;
}
