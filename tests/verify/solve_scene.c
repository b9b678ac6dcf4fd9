/* Test helper implementation: io -> model -> Newton statics. */
#include "solve_scene.h"

#include <stdio.h>
#include <string.h>

#include "core/alloc.h"
#include "scene_model.h"

int solve_scene(const char *name, const char *const *overrides, int n, solved_scene *out)
{
    memset(out, 0, sizeof *out);
    out->model = test_scene_model(name, NULL, overrides, n);
    if (!out->model) return 0;
    const ancf_scene_def *def = &out->model->def;
    if (ancf_newton_init(&out->nw, out->model, ancf_linsolver_find(def->study.linear_solver)) != ANCF_OK) {
        fprintf(stderr, "newton init failed\n");
        return 0;
    }
    out->u = ancf_calloc((size_t)out->model->neq + 1, sizeof *out->u);
    ancf_static_options opt;
    ancf_static_options_from_def(&def->study, &opt);
    out->status = ancf_static_solve(&out->nw, &opt, out->u, &out->res);
    out->q = out->nw.q;
    ancf_model_expand(out->model, out->u, out->q);
    if (out->status != ANCF_OK) fprintf(stderr, "%s: solve failed: %s\n", name, ancf_status_str(out->status));
    return out->status == ANCF_OK;
}

void solved_scene_free(solved_scene *s)
{
    ancf_newton_free(&s->nw);
    ancf_free(s->u);
    ancf_model_free(s->model);
    memset(s, 0, sizeof *s);
}

ancf_sample solved_scene_end(const solved_scene *s)
{
    ancf_sample e;
    const ancf_at_def at = {ANCF_AT_END, 0, 0};
    ancf_sample_at(s->model, s->q, &at, &e);
    return e;
}
