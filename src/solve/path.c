/* Static path following: Crisfield arc length / displacement control, adaptive steps,
   critical points from the tangent's inertia refined by regula falsi on its eigenvalue. */
#include "solve/path.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/alloc.h"
#include "core/log.h"
#include "core/timer.h"
#include "fem/shape.h"

/* Number of work vectors of length neq in ps->ws. */
#define N_WORK 18

#ifndef PATH_LOG
#define PATH_LOG ANCF_LOG_DEBUG
#endif

/* Constraint closing the equilibrium equations r(u, lambda) = f_int(u) - lambda p(u) = 0. */
enum { MODE_ARC, MODE_DISP, MODE_LOAD, MODE_PLANE };

typedef struct {
    int mode;
    const double *u0; /* base point of the step */
    double lam0;
    double radius;    /* arc: ||u - u0||_M^2 + wc (lambda - lam0)^2 = radius^2;
                         disp: g . (u - u0) = radius; load: lambda = lam0 + dlam fixed;
                         plane: g ._M (u - u0) + wc radius (lambda - lam0) = 0 */
    double wc;        /* arc, plane: load weight (0 = cylindrical) */
    const double *g;  /* disp: control functional; plane: normal (u part) */
} constraint;

void ancf_path_options_default(ancf_path_options *o)
{
    memset(o, 0, sizeof *o);
    o->method = ANCF_PATH_ARC_LENGTH;
    o->constraint = ANCF_PATH_CYLINDRICAL;
    o->control.kind = ANCF_AT_END;
    o->component = 1;
    o->max_steps = 100;
    o->target_iterations = 6;
    o->max_step_ratio = 10.0;
    o->min_step_ratio = 1e-6;
    o->tolerance = 1e-10;
    o->max_iterations = 25;
    o->detect = 1;
}

void ancf_path_options_from_def(const ancf_study_def *d, double load_ref, ancf_path_options *o)
{
    const ancf_path_def *p = &d->path;
    ancf_path_options_default(o);
    o->method = p->method == 1 ? ANCF_PATH_DISPLACEMENT : ANCF_PATH_ARC_LENGTH;
    o->constraint = p->constraint == 1 ? ANCF_PATH_SPHERICAL : ANCF_PATH_CYLINDRICAL;
    o->control = p->control;
    o->component = p->component;
    o->step = p->step;
    o->max_load_factor = p->max_load_factor;
    o->max_displacement = p->max_displacement;
    if (p->max_steps > 0) o->max_steps = p->max_steps;
    if (p->target_iterations > 0) o->target_iterations = p->target_iterations;
    if (p->max_step_ratio >= 1) o->max_step_ratio = p->max_step_ratio;
    if (d->tolerance > 0) o->tolerance = d->tolerance;
    if (d->max_iterations > 0) o->max_iterations = d->max_iterations;
    o->detect = p->detect;
    o->stop_after_critical = p->stop_after_critical;
    o->n_levels = p->n_report_loads < ANCF_PATH_MAX_LEVELS ? p->n_report_loads : ANCF_PATH_MAX_LEVELS;
    for (int i = 0; i < o->n_levels; i++) o->levels[i] = p->report_loads[i] / load_ref;
}

double ancf_path_reference_load(const ancf_scene_def *d)
{
    if (d->n_loads < 1) return 1.0;
    const ancf_load_def *l = &d->loads[0];
    const double v = l->type == ANCF_LOAD_TORQUE ? fabs(l->value[0]) : hypot(l->value[0], l->value[1]);
    return v > 0 ? v : 1.0;
}

/* ---- small vector helpers ------------------------------------------------------------- */

static double dot(const double *a, const double *b, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) s += a[i] * b[i];
    return s;
}

/* a . b in the scaled metric M = diag(1 / scale^2) (positions / beam length). */
static double dot_m(const ancf_path *ps, const double *a, const double *b)
{
    double s = 0.0;
    for (int i = 0; i < ps->n; i++) s += a[i] * b[i] * ps->wu[i];
    return s;
}

static void copy(double *dst, const double *src, int n)
{
    memcpy(dst, src, (size_t)n * sizeof *dst);
}

int ancf_path_control_vector(const ancf_model *m, const ancf_at_def *at, int component, double *g)
{
    int e, node;
    double x, S[4];
    memset(g, 0, (size_t)m->neq * sizeof *g);
    if (component < 0 || component > 1 || !ancf_model_locate(m, at, &e, &x, &node)) return 0;
    ancf_shape(m->refs[e].L, x, S, NULL, NULL);
    /* r_c(x) = sum_k S_2k r_k,c + S_2k+1 r'_k,c; a rotated node's slope is q0' + d_t t + d_n n
       (model.h), so d r'_c / d d_t = t_c and d r'_c / d d_n = n_c. */
    for (int k = 0; k < 2; k++) {
        const int nd = m->conn[e][k];
        const int *eq = m->eq + ANCF_NODE_DOFS * nd;
        if (eq[component] >= 0) g[eq[component]] += S[2 * k];
        if (m->rotated[nd]) {
            const double *fr = m->frame + 4 * nd;
            if (eq[2] >= 0) g[eq[2]] += S[2 * k + 1] * fr[component];
            if (eq[3] >= 0) g[eq[3]] += S[2 * k + 1] * fr[2 + component];
        } else if (eq[2 + component] >= 0) {
            g[eq[2 + component]] += S[2 * k + 1];
        }
    }
    for (int i = 0; i < m->neq; i++)
        if (g[i] != 0.0) return 1;
    return -1;
}

/* ---- linear algebra on the Newton context --------------------------------------------- */

/* Assembles r, K and p = f_ext + f_torque at (u, lambda); returns ||r||_2, sets the floor. */
static double assemble(ancf_path *ps, const double *u, double lam, double *floor)
{
    double rn;
    ancf_newton_residual(ps->nw, u, lam, &rn, floor);
    ancf_system_load(ps->nw->model, &ps->nw->sys, ps->nw->q, ps->p);
    return rn;
}

static ancf_status factor(ancf_path *ps)
{
    ancf_newton *nw = ps->nw;
    const double t0 = ancf_now();
    const ancf_status st = nw->ops->factor(nw->lctx, &nw->A);
    nw->stats.factorizations++;
    nw->stats.time_factor += ancf_now() - t0;
    return st;
}

static ancf_status solve(ancf_path *ps, const double *b, double *x)
{
    ancf_newton *nw = ps->nw;
    const double t0 = ancf_now();
    const ancf_status st = nw->ops->solve(nw->lctx, b, x);
    nw->stats.time_solve += ancf_now() - t0;
    return st;
}

/* Factors the tangent assembled at a converged point, reads its inertia (*neg = number of
   negative pivots, -1 when the backend cannot tell) and solves t = K^-1 p, the tangent of
   the path per unit load factor (d/dlambda of r(u(lambda), lambda) = 0 gives K du = p). */
static ancf_status analyse(ancf_path *ps, double *t, int *neg)
{
    ancf_status st = factor(ps);
    if (st != ANCF_OK) return st;
    *neg = -1;
    if (ps->have_inertia) {
        ancf_inertia in;
        const ancf_status si = ps->nw->ops->inertia(ps->nw->lctx, &in);
        if (si == ANCF_OK) *neg = in.negative;
        else if (si == ANCF_ERR_UNSUPPORTED) ps->have_inertia = 0;
    }
    return solve(ps, ps->p, t);
}

/* Smallest-magnitude eigenvalue of K x = mu M x (the tangent in the scaled metric) by
   inverse iteration with the current factorisation, warm-started from ps->xe. The Rayleigh
   quotient of z = K^-1 M x needs no product with K: z.K z = z.M x. Uses ps->tmp. */
static double smallest_eigenvalue(ancf_path *ps)
{
    const int n = ps->n;
    double *x = ps->xe, *z = ps->tmp;
    double nx = sqrt(dot_m(ps, x, x)), mu = 0.0, mu_old = 0.0;
    if (!(nx > 0) || !isfinite(nx)) {
        for (int i = 0; i < n; i++) x[i] = sin(1.618 * i + 0.5);
        nx = sqrt(dot_m(ps, x, x));
    }
    for (int i = 0; i < n; i++) x[i] /= nx;
    for (int it = 0; it < 60; it++) {
        for (int i = 0; i < n; i++) z[i] = ps->wu[i] * x[i];
        if (solve(ps, z, z) != ANCF_OK) return NAN;
        const double zmx = dot_m(ps, z, x), zmz = dot_m(ps, z, z);
        if (!(zmz > 0) || !isfinite(zmz)) return 0.0;
        mu = zmx / zmz;
        const double nz = sqrt(zmz);
        for (int i = 0; i < n; i++) x[i] = z[i] / nz;
        if (it > 0 && fabs(mu - mu_old) <= 1e-12 * fabs(mu)) break;
        mu_old = mu;
    }
    return mu;
}

/* ---- corrector -------------------------------------------------------------------------- */

/* Newton iteration on r(u, lambda) = 0 and the constraint c, from the predictor
   u = c->u0 + ps->du, lambda = c->lam0 + *dlam. Each iteration linearises r:
   r + K du' - p dlam' = 0, so du' = du_r + dlam' du_p with K du_r = -r, K du_p = p, and
   dlam' follows from the constraint (Crisfield 1981):
     arc:  ||du + du'||_M^2 + wc (dlam + dlam')^2 = radius^2, a quadratic in dlam'; of its
           two roots the one whose increment makes the smaller angle with the current one;
     disp: g . (du + du') = radius, linear;     load: dlam' = 0 (plain Newton);
     plane: the hyperplane through u0 normal to (g, radius) (Riks), linear.
   Converged as ancf_newton_solve (||r|| <= max(tol |lambda| ||p||, floor) and scaled
   increment <= tol), the increment including |dlam'| / lscale. On success u is the
   converged state and the system holds r, K, p there. Allocates nothing. */
static ancf_status correct(ancf_path *ps, const constraint *c, double *dlam, double *u, int *its)
{
    ancf_newton *nw = ps->nw;
    const int n = ps->n;
    const double tol = ps->opt.tolerance;
    double *du = ps->du, *dur = ps->dur, *dup = ps->dup;
    double r0 = 0.0, inc = INFINITY;
    *its = 0;
    for (int it = 0;; it++) {
        for (int i = 0; i < n; i++) u[i] = c->u0[i] + du[i];
        const double lam = c->lam0 + *dlam;
        double floor;
        const double rn = assemble(ps, u, lam, &floor);
        ps->last_rn = rn;
        if (!isfinite(rn)) return ANCF_ERR_NOT_FINITE;
        if (it == 0) r0 = rn;
        const double pn = sqrt(dot(ps->p, ps->p, n));
        const int res_ok = rn <= fmax(tol * fabs(lam) * pn, floor);
        /* a plane trial takes at least one update, so that it lies on its hyperplane */
        if (res_ok && (it == 0 ? rn <= floor && c->mode != MODE_PLANE : inc <= tol)) return ANCF_OK;
        if (it > 0 && rn > 1e8 * fmax(r0, floor)) return ANCF_ERR_DIVERGED;
        if (it >= ps->opt.max_iterations) return ANCF_ERR_MAX_ITER;
        ancf_status st = factor(ps);
        if (st != ANCF_OK) return st;
        if ((st = solve(ps, nw->r, dur)) != ANCF_OK) return st;
        for (int i = 0; i < n; i++) dur[i] = -dur[i];
        if (c->mode != MODE_LOAD && (st = solve(ps, ps->p, dup)) != ANCF_OK) return st;
        double dl = 0.0;
        if (c->mode == MODE_DISP) {
            const double gp = dot(c->g, dup, n);
            if (!(fabs(gp) > 0)) return ANCF_ERR_SINGULAR;
            dl = (c->radius - dot(c->g, du, n) - dot(c->g, dur, n)) / gp;
        } else if (c->mode == MODE_PLANE) {
            const double den = dot_m(ps, c->g, dup) + c->wc * c->radius;
            if (!(fabs(den) > 0)) return ANCF_ERR_SINGULAR;
            dl = -(dot_m(ps, c->g, du) + dot_m(ps, c->g, dur) + c->wc * c->radius * *dlam) / den;
        } else if (c->mode == MODE_ARC) {
            const double wc = c->wc;
            const double pp = dot_m(ps, dup, dup), pa = dot_m(ps, dup, du) + dot_m(ps, dup, dur);
            const double aa = dot_m(ps, du, du) + 2.0 * dot_m(ps, du, dur) + dot_m(ps, dur, dur);
            const double a1 = pp + wc;
            const double a2 = 2.0 * (pa + wc * *dlam);
            const double a3 = aa + wc * *dlam * *dlam - c->radius * c->radius;
            const double disc = a2 * a2 - 4.0 * a1 * a3;
            if (!(disc >= 0) || !(a1 > 0)) {
                ancf_log(PATH_LOG, "path: arc-length constraint has no real root (disc %.3g)", disc);
                return ANCF_ERR_DIVERGED;
            }
            const double qq = -0.5 * (a2 + copysign(sqrt(disc), a2));
            const double x1 = qq / a1, x2 = qq != 0.0 ? a3 / qq : x1;
            /* angle test: (du + du_r + x du_p) . du + wc (dlam + x) dlam, linear in x */
            const double c0 = dot_m(ps, du, du) + dot_m(ps, du, dur) + wc * *dlam * *dlam;
            const double c1 = dot_m(ps, du, dup) + wc * *dlam;
            dl = (c0 + x1 * c1 >= c0 + x2 * c1) ? x1 : x2;
        }
        inc = fabs(dl) / ps->lscale;
        for (int i = 0; i < n; i++) {
            const double d = c->mode == MODE_LOAD ? dur[i] : dur[i] + dl * dup[i];
            du[i] += d;
            const double s = fabs(d) / nw->scale[i];
            if (s > inc || isnan(s)) inc = s;
        }
        *dlam += dl;
        nw->stats.iterations++;
        (*its)++;
        if (!isfinite(inc)) return ANCF_ERR_NOT_FINITE;
        if (inc > 1e3) return ANCF_ERR_DIVERGED;
    }
}

/* ---- path points, segments --------------------------------------------------------------- */

static void fill_point(const ancf_path *ps, const double *u, double lam, double *control, double disp[2],
                       double *lambda)
{
    disp[0] = dot(ps->gx, u, ps->n);
    disp[1] = dot(ps->gy, u, ps->n);
    *control = disp[ps->opt.component];
    *lambda = lam;
}

static void record(ancf_path *ps, ancf_path_result *res, const double *u, double lam, int neg, int its, double step)
{
    if (res->n_points >= ps->cap_points) return;
    ancf_path_point *pt = &ps->points[res->n_points++];
    fill_point(ps, u, lam, &pt->control, pt->disp, &pt->lambda);
    pt->negative = neg;
    pt->iterations = its;
    pt->step = step;
}

/* A bracket end on a path segment: state, load factor, position s in [0, 1] along the
   segment's chord, and the value of the function whose root is sought. */
typedef struct {
    double *u;
    double lam, s, f;
} seg_end;

/* Sets the chord P -> Q of a segment search: ps->dir = uq - up, ps->dir_lam = lq - lp. */
static void set_chord(ancf_path *ps, const double *up, double lp, const double *uq, double lq)
{
    for (int i = 0; i < ps->n; i++) ps->dir[i] = uq[i] - up[i];
    ps->dir_lam = lq - lp;
}

/* Solves the path point on the hyperplane normal to the chord (direction metric) through
   the chord point P + s (Q - P), predicted by linear interpolation between the bracket ends
   lo and hi. Unlike a sphere about P, the hyperplane always meets the Newton line, also where
   the path bends sharply near a critical point, and over a gently curved segment each s
   gives one path point. The new point goes to ps->un; the system holds r, K, p there (not
   factored). */
static ancf_status segment_point(ancf_path *ps, const double *up, double lp, double s, const seg_end *lo,
                                 const seg_end *hi, double *lam, int *its)
{
    const double f = (s - lo->s) / (hi->s - lo->s);
    const double lb = lp + s * ps->dir_lam;
    for (int i = 0; i < ps->n; i++) {
        ps->base[i] = up[i] + s * ps->dir[i];
        ps->du[i] = lo->u[i] + f * (hi->u[i] - lo->u[i]) - ps->base[i];
    }
    double dlam = lo->lam + f * (hi->lam - lo->lam) - lb;
    const constraint c = {MODE_PLANE, ps->base, lb, ps->dir_lam, ps->w, ps->dir};
    const ancf_status st = correct(ps, &c, &dlam, ps->un, its);
    *lam = lb + dlam;
    return st;
}

/* Next trial distance in (lo.s, hi.s): regula falsi on f when f changes sign across the
   bracket (Illinois-modified by the caller), else bisection. */
static double next_trial(const seg_end *lo, const seg_end *hi)
{
    double s = 0.5 * (lo->s + hi->s);
    if (lo->f * hi->f < 0) {
        const double t = (lo->s * hi->f - hi->s * lo->f) / (hi->f - lo->f);
        if (t > lo->s && t < hi->s) s = t;
    }
    return s;
}

/* Refines a critical point between the path points A (ua, la, neg_a) and B (ub, lb), whose
   tangent was just factored. The tangent is singular at a limit or bifurcation point, so its
   smallest eigenvalue mu(s) (scaled metric) crosses zero there, linearly in the position s
   in [0, 1] along the chord AB. Regula falsi (Illinois) on mu(s), each trial the equilibrium
   on the hyperplane normal to the chord at s; which side a trial lies on is decided by its
   inertia (negative pivots as at A or not), so a poor eigenvalue estimate only slows it
   down. For a limit point lambda is stationary there, so its error is quadratic in the
   error of s. */
static void refine_critical(ancf_path *ps, ancf_path_result *res, const double *ua, double la, int neg_a,
                            const double *ub, double lb, int neg_b, ancf_critical_kind kind, double *lam_c)
{
    ancf_critical_point *cp = &ps->critical[res->n_critical++];
    const int n = ps->n;
    memset(cp, 0, sizeof *cp);
    set_chord(ps, ua, la, ub, lb);
    cp->kind = kind;
    cp->after_point = res->n_points - 2;
    cp->negative_before = neg_a;
    cp->negative_after = neg_b;
    for (int i = 0; i < n; i++) ps->xe[i] = sin(1.618 * i + 0.5);
    /* f: the (Illinois-scaled) interpolation value; mu: the eigenvalue itself */
    seg_end lo = {ps->lo, la, 0.0, 0.0}, hi = {ps->hi, lb, 1.0, 0.0};
    double mu_lo, mu_hi = smallest_eigenvalue(ps); /* B's factorisation is current */
    copy(ps->hi, ub, n);
    copy(ps->lo, ua, n);
    double floor;
    assemble(ps, ua, la, &floor);
    mu_lo = factor(ps) == ANCF_OK ? smallest_eigenvalue(ps) : 0.0;
    lo.f = mu_lo;
    hi.f = mu_hi;
    /* best trial so far: the end with the smaller |mu| */
    double best_mu = fabs(mu_lo) <= fabs(mu_hi) ? mu_lo : mu_hi;
    copy(ps->uc, fabs(mu_lo) <= fabs(mu_hi) ? ua : ub, n);
    *lam_c = fabs(mu_lo) <= fabs(mu_hi) ? la : lb;
    const double mu_ref = fmax(fabs(mu_lo), fabs(mu_hi));
    ancf_log(PATH_LOG, "path: refine between lambda %.15g (mu %.6g) and %.15g (mu %.6g)", la, mu_lo, lb, mu_hi);
    int side_prev = 0, done = 0;
    double s_prev = -1.0;
    for (int it = 0; it < 40 && !done; it++) {
        const double s = next_trial(&lo, &hi);
        double lam;
        int its, neg;
        ancf_status st = segment_point(ps, ua, la, s, &lo, &hi, &lam, &its);
        res->refine_iterations += its;
        if (st == ANCF_ERR_SINGULAR) { /* the trial's tangent is singular to round-off: on C */
            done = 1;
            break;
        }
        if (st != ANCF_OK) {
            ancf_log(PATH_LOG, "path: refinement point at s = %.6g failed (%s)", s, ancf_status_str(st));
            break;
        }
        cp->iterations++;
        st = analyse(ps, ps->dur, &neg);
        if (st == ANCF_ERR_SINGULAR) { /* landed on the singular point itself */
            copy(ps->uc, ps->un, n);
            *lam_c = lam;
            cp->eigenvalue = 0.0;
            cp->refined = 1;
            cp->bracket = hi.s - lo.s;
            return;
        }
        if (st != ANCF_OK) break;
        const double mu = smallest_eigenvalue(ps);
        ancf_log(PATH_LOG, "path: refine %d: s %.17g in [%.17g, %.17g] lambda %.15g neg %d mu %.6g (its %d)", it, s,
                 lo.s, hi.s, lam, neg, mu, its);
        if (fabs(mu) < fabs(best_mu)) {
            best_mu = mu;
            copy(ps->uc, ps->un, n);
            *lam_c = lam;
        }
        seg_end *e = neg == neg_a ? &lo : &hi;
        /* mu with the sign of the other side: the eigenvalue is at its round-off level */
        if ((e == &lo ? mu_hi : mu_lo) * mu > 0) {
            done = 1;
            break;
        }
        const int side = e == &lo ? -1 : 1;
        copy(e->u, ps->un, n);
        e->lam = lam;
        e->s = s;
        e->f = mu;
        if (e == &lo) mu_lo = mu;
        else mu_hi = mu;
        if (side == side_prev) { /* Illinois: halve the stale end's value */
            seg_end *o = e == &lo ? &hi : &lo;
            o->f *= 0.5;
        }
        side_prev = side;
        /* done when the trial no longer moves, mu vanishes, or the bracket closed */
        done = fabs(s - s_prev) <= 1e-9 || fabs(mu) <= 1e-10 * mu_ref || hi.s - lo.s <= 1e-9;
        s_prev = s;
    }
    cp->eigenvalue = best_mu;
    cp->bracket = hi.s - lo.s;
    cp->refined = done;
    /* With a tight bracket, the root of mu interpolated linearly between its ends: lambda is
       linear there at a bifurcation, and at a limit point the interpolation's error is
       O(bracket^2) below the (stationary) maximum. */
    if (done && mu_lo * mu_hi < 0 && hi.s - lo.s <= 1e-4) {
        const double t = mu_lo / (mu_lo - mu_hi);
        for (int i = 0; i < n; i++) ps->uc[i] = lo.u[i] + t * (hi.u[i] - lo.u[i]);
        *lam_c = lo.lam + t * (hi.lam - lo.lam);
    }
}

/* Finds the equilibrium at load factor level on the path segment from P (up, lp) to Q (uq,
   lq), lambda - level changing sign over it: regula falsi on lambda(s) - level, then a plain
   Newton polish at exactly that level. Appends it to the equilibria. Uses lo, hi, uc, base. */
static void find_level(ancf_path *ps, ancf_path_result *res, const double *up, double lp, const double *uq,
                       double lq, double level)
{
    if (res->n_equilibria >= ANCF_PATH_MAX_EQUILIBRIA) return;
    const int n = ps->n;
    set_chord(ps, up, lp, uq, lq);
    copy(ps->lo, up, n);
    copy(ps->hi, uq, n);
    seg_end lo = {ps->lo, lp, 0.0, lp - level}, hi = {ps->hi, lq, 1.0, lq - level};
    const seg_end *best = fabs(lo.f) <= fabs(hi.f) ? &lo : &hi;
    copy(ps->uc, best->u, n);
    double lam = best->lam, lam_try;
    int side_prev = 0;
    const double ltol = 1e-12 * fmax(fabs(level), ps->lscale);
    for (int it = 0; it < 40 && fabs(lam - level) > ltol; it++) {
        const double s = next_trial(&lo, &hi);
        int its;
        const ancf_status st = segment_point(ps, up, lp, s, &lo, &hi, &lam_try, &its);
        res->refine_iterations += its;
        if (st != ANCF_OK) break;
        lam = lam_try;
        copy(ps->uc, ps->un, n);
        seg_end *e = (lam - level) * lo.f > 0 ? &lo : &hi;
        const int side = e == &lo ? -1 : 1;
        copy(e->u, ps->uc, n);
        e->lam = lam;
        e->s = s;
        e->f = lam - level;
        if (side == side_prev) {
            seg_end *o = e == &lo ? &hi : &lo;
            o->f *= 0.5;
        }
        side_prev = side;
    }
    /* polish at exactly the level: plain Newton from the point found */
    copy(ps->base, ps->uc, n);
    memset(ps->du, 0, (size_t)n * sizeof *ps->du);
    double dlam = level - lam;
    const constraint c = {MODE_LOAD, ps->base, lam, 0.0, 0.0, NULL};
    int its, neg = -1;
    ancf_status st = correct(ps, &c, &dlam, ps->uc, &its);
    res->refine_iterations += its;
    if (st != ANCF_OK) {
        ancf_log(PATH_LOG, "path: equilibrium at load factor %.9g not polished (%s)", level, ancf_status_str(st));
        return;
    }
    const double rn = ps->last_rn;
    if (analyse(ps, ps->dur, &neg) != ANCF_OK) neg = -1;
    ancf_path_equilibrium *eq = &ps->equilibria[res->n_equilibria++];
    fill_point(ps, ps->uc, level, &eq->control, eq->disp, &eq->lambda);
    eq->after_point = res->n_points - 2;
    eq->negative = neg;
    eq->residual = rn;
}

/* Looks for the requested load levels on the segment P -> Q (endpoint Q included). */
static void levels_on_segment(ancf_path *ps, ancf_path_result *res, const double *up, double lp, const double *uq,
                              double lq)
{
    for (int j = 0; j < ps->opt.n_levels; j++) {
        const double L = ps->opt.levels[j];
        if ((lp < L && lq >= L) || (lp > L && lq <= L)) find_level(ps, res, up, lp, uq, lq, L);
    }
}

/* ---- public ------------------------------------------------------------------------------ */

static ancf_status invalid(char *err, size_t errlen, const char *msg)
{
    if (err && errlen) snprintf(err, errlen, "%s", msg);
    return ANCF_ERR_INVALID;
}

ancf_status ancf_path_init(ancf_path *ps, ancf_newton *nw, const ancf_path_options *o, char *err, size_t errlen)
{
    memset(ps, 0, sizeof *ps);
    const ancf_model *m = nw->model;
    const int n = m->neq;
    if (n < 1) return invalid(err, errlen, "supports: every coordinate is fixed: there is no path to follow");
    if (o->max_steps < 1 || o->max_iterations < 1 || o->target_iterations < 1 || !(o->tolerance > 0) ||
        !(o->tolerance < 1) || !(o->max_step_ratio >= 1) || !(o->min_step_ratio > 0 && o->min_step_ratio <= 1) ||
        o->n_levels < 0 || o->n_levels > ANCF_PATH_MAX_LEVELS || !isfinite(o->step) ||
        !(o->max_load_factor >= 0) || !(o->max_displacement >= 0) || o->component < 0 || o->component > 1)
        return invalid(err, errlen, "study: invalid path-following options");
    ps->nw = nw;
    ps->opt = *o;
    ps->n = n;
    ps->ws = ancf_calloc((size_t)n * N_WORK, sizeof *ps->ws);
    ps->cap_points = o->max_steps + 2;
    ps->points = ancf_calloc((size_t)ps->cap_points, sizeof *ps->points);
    if (!ps->ws || !ps->points) {
        ancf_path_free(ps);
        return ANCF_ERR_NOMEM;
    }
    double **v[N_WORK] = {&ps->wu, &ps->gx, &ps->gy, &ps->ua, &ps->tA, &ps->tB, &ps->du, &ps->dur, &ps->dup,
                          &ps->p, &ps->tmp, &ps->lo, &ps->hi, &ps->uc, &ps->un, &ps->base, &ps->xe, &ps->dir};
    for (int k = 0; k < N_WORK; k++) *v[k] = ps->ws + (size_t)k * n;
    for (int i = 0; i < n; i++) ps->wu[i] = 1.0 / (nw->scale[i] * nw->scale[i]);
    const int kx = ancf_path_control_vector(m, &o->control, 0, ps->gx);
    const int ky = ancf_path_control_vector(m, &o->control, 1, ps->gy);
    if (kx == 0 || ky == 0) {
        ancf_path_free(ps);
        return invalid(err, errlen, "study.control.at: the point is not on the beam");
    }
    if (o->method == ANCF_PATH_DISPLACEMENT && (o->component == 0 ? kx : ky) < 0) {
        ancf_path_free(ps);
        return invalid(err, errlen,
                       o->component == 0
                           ? "study.control: the x displacement of the control point is fixed by a support: "
                             "displacement control has nothing to control"
                           : "study.control: the y displacement of the control point is fixed by a support: "
                             "displacement control has nothing to control");
    }
    /* the load pattern lambda scales, at the reference configuration */
    ancf_model_expand(m, ps->tmp, nw->q); /* tmp is zero: q = q0 */
    ancf_system_load(m, &nw->sys, nw->q, ps->p);
    if (!(dot(ps->p, ps->p, n) > 0)) {
        ancf_path_free(ps);
        return invalid(err, errlen,
                       "loads: the path study scales the loads by a load factor, but no load acts on a free "
                       "coordinate");
    }
    ps->have_inertia = 1;
    return ANCF_OK;
}

void ancf_path_free(ancf_path *ps)
{
    ancf_free(ps->ws);
    ancf_free(ps->points);
    memset(ps, 0, sizeof *ps);
}

ancf_status ancf_path_run(ancf_path *ps, double *u, ancf_path_result *res)
{
    const ancf_path_options *o = &ps->opt;
    ancf_newton *nw = ps->nw;
    const int n = ps->n;
    const double t_start = ancf_now();
    const ancf_newton_stats s0 = nw->stats;
    double t_refine = 0.0;
    memset(res, 0, sizeof *res);
    res->points = ps->points;
    res->critical = ps->critical;
    res->equilibria = ps->equilibria;
    res->stop_reason = "max_steps";
    ps->have_inertia = 1;
    const int disp = o->method == ANCF_PATH_DISPLACEMENT;
    const double *g = o->component == 0 ? ps->gx : ps->gy;

    /* Start: equilibrium at lambda = 0 (the reference is one), its inertia and tangent. */
    double lam_a = 0.0, dlam = 0.0;
    int its = 0, neg_a = -1, neg_b = -1;
    ps->lscale = 1.0;
    ps->w = 0.0;
    copy(ps->base, u, n);
    memset(ps->du, 0, (size_t)n * sizeof *ps->du);
    const constraint c0 = {MODE_LOAD, ps->base, 0.0, 0.0, 0.0, NULL};
    ancf_status st = correct(ps, &c0, &dlam, u, &its);
    if (st == ANCF_OK) st = analyse(ps, ps->tA, &neg_a);
    if (st != ANCF_OK) {
        copy(u, ps->base, n);
        res->status = st;
        res->stop_reason = "start";
        goto done;
    }
    res->inertia = neg_a >= 0;
    /* Direction metric: the load weight w makes the load and displacement parts of the first
       tangent equal (Crisfield's psi = 1 in the scaled unknowns). */
    const double tt0 = dot_m(ps, ps->tA, ps->tA);
    ps->w = tt0;
    res->weight = tt0;
    const double wc = (!disp && o->constraint == ANCF_PATH_SPHERICAL) ? ps->w : 0.0;
    const double lam_ref = o->max_load_factor > 0 ? o->max_load_factor : 1.0;
    double step, sigma = 1.0;
    if (disp) {
        const double gt = dot(g, ps->tA, n);
        step = o->step != 0 ? o->step : 0.1 * lam_ref * gt;
        if (o->step == 0 && o->max_displacement > 0) step = copysign(o->max_displacement / 20.0, gt);
        ps->lscale = fabs(gt) > 0 ? fabs(step / gt) : 1.0;
        sigma = step * gt >= 0 ? 1.0 : -1.0;
    } else {
        const double dl0 = o->step != 0 ? o->step : 0.1 * lam_ref;
        sigma = dl0 < 0 ? -1.0 : 1.0;
        step = fabs(dl0) * sqrt(tt0 + wc);
        ps->lscale = fabs(dl0);
    }
    if (!(fabs(step) > 0) || !isfinite(step)) {
        res->status = ANCF_ERR_INVALID;
        res->stop_reason = "start";
        goto done;
    }
    const double step_first = fabs(step);
    copy(ps->ua, u, n);
    record(ps, res, u, 0.0, neg_a, its, 0.0);

    while (res->steps < o->max_steps) {
        /* predictor along the oriented tangent */
        if (disp) {
            const double gt = dot(g, ps->tA, n);
            if (!(fabs(gt) > 0)) {
                st = ANCF_ERR_SINGULAR;
                res->stop_reason = "the controlled displacement has a turning point (use arc length)";
                break;
            }
            dlam = step / gt;
        } else {
            dlam = sigma * step / sqrt(dot_m(ps, ps->tA, ps->tA) + wc);
        }
        int landing = 0;
        if (o->max_load_factor > 0 && lam_a < o->max_load_factor && lam_a + dlam >= o->max_load_factor) {
            dlam = o->max_load_factor - lam_a;
            landing = 1;
        }
        for (int i = 0; i < n; i++) ps->du[i] = dlam * ps->tA[i];
        constraint c = {landing ? MODE_LOAD : disp ? MODE_DISP : MODE_ARC, ps->ua, lam_a, step, wc, g};
        st = correct(ps, &c, &dlam, u, &its);
        if (st == ANCF_OK) st = analyse(ps, ps->tB, &neg_b);
        if (st != ANCF_OK) {
            copy(u, ps->ua, n);
            res->rejected_steps++;
            if (st == ANCF_ERR_NOMEM || st == ANCF_ERR_INVALID) break;
            ancf_log(PATH_LOG, "path: step %d from load factor %.9g failed (%s); cutting the step",
                     res->steps + 1, lam_a, ancf_status_str(st));
            /* on the singular point itself: step off it by a different length */
            step *= st == ANCF_ERR_SINGULAR ? 0.7 : 0.5;
            if (fabs(step) < o->min_step_ratio * step_first) {
                st = ANCF_ERR_STEP_TOO_SMALL;
                break;
            }
            st = ANCF_OK;
            continue;
        }
        const double lam_b = lam_a + dlam;
        res->steps++;
        /* Orientation at B: the tangent (t_B, 1) taken with the sign that makes it point along
           the secant A -> B just travelled (du, dlam), in the direction metric. If that test
           is indifferent (tangent normal to the secant), the inertia decides: an odd change
           of the number of negative pivots means det K changed sign, so dlambda/ds did. */
        const double sec = dot_m(ps, ps->tB, ps->du) + ps->w * dlam;
        const double nrm = sqrt(dot_m(ps, ps->tB, ps->tB) + ps->w) * sqrt(dot_m(ps, ps->du, ps->du) + ps->w * dlam * dlam);
        double sigma_b = sigma;
        if (fabs(sec) > 1e-6 * nrm) sigma_b = sec > 0 ? 1.0 : -1.0;
        else if (neg_a >= 0 && neg_b >= 0 && (neg_b - neg_a) % 2 != 0) sigma_b = -sigma;
        record(ps, res, u, lam_b, neg_b, its, step);

        /* critical point between A and B, then requested load levels on [A, C] and [C, B] */
        const double t0 = ancf_now();
        int have_c = 0;
        double lam_c = 0.0;
        if (o->detect && neg_a >= 0 && neg_b >= 0 && neg_a != neg_b && res->n_critical < ANCF_PATH_MAX_CRITICAL) {
            /* a limit point turns the load back (the orientation flips); a bifurcation does not */
            const ancf_critical_kind kind = sigma_b != sigma ? ANCF_CRITICAL_LIMIT : ANCF_CRITICAL_BIFURCATION;
            refine_critical(ps, res, ps->ua, lam_a, neg_a, u, lam_b, neg_b, kind, &lam_c);
            ancf_critical_point *cp = &ps->critical[res->n_critical - 1];
            fill_point(ps, ps->uc, lam_c, &cp->control, cp->disp, &cp->lambda);
            have_c = 1;
        }
        if (o->n_levels > 0) {
            if (have_c) {
                /* the searches overwrite uc: keep C in xe (the eigenvector is done with) */
                copy(ps->xe, ps->uc, n);
                levels_on_segment(ps, res, ps->ua, lam_a, ps->xe, lam_c);
                levels_on_segment(ps, res, ps->xe, lam_c, u, lam_b);
            } else {
                levels_on_segment(ps, res, ps->ua, lam_a, u, lam_b);
            }
        }
        t_refine += ancf_now() - t0;

        if (landing) {
            res->stop_reason = "max_load_factor";
            break;
        }
        if (o->stop_after_critical > 0 && res->n_critical >= o->stop_after_critical) {
            res->stop_reason = "stop_after_critical";
            break;
        }
        if (o->max_displacement > 0 && fabs(ps->points[res->n_points - 1].control) >= o->max_displacement) {
            res->stop_reason = "max_displacement";
            break;
        }
        /* adaptive step: Crisfield's sqrt(target / iterations), within [0.5, 2] per step */
        double f = sqrt((double)o->target_iterations / (its > 0 ? its : 1));
        f = fmin(2.0, fmax(0.5, f));
        step *= f;
        if (fabs(step) > o->max_step_ratio * step_first) step = copysign(o->max_step_ratio * step_first, step);
        copy(ps->ua, u, n);
        lam_a = lam_b;
        double *t = ps->tA;
        ps->tA = ps->tB;
        ps->tB = t;
        neg_a = neg_b;
        sigma = sigma_b;
    }
    if (st != ANCF_OK && res->stop_reason && strcmp(res->stop_reason, "max_steps") == 0)
        res->stop_reason = ancf_status_str(st);
    res->status = st;
done:
    res->iterations = nw->stats.iterations - s0.iterations;
    res->factorizations = nw->stats.factorizations - s0.factorizations;
    res->time_assembly = nw->stats.time_assembly - s0.time_assembly;
    res->time_factor = nw->stats.time_factor - s0.time_factor;
    res->time_solve = nw->stats.time_solve - s0.time_solve;
    res->time_refine = t_refine;
    res->time_s = ancf_now() - t_start;
    return res->status;
}
