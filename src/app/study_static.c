/* The static study: load-stepped Newton, text or JSON report with end points and fields. */
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "core/alloc.h"
#include "describe.h"
#include "fem/sampling.h"
#include "json_sample.h"
#include "json_writer.h"
#include "scene_args.h"
#include "study.h"
#include "solve/statics.h"

static void print_text(app_ctx *ctx, const ancf_model *m, const ancf_static_result *r, const ancf_sample *start,
                       const ancf_sample *end, const ancf_sample *fields, int k)
{
    char fb[64];
    FILE *o = ctx->out;
    fprintf(o, "scene %s: %d elements, %s, %d coordinates, %d equations\n", m->def.name, m->n_elements,
            describe_formulation(&m->def.formulation, fb, sizeof fb), m->ndof, m->neq);
    if (r->converged)
        fprintf(o, "static: converged in %d load steps (%d rejected), %d Newton iterations, %.3f ms\n",
                r->load_steps, r->rejected_steps, r->iterations, 1e3 * r->time_s);
    else
        fprintf(o, "static: NOT converged: %s; last converged load factor %.6g (%d load steps, %d iterations)\n",
                ancf_status_str(r->status), r->lambda, r->load_steps, r->iterations);
    fprintf(o, "residual %.3e N (round-off floor %.3e N), strain energy %.12g J\n", r->residual, r->residual_floor,
            r->energy);
    const ancf_sample *pts[2] = {start, end};
    const char *names[2] = {"start", "end"};
    for (int i = 0; i < 2; i++)
        fprintf(o, "%-5s position [%.12f, %.12f] m  displacement [%.12f, %.12f] m  rotation %.9f rad  N %.6g N  M %.6g N m\n",
                names[i], pts[i]->x, pts[i]->y, pts[i]->ux, pts[i]->uy, pts[i]->rotation, pts[i]->N, pts[i]->M);
    if (k > 0) {
        fprintf(o, "%14s %14s %14s %14s %14s %14s %14s\n", "s [m]", "x [m]", "y [m]", "N [N]", "M [N m]", "strain",
                "curvature[1/m]");
        for (int i = 0; i < k; i++)
            fprintf(o, "%14.6g %14.6g %14.6g %14.6g %14.6g %14.6g %14.6g\n", fields[i].s, fields[i].x, fields[i].y,
                    fields[i].N, fields[i].M, fields[i].strain, fields[i].curvature);
    }
}

int study_run_static(app_ctx *ctx, const scene_args *a, ancf_model *m)
{
    const ancf_scene_def *def = &m->def;
    const ancf_linsolver_ops *ops = ancf_linsolver_find(def->study.linear_solver);
    ancf_newton nw;
    ancf_status st = ancf_newton_init(&nw, m, ops);
    if (st != ANCF_OK) {
        fprintf(ctx->err, "run: cannot set up the solver: %s\n", ancf_status_str(st));
        return APP_FAILED;
    }
    double *u = ancf_calloc((size_t)m->neq + 1, sizeof *u);
    ancf_sample *fields = a->samples ? ancf_calloc((size_t)a->samples, sizeof *fields) : NULL;
    if (!u || (a->samples && !fields)) {
        fprintf(ctx->err, "run: out of memory\n");
        ancf_free(u);
        ancf_newton_free(&nw);
        return APP_FAILED;
    }
    ancf_static_options opt;
    ancf_static_options_from_def(&def->study, &opt);
    ancf_static_result res;
    st = ancf_static_solve(&nw, &opt, u, &res);
    ancf_model_expand(m, u, nw.q);

    ancf_sample start, end;
    const ancf_at_def at_start = {ANCF_AT_START, 0, 0}, at_end = {ANCF_AT_END, 0, 0};
    ancf_sample_at(m, nw.q, &at_start, &start);
    ancf_sample_at(m, nw.q, &at_end, &end);
    if (a->samples) ancf_sample_uniform(m, nw.q, a->samples, fields);

    if (a->json) {
        char fb[64];
        json_writer w;
        jw_init(&w, ctx->out);
        jw_object(&w, NULL);
        jw_string(&w, "scene", def->name);
        jw_string(&w, "study", "static");
        jw_int(&w, "elements", m->n_elements);
        jw_string(&w, "formulation", describe_formulation(&def->formulation, fb, sizeof fb));
        jw_string(&w, "linear_solver", nw.ops->name);
        jw_bool(&w, "converged", res.converged);
        jw_string(&w, "status", ancf_status_str(res.status));
        jw_number(&w, "load_factor", res.lambda);
        jw_int(&w, "load_steps", res.load_steps);
        jw_int(&w, "rejected_steps", res.rejected_steps);
        jw_int(&w, "iterations", res.iterations);
        jw_int(&w, "factorizations", res.factorizations);
        jw_number(&w, "time_s", res.time_s);
        jw_number(&w, "time_assembly_s", res.time_assembly);
        jw_number(&w, "time_factor_s", res.time_factor);
        jw_number(&w, "time_solve_s", res.time_solve);
        jw_number(&w, "residual", res.residual);
        jw_number(&w, "residual_floor", res.residual_floor);
        jw_number(&w, "strain_energy", res.energy);
        json_sample_point(&w, "start", &start);
        json_sample_point(&w, "end", &end);
        if (a->samples) json_sample_fields(&w, fields, a->samples);
        jw_end(&w, '}');
    } else {
        print_text(ctx, m, &res, &start, &end, fields, a->samples);
    }
    if (!res.converged)
        fprintf(ctx->err, "run: static solve failed: %s (kept the state at load factor %.6g)\n", ancf_status_str(st),
                res.lambda);
    ancf_free(fields);
    ancf_free(u);
    ancf_newton_free(&nw);
    return res.converged ? APP_OK : APP_FAILED;
}
