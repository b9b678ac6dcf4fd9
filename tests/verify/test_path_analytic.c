/* Path following against closed forms: a cantilever rolled up by an end moment (arc length
   and displacement control; tip at x = (EI/M) sin(ML/EI), y = (EI/M)(1 - cos(ML/EI))), and
   the bifurcation of a straight extensible column under an axial end load. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "path_scene.h"
#include "test_macros.h"

static const double PI = 3.14159265358979323846;
/* scenes/cantilever-tip-load.json: L = 2, E = 2.07e11, b = h = 0.1 */
static const double L = 2.0, EI = 2.07e11 * 1e-4 / 12.0, EA = 2.07e11 * 1e-2;

/* Rolled-up beam: worst tip error over the path points (relative to L) for n elements. */
static double rolled_up(int n, const char *study, int *points)
{
    char oe[64], ol[128];
    snprintf(oe, sizeof oe, "beam.elements=%d", n);
    /* M at load factor 1 rolls the beam into a full circle: M L / EI = 2 pi */
    snprintf(ol, sizeof ol, "loads=[{\"type\": \"torque\", \"at\": \"end\", \"value\": %.17g}]", 2.0 * PI * EI / L);
    const char *ov[] = {oe, ol, study};
    path_scene s;
    double worst = NAN;
    *points = 0;
    if (path_scene_run("cantilever-tip-load.json", ov, 3, &s) && s.status == ANCF_OK) {
        worst = 0.0;
        for (int i = 1; i < s.res.n_points; i++) {
            const ancf_path_point *p = &s.res.points[i];
            const double Mi = p->lambda * 2.0 * PI * EI / L, a = Mi * L / EI;
            const double x = (EI / Mi) * sin(a), y = (EI / Mi) * (1.0 - cos(a));
            worst = fmax(worst, hypot(L + p->disp[0] - x, p->disp[1] - y) / L);
        }
        *points = s.res.n_points;
        printf("rolled up, %2d elements, %s: %d path points, last load factor %.12g, worst tip error %.3e L, "
               "%d iterations\n",
               n, strstr(study, "displacement") ? "displacement control" : "arc length", s.res.n_points,
               s.res.points[s.res.n_points - 1].lambda, worst, s.res.iterations);
    }
    path_scene_free(&s);
    return worst;
}

/* Displacement control on the tip's y: y / L = (1 - cos(phi)) / phi with phi = M L / EI,
   increasing for phi up to 2.33 (y / L = 0.7246), so each point's load factor must be
   phi / (2 pi) for the phi solving that. (The tip's x cannot be controlled from the
   reference: dx/dM = 0 there.) */
static double rolled_up_inverse(int n)
{
    char oe[64], ol[128];
    snprintf(oe, sizeof oe, "beam.elements=%d", n);
    snprintf(ol, sizeof ol, "loads=[{\"type\": \"torque\", \"at\": \"end\", \"value\": %.17g}]", 2.0 * PI * EI / L);
    const char *ov[] = {oe, ol,
                        "study={\"type\": \"path\", \"method\": \"displacement\", \"control\": {\"at\": \"end\", "
                        "\"component\": \"y\"}, \"step\": 0.1, \"max_step_ratio\": 1.5, \"max_displacement\": 1.35, \"max_steps\": 100}"};
    path_scene s;
    double worst = NAN;
    if (path_scene_run("cantilever-tip-load.json", ov, 3, &s) && s.status == ANCF_OK) {
        worst = 0.0;
        for (int i = 1; i < s.res.n_points; i++) {
            const ancf_path_point *p = &s.res.points[i];
            const double target = p->disp[1] / L; /* (1 - cos(phi)) / phi, increasing on (0, 2.33] */
            double lo = 1e-12, hi = 2.33;
            for (int k = 0; k < 200; k++) {
                const double mid = 0.5 * (lo + hi);
                if ((1.0 - cos(mid)) / mid < target) lo = mid;
                else hi = mid;
            }
            worst = fmax(worst, fabs(p->lambda - 0.5 * (lo + hi) / (2.0 * PI)));
        }
        const double ylast = s.res.points[s.res.n_points - 1].disp[1];
        ENSURE(ylast >= 1.35 && ylast < 0.7246 * L); /* stopped past max_displacement, before the top */
        printf("rolled up, %2d elements, displacement control of the tip y to %.4f m: %d points, worst load "
               "factor error %.3e, %d iterations\n",
               n, ylast, s.res.n_points, worst, s.res.iterations);
    }
    path_scene_free(&s);
    return worst;
}

int main(void)
{
    /* Arc length to load factor 1 (the full circle), both constraints. Error of the cubic
       Hermite interpolation of a circle: O(h^4), so 8 -> 16 elements divides it by ~16. */
    static const char arc[] = "study={\"type\": \"path\", \"max_load_factor\": 1, \"step\": 0.1, \"max_steps\": 200}";
    static const char sph[] = "study={\"type\": \"path\", \"constraint\": \"spherical\", \"max_load_factor\": 1, "
                              "\"step\": 0.1, \"max_steps\": 200}";
    int pts16, pts32, pts_s;
    const double e16 = rolled_up(16, arc, &pts16), e32 = rolled_up(32, arc, &pts32);
    const double e32s = rolled_up(32, sph, &pts_s);
    printf("rolled up: convergence ratio 16 -> 32 elements %.2f (order %.2f)\n", e16 / e32, log2(e16 / e32));
    ENSURE(pts32 >= 5);
    ENSURE(e32 < 1e-5);           /* the interpolation error of a circle at h = L / 32 */
    ENSURE(log2(e16 / e32) > 3.5); /* fourth order */
    ENSURE(e32s < 1e-5);
    /* displacement control: load factor error of the same discretisation order */
    const double d32 = rolled_up_inverse(32);
    ENSURE(d32 < 1e-5);

    /* Straight cantilever column, axial end load P (loads[0] = [-1e6, 0] scaled by lambda).
       Stretch s = 1 - P / EA (Biot strain, N = -P), and the second variation of
       EA/2 (s-1)^2 + EI/2 theta'^2 + P s cos(theta) about theta = 0 vanishes for
       EI theta'' + P s theta = 0, theta(0) = theta'(L) = 0: P (1 - P/EA) = pi^2 EI / (4 L^2). */
    {
        const double Pe = PI * PI * EI / (4.0 * L * L);
        const double Pcr = 0.5 * EA * (1.0 - sqrt(1.0 - 4.0 * Pe / EA));
        const char *ov[] = {"beam.elements=16", "loads=[{\"type\": \"force\", \"at\": \"end\", \"value\": [-1e6, 0]}]",
                            "study={\"type\": \"path\", \"step\": 0.2, \"max_load_factor\": 2, \"stop_after_critical\": 1}"};
        path_scene s;
        ENSURE(path_scene_run("cantilever-tip-load.json", ov, 3, &s));
        ENSURE(s.status == ANCF_OK);
        ENSURE(s.res.n_critical == 1);
        if (s.res.n_critical == 1) {
            const ancf_critical_point *c = &s.res.critical[0];
            const double P = c->lambda * 1e6;
            printf("column: %s at P = %.9g N (refined %d), analytic %.9g N (inextensible %.9g), relative %.2e\n",
                   c->kind == ANCF_CRITICAL_BIFURCATION ? "bifurcation" : "limit point", P, c->refined, Pcr, Pe,
                   P / Pcr - 1.0);
            ENSURE(c->kind == ANCF_CRITICAL_BIFURCATION);
            ENSURE(c->negative_before == 0 && c->negative_after == 1);
            ENSURE(fabs(P / Pcr - 1.0) < 1e-6);
            ENSURE(fabs(P / Pe - 1.0) > 1e-4); /* the extensibility shift is resolved */
        }
        path_scene_free(&s);
    }
    /* Past the bifurcation the path stays on the straight branch with the load still rising:
       the orientation follows the secant (a det-sign rule would turn back here, as det K
       changes sign) up to load factor 2. */
    {
        const char *ov[] = {"beam.elements=16", "loads=[{\"type\": \"force\", \"at\": \"end\", \"value\": [-1e6, 0]}]",
                            "study={\"type\": \"path\", \"step\": 0.2, \"max_load_factor\": 2}"};
        path_scene s;
        ENSURE(path_scene_run("cantilever-tip-load.json", ov, 3, &s));
        ENSURE(s.status == ANCF_OK && strcmp(s.res.stop_reason, "max_load_factor") == 0);
        ENSURE(s.res.n_critical == 1);
        for (int i = 1; i < s.res.n_points; i++) ENSURE(s.res.points[i].lambda > s.res.points[i - 1].lambda);
        ENSURE(s.res.points[s.res.n_points - 1].lambda == 2.0);
        ENSURE(s.res.points[s.res.n_points - 1].negative == 1);
        path_scene_free(&s);
    }
    TEST_EXIT();
}
