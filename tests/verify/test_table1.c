/* Paper Table 1: tip displacement of the cantilever (proposed element, default settings) for
   1..1024 elements, to the 12 printed decimals; and the convergence order (Fig. 5). */
#include <math.h>
#include <stdio.h>

#include "reference/elastica.h"
#include "solve_scene.h"
#include "test_macros.h"

/* Gerstmayr & Irschik 2008, Table 1: elements, u_x (shortening), u_y (downward deflection). */
static const double k_table1[][3] = {
    {1, 0.362244729891, 0.994144758725},   {2, 0.488926308341, 1.175222865055},
    {4, 0.507428715119, 1.205533702233},   {8, 0.508509236497, 1.207197756020},
    {16, 0.508536579844, 1.207238894935},  {32, 0.508537277691, 1.207239826397},
    {64, 0.508537302970, 1.207239853336},  {128, 0.508537304246, 1.207239854483},
    {256, 0.508537304321, 1.207239854546}, {512, 0.508537304326, 1.207239854550},
    {1024, 0.508537304326, 1.207239854550},
};

int main(void)
{
    const int rows = (int)(sizeof k_table1 / sizeof k_table1[0]);
    double err_y[16];
    /* Reference: the extensible elastica (src/reference), not the table. */
    const double E = 2.07e11, b = 0.1, h = 0.1, L = 2.0, EI = E * b * h * h * h / 12.0;
    ancf_elastica_problem p = ancf_elastica_rect_problem(L, E, b, h, 0.0, -3.0 * EI / (L * L));
    ancf_elastica_solution ref;
    ENSURE(ancf_elastica_solve(&p, NULL, &ref) == ANCF_OK);
    for (int i = 0; i < rows; i++) {
        char ov[64];
        snprintf(ov, sizeof ov, "beam.elements=%d", (int)k_table1[i][0]);
        const char *ovs[1] = {ov};
        solved_scene s;
        ENSURE(solve_scene("cantilever-tip-load.json", ovs, 1, &s));
        const ancf_sample e = solved_scene_end(&s);
        const double ux = -e.ux, uy = -e.uy;
        /* 12 printed decimals: |diff| <= 2e-12 up to 256 elements; 1e-11 beyond, where the
           round-off of the double-precision solution starts to show. */
        const double tol = k_table1[i][0] <= 256 ? 2e-12 : 1e-11;
        printf("%5d elements: u_x %.15f (table %.12f, diff %+.2e)  u_y %.15f (table %.12f, diff %+.2e)  %d steps %d its\n",
               (int)k_table1[i][0], ux, k_table1[i][1], ux - k_table1[i][1], uy, k_table1[i][2], uy - k_table1[i][2],
               s.res.load_steps, s.res.iterations);
        ENSURE_CLOSE(ux, k_table1[i][1], tol);
        ENSURE_CLOSE(uy, k_table1[i][2], tol);
        err_y[i] = fabs(uy - (-ref.tip_displacement[1]));
        solved_scene_free(&s);
    }
    /* Fig. 5: the order of convergence of the tip displacement is at least 4. Observed order
       between successive meshes 4..64 elements (beyond, the error nears round-off). */
    for (int i = 2; i + 1 < rows && k_table1[i + 1][0] <= 64; i++) {
        const double order = log2(err_y[i] / err_y[i + 1]);
        printf("order u_y %4d -> %4d elements: %.2f\n", (int)k_table1[i][0], (int)k_table1[i + 1][0], order);
        ENSURE(order >= 4.0);
    }
    TEST_EXIT();
}
