/* accuracy: the quantity and tolerance a scene is sized to, and what the program chooses. */
#include <stdio.h>
#include <string.h>

#include "io/did_you_mean.h"
#include "io/scene_schema.h"

#define MAX_ELEMENTS 1000000L

static const char *const accuracy_keys[] = {"quantity", "tolerance", "start_elements", "max_elements",
                                            "start_dt", "min_dt", NULL};
/* The spellings for "did you mean" (frequency also takes ":K"). */
static const char *const quantity_names[] = {"tip", "tip.x", "tip.y", "critical-load", "frequency", NULL};
static const char *const study_names[] = {"static", "path", "eigen", "dynamic"};

static int expected(sc_ctx *c, const cJSON *m, const char *p, const char *expect)
{
    char got[IO_CLIP + 32];
    sc_got(c, p, m, got, sizeof got);
    return sc_fail(c, p, "expected %s, got %s", expect, got);
}

static int parse_quantity(sc_ctx *c, const cJSON *m, const char *p, ancf_quantity_def *q)
{
    char clipped[IO_CLIP + 8];
    const char *hint;
    if (!cJSON_IsString(m)) return expected(c, m, p, "a quantity name (" ANCF_QUANTITY_NAMES ")");
    if (ancf_quantity_parse(m->valuestring, q)) return 1;
    io_clip(clipped, sizeof clipped, m->valuestring, strlen(m->valuestring), IO_CLIP);
    hint = io_did_you_mean(m->valuestring, quantity_names);
    if (hint) return sc_fail(c, p, "unknown quantity '%s' (did you mean '%s'?)", clipped, hint);
    return sc_fail(c, p, "unknown quantity '%s' (expected " ANCF_QUANTITY_NAMES ")", clipped);
}

/* The quantity must be one the scene's study produces (ancf_quantity_fits). */
static int check_fits(sc_ctx *c, const char *p, const ancf_quantity_def *q)
{
    const ancf_study_def *s = &c->def->study;
    const char *need;
    char name[32];
    const int ok = ancf_quantity_fits(q, (int)s->type, s->eigen.vibration, &need);
    if (ok) return 1;
    ancf_quantity_name(q, name, sizeof name);
    if (q->kind == ANCF_Q_FREQUENCY && s->type == ANCF_STUDY_EIGEN)
        return sc_fail(c, p, "quantity '%s' needs %s (this eigen study computes no vibration modes)", name, need);
    return sc_fail(c, p, "quantity '%s' needs %s, not the scene's '%s' study", name, need, study_names[s->type]);
}

/* A key of the other sizing mode: an error rather than silently ignored. */
static int wrong_mode(sc_ctx *c, const cJSON *v, const char *path, const char *key, int size_dt)
{
    char p[JPATH_MAX];
    if (!sc_member(v, key)) return 1;
    sc_path_key(p, path, key);
    return sc_fail(c, p, size_dt ? "only for sizing beam.elements; this scene sizes study.dt"
                                 : "only for sizing study.dt (a dynamic study without dt); this scene sizes "
                                   "beam.elements");
}

static int parse_elements_keys(sc_ctx *c, const cJSON *v, const char *path, ancf_accuracy_def *a)
{
    char p[JPATH_MAX];
    const cJSON *m;
    const long lo = c->closed ? 3 : 1;
    a->start_elements = c->closed ? 3 : 2;
    if ((m = sc_member(v, "start_elements"))) {
        sc_path_key(p, path, "start_elements");
        if (!sc_int(c, m, p, lo, 0, MAX_ELEMENTS / 4, NULL, &a->start_elements)) return 0;
    }
    if ((m = sc_member(v, "max_elements"))) {
        char expect[96];
        sc_path_key(p, path, "max_elements");
        snprintf(expect, sizeof expect, "an integer >= 4 x start_elements = %d (three meshes are compared)",
                 4 * a->start_elements);
        if (!sc_int(c, m, p, 4L * a->start_elements, 0, MAX_ELEMENTS, expect, &a->max_elements)) return 0;
    } else if (a->max_elements < 4 * a->start_elements) {
        sc_path_key(p, path, "start_elements");
        return sc_fail(c, p, "at most max_elements / 4 = %d (the default max_elements is %d; three meshes are compared)",
                       a->max_elements / 4, a->max_elements);
    }
    return 1;
}

static int parse_dt_keys(sc_ctx *c, const cJSON *v, const char *path, ancf_accuracy_def *a)
{
    char p[JPATH_MAX], expect[96];
    const cJSON *m;
    const double t_end = c->def->study.dynamic.t_end;
    a->start_dt = t_end / 10;
    if ((m = sc_member(v, "start_dt"))) {
        sc_path_key(p, path, "start_dt");
        snprintf(expect, sizeof expect, "a number > 0 and <= study.t_end (%.9g)", t_end);
        if (!sc_number(c, m, p, expect, &a->start_dt)) return 0;
        if (!(a->start_dt > 0 && a->start_dt <= t_end)) return expected(c, m, p, expect);
    }
    a->min_dt = a->start_dt / 4096;
    if ((m = sc_member(v, "min_dt"))) {
        sc_path_key(p, path, "min_dt");
        snprintf(expect, sizeof expect, "a number > 0 and <= start_dt / 4 (%.9g; three steps are compared)",
                 a->start_dt / 4);
        if (!sc_number(c, m, p, expect, &a->min_dt)) return 0;
        if (!(a->min_dt > 0 && a->min_dt <= a->start_dt / 4 * (1 + 1e-12))) return expected(c, m, p, expect);
    }
    return 1;
}

int sc_parse_accuracy(sc_ctx *c, const cJSON *v, const char *path)
{
    ancf_scene_def *d = c->def;
    ancf_accuracy_def *a = &d->accuracy;
    char p[JPATH_MAX];
    const cJSON *m;
    if (!sc_object(c, v, path) || !sc_keys(c, v, path, accuracy_keys, NULL)) return 0;
    a->given = 1;
    if (!sc_require(c, v, path, "quantity", &m)) return 0;
    sc_path_key(p, path, "quantity");
    if (!parse_quantity(c, m, p, &a->quantity) || !check_fits(c, p, &a->quantity)) return 0;
    if (!sc_require(c, v, path, "tolerance", &m)) return 0;
    sc_path_key(p, path, "tolerance");
    if (!sc_positive(c, m, p, &a->tolerance)) return 0;

    /* one of beam.elements and (dynamic) study.dt is left out: that one is chosen */
    const int dynamic = d->study.type == ANCF_STUDY_DYNAMIC;
    const int no_elements = d->elements == 0, no_dt = dynamic && d->study.dynamic.dt == 0;
    if (no_elements && no_dt)
        return sc_fail(c, path, "chooses one of beam.elements and study.dt, but both are missing: give one of them");
    if (!no_elements && !no_dt) {
        /* the scene fixes its discretisation (e.g. --set beam.elements=N on a sized scene): the
           fixed value wins and the key is not used (the program says so) */
        a->given = 0;
        a->unused = 1;
        return 1;
    }
    a->size_dt = no_dt;
    if (a->size_dt) {
        if (d->study.dynamic.adaptive)
            return sc_fail(c, path, "cannot size study.dt of an adaptive run (it chooses its own steps): give "
                                    "study.dt and leave out beam.elements instead");
        if (!(d->study.dynamic.t_end > 0))
            return sc_fail(c, path, "sizing study.dt needs study.t_end > 0");
        return wrong_mode(c, v, path, "start_elements", 1) && wrong_mode(c, v, path, "max_elements", 1) &&
               parse_dt_keys(c, v, path, a);
    }
    return wrong_mode(c, v, path, "start_dt", 0) && wrong_mode(c, v, path, "min_dt", 0) &&
           parse_elements_keys(c, v, path, a);
}
