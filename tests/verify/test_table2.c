/* Paper Table 2: converged tip displacement (512 elements) of the Berzeri-Shabana and
   St. Venant-Kirchhoff formulations. */
#include <math.h>
#include <stdio.h>

#include "reference/elastica.h"
#include "solve_scene.h"
#include "test_macros.h"

static int tip(const char *const *ov, int n, double *ux, double *uy)
{
    solved_scene s;
    const int ok = solve_scene("cantilever-tip-load.json", ov, n, &s);
    const ancf_sample e = solved_scene_end(&s);
    *ux = -e.ux;
    *uy = -e.uy;
    solved_scene_free(&s);
    return ok;
}

int main(void)
{
    double ux, uy;
    /* Berzeri-Shabana row (Green strain + geometric curvature, Eq. 16-18): 10 printed decimals */
    {
        const char *ov[] = {"beam.elements=512", "beam.formulation=berzeri-shabana"};
        ENSURE(tip(ov, 2, &ux, &uy));
        printf("berzeri-shabana 512: u_x %.12f (table 0.5089228704)  u_y %.12f (table 1.2083981311)\n", ux, uy);
        ENSURE_CLOSE(ux, 0.5089228704, 1e-10);
        ENSURE_CLOSE(uy, 1.2083981311, 1e-10);
    }
    /* The mixed parts are selectable separately: Green + material K is not the same element. */
    {
        const char *ov[] = {"beam.elements=64", "beam.formulation=proposed", "beam.strain.axial=green"};
        double gx, gy;
        ENSURE(tip(ov, 3, &gx, &gy));
        ENSURE(fabs(gx - 0.508537302970) > 1e-9);
    }
    /* St. Venant-Kirchhoff (Eq. 83 exactly). The table's row (0.5085521768, 1.2073298486)
       is NOT reproduced (see README, verification): Eq. 83's coupling term 3/2 EI K^2 in the
       normal force (Eq. 79) shifts the centreline strain by about 3/2 (EI/EA) K^2 ~ 1.5e-3
       near the clamp, which changes u_x by ~1e-3, not 1.5e-5. What the test asserts is the
       physics the paper states: the SVK-elastica difference vanishes like H^2. */
    double d01[2], d001[2];
    for (int k = 0; k < 2; k++) {
        const double E = 2.07e11, b = 0.1, H = k == 0 ? 0.1 : 0.01, L = 2.0;
        const double EI = E * b * H * H * H / 12.0;
        char oh[64], of[96];
        snprintf(oh, sizeof oh, "beam.section.height=%.17g", H);
        snprintf(of, sizeof of, "loads[0].value=[0, %.17g]", -3.0 * EI / (L * L));
        const char *ov[] = {"beam.elements=512", "beam.formulation=st-venant-kirchhoff", oh, of};
        ENSURE(tip(ov, 4, &ux, &uy));
        ancf_elastica_problem p = ancf_elastica_rect_problem(L, E, b, H, 0.0, -3.0 * EI / (L * L));
        ancf_elastica_solution ref;
        ENSURE(ancf_elastica_solve(&p, NULL, &ref) == ANCF_OK);
        double *d = k == 0 ? d01 : d001;
        d[0] = ux - (-ref.tip_displacement[0]);
        d[1] = uy - (-ref.tip_displacement[1]);
        printf("st-venant-kirchhoff 512, H = %g: u_x %.10f  u_y %.10f  (minus elastica: %+.3e %+.3e)\n", H, ux, uy,
               d[0], d[1]);
    }
    /* H -> H/10 divides the difference by 100 (H^2 scaling) to within 5 %. */
    ENSURE(fabs(d01[0] / d001[0] / 100.0 - 1.0) < 0.05);
    ENSURE(fabs(d01[1] / d001[1] / 100.0 - 1.0) < 0.05);
    TEST_EXIT();
}
