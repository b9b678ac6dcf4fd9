/* Test helper implementation: io -> model -> Newton -> path following. */
#include "path_scene.h"

#include <stdio.h>
#include <string.h>

#include "core/alloc.h"
#include "scene_model.h"

int path_scene_run(const char *name, const char *const *overrides, int n, path_scene *out)
{
    memset(out, 0, sizeof *out);
    out->model = test_scene_model(name, NULL, overrides, n);
    if (!out->model) return 0;
    const ancf_scene_def *def = &out->model->def;
    char err[1024];
    if (def->study.type != ANCF_STUDY_PATH) {
        fprintf(stderr, "%s: not a path study\n", name);
        return 0;
    }
    out->ref = ancf_path_reference_load(def);
    ancf_path_options_from_def(&def->study, out->ref, &out->opt);
    if (ancf_newton_init(&out->nw, out->model, ancf_linsolver_find(def->study.linear_solver)) != ANCF_OK ||
        ancf_path_init(&out->ps, &out->nw, &out->opt, err, sizeof err) != ANCF_OK) {
        fprintf(stderr, "%s: path setup failed: %s\n", name, err);
        return 0;
    }
    out->u = ancf_calloc((size_t)out->model->neq + 1, sizeof *out->u);
    out->status = ancf_path_run(&out->ps, out->u, &out->res);
    if (out->status != ANCF_OK)
        fprintf(stderr, "%s: path stopped: %s\n", name, out->res.stop_reason);
    return 1;
}

void path_scene_free(path_scene *s)
{
    ancf_path_free(&s->ps);
    ancf_newton_free(&s->nw);
    ancf_free(s->u);
    ancf_model_free(s->model);
    memset(s, 0, sizeof *s);
}

