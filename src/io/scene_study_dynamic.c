/* study (type "dynamic"): integrator, dt, t_end, output_every, rho_inf, Newton, adaptive
   stepping, initial velocity, output points, CSV file. */
#include "io/scene_study_dynamic.h"

#include <stdio.h>
#include <string.h>

#include "io/scene_schema.h"

static const char *const dynamic_keys[] = {
    "type", "integrator", "dt", "t_end", "output_every", "rho_inf", "newton", "tolerance",
    "max_iterations", "linear_solver", "adaptive", "error_tolerance", "dt_min", "dt_max",
    "initial_velocity", "points", "csv", NULL};
/* In the order of ancf_dyn_integrator / ancf_dyn_newton (src/solve/dynamics.h). */
static const char *const integrators[] = {"trapezoidal", "generalized-alpha", "explicit", NULL};
static const char *const newton_modes[] = {"modified", "full", NULL};
static const char *const linear_solvers[] = {"default", "klu", "cholmod", "umfpack", "dense", NULL};
static const char *const velocity_keys[] = {"velocity", "angular_velocity", "center", NULL};

/* Fixed steps t_end / dt at most: beyond it the run would not end in any useful time (and the
   step count would overflow); adaptive runs take dt only as their first step. */
#define MAX_FIXED_STEPS 1e9

#define MAX_POINTS ((int)(sizeof ((ancf_dynamic_def *)0)->points / sizeof ((ancf_dynamic_def *)0)->points[0]))

/* Fails with "expected EXPECT, got ..." for the value m at path p. */
static int expected(sc_ctx *c, const cJSON *m, const char *p, const char *expect)
{
    char got[IO_CLIP + 32];
    sc_got(c, p, m, got, sizeof got);
    return sc_fail(c, p, "expected %s, got %s", expect, got);
}

/* Optional number member key of v: *out untouched when absent; lo < x (or lo <= x with
   closed_lo) and x <= hi, else "expected EXPECT". */
static int number_member(sc_ctx *c, const cJSON *v, const char *path, const char *key, double lo, int closed_lo,
                         double hi, const char *expect, double *out)
{
    char p[JPATH_MAX];
    const cJSON *m = sc_member(v, key);
    double x;
    if (!m) return 1;
    sc_path_key(p, path, key);
    if (!sc_number(c, m, p, expect, &x)) return 0;
    if (!(closed_lo ? x >= lo : x > lo) || !(x <= hi)) return expected(c, m, p, expect);
    *out = x;
    return 1;
}

static int parse_velocity(sc_ctx *c, const cJSON *v, const char *path, ancf_dynamic_def *d)
{
    char p[JPATH_MAX];
    const cJSON *m;
    if (!sc_object(c, v, path) || !sc_keys(c, v, path, velocity_keys, "an initial velocity")) return 0;
    d->has_velocity = 1;
    if ((m = sc_member(v, "velocity"))) {
        sc_path_key(p, path, "velocity");
        if (!sc_vec2(c, m, p, "[vx, vy]", d->velocity)) return 0;
    }
    if ((m = sc_member(v, "angular_velocity"))) {
        sc_path_key(p, path, "angular_velocity");
        if (!sc_number(c, m, p, "a number (rad/s)", &d->angular_velocity)) return 0;
    }
    if ((m = sc_member(v, "center"))) {
        sc_path_key(p, path, "center");
        if (!sc_vec2(c, m, p, "[x, y]", d->center)) return 0;
    }
    return 1;
}

static int parse_points(sc_ctx *c, const cJSON *v, const char *path, ancf_dynamic_def *d)
{
    char p[JPATH_MAX];
    long i = 0;
    if (!sc_array(c, v, path)) return 0;
    for (const cJSON *e = v->child; e; e = e->next, i++) {
        sc_path_index(p, path, i);
        if (i >= MAX_POINTS) return sc_fail(c, p, "too many output points (at most %d)", MAX_POINTS);
        if (!sc_parse_at(c, e, p, &d->points[i])) return 0;
    }
    d->n_points = (int)i;
    return 1;
}

int sc_parse_study_dynamic(sc_ctx *c, const cJSON *v, const char *path, ancf_study_def *out)
{
    char p[JPATH_MAX];
    const cJSON *m;
    ancf_dynamic_def *d = &out->dynamic;
    memset(d, 0, sizeof *d);
    d->rho_inf = 0.8;
    if (!sc_keys(c, v, path, dynamic_keys, "a 'dynamic' study")) return 0;
    if (!(c->def->section.rhoA > 0)) {
        sc_path_key(p, path, "type");
        return sc_fail(c, p, "a dynamic study needs a mass: give beam.section.density or rhoA");
    }
    if ((m = sc_member(v, "integrator"))) {
        sc_path_key(p, path, "integrator");
        if (!sc_enum(c, m, p, "integrator", integrators, &d->integrator)) return 0;
    }
    /* with an accuracy key dt may be left to the program (dt stays 0, and the checks against
       it wait for the chosen step: src/app/accuracy.c) */
    const int dt_open = c->accuracy && !sc_member(v, "dt");
    if (!dt_open) {
        if (!sc_require(c, v, path, "dt", &m)) return 0;
        sc_path_key(p, path, "dt");
        if (!sc_positive(c, m, p, &d->dt)) return 0;
    }
    if (!sc_require(c, v, path, "t_end", &m)) return 0;
    if (!number_member(c, v, path, "t_end", 0, 1, 1e12, "a number >= 0", &d->t_end)) return 0;
    d->output_every = d->dt;
    if ((m = sc_member(v, "output_every"))) {
        char expect[64];
        if (dt_open)
            snprintf(expect, sizeof expect, "a positive number");
        else
            snprintf(expect, sizeof expect, "a number >= dt (%.9g)", d->dt);
        if (!number_member(c, v, path, "output_every", d->dt * (1 - 1e-12), !dt_open, 1e12, expect,
                           &d->output_every))
            return 0;
    }
    if (!number_member(c, v, path, "rho_inf", 0, 1, 1, "a number from 0 to 1", &d->rho_inf)) return 0;
    if ((m = sc_member(v, "newton"))) {
        sc_path_key(p, path, "newton");
        if (!sc_enum(c, m, p, "Newton mode", newton_modes, &d->newton)) return 0;
    }
    if (!number_member(c, v, path, "tolerance", 0, 0, 0.1, "a number > 0 and <= 0.1", &d->tolerance)) return 0;
    if ((m = sc_member(v, "max_iterations"))) {
        sc_path_key(p, path, "max_iterations");
        if (!sc_int(c, m, p, 1, 0, 1000, NULL, &d->max_iterations)) return 0;
    }
    if ((m = sc_member(v, "linear_solver"))) {
        int k;
        sc_path_key(p, path, "linear_solver");
        if (!sc_enum(c, m, p, "linear solver", linear_solvers, &k)) return 0;
        strcpy(out->linear_solver, linear_solvers[k]);
    }
    if ((m = sc_member(v, "adaptive"))) {
        sc_path_key(p, path, "adaptive");
        if (!cJSON_IsBool(m)) return expected(c, m, p, "true or false");
        d->adaptive = cJSON_IsTrue(m);
        if (d->adaptive && d->integrator == 2)
            return sc_fail(c, p, "adaptive stepping is for the implicit integrators ('trapezoidal', "
                                 "'generalized-alpha'), not 'explicit'");
    }
    if (!number_member(c, v, path, "error_tolerance", 0, 0, 0.1, "a number > 0 and <= 0.1", &d->error_tolerance))
        return 0;
    {
        /* 0 = the default (dt * 1e-6, output_every) */
        char expect[80];
        snprintf(expect, sizeof expect, "a number from 0 (default) to dt (%.9g)", d->dt);
        if (dt_open) snprintf(expect, sizeof expect, "a number >= 0 (0: default)");
        if (!number_member(c, v, path, "dt_min", 0, 1, dt_open ? 1e12 : d->dt, expect, &d->dt_min)) return 0;
        snprintf(expect, sizeof expect, "0 (default) or a number >= dt (%.9g)", d->dt);
        if (dt_open) snprintf(expect, sizeof expect, "a number >= 0 (0: default)");
        if ((m = sc_member(v, "dt_max"))) {
            sc_path_key(p, path, "dt_max");
            if (!sc_number(c, m, p, expect, &d->dt_max)) return 0;
            if (!(d->dt_max == 0 || (d->dt_max >= d->dt && d->dt_max <= 1e12))) return expected(c, m, p, expect);
        }
    }
    if (!dt_open && !d->adaptive && !(d->t_end / d->dt <= MAX_FIXED_STEPS)) {
        sc_path_key(p, path, "dt");
        return sc_fail(c, p, "too small for t_end = %.9g s: %.3g fixed steps (the limit is %.0f; raise dt or "
                             "use adaptive stepping)", d->t_end, d->t_end / d->dt, MAX_FIXED_STEPS);
    }
    if ((m = sc_member(v, "initial_velocity"))) {
        sc_path_key(p, path, "initial_velocity");
        if (!parse_velocity(c, m, p, d)) return 0;
    }
    if ((m = sc_member(v, "points"))) {
        sc_path_key(p, path, "points");
        if (!parse_points(c, m, p, d)) return 0;
    }
    if ((m = sc_member(v, "csv"))) {
        sc_path_key(p, path, "csv");
        if (!sc_string(c, m, p, d->csv, sizeof d->csv)) return 0;
        if (!d->csv[0]) return expected(c, m, p, "a file name");
    }
    return 1;
}
