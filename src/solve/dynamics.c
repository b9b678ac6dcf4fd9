/* Time stepping over the statics residual and tangent: implicit trapezoidal and
   generalized-alpha with full or modified Newton, explicit velocity Verlet, energies. */
#include "solve/dynamics.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/alloc.h"
#include "core/timer.h"
#include "fem/shape.h"

void ancf_dynamic_options_from_def(const ancf_dynamic_def *d, ancf_dynamic_options *o)
{
    memset(o, 0, sizeof *o);
    o->integrator = d->integrator;
    o->dt = d->dt;
    o->t_end = d->t_end;
    o->output_every = d->output_every;
    o->rho_inf = d->rho_inf;
    o->newton = d->newton;
    o->tolerance = d->tolerance > 0 ? d->tolerance : 1e-10;
    o->max_iterations = d->max_iterations > 0 ? d->max_iterations : 25;
    o->refactor_theta = 3e-3;
    o->adaptive = d->adaptive;
    o->error_tolerance = d->error_tolerance > 0 ? d->error_tolerance : 1e-6;
    o->dt_min = d->dt_min;
    o->dt_max = d->dt_max;
    o->blowup_ratio = 0.5;
    o->extrapolate = 1;
}

static ancf_status bad(char *err, size_t n, const char *msg)
{
    if (err && n) snprintf(err, n, "%s", msg);
    return ANCF_ERR_INVALID;
}

ancf_status ancf_dynamic_options_check(const ancf_dynamic_options *o, char *err, size_t n)
{
    if (o->integrator < ANCF_DYN_TRAPEZOIDAL || o->integrator > ANCF_DYN_EXPLICIT)
        return bad(err, n, "integrator: unknown integrator");
    if (!(o->dt > 0) || !isfinite(o->dt)) return bad(err, n, "dt: expected a positive time step");
    if (!(o->t_end >= 0) || !isfinite(o->t_end)) return bad(err, n, "t_end: expected a time >= 0");
    if (!o->adaptive && !(o->t_end / o->dt <= 1e9)) /* the step count must fit (the loader's limit) */
        return bad(err, n, "dt: too small for t_end: more than 1e9 fixed steps");
    if (!(o->output_every == 0 || (isfinite(o->output_every) && o->output_every >= o->dt * (1 - 1e-12))))
        return bad(err, n, "output_every: expected 0 (every step) or an interval >= dt");
    if (!(o->rho_inf >= 0 && o->rho_inf <= 1)) return bad(err, n, "rho_inf: expected a number from 0 to 1");
    if (o->newton != ANCF_DYN_NEWTON_MODIFIED && o->newton != ANCF_DYN_NEWTON_FULL)
        return bad(err, n, "newton: expected modified or full");
    if (!(o->tolerance > 0 && o->tolerance < 1)) return bad(err, n, "tolerance: expected a number > 0 and < 1");
    if (o->max_iterations < 1) return bad(err, n, "max_iterations: expected an integer >= 1");
    if (!(o->refactor_theta > 0 && o->refactor_theta < 1)) return bad(err, n, "refactor_theta: expected (0, 1)");
    if (o->adaptive && o->integrator == ANCF_DYN_EXPLICIT)
        return bad(err, n, "adaptive: adaptive stepping is for the implicit integrators only");
    if (o->adaptive && !(o->error_tolerance > 0)) return bad(err, n, "error_tolerance: expected a positive number");
    if (o->dt_min < 0 || o->dt_max < 0 || (o->dt_min > 0 && o->dt_min > o->dt) ||
        (o->dt_max > 0 && o->dt_max < o->dt))
        return bad(err, n, "dt_min, dt_max: expected 0 <= dt_min <= dt <= dt_max");
    if (!(o->blowup_ratio > 0)) return bad(err, n, "blowup_ratio: expected a positive number");
    return ANCF_OK;
}

/* Integrator parameters.
   Trapezoidal rule = Newmark with beta = 1/4, gamma = 1/2 (alpha_m = alpha_f = 0).
   Generalized-alpha in the form of Arnold & Bruls (2007), which keeps the equation of motion
   at t_{n+1} and carries a pseudo-acceleration a:
     (1 - alpha_m) a_{n+1} + alpha_m a_n = (1 - alpha_f) u''_{n+1} + alpha_f u''_n,
     u_{n+1} = u_n + h v_n + h^2 (1/2 - beta) a_n + h^2 beta a_{n+1},
     v_{n+1} = v_n + h (1 - gamma) a_n + h gamma a_{n+1},
   with Chung & Hulbert's optimal parameters for the spectral radius rho at h -> infinity:
     alpha_m = (2 rho - 1)/(rho + 1), alpha_f = rho/(rho + 1), gamma = 1/2 - alpha_m + alpha_f,
     beta = (gamma + 1/2)^2 / 4
   (second order; rho = 1 gives alpha_m = alpha_f = 1/2, gamma = 1/2, beta = 1/4 and a = u''
   for all n: the trapezoidal rule). */
static void set_parameters(ancf_dynamics *d)
{
    const ancf_dynamic_options *o = &d->opt;
    if (o->integrator == ANCF_DYN_GENERALIZED_ALPHA) {
        const double rho = o->rho_inf;
        d->alpha_m = (2.0 * rho - 1.0) / (rho + 1.0);
        d->alpha_f = rho / (rho + 1.0);
        d->gamma = 0.5 - d->alpha_m + d->alpha_f;
        d->beta = 0.25 * (d->gamma + 0.5) * (d->gamma + 0.5);
    } else {
        d->alpha_m = d->alpha_f = 0.0;
        d->beta = o->integrator == ANCF_DYN_EXPLICIT ? 0.0 : 0.25;
        d->gamma = 0.5;
    }
}

void ancf_dynamics_free(ancf_dynamics *d)
{
    if (d->ops) {
        if (d->mctx) d->ops->free(d->mctx);
        if (d->jctx) d->ops->free(d->jctx);
    }
    ancf_system_free(&d->sys);
    ancf_free(d->mcol);
    ancf_free(d->mrow);
    ancf_free(d->mval);
    double **arrays[] = {&d->mass, &d->jac, &d->u, &d->v, &d->acc, &d->ap, &d->u1, &d->v1, &d->acc1,
                         &d->ap1, &d->ap_old, &d->u_init, &d->v_init, &d->q, &d->r, &d->w, &d->ubase,
                         &d->scale, &d->fg, &d->theta, &d->rp_prev, &d->uls, &d->dls};
    for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++) ancf_free(*arrays[i]);
    memset(d, 0, sizeof *d);
}

ancf_status ancf_dynamics_init(ancf_dynamics *d, const ancf_model *m, const ancf_linsolver_ops *ops,
                               const ancf_dynamic_options *o)
{
    memset(d, 0, sizeof *d);
    if (ancf_dynamic_options_check(o, NULL, 0) != ANCF_OK) return ANCF_ERR_INVALID;
    if (!(m->rhoA > 0)) return ANCF_ERR_INVALID;
    d->model = m;
    d->opt = *o;
    set_parameters(d);
    d->ops = ops ? ops : ancf_linsolver_default();
    ancf_status st = ancf_system_init(m, &d->sys);
    if (st != ANCF_OK) return st;
    const size_t n = (size_t)m->neq + 1, nz = (size_t)d->sys.nnz + 1, nd = (size_t)m->ndof + 1;
    const size_t nt = (size_t)m->n_torques + 1;
    double **vec[] = {&d->u, &d->v, &d->acc, &d->ap, &d->u1, &d->v1, &d->acc1, &d->ap1, &d->ap_old,
                      &d->u_init, &d->v_init, &d->r, &d->w, &d->ubase, &d->scale, &d->uls, &d->dls};
    int ok = 1;
    for (size_t i = 0; i < sizeof vec / sizeof vec[0]; i++) ok &= (*vec[i] = ancf_calloc(n, sizeof(double))) != NULL;
    ok &= (d->mass = ancf_calloc(nz, sizeof(double))) != NULL;
    ok &= (d->jac = ancf_calloc(nz, sizeof(double))) != NULL;
    ok &= (d->q = ancf_calloc(nd, sizeof(double))) != NULL;
    ok &= (d->fg = ancf_calloc(nd, sizeof(double))) != NULL;
    ok &= (d->theta = ancf_calloc(nt, sizeof(double))) != NULL;
    ok &= (d->rp_prev = ancf_calloc(2 * nt, sizeof(double))) != NULL;
    if (!ok) {
        ancf_dynamics_free(d);
        return ANCF_ERR_NOMEM;
    }
    for (int c = 0; c < m->ndof; c++) {
        const int e = m->eq[c];
        if (e >= 0) d->scale[e] = (c % ANCF_NODE_DOFS) < 2 ? m->length : 1.0;
    }
    /* Consistent gravity load in full coordinates: its work on q - q0 is exactly
       int rhoA g . (r - r0) ds, since r is linear in q (Eq. 14). */
    for (int i = 0; i < m->def.n_loads; i++) {
        const ancf_load_def *ld = &m->def.loads[i];
        if (ld->type != ANCF_LOAD_GRAVITY) continue;
        const double b[2] = {m->rhoA * ld->value[0], m->rhoA * ld->value[1]};
        for (int e = 0; e < m->n_elements; e++) {
            double fe[8];
            ancf_element_distributed_load(m->refs[e].L, b, fe);
            for (int k = 0; k < 8; k++) d->fg[ANCF_NODE_DOFS * m->conn[e][k / 4] + k % 4] += fe[k];
        }
    }
    d->Mcsc = (ancf_csc){d->sys.n, d->sys.nnz, d->sys.colptr, d->sys.rowind, d->mass};
    d->Jcsc = (ancf_csc){d->sys.n, d->sys.nnz, d->sys.colptr, d->sys.rowind, d->jac};
    ancf_system_assemble_mass(m, &d->sys, d->mass);
    int nzm = 0;
    for (int k = 0; k < d->sys.nnz; k++) nzm += d->mass[k] != 0.0;
    d->mcol = ancf_calloc(n, sizeof *d->mcol);
    d->mrow = ancf_calloc((size_t)nzm + 1, sizeof *d->mrow);
    d->mval = ancf_calloc((size_t)nzm + 1, sizeof *d->mval);
    if (!d->mcol || !d->mrow || !d->mval) {
        ancf_dynamics_free(d);
        return ANCF_ERR_NOMEM;
    }
    for (int j = 0, p = 0; j < d->sys.n; j++) {
        for (int k = d->sys.colptr[j]; k < d->sys.colptr[j + 1]; k++)
            if (d->mass[k] != 0.0) {
                d->mrow[p] = d->sys.rowind[k];
                d->mval[p++] = d->mass[k];
            }
        d->mcol[j + 1] = p;
    }
    if (m->neq > 0) {
        st = d->ops->analyze(&d->mctx, &d->Mcsc);
        if (st == ANCF_OK) st = d->ops->factor(d->mctx, &d->Mcsc);
        if (st == ANCF_OK && o->integrator != ANCF_DYN_EXPLICIT) st = d->ops->analyze(&d->jctx, &d->Jcsc);
        if (st != ANCF_OK) {
            ancf_dynamics_free(d);
            return st;
        }
    }
    d->newton_c = 1e3;
    return ANCF_OK;
}

void ancf_dynamics_rigid_velocity(const ancf_model *m, const double v0[2], double omega, const double c[2],
                                  double *vfull)
{
    for (int k = 0; k < m->n_nodes; k++) {
        const double *q0 = m->q0 + ANCF_NODE_DOFS * k;
        double *vk = vfull + ANCF_NODE_DOFS * k;
        /* e3 x (x, y) = (-y, x) */
        vk[0] = v0[0] - omega * (q0[1] - c[1]);
        vk[1] = v0[1] + omega * (q0[0] - c[0]);
        vk[2] = -omega * q0[3];
        vk[3] = omega * q0[2];
    }
}

double ancf_dynamics_set_velocity(ancf_dynamics *d, const double *vfull)
{
    const ancf_model *m = d->model;
    double dropped = 0.0;
    for (int k = 0; k < m->n_nodes; k++) {
        const double *f = vfull + ANCF_NODE_DOFS * k, *fr = m->frame + 4 * k;
        /* slopes in the nodal frame (t, n): components t . v', n . v' (identity unless rotated) */
        const double loc[4] = {f[0], f[1], fr[0] * f[2] + fr[1] * f[3], fr[2] * f[2] + fr[3] * f[3]};
        for (int c = 0; c < 4; c++) {
            const int e = m->eq[ANCF_NODE_DOFS * k + c];
            if (e >= 0) d->v_init[e] = loc[c];
            else dropped = fmax(dropped, fabs(loc[c]));
        }
    }
    return dropped;
}

/* Assembles r(u) = f_int - f_ext (and the tangent into sys.values) at q = q0 + T u. */
static double assemble(ancf_dynamics *d, const double *u, int tangent, ancf_dynamic_result *res)
{
    const double t0 = ancf_now();
    ancf_model_expand(d->model, u, d->q);
    const double U = ancf_system_assemble(d->model, &d->sys, d->q, 1.0, d->r, NULL, tangent);
    if (res) {
        res->assemblies++;
        res->tangent_assemblies += tangent != 0;
        res->time_assembly += ancf_now() - t0;
    }
    return U;
}

/* y = M x with the compact copy of M (exact zeros of the pattern dropped: the mass matrix
   does not couple the x and y directions). M is symmetric, so column j of the CSC is row j:
   each y_j is a gathered dot product. */
static void mass_mul(const ancf_dynamics *d, const double *x, double *y)
{
    const int n = d->model->neq;
    for (int j = 0; j < n; j++) {
        double s = 0.0;
        for (int p = d->mcol[j]; p < d->mcol[j + 1]; p++) s += d->mval[p] * x[d->mrow[p]];
        y[j] = s;
    }
}

static double dot(const double *a, const double *b, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) s += a[i] * b[i];
    return s;
}

/* Slope r' at the point of torque k for the full coordinates in d->q. */
static void torque_slope(const ancf_dynamics *d, int k, double rp[2])
{
    const ancf_torque_load *t = &d->model->torques[k];
    double qe[8];
    ancf_model_gather(d->model, t->elem, d->q, qe);
    ancf_shape_eval(d->model->refs[t->elem].L, t->x, qe, NULL, rp, NULL);
}

/* Energies of the state (u, v) with strain energy U; d->q must hold q0 + T u. The torques'
   unwrapped angles advance to this state. w is overwritten. */
static void energy_at(ancf_dynamics *d, const double *u, const double *v, double U, ancf_dyn_energy *e)
{
    const ancf_model *m = d->model;
    const int n = m->neq;
    mass_mul(d, v, d->w);
    e->kinetic = 0.5 * dot(v, d->w, n);
    e->strain = U;
    double wg = 0.0;
    for (int c = 0; c < m->ndof; c++) wg += d->fg[c] * (d->q[c] - m->q0[c]);
    e->gravity = 0.0 - wg; /* (no -0 at rest) */
    /* Dead loads: f_ext . u is their work (f_ext includes gravity, whose share is wg). A torque
       M at a point does work M (theta - theta0), theta the unwrapped slope angle (Eq. 15). */
    double work = dot(m->fext, u, n) - wg;
    for (int k = 0; k < m->n_torques; k++) {
        double rp[2];
        const double *p = d->rp_prev + 2 * k;
        torque_slope(d, k, rp);
        const double th = d->theta[k] + atan2(p[0] * rp[1] - p[1] * rp[0], p[0] * rp[0] + p[1] * rp[1]);
        work += m->torques[k].value * th;
        d->theta[k] = th;
        d->rp_prev[2 * k] = rp[0];
        d->rp_prev[2 * k + 1] = rp[1];
    }
    e->work = work;
    e->total = e->kinetic + e->strain + e->gravity - e->work;
    e->drift = 0.0;
}

/* One implicit step of size h from (u, v, acc, ap) into (u1, v1, acc1, ap1).
   Unknown u1; with c = (1 - alpha_m) / ((1 - alpha_f) beta h^2) the update formulas give
     u''_{n+1} = c (u1 - ubase) + (alpha_m a_n - alpha_f u''_n) / (1 - alpha_f),
     ubase = u_n + h v_n + h^2 (1/2 - beta) a_n,
   and Newton solves R(u1) = M u''_{n+1}(u1) + r(u1) = 0 with dR/du1 = c M + K, i.e.
   (M + K / c) du = -R / c, from the predictor a_{n+1} = 2 a_n - a_{n-1}. Increments are
   measured as max |du_i| / scale_i (scale = beam length for positions, 1 for slopes). Every
   step makes at least one update; it is accepted after an update
   - whose own size is <= tol (converged: the next one would be smaller still), or
   - whose error estimate is <= tol: C du^2 after an update with a fresh tangent (quadratic
     convergence du_{k+1} ~ C du_k^2, C learnt from the iterations), or theta/(1 - theta) du
     for a contraction theta = du_k / du_{k-1} measured in this step (linear convergence).
   The strain energy of the accepted state is carried from the last assembly to first order,
   U(u1 + du) = U(u1) + (r + f_ext) . du, an error of du'K du / 2 (~1e-13 J in the pendulum);
   with torque loads (f_int is then not r + f_ext) only the first rule applies, so the error
   is at most |f_torque| tol. Far from convergence (update > 1e-6) an update that raised
   ||R|| is halved, up to 6 times (line search). Full Newton refactorises at every iterate
   it updates from; modified Newton keeps the factorisation (also across steps) while theta
   stays below refactor_theta, and refactorises when it grows, when a stale matrix stops
   contracting, or when the step size changed by more than 5 %. */
static ancf_status implicit_step(ancf_dynamics *d, double h, int full, int *iters, double *Uout,
                                 ancf_dynamic_result *res)
{
    const ancf_model *m = d->model;
    const int n = m->neq;
    const double am = d->alpha_m, af = d->alpha_f, be = d->beta, ga = d->gamma;
    const double bh2 = be * h * h, c = (1.0 - am) / ((1.0 - af) * bh2), ic = 1.0 / c;
    const double tol = d->opt.tolerance;
    const int shortcut = m->n_torques == 0;
    for (int i = 0; i < n; i++) {
        d->ubase[i] = d->u[i] + h * d->v[i] + h * h * (0.5 - be) * d->ap[i];
        /* predictor: a_{n+1} extrapolated linearly from a_{n-1}, a_n (or held) */
        const double apred = (d->opt.extrapolate && d->have_old) ? 2.0 * d->ap[i] - d->ap_old[i] : d->ap[i];
        d->u1[i] = d->ubase[i] + bh2 * apred;
    }
    int need_tangent = full || d->h_factored == 0.0 || fabs(h / d->h_factored - 1.0) > 0.05;
    double inc_prev = 0.0, U = 0.0, rn_prev = INFINITY, alpha = 1.0;
    int updates = 0, factor_age = 99;
    *iters = 0;
    for (;;) {
        U = assemble(d, d->u1, need_tangent, res);
        for (int i = 0; i < n; i++) d->acc1[i] = c * (d->u1[i] - d->ubase[i]) + (am * d->ap[i] - af * d->acc[i]) / (1.0 - af);
        mass_mul(d, d->acc1, d->w);
        double rn = 0.0;
        for (int i = 0; i < n; i++) {
            d->w[i] += d->r[i];
            rn += d->w[i] * d->w[i];
        }
        if (updates > 0 && inc_prev > 1e-6 && !(rn <= rn_prev) && alpha > 1.0 / 64) {
            /* line search: far from convergence (an update above 1e-6) the full update
               raised ||R||: retry along it with half the length (up to 1/64) */
            alpha *= 0.5;
            for (int i = 0; i < n; i++) d->u1[i] = d->uls[i] + alpha * d->dls[i];
            continue;
        }
        alpha = 1.0;
        rn_prev = rn;
        double t0;
        if (need_tangent) {
            t0 = ancf_now();
            for (int k = 0; k < d->sys.nnz; k++) d->jac[k] = d->mass[k] + ic * d->sys.values[k];
            const ancf_status st = d->ops->factor(d->jctx, &d->Jcsc);
            res->factorizations++;
            res->time_factor += ancf_now() - t0;
            if (st != ANCF_OK) {
                d->h_factored = 0.0;
                return st;
            }
            d->h_factored = h;
            factor_age = 0;
            need_tangent = 0;
        }
        t0 = ancf_now();
        const ancf_status st = d->ops->solve(d->jctx, d->w, d->w);
        res->time_solve += ancf_now() - t0;
        if (st != ANCF_OK) return st;
        double inc = 0.0;
        for (int i = 0; i < n; i++) {
            const double s = fabs(d->w[i]) * ic / d->scale[i];
            if (s > inc || isnan(s)) inc = s;
        }
        if (!isfinite(inc)) return ANCF_ERR_NOT_FINITE;
        /* learn C from solves with a factorisation at most one iterate old */
        if (updates > 0 && factor_age <= 1) d->newton_c = fmax(1.0, inc / (inc_prev * inc_prev));
        /* converged: this increment is below the tolerance; it is still applied (so a step
           always makes at least one update and the residual of the accepted state is that
           of a Newton iterate), with the energy carried to first order as below */
        const int converged = inc <= tol;
        const double theta = updates > 0 ? inc / inc_prev : 0.0;
        if (!converged) {
            if (factor_age > 0 && updates > 0 && theta >= 1.0) {
                /* a stale matrix stopped contracting: refactorise here, do not apply this update */
                need_tangent = 1;
                continue;
            }
            if (inc > 1e3 || (factor_age == 0 && updates > 0 && theta > 1e3)) return ANCF_ERR_DIVERGED;
            if (updates >= d->opt.max_iterations) return ANCF_ERR_MAX_ITER;
        }
        double dU = 0.0;
        for (int i = 0; i < n; i++) {
            const double du = -ic * d->w[i];
            dU += (d->r[i] + m->fext[i]) * du;
            d->uls[i] = d->u1[i];
            d->dls[i] = du;
            d->u1[i] += du;
        }
        const double est = factor_age == 0 ? d->newton_c * inc * inc
                                            : (updates > 0 && theta < 1.0 ? theta / (1.0 - theta) * inc : INFINITY);
        updates++;
        factor_age++;
        res->iterations++;
        if (converged || (shortcut && est <= tol)) {
            U += dU;
            break;
        }
        need_tangent = full ? !(d->newton_c * inc * inc <= 0.5 * tol) : updates > 1 && theta > d->opt.refactor_theta;
        inc_prev = inc;
    }
    *iters = updates;
    *Uout = U;
    for (int i = 0; i < n; i++) {
        d->acc1[i] = c * (d->u1[i] - d->ubase[i]) + (am * d->ap[i] - af * d->acc[i]) / (1.0 - af);
        d->ap1[i] = (d->u1[i] - d->ubase[i]) / bh2;
        d->v1[i] = d->v[i] + h * (1.0 - ga) * d->ap[i] + h * ga * d->ap1[i];
    }
    return ANCF_OK;
}

/* Velocity Verlet (central difference) with the consistent mass factorised once:
   v_{n+1/2} = v_n + h/2 a_n, u_{n+1} = u_n + h v_{n+1/2}, M a_{n+1} = -r(u_{n+1}),
   v_{n+1} = v_{n+1/2} + h/2 a_{n+1}. Stable for h < 2 / omega_max (linearised). */
static ancf_status explicit_step(ancf_dynamics *d, double h, double *Uout, ancf_dynamic_result *res)
{
    const int n = d->model->neq;
    for (int i = 0; i < n; i++) {
        d->v1[i] = d->v[i] + 0.5 * h * d->acc[i];
        d->u1[i] = d->u[i] + h * d->v1[i];
    }
    *Uout = assemble(d, d->u1, 0, res);
    const double t0 = ancf_now();
    const ancf_status st = d->ops->solve(d->mctx, d->r, d->acc1);
    res->time_solve += ancf_now() - t0;
    if (st != ANCF_OK) return st;
    for (int i = 0; i < n; i++) {
        d->acc1[i] = -d->acc1[i];
        d->v1[i] += 0.5 * h * d->acc1[i];
        d->ap1[i] = d->acc1[i];
    }
    return ANCF_OK;
}

static void swap(double **a, double **b)
{
    double *t = *a;
    *a = *b;
    *b = t;
}

/* Makes the trial state (u1, v1, acc1, ap1) current; the old pseudo-acceleration moves to
   ap_old (the predictor's history) and the old arrays become the next trial's storage. */
static void accept_trial(ancf_dynamics *d)
{
    swap(&d->u, &d->u1);
    swap(&d->v, &d->v1);
    swap(&d->acc, &d->acc1);
    swap(&d->ap_old, &d->ap1); /* ap_old <- old ap1 storage, then rotate */
    swap(&d->ap, &d->ap_old);  /* ap <- trial, ap_old <- previous ap */
    d->have_old = 1;
}

static void emit(ancf_dynamics *d, const ancf_dyn_callbacks *cb, double t, long step, double h,
                 const ancf_dyn_energy *e, ancf_dynamic_result *res)
{
    res->outputs++;
    if (!cb || !cb->output) return;
    ancf_model_expand(d->model, d->u, d->q);
    const ancf_dyn_state s = {t, step, h, d->q, d->u, d->v, d->acc, *e};
    cb->output(cb->user, &s);
}

/* Energy scale of a state for the blow-up test: everything that can legitimately be
   exchanged (kinetic, strain, gravity, external work). */
static double energy_scale(const ancf_dyn_energy *e)
{
    return fabs(e->kinetic) + fabs(e->strain) + fabs(e->gravity) + fabs(e->work);
}

double ancf_dynamics_omega_max(ancf_dynamics *d, int max_iter)
{
    const int n = d->model->neq;
    if (n == 0) return 0.0;
    assemble(d, d->u, 1, NULL);
    const ancf_csc K = {d->sys.n, d->sys.nnz, d->sys.colptr, d->sys.rowind, d->sys.values};
    double *x = d->u1, *y = d->v1, *mx = d->acc1;
    /* deterministic start with components in every mode */
    unsigned long seed = 12345u;
    for (int i = 0; i < n; i++) {
        seed = seed * 6364136223846793005ul + 1442695040888963407ul;
        x[i] = (double)((seed >> 11) & 0xfffff) / (double)0xfffff - 0.5;
    }
    double lambda = 0.0, hist[10] = {0};
    for (int it = 0; it < max_iter; it++) {
        ancf_csc_matvec(&K, x, y);
        mass_mul(d, x, mx);
        lambda = dot(x, y, n) / dot(x, mx, n); /* Rayleigh quotient x'Kx / x'Mx */
        if (!isfinite(lambda)) return -1.0;
        if (it >= 10 && fabs(lambda - hist[it % 10]) <= 1e-7 * fabs(lambda)) break;
        hist[it % 10] = lambda;
        if (d->ops->solve(d->mctx, y, x) != ANCF_OK) return -1.0;
        const double nx = sqrt(dot(x, x, n));
        if (!(nx > 0) || !isfinite(nx)) return -1.0;
        for (int i = 0; i < n; i++) x[i] /= nx;
    }
    d->omega_max = sqrt(fmax(lambda, 0.0));
    return d->omega_max;
}

ancf_status ancf_dynamics_run(ancf_dynamics *d, const ancf_dyn_callbacks *cb, ancf_dynamic_result *res)
{
    const ancf_model *m = d->model;
    const ancf_dynamic_options *o = &d->opt;
    const int n = m->neq;
    const double wall0 = ancf_now();
    memset(res, 0, sizeof *res);
    memcpy(d->u, d->u_init, (size_t)n * sizeof *d->u);
    memcpy(d->v, d->v_init, (size_t)n * sizeof *d->v);
    d->have_old = 0;
    d->h_factored = 0.0; /* a repeated run starts afresh and gives the same result */
    d->newton_c = 1e3;

    /* consistent initial acceleration: M a0 = -r(u0) */
    double U = assemble(d, d->u, 0, res);
    if (n > 0) {
        const ancf_status st = d->ops->solve(d->mctx, d->r, d->acc);
        if (st != ANCF_OK) {
            res->status = st;
            snprintf(res->message, sizeof res->message, "cannot solve for the initial acceleration: %s",
                     ancf_status_str(st));
            return st;
        }
    }
    for (int i = 0; i < n; i++) {
        d->acc[i] = -d->acc[i];
        d->ap[i] = d->acc[i];
    }
    for (int k = 0; k < m->n_torques; k++) {
        d->theta[k] = 0.0;
        torque_slope(d, k, d->rp_prev + 2 * k);
    }
    ancf_dyn_energy e, e_prev;
    energy_at(d, d->u, d->v, U, &e);
    res->e0 = e;
    const double E0 = e.total;
    double smax = energy_scale(&e);
    res->max_kinetic = e.kinetic;

    const int implicit = o->integrator != ANCF_DYN_EXPLICIT;
    const int full = o->newton == ANCF_DYN_NEWTON_FULL;
    const double oe = o->output_every;
    const double dt_max = o->dt_max > 0 ? o->dt_max : (oe > 0 ? fmax(oe, o->dt) : INFINITY);
    const double dt_min = o->dt_min > 0 ? o->dt_min : o->dt * 1e-6;
    /* fixed step: n_steps steps, t_k = k dt, the last one ending exactly at t_end */
    const long n_steps = o->t_end > 0 ? (long)ceil(o->t_end / o->dt - 1e-6) : 0;
    double t = 0.0, h_ctrl = o->dt, h = o->dt, last_progress = wall0;
    long step = 0, out_k = 1;
    double last_out_t = 0.0;
    emit(d, cb, 0.0, 0, 0.0, &e, res);
    ancf_status st = ANCF_OK;
    res->dt_min_used = INFINITY;

    while (o->adaptive ? t < o->t_end : step < n_steps) {
        if (o->interrupt && *o->interrupt) {
            st = ANCF_ERR_INTERRUPTED;
            snprintf(res->message, sizeof res->message, "interrupted at t = %.9g s (step %ld)", t, step);
            break;
        }
        double t_new;
        if (o->adaptive) {
            h = fmin(h_ctrl, dt_max);
            double t_stop = o->t_end;
            if (oe > 0 && out_k * oe < t_stop) t_stop = out_k * oe;
            if (t + h >= t_stop - 1e-3 * h) {
                h = t_stop - t;
                t_new = t_stop;
            } else {
                t_new = t + h;
            }
        } else {
            t_new = step + 1 < n_steps ? (double)(step + 1) * o->dt : o->t_end;
            h = t_new - t;
        }
        int iters = 0;
        if (implicit) {
            st = implicit_step(d, h, full, &iters, &U, res);
            if (st != ANCF_OK && !full) {
                /* retry from the predictor with a fresh tangent at every iterate */
                res->rejected_steps++;
                st = implicit_step(d, h, 1, &iters, &U, res);
            }
            if (st == ANCF_OK && o->adaptive) {
                /* local error of the displacement, (beta - 1/6) h^2 (u''_{n+1} - u''_n)
                   (Zienkiewicz & Xie 1991), O(h^3): the step is scaled by err^(-1/3) */
                double err = 0.0;
                const double c = fabs(d->beta - 1.0 / 6.0) * h * h;
                for (int i = 0; i < n; i++)
                    err = fmax(err, c * fabs(d->acc1[i] - d->acc[i]) / (o->error_tolerance * d->scale[i]));
                const double fac = err > 0 ? 0.9 * pow(err, -1.0 / 3.0) : 2.0;
                if (err > 1.0) {
                    res->rejected_steps++;
                    h_ctrl = h * fmax(0.2, fac);
                    if (h_ctrl < dt_min) {
                        st = ANCF_ERR_STEP_TOO_SMALL;
                        snprintf(res->message, sizeof res->message,
                                 "step size fell below dt_min = %.3g s at t = %.9g s (local error)", dt_min, t);
                        break;
                    }
                    continue;
                }
                /* do not let a step shortened to hit an output time shrink the controller */
                if (h >= 0.999 * h_ctrl || fac < 1.0) h_ctrl = h * fmin(2.0, fac);
            }
            if (st != ANCF_OK) {
                if (o->adaptive) {
                    res->rejected_steps++;
                    h_ctrl = 0.25 * h;
                    if (h_ctrl >= dt_min) {
                        st = ANCF_OK;
                        continue;
                    }
                    snprintf(res->message, sizeof res->message,
                             "Newton failed (%s) and the step fell below dt_min = %.3g s at t = %.9g s",
                             ancf_status_str(st), dt_min, t);
                    st = ANCF_ERR_STEP_TOO_SMALL;
                } else {
                    snprintf(res->message, sizeof res->message,
                             "Newton failed in the step from t = %.9g s to %.9g s: %s (try a smaller dt, "
                             "or adaptive stepping)",
                             t, t_new, ancf_status_str(st));
                }
                break;
            }
        } else {
            st = explicit_step(d, h, &U, res);
            if (st != ANCF_OK) {
                snprintf(res->message, sizeof res->message, "linear solve failed at t = %.9g s: %s", t,
                         ancf_status_str(st));
                break;
            }
        }
        /* energy of the trial state */
        e_prev = e;
        ancf_model_expand(m, d->u1, d->q);
        energy_at(d, d->u1, d->v1, U, &e);
        e.drift = e.total - E0;
        smax = fmax(smax, energy_scale(&e));
        if (!isfinite(e.total) || fabs(e.drift) > o->blowup_ratio * smax) {
            st = ANCF_ERR_BLOWUP;
            res->blowup = 1;
            if (!isfinite(e.total))
                snprintf(res->message, sizeof res->message, "%s: non-finite state in the step from t = %.9g s "
                         "(dt = %.3g s)%s", ancf_status_str(st), t, h,
                         implicit ? "" : "; the step is above the explicit stability limit");
            else
                snprintf(res->message, sizeof res->message,
                         "%s: |E - E0| = %.3g J in the step from t = %.9g s exceeds %.2g x the "
                         "energy scale %.3g J (dt = %.3g s%s)",
                         ancf_status_str(st), fabs(e.drift), t, o->blowup_ratio, smax, h,
                         implicit ? "" : ", above the explicit limit");
            e = e_prev;
            break;
        }
        accept_trial(d);
        t = t_new;
        step++;
        res->steps = step;
        if (iters > res->max_step_iterations) res->max_step_iterations = iters;
        res->dt_min_used = fmin(res->dt_min_used, h);
        res->dt_max_used = fmax(res->dt_max_used, h);
        res->max_kinetic = fmax(res->max_kinetic, e.kinetic);
        res->max_drift = fmax(res->max_drift, fabs(e.drift));
        res->max_rise = fmax(res->max_rise, e.drift);
        const int at_end = o->adaptive ? t >= o->t_end : step >= n_steps;
        if (oe == 0 || t >= out_k * oe - 1e-9 * h || at_end) {
            emit(d, cb, t, step, h, &e, res);
            last_out_t = t;
            if (oe > 0)
                while (out_k * oe <= t + 1e-9 * h) out_k++;
        }
        if (cb && cb->progress && cb->progress_interval > 0 && (step & 63) == 0) {
            const double now = ancf_now();
            if (now - last_progress >= cb->progress_interval) {
                last_progress = now;
                ancf_model_expand(m, d->u, d->q);
                const ancf_dyn_state s = {t, step, h, d->q, d->u, d->v, d->acc, e};
                cb->progress(cb->user, &s, o->t_end, now - wall0);
            }
        }
    }
    if (st != ANCF_OK && last_out_t != t) emit(d, cb, t, step, h, &e, res); /* the last completed step */
    ancf_model_expand(m, d->u, d->q);
    res->status = st;
    res->completed = st == ANCF_OK;
    res->t = t;
    res->e_end = e;
    if (res->steps == 0) res->dt_min_used = 0.0;
    res->time_s = ancf_now() - wall0;
    return st;
}
