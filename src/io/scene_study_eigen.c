/* study (type "eigen"): modes, about, solver, shift, tolerances, amplitude, buckling, load path. */
#include "io/scene_study_eigen.h"

#include <stdio.h>
#include <string.h>

#include "io/scene_schema.h"

static const char *const eigen_keys[] = {
    "type", "modes", "about", "solver", "vibration", "shift", "rigid_tolerance",
    "degenerate_tolerance", "amplitude", "buckling", "load_path", "load_steps", "tolerance",
    "max_iterations", "linear_solver", NULL};
static const char *const path_keys[] = {"steps", "max_load_factor", NULL};
static const char *const abouts[] = {"reference", "static", NULL};
static const char *const solvers[] = {"auto", "dense", "sparse", NULL};
static const char *const linear_solvers[] = {"default", "klu", "cholmod", "umfpack", "dense", NULL};

#define MAX_MODES 1000
#define MAX_STEPS 1000000L

/* Fails with "expected EXPECT, got ..." for the value m at path p. */
static int expected(sc_ctx *c, const cJSON *m, const char *p, const char *expect)
{
    char got[IO_CLIP + 32];
    sc_got(c, p, m, got, sizeof got);
    return sc_fail(c, p, "expected %s, got %s", expect, got);
}

/* Optional number member key of v within (lo, hi) (open bounds); *out untouched when absent. */
static int number_member(sc_ctx *c, const cJSON *v, const char *path, const char *key, double lo, double hi,
                         const char *expect, double *out)
{
    char p[JPATH_MAX];
    const cJSON *m = sc_member(v, key);
    double x;
    if (!m) return 1;
    sc_path_key(p, path, key);
    if (!sc_number(c, m, p, expect, &x)) return 0;
    if (!(x > lo && x < hi)) return expected(c, m, p, expect);
    *out = x;
    return 1;
}

/* Optional boolean member key of v. */
static int bool_member(sc_ctx *c, const cJSON *v, const char *path, const char *key, int *out)
{
    char p[JPATH_MAX];
    const cJSON *m = sc_member(v, key);
    if (!m) return 1;
    sc_path_key(p, path, key);
    if (!cJSON_IsBool(m)) return expected(c, m, p, "true or false");
    *out = cJSON_IsTrue(m) ? 1 : 0;
    return 1;
}

static int parse_load_path(sc_ctx *c, const cJSON *v, const char *path, ancf_eigen_def *e)
{
    char p[JPATH_MAX];
    const cJSON *m;
    if (!sc_object(c, v, path) || !sc_keys(c, v, path, path_keys, "a load path")) return 0;
    e->path_steps = 10;
    e->path_max_load_factor = 1.0;
    if ((m = sc_member(v, "steps"))) {
        sc_path_key(p, path, "steps");
        if (!sc_int(c, m, p, 1, 0, 10000, NULL, &e->path_steps)) return 0;
    }
    return number_member(c, v, path, "max_load_factor", 0, 1e12, "a positive number",
                         &e->path_max_load_factor);
}

int sc_parse_study_eigen(sc_ctx *c, const cJSON *v, const char *path, ancf_study_def *out)
{
    char p[JPATH_MAX];
    const cJSON *m;
    ancf_eigen_def *e = &out->eigen;
    memset(e, 0, sizeof *e);
    e->modes = 6;
    e->vibration = 1;
    e->amplitude = 0.05;
    strcpy(e->solver, "auto");
    if (!sc_keys(c, v, path, eigen_keys, "an 'eigen' study")) return 0;
    if ((m = sc_member(v, "modes"))) {
        sc_path_key(p, path, "modes");
        if (!sc_int(c, m, p, 1, 0, MAX_MODES, NULL, &e->modes)) return 0;
    }
    if ((m = sc_member(v, "about"))) {
        sc_path_key(p, path, "about");
        if (!sc_enum(c, m, p, "configuration", abouts, &e->about_static)) return 0;
    }
    if ((m = sc_member(v, "solver"))) {
        int k;
        sc_path_key(p, path, "solver");
        if (!sc_enum(c, m, p, "eigensolver", solvers, &k)) return 0;
        strcpy(e->solver, solvers[k]);
    }
    if (!bool_member(c, v, path, "vibration", &e->vibration)) return 0;
    if (!number_member(c, v, path, "shift", -1e300, 0, "a negative number (rad^2/s^2)", &e->shift)) return 0;
    if (!number_member(c, v, path, "rigid_tolerance", 0, 1, "a number > 0 and < 1", &e->rigid_tolerance))
        return 0;
    if (!number_member(c, v, path, "degenerate_tolerance", 0, 1, "a number > 0 and < 1",
                       &e->degenerate_tolerance))
        return 0;
    if (!number_member(c, v, path, "amplitude", 0, 1e6, "a positive number (fraction of the beam length)",
                       &e->amplitude))
        return 0;
    if (!bool_member(c, v, path, "buckling", &e->buckling)) return 0;
    if ((m = sc_member(v, "load_path"))) {
        sc_path_key(p, path, "load_path");
        if (!parse_load_path(c, m, p, e)) return 0;
    }
    if ((m = sc_member(v, "load_steps"))) {
        sc_path_key(p, path, "load_steps");
        if (!sc_int(c, m, p, 1, 0, MAX_STEPS, NULL, &out->load_steps)) return 0;
    }
    if (!number_member(c, v, path, "tolerance", 0, 1, "a number > 0 and < 1", &out->tolerance)) return 0;
    if ((m = sc_member(v, "max_iterations"))) {
        sc_path_key(p, path, "max_iterations");
        if (!sc_int(c, m, p, 1, 0, MAX_STEPS, NULL, &out->max_iterations)) return 0;
    }
    if ((m = sc_member(v, "linear_solver"))) {
        int k;
        sc_path_key(p, path, "linear_solver");
        if (!sc_enum(c, m, p, "linear solver", linear_solvers, &k)) return 0;
        strcpy(out->linear_solver, linear_solvers[k]);
    }
    if (!e->vibration && !e->buckling && e->path_steps == 0) {
        sc_path_key(p, path, "vibration");
        return sc_fail(c, p, "nothing to compute: with \"vibration\": false ask for \"buckling\": true "
                             "or a \"load_path\"");
    }
    {
        const char *needs = e->buckling ? "buckling" : e->path_steps > 0 ? "load_path" : NULL;
        if (needs && c->def->n_loads == 0) {
            sc_path_key(p, path, needs);
            return sc_fail(c, p, "needs a load pattern, but the scene has no loads");
        }
    }
    if (e->vibration && !(c->def->section.rhoA > 0)) {
        sc_path_key(p, path, "type");
        return sc_fail(c, p, "vibration modes need a mass: give beam.section.density or rhoA "
                             "(or set \"vibration\": false for buckling only)");
    }
    return 1;
}
