/* Paper Sec. 4.3, Figs. 9-12: a half circle (R = 1, EI = 1e5, EA = 5e8) bent into a full
   circle by the tip torque M = EI pi / L. Tip error versus the mesh for both formulations,
   Berzeri-Shabana's spurious stretch against Eq. 30, the axial strain along the closed circle,
   and the Newton effort of Sec. 4.3. */
#include <math.h>
#include <stdio.h>

#include "core/alloc.h"
#include "fem/sampling.h"
#include "solve_scene.h"
#include "test_macros.h"

static const double PI = 3.14159265358979323846;
static const double EI = 1e5, EA = 5e8, R = 1.0, K0 = 1.0, M = 1e5; /* M = EI pi / L, L = pi R */

/* Tip position (x, y) of the bent half circle; the clamp is at (0, 0). */
static int tip(int n, const char *formulation, const char *tol, double *x, double *y, solved_scene *keep)
{
    char oe[64], of[96], ot[64];
    snprintf(oe, sizeof oe, "beam.elements=%d", n);
    snprintf(of, sizeof of, "beam.formulation=%s", formulation);
    snprintf(ot, sizeof ot, "study.tolerance=%s", tol);
    const char *ov[] = {oe, of, ot};
    solved_scene s;
    const int ok = solve_scene("half-circle-torque.json", ov, 3, &s);
    const ancf_sample e = solved_scene_end(&s);
    *x = e.x;
    *y = e.y;
    if (keep)
        *keep = s;
    else
        solved_scene_free(&s);
    return ok;
}

/* Largest load factor lambda in (0, 1] that one Newton solve from the reference reaches
   (tolerance 1e-6, 25 iterations), by bisection. */
static double largest_increment(const char *formulation)
{
    char of[96];
    snprintf(of, sizeof of, "beam.formulation=%s", formulation);
    const char *ov[] = {"beam.elements=40", of, "study.tolerance=1e-6"};
    solved_scene s;
    solve_scene("half-circle-torque.json", ov, 3, &s);
    double lo = 0.0, hi = 1.0;
    ancf_newton_report rep;
    for (int k = 0; k <= 14; k++) {
        const double lam = k == 0 ? 1.0 : 0.5 * (lo + hi);
        for (int i = 0; i < s.model->neq; i++) s.u[i] = 0.0;
        const int ok = ancf_newton_solve(&s.nw, s.u, lam, 1e-6, 25, &rep) == ANCF_OK;
        if (ok) lo = lam;
        else hi = lam;
        if (k == 0 && ok) break;
    }
    solved_scene_free(&s);
    return lo;
}

int main(void)
{
    /* Eq. 30 for Berzeri-Shabana under a pure end moment (uniform stretch and curvature):
       stretch - 1 = M (EI k0 + M) / (EA EI - M^2), kappa = EA (EI k0 + M) / (EA EI - M^2).
       The beam is then a circle of radius 1/kappa and length L (1 + stretch - 1), turned by
       phi = kappa lambda L = 2 pi + delta: the tip overshoots the clamp to
       x = sin(delta) / kappa, y = (1 - cos(delta)) / kappa. */
    const double den = EA * EI - M * M;
    const double eps30 = M * (EI * K0 + M) / den, kap30 = EA * (EI * K0 + M) / den;
    const double delta30 = kap30 * (1.0 + eps30) * PI * R - 2.0 * PI;
    const double x30 = sin(delta30) / kap30, y30 = (1.0 - cos(delta30)) / kap30;
    printf("Eq. 30: spurious stretch %.6e, kappa %.9f, overshoot %.6e rad -> tip x %.6e, y %.6e\n", eps30, kap30,
           delta30, x30, y30);
    /* The same uniform state with the Green strain itself (Eq. 30 replaces it by lambda - 1):
       stationarity of L [EA/8 (s^2-1)^2 + EI/2 (kappa-k0)^2 - M kappa s] in s and kappa gives
       EA/2 (s^2-1) s = M kappa and kappa = k0 + M s / EI. */
    double sg = 1.0 + eps30;
    for (int it = 0; it < 50; it++) {
        const double kg = K0 + M * sg / EI;
        const double f = 0.5 * EA * (sg * sg - 1.0) * sg - M * kg;
        const double df = 0.5 * EA * (3.0 * sg * sg - 1.0) - M * M / EI;
        sg -= f / df;
    }
    const double kg = K0 + M * sg / EI, deltag = kg * sg * PI * R - 2.0 * PI;
    const double xg = sin(deltag) / kg, yg = (1.0 - cos(deltag)) / kg;
    printf("uniform Green-strain state: stretch %.6e, kappa %.9f -> tip x %.6e, y %.6e\n", sg - 1.0, kg, xg, yg);

    /* Figs. 9-10: n = floor(3^(i/2)), i = 2..11 */
    double ex[12], ey[12], bx[12], by[12];
    int ns[12];
    for (int i = 2; i <= 11; i++) {
        const int n = (int)floor(pow(3.0, 0.5 * i) + 1e-9);
        ns[i] = n;
        double x, y;
        ENSURE(tip(n, "proposed", "1e-10", &x, &y, NULL));
        ex[i] = fabs(x) / R;
        ey[i] = fabs(y) / R;
        ENSURE(tip(n, "berzeri-shabana", "1e-10", &x, &y, NULL));
        bx[i] = fabs(x) / R;
        by[i] = fabs(y) / R;
        printf("n = %4d  proposed |x|/R %.3e |y|/R %.3e   berzeri-shabana |x|/R %.6e |y|/R %.6e\n", n, ex[i], ey[i],
               bx[i], by[i]);
    }
    /* proposed: the error falls with the mesh, to below 1e-8 at n = 420 */
    for (int i = 3; i <= 11; i++) ENSURE(ex[i] < ex[i - 1]);
    ENSURE(ex[11] < 1e-8);
    ENSURE(ey[11] < 1e-8);
    /* Berzeri-Shabana: levels off at Eq. 30's overshoot (within 1 %), not at zero */
    ENSURE(fabs(bx[11] / bx[10] - 1.0) < 1e-3);
    ENSURE(fabs(bx[11] / x30 - 1.0) < 0.01);
    ENSURE(fabs(by[11] / y30 - 1.0) < 0.01);
    /* The remaining 0.06 % is Eq. 30's replacement of the Green strain by lambda - 1: the
       level equals the uniform Green-strain state (measured within 6e-7; tolerance 1e-5). */
    printf("berzeri-shabana level / uniform Green state: x %.8f, y %.8f\n", bx[11] / xg, by[11] / yg);
    ENSURE(fabs(bx[11] / xg - 1.0) < 1e-5);
    ENSURE(fabs(by[11] / yg - 1.0) < 1e-5);
    (void)ns;

    /* Fig. 11: axial strain along the closed circle, 1024 elements */
    {
        solved_scene s;
        double x, y;
        ENSURE(tip(1024, "proposed", "1e-10", &x, &y, &s));
        enum { K = 4097 };
        ancf_sample *f = ancf_calloc(K, sizeof *f);
        ancf_sample_uniform(s.model, s.q, K, f);
        double emax = 0;
        for (int i = 0; i < K; i++) emax = fmax(emax, fabs(f[i].strain));
        printf("1024 elements, proposed: max |axial strain| %.3e (%d load steps, %d iterations)\n", emax,
               s.res.load_steps, s.res.iterations);
        ENSURE(emax < 1e-8);
        solved_scene_free(&s);
        ENSURE(tip(1024, "berzeri-shabana", "1e-10", &x, &y, &s));
        ancf_sample_uniform(s.model, s.q, K, f);
        /* Eq. 30 in the form the paper plots: eps = kappa (kappa - kappa0) EI / EA, kappa = 2 */
        const double eps_pred = 2.0 * (2.0 - K0) * EI / EA;
        double lo = INFINITY, hi = -INFINITY;
        for (int i = 0; i < K; i++) {
            lo = fmin(lo, f[i].strain);
            hi = fmax(hi, f[i].strain);
        }
        printf("1024 elements, berzeri-shabana: axial strain %.6e .. %.6e, Eq. 30 %.6e (%d load steps, %d iterations)\n",
               lo, hi, eps_pred, s.res.load_steps, s.res.iterations);
        ENSURE(fabs(lo / eps_pred - 1.0) < 0.01);
        ENSURE(fabs(hi / eps_pred - 1.0) < 0.01);
        ancf_free(f);
        solved_scene_free(&s);
    }

    /* Sec. 4.3, Newton effort: 40 elements, tolerance 1e-6, one load step to start with,
       halved on failure (the static study's adaptive stepping). */
    {
        solved_scene sp, sb;
        double x, y;
        ENSURE(tip(40, "proposed", "1e-6", &x, &y, &sp));
        ENSURE(tip(40, "berzeri-shabana", "1e-6", &x, &y, &sb));
        const double lp = largest_increment("proposed"), lb = largest_increment("berzeri-shabana");
        printf("Newton effort, 40 elements, tol 1e-6: proposed %d increments (%d rejected), %d iterations, "
               "largest single increment %.4f; berzeri-shabana %d increments (%d rejected), %d iterations, "
               "largest single increment %.4f (paper: 2 / 14 and >= 5 / 37)\n",
               sp.res.load_steps, sp.res.rejected_steps, sp.res.iterations, lp, sb.res.load_steps,
               sb.res.rejected_steps, sb.res.iterations, lb);
        ENSURE(sp.res.load_steps <= 2);
        ENSURE(sb.res.load_steps > sp.res.load_steps);
        ENSURE(lb < lp);
        solved_scene_free(&sp);
        solved_scene_free(&sb);
    }
    TEST_EXIT();
}
