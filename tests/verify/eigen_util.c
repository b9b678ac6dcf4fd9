/* Test helper implementation: io -> model, eigen study -> modal options, static pre-stress. */
#include "eigen_util.h"

#include <stdio.h>
#include <string.h>

#include "core/alloc.h"
#include "scene_model.h"
#include "solve/statics.h"

ancf_model *eigen_load(const char *name, const char *text, const char *const *overrides, int n)
{
    return test_scene_model(name, text, overrides, n);
}

void eigen_options(const ancf_model *m, ancf_modal_options *o)
{
    const ancf_eigen_def *e = &m->def.study.eigen;
    ancf_modal_options_default(o);
    o->modes = e->modes;
    o->eig.method = strcmp(e->solver, "dense") == 0    ? ANCF_EIGEN_DENSE
                    : strcmp(e->solver, "sparse") == 0 ? ANCF_EIGEN_SPARSE
                                                       : ANCF_EIGEN_AUTO;
    if (e->shift < 0) o->shift = e->shift;
    if (e->rigid_tolerance > 0) o->rigid_rtol = e->rigid_tolerance;
    if (e->degenerate_tolerance > 0) o->degenerate_rtol = e->degenerate_tolerance;
}

ancf_status eigen_about_static(const ancf_model *m, const ancf_modal_options *o, ancf_modal_result *r)
{
    memset(r, 0, sizeof *r);
    ancf_newton nw;
    ancf_status st = ancf_newton_init(&nw, m, ancf_linsolver_find(m->def.study.linear_solver));
    if (st != ANCF_OK) return st;
    double *u = ancf_calloc((size_t)m->neq + 1, sizeof *u);
    if (!u) {
        ancf_newton_free(&nw);
        return ANCF_ERR_NOMEM;
    }
    ancf_static_options so;
    ancf_static_options_from_def(&m->def.study, &so);
    ancf_static_result sr;
    st = ancf_static_solve(&nw, &so, u, &sr);
    if (st == ANCF_OK) {
        ancf_model_expand(m, u, nw.q);
        st = ancf_modal_solve(m, nw.q, 1.0, o, r);
    }
    ancf_free(u);
    ancf_newton_free(&nw);
    return st;
}
