/* Paper Table 4 (Sec. 4.5): free ring eigenfrequencies at 10, 20, 40, 80 elements, the analytic
   column, rigid-body modes, degenerate pairs, and dense vs sparse eigensolvers. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "eigen_util.h"
#include "reference/ring.h"
#include "test_macros.h"

/* Table 4 as printed (Hz): rows mode 1..6, columns 10, 20, 40, 80 elements; analytic column. */
static const int k_elements[4] = {10, 20, 40, 80};
static const double k_paper[6][4] = {
    {26.51, 25.09, 24.90, 24.89},     {80.61, 71.57, 70.44, 70.40},
    {168.25, 138.66, 135.12, 134.98}, {249.06, 226.77, 218.64, 218.30},
    {541.17, 336.68, 320.96, 320.26}, {774.92, 469.62, 442.14, 440.80},
};
static const double k_analytic[6] = {24.891, 70.401, 134.988, 218.305, 320.249, 440.782};

/* Printed to two decimals: a value that rounds to it lies within 0.005; the test allows 0.006. */
#define TOL_PRINTED 0.006

/* Four printed values are not reproduced to their two decimals (README, "Verification",
   Table 4): at 10 elements modes 3, 5, 6, printed 168.25, 541.17, 774.92 against our
   168.2575, 541.1761, 774.9493 (+0.0075, +0.0061, +0.0293 Hz: 4.5e-5, 1.1e-5, 3.8e-5
   relative), and at 80 elements mode 5, printed 320.26 against our 320.2527 (-0.0073 Hz,
   2.3e-5). The other 20, including the whole 20- and 40-element columns, agree within their
   rounding. The deviations have both signs and hit single entries, so no one modelling
   difference explains them; variants tried that do not produce them: Gauss points per term
   (2..8 axial x 2..6 bending; at 80 elements mode 5 stays within 320.249..320.256 for all),
   a 2/3-point mass quadrature, the exact reference curvature 1/r instead of the
   interpolated one, scaled nodal slopes, chord-length elements, a finite-difference tangent
   (steps 1e-5..1e-9). The paper does not say how its eigenvalues were computed, so the
   cause is left open (a slip in the table is possible). For these four the test checks
   agreement to four significant digits (relative 1e-4) and says so. */
static int known_deviation(int mode, int col)
{
    return (col == 0 && (mode == 2 || mode == 4 || mode == 5)) || (col == 3 && mode == 4);
}

static ancf_model *ring(int elements, const char *solver)
{
    char el[64], so[64];
    snprintf(el, sizeof el, "beam.elements=%d", elements);
    snprintf(so, sizeof so, "study.solver=%s", solver);
    const char *ov[2] = {el, so};
    return eigen_load("ring-eigen.json", NULL, ov, 2);
}

static int solve_ring(int elements, const char *solver, ancf_modal_result *r)
{
    ancf_model *m = ring(elements, solver);
    if (!m) return 0;
    ancf_modal_options o;
    eigen_options(m, &o);
    const ancf_status st = ancf_modal_solve(m, NULL, 0.0, &o, r);
    ancf_model_free(m);
    if (st != ANCF_OK) fprintf(stderr, "ring %d (%s): %s\n", elements, solver, ancf_status_str(st));
    return st == ANCF_OK;
}

int main(void)
{
    /* analytic column from the reference module, to the printed three decimals */
    const double EI = 1e4 / 6.0, rhoA = 7.85, r = 0.5;
    for (int i = 0; i < 6; i++) {
        const double f = ancf_ring_frequency_hz(i + 2, EI, rhoA, r);
        printf("analytic n=%d: %.6f Hz (printed %.3f)\n", i + 2, f, k_analytic[i]);
        ENSURE_CLOSE(f, k_analytic[i], 0.0005);
    }

    int reproduced = 0;
    for (int c = 0; c < 4; c++) {
        ancf_modal_result res;
        if (!solve_ring(k_elements[c], "auto", &res)) {
            ENSURE(0);
            continue;
        }
        printf("%d elements (%s solver): %d rigid-body modes (omega^2 %.2e %.2e %.2e)\n", k_elements[c],
               res.used == ANCF_EIGEN_DENSE ? "dense" : "sparse", res.n_rigid, res.omega2[0], res.omega2[1],
               res.omega2[2]);
        ENSURE(res.n_rigid == 3); /* two translations and the rotation of the free ring */
        ENSURE(res.n_modes == 6);
        for (int i = 0; i < res.n_modes && i < 6; i++) {
            const ancf_modal_mode *g = &res.modes[i];
            const double d = g->frequency_hz - k_paper[i][c];
            const int dev = known_deviation(i, c);
            printf("  mode %d: %12.6f Hz  paper %7.2f  diff %+.4f  multiplicity %d%s\n", i + 1, g->frequency_hz,
                   k_paper[i][c], d, g->multiplicity,
                   dev ? "  (not reproduced to the printed digits; 4 significant digits checked)" : "");
            if (dev) {
                ENSURE_SMALL(d / k_paper[i][c], 1e-4);
            } else {
                ENSURE_SMALL(d, TOL_PRINTED);
                reproduced += fabs(d) <= TOL_PRINTED;
            }
            /* every elastic mode n >= 2 of the ring is a degenerate pair (cos, sin n theta),
               except on the 10-element mesh the wave n = N/2 = 5, whose two orientations
               (nodes at crests or at zeros) differ: Table 4's modes 4 and 5 there */
            const int expect_mult = (c == 0 && (i == 3 || i == 4)) ? 1 : 2;
            ENSURE(g->multiplicity == expect_mult);
            if (g->multiplicity == 2) ENSURE_SMALL(g->spread, 1e-9);
        }
        ancf_modal_result_free(&res);
    }
    printf("%d of 20 printed values (all but the four noted) reproduced within %.3f Hz\n", reproduced, TOL_PRINTED);
    ENSURE(reproduced == 20);

    /* dense vs sparse on the same models: every computed elastic omega^2 to 1e-9 relative */
    for (int c = 0; c < 4; c++) {
        ancf_modal_result d, s;
        if (!solve_ring(k_elements[c], "dense", &d) || !solve_ring(k_elements[c], "sparse", &s)) {
            ENSURE(0);
            continue;
        }
        ENSURE(d.used == ANCF_EIGEN_DENSE && s.used == ANCF_EIGEN_SPARSE);
        ENSURE(d.n_rigid == 3 && s.n_rigid == 3);
        double worst = 0.0;
        const int np = d.n_pairs < s.n_pairs ? d.n_pairs : s.n_pairs;
        for (int j = 3; j < np; j++) worst = fmax(worst, fabs(d.omega2[j] - s.omega2[j]) / d.omega2[j]);
        printf("%d elements: dense vs sparse, %d elastic omega^2, max relative difference %.2e\n", k_elements[c],
               np - 3, worst);
        ENSURE(np >= 15);
        ENSURE_SMALL(worst, 1e-9);
        ancf_modal_result_free(&d);
        ancf_modal_result_free(&s);
    }
    TEST_EXIT();
}
