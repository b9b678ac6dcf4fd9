/* Verify: extensible elastica reproduces the paper's Table 1 reference row (Gerstmayr & Irschik 2008). */
#include <stdio.h>

#include "core/timer.h"
#include "reference/elastica.h"
#include "test_macros.h"

/* Table 1, last row ("Ext. elastica"), paper-tables.json: u_x = shortening, u_y = downward
   deflection of the tip; L = 2, b = h = 0.1, E = 2.07e11, F0 = 3 EI / L^2 downward. */
static const double PAPER_UX = 0.5085373043258772;
static const double PAPER_UY = 1.207239854549824;
/* The paper prints 16 digits; the brief asks for 1e-13 absolute (we reach ~2e-16). */
static const double TOL_ABS = 1e-13;

int main(void)
{
    const double L = 2.0, E = 2.07e11, b = 0.1, h = 0.1;
    const double EI = E * b * h * h * h / 12.0;
    ancf_elastica_problem p = ancf_elastica_rect_problem(L, E, b, h, 0.0, -3.0 * EI / (L * L));
    ENSURE_CLOSE(p.force[1], -1293750.0, 1e-6); /* the scene file's value */

    ancf_elastica_solution s;
    double t0 = ancf_now();
    ancf_status st = ancf_elastica_solve(&p, NULL, &s);
    double t1 = ancf_now();
    ENSURE(st == ANCF_OK);
    ENSURE(s.load_fraction == 1.0L);

    const double ux = -s.tip_displacement[0], uy = -s.tip_displacement[1];
    printf("Table 1, ext. elastica: u_x = %.17g (paper %.16g, diff %.2g)\n", ux, PAPER_UX,
           ux - PAPER_UX);
    printf("                        u_y = %.17g (paper %.16g, diff %.2g)\n", uy, PAPER_UY,
           uy - PAPER_UY);
    printf("  long double tip: x = %.21Lg, y = %.21Lg\n", s.tip_ld[0] * L, s.tip_ld[1] * L);
    printf("  tip rotation %.17g rad, M(0) = %.17g N m, N(L) = %.17g N\n", s.tip_rotation,
           s.root_moment, s.tip_normal_force);
    printf("  %d steps, %d load steps (%d rejected), %d Newton corrections, theta(0) = %.2g, "
           "solve %.3f ms\n",
           s.steps, s.load_steps, s.rejected_steps, s.iterations, s.root_rotation_error,
           (t1 - t0) * 1e3);
    ENSURE_CLOSE(ux, PAPER_UX, TOL_ABS);
    ENSURE_CLOSE(uy, PAPER_UY, TOL_ABS);

    /* Eq. (70): M0 = F0 l_f with l_f the horizontal tip distance (sign: clockwise moment). */
    ENSURE_CLOSE(s.root_moment, p.force[1] * s.tip_position[0], 1e-12 * 1293750.0 * L);
    ENSURE_CLOSE(s.reaction_moment, -s.root_moment, 0.0);
    TEST_EXIT();
}
