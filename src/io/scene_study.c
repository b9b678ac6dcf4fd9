/* study: a table of study types, each with its own keys and parser; add a type by a row. */
#include <string.h>

#include "io/scene_schema.h"
#include "io/scene_study_dynamic.h"
#include "io/scene_study_eigen.h"
#include "io/scene_study_path.h"

#define MAX_STEPS 1000000L

static const char *const static_keys[] = {"type", "load_steps", "tolerance", "max_iterations",
                                          "linear_solver", NULL};
static const char *const linear_solvers[] = {"default", "klu", "cholmod", "umfpack", "dense",
                                             NULL};

static int parse_static(sc_ctx *c, const cJSON *v, const char *path, ancf_study_def *out)
{
    char p[JPATH_MAX];
    const cJSON *m;
    if (!sc_keys(c, v, path, static_keys, "a 'static' study")) return 0;
    if ((m = sc_member(v, "load_steps"))) {
        sc_path_key(p, path, "load_steps");
        if (!sc_int(c, m, p, 1, 0, MAX_STEPS, NULL, &out->load_steps)) return 0;
    }
    if ((m = sc_member(v, "tolerance"))) {
        static const char expect[] = "a number > 0 and < 1";
        sc_path_key(p, path, "tolerance");
        if (!sc_number(c, m, p, expect, &out->tolerance)) return 0;
        if (!(out->tolerance > 0 && out->tolerance < 1)) {
            char got[IO_CLIP + 32];
            sc_got(c, p, m, got, sizeof got);
            return sc_fail(c, p, "expected %s, got %s", expect, got);
        }
    }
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
    return 1;
}

typedef int (*study_parser)(sc_ctx *c, const cJSON *v, const char *path, ancf_study_def *out);

static const struct {
    const char *name;
    ancf_study_type type;
    study_parser parse; /* NULL: not implemented yet */
} studies[] = {
    {"static", ANCF_STUDY_STATIC, parse_static},
    {"path", ANCF_STUDY_PATH, sc_parse_study_path},
    {"eigen", ANCF_STUDY_EIGEN, sc_parse_study_eigen},
    {"dynamic", ANCF_STUDY_DYNAMIC, sc_parse_study_dynamic},
};
#define N_STUDIES ((int)(sizeof studies / sizeof studies[0]))

int sc_parse_study(sc_ctx *c, const cJSON *v, const char *path)
{
    const char *names[N_STUDIES + 1], *supported[N_STUDIES + 1];
    char p[JPATH_MAX], list[128];
    const cJSON *m;
    int i, t = 0, ns = 0;
    for (i = 0; i < N_STUDIES; i++) {
        names[i] = studies[i].name;
        if (studies[i].parse) supported[ns++] = studies[i].name;
    }
    names[N_STUDIES] = NULL;
    supported[ns] = NULL;
    if (!sc_object(c, v, path)) return 0;
    sc_path_key(p, path, "type");
    if ((m = sc_member(v, "type")) && !sc_enum(c, m, p, "study type", names, &t)) return 0;
    if (!studies[t].parse) {
        sc_list_names(list, sizeof list, supported, "'", " or ");
        return sc_fail(c, p, "the '%s' study is not supported yet (supported: %s)",
                       studies[t].name, list);
    }
    c->def->study.type = studies[t].type;
    return studies[t].parse(c, v, path, &c->def->study);
}
