/* beam.geometry (line, arc in degrees, closed circle) and the centreline's arc length. */
#include <math.h>

#include "io/scene_schema.h"

#define PI 3.14159265358979323846

static const char *const geometry_types[] = {"line", "arc", "circle", NULL};
static const char *const all_keys[] = {"type", "center", "radius", "start", "end",
                                       "start_angle", "sweep", NULL};
static const char *const line_keys[] = {"type", "start", "end", NULL};
static const char *const arc_keys[] = {"type", "center", "radius", "start_angle", "sweep", NULL};
static const char *const circle_keys[] = {"type", "center", "radius", NULL};

static int member_vec2(sc_ctx *c, const cJSON *g, const char *path, const char *key,
                       double out[2])
{
    char p[JPATH_MAX];
    const cJSON *v;
    if (!sc_require(c, g, path, key, &v)) return 0;
    sc_path_key(p, path, key);
    return sc_vec2(c, v, p, "[x, y]", out);
}

static int member_number(sc_ctx *c, const cJSON *g, const char *path, const char *key,
                         int positive, double *out)
{
    char p[JPATH_MAX];
    const cJSON *v;
    if (!sc_require(c, g, path, key, &v)) return 0;
    sc_path_key(p, path, key);
    return positive ? sc_positive(c, v, p, out) : sc_number(c, v, p, "a number", out);
}

/* Center and radius of an arc or circle, with an extent that stays finite. */
static int center_radius(sc_ctx *c, const cJSON *g, const char *path, ancf_geometry_def *out)
{
    if (!member_vec2(c, g, path, "center", out->center) ||
        !member_number(c, g, path, "radius", 1, &out->radius))
        return 0;
    if (!isfinite(fabs(out->center[0]) + out->radius) ||
        !isfinite(fabs(out->center[1]) + out->radius))
        return sc_fail(c, path, "coordinates too large (center +- radius is not finite)");
    return 1;
}

int sc_parse_geometry(sc_ctx *c, const cJSON *g, const char *path, ancf_geometry_def *out,
                      double *length)
{
    static const char *const *const keysets[] = {line_keys, arc_keys, circle_keys};
    static const char *const what[] = {"a 'line' geometry", "an 'arc' geometry",
                                       "a 'circle' geometry"};
    char p[JPATH_MAX];
    const cJSON *v;
    int t;
    if (!sc_object(c, g, path) || !sc_keys(c, g, path, all_keys, NULL)) return 0;
    if (!sc_require(c, g, path, "type", &v)) return 0;
    sc_path_key(p, path, "type");
    if (!sc_enum(c, v, p, "geometry type", geometry_types, &t)) return 0;
    if (!sc_keys(c, g, path, keysets[t], what[t])) return 0;

    if (t == 0) {
        out->type = ANCF_GEOM_LINE;
        if (!member_vec2(c, g, path, "start", out->start) ||
            !member_vec2(c, g, path, "end", out->end))
            return 0;
        if (out->start[0] == out->end[0] && out->start[1] == out->end[1]) {
            sc_path_key(p, path, "end");
            return sc_fail(c, p, "equals start (a line needs two distinct end points)");
        }
        *length = hypot(out->end[0] - out->start[0], out->end[1] - out->start[1]);
    } else if (t == 1) {
        out->type = ANCF_GEOM_ARC;
        if (!center_radius(c, g, path, out) ||
            !member_number(c, g, path, "start_angle", 0, &out->start_angle_deg) ||
            !member_number(c, g, path, "sweep", 0, &out->sweep_deg))
            return 0;
        if (!(fabs(out->start_angle_deg) <= 360)) { /* a huge angle would overflow to NaN in radians */
            char got[IO_CLIP + 32];
            sc_path_key(p, path, "start_angle");
            sc_got(c, p, sc_member(g, "start_angle"), got, sizeof got);
            return sc_fail(c, p, "expected an angle from -360 to 360 degrees, got %s", got);
        }
        if (out->sweep_deg == 0 || fabs(out->sweep_deg) > 360) {
            char got[IO_CLIP + 32];
            sc_path_key(p, path, "sweep");
            sc_got(c, p, sc_member(g, "sweep"), got, sizeof got);
            return sc_fail(c, p, "expected a nonzero angle from -360 to 360 degrees, got %s",
                           got);
        }
        *length = out->radius * fabs(out->sweep_deg) * (PI / 180);
    } else {
        out->type = ANCF_GEOM_CIRCLE;
        if (!center_radius(c, g, path, out)) return 0;
        *length = 2 * PI * out->radius;
    }
    if (!isfinite(*length) || !(*length > 0))
        return sc_fail(c, path, "the beam's length is not a positive finite number");
    return 1;
}
