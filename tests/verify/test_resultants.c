/* Figs. 6-7: normal force and bending moment along the converged cantilever. The proposed
   element's N(x) = EA eps0 and M(x) = EI K agree with the extensible elastica; the
   Berzeri-Shabana N(x) = EA eps_Green is off by about EI kappa^2 (Eq. 72), at any mesh. */
#include <math.h>
#include <stdio.h>

#include "core/alloc.h"
#include "reference/elastica.h"
#include "solve_scene.h"
#include "test_macros.h"

#define NS 101

int main(void)
{
    const double E = 2.07e11, b = 0.1, h = 0.1, L = 2.0, EI = E * b * h * h * h / 12.0;
    ancf_elastica_problem p = ancf_elastica_rect_problem(L, E, b, h, 0.0, -3.0 * EI / (L * L));
    ancf_elastica_solution ref;
    ENSURE(ancf_elastica_solve(&p, NULL, &ref) == ANCF_OK);
    ancf_elastica_point el[NS];
    ENSURE(ancf_elastica_sample_uniform(&ref, NS, el) == ANCF_OK);
    double nmax = 0, mmax = 0;
    for (int i = 0; i < NS; i++) {
        nmax = fmax(nmax, fabs(el[i].N));
        mmax = fmax(mmax, fabs(el[i].M));
    }

    /* Proposed, 1024 elements. Resultants are compared where a cubic Hermite element reports
       them best, at the 2-point Gauss (Barlow) points of every element, to 1e-6 of max |N| and
       max |M|; at arbitrary points (101 equally spaced, including the clamp) to 1e-5. */
    {
        const char *ov[] = {"beam.elements=1024"};
        solved_scene s;
        ENSURE(solve_scene("cantilever-tip-load.json", ov, 1, &s));
        const int ne = s.model->n_elements, np = 2 * ne;
        double *xs = ancf_malloc((size_t)np * sizeof *xs);
        ancf_sample *fe = ancf_malloc((size_t)np * sizeof *fe);
        ancf_elastica_point *ep = ancf_malloc((size_t)np * sizeof *ep);
        for (int e = 0; e < ne; e++)
            for (int k = 0; k < 2; k++) {
                const double Le = s.model->refs[e].L;
                const double xi = (k ? 1.0 : -1.0) / sqrt(3.0);
                ancf_sample_element(s.model, s.q, e, 0.5 * Le * (xi + 1.0), &fe[2 * e + k]);
                xs[2 * e + k] = fe[2 * e + k].s;
            }
        ENSURE(ancf_elastica_sample(&ref, xs, (size_t)np, ep) == ANCF_OK);
        double en = 0, em = 0;
        for (int i = 0; i < np; i++) {
            en = fmax(en, fabs(fe[i].N - ep[i].N) / nmax);
            em = fmax(em, fabs(fe[i].M - ep[i].M) / mmax);
        }
        printf("proposed 1024 elements, Barlow points: max |N - N_el| / max|N| = %.3e, "
               "max |M - M_el| / max|M| = %.3e\n", en, em);
        ENSURE_SMALL(en, 1e-6);
        ENSURE_SMALL(em, 1e-6);
        ancf_sample us[NS];
        ancf_sample_uniform(s.model, s.q, NS, us);
        en = em = 0;
        for (int i = 0; i < NS; i++) {
            en = fmax(en, fabs(us[i].N - el[i].N) / nmax);
            em = fmax(em, fabs(us[i].M - el[i].M) / mmax);
        }
        printf("proposed 1024 elements, %d equally spaced points: N error %.3e, M error %.3e\n", NS, en, em);
        ENSURE_SMALL(en, 1e-5);
        ENSURE_SMALL(em, 1e-5);
        ancf_free(xs);
        ancf_free(fe);
        ancf_free(ep);
        solved_scene_free(&s);
    }

    /* Berzeri-Shabana (Green strain, geometric curvature): N error ~ EI kappa^2 (Eq. 72),
       independent of the mesh; M stays close (Fig. 7). */
    const int meshes[2] = {64, 256};
    for (int k = 0; k < 2; k++) {
        char o1[64];
        snprintf(o1, sizeof o1, "beam.elements=%d", meshes[k]);
        const char *ov[] = {o1, "beam.formulation=berzeri-shabana"};
        solved_scene s;
        ENSURE(solve_scene("cantilever-tip-load.json", ov, 2, &s));
        ancf_sample fe[NS];
        ancf_sample_uniform(s.model, s.q, NS, fe);
        double worst = 0, peak_err = 0, peak_eik2 = 0, em = 0;
        for (int i = 0; i < NS; i++) {
            const double eik2 = EI * fe[i].curvature * fe[i].curvature;
            const double err = fe[i].N - el[i].N;
            peak_err = fmax(peak_err, fabs(err));
            peak_eik2 = fmax(peak_eik2, eik2);
            worst = fmax(worst, fabs(err - eik2));
            em = fmax(em, fabs(fe[i].M - el[i].M) / mmax);
        }
        printf("berzeri-shabana %d elements: max |N - N_el| = %.4g N, max EI kappa^2 = %.4g N, "
               "max |N - N_el - EI kappa^2| = %.3g N (%.2f%%), M error %.2e of max|M|\n",
               meshes[k], peak_err, peak_eik2, worst, 100 * worst / peak_eik2, em);
        /* Eq. 72 is a first-order estimate: it must explain the error to within 5 % of its peak,
           and the error itself is large: more than half of max EI kappa^2 (over 1e5 N here). */
        ENSURE(worst <= 0.05 * peak_eik2);
        ENSURE(peak_err >= 0.5 * peak_eik2);
        ENSURE(em <= 2e-3);
        solved_scene_free(&s);
    }
    TEST_EXIT();
}
