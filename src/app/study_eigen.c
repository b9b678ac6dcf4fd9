/* The eigen study: vibration about the reference or a static solution, buckling, load path; text or JSON. */
#include <math.h>
#include <string.h>

#include "app.h"
#include "core/alloc.h"
#include "core/timer.h"
#include "describe.h"
#include "fem/sampling.h"
#include "json_writer.h"
#include "scene_args.h"
#include "solve/modal.h"
#include "solve/statics.h"
#include "study.h"

/* Everything the study computed, for the printers. */
typedef struct {
    const ancf_model *m;
    const ancf_eigen_def *e;
    int about_static;
    ancf_static_result sres;  /* about static */
    const double *u_base;     /* reduced state the vibration is about (NULL = reference) */
    int have_modal, have_buckling, have_path;
    ancf_modal_result mr;
    ancf_buckling_result br;
    ancf_load_path_result pr;
    double time_s;
} eigen_run;

static const char *method_name(ancf_eigen_method m)
{
    return m == ANCF_EIGEN_DENSE ? "dense" : m == ANCF_EIGEN_SPARSE ? "sparse" : "auto";
}

static ancf_eigen_method method_of(const char *s)
{
    if (strcmp(s, "dense") == 0) return ANCF_EIGEN_DENSE;
    if (strcmp(s, "sparse") == 0) return ANCF_EIGEN_SPARSE;
    return ANCF_EIGEN_AUTO;
}

/* Mode shapes of pair j sampled at k points: amplitude-scaled configuration about the base. */
static void json_shape(json_writer *w, const eigen_run *r, int j, int k, double *work, double *q, ancf_sample *f)
{
    const ancf_model *m = r->m;
    const double amp = r->e->amplitude * m->length;
    const double *phi = r->mr.vectors + (size_t)j * (size_t)m->neq;
    const double a = ancf_modal_shape(m, r->u_base, phi, amp, work, q);
    ancf_sample_uniform(m, q, k, f);
    jw_object(w, NULL);
    jw_number(w, "scale", a);
    jw_array(w, "x");
    for (int i = 0; i < k; i++) jw_number(w, NULL, f[i].x);
    jw_end(w, ']');
    jw_array(w, "y");
    for (int i = 0; i < k; i++) jw_number(w, NULL, f[i].y);
    jw_end(w, ']');
    jw_end(w, '}');
}

static void print_json(app_ctx *ctx, const scene_args *a, const eigen_run *r, double *work, double *q,
                       ancf_sample *f)
{
    const ancf_model *m = r->m;
    char fb[64];
    json_writer w;
    jw_init(&w, ctx->out);
    jw_object(&w, NULL);
    jw_string(&w, "scene", m->def.name);
    jw_string(&w, "study", "eigen");
    jw_int(&w, "elements", m->n_elements);
    jw_string(&w, "formulation", describe_formulation(&m->def.formulation, fb, sizeof fb));
    jw_int(&w, "equations", m->neq);
    jw_string(&w, "about", r->about_static ? "static" : "reference");
    jw_number(&w, "time_s", r->time_s);
    if (r->about_static) {
        jw_object(&w, "static");
        jw_bool(&w, "converged", r->sres.converged);
        jw_string(&w, "status", ancf_status_str(r->sres.status));
        jw_number(&w, "load_factor", r->sres.lambda);
        jw_int(&w, "iterations", r->sres.iterations);
        jw_end(&w, '}');
    }
    if (r->have_modal) {
        const ancf_modal_result *mr = &r->mr;
        jw_string(&w, "solver", method_name(mr->used));
        jw_number(&w, "shift", mr->shift);
        jw_int(&w, "pairs", mr->n_pairs);
        jw_int(&w, "rigid_body_modes", mr->n_rigid);
        jw_array(&w, "rigid_body_omega2");
        for (int i = 0; i < mr->n_rigid; i++) jw_number(&w, NULL, mr->omega2[i]);
        jw_end(&w, ']');
        jw_array(&w, "frequencies_hz");
        for (int i = 0; i < mr->n_modes; i++) jw_number(&w, NULL, mr->modes[i].frequency_hz);
        jw_end(&w, ']');
        jw_array(&w, "multiplicity");
        for (int i = 0; i < mr->n_modes; i++) jw_int(&w, NULL, mr->modes[i].multiplicity);
        jw_end(&w, ']');
        jw_array(&w, "modes");
        for (int i = 0; i < mr->n_modes; i++) {
            const ancf_modal_mode *g = &mr->modes[i];
            jw_object(&w, NULL);
            jw_number(&w, "frequency_hz", g->frequency_hz);
            jw_number(&w, "omega", g->omega2 >= 0 ? sqrt(g->omega2) : -sqrt(-g->omega2));
            jw_number(&w, "omega2", g->omega2);
            jw_int(&w, "multiplicity", g->multiplicity);
            jw_number(&w, "spread", g->spread);
            jw_array(&w, "pairs_omega2");
            for (int t = 0; t < g->multiplicity; t++) jw_number(&w, NULL, mr->omega2[g->first + t]);
            jw_end(&w, ']');
            if (a->samples >= 2) {
                jw_array(&w, "shapes");
                for (int t = 0; t < g->multiplicity; t++) json_shape(&w, r, g->first + t, a->samples, work, q, f);
                jw_end(&w, ']');
            }
            jw_end(&w, '}');
        }
        jw_end(&w, ']');
    }
    if (r->have_buckling) {
        jw_object(&w, "buckling");
        jw_string(&w, "solver", method_name(r->br.used));
        jw_number(&w, "fd_step", r->br.fd_step);
        jw_array(&w, "load_factors");
        for (int i = 0; i < r->br.n; i++) jw_number(&w, NULL, r->br.load_factors[i]);
        jw_end(&w, ']');
        jw_end(&w, '}');
    }
    if (r->have_path) {
        const ancf_load_path_result *p = &r->pr;
        jw_object(&w, "load_path");
        jw_string(&w, "status", ancf_status_str(p->status));
        jw_array(&w, "load_factor");
        for (int i = 0; i < p->n_states; i++) jw_number(&w, NULL, p->load_factor[i]);
        jw_end(&w, ']');
        jw_array(&w, "lowest_omega2");
        for (int i = 0; i < p->n_states; i++) {
            jw_array(&w, NULL);
            for (int k = 0; k < p->modes; k++) jw_number(&w, NULL, p->lowest[(size_t)i * (size_t)p->modes + k]);
            jw_end(&w, ']');
        }
        jw_end(&w, ']');
        jw_bool(&w, "crossed", p->crossed);
        jw_number(&w, "critical_load_factor", p->critical_load_factor);
        jw_end(&w, '}');
    }
    jw_end(&w, '}');
}

static void print_text(app_ctx *ctx, const eigen_run *r)
{
    const ancf_model *m = r->m;
    FILE *o = ctx->out;
    char fb[64];
    fprintf(o, "scene %s: %d elements, %s, %d coordinates, %d equations\n", m->def.name, m->n_elements,
            describe_formulation(&m->def.formulation, fb, sizeof fb), m->ndof, m->neq);
    if (r->about_static)
        fprintf(o, "static state: %s at load factor %.6g (%d Newton iterations)\n",
                r->sres.converged ? "converged" : "NOT converged", r->sres.lambda, r->sres.iterations);
    if (r->have_modal) {
        const ancf_modal_result *mr = &r->mr;
        fprintf(o, "vibration about the %s: %s solver, shift %.6g rad^2/s^2, %d eigenpairs, %.3f ms\n",
                r->about_static ? "static state" : "reference", method_name(mr->used), mr->shift, mr->n_pairs,
                1e3 * mr->time_s);
        fprintf(o, "rigid-body modes: %d", mr->n_rigid);
        for (int i = 0; i < mr->n_rigid; i++) fprintf(o, "%s%.3g", i ? ", " : " (omega^2 = ", mr->omega2[i]);
        fprintf(o, "%s\n", mr->n_rigid ? " rad^2/s^2)" : "");
        fprintf(o, "%5s %18s %18s %13s\n", "mode", "frequency [Hz]", "omega [rad/s]", "multiplicity");
        for (int i = 0; i < mr->n_modes; i++) {
            const ancf_modal_mode *g = &mr->modes[i];
            const double w = g->omega2 >= 0 ? sqrt(g->omega2) : -sqrt(-g->omega2);
            fprintf(o, "%5d %18.9g %18.9g %13d%s\n", i + 1, g->frequency_hz, w, g->multiplicity,
                    g->omega2 < 0 ? "  (unstable: omega^2 < 0)" : g->multiplicity == 2 ? "  (degenerate pair)" : "");
        }
        if (mr->n_modes < r->e->modes)
            fprintf(o, "(only %d elastic modes: the system has %d equations)\n", mr->n_modes, m->neq);
    }
    if (r->have_buckling) {
        fprintf(o, "linearised buckling about the reference (%s solver):", method_name(r->br.used));
        if (r->br.n == 0) fprintf(o, " no positive load factor (the load does not compress the structure)");
        for (int i = 0; i < r->br.n; i++) fprintf(o, "%s%.10g", i ? ", " : " load factors ", r->br.load_factors[i]);
        fprintf(o, "\n");
    }
    if (r->have_path) {
        const ancf_load_path_result *p = &r->pr;
        fprintf(o, "lowest eigenvalues of the tangent along the load path (omega^2 [rad^2/s^2]%s):\n",
                m->rhoA > 0 ? "" : ", identity mass");
        for (int i = 0; i < p->n_states; i++) {
            fprintf(o, "  load factor %12.6g:", p->load_factor[i]);
            for (int k = 0; k < p->modes; k++) fprintf(o, " %14.6g", p->lowest[(size_t)i * (size_t)p->modes + k]);
            fprintf(o, "\n");
        }
        if (p->status != ANCF_OK) fprintf(o, "  path stopped: %s\n", ancf_status_str(p->status));
        if (isfinite(p->critical_load_factor))
            fprintf(o, "  critical load factor %s %.8g\n", p->crossed ? "(zero crossing, interpolated)" : "(extrapolated)",
                    p->critical_load_factor);
    }
}

void study_modal_options(const ancf_eigen_def *e, ancf_modal_options *mo)
{
    ancf_modal_options_default(mo);
    mo->modes = e->modes;
    mo->eig.method = method_of(e->solver);
    if (e->shift < 0) mo->shift = e->shift;
    if (e->rigid_tolerance > 0) mo->rigid_rtol = e->rigid_tolerance;
    if (e->degenerate_tolerance > 0) mo->degenerate_rtol = e->degenerate_tolerance;
}

int study_run_eigen(app_ctx *ctx, const scene_args *a, ancf_model *m)
{
    const ancf_study_def *sd = &m->def.study;
    const ancf_eigen_def *e = &sd->eigen;
    eigen_run r;
    memset(&r, 0, sizeof r);
    r.m = m;
    r.e = e;
    r.about_static = e->about_static;
    ancf_modal_options mo;
    study_modal_options(e, &mo);
    ancf_static_options so;
    ancf_static_options_from_def(sd, &so);
    const ancf_linsolver_ops *ops = ancf_linsolver_find(sd->linear_solver);

    int rc = APP_OK;
    ancf_newton nw;
    memset(&nw, 0, sizeof nw);
    const int need_newton = e->about_static || e->path_steps > 0;
    double *u = ancf_calloc((size_t)m->neq + 1, sizeof *u), *upath = NULL;
    double *work = ancf_calloc((size_t)m->neq + 1, sizeof *work);
    double *q = ancf_calloc((size_t)m->ndof + 1, sizeof *q);
    ancf_sample *f = a->samples >= 2 ? ancf_calloc((size_t)a->samples, sizeof *f) : NULL;
    if (!u || !work || !q || (a->samples >= 2 && !f)) {
        fprintf(ctx->err, "run: out of memory\n");
        rc = APP_FAILED;
        goto done;
    }
    ancf_status st = need_newton ? ancf_newton_init(&nw, m, ops) : ANCF_OK;
    if (st != ANCF_OK) {
        fprintf(ctx->err, "run: cannot set up the solver: %s\n", ancf_status_str(st));
        rc = APP_FAILED;
        goto done;
    }
    const double t0 = ancf_now();
    if (e->about_static) {
        st = ancf_static_solve(&nw, &so, u, &r.sres);
        if (!r.sres.converged) {
            fprintf(ctx->err, "run: static solve failed: %s (stopped at load factor %.6g); no vibration about it\n",
                    ancf_status_str(st), r.sres.lambda);
            rc = APP_FAILED;
            goto done;
        }
        r.u_base = u;
    }
    if (e->vibration) {
        if (r.u_base) ancf_model_expand(m, r.u_base, q);
        st = ancf_modal_solve(m, r.u_base ? q : NULL, r.u_base ? 1.0 : 0.0, &mo, &r.mr);
        if (st != ANCF_OK) {
            fprintf(ctx->err, "run: eigen: vibration modes failed: %s\n", ancf_status_str(st));
            rc = APP_FAILED;
            goto done;
        }
        r.have_modal = 1;
    }
    if (e->buckling) {
        st = ancf_modal_buckling(m, e->modes, &mo.eig, &r.br);
        if (st != ANCF_OK) {
            fprintf(ctx->err, "run: eigen: linearised buckling failed: %s%s\n", ancf_status_str(st),
                    st == ANCF_ERR_SINGULAR ? " (the unloaded structure must be supported)" : "");
            rc = APP_FAILED;
            goto done;
        }
        r.have_buckling = 1;
    }
    if (e->path_steps > 0) {
        ancf_load_path_options po;
        memset(&po, 0, sizeof po);
        po.steps = e->path_steps;
        po.max_load_factor = e->path_max_load_factor > 0 ? e->path_max_load_factor : 1.0;
        po.modes = e->modes;
        po.statics = so;
        po.modal = mo;
        upath = ancf_calloc((size_t)m->neq + 1, sizeof *upath); /* from the reference */
        st = upath ? ancf_modal_load_path(&nw, &po, upath, &r.pr) : ANCF_ERR_NOMEM;
        if (st != ANCF_OK) {
            fprintf(ctx->err, "run: eigen: load path failed: %s\n", ancf_status_str(st));
            rc = APP_FAILED;
            goto done;
        }
        r.have_path = 1;
        if (r.pr.status != ANCF_OK) rc = APP_FAILED;
    }
    r.time_s = ancf_now() - t0;
    if (a->json) print_json(ctx, a, &r, work, q, f);
    else print_text(ctx, &r);
    if (r.have_path && r.pr.status != ANCF_OK)
        fprintf(ctx->err, "run: eigen: the load path stopped at load factor %.6g: %s\n",
                r.pr.n_states ? r.pr.load_factor[r.pr.n_states - 1] : 0.0, ancf_status_str(r.pr.status));
done:
    ancf_modal_result_free(&r.mr);
    ancf_buckling_result_free(&r.br);
    ancf_load_path_result_free(&r.pr);
    if (need_newton && nw.model) ancf_newton_free(&nw);
    ancf_free(u);
    ancf_free(upath);
    ancf_free(work);
    ancf_free(q);
    ancf_free(f);
    return rc;
}
