/* Extensible elastica cantilever: backward shooting + Newton + load continuation, Gauss-Legendre in long double. */
#include "reference/elastica.h"

#include <float.h>
#include <math.h>

/*
 * Governing equations (derivation)
 * --------------------------------
 * Let n(x), m(x) be the force and the moment (about e3) that the part (x, L] of the beam exerts
 * on the part [0, x] through the section x. Equilibrium of the piece [x, L], loaded only by the
 * dead tip force F, gives
 *     n(x) = F,                m(x) = ((r(L) - r(x)) x F).e3,                          (a)
 * and differentiating m:  m' = -(r' x F).e3.                                            (b)
 * Kinematics without shear: r' = (1 + eps) t, t = (cos theta, sin theta). Constitutive laws of the
 * proposed formulation (Eqs. 54-55): N = EA eps with N = n . t = F . t, and M = EI K with the
 * material curvature K = (r' x r'').e3 / |r'|^2 = theta' (Eq. 36). Inserting into (b):
 *     EI theta'' = -(1 + eps) (t x F).e3 = -(1 + eps) (Fy cos theta - Fx sin theta),    (c)
 *     eps = (Fx cos theta + Fy sin theta) / EA,                                          (d)
 *     r' = (1 + eps) (cos theta, sin theta),                                             (e)
 * with theta(0) = 0 (clamp), theta'(L) = 0 (no moment at the free end), r(0) = 0.
 * Check against the paper: for the downward load F = (0, -F0) and its clockwise angle
 * theta_p = -theta, (c) becomes EI theta_p'' = -(1 + eps) F0 cos theta_p, which is Eq. (67) with
 * the paper's lambda = eps; (d) becomes eps = F0 sin theta_p / EA, Eq. (68). The root moment
 * from (a) is M(0) = x_L Fy = -F0 x_L, i.e. the paper's M0 = F0 l_f (Eq. 70) with l_f = x_L =
 * int_0^L (1 + eps) cos theta dx, the x-component of the integral of (e) (Eq. 69 as printed has an
 * extra "+ 1" in the integrand, which would make l_f > L: a misprint), and theta_p'(0) = M0 / EI
 * (Eq. 71).
 *
 * Angle relative to the force. Write f = F L^2 / EI = a (cos beta, sin beta) (a = |f|, beta =
 * atan2(Fy, Fx); for an exactly axial force beta = 0 and a = fx may be negative) and
 * psi = theta - beta. Then (t x f).e3 = -a sin psi and f . t = a cos psi, and with xi = x / L,
 * phi = d psi / d xi = L theta', X = r_x / L, Y = r_y / L, alpha = EI / (EA L^2):
 *     psi_xi = phi,
 *     phi_xi = g(psi) = lambda a sin psi,        lambda = 1 + eps = 1 + alpha a cos psi,
 *     X_xi = lambda cos theta,  Y_xi = lambda sin theta,
 *     cos theta = cos beta cos psi - sin beta sin psi,  sin theta = sin beta cos psi + cos beta sin psi.
 * This is a pendulum equation with a saddle at psi = 0 (tip aligned with a pulling force) and a
 * centre at psi = +-pi.
 *
 * Why shoot backward from the free end. Near the saddle, perturbations grow like
 * exp(+-omega xi), omega ~ sqrt(a). Shooting forward from the clamp on theta'(0) amplifies the
 * rounding errors by ~exp(omega) over the aligned part of the beam: in long double it loses the
 * last digits near a = 100 and, tried for a = 200 (vertical load), converges to a wrong shape
 * (u_y off by 60 %) without noticing. Integrating from the tip backward, the solution
 * itself grows at the same rate as the perturbations, so relative accuracy is kept, provided psi
 * (not theta) is the state: psi(L) may be 1e-40 and must keep its relative digits. So the
 * shooting parameter is the tip angle psi_L = psi(1) with phi(1) = 0 (free end), the residual is
 * R = theta(0) = psi(0) + beta, and psi_L is parametrised logarithmically,
 *     psi_L = sigma exp(u),  d psi_L / d u = psi_L,  sigma = -sign(beta),  u <= ln(pi),
 * because on the path from the unloaded state (psi_L = -beta) psi_L keeps its sign and stays in
 * (-pi, pi) (psi_L = 0 or +-pi with phi(1) = 0 are the straight equilibria, reached only for an
 * axial force), and near the saddle psi(0) depends on ln|psi_L| almost linearly, so Newton in u
 * is well conditioned for any load. The variational (sensitivity) equations for
 * psi_s = d psi / d psi_L, phi_s = d phi / d psi_L are
 *     psi_s' = phi_s,  phi_s' = g'(psi) psi_s,  g'(psi) = lambda a cos psi - alpha a^2 sin^2 psi,
 * with psi_s(1) = 1, phi_s(1) = 0; Newton: u <- u - R / (psi_s(0) psi_L).
 *
 * Stability and branch. Eliminating eps (convex in eps), the equilibria are the stationary points
 * of the reduced energy int EI theta'^2 / 2 - F . t - (F . t)^2 / (2 EA) dx, whose second
 * variation has the Jacobi equation eta'' = g'(psi) eta, the variational equation above. With the
 * natural condition at the free end, an equilibrium is stable iff the Jacobi solution psi_s
 * (psi_s(1) = 1, phi_s(1) = 0) has no zero on [0, 1] (no conjugate point). The path from the
 * unloaded state is the stable one, so a continuation step that lands on an equilibrium with
 * psi_s <= 0 at a grid node (or rotates the tip by more than max_rotation_step) has jumped to
 * another branch and is retried with half the load increment.
 * Positions are integrated backward as r(x) - r(L); r(L) follows from r(0) = 0.
 *
 * Integrator: s-stage Gauss-Legendre collocation (order 2s = 10; symmetric, so a negative step
 * h = -1/N integrates backward), exploiting the second-order structure: the stage angles solve
 *     Psi_i = psi0 + c_i h phi0 + h^2 sum_k (A^2)_ik g(Psi_k)
 * by fixed-point iteration (contraction factor ~ h^2 |A^2| max|g'| <= ~0.005 with the automatic
 * step count h omega <= 0.1), and
 *     psi1 = psi0 + h phi0 + h^2 sum_k (b A)_k g(Psi_k),  phi1 = phi0 + h sum_k b_k g(Psi_k),
 *     X1 = X0 + h sum_k b_k lambda_k cos theta_k  (Y likewise).
 * The sensitivity stages satisfy the linear system obtained by differentiating the stage
 * equations, solved directly, so the Newton derivative is the exact derivative of the discrete
 * shooting map. All arithmetic is long double.
 */

enum { GL_S = 5 };

typedef struct {
    long double c[GL_S], b[GL_S];
    long double a2[GL_S][GL_S]; /* A^2 */
    long double ba[GL_S];       /* b^T A */
} gl_tableau;

/* Load in the force-aligned frame at load fraction mu. */
typedef struct {
    long double a;      /* mu |F| L^2 / EI (signed mu Fx L^2 / EI for an axial force) */
    long double alpha;  /* EI / (EA L^2); 0 for EA = INFINITY */
    long double cb, sb; /* cos beta, sin beta */
    long double beta;   /* direction of F, in (-pi, pi); 0 for an axial force */
    int straight;       /* Fy == 0: the straight configuration solves the problem exactly */
} el_load;

typedef struct {
    long double ps, ph, X, Y; /* psi = theta - beta, L theta', (r - r(L)) / L */
    long double pss, phs;     /* sensitivities with respect to psi_L */
} el_state;

/* Legendre polynomial P_n(x) and its derivative, by the three-term recurrence. */
static void legendre(int n, long double x, long double *p, long double *dp)
{
    long double p0 = 1.0L, p1 = x;
    for (int k = 2; k <= n; ++k) {
        long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    *p = p1;
    *dp = n * (x * p1 - p0) / (x * x - 1.0L);
}

/* Gauss-Legendre collocation tableau on [0, 1]: nodes by Newton on P_s, weights from P_s',
   A_ij = int_0^{c_i} l_j by the (exact) Gauss rule itself. Deterministic and cheap. */
static void gl_init(gl_tableau *t)
{
    const long double pi = 3.141592653589793238462643383279502884L;
    long double a[GL_S][GL_S];
    for (int i = 0; i < GL_S; ++i) {
        long double x = cosl(pi * (i + 0.75L) / (GL_S + 0.5L)), p, dp;
        for (int it = 0; it < 100; ++it) {
            legendre(GL_S, x, &p, &dp);
            long double dx = p / dp;
            x -= dx;
            if (fabsl(dx) <= 4 * LDBL_EPSILON) break;
        }
        legendre(GL_S, x, &p, &dp);
        t->c[i] = 0.5L * (1.0L - x); /* ascending since x descends */
        t->b[i] = 1.0L / ((1.0L - x * x) * dp * dp);
    }
    for (int i = 0; i < GL_S; ++i) {
        for (int j = 0; j < GL_S; ++j) {
            long double sum = 0.0L;
            for (int k = 0; k < GL_S; ++k) {
                long double tau = t->c[i] * t->c[k], l = 1.0L;
                for (int m = 0; m < GL_S; ++m)
                    if (m != j) l *= (tau - t->c[m]) / (t->c[j] - t->c[m]);
                sum += t->b[k] * l;
            }
            a[i][j] = t->c[i] * sum;
        }
    }
    for (int i = 0; i < GL_S; ++i) {
        for (int j = 0; j < GL_S; ++j) {
            long double s = 0.0L;
            for (int k = 0; k < GL_S; ++k) s += a[i][k] * a[k][j];
            t->a2[i][j] = s;
        }
    }
    for (int j = 0; j < GL_S; ++j) {
        long double s = 0.0L;
        for (int i = 0; i < GL_S; ++i) s += t->b[i] * a[i][j];
        t->ba[j] = s;
    }
}

/* Right-hand side at psi: g, g' (may be NULL), and lambda cos theta, lambda sin theta. */
static void rhs(const el_load *p, long double ps, long double *g, long double *gp,
                long double *lc, long double *ls)
{
    long double c = cosl(ps), s = sinl(ps);
    long double lam = 1.0L + p->alpha * p->a * c;
    *g = lam * p->a * s;
    if (gp) *gp = lam * p->a * c - p->alpha * p->a * p->a * s * s;
    if (lc) *lc = lam * (p->cb * c - p->sb * s);
    if (ls) *ls = lam * (p->sb * c + p->cb * s);
}

/* Solves the 5x5 system m z = r in place (partial pivoting); returns 0, or -1 if singular. */
static int solve5(long double m[GL_S][GL_S], long double r[GL_S])
{
    for (int k = 0; k < GL_S; ++k) {
        int piv = k;
        for (int i = k + 1; i < GL_S; ++i)
            if (fabsl(m[i][k]) > fabsl(m[piv][k])) piv = i;
        if (m[piv][k] == 0.0L) return -1;
        if (piv != k) {
            for (int j = 0; j < GL_S; ++j) {
                long double tmp = m[k][j];
                m[k][j] = m[piv][j];
                m[piv][j] = tmp;
            }
            long double tmp = r[k];
            r[k] = r[piv];
            r[piv] = tmp;
        }
        for (int i = k + 1; i < GL_S; ++i) {
            long double f = m[i][k] / m[k][k];
            for (int j = k; j < GL_S; ++j) m[i][j] -= f * m[k][j];
            r[i] -= f * r[k];
        }
    }
    for (int k = GL_S - 1; k >= 0; --k) {
        long double s = r[k];
        for (int j = k + 1; j < GL_S; ++j) s -= m[k][j] * r[j];
        r[k] = s / m[k][k];
    }
    return 0;
}

/* One Gauss-Legendre step of length h (negative: backward) from *y, in place; sensitivities only
   if with_sens. Returns 0, or -1 if the stage iteration did not converge (step too large). */
static int gl_step(const gl_tableau *t, const el_load *p, long double h, el_state *y, int with_sens)
{
    long double ps[GL_S], g[GL_S], gp[GL_S], lc[GL_S], ls[GL_S];
    long double g0;
    if (h == 0.0L) return 0;
    rhs(p, y->ps, &g0, NULL, NULL, NULL);
    for (int i = 0; i < GL_S; ++i)
        ps[i] = y->ps + h * t->c[i] * y->ph + 0.5L * h * h * t->c[i] * t->c[i] * g0;
    /* Stage convergence to rounding level, relative to the size of psi and its increment
       (psi may be tiny near the saddle and must keep its relative digits there). */
    const long double tol =
        16 * LDBL_EPSILON * (fabsl(y->ps) + fabsl(h * y->ph) + h * h * fabsl(g0)) + LDBL_MIN;
    int converged = 0;
    for (int it = 0; it < 60 && !converged; ++it) {
        for (int k = 0; k < GL_S; ++k) rhs(p, ps[k], &g[k], NULL, NULL, NULL);
        long double dmax = 0.0L;
        for (int i = 0; i < GL_S; ++i) {
            long double s = 0.0L;
            for (int k = 0; k < GL_S; ++k) s += t->a2[i][k] * g[k];
            long double np = y->ps + h * t->c[i] * y->ph + h * h * s;
            long double d = fabsl(np - ps[i]);
            if (!(d <= dmax)) dmax = d; /* also catches NaN */
            ps[i] = np;
        }
        converged = dmax <= tol;
    }
    if (!converged) return -1;
    for (int k = 0; k < GL_S; ++k) rhs(p, ps[k], &g[k], &gp[k], &lc[k], &ls[k]);

    long double sbg = 0.0L, sbag = 0.0L, sx = 0.0L, sy = 0.0L;
    for (int k = 0; k < GL_S; ++k) {
        sbg += t->b[k] * g[k];
        sbag += t->ba[k] * g[k];
        sx += t->b[k] * lc[k];
        sy += t->b[k] * ls[k];
    }
    if (with_sens) {
        /* (I - h^2 A^2 diag(g')) Psi_s = psi_s0 + c h phi_s0 */
        long double m[GL_S][GL_S], q[GL_S];
        for (int i = 0; i < GL_S; ++i) {
            for (int k = 0; k < GL_S; ++k) m[i][k] = (i == k) - h * h * t->a2[i][k] * gp[k];
            q[i] = y->pss + h * t->c[i] * y->phs;
        }
        if (solve5(m, q) != 0) return -1;
        long double sb = 0.0L, sba = 0.0L;
        for (int k = 0; k < GL_S; ++k) {
            sb += t->b[k] * gp[k] * q[k];
            sba += t->ba[k] * gp[k] * q[k];
        }
        y->pss = y->pss + h * y->phs + h * h * sba;
        y->phs = y->phs + h * sb;
    }
    y->ps = y->ps + h * y->ph + h * h * sbag;
    y->ph = y->ph + h * sbg;
    y->X += h * sx;
    y->Y += h * sy;
    return 0;
}

/* State at the free end for the tip angle psi_L (relative to the force). */
static el_state tip_state(long double psi_tip)
{
    el_state y = {psi_tip, 0.0L, 0.0L, 0.0L, 1.0L, 0.0L};
    return y;
}

/* Integrates from the tip (xi = 1) back to the clamp with n steps; returns 0, or -1 on a stage
   failure or a non-finite result. With sensitivities, *stable tells whether psi_s > 0 at every
   grid node: the Jacobi (conjugate point) test of the equilibrium, see the derivation. */
static int shoot(const gl_tableau *t, const el_load *p, int n, long double psi_tip, int with_sens,
                 el_state *root, int *stable)
{
    el_state y = tip_state(psi_tip);
    const long double h = -1.0L / n;
    int positive = 1;
    for (int k = 0; k < n; ++k) {
        if (gl_step(t, p, h, &y, with_sens) != 0) return -1;
        positive &= y.pss > 0.0L;
    }
    if (stable) *stable = positive;
    if (!isfinite(y.ps) || !isfinite(y.ph) || !isfinite(y.X) || !isfinite(y.Y) ||
        (with_sens && !isfinite(y.pss)))
        return -1;
    *root = y;
    return 0;
}

/* Closed-form state of the straight configuration (axial force) at xi. */
static el_state straight_state(const el_load *p, long double xi)
{
    el_state y = tip_state(0.0L);
    y.X = -(1.0L + p->alpha * p->a) * (1.0L - xi);
    return y;
}

static el_load make_load(const ancf_elastica_problem *pr, long double mu)
{
    const long double L = pr->length, EI = pr->EI;
    const long double Fx = pr->force[0], Fy = pr->force[1];
    el_load p;
    p.alpha = isinf(pr->EA) ? 0.0L : EI / ((long double)pr->EA * L * L);
    p.straight = Fy == 0.0L;
    if (p.straight) {
        p.a = mu * Fx * L * L / EI;
        p.cb = 1.0L;
        p.sb = 0.0L;
        p.beta = 0.0L;
    } else {
        long double F = hypotl(Fx, Fy);
        p.a = mu * F * L * L / EI;
        p.cb = Fx / F;
        p.sb = Fy / F;
        p.beta = atan2l(Fy, Fx);
    }
    return p;
}

static const long double EL_PI = 3.141592653589793238462643383279502884L;

/* psi_L from the Newton variable u (sigma = -sign(beta)); d psi_L / d u = psi_L. */
static long double psi_of_u(const el_load *p, long double u)
{
    return (p->beta > 0.0L ? -1.0L : 1.0L) * expl(u);
}

/* Fields at reference coordinate x from the state (shared by solve and sample). tip = r(L)/L. */
static void fill_point(const ancf_elastica_problem *pr, const el_load *p, const long double tip[2],
                       double x, const el_state *y, ancf_elastica_point *o)
{
    const long double L = pr->length, EI = pr->EI;
    long double c = cosl(y->ps), s = sinl(y->ps);
    long double ct = p->cb * c - p->sb * s, st = p->sb * c + p->cb * s; /* t = (cos, sin theta) */
    long double fscale = EI / (L * L);                                   /* f -> F */
    long double Fx = p->a * p->cb * fscale, Fy = p->a * p->sb * fscale;
    long double px = L * (tip[0] + y->X), py = L * (tip[1] + y->Y);
    long double N = Fx * ct + Fy * st;
    long double K = y->ph / L;
    o->x = x;
    o->position[0] = (double)px;
    o->position[1] = (double)py;
    o->displacement[0] = (double)(px - x);
    o->displacement[1] = (double)py;
    o->theta = p->straight ? 0.0 : (double)(y->ps + p->beta);
    o->N = (double)N;
    o->Q = (double)(Fy * ct - Fx * st);
    o->K = (double)K;
    o->M = (double)(EI * K);
    o->eps = isinf(pr->EA) ? 0.0 : (double)(N / pr->EA);
}

ancf_elastica_options ancf_elastica_default_options(void)
{
    ancf_elastica_options o;
    o.steps = 0;
    o.max_iterations = 30;
    o.max_load_steps = 2000;
    o.initial_load_step = 0.0;
    o.max_rotation_step = 0.5;
    return o;
}

ancf_elastica_problem ancf_elastica_rect_problem(double length, double E, double width,
                                                 double height, double fx, double fy)
{
    ancf_elastica_problem p;
    p.length = length;
    p.EA = E * width * height;
    p.EI = E * width * height * height * height / 12.0;
    p.force[0] = fx;
    p.force[1] = fy;
    return p;
}

static int problem_valid(const ancf_elastica_problem *p)
{
    if (!(isfinite(p->length) && p->length > 0.0)) return 0;
    if (!(isfinite(p->EI) && p->EI > 0.0)) return 0;
    if (!(p->EA > 0.0)) return 0; /* rejects NaN; +INFINITY allowed */
    if (!isfinite(p->force[0]) || !isfinite(p->force[1])) return 0;
    if (!(hypot(p->force[0], p->force[1]) < p->EA)) return 0;
    return 1;
}

/* Automatic step count: h omega <= 0.1 with omega^2 >= max |g'| (see the derivation), >= 64. */
static int auto_steps(const el_load *p)
{
    long double a = fabsl(p->a);
    long double omega = sqrtl(a * (1.0L + 2.0L * p->alpha * a));
    long double n = ceill(10.0L * omega);
    if (n < 64.0L) n = 64.0L;
    if (n > ANCF_ELASTICA_MAX_STEPS) n = ANCF_ELASTICA_MAX_STEPS;
    return (int)n;
}

/* Newton on R(u) = psi(0) + beta from *u at the load *p. Returns 0 with *u, *root, *iters set
   and *stable from the final shot, or -1 (integration failure, non-finite correction, or no
   convergence within max_it corrections). */
static int newton(const gl_tableau *t, const el_load *p, int n, int max_it, long double *u,
                  el_state *root, int *iters, int *stable)
{
    /* |R| at rounding level, or (after a small unclamped correction, whose successor is then
       accurate to ~1e-24 by quadratic convergence) |R| below 1e-13 rad: rounding noise of a
       long backward integration may exceed the first bound. */
    const long double tol_r = 64 * LDBL_EPSILON * (1.0L + fabsl(p->beta));
    const long double u_max = logl(EL_PI);
    long double x = *u;
    int small_step = 0;
    for (int it = 0;; ++it) {
        el_state y;
        long double psi_tip = psi_of_u(p, x);
        if (shoot(t, p, n, psi_tip, 1, &y, stable) != 0) return -1;
        long double r = y.ps + p->beta;
        if (fabsl(r) <= tol_r || (small_step && fabsl(r) <= 1e-13L)) {
            *u = x;
            *root = y;
            *iters = it;
            return 0;
        }
        if (it >= max_it) return -1;
        long double dx = -r / (y.pss * psi_tip);
        if (!isfinite(dx)) return -1;
        int clamped = 0;
        if (fabsl(dx) > 4.0L) { /* damping: u is a logarithmic variable */
            dx = dx > 0.0L ? 4.0L : -4.0L;
            clamped = 1;
        }
        if (x + dx > u_max) { /* |psi_L| < pi on the path */
            dx = 0.5L * (u_max - x);
            clamped = 1;
        }
        x += dx;
        small_step = !clamped && fabsl(dx) <= 1e-12L * (1.0L + fabsl(x));
    }
}

ancf_status ancf_elastica_solve(const ancf_elastica_problem *problem,
                                const ancf_elastica_options *opt,
                                ancf_elastica_solution *out)
{
    if (!problem || !out) return ANCF_ERR_INVALID;
    ancf_elastica_options o = opt ? *opt : ancf_elastica_default_options();
    ancf_elastica_solution sol = {0};
    sol.problem = *problem;
    *out = sol;
    if (!problem_valid(problem)) return ANCF_ERR_INVALID;
    if (o.steps < 0 || o.steps > ANCF_ELASTICA_MAX_STEPS || o.max_iterations < 1 ||
        o.max_load_steps < 1 || !(o.initial_load_step >= 0.0 && o.initial_load_step <= 1.0) ||
        !(o.max_rotation_step > 0.0))
        return ANCF_ERR_INVALID;

    gl_tableau tab;
    gl_init(&tab);
    const el_load full = make_load(problem, 1.0L);
    const int n = o.steps ? o.steps : auto_steps(&full);
    sol.steps = n;

    ancf_status st = ANCF_OK;
    long double mu = 0.0L, psi_tip = 0.0L;
    el_state root;
    if (full.straight || full.a == 0.0L) {
        /* Axial (or no) force: theta = 0 satisfies (c) exactly and is on the path from the
           unloaded state (beyond the buckling load it is the unstable straight state); the
           closed form r = (1 + eps) x, eps = Fx / EA, needs no integration. */
        mu = 1.0L;
        root = straight_state(&full, 0.0L);
    } else {
        /* Continuation in the load fraction mu from the unloaded state psi_L = -beta. The
           predictor extrapolates u through the last three converged points quadratically in
           sqrt(mu): exact to leading order both for small loads (u linear in mu) and for large
           ones (u ~ -omega sqrt(mu) near the saddle). Steps are halved when Newton fails, the
           equilibrium found is unstable or the tip rotates by more than max_rotation_step, and
           doubled after easy steps (at most 4 Newton corrections). */
        const long double u_max = logl(EL_PI);
        const long double u0 = fminl(logl(fabsl(full.beta)), u_max);
        long double hs[3] = {0.0L, 0.0L, 0.0L}, hu[3] = {u0, u0, u0}; /* sqrt(mu), u */
        int nh = 1;
        long double u = u0, th_tip = 0.0L;
        long double dmu = o.initial_load_step > 0.0
                              ? (long double)o.initial_load_step
                              : fminl(1.0L, (long double)o.max_rotation_step / full.a);
        int attempts = 0;
        root = tip_state(-full.beta);
        while (mu < 1.0L) {
            if (attempts++ >= o.max_load_steps) {
                st = ANCF_ERR_MAX_ITER;
                break;
            }
            long double mu_try = mu + dmu;
            if (mu_try > 1.0L || 1.0L - mu_try < 1e-12L) mu_try = 1.0L;
            const long double q = sqrtl(mu_try);
            long double u_try = u;
            if (nh == 2) { /* (0, u0), (mu1, u1): linear in mu */
                u_try = hu[0] + (hu[1] - hu[0]) * (mu_try / (hs[1] * hs[1]));
            } else if (nh == 3) { /* Lagrange through the last three, in sqrt(mu) */
                u_try = 0.0L;
                for (int i = 0; i < 3; ++i) {
                    long double l = 1.0L;
                    for (int j = 0; j < 3; ++j)
                        if (j != i) l *= (q - hs[j]) / (hs[i] - hs[j]);
                    u_try += l * hu[i];
                }
            }
            u_try = fminl(u_try, u_max);
            el_load p = make_load(problem, mu_try);
            el_state y;
            int it = 0, stable = 0;
            int ok = newton(&tab, &p, n, o.max_iterations, &u_try, &y, &it, &stable) == 0;
            long double th_try = ok ? psi_of_u(&p, u_try) + p.beta : 0.0L;
            /* Reject jumps: a large tip rotation, or an unstable equilibrium (the path from the
               unloaded state is the stable one). */
            if (ok && (!stable || fabsl(th_try - th_tip) > (long double)o.max_rotation_step))
                ok = 0;
            if (!ok) {
                sol.rejected_steps++;
                dmu *= 0.5L;
                if (dmu < 1e-12L) {
                    st = ANCF_ERR_STEP_TOO_SMALL;
                    break;
                }
                continue;
            }
            sol.load_steps++;
            sol.iterations += it;
            if (nh == 3) {
                hs[0] = hs[1];
                hu[0] = hu[1];
                hs[1] = hs[2];
                hu[1] = hu[2];
                nh = 2;
            }
            hs[nh] = q;
            hu[nh] = u_try;
            nh++;
            mu = mu_try;
            u = u_try;
            th_tip = th_try;
            root = y;
            if (it <= 4) dmu *= 2.0L;
        }
        psi_tip = psi_of_u(&full, u);
        if (mu == 0.0L) {
            psi_tip = -full.beta;
            root = tip_state(psi_tip);
            root.ph = 0.0L;
            root.X = -1.0L; /* unloaded: r(L) = (L, 0) */
        }
    }

    /* Report the last converged state (the full load if st == ANCF_OK). */
    const el_load at = make_load(problem, mu);
    sol.load_fraction = mu;
    sol.psi_tip = psi_tip;
    sol.tip_ld[0] = -root.X; /* r(0) = 0 */
    sol.tip_ld[1] = -root.Y;
    el_state tip = tip_state(psi_tip);
    ancf_elastica_point pt;
    fill_point(problem, &at, sol.tip_ld, problem->length, &tip, &pt);
    sol.tip_position[0] = pt.position[0];
    sol.tip_position[1] = pt.position[1];
    sol.tip_displacement[0] = pt.displacement[0];
    sol.tip_displacement[1] = pt.displacement[1];
    sol.tip_rotation = pt.theta;
    sol.tip_normal_force = pt.N;
    sol.root_moment = (double)(problem->EI * root.ph / problem->length);
    sol.reaction_moment = -sol.root_moment;
    sol.reaction_force[0] = (double)(-mu * problem->force[0]);
    sol.reaction_force[1] = (double)(-mu * problem->force[1]);
    sol.root_rotation_error = at.straight ? 0.0 : (double)(root.ps + at.beta);
    *out = sol;
    return st;
}

/* Sampling cursor on the step grid xi_k = 1 - k h, walking from the tip toward the clamp by full
   steps only, so every sample sees exactly the grid the solve used; a sample is one partial
   step from the grid node at or above it. */
typedef struct {
    const ancf_elastica_solution *sol;
    gl_tableau tab;
    el_load load;
    long double h;
    el_state cur;
    int k;
} el_sampler;

static ancf_status sampler_init(el_sampler *sm, const ancf_elastica_solution *sol)
{
    if (!problem_valid(&sol->problem) || sol->steps < 1 || sol->steps > ANCF_ELASTICA_MAX_STEPS ||
        !(sol->load_fraction >= 0.0L && sol->load_fraction <= 1.0L) || !isfinite(sol->psi_tip) ||
        !isfinite(sol->tip_ld[0]) || !isfinite(sol->tip_ld[1]))
        return ANCF_ERR_INVALID;
    sm->sol = sol;
    gl_init(&sm->tab);
    sm->load = make_load(&sol->problem, sol->load_fraction);
    sm->h = -1.0L / sol->steps;
    sm->cur = tip_state(sol->psi_tip);
    sm->k = 0;
    return ANCF_OK;
}

static ancf_status sampler_at(el_sampler *sm, double x, ancf_elastica_point *o)
{
    const ancf_elastica_problem *pr = &sm->sol->problem;
    const int steps = sm->sol->steps;
    if (!(x >= 0.0 && x <= pr->length)) return ANCF_ERR_INVALID;
    long double xi = (long double)x / pr->length;
    long double eta = 1.0L - xi; /* distance from the tip, in [0, 1] */
    long double kf = floorl(eta * steps);
    int target = kf >= steps ? steps : (int)kf;
    if (target > 0 && (long double)target / steps > eta) target--;
    if (target < sm->k) {
        sm->cur = tip_state(sm->sol->psi_tip);
        sm->k = 0;
    }
    while (sm->k < target && !sm->load.straight) {
        if (gl_step(&sm->tab, &sm->load, sm->h, &sm->cur, 0) != 0) return ANCF_ERR_NOT_FINITE;
        sm->k++;
    }
    el_state y = sm->cur;
    long double hp = -(eta - (long double)sm->k / steps);
    if (sm->load.straight) y = straight_state(&sm->load, xi);
    else if (hp < 0.0L && gl_step(&sm->tab, &sm->load, hp, &y, 0) != 0) return ANCF_ERR_NOT_FINITE;
    fill_point(pr, &sm->load, sm->sol->tip_ld, x, &y, o);
    return ANCF_OK;
}

ancf_status ancf_elastica_sample(const ancf_elastica_solution *sol, const double *x, size_t n,
                                 ancf_elastica_point *out)
{
    if (n == 0) return ANCF_OK;
    if (!sol || !x || !out) return ANCF_ERR_INVALID;
    el_sampler sm;
    ancf_status st = sampler_init(&sm, sol);
    /* The cursor walks from the tip, so an ascending request is served in reverse. */
    int ascending = 1;
    for (size_t i = 1; i < n && ascending; ++i) ascending = x[i] >= x[i - 1];
    for (size_t j = 0; j < n && st == ANCF_OK; ++j) {
        size_t i = ascending ? n - 1 - j : j;
        st = sampler_at(&sm, x[i], &out[i]);
    }
    return st;
}

ancf_status ancf_elastica_sample_uniform(const ancf_elastica_solution *sol, size_t n,
                                         ancf_elastica_point *out)
{
    if (n == 0) return ANCF_OK;
    if (!sol || !out) return ANCF_ERR_INVALID;
    el_sampler sm;
    ancf_status st = sampler_init(&sm, sol);
    const double L = sol->problem.length;
    for (size_t j = 0; j < n && st == ANCF_OK; ++j) {
        size_t i = n - 1 - j;
        double x = (n == 1 || i + 1 == n) ? L : (double)i * L / (double)(n - 1);
        st = sampler_at(&sm, x, &out[i]);
    }
    return st;
}
