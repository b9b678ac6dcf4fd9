/* Straight beams against Euler-Bernoulli: cantilever and free-free frequencies, pre-stressed
   cantilever vs the analytic beam-column, linearised buckling vs the Euler load, and the
   lowest tangent eigenvalues along the load path. Scene: scenes/column-buckling.json. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/alloc.h"
#include "eigen_util.h"
#include "reference/euler_bernoulli.h"
#include "solve/statics.h"
#include "test_macros.h"

/* scenes/column-buckling.json: L = 2, EI = 1e4, EA = 2.5e9, rhoA = 10, 64 elements */
static const double L = 2.0, EI = 1e4, EA = 2.5e9, RHOA = 10.0;
static const double PI = 3.14159265358979323846;

static double w_unit(void) { return sqrt(EI / (RHOA * L * L * L * L)); } /* omega = W * w_unit */
static double euler_load(void) { return PI * PI * EI / (4 * L * L); }

static ancf_model *column(const char *const *ov, int n) { return eigen_load("column-buckling.json", NULL, ov, n); }

/* Frequencies of the free-vibration problem about the reference. */
static int vibration(const char *const *ov, int n, ancf_modal_result *r)
{
    ancf_model *m = column(ov, n);
    if (!m) return 0;
    ancf_modal_options o;
    eigen_options(m, &o);
    const ancf_status st = ancf_modal_solve(m, NULL, 0.0, &o, r);
    ancf_model_free(m);
    return st == ANCF_OK;
}

static void check_roots(void)
{
    /* the reference module against the values the issue quotes (to their 4-5 digits) */
    const double cant[3] = {1.8751, 4.6941, 7.8548}, ff[2] = {4.7300, 7.8532};
    for (int k = 0; k < 3; k++) ENSURE_CLOSE(ancf_eb_cantilever_root(k + 1), cant[k], 5e-5);
    for (int k = 0; k < 2; k++) ENSURE_CLOSE(ancf_eb_free_free_root(k + 1), ff[k], 5e-5);
    /* and the roots satisfy their equations to rounding */
    for (int k = 1; k <= 3; k++) {
        const double x = ancf_eb_cantilever_root(k), y = ancf_eb_free_free_root(k);
        ENSURE_SMALL((cos(x) * cosh(x) + 1) / cosh(x), 1e-14);
        ENSURE_SMALL((cos(y) * cosh(y) - 1) / cosh(y), 1e-14);
    }
    /* the beam-column reference reduces to the cantilever root without load */
    ENSURE_CLOSE(ancf_eb_beam_column_cantilever(0.0, 1), pow(ancf_eb_cantilever_root(1), 2), 1e-13);
    ENSURE_CLOSE(ancf_eb_beam_column_cantilever(0.0, 2), pow(ancf_eb_cantilever_root(2), 2), 1e-12);
}

/* Cantilever (3 modes) and free-free (2 modes) at 64 elements: within 1e-6 relative of the
   Euler-Bernoulli values. The ANCF element has the consistent translational mass and no
   shear or rotary inertia, so it converges to Euler-Bernoulli (like h^4 for cubic Hermite:
   measured 5.6e-10, 2.0e-8, 1.6e-7 for the cantilever's first three). Axial modes are far
   above (first at omega = 12418 rad/s vs 488 for the third bending mode). */
static void check_euler_bernoulli(const char *solver)
{
    char so[64];
    snprintf(so, sizeof so, "study.solver=%s", solver);
    const char *cant_ov[1] = {so};
    ancf_modal_result r;
    if (!vibration(cant_ov, 1, &r)) {
        ENSURE(0);
        return;
    }
    ENSURE(r.n_rigid == 0);
    ENSURE(r.n_modes >= 3);
    for (int k = 0; k < 3 && k < r.n_modes; k++) {
        const double ref = pow(ancf_eb_cantilever_root(k + 1), 2) * w_unit();
        const double w = sqrt(r.modes[k].omega2);
        printf("cantilever (%s) mode %d: omega %.12g  Euler-Bernoulli %.12g  rel %.2e\n", solver, k + 1, w, ref,
               w / ref - 1);
        ENSURE_SMALL(w / ref - 1, 1e-6);
        ENSURE(r.modes[k].multiplicity == 1);
    }
    ancf_modal_result_free(&r);

    const char *ff_ov[3] = {so, "supports=[]", "study={\"type\": \"eigen\", \"modes\": 3}"};
    if (!vibration(ff_ov, 3, &r)) {
        ENSURE(0);
        return;
    }
    printf("free-free (%s): %d rigid-body modes\n", solver, r.n_rigid);
    ENSURE(r.n_rigid == 3);
    for (int k = 0; k < 2 && k < r.n_modes; k++) {
        const double ref = pow(ancf_eb_free_free_root(k + 1), 2) * w_unit();
        const double w = sqrt(r.modes[k].omega2);
        printf("free-free (%s) mode %d: omega %.12g  Euler-Bernoulli %.12g  rel %.2e\n", solver, k + 1, w, ref,
               w / ref - 1);
        ENSURE_SMALL(w / ref - 1, 1e-6);
    }
    ancf_modal_result_free(&r);
}

/* Vibration about the compressed static state, load alpha P_E. The reference is the
   inextensible beam-column (EI w'''' + P w'' + rhoA w_tt = 0). The extensible column's
   critical load is P_E (1 + P_E / EA) (linearising EI theta'' = -P (1 - P/EA) theta), so
   omega^2 ~ omega_0^2 (1 - alpha / (1 + P_E/EA)) differs by ~alpha/(1 - alpha) P_E/EA
   relative, half that in omega (measured: 1.23e-4 at alpha = 0.99, 1.23e-3 at 0.999). The
   tolerance allows twice that plus the 1e-6 of the discretisation. */
static double prestress_tol(double alpha) { return 1e-6 + alpha / (1 - alpha) * euler_load() / EA; }

static void check_prestress(void)
{
    const double alphas[6] = {0.0, 0.25, 0.5, 0.9, 0.99, 0.999};
    double prev = INFINITY, w0 = 0.0;
    for (int i = 0; i < 6; i++) {
        char load[128];
        snprintf(load, sizeof load, "loads[0].value=[%.17g, 0]", -alphas[i] * euler_load());
        const char *ov[2] = {load, "study.about=static"};
        ancf_model *m = column(ov, 2);
        if (!m) {
            ENSURE(0);
            continue;
        }
        ancf_modal_options o;
        eigen_options(m, &o);
        ancf_modal_result r;
        const ancf_status st = eigen_about_static(m, &o, &r);
        ENSURE(st == ANCF_OK);
        if (st == ANCF_OK) {
            const double w = sqrt(r.modes[0].omega2);
            const double ref = ancf_eb_beam_column_cantilever(alphas[i] * PI * PI / 4, 1) * w_unit();
            if (i == 0) w0 = w;
            printf("pre-stress P = %.3f P_E: omega_1 %.10g  beam-column %.10g  rel %.2e (tol %.2e)  omega/omega_0 %.5f\n",
                   alphas[i], w, ref, w / ref - 1, prestress_tol(alphas[i]), w / w0);
            ENSURE_SMALL(w / ref - 1, prestress_tol(alphas[i]));
            ENSURE(w < prev); /* drops monotonically */
            prev = w;
            ancf_modal_result_free(&r);
        }
        ancf_model_free(m);
    }
    /* toward zero at the Euler load: omega(0.999 P_E) / omega(0) = 0.03295 for the exact beam-column */
    ENSURE(prev / w0 < 0.04);
}

/* Linearised buckling of the scene (its load is the Euler load, so the load factor should be
   1). The linearised eigenvalue differs from the Euler load by O(P_E / EA) (measured
   2 P_E / EA = 4.9e-6 for the first mode, 2 (2k-1)^2 P_E / EA for the k-th): the issue's
   1e-5 for EA L^2 / EI = 1e6, and 1e-6 at 1e8 where P_E / EA is 100 times smaller. */
static void check_buckling(const char *solver, double ea_scale)
{
    char so[64], sec[128];
    snprintf(so, sizeof so, "study.solver=%s", solver);
    snprintf(sec, sizeof sec, "beam.section={\"EA\": %.17g, \"EI\": 1e4, \"rhoA\": 10}", EA * ea_scale);
    const char *ov[2] = {so, sec};
    ancf_model *m = column(ov, 2);
    if (!m) {
        ENSURE(0);
        return;
    }
    ancf_modal_options o;
    eigen_options(m, &o);
    ancf_buckling_result b;
    const ancf_status st = ancf_modal_buckling(m, 3, &o.eig, &b);
    ENSURE(st == ANCF_OK);
    ENSURE(b.n == 3);
    const double pe_ea = euler_load() / (EA * ea_scale);
    for (int k = 0; k < b.n; k++) {
        const double ratio = b.load_factors[k] / ((2 * k + 1) * (2 * k + 1));
        const double tol = k == 0 ? (ea_scale > 1 ? 1e-6 : 1e-5) : 1e-6 + 4.0 * (2 * k + 1) * (2 * k + 1) * pe_ea;
        printf("buckling (%s, EA L^2/EI = %.0e) mode %d: load factor %.12g = %.10f (2k-1)^2 P_E  (tol %.1e, fd step %.3g)\n",
               b.used == ANCF_EIGEN_DENSE ? "dense" : "sparse", EA * ea_scale * L * L / EI, k + 1, b.load_factors[k],
               ratio, tol, b.fd_step);
        ENSURE_SMALL(ratio - 1, tol);
    }
    ancf_buckling_result_free(&b);

    /* tension: no positive buckling load factor */
    char tension[128];
    snprintf(tension, sizeof tension, "loads[0].value=[%.17g, 0]", euler_load());
    const char *ov2[3] = {so, sec, tension};
    ancf_model *mt = column(ov2, 3);
    if (mt) {
        ENSURE(ancf_modal_buckling(mt, 3, &o.eig, &b) == ANCF_OK);
        ENSURE(b.n == 0);
        ancf_buckling_result_free(&b);
        ancf_model_free(mt);
    }
    ancf_model_free(m);
}

/* Lowest vibration eigenvalue of K_T along the load path 0 .. 0.95 P_E (10 steps) against the
   beam-column, and the critical load factor extrapolated from the last two states against the
   same extrapolation of the analytic curve (the extrapolation's own error, 0.07 % here since
   omega^2(P) is slightly curved, cancels). Then past the Euler load, on the straight (now
   unstable) equilibrium: the lowest eigenvalue changes sign between 0.96 and 1.08, and the
   interpolated zero lies within 1e-3 of the Euler load. */
static void check_load_path(void)
{
    ancf_model *m = column(NULL, 0);
    if (!m) {
        ENSURE(0);
        return;
    }
    ancf_newton nw;
    ENSURE(ancf_newton_init(&nw, m, NULL) == ANCF_OK);
    double *u = ancf_calloc((size_t)m->neq + 1, sizeof *u);
    ancf_load_path_options po;
    memset(&po, 0, sizeof po);
    po.steps = m->def.study.eigen.path_steps;
    po.max_load_factor = m->def.study.eigen.path_max_load_factor;
    po.modes = 2;
    ancf_static_options_from_def(&m->def.study, &po.statics);
    eigen_options(m, &po.modal);
    ancf_load_path_result p;
    ENSURE(ancf_modal_load_path(&nw, &po, u, &p) == ANCF_OK);
    ENSURE(p.status == ANCF_OK && p.n_states == 11);
    const double wu2 = w_unit() * w_unit();
    double wa = 0, wb = 0, la = 0, lb = 0;
    for (int i = 0; i < p.n_states; i++) {
        const double a = p.load_factor[i];
        const double W = ancf_eb_beam_column_cantilever(a * PI * PI / 4, 1);
        const double ref = W * W * wu2;
        const double got = p.lowest[(size_t)i * (size_t)p.modes];
        ENSURE_SMALL(got / ref - 1, 2 * prestress_tol(a));
        wa = wb, la = lb;
        wb = ref, lb = a;
    }
    const double expect = lb + (lb - la) * wb / (wa - wb);
    printf("load path: critical load factor extrapolated %.8f, from the analytic curve %.8f\n",
           p.critical_load_factor, expect);
    ENSURE(!p.crossed);
    ENSURE_SMALL(p.critical_load_factor / expect - 1, 1e-4);
    ENSURE_SMALL(p.critical_load_factor - 1, 0.01);
    ancf_load_path_result_free(&p);

    po.steps = 10;
    po.max_load_factor = 1.2; /* states 0.12 .. 1.2: none at the (nearly singular) Euler load itself */
    memset(u, 0, (size_t)m->neq * sizeof *u);
    ENSURE(ancf_modal_load_path(&nw, &po, u, &p) == ANCF_OK);
    printf("load path past the Euler load: %d states, crossed %d, critical %.8f, lowest at the last: %.4g\n", p.n_states,
           p.crossed, p.critical_load_factor, p.n_states ? p.lowest[(size_t)(p.n_states - 1) * (size_t)p.modes] : 0.0);
    ENSURE(p.n_states == 11 && p.crossed);
    ENSURE_SMALL(p.critical_load_factor - 1, 1e-3);
    ancf_load_path_result_free(&p);
    ancf_free(u);
    ancf_newton_free(&nw);
    ancf_model_free(m);
}

int main(void)
{
    check_roots();
    check_euler_bernoulli("dense");
    check_euler_bernoulli("sparse");
    check_prestress();
    check_buckling("dense", 1.0);
    check_buckling("sparse", 1.0);
    check_buckling("sparse", 100.0);
    check_load_path();
    TEST_EXIT();
}
