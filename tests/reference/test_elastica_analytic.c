/* Verify: extensible elastica solver against closed-form solutions, equilibrium and convergence checks. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/timer.h"
#include "reference/elastica.h"
#include "test_macros.h"

#define NPTS 201

static const long double PI_L = 3.141592653589793238462643383279502884L;

/* ---- Carlson symmetric elliptic integrals (duplication algorithm), long double ------------- */
/* Truncation after the duplication loop is O(r^6) with r the relative spread of the arguments;
   stopping at r < 1e-5 leaves ~1e-30, far below long double rounding. */

/* R_F(x, y, z) for x, y, z >= 0, at most one zero. */
static long double carlson_rf(long double x, long double y, long double z)
{
    for (int it = 0; it < 200; ++it) {
        long double mu = (x + y + z) / 3.0L;
        long double dx = (mu - x) / mu, dy = (mu - y) / mu, dz = (mu - z) / mu;
        long double r = fmaxl(fabsl(dx), fmaxl(fabsl(dy), fabsl(dz)));
        if (r < 1e-5L) {
            long double e2 = dx * dy - dz * dz, e3 = dx * dy * dz;
            return (1.0L + (e2 / 24.0L - 0.1L - 3.0L * e3 / 44.0L) * e2 + e3 / 14.0L) / sqrtl(mu);
        }
        long double sx = sqrtl(x), sy = sqrtl(y), sz = sqrtl(z);
        long double lam = sx * (sy + sz) + sy * sz;
        x = 0.25L * (x + lam);
        y = 0.25L * (y + lam);
        z = 0.25L * (z + lam);
    }
    return NAN;
}

/* R_D(x, y, z) for x, y >= 0 (at most one zero), z > 0. */
static long double carlson_rd(long double x, long double y, long double z)
{
    long double sum = 0.0L, fac = 1.0L;
    for (int it = 0; it < 200; ++it) {
        long double mu = (x + y + 3.0L * z) / 5.0L;
        long double dx = (mu - x) / mu, dy = (mu - y) / mu, dz = (mu - z) / mu;
        long double r = fmaxl(fabsl(dx), fmaxl(fabsl(dy), fabsl(dz)));
        if (r < 1e-5L) {
            long double ea = dx * dy, eb = dz * dz, ec = ea - eb, ed = ea - 6.0L * eb;
            long double ee = ed + ec + ec;
            return 3.0L * sum +
                   fac *
                       (1.0L + ed * (-3.0L / 14.0L + 9.0L / 88.0L * ed - 9.0L / 52.0L * dz * ee) +
                        dz * (ee / 6.0L + dz * (-9.0L / 22.0L * ec + dz * 3.0L / 26.0L * ea))) /
                       (mu * sqrtl(mu));
        }
        long double sx = sqrtl(x), sy = sqrtl(y), sz = sqrtl(z);
        long double lam = sx * (sy + sz) + sy * sz;
        sum += fac / (sz * (z + lam));
        fac *= 0.25L;
        x = 0.25L * (x + lam);
        y = 0.25L * (y + lam);
        z = 0.25L * (z + lam);
    }
    return NAN;
}

/* ---- Inextensible elastica, closed form (independent of the solver) ------------------------ */
/* Cantilever, force P (cos beta, sin beta) with beta in (-pi, 0). With gamma = beta + pi/2 and
   psi = gamma - theta, EI theta'' = -P sin(beta - theta) becomes psi'' = -w^2 cos psi, w^2 =
   P / EI, psi(0) = gamma, psi'(L) = 0; the first integral psi'^2 = 2 w^2 (sin psi_L - sin psi)
   and 1 + sin psi = 2 k^2 sin^2 u, k^2 = (1 + sin psi_L) / 2, give (u0: sin^2 u0 = (1 + sin
   gamma) / (2 k^2))
       w L = K(k) - F(u0 | k),
       int cos psi dx = 2 k cos u0 / w,   int sin psi dx = L - 2 (E(k) - E(u0 | k)) / w,
   t = (cos(gamma - psi), sin(gamma - psi)), M(0) = -EI psi'(0) = -2 EI w k cos u0, and the tip
   rotation theta_L = beta + 2 asin(k'), k'^2 = 1 - k^2. For large loads the tip aligns with
   the force and k'^2 ~ exp(-2 w L) underflows 1 - k^2, so the complementary parameter k'^2 is
   the unknown, found by bisection (w L is decreasing in k'^2). */
typedef struct {
    long double tip[2], tip_rotation, root_moment;
} elliptic_ref;

/* F(u | k) and E(u | k) with the complementary parameter kp2 = 1 - k^2. */
static void ellip_fe_c(long double u, long double kp2, long double *F, long double *E)
{
    long double s = sinl(u), c = cosl(u), d = c * c + kp2 * s * s;
    long double rf = carlson_rf(c * c, d, 1.0L);
    *F = s * rf;
    *E = s * rf - (1.0L - kp2) * s * s * s * carlson_rd(c * c, d, 1.0L) / 3.0L;
}

/* Reference for the force (Fx, Fy), Fy < 0. beta + pi = d = atan2(-Fy, -Fx) in (0, pi) is
   computed directly, so 1 + sin gamma = 2 sin^2(d / 2) keeps its digits for nearly axial
   compression. */
static elliptic_ref inextensible_reference(long double L, long double EI, long double Fx,
                                           long double Fy)
{
    const long double P = hypotl(Fx, Fy), w = sqrtl(P / EI);
    const long double beta = atan2l(Fy, Fx), d = atan2l(-Fy, -Fx);
    const long double sh = sinl(0.5L * d), ch = cosl(0.5L * d); /* (1 -+ sin gamma) / 2 = sh^2, ch^2 */
    long double lo = 0.0L, hi = ch * ch; /* bracket of k'^2 */
    long double kp2 = 0.5L * (lo + hi), Fk, Ek, Fu, Eu;
    for (int it = 0; it < 1000; ++it) {
        kp2 = 0.5L * (lo + hi);
        if (kp2 <= lo || kp2 >= hi) break;
        long double su = sh / sqrtl(1.0L - kp2), cu = sqrtl(ch * ch - kp2) / sqrtl(1.0L - kp2);
        ellip_fe_c(0.5L * PI_L, kp2, &Fk, &Ek);
        ellip_fe_c(atan2l(su, cu), kp2, &Fu, &Eu);
        if (Fk - Fu > w * L) lo = kp2;
        else hi = kp2;
    }
    const long double k2 = 1.0L - kp2, k = sqrtl(k2);
    const long double su = sh / k, cu = sqrtl(ch * ch - kp2) / k; /* sin u0, cos u0 */
    ellip_fe_c(0.5L * PI_L, kp2, &Fk, &Ek);
    ellip_fe_c(atan2l(su, cu), kp2, &Fu, &Eu);
    const long double ic = 2.0L * k * cu / w, is = L - 2.0L * (Ek - Eu) / w;
    /* cos gamma = sin d, sin gamma = -cos d */
    elliptic_ref r;
    r.tip[0] = sinl(d) * ic - cosl(d) * is;
    r.tip[1] = -cosl(d) * ic - sinl(d) * is;
    r.tip_rotation = beta + 2.0L * asinl(sqrtl(kp2));
    r.root_moment = -2.0L * EI * w * k * cu;
    return r;
}

/* ---- helpers -------------------------------------------------------------------------------- */

static ancf_elastica_problem problem(double L, double EA, double EI, double fx, double fy)
{
    ancf_elastica_problem p = {L, EA, EI, {fx, fy}};
    return p;
}

/* Largest equilibrium defect of sampled fields (all relative, see the checks below). */
typedef struct {
    double moment, normal, strain, curvature;
} defects;

/* Checks the sampled fields against statics: M(x) = ((r(L) - r(x)) x F).e3 (moment of the tip
   force about the section, relative to |F| L), N = F . t and Q = F . n (relative to |F|),
   eps = N / EA and K = M / EI (relative to the largest |eps|, |K|). Uses the solved force
   mu F. */
static defects equilibrium_defects(const ancf_elastica_solution *s, const ancf_elastica_point *pt,
                                   int n)
{
    const ancf_elastica_problem *p = &s->problem;
    const double mu = (double)s->load_fraction;
    const double Fx = mu * p->force[0], Fy = mu * p->force[1];
    const double Fm = hypot(Fx, Fy), L = p->length;
    const double *rl = s->tip_position;
    double epsmax = 0.0, kmax = 0.0;
    for (int i = 0; i < n; ++i) {
        epsmax = fmax(epsmax, fabs(pt[i].eps));
        kmax = fmax(kmax, fabs(pt[i].K));
    }
    defects d = {0, 0, 0, 0};
    for (int i = 0; i < n; ++i) {
        double ax = rl[0] - pt[i].position[0], ay = rl[1] - pt[i].position[1];
        double m = ax * Fy - ay * Fx;
        double c = cos(pt[i].theta), sn = sin(pt[i].theta);
        d.moment = fmax(d.moment, fabs(pt[i].M - m) / (Fm * L));
        d.normal = fmax(d.normal, fabs(pt[i].N - (Fx * c + Fy * sn)) / Fm);
        d.normal = fmax(d.normal, fabs(pt[i].Q - (Fy * c - Fx * sn)) / Fm);
        if (epsmax > 0.0) d.strain = fmax(d.strain, fabs(pt[i].eps - pt[i].N / p->EA) / epsmax);
        if (kmax > 0.0) d.curvature = fmax(d.curvature, fabs(pt[i].K - pt[i].M / p->EI) / kmax);
    }
    return d;
}

/* ---- tests ---------------------------------------------------------------------------------- */

/* (2a) Pure axial tension and compression: theta = 0, u = F L / EA, N = F, M = 0, exactly up to
   rounding. Compression beyond the Euler load pi^2 EI / (4 L^2) still returns the straight
   state, which is the one on the path from the unloaded state. */
static void test_axial(void)
{
    const double L = 1.5, EA = 2.0e7, EI = 1.0e3;
    const double forces[] = {3.0e5, -3.0e5, -20.0 * EI / (L * L)};
    for (int c = 0; c < 3; ++c) {
        const double F = forces[c];
        ancf_elastica_problem p = problem(L, EA, EI, F, 0.0);
        ancf_elastica_solution s;
        ENSURE(ancf_elastica_solve(&p, NULL, &s) == ANCF_OK);
        const double u = F * L / EA;
        /* Tolerance: 1e-14 relative to u (long double sums of N steps; 1e-17 observed). */
        ENSURE_CLOSE(s.tip_displacement[0], u, 1e-14 * fabs(u));
        ENSURE(s.tip_displacement[1] == 0.0);
        ENSURE(s.tip_rotation == 0.0);
        ENSURE(s.root_moment == 0.0);
        ENSURE_CLOSE(s.tip_normal_force, F, 0.0);
        ancf_elastica_point pt[NPTS];
        ENSURE(ancf_elastica_sample_uniform(&s, NPTS, pt) == ANCF_OK);
        for (int i = 0; i < NPTS; ++i) {
            ENSURE_CLOSE(pt[i].N, F, 0.0);
            ENSURE_CLOSE(pt[i].eps, F / EA, 1e-15 * fabs(F / EA));
            ENSURE(pt[i].M == 0.0 && pt[i].K == 0.0 && pt[i].theta == 0.0);
            ENSURE_CLOSE(pt[i].displacement[0], u * pt[i].x / L, 1e-14 * fabs(u));
        }
    }
}

/* (2b) Small transverse load against linear (and second-order) beam theory, f = P L^2 / EI:
   u_y = -P L^3 / (3 EI), theta_L = -P L^2 / (2 EI), M(0) = -P L, each to relative O(f^2)
   (u_y is odd in P, so the first correction is quadratic); the shortening at second order is
   u_x = L f^2 (-1/15 + alpha / 3), alpha = EI / (EA L^2) (int theta^2 / 2 and int eps), to
   relative O(f^2). Tolerances: the brief's relative order f for the linear quantities, and
   10 f^2 as the sharper bound actually expected. */
static void test_linear(void)
{
    const double L = 1.0, EI = 1.0, EA = 100.0, f = 1e-3;
    const double P = f * EI / (L * L), alpha = EI / (EA * L * L);
    ancf_elastica_problem p = problem(L, EA, EI, 0.0, -P);
    ancf_elastica_solution s;
    ENSURE(ancf_elastica_solve(&p, NULL, &s) == ANCF_OK);
    const double uy = -P * L * L * L / (3.0 * EI), th = -P * L * L / (2.0 * EI), m0 = -P * L;
    const double ux = L * f * f * (-1.0 / 15.0 + alpha / 3.0);
    ENSURE_CLOSE(s.tip_displacement[1], uy, f * fabs(uy));
    ENSURE_CLOSE(s.tip_displacement[1], uy, 10.0 * f * f * fabs(uy));
    ENSURE_CLOSE(s.tip_rotation, th, 10.0 * f * f * fabs(th));
    ENSURE_CLOSE(s.root_moment, m0, 10.0 * f * f * fabs(m0));
    ENSURE_CLOSE(s.tip_displacement[0], ux, 10.0 * f * f * fabs(ux));
    printf("linear: u_y/lin - 1 = %.3g, u_x/second-order - 1 = %.3g (f = %g)\n",
           s.tip_displacement[1] / uy - 1.0, s.tip_displacement[0] / ux - 1.0, f);
}

/* (2c, 3) Inextensible limit (EA = INFINITY) against the elliptic-integral closed form, for a
   vertical and for oblique forces (both components nonzero, tension- and compression-dominated,
   small and large loads). Tolerances: 2e-15 L on the tip position and 2e-15 on the tip rotation
   (the reference itself is long double; 1e-16 observed), 1e-14 relative on M(0). */
static void test_elliptic(void)
{
    const double L = 1.3, EI = 2.5;
    const struct {
        double deg, wl; /* force direction (degrees) and omega L = sqrt(P L^2 / EI) */
    } cases[] = {{-90, 0.5}, {-90, sqrt(3.0)}, {-90, 10.0}, {-30, 2.0}, {-150, 1.0},
                 {-150, 3.0}, {-175, 2.5}, {-60, 30.0}, {-120, 0.1},
                 /* nearly axial compression beyond the buckling load (pi/2)^2: the path
                    from the unloaded state passes the sharp knee of the imperfect bifurcation */
                 {-179.99999, sqrt(10.0)}, {-179.9, 5.0}};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
        const long double beta = cases[c].deg * PI_L / 180.0L;
        const long double P = cases[c].wl * cases[c].wl * EI / (L * L);
        ancf_elastica_problem p =
            problem(L, INFINITY, EI, (double)(P * cosl(beta)), (double)(P * sinl(beta)));
        ancf_elastica_solution s;
        ENSURE(ancf_elastica_solve(&p, NULL, &s) == ANCF_OK);
        /* The reference uses the force as actually stored in double. */
        elliptic_ref r = inextensible_reference(L, EI, p.force[0], p.force[1]);
        printf("elliptic beta %10.5f deg, wL %5.2f: tip (%.17g, %.17g), diff (%.2g, %.2g), "
               "rot diff %.2g, M0 rel diff %.2g\n",
               cases[c].deg, cases[c].wl, s.tip_position[0], s.tip_position[1],
               (double)(s.tip_position[0] - r.tip[0]), (double)(s.tip_position[1] - r.tip[1]),
               (double)(s.tip_rotation - r.tip_rotation),
               (double)((s.root_moment - r.root_moment) / r.root_moment));
        ENSURE_CLOSE(s.tip_position[0], (double)r.tip[0], 2e-15 * L);
        ENSURE_CLOSE(s.tip_position[1], (double)r.tip[1], 2e-15 * L);
        ENSURE_CLOSE(s.tip_rotation, (double)r.tip_rotation, 2e-15);
        ENSURE_CLOSE(s.root_moment, (double)r.root_moment, 1e-14 * fabsl(r.root_moment));
    }
}

/* Self-check of the elliptic helpers against classical closed forms: K(1/sqrt 2) =
   Gamma(1/4)^2 / (4 sqrt(pi)), and Legendre's relation 2 E K - K^2 = pi / 2 at k^2 = 1/2.
   Tolerance 1e-17 (long double). */
static void test_elliptic_helpers(void)
{
    long double K, E;
    ellip_fe_c(0.5L * PI_L, 0.5L, &K, &E);
    const long double g = tgammal(0.25L);
    ENSURE_CLOSE((double)(K - g * g / (4.0L * sqrtl(PI_L))), 0.0, 1e-17);
    ENSURE_CLOSE((double)(2.0L * E * K - K * K - 0.5L * PI_L), 0.0, 1e-17);
}

/* (2d) Equilibrium of the sampled fields for several force directions and sizes, and the
   sampling contract (r(0) = 0, r(L) = tip, M(L) = 0, order independence). Tolerances: the
   brief's 1e-12 on the moment defect relative to |F| L (~1e-17 observed), 1e-15 on N, Q
   relative to |F| (double cos/sin of the sampled theta), 1e-15 on eps and K. */
static void test_equilibrium(void)
{
    const double L = 2.0, EA = 5.0e4, EI = 1.0e2;
    const double f[][2] = {{0, -3},  {2, -5},    {-4, 1},   {-10, -0.01}, {-50, 50},
                           {7, 0.2}, {-1, -1e3}, {-3, 1e-3}, {0.0, 1e-6}};
    for (size_t c = 0; c < sizeof f / sizeof f[0]; ++c) {
        ancf_elastica_problem p =
            problem(L, EA, EI, f[c][0] * EI / (L * L), f[c][1] * EI / (L * L));
        ancf_elastica_solution s;
        ENSURE(ancf_elastica_solve(&p, NULL, &s) == ANCF_OK);
        ancf_elastica_point pt[NPTS];
        ENSURE(ancf_elastica_sample_uniform(&s, NPTS, pt) == ANCF_OK);
        defects d = equilibrium_defects(&s, pt, NPTS);
        printf("equilibrium f = (%g, %g): moment %.2g, N/Q %.2g, eps %.2g, K %.2g; %d load "
               "steps, %d Newton\n",
               f[c][0], f[c][1], d.moment, d.normal, d.strain, d.curvature, s.load_steps,
               s.iterations);
        ENSURE_SMALL(d.moment, 1e-12);
        ENSURE_SMALL(d.normal, 1e-15);
        ENSURE_SMALL(d.strain, 1e-15);
        ENSURE_SMALL(d.curvature, 1e-15);
        ENSURE(pt[0].position[0] == 0.0 && pt[0].position[1] == 0.0);
        ENSURE_SMALL(pt[0].theta, 1e-17);
        ENSURE(pt[NPTS - 1].position[0] == s.tip_position[0]);
        ENSURE(pt[NPTS - 1].position[1] == s.tip_position[1]);
        ENSURE(pt[NPTS - 1].theta == s.tip_rotation);
        ENSURE(pt[NPTS - 1].M == 0.0);
        ENSURE_CLOSE(pt[0].M, s.root_moment, 0.0);

        /* The same points requested in a scrambled order give bit-identical fields. */
        double xs[NPTS];
        ancf_elastica_point q[NPTS];
        for (int i = 0; i < NPTS; ++i) xs[i] = pt[(i * 37) % NPTS].x;
        ENSURE(ancf_elastica_sample(&s, xs, NPTS, q) == ANCF_OK);
        int same = 1;
        for (int i = 0; i < NPTS; ++i)
            same &= memcmp(&q[i], &pt[(i * 37) % NPTS], sizeof q[i]) == 0;
        ENSURE(same);
    }
}

/* (3) Direction: mirroring the force about the axis mirrors the solution (Fy -> -Fy gives
   uy -> -uy, theta -> -theta, M -> -M, ux unchanged), to 1e-15 relative. */
static void test_mirror(void)
{
    const double L = 1.0, EA = 1e4, EI = 1.0;
    const double f[][2] = {{3, -4}, {-6, -2}, {-2.2, 0.3}};
    for (size_t c = 0; c < sizeof f / sizeof f[0]; ++c) {
        ancf_elastica_problem a = problem(L, EA, EI, f[c][0], f[c][1]);
        ancf_elastica_problem b = problem(L, EA, EI, f[c][0], -f[c][1]);
        ancf_elastica_solution sa, sb;
        ENSURE(ancf_elastica_solve(&a, NULL, &sa) == ANCF_OK);
        ENSURE(ancf_elastica_solve(&b, NULL, &sb) == ANCF_OK);
        const double tol = 1e-15 * L;
        ENSURE_CLOSE(sa.tip_displacement[0], sb.tip_displacement[0], tol);
        ENSURE_CLOSE(sa.tip_displacement[1], -sb.tip_displacement[1], tol);
        ENSURE_CLOSE(sa.tip_rotation, -sb.tip_rotation, 1e-15);
        ENSURE_CLOSE(sa.root_moment, -sb.root_moment, 1e-15 * fabs(sa.root_moment));
    }
}

/* (4) Integrator convergence: doubling the steps changes tip displacement, rotation and root
   moment by < 1e-15 relative (to L, 1 rad, |F| L); the observed order from 4 -> 8 steps on a
   moderate load exceeds 8 (the method's order is 10). */
static void test_convergence(void)
{
    const double L = 2.0, EA = 1e5, EI = 10.0;
    const double f[][2] = {{0, -3}, {-5, -5}, {20, -100}, {-300, 10}};
    for (size_t c = 0; c < sizeof f / sizeof f[0]; ++c) {
        ancf_elastica_problem p =
            problem(L, EA, EI, f[c][0] * EI / (L * L), f[c][1] * EI / (L * L));
        ancf_elastica_solution s1, s2;
        ENSURE(ancf_elastica_solve(&p, NULL, &s1) == ANCF_OK);
        ancf_elastica_options o = ancf_elastica_default_options();
        o.steps = 2 * s1.steps;
        ENSURE(ancf_elastica_solve(&p, &o, &s2) == ANCF_OK);
        const double FL = hypot(p.force[0], p.force[1]) * L;
        double d = fmax(fabs(s2.tip_displacement[0] - s1.tip_displacement[0]) / L,
                        fabs(s2.tip_displacement[1] - s1.tip_displacement[1]) / L);
        d = fmax(d, fabs(s2.tip_rotation - s1.tip_rotation));
        d = fmax(d, fabs(s2.root_moment - s1.root_moment) / FL);
        printf("convergence f = (%g, %g): %d -> %d steps changes by %.2g\n", f[c][0], f[c][1],
               s1.steps, s2.steps, d);
        ENSURE_SMALL(d, 1e-15);
    }

    ancf_elastica_problem p = problem(L, EA, EI, 0.0, -3.0 * EI / (L * L));
    ancf_elastica_solution r, s4, s8;
    ancf_elastica_options o = ancf_elastica_default_options();
    ENSURE(ancf_elastica_solve(&p, NULL, &r) == ANCF_OK);
    o.steps = 4;
    ENSURE(ancf_elastica_solve(&p, &o, &s4) == ANCF_OK);
    o.steps = 8;
    ENSURE(ancf_elastica_solve(&p, &o, &s8) == ANCF_OK);
    const double e4 = hypot(s4.tip_position[0] - r.tip_position[0],
                            s4.tip_position[1] - r.tip_position[1]);
    const double e8 = hypot(s8.tip_position[0] - r.tip_position[0],
                            s8.tip_position[1] - r.tip_position[1]);
    printf("order: error 4 steps %.3g, 8 steps %.3g, observed order %.2f\n", e4, e8,
           log2(e4 / e8));
    ENSURE(e4 / e8 > 256.0);
}

/* Branch selection: for large vertical loads the solution connected to the unloaded state has
   theta decreasing monotonically in (-pi/2, 0] and no inflection (M <= 0 everywhere). The
   elliptic test above pins the values for omega L = 10 and 30. */
static void test_branch(void)
{
    const double L = 1.0, EA = 1e7, EI = 1.0;
    const double loads[] = {100.0, 1e4};
    for (int c = 0; c < 2; ++c) {
        ancf_elastica_problem p = problem(L, EA, EI, 0.0, -loads[c]);
        ancf_elastica_solution s;
        ENSURE(ancf_elastica_solve(&p, NULL, &s) == ANCF_OK);
        ancf_elastica_point pt[NPTS];
        ENSURE(ancf_elastica_sample_uniform(&s, NPTS, pt) == ANCF_OK);
        int ok = 1;
        for (int i = 0; i < NPTS; ++i) {
            /* theta reaches -pi/2 within rounding for the large load: 1e-15 slack */
            ok &= pt[i].theta >= -0.5 * (double)PI_L - 1e-15 && pt[i].theta <= 1e-17;
            ok &= pt[i].M <= 0.0;
            if (i > 0) ok &= pt[i].theta <= pt[i - 1].theta;
        }
        ENSURE(ok);
        defects d = equilibrium_defects(&s, pt, NPTS);
        ENSURE_SMALL(d.moment, 1e-12);
    }
}

/* Status codes: invalid problems and options, sampling outside [0, L], and a continuation cut
   short by max_load_steps, which still reports (and samples) a consistent partial state. */
static void test_status(void)
{
    ancf_elastica_solution s;
    ancf_elastica_problem p = problem(1.0, 1e3, 1.0, 0.0, -1.0);
    ancf_elastica_problem bad = p;
    bad.length = 0.0;
    ENSURE(ancf_elastica_solve(&bad, NULL, &s) == ANCF_ERR_INVALID);
    bad = p;
    bad.EI = -1.0;
    ENSURE(ancf_elastica_solve(&bad, NULL, &s) == ANCF_ERR_INVALID);
    bad = p;
    bad.EA = NAN;
    ENSURE(ancf_elastica_solve(&bad, NULL, &s) == ANCF_ERR_INVALID);
    bad = p;
    bad.force[0] = INFINITY;
    ENSURE(ancf_elastica_solve(&bad, NULL, &s) == ANCF_ERR_INVALID);
    bad = p;
    bad.force[1] = -1e3; /* |F| >= EA */
    ENSURE(ancf_elastica_solve(&bad, NULL, &s) == ANCF_ERR_INVALID);
    ENSURE(ancf_elastica_solve(NULL, NULL, &s) == ANCF_ERR_INVALID);
    ancf_elastica_options o = ancf_elastica_default_options();
    o.steps = -1;
    ENSURE(ancf_elastica_solve(&p, &o, &s) == ANCF_ERR_INVALID);

    ENSURE(ancf_elastica_solve(&p, NULL, &s) == ANCF_OK);
    ancf_elastica_point pt;
    double x = 1.5;
    ENSURE(ancf_elastica_sample(&s, &x, 1, &pt) == ANCF_ERR_INVALID);
    x = NAN;
    ENSURE(ancf_elastica_sample(&s, &x, 1, &pt) == ANCF_ERR_INVALID);
    ancf_elastica_solution zero;
    memset(&zero, 0, sizeof zero);
    ENSURE(ancf_elastica_sample_uniform(&zero, 1, &pt) == ANCF_ERR_INVALID);

    ancf_elastica_problem big = problem(1.0, 1e6, 1.0, 0.0, -500.0);
    o = ancf_elastica_default_options();
    o.max_load_steps = 3;
    ENSURE(ancf_elastica_solve(&big, &o, &s) == ANCF_ERR_MAX_ITER);
    ENSURE(s.load_fraction > 0.0L && s.load_fraction < 1.0L);
    ancf_elastica_point q[NPTS];
    ENSURE(ancf_elastica_sample_uniform(&s, NPTS, q) == ANCF_OK);
    defects d = equilibrium_defects(&s, q, NPTS);
    ENSURE_SMALL(d.moment, 1e-12);

    o = ancf_elastica_default_options();
    o.max_iterations = 1;
    o.max_load_steps = 100;
    ENSURE(ancf_elastica_solve(&big, &o, &s) != ANCF_OK);
}

int main(void)
{
    double t0 = ancf_now();
    test_elliptic_helpers();
    test_axial();
    test_linear();
    test_elliptic();
    test_equilibrium();
    test_mirror();
    test_convergence();
    test_branch();
    test_status();
    printf("elastica analytic checks: %.3f s\n", ancf_now() - t0);
    TEST_EXIT();
}
