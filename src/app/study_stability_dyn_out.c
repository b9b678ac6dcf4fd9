/* Output of the dynamics map of `ancf study stability`: text table, JSON, CSV and the chart
   (largest stable step against elements, or the error against dt with the limits marked). */
#include <math.h>
#include <string.h>

#include "describe.h"
#include "solve/dynamics.h"
#include "json_writer.h"
#include "study_stability.h"

static const char *const k_names[3] = {"trapezoidal", "generalized-alpha", "explicit"};

void dy_label(const dy_model *m, const dy_row *r, char *buf, size_t n)
{
    if (m->v->formulation || m->v->solver) snprintf(buf, n, "%s, %s", k_names[r->integrator], m->v->label);
    else snprintf(buf, n, "%s", k_names[r->integrator]);
}

static double ratio_lin(const dy_model *m, const dy_row *r) { return r->dt_max / m->dt_lin; }

static double local_order(const dy_row *r, int k)
{
    if (k == 0 || !(r->err[k] > 0) || !(r->err[k - 1] > 0)) return NAN;
    return log2(r->err[k - 1] / r->err[k]);
}

static const char *formulation_of(const dy_job *j, const dy_model *m, char *buf, int n)
{
    return m->v->formulation ? m->v->formulation : describe_formulation(&j->s->base.formulation, buf, n);
}

static void print_text(const dy_job *j)
{
    FILE *o = j->s->ctx->out;
    char qn[32];
    fprintf(o,
            "%s: %s, dynamics to t_end = %g s: the largest fixed step that runs stably, by geometric bisection\n"
            "to dt_unstable / dt_max <= %g; unstable = explicit blow-up (the integrator's energy test), energy\n"
            "growth of an implicit run (its blow-up test, or E - E0 above %g of the energy scale) or Newton\n"
            "failure (tolerance %g, %d iterations per step)\n",
            j->s->cmd, j->s->base.name, j->t_end, STAB_DT_RATIO, STAB_ENERGY_RISE, j->tol, j->max_it);
    for (int mi = 0; mi < j->n_models; mi++) {
        const dy_model *m = &j->m[mi];
        fprintf(o, "\n%s%s%d elements (%d unknowns): omega_max = %.6g rad/s (%s; power iteration %.6g), 2/omega_max = %.6g s\n",
                m->v->formulation || m->v->solver ? m->v->label : "", m->v->formulation || m->v->solver ? ", " : "",
                m->elements, m->neq, m->omega_max, m->omega_method, m->omega_power, m->dt_lin);
        fprintf(o, "  %-18s %12s %12s %15s %5s  %s\n", "integrator", "dt_max [s]", "unstable at", "x 2/omega_max",
                "runs", "above dt_max");
        for (int i = 0; i < m->n_rows; i++) {
            const dy_row *r = &m->row[i];
            char rb[40];
            if (r->found > 0) snprintf(rb, sizeof rb, "%.4g-%.4g", ratio_lin(m, r), r->dt_unstable / m->dt_lin);
            else snprintf(rb, sizeof rb, "%.4g", ratio_lin(m, r));
            if (r->found < 0) {
                fprintf(o, "  %-18s %12s %12.6g %15s %5d  no stable step down to %.3g s: %s %s\n", k_names[r->integrator],
                        "-", r->dt_unstable, "-", r->runs, r->dt_unstable, dy_class_name(r->fail.cls), r->fail.why);
            } else if (r->found == 0) {
                fprintf(o, "  %-18s %12.6g %12s %15s %5d  stable up to dt = t_end (no limit below it)\n",
                        k_names[r->integrator], r->dt_max, "-", rb, r->runs);
            } else {
                fprintf(o, "  %-18s %12.6g %12.6g %15s %5d  %s %s\n", k_names[r->integrator], r->dt_max, r->dt_unstable,
                        rb, r->runs, dy_class_name(r->fail.cls), r->fail.why);
            }
        }
        if (!m->has_ref) {
            fprintf(o, "  no error table: %s\n", m->ref_why);
            continue;
        }
        fprintf(o, "  %s error at t_end against the Richardson limit of the trapezoidal rule at dt = %.4g and %.4g s\n"
                   "  ([%.12g, %.12g]; the finer of the two runs differs from it by %.2g m)\n",
                ancf_quantity_name(&j->s->q, qn, sizeof qn), m->ref_dt[0], m->ref_dt[1], m->ref[0], m->ref[1], m->ref_est);
        fprintf(o, "  %-18s %10s %12s %12s %7s\n", "integrator", "dt/dt_max", "dt [s]", "error [m]", "order");
        for (int i = 0; i < m->n_rows; i++) {
            const dy_row *r = &m->row[i];
            if (!isfinite(r->dt_max)) continue;
            for (int k = 0; k < STAB_ERROR_STEPS; k++) {
                const dy_run *e = &r->err_run[k];
                fprintf(o, "  %-18s %10s %12.6g ", k ? "" : k_names[r->integrator], (const char *[]){"1", "1/2", "1/4", "1/8", "1/16"}[k],
                        r->err_dt[k]);
                if (!e->completed) {
                    fprintf(o, "%12s %7s  %s %s\n", "-", "-", dy_class_name(e->cls), e->why);
                    continue;
                }
                const double lo = local_order(r, k);
                fprintf(o, "%12.4g ", r->err[k]);
                if (isfinite(lo)) fprintf(o, "%7.3f", lo);
                else fprintf(o, "%7s", "-");
                if (e->cls != DY_STABLE) fprintf(o, "  (%s %s)", dy_class_name(e->cls), e->why);
                fputc('\n', o);
            }
        }
    }
}

static void json_run(json_writer *w, const char *key, const dy_run *r)
{
    jw_object(w, key);
    jw_string(w, "class", dy_class_name(r->cls));
    jw_bool(w, "completed", r->completed);
    jw_number(w, "t", r->t);
    jw_number(w, "energy_rise", r->rise);
    if (r->why[0]) jw_string(w, "message", r->why);
    jw_end(w, '}');
}

static void print_json(const dy_job *j)
{
    json_writer w;
    char qn[32], fb[40];
    jw_init(&w, j->s->ctx->out);
    jw_object(&w, NULL);
    jw_string(&w, "study", "stability");
    jw_string(&w, "kind", "dynamic");
    jw_string(&w, "scene", j->s->base.name);
    jw_string(&w, "quantity", ancf_quantity_name(&j->s->q, qn, sizeof qn));
    jw_number(&w, "t_end", j->t_end);
    jw_number(&w, "bracket_ratio", STAB_DT_RATIO);
    jw_number(&w, "energy_rise_limit", STAB_ENERGY_RISE);
    jw_number(&w, "tolerance", j->tol);
    jw_int(&w, "max_iterations", j->max_it);
    jw_array(&w, "models");
    for (int mi = 0; mi < j->n_models; mi++) {
        const dy_model *m = &j->m[mi];
        jw_object(&w, NULL);
        jw_string(&w, "formulation", formulation_of(j, m, fb, (int)sizeof fb));
        if (m->v->solver) jw_string(&w, "linear_solver", m->v->solver);
        jw_int(&w, "elements", m->elements);
        jw_int(&w, "unknowns", m->neq);
        jw_number(&w, "omega_max", m->omega_max);
        jw_string(&w, "omega_max_method", m->omega_method);
        jw_number(&w, "omega_max_power_iteration", m->omega_power);
        jw_number(&w, "dt_explicit_limit", m->dt_lin);
        jw_object(&w, "reference");
        jw_bool(&w, "ok", m->has_ref);
        if (m->has_ref) {
            jw_string(&w, "method", "richardson of the trapezoidal rule");
            jw_vec2(&w, "dt", m->ref_dt[0], m->ref_dt[1]);
            jw_vec2(&w, "value", m->ref[0], m->ref[1]);
            jw_number(&w, "error_estimate", m->ref_est);
        } else {
            jw_string(&w, "message", m->ref_why);
        }
        jw_end(&w, '}');
        jw_array(&w, "integrators");
        for (int i = 0; i < m->n_rows; i++) {
            const dy_row *r = &m->row[i];
            jw_object(&w, NULL);
            jw_string(&w, "integrator", k_names[r->integrator]);
            jw_string(&w, "limit", r->found > 0 ? "bracket" : r->found == 0 ? "stable up to t_end" : "no stable step");
            jw_number(&w, "dt_max", r->dt_max);
            jw_number(&w, "dt_unstable", r->dt_unstable);
            jw_number(&w, "ratio_to_explicit_limit", ratio_lin(m, r));
            jw_number(&w, "ratio_unstable_to_explicit_limit", r->dt_unstable / m->dt_lin);
            jw_int(&w, "runs", r->runs);
            if (isfinite(r->dt_max)) json_run(&w, "stable_run", &r->last_ok);
            if (isfinite(r->dt_unstable)) json_run(&w, "unstable_run", &r->fail);
            jw_array(&w, "errors");
            for (int k = 0; isfinite(r->dt_max) && k < STAB_ERROR_STEPS; k++) {
                jw_object(&w, NULL);
                jw_int(&w, "k", k);
                jw_number(&w, "dt", r->err_dt[k]);
                jw_number(&w, "error", r->err[k]);
                jw_number(&w, "order", local_order(r, k));
                jw_string(&w, "class", dy_class_name(r->err_run[k].cls));
                jw_end(&w, '}');
            }
            jw_end(&w, ']');
            jw_end(&w, '}');
        }
        jw_end(&w, ']');
        jw_end(&w, '}');
    }
    jw_end(&w, ']');
    jw_end(&w, '}');
    fputc('\n', j->s->ctx->out);
}

static void csv_num(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, ",%.9g", v);
    else fprintf(f, ",");
}

static int write_rows(FILE *f, const void *user)
{
    const dy_job *j = user;
    char fb[40];
    fprintf(f, "row,formulation,linear_solver,integrator,elements,dt,dt_unstable,omega_max,dt_explicit_limit,ratio,"
               "status,t_reached,error,local_order\n");
    for (int mi = 0; mi < j->n_models; mi++) {
        const dy_model *m = &j->m[mi];
        const char *form = formulation_of(j, m, fb, (int)sizeof fb);
        for (int i = 0; i < m->n_rows; i++) {
            const dy_row *r = &m->row[i];
            fprintf(f, "limit,%s,%s,%s,%d", form, m->v->solver ? m->v->solver : "", k_names[r->integrator], m->elements);
            csv_num(f, r->dt_max);
            csv_num(f, r->dt_unstable);
            csv_num(f, m->omega_max);
            csv_num(f, m->dt_lin);
            csv_num(f, ratio_lin(m, r));
            fprintf(f, ",%s", r->found > 0 ? dy_class_name(r->fail.cls) : r->found == 0 ? "stable up to t_end" : "no stable step");
            csv_num(f, isfinite(r->dt_unstable) ? r->fail.t : NAN);
            fprintf(f, ",,\n");
        }
        for (int i = 0; i < m->n_rows; i++) {
            const dy_row *r = &m->row[i];
            for (int k = 0; isfinite(r->dt_max) && k < STAB_ERROR_STEPS; k++) {
                fprintf(f, "error,%s,%s,%s,%d", form, m->v->solver ? m->v->solver : "", k_names[r->integrator],
                        m->elements);
                csv_num(f, r->err_dt[k]);
                fprintf(f, ",");
                csv_num(f, m->omega_max);
                csv_num(f, m->dt_lin);
                csv_num(f, r->err_dt[k] / m->dt_lin);
                fprintf(f, ",%s", dy_class_name(r->err_run[k].cls));
                csv_num(f, r->err_run[k].t);
                fprintf(f, r->err[k] > 0 ? ",%.6e" : ",", r->err[k]);
                csv_num(f, local_order(r, k));
                fputc('\n', f);
            }
        }
    }
    return !ferror(f);
}

#define MAX_SER 48

static const rd_marker k_marks[4] = {RD_MARK_CIRCLE, RD_MARK_SQUARE, RD_MARK_TRIANGLE, RD_MARK_DIAMOND};

/* Several meshes: dt_max against elements, one curve per integrator and variant, 2/omega_max
   dotted. */
static int chart_limits(const dy_job *j)
{
    static double x[MAX_SER][SWEEP_MAX_RES], y[MAX_SER][SWEEP_MAX_RES];
    static char labels[MAX_SER][128];
    rd_series ser[MAX_SER];
    int ns = 0;
    for (int v = 0; v < j->nv; v++) {
        const dy_model *m0 = &j->m[v * j->n_el];
        for (int i = 0; i <= m0->n_rows && ns < MAX_SER; i++) { /* i == n_rows: 2/omega_max */
            for (int e = 0; e < j->n_el; e++) {
                const dy_model *m = &j->m[v * j->n_el + e];
                x[ns][e] = m->elements;
                y[ns][e] = i < m->n_rows ? (m->row[i].found > 0 ? m->row[i].dt_max : NAN) : m->dt_lin;
            }
            if (i < m0->n_rows) {
                dy_label(m0, &m0->row[i], labels[ns], sizeof labels[ns]);
                ser[ns] = (rd_series){x[ns], y[ns], j->n_el, labels[ns], ns, RD_LINE_SOLID, k_marks[ns % 4], 0};
            } else {
                snprintf(labels[ns], sizeof labels[ns], "2/omega_max%s%s", j->nv > 1 ? ", " : "",
                         j->nv > 1 ? m0->v->label : "");
                ser[ns] = (rd_series){x[ns], y[ns], j->n_el, labels[ns], -1, RD_LINE_DOTTED, RD_MARK_NONE, 1.5};
            }
            ns++;
        }
    }
    char title[200], sub[300];
    snprintf(title, sizeof title, "%s: largest stable time step", j->s->base.name);
    snprintf(sub, sizeof sub, "fixed steps to t = %g s; geometric bisection to a ratio of %g; omega_max: largest eigenvalue of K about the reference with M",
             j->t_end, STAB_DT_RATIO);
    /* notes: the explicit scheme's limit in units of 2/omega_max, the points not drawn */
    char nb[3][160];
    const char *notes[3];
    int nn = 0, missing = 0;
    double rlo = INFINITY, rhi = 0, ulo = INFINITY, uhi = 0;
    for (int mi = 0; mi < j->n_models; mi++)
        for (int i = 0; i < j->m[mi].n_rows; i++) {
            const dy_row *r = &j->m[mi].row[i];
            missing += r->found <= 0;
            if (r->integrator != ANCF_DYN_EXPLICIT || r->found <= 0) continue;
            rlo = fmin(rlo, ratio_lin(&j->m[mi], r));
            rhi = fmax(rhi, ratio_lin(&j->m[mi], r));
            ulo = fmin(ulo, r->dt_unstable / j->m[mi].dt_lin);
            uhi = fmax(uhi, r->dt_unstable / j->m[mi].dt_lin);
        }
    if (rhi > 0) {
        snprintf(nb[nn], sizeof nb[nn], "explicit: stable at %.4g-%.4g x 2/omega_max, unstable at %.4g-%.4g x", rlo, rhi, ulo,
                 uhi);
        notes[nn] = nb[nn];
        nn++;
    }
    if (missing) {
        snprintf(nb[nn], sizeof nb[nn], "%d limit%s not drawn (stable up to dt = t_end, or no stable step)", missing,
                 missing > 1 ? "s" : "");
        notes[nn] = nb[nn];
        nn++;
    }
    const rd_plot p = {title, sub, "elements", "", "largest stable dt", "s", 1, 1, ser, ns, notes, nn};
    return sweep_write_chart(j->s, "stability", &p);
}

/* One mesh: the tip error against dt per integrator, each limit dt_max as a vertical line in
   its colour, 2/omega_max dotted black. */
static int chart_errors(const dy_job *j)
{
    static double x[MAX_SER][STAB_ERROR_STEPS], vx[MAX_SER][2], vy[MAX_SER][2];
    static char labels[MAX_SER][128];
    rd_series ser[2 * MAX_SER];
    int ns = 0, nc = 0;
    double emin = INFINITY, emax = 0;
    for (int mi = 0; mi < j->n_models; mi++)
        for (int i = 0; i < j->m[mi].n_rows; i++)
            for (int k = 0; k < STAB_ERROR_STEPS; k++)
                if (j->m[mi].row[i].err[k] > 0) {
                    emin = fmin(emin, j->m[mi].row[i].err[k]);
                    emax = fmax(emax, j->m[mi].row[i].err[k]);
                }
    if (!(emax > 0)) {
        fprintf(j->s->ctx->err, "%s: no error was measured: no chart\n", j->s->cmd);
        return APP_OK;
    }
    for (int mi = 0; mi < j->n_models; mi++) {
        const dy_model *m = &j->m[mi];
        for (int i = 0; i < m->n_rows && nc < MAX_SER - 1; i++, nc++) {
            const dy_row *r = &m->row[i];
            for (int k = 0; k < STAB_ERROR_STEPS; k++) x[nc][k] = r->err_dt[k];
            dy_label(m, r, labels[nc], sizeof labels[nc]);
            if (!isfinite(r->dt_max)) continue;
            ser[ns++] = (rd_series){x[nc], r->err, STAB_ERROR_STEPS, labels[nc], nc, RD_LINE_SOLID, k_marks[nc % 4], 0};
            if (r->found > 0) {
                vx[nc][0] = vx[nc][1] = r->dt_max;
                vy[nc][0] = emin / 3;
                vy[nc][1] = emax * 3;
                ser[ns++] = (rd_series){vx[nc], vy[nc], 2, NULL, nc, RD_LINE_DASHED, RD_MARK_NONE, 1.5};
            }
        }
        if (isfinite(m->dt_lin) && nc < MAX_SER) {
            vx[nc][0] = vx[nc][1] = m->dt_lin;
            vy[nc][0] = emin / 3;
            vy[nc][1] = emax * 3;
            snprintf(labels[nc], sizeof labels[nc], "2/omega_max = %.4g s", m->dt_lin);
            ser[ns++] = (rd_series){vx[nc], vy[nc], 2, labels[nc], -1, RD_LINE_DOTTED, RD_MARK_NONE, 1.5};
            nc++;
        }
    }
    const dy_model *m = &j->m[0];
    char title[200], sub[300], qn[32], ylab[80], n0[160];
    ancf_quantity_name(&j->s->q, qn, sizeof qn);
    snprintf(ylab, sizeof ylab, "%s error at t = %g s", qn, j->t_end);
    snprintf(title, sizeof title, "%s, %d elements: error toward the stability limit", j->s->base.name, m->elements);
    snprintf(sub, sizeof sub, "steps dt_max / 2^k, k = 0..%d; reference: Richardson of the trapezoidal rule at dt = %.3g, %.3g s",
             STAB_ERROR_STEPS - 1, m->ref_dt[0], m->ref_dt[1]);
    snprintf(n0, sizeof n0, "dashed: largest stable step dt_max of each integrator");
    const char *notes[1] = {n0};
    const rd_plot p = {title, sub, "time step", "s", ylab, "m", 1, 1, ser, ns, notes, 1};
    return sweep_write_chart(j->s, "stability", &p);
}

int dy_output(const dy_job *j)
{
    if (j->s->json) print_json(j);
    else print_text(j);
    int rc = sweep_write_csv(j->s, write_rows, j);
    if (rc == APP_OK && j->s->out) rc = j->n_el > 1 ? chart_limits(j) : chart_errors(j);
    return rc;
}
