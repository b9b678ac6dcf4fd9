/* study (type "path"): arc-length or displacement control, step, stopping criteria, critical
   point detection, equilibria at given loads, Newton settings. */
#include "io/scene_study_path.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "io/scene_schema.h"

#define MAX_STEPS 1000000L
#define MAX_REPORT ((int)(sizeof ((ancf_path_def *)0)->report_loads / sizeof ((ancf_path_def *)0)->report_loads[0]))

static const char *const path_keys[] = {
    "type", "method", "constraint", "control", "step", "max_steps", "max_load_factor",
    "max_displacement", "target_iterations", "max_step_ratio", "detect", "stop_after_critical",
    "report_loads",
    "tolerance", "max_iterations", "linear_solver", NULL};
static const char *const methods[] = {"arc-length", "displacement", NULL};
static const char *const constraints[] = {"cylindrical", "spherical", NULL};
static const char *const control_keys[] = {"at", "component", NULL};
static const char *const components[] = {"x", "y", NULL};
static const char *const linear_solvers[] = {"default", "klu", "cholmod", "umfpack", "dense", NULL};

static int expected(sc_ctx *c, const cJSON *m, const char *p, const char *expect)
{
    char got[IO_CLIP + 32];
    sc_got(c, p, m, got, sizeof got);
    return sc_fail(c, p, "expected %s, got %s", expect, got);
}

/* Optional number member: > 0 (positive) or nonzero; *out untouched when absent. */
static int number_member(sc_ctx *c, const cJSON *v, const char *path, const char *key, int positive,
                         double min, double *out)
{
    char p[JPATH_MAX], expect[64];
    const cJSON *m = sc_member(v, key);
    double x;
    if (!m) return 1;
    sc_path_key(p, path, key);
    if (min > 0)
        snprintf(expect, sizeof expect, "a number >= %g", min);
    else
        snprintf(expect, sizeof expect, positive ? "a positive number" : "a nonzero number");
    if (!sc_number(c, m, p, expect, &x)) return 0;
    if (min > 0 ? !(x >= min) : positive ? !(x > 0) : !(x != 0)) return expected(c, m, p, expect);
    *out = x;
    return 1;
}

static int int_member(sc_ctx *c, const cJSON *v, const char *path, const char *key, int *out)
{
    char p[JPATH_MAX];
    const cJSON *m = sc_member(v, key);
    if (!m) return 1;
    sc_path_key(p, path, key);
    return sc_int(c, m, p, 1, 0, MAX_STEPS, NULL, out);
}

static int parse_control(sc_ctx *c, const cJSON *v, const char *path, ancf_path_def *d)
{
    char p[JPATH_MAX];
    const cJSON *m;
    if (!sc_object(c, v, path) || !sc_keys(c, v, path, control_keys, "a path control")) return 0;
    if (!sc_require(c, v, path, "at", &m)) return 0;
    sc_path_key(p, path, "at");
    if (!sc_parse_at(c, m, p, &d->control)) return 0;
    if (!sc_require(c, v, path, "component", &m)) return 0;
    sc_path_key(p, path, "component");
    if (!sc_enum(c, m, p, "component", components, &d->component)) return 0;
    d->has_control = 1;
    return 1;
}

static int parse_report_loads(sc_ctx *c, const cJSON *v, const char *path, ancf_path_def *d)
{
    char p[JPATH_MAX];
    long i = 0;
    if (!sc_array(c, v, path)) return 0;
    for (const cJSON *e = v->child; e; e = e->next, i++) {
        sc_path_index(p, path, i);
        if (i >= MAX_REPORT) return sc_fail(c, p, "too many loads to report (at most %d)", MAX_REPORT);
        if (!sc_number(c, e, p, "a nonzero number (a load in the units of loads[0])", &d->report_loads[i]))
            return 0;
        if (!(d->report_loads[i] != 0))
            return expected(c, e, p, "a nonzero number (a load in the units of loads[0])");
    }
    d->n_report_loads = (int)i;
    return 1;
}

/* Node index of a point on the beam, or -1 when it lies inside an element (with the model's
   snapping of 1e-9 element lengths, src/fem/model.c). */
static int at_node(const sc_ctx *c, const ancf_at_def *at)
{
    const int ne = c->closed ? c->nodes : c->nodes - 1;
    /* the element count left to the accuracy key (nodes 0): only the ends are known nodes */
    const int last = c->nodes > 0 ? c->nodes - 1 : INT_MAX;
    if (at->kind == ANCF_AT_START) return 0;
    if (at->kind == ANCF_AT_END) return c->closed ? 0 : last;
    if (at->kind == ANCF_AT_NODE) return at->node;
    if (c->nodes == 0) return at->s == 0 ? 0 : at->s == c->length ? (c->closed ? 0 : last) : -1;
    const double k = at->s / (c->length / ne), r = floor(k + 0.5);
    if (fabs(k - r) > 1e-9) return -1;
    return (int)r >= ne && c->closed ? 0 : (int)r;
}

/* Displacement control needs a coordinate the supports leave free: fails when a support at the
   control point fixes the controlled component. */
static int check_controllable(sc_ctx *c, const char *path, const ancf_path_def *d)
{
    static const char *const what[] = {"x", "y"};
    const int node = at_node(c, &d->control);
    if (node < 0) return 1;
    for (int i = 0; i < c->def->n_supports; i++) {
        const ancf_support_def *sp = &c->def->supports[i];
        if (at_node(c, &sp->at) != node) continue;
        const int fixed = sp->type == ANCF_SUPPORT_FIX ? (sp->fix_mask & (1u << d->component)) != 0 : 1;
        if (fixed)
            return sc_fail(c, path,
                           "the %s displacement of this point is fixed by supports[%d]: displacement control "
                           "has nothing to control",
                           what[d->component], i);
    }
    return 1;
}

/* Without "control": the point of loads[0] (the end for gravity) and its larger component. */
static void default_control(const sc_ctx *c, ancf_path_def *d)
{
    const ancf_scene_def *s = c->def;
    memset(&d->control, 0, sizeof d->control);
    d->component = 1;
    if (s->n_loads > 0 && s->loads[0].type != ANCF_LOAD_GRAVITY) {
        d->control = s->loads[0].at;
        if (s->loads[0].type == ANCF_LOAD_FORCE && fabs(s->loads[0].value[0]) > fabs(s->loads[0].value[1]))
            d->component = 0;
    } else if (c->closed) {
        d->control.kind = ANCF_AT_NODE;
    } else {
        d->control.kind = ANCF_AT_END;
        d->control.node = c->nodes - 1;
        d->control.s = c->length;
    }
}

int sc_parse_study_path(sc_ctx *c, const cJSON *v, const char *path, ancf_study_def *out)
{
    char p[JPATH_MAX];
    const cJSON *m;
    ancf_path_def *d = &out->path;
    int k;
    if (!sc_keys(c, v, path, path_keys, "a 'path' study")) return 0;
    memset(d, 0, sizeof *d);
    d->method = 0;
    d->constraint = 0;
    d->max_steps = 100;
    d->target_iterations = 6;
    d->max_step_ratio = 10.0;
    d->detect = 1;
    if ((m = sc_member(v, "method"))) {
        sc_path_key(p, path, "method");
        if (!sc_enum(c, m, p, "path method", methods, &d->method)) return 0;
    }
    if ((m = sc_member(v, "constraint"))) {
        sc_path_key(p, path, "constraint");
        if (d->method != 0)
            return sc_fail(c, p, "only the 'arc-length' method has a constraint (this study uses "
                                 "displacement control)");
        if (!sc_enum(c, m, p, "arc-length constraint", constraints, &d->constraint)) return 0;
    }
    if ((m = sc_member(v, "control"))) {
        sc_path_key(p, path, "control");
        if (!parse_control(c, m, p, d)) return 0;
        if (d->method == 1 && !check_controllable(c, p, d)) return 0;
    } else if (d->method == 1) {
        return sc_fail(c, path,
                       "displacement control needs \"control\": {\"at\": ..., \"component\": \"x\" | \"y\"}, "
                       "the displacement it prescribes");
    } else {
        default_control(c, d);
    }
    if (!number_member(c, v, path, "step", 0, 0, &d->step) ||
        !int_member(c, v, path, "max_steps", &d->max_steps) ||
        !number_member(c, v, path, "max_load_factor", 1, 0, &d->max_load_factor) ||
        !number_member(c, v, path, "max_displacement", 1, 0, &d->max_displacement) ||
        !int_member(c, v, path, "target_iterations", &d->target_iterations) ||
        !number_member(c, v, path, "max_step_ratio", 1, 1.0, &d->max_step_ratio))
        return 0;
    if ((m = sc_member(v, "detect"))) {
        sc_path_key(p, path, "detect");
        if (!cJSON_IsBool(m)) return expected(c, m, p, "true or false");
        d->detect = cJSON_IsTrue(m);
    }
    if (!int_member(c, v, path, "stop_after_critical", &d->stop_after_critical)) return 0;
    if ((m = sc_member(v, "report_loads"))) {
        sc_path_key(p, path, "report_loads");
        if (!parse_report_loads(c, m, p, d)) return 0;
    }
    if ((m = sc_member(v, "tolerance"))) {
        sc_path_key(p, path, "tolerance");
        if (!sc_number(c, m, p, "a number > 0 and < 1", &out->tolerance)) return 0;
        if (!(out->tolerance > 0 && out->tolerance < 1)) return expected(c, m, p, "a number > 0 and < 1");
    }
    if (!int_member(c, v, path, "max_iterations", &out->max_iterations)) return 0;
    if ((m = sc_member(v, "linear_solver"))) {
        sc_path_key(p, path, "linear_solver");
        if (!sc_enum(c, m, p, "linear solver", linear_solvers, &k)) return 0;
        if (d->detect && (k == 1 || k == 3))
            return sc_fail(c, p,
                           "'%s' is an LU and cannot count the tangent's negative pivots, which the "
                           "detection of critical points needs (use 'default', 'cholmod' or 'dense', or "
                           "set \"detect\": false)",
                           linear_solvers[k]);
        strcpy(out->linear_solver, linear_solvers[k]);
    }
    if (c->def->n_loads == 0) {
        sc_path_key(p, path, "type");
        return sc_fail(c, p, "a path study follows the loads scaled by a load factor, but the scene has no "
                             "loads");
    }
    return 1;
}
