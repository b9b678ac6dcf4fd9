/* Paper Sec. 4.4, Table 3 and Figs. 14-15: critical (limit) load of the 215 degree arch for
   32..256 elements, both formulations, EA = 1e5, and the traced snap-through path with three
   equilibria at F = 400 N. */
#include <math.h>
#include <stdio.h>

#include "path_scene.h"
#include "test_macros.h"

/* First critical point of the arch path: returns its load (N), or NAN. */
static double critical_load(int elements, const char *formulation, const char *EA, int *kind)
{
    char oe[64], of[96], oa[64];
    snprintf(oe, sizeof oe, "beam.elements=%d", elements);
    snprintf(of, sizeof of, "beam.formulation=%s", formulation);
    snprintf(oa, sizeof oa, "beam.section.EA=%s", EA);
    const char *ov[] = {oe, of, oa, "study.stop_after_critical=1", "study.report_loads=[]"};
    path_scene s;
    double F = NAN;
    if (path_scene_run("arch-215.json", ov, 5, &s) && s.status == ANCF_OK && s.res.n_critical >= 1) {
        const ancf_critical_point *c = &s.res.critical[0];
        F = fabs(c->lambda) * s.ref;
        *kind = (int)c->kind;
        printf("%-16s %4d elements, EA %-4s: critical load %.6f N (%s, %s), %d steps, %d iterations, %.1f ms\n",
               formulation, elements, EA, F, c->kind == ANCF_CRITICAL_LIMIT ? "limit" : "bifurcation",
               c->refined ? "refined" : "NOT refined", s.res.steps, s.res.iterations, 1e3 * s.res.time_s);
        ENSURE(c->refined);
    }
    path_scene_free(&s);
    return F;
}

int main(void)
{
    /* Table 3 as printed (paper-tables.json); tolerance 0.01 N (the issue's). The right clamp
       fixes the whole slope vector (scenes/arch-215.json, "slope": "vector"). */
    static const struct {
        int n;
        double proposed, bs;
    } table3[] = {{32, 904.570, 904.548}, {64, 898.012, 897.989}, {128, 897.314, 897.290}, {256, 897.295, 897.272}};
    for (int i = 0; i < 4; i++) {
        int kind = -1;
        const double fp = critical_load(table3[i].n, "proposed", "1e8", &kind);
        ENSURE(kind == ANCF_CRITICAL_LIMIT);
        ENSURE_CLOSE(fp, table3[i].proposed, 0.01);
        const double fb = critical_load(table3[i].n, "berzeri-shabana", "1e8", &kind);
        ENSURE(kind == ANCF_CRITICAL_LIMIT);
        ENSURE_CLOSE(fb, table3[i].bs, 0.01);
    }
    /* EA = 1e5, 256 elements: the paper prints 883.9 (proposed, tolerance 0.1 N as in the
       issue) and 862.8 (Berzeri-Shabana). The refined limit point of Berzeri-Shabana is
       862.98, as the independent limit-point computation quoted in the issue; the paper raised
       the load until no equilibrium was found, which stops below the limit point (Newton's
       basin shrinks to nothing there). Asserted: 862.98 within 0.01 N. */
    {
        int kind = -1;
        const double fp = critical_load(256, "proposed", "1e5", &kind);
        ENSURE_CLOSE(fp, 883.9, 0.1);
        const double fb = critical_load(256, "berzeri-shabana", "1e5", &kind);
        printf("berzeri-shabana EA 1e5: %.3f N; paper 862.8 (%.2f N lower)\n", fb, fb - 862.8);
        ENSURE_CLOSE(fb, 862.98, 0.01);
    }
    /* Figs. 14-15: the shipped scene (64 elements) traces through the limit point, the
       snap-through and the re-stiffening; at F = 400 N it finds three equilibria: stable
       before buckling (no negative pivot), unstable on the descending branch (one), stable
       after the snap-through (none). */
    {
        path_scene s;
        ENSURE(path_scene_run("arch-215.json", NULL, 0, &s));
        ENSURE(s.status == ANCF_OK);
        printf("arch path (64 elements): %d points, %d critical points, %d equilibria at the reported loads, "
               "%d iterations, %.1f ms, stop: %s\n",
               s.res.n_points, s.res.n_critical, s.res.n_equilibria, s.res.iterations, 1e3 * s.res.time_s,
               s.res.stop_reason);
        ENSURE(s.res.n_critical >= 2);
        if (s.res.n_critical >= 2) {
            /* upper limit point then the lower one (the load turns back up) */
            ENSURE(s.res.critical[0].kind == ANCF_CRITICAL_LIMIT && s.res.critical[1].kind == ANCF_CRITICAL_LIMIT);
            ENSURE_CLOSE(fabs(s.res.critical[0].lambda) * s.ref, 898.012, 0.01);
            ENSURE(s.res.critical[1].lambda < s.res.critical[0].lambda);
        }
        int n400 = 0;
        double uy[8];
        int neg[8];
        for (int i = 0; i < s.res.n_equilibria; i++) {
            const ancf_path_equilibrium *e = &s.res.equilibria[i];
            printf("  F = %.6f N: apex displacement [%.6f, %.6f] m, negative pivots %d, residual %.2e N\n",
                   e->lambda * s.ref, e->disp[0], e->disp[1], e->negative, e->residual);
            if (fabs(e->lambda * s.ref - 400.0) < 1e-9 && n400 < 8) {
                uy[n400] = e->disp[1];
                neg[n400++] = e->negative;
                ENSURE(e->residual < 1e-6 * 400.0);
            }
        }
        ENSURE(n400 >= 3);
        for (int i = 1; i < n400; i++) ENSURE(uy[i] < uy[i - 1] - 1.0); /* distinct, further down */
        if (n400 >= 3) {
            ENSURE(neg[0] == 0);
            ENSURE(neg[1] == 1);
            ENSURE(neg[2] == 0);
        }
        path_scene_free(&s);
    }
    TEST_EXIT();
}
