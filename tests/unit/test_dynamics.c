/* Time-integration checks without scene files: free fall exact for every integrator (constant
   acceleration is integrated exactly), the rigid-rotation kinetic energy, energy balance with
   the work of a dead force and of a torque, no allocation in the time loop, interrupt keeping
   the last completed step, a clean stop with ANCF_ERR_BLOWUP on an explicit blow-up, output
   times, adaptive steps, generalized-alpha at rho_inf = 1 equal to the trapezoidal rule, and
   option checks. */
#include <math.h>
#include <signal.h>
#include <string.h>

#include "core/alloc.h"
#include "fem/sampling.h"
#include "linalg/linsolve.h"
#include "solve/dynamics.h"
#include "test_macros.h"

/* A straight beam of length L along x with EA, EI, rhoA. */
static void beam(ancf_scene_def *d, int ne, double L, double EA, double EI, double rhoA)
{
    ancf_scene_def_defaults(d);
    d->geometry.type = ANCF_GEOM_LINE;
    d->geometry.end[0] = L;
    d->elements = ne;
    d->section.EA = EA;
    d->section.EI = EI;
    d->section.rhoA = rhoA;
    d->study.type = ANCF_STUDY_DYNAMIC;
}

static ancf_dynamic_options options(int integrator, double dt, double t_end)
{
    ancf_dynamic_def dd;
    memset(&dd, 0, sizeof dd);
    dd.integrator = integrator;
    dd.dt = dt;
    dd.t_end = t_end;
    dd.output_every = dt;
    dd.rho_inf = 0.6;
    ancf_dynamic_options o;
    ancf_dynamic_options_from_def(&dd, &o);
    return o;
}

typedef struct {
    const ancf_model *m;
    long calls;
    double t_last, max_err, max_energy;
    double g;                    /* free fall: expected uy = -g t^2 / 2 at every node */
    size_t alloc0, lib0;         /* allocation counts at the first step's output */
    size_t alloc_grew;
    volatile sig_atomic_t *stop; /* set when t >= stop_at */
    double stop_at;
} watch;

static void on_output(void *user, const ancf_dyn_state *s)
{
    watch *w = user;
    w->calls++;
    w->t_last = s->t;
    if (s->step == 1) {
        w->alloc0 = ancf_alloc_count();
        w->lib0 = ancf_linalg_lib_alloc_count();
    } else if (s->step > 1) {
        w->alloc_grew += (ancf_alloc_count() - w->alloc0) + (ancf_linalg_lib_alloc_count() - w->lib0);
        w->alloc0 = ancf_alloc_count();
        w->lib0 = ancf_linalg_lib_alloc_count();
    }
    if (w->g != 0.0) {
        for (int k = 0; k < w->m->n_nodes; k++) {
            const double *q = s->q + ANCF_NODE_DOFS * k, *q0 = w->m->q0 + ANCF_NODE_DOFS * k;
            const double e = fabs(q[1] - q0[1] + 0.5 * w->g * s->t * s->t) + fabs(q[0] - q0[0]) + fabs(q[2] - q0[2]) +
                             fabs(q[3] - q0[3]);
            if (e > w->max_err) w->max_err = e;
        }
        if (fabs(s->energy.total) > w->max_energy) w->max_energy = fabs(s->energy.total);
    }
    if (w->stop && s->t >= w->stop_at) *w->stop = 1;
}

static ancf_status run(const ancf_model *m, const ancf_dynamic_options *o, watch *w, ancf_dynamic_result *res,
                       ancf_dynamics *keep)
{
    ancf_dynamics d;
    ancf_status st = ancf_dynamics_init(&d, m, NULL, o);
    ENSURE(st == ANCF_OK);
    if (st != ANCF_OK) return st;
    const ancf_dyn_callbacks cb = {on_output, NULL, 0.0, w};
    st = ancf_dynamics_run(&d, &cb, res);
    if (keep) *keep = d;
    else ancf_dynamics_free(&d);
    return st;
}

/* An unsupported beam falling under gravity stays undeformed with u'' = g: every integrator
   is exact for a constant acceleration, u_y = -g t^2 / 2, and T + V = 0. */
static void test_free_fall(void)
{
    ancf_scene_def d;
    beam(&d, 6, 2.0, 1e6, 10.0, 3.0);
    d.n_loads = 1;
    d.loads[0].type = ANCF_LOAD_GRAVITY;
    d.loads[0].value[1] = -9.81;
    ancf_model *m;
    char err[256];
    ENSURE(ancf_model_build(&d, &m, err, sizeof err) == ANCF_OK);
    for (int integ = 0; integ < 3; integ++)
        for (int newton = 0; newton < 2; newton++) {
            if (integ == ANCF_DYN_EXPLICIT && newton) continue;
            ancf_dynamic_options o = options(integ, 1e-3, 0.5);
            o.newton = newton;
            watch w = {m, 0, 0, 0, 0, 9.81, 0, 0, 0, NULL, 0};
            ancf_dynamic_result res;
            ENSURE(run(m, &o, &w, &res, NULL) == ANCF_OK);
            ENSURE(res.completed && res.steps == 500 && w.calls == 501);
            ENSURE_CLOSE(w.t_last, 0.5, 1e-15);
            /* round-off: the displacement form u'' = (u - ubase) / (beta h^2) amplifies the
               rounding of u (~eps |u|) by 1/(beta h^2); integrated over 500 steps ~1e-12 */
            ENSURE_SMALL(w.max_err, 1e-11);                         /* m, slopes */
            ENSURE_SMALL(w.max_energy, 1e-10 * 3.0 * 2.0 * 9.81 * 9.81 * 0.25); /* of m g^2 t^2 / 2 */
        }
    ancf_model_free(m);
}

/* A free beam spinning about its centre: T = rhoA L^3 omega^2 / 24 exactly (the rigid velocity
   field is linear along the beam, which the cubic shape functions represent), and the
   trapezoidal rule keeps T + U constant to a small drift while the beam stretches. */
static void test_rigid_rotation(void)
{
    ancf_scene_def d;
    const double L = 2.0, rhoA = 3.0, w0 = 2.0;
    beam(&d, 8, L, 1e5, 50.0, rhoA);
    ancf_model *m;
    char err[256];
    ENSURE(ancf_model_build(&d, &m, err, sizeof err) == ANCF_OK);
    ancf_dynamic_options o = options(ANCF_DYN_TRAPEZOIDAL, 1e-4, 1.0);
    o.output_every = 0.01;
    ancf_dynamics dyn;
    ENSURE(ancf_dynamics_init(&dyn, m, NULL, &o) == ANCF_OK);
    double *v = ancf_calloc((size_t)m->ndof, sizeof *v);
    const double v0[2] = {0.0, 0.0}, c[2] = {0.5 * L, 0.0};
    ancf_dynamics_rigid_velocity(m, v0, w0, c, v);
    ENSURE_SMALL(ancf_dynamics_set_velocity(&dyn, v), 0.0);
    watch w = {m, 0, 0, 0, 0, 0.0, 0, 0, 0, NULL, 0};
    const ancf_dyn_callbacks cb = {on_output, NULL, 0.0, &w};
    ancf_dynamic_result res;
    ENSURE(ancf_dynamics_run(&dyn, &cb, &res) == ANCF_OK);
    const double T0 = rhoA * L * L * L * w0 * w0 / 24.0;
    ENSURE_CLOSE(res.e0.kinetic, T0, 1e-13 * T0);
    ENSURE(res.e_end.strain > 1e-6 * T0); /* it stretched */
    ENSURE_SMALL(res.max_drift, 1e-5 * T0);
    /* the centre stays put (momentum zero) */
    ancf_sample mid;
    const ancf_at_def at = {ANCF_AT_MIDDLE, 0, 0};
    ancf_sample_at(m, dyn.q, &at, &mid);
    ENSURE_SMALL(mid.ux, 1e-9);
    ENSURE_SMALL(mid.uy, 1e-9);
    ancf_free(v);
    ancf_dynamics_free(&dyn);
    ancf_model_free(m);
}

/* Cantilever under a suddenly applied tip force and tip torque (dead loads, no gravity):
   E = T + U - W stays constant, with W = F . u_tip + M (theta - theta0): the drift is a
   small fraction of W (leaving W out would make it 100 %). The torque makes every step
   assemble its check iterate (the first-order energy shortcut is off). */
static void test_work_balance(void)
{
    for (int torque = 0; torque < 2; torque++) {
        ancf_scene_def d;
        beam(&d, 8, 1.0, 1e5, 20.0, 1.0);
        d.n_supports = 1;
        d.supports[0].at.kind = ANCF_AT_START;
        d.supports[0].type = ANCF_SUPPORT_CLAMPED;
        d.n_loads = 1;
        d.loads[0].at.kind = ANCF_AT_END;
        d.loads[0].type = torque ? ANCF_LOAD_TORQUE : ANCF_LOAD_FORCE;
        d.loads[0].value[0] = torque ? 8.0 : 10.0;
        d.loads[0].value[1] = torque ? 0.0 : -40.0;
        ancf_model *m;
        char err[256];
        ENSURE(ancf_model_build(&d, &m, err, sizeof err) == ANCF_OK);
        ancf_dynamic_options o = options(ANCF_DYN_TRAPEZOIDAL, 1e-4, 0.5);
        watch w = {m, 0, 0, 0, 0, 0.0, 0, 0, 0, NULL, 0};
        ancf_dynamic_result res;
        ancf_dynamics dyn;
        ENSURE(run(m, &o, &w, &res, &dyn) == ANCF_OK);
        ENSURE(res.max_kinetic > 0.5);
        ENSURE(fabs(res.e_end.work) > 1.0);
        ENSURE_SMALL(res.max_drift, 1e-3 * fabs(res.e_end.work));
        /* the work of the final state, recomputed from the tip */
        ancf_sample tip;
        const ancf_at_def at = {ANCF_AT_END, 0, 0};
        ancf_sample_at(m, dyn.q, &at, &tip);
        const double W = torque ? 8.0 * tip.rotation : 10.0 * tip.ux - 40.0 * tip.uy;
        if (!torque || fabs(tip.rotation) < 3.0) ENSURE_CLOSE(res.e_end.work, W, 1e-10 * fabs(W));
        ancf_dynamics_free(&dyn);
        ancf_model_free(m);
    }
}

/* Pinned pendulum (10 elements, the paper's section) for the loop checks. */
static ancf_model *pendulum(int ne)
{
    ancf_scene_def d;
    beam(&d, ne, 1.2, 1260.0, 8.505e-3, 9.972);
    d.n_supports = 1;
    d.supports[0].at.kind = ANCF_AT_START;
    d.supports[0].type = ANCF_SUPPORT_PINNED;
    d.n_loads = 1;
    d.loads[0].type = ANCF_LOAD_GRAVITY;
    d.loads[0].value[1] = -9.81;
    ancf_model *m;
    char err[256];
    ENSURE(ancf_model_build(&d, &m, err, sizeof err) == ANCF_OK);
    return m;
}

static void test_no_allocation(void)
{
    ancf_model *m = pendulum(10);
    for (int integ = 0; integ < 3; integ++) {
        ancf_dynamic_options o = options(integ, 2e-4, 0.6);
        o.newton = ANCF_DYN_NEWTON_FULL; /* refactorise at every step inside the window */
        watch w = {m, 0, 0, 0, 0, 0.0, 0, 0, 0, NULL, 0};
        ancf_dynamic_result res;
        ENSURE(run(m, &o, &w, &res, NULL) == ANCF_OK);
        ENSURE(integ == ANCF_DYN_EXPLICIT || res.factorizations > 10);
        ENSURE(w.alloc_grew == 0);
    }
    ancf_model_free(m);
}

static void test_interrupt(void)
{
    ancf_model *m = pendulum(6);
    static volatile sig_atomic_t flag;
    flag = 0;
    ancf_dynamic_options o = options(ANCF_DYN_GENERALIZED_ALPHA, 1e-3, 1.0);
    o.interrupt = &flag;
    watch w = {m, 0, 0, 0, 0, 0.0, 0, 0, 0, &flag, 0.3};
    ancf_dynamic_result res;
    ENSURE(run(m, &o, &w, &res, NULL) == ANCF_ERR_INTERRUPTED);
    ENSURE(!res.completed && res.steps == 300);
    ENSURE_CLOSE(res.t, 0.3, 1e-12);
    ENSURE_CLOSE(w.t_last, 0.3, 1e-12); /* the series ends at the last completed step */
    ENSURE(strstr(res.message, "interrupted") != NULL);
    ancf_model_free(m);
}

static int all_finite(const double *x, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(x[i])) return 0;
    return 1;
}

static void test_explicit_blowup(void)
{
    ancf_model *m = pendulum(8);
    ancf_dynamic_options o = options(ANCF_DYN_EXPLICIT, 1e-3, 2.0);
    ancf_dynamics d;
    ENSURE(ancf_dynamics_init(&d, m, NULL, &o) == ANCF_OK);
    const double w = ancf_dynamics_omega_max(&d, 5000);
    ENSURE(w > 0);
    d.opt.dt = 1.5 * 2.0 / w; /* above the stability limit */
    d.opt.output_every = d.opt.dt;
    watch wt = {m, 0, 0, 0, 0, 0.0, 0, 0, 0, NULL, 0};
    const ancf_dyn_callbacks cb = {on_output, NULL, 0.0, &wt};
    ancf_dynamic_result res;
    ENSURE(ancf_dynamics_run(&d, &cb, &res) == ANCF_ERR_BLOWUP);
    ENSURE(res.status == ANCF_ERR_BLOWUP && res.blowup && !res.completed);
    ENSURE(strstr(res.message, "energy grew without bound (unstable time step)") != NULL);
    ENSURE(res.t < 2.0 && res.steps > 0);
    ENSURE(all_finite(d.u, m->neq) && all_finite(d.v, m->neq) && isfinite(res.e_end.total));
    ENSURE_CLOSE(wt.t_last, res.t, 0.0);
    /* below the limit the same run completes */
    d.opt.dt = 0.9 * 2.0 / w;
    d.opt.output_every = d.opt.dt;
    d.opt.t_end = 0.5;
    ENSURE(ancf_dynamics_run(&d, &cb, &res) == ANCF_OK);
    ancf_dynamics_free(&d);
    ancf_model_free(m);
}

/* Outputs at the first step at or after each multiple of output_every, and at t_end. */
static void test_output_times(void)
{
    ancf_model *m = pendulum(4);
    ancf_dynamic_options o = options(ANCF_DYN_TRAPEZOIDAL, 3e-3, 0.1);
    o.output_every = 0.01; /* not a multiple of dt */
    watch w = {m, 0, 0, 0, 0, 0.0, 0, 0, 0, NULL, 0};
    ancf_dynamic_result res;
    ENSURE(run(m, &o, &w, &res, NULL) == ANCF_OK);
    ENSURE(res.steps == 34);         /* 33 steps of 3e-3 and a last one of 1e-3 */
    ENSURE_CLOSE(w.t_last, 0.1, 1e-15);
    ENSURE(w.calls == 11);           /* t = 0, 0.012, 0.021, ..., 0.099 ~ 0.1 */
    ancf_model_free(m);
}

/* Adaptive stepping: lands on the output times, varies the step, and agrees with a fine
   fixed-step run to well within the requested local accuracy times the number of steps. */
static void test_adaptive(void)
{
    ancf_model *m = pendulum(8);
    ancf_dynamic_options o = options(ANCF_DYN_TRAPEZOIDAL, 1e-3, 0.6);
    o.output_every = 0.05;
    o.adaptive = 1;
    o.error_tolerance = 1e-7;
    watch w = {m, 0, 0, 0, 0, 0.0, 0, 0, 0, NULL, 0};
    ancf_dynamic_result res;
    ancf_dynamics da, df;
    ENSURE(run(m, &o, &w, &res, &da) == ANCF_OK);
    ENSURE(w.calls == 13);
    ENSURE(res.dt_min_used < 0.5 * res.dt_max_used);
    ancf_dynamic_options f = options(ANCF_DYN_TRAPEZOIDAL, 1e-5, 0.6);
    f.output_every = 0.6;
    ancf_dynamic_result rf;
    watch wf = {m, 0, 0, 0, 0, 0.0, 0, 0, 0, NULL, 0};
    ENSURE(run(m, &f, &wf, &rf, &df) == ANCF_OK);
    ancf_sample ea, ef;
    const ancf_at_def at = {ANCF_AT_END, 0, 0};
    ancf_sample_at(m, da.q, &at, &ea);
    ancf_sample_at(m, df.q, &at, &ef);
    ENSURE_SMALL(hypot(ea.x - ef.x, ea.y - ef.y), 1e-7 * 1.2 * (double)res.steps);
    ancf_dynamics_free(&da);
    ancf_dynamics_free(&df);
    ancf_model_free(m);
}

/* Generalized-alpha with rho_inf = 1 (alpha_m = alpha_f = 1/2) is the trapezoidal rule. */
static void test_rho_one_is_trapezoidal(void)
{
    ancf_model *m = pendulum(6);
    ancf_dynamics d[2];
    for (int k = 0; k < 2; k++) {
        ancf_dynamic_options o = options(k ? ANCF_DYN_GENERALIZED_ALPHA : ANCF_DYN_TRAPEZOIDAL, 1e-3, 0.5);
        o.rho_inf = 1.0;
        o.newton = ANCF_DYN_NEWTON_FULL;
        o.tolerance = 1e-14;
        watch w = {m, 0, 0, 0, 0, 0.0, 0, 0, 0, NULL, 0};
        ancf_dynamic_result res;
        ENSURE(run(m, &o, &w, &res, &d[k]) == ANCF_OK);
    }
    double diff = 0.0;
    for (int i = 0; i < m->neq; i++) diff = fmax(diff, fabs(d[0].u[i] - d[1].u[i]));
    ENSURE_SMALL(diff, 1e-11);
    ancf_dynamics_free(&d[0]);
    ancf_dynamics_free(&d[1]);
    ancf_model_free(m);
}

static void test_options(void)
{
    char err[128];
    ancf_dynamic_options o = options(ANCF_DYN_TRAPEZOIDAL, 1e-3, 1.0);
    ENSURE(ancf_dynamic_options_check(&o, err, sizeof err) == ANCF_OK);
    ancf_dynamic_options b = o;
    b.dt = 0;
    ENSURE(ancf_dynamic_options_check(&b, err, sizeof err) == ANCF_ERR_INVALID && strncmp(err, "dt", 2) == 0);
    b = o;
    b.t_end = -1;
    ENSURE(ancf_dynamic_options_check(&b, err, sizeof err) == ANCF_ERR_INVALID && strncmp(err, "t_end", 5) == 0);
    b = o;
    b.output_every = 1e-4;
    ENSURE(ancf_dynamic_options_check(&b, err, sizeof err) == ANCF_ERR_INVALID);
    b = o;
    b.rho_inf = 1.5;
    ENSURE(ancf_dynamic_options_check(&b, err, sizeof err) == ANCF_ERR_INVALID);
    b = options(ANCF_DYN_EXPLICIT, 1e-3, 1.0);
    b.adaptive = 1;
    ENSURE(ancf_dynamic_options_check(&b, err, sizeof err) == ANCF_ERR_INVALID);
    /* a massless beam cannot be integrated */
    ancf_scene_def d;
    beam(&d, 2, 1.0, 1e5, 1.0, 0.0);
    ancf_model *m;
    ENSURE(ancf_model_build(&d, &m, err, sizeof err) == ANCF_OK);
    ancf_dynamics dyn;
    ENSURE(ancf_dynamics_init(&dyn, m, NULL, &o) == ANCF_ERR_INVALID);
    ancf_model_free(m);
}

int main(void)
{
    test_free_fall();
    test_rigid_rotation();
    test_work_balance();
    test_no_allocation();
    test_interrupt();
    test_explicit_blowup();
    test_output_times();
    test_adaptive();
    test_rho_one_is_trapezoidal();
    test_options();
    TEST_EXIT();
}
