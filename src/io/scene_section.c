/* beam.section: geometric {E, width, height [, density]} or resultant {EA, EI [, rhoA]}. */
/* The two forms are never mixed; EA, EI, EI4 and rhoA are derived from the geometric one. */
#include <math.h>
#include <string.h>

#include "io/scene_schema.h"

/* Geometric keys first (N_GEOMETRIC of them), then the resultants. */
static const char *const section_keys[] = {"E", "width", "height", "density",
                                           "EA", "EI", "rhoA", NULL};
#define N_GEOMETRIC 4

static int key_index(const char *key)
{
    int i;
    for (i = 0; section_keys[i]; i++)
        if (strcmp(section_keys[i], key) == 0) return i;
    return -1;
}

/* Member key: required (fails when missing) or optional (*out untouched when missing). */
static int member_positive(sc_ctx *c, const cJSON *s, const char *path, const char *key,
                           int required, double *out)
{
    char p[JPATH_MAX];
    const cJSON *v = sc_member(s, key);
    if (!v) return required ? sc_require(c, s, path, key, &v) : 1;
    sc_path_key(p, path, key);
    return sc_positive(c, v, p, out);
}

static int derived_ok(sc_ctx *c, const char *path, const char *what, double v)
{
    if (isfinite(v) && v > 0) return 1;
    return sc_fail(c, path, "the derived %s is not a positive finite number (check the magnitudes)",
                   what);
}

int sc_parse_section(sc_ctx *c, const cJSON *s, const char *path, ancf_section_def *out)
{
    const cJSON *m, *first = NULL;
    int geometric = -1;
    if (!sc_object(c, s, path) || !sc_keys(c, s, path, section_keys, NULL)) return 0;
    for (m = s->child; m; m = m->next) {
        int g = key_index(m->string) < N_GEOMETRIC;
        if (!first) {
            first = m;
            geometric = g;
        } else if (g != geometric) {
            return sc_fail_member(c, path, m->string, 0,
                                  "cannot be combined with '%s': give either E, width, height "
                                  "[, density] or EA, EI [, rhoA]",
                                  first->string);
        }
    }
    if (!first)
        return sc_fail(c, path,
                       "expected E, width, height [, density] or EA, EI [, rhoA], got an empty "
                       "object");
    memset(out, 0, sizeof *out);
    out->geometric = geometric;
    if (geometric) {
        double w, h;
        if (!member_positive(c, s, path, "E", 1, &out->E) ||
            !member_positive(c, s, path, "width", 1, &out->width) ||
            !member_positive(c, s, path, "height", 1, &out->height) ||
            !member_positive(c, s, path, "density", 0, &out->density))
            return 0;
        w = out->width;
        h = out->height;
        out->EA = out->E * w * h;
        out->EI = out->E * w * h * h * h / 12;
        out->EI4 = out->E * w * h * h * h * h * h / 80;
        out->rhoA = out->density * w * h;
        if (!derived_ok(c, path, "EA = E*width*height", out->EA) ||
            !derived_ok(c, path, "EI = E*width*height^3/12", out->EI) ||
            !derived_ok(c, path, "EI4 = E*width*height^5/80", out->EI4) ||
            (out->density > 0 && !derived_ok(c, path, "rhoA = density*width*height", out->rhoA)))
            return 0;
    } else {
        if (!member_positive(c, s, path, "EA", 1, &out->EA) ||
            !member_positive(c, s, path, "EI", 1, &out->EI) ||
            !member_positive(c, s, path, "rhoA", 0, &out->rhoA))
            return 0;
    }
    return 1;
}
