/* The path study: arc-length / displacement-controlled path following, text or JSON report
   with critical points, equilibria at requested loads and the traced path. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "core/alloc.h"
#include "describe.h"
#include "fem/sampling.h"
#include "json_sample.h"
#include "json_writer.h"
#include "scene_args.h"
#include "solve/path.h"
#include "study.h"

static const char *const kind_names[] = {"limit", "bifurcation"};
static const char *const component_names[] = {"x", "y"};

static void print_json(app_ctx *ctx, const ancf_model *m, const ancf_newton *nw, const ancf_path_options *o,
                       const ancf_path_result *r, double ref, const ancf_sample *ctl, const ancf_sample *end,
                       const ancf_sample *fields, int k)
{
    const ancf_scene_def *def = &m->def;
    char fb[64];
    json_writer w;
    jw_init(&w, ctx->out);
    jw_object(&w, NULL);
    jw_string(&w, "scene", def->name);
    jw_string(&w, "study", "path");
    jw_int(&w, "elements", m->n_elements);
    jw_string(&w, "formulation", describe_formulation(&def->formulation, fb, sizeof fb));
    jw_string(&w, "linear_solver", nw->ops->name);
    jw_string(&w, "method", o->method == ANCF_PATH_DISPLACEMENT ? "displacement" : "arc-length");
    if (o->method == ANCF_PATH_ARC_LENGTH)
        jw_string(&w, "constraint", o->constraint == ANCF_PATH_SPHERICAL ? "spherical" : "cylindrical");
    jw_number(&w, "control_s", ctl->s);
    jw_string(&w, "control_component", component_names[o->component]);
    jw_bool(&w, "converged", r->status == ANCF_OK);
    jw_string(&w, "status", ancf_status_str(r->status));
    jw_string(&w, "stop_reason", r->stop_reason);
    jw_number(&w, "reference_load", ref);
    const double lam = r->n_points > 0 ? r->points[r->n_points - 1].lambda : 0.0;
    jw_number(&w, "load_factor", lam);
    jw_number(&w, "load", lam * ref);
    jw_int(&w, "steps", r->steps);
    jw_int(&w, "rejected_steps", r->rejected_steps);
    jw_int(&w, "iterations", r->iterations);
    jw_int(&w, "refine_iterations", r->refine_iterations);
    jw_int(&w, "factorizations", r->factorizations);
    jw_number(&w, "time_s", r->time_s);
    jw_number(&w, "time_assembly_s", r->time_assembly);
    jw_number(&w, "time_factor_s", r->time_factor);
    jw_number(&w, "time_solve_s", r->time_solve);
    jw_number(&w, "time_refine_s", r->time_refine);
    jw_bool(&w, "inertia", r->inertia);
    jw_array(&w, "critical_points");
    for (int i = 0; i < r->n_critical; i++) {
        const ancf_critical_point *c = &r->critical[i];
        jw_object(&w, NULL);
        jw_string(&w, "kind", kind_names[c->kind]);
        jw_number(&w, "load", fabs(c->lambda) * ref);
        jw_number(&w, "load_factor", c->lambda);
        jw_vec2(&w, "displacement", c->disp[0], c->disp[1]);
        jw_int(&w, "after_point", c->after_point);
        jw_int(&w, "negative_pivots_before", c->negative_before);
        jw_int(&w, "negative_pivots_after", c->negative_after);
        jw_bool(&w, "refined", c->refined);
        jw_int(&w, "refine_points", c->iterations);
        jw_number(&w, "eigenvalue", c->eigenvalue);
        jw_end(&w, '}');
    }
    jw_end(&w, ']');
    jw_array(&w, "equilibria");
    for (int i = 0; i < r->n_equilibria; i++) {
        const ancf_path_equilibrium *e = &r->equilibria[i];
        jw_object(&w, NULL);
        jw_number(&w, "load", e->lambda * ref);
        jw_number(&w, "load_factor", e->lambda);
        jw_vec2(&w, "displacement", e->disp[0], e->disp[1]);
        jw_int(&w, "after_point", e->after_point);
        jw_int(&w, "negative_pivots", e->negative);
        jw_number(&w, "residual", e->residual);
        jw_end(&w, '}');
    }
    jw_end(&w, ']');
    jw_array(&w, "path");
    for (int i = 0; i < r->n_points; i++) {
        const ancf_path_point *p = &r->points[i];
        jw_object(&w, NULL);
        jw_int(&w, "point", i);
        jw_number(&w, "load_factor", p->lambda);
        jw_number(&w, "load", p->lambda * ref);
        jw_vec2(&w, "displacement", p->disp[0], p->disp[1]);
        jw_int(&w, "negative_pivots", p->negative);
        jw_int(&w, "iterations", p->iterations);
        jw_number(&w, "step", p->step);
        jw_end(&w, '}');
    }
    jw_end(&w, ']');
    json_sample_point(&w, "control", ctl);
    json_sample_point(&w, "end", end);
    if (k > 0) json_sample_fields(&w, fields, k);
    jw_end(&w, '}');
}

static void print_text(app_ctx *ctx, const ancf_model *m, const ancf_path_options *o, const ancf_path_result *r,
                       double ref, const ancf_sample *ctl, const ancf_sample *fields, int k)
{
    char fb[64];
    FILE *out = ctx->out;
    fprintf(out, "scene %s: %d elements, %s, %d coordinates, %d equations\n", m->def.name, m->n_elements,
            describe_formulation(&m->def.formulation, fb, sizeof fb), m->ndof, m->neq);
    fprintf(out, "path: %s%s, control: %s displacement at s = %.6g m; reference load %.6g\n",
            o->method == ANCF_PATH_DISPLACEMENT ? "displacement control" : "arc length",
            o->method == ANCF_PATH_DISPLACEMENT ? ""
            : o->constraint == ANCF_PATH_SPHERICAL ? " (spherical)"
                                                   : " (cylindrical)",
            component_names[o->component], ctl->s, ref);
    fprintf(out, "%s: %d steps (%d rejected), %d iterations (%d refining), %d factorizations, %.3f ms; stop: %s\n",
            r->status == ANCF_OK ? "traced" : "FAILED", r->steps, r->rejected_steps, r->iterations,
            r->refine_iterations, r->factorizations, 1e3 * r->time_s, r->stop_reason);
    if (!r->inertia && o->detect) fprintf(out, "(the linear solver reports no inertia: no critical points detected)\n");
    for (int i = 0; i < r->n_critical; i++) {
        const ancf_critical_point *c = &r->critical[i];
        fprintf(out,
                "critical point: %-11s load %.9g (load factor %.12g)  displacement [%.9g, %.9g] m  between points "
                "%d and %d, negative pivots %d -> %d%s\n",
                kind_names[c->kind], fabs(c->lambda) * ref, c->lambda, c->disp[0], c->disp[1], c->after_point,
                c->after_point + 1, c->negative_before, c->negative_after, c->refined ? "" : " (not refined)");
    }
    for (int i = 0; i < r->n_equilibria; i++) {
        const ancf_path_equilibrium *e = &r->equilibria[i];
        fprintf(out, "equilibrium: load %.9g  displacement [%.9g, %.9g] m  negative pivots %d\n", e->lambda * ref,
                e->disp[0], e->disp[1], e->negative);
    }
    fprintf(out, "%6s %18s %14s %14s %14s %5s %5s %12s\n", "point", "load factor", "load", "ux [m]", "uy [m]", "neg",
            "its", "step");
    for (int i = 0; i < r->n_points; i++) {
        const ancf_path_point *p = &r->points[i];
        fprintf(out, "%6d %18.12g %14.8g %14.8g %14.8g %5d %5d %12.4g\n", i, p->lambda, p->lambda * ref, p->disp[0],
                p->disp[1], p->negative, p->iterations, p->step);
    }
    if (k > 0) {
        fprintf(out, "%14s %14s %14s %14s %14s %14s %14s\n", "s [m]", "x [m]", "y [m]", "N [N]", "M [N m]", "strain",
                "curvature[1/m]");
        for (int i = 0; i < k; i++)
            fprintf(out, "%14.6g %14.6g %14.6g %14.6g %14.6g %14.6g %14.6g\n", fields[i].s, fields[i].x, fields[i].y,
                    fields[i].N, fields[i].M, fields[i].strain, fields[i].curvature);
    }
}

int study_run_path(app_ctx *ctx, const scene_args *a, ancf_model *m)
{
    const ancf_scene_def *def = &m->def;
    const double ref = ancf_path_reference_load(def);
    ancf_path_options opt;
    ancf_path_options_from_def(&def->study, ref, &opt);
    ancf_newton nw;
    ancf_status st = ancf_newton_init(&nw, m, ancf_linsolver_find(def->study.linear_solver));
    if (st != ANCF_OK) {
        fprintf(ctx->err, "run: cannot set up the solver: %s\n", ancf_status_str(st));
        return APP_FAILED;
    }
    ancf_path ps;
    char err[512];
    st = ancf_path_init(&ps, &nw, &opt, err, sizeof err);
    if (st != ANCF_OK) {
        if (st == ANCF_ERR_INVALID)
            fprintf(ctx->err, "%s: %s\n", a->scene ? a->scene : "(default scene)", err);
        else
            fprintf(ctx->err, "run: cannot set up path following: %s\n", ancf_status_str(st));
        ancf_newton_free(&nw);
        return st == ANCF_ERR_INVALID ? APP_BAD_INPUT : APP_FAILED;
    }
    double *u = ancf_calloc((size_t)m->neq + 1, sizeof *u);
    ancf_sample *fields = a->samples ? ancf_calloc((size_t)a->samples, sizeof *fields) : NULL;
    if (!u || (a->samples && !fields)) {
        fprintf(ctx->err, "run: out of memory\n");
        ancf_free(u);
        ancf_free(fields);
        ancf_path_free(&ps);
        ancf_newton_free(&nw);
        return APP_FAILED;
    }
    ancf_path_result res;
    st = ancf_path_run(&ps, u, &res);
    ancf_model_expand(m, u, nw.q);
    ancf_sample ctl, end;
    const ancf_at_def at_end = {ANCF_AT_END, 0, 0};
    ancf_sample_at(m, nw.q, &opt.control, &ctl);
    ancf_sample_at(m, nw.q, &at_end, &end);
    if (a->samples) ancf_sample_uniform(m, nw.q, a->samples, fields);
    if (a->json)
        print_json(ctx, m, &nw, &opt, &res, ref, &ctl, &end, fields, a->samples);
    else
        print_text(ctx, m, &opt, &res, ref, &ctl, fields, a->samples);
    if (st != ANCF_OK)
        fprintf(ctx->err, "run: path following stopped: %s (kept the last path point, load factor %.6g)\n",
                res.stop_reason, res.n_points > 0 ? res.points[res.n_points - 1].lambda : 0.0);
    ancf_free(fields);
    ancf_free(u);
    ancf_path_free(&ps);
    ancf_newton_free(&nw);
    return st == ANCF_OK ? APP_OK : APP_FAILED;
}
