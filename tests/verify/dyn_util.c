/* Test helper implementation: io -> model -> dynamics, with an end-point probe. */
#include "dyn_util.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fem/sampling.h"
#include "scene_model.h"

int dyn_problem_load(const char *name, const char *const *overrides, int n, dyn_problem *p)
{
    memset(p, 0, sizeof *p);
    p->model = test_scene_model(name, NULL, overrides, n);
    if (!p->model) return 0;
    const ancf_scene_def *def = &p->model->def;
    if (def->study.type != ANCF_STUDY_DYNAMIC) {
        fprintf(stderr, "%s: not a dynamic study\n", name);
        return 0;
    }
    ancf_dynamic_options_from_def(&def->study.dynamic, &p->opt);
    p->ops = ancf_linsolver_find(def->study.linear_solver);
    return 1;
}

void dyn_problem_free(dyn_problem *p)
{
    ancf_model_free(p->model);
    memset(p, 0, sizeof *p);
}

void dyn_probe_init(dyn_probe *pr, const ancf_model *m, int n, const double *times)
{
    memset(pr, 0, sizeof *pr);
    pr->model = m;
    pr->n = n < DYN_PROBE_MAX ? n : DYN_PROBE_MAX;
    for (int i = 0; i < pr->n; i++) pr->times[i] = times[i];
}

void dyn_probe_output(void *user, const ancf_dyn_state *s)
{
    dyn_probe *pr = user;
    ancf_sample e;
    const ancf_at_def at = {ANCF_AT_END, 0, 0};
    ancf_sample_at(pr->model, s->q, &at, &e);
    pr->last_t = s->t;
    pr->last_ux = e.ux;
    pr->last_uy = e.uy;
    for (int i = 0; i < pr->n; i++)
        if (fabs(s->t - pr->times[i]) < 1e-9) {
            pr->ux[i] = e.ux;
            pr->uy[i] = e.uy;
            pr->found[i] = 1;
        }
}

ancf_status dyn_run(const dyn_problem *p, const ancf_dynamic_options *o, dyn_probe *pr, ancf_dynamic_result *res,
                    double *omega)
{
    ancf_dynamics d;
    ancf_status st = ancf_dynamics_init(&d, p->model, p->ops, o ? o : &p->opt);
    if (st != ANCF_OK) {
        fprintf(stderr, "dynamics init failed: %s\n", ancf_status_str(st));
        memset(res, 0, sizeof *res);
        res->status = st;
        return st;
    }
    if (omega) *omega = ancf_dynamics_omega_max(&d, 20000);
    const ancf_dyn_callbacks cb = {pr ? dyn_probe_output : NULL, NULL, 0.0, pr};
    st = ancf_dynamics_run(&d, &cb, res);
    ancf_dynamics_free(&d);
    return st;
}
