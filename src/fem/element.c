/* Element kernel: Gauss quadrature of per-point energy densities psi(z), z = (r', r''),
   mapped to the 8 element coordinates by r' = S'_i q_i, r'' = S''_i q_i (Eq. 60). */
#include "fem/element.h"

#include <math.h>
#include <string.h>

#include "fem/quadrature.h"
#include "fem/shape.h"
#include "fem/strain.h"

/* The 10 node-coordinate pairs (a <= b) of the symmetric 4x4 block structure of K. */
static const int k_pa[10] = {0, 0, 0, 0, 1, 1, 1, 2, 2, 3};
static const int k_pb[10] = {0, 1, 2, 3, 1, 2, 3, 2, 3, 3};

static int fill_table(int n, ancf_quad_table *t)
{
    const double *xi, *wt;
    if (!ancf_gauss_rule(n, &xi, &wt)) return 0;
    t->n = n;
    for (int k = 0; k < n; k++) {
        t->u[k] = 0.5 * (xi[k] + 1.0);
        t->w[k] = 0.5 * wt[k];
        ancf_shape(1.0, t->u[k], NULL, t->d1[k], t->d2[k]);
    }
    return 1;
}

int ancf_element_params_init(ancf_element_params *p)
{
    return fill_table(p->form.quad_axial, &p->axial) && fill_table(p->form.quad_bending, &p->bending);
}

/* S', S'' at point k of table t for an element of length L (inverse powers il, il2). */
static inline void shape_at(const ancf_quad_table *t, int k, double il, double il2, double dS[4], double ddS[4])
{
    dS[0] = t->d1[k][0] * il;
    dS[1] = t->d1[k][1];
    dS[2] = t->d1[k][2] * il;
    dS[3] = t->d1[k][3];
    ddS[0] = t->d2[k][0] * il2;
    ddS[1] = t->d2[k][1] * il;
    ddS[2] = t->d2[k][2] * il2;
    ddS[3] = t->d2[k][3] * il;
}

static inline void combine(const double N[4], const double q[8], double out[2])
{
    out[0] = N[0] * q[0] + N[1] * q[2] + N[2] * q[4] + N[3] * q[6];
    out[1] = N[0] * q[1] + N[1] * q[3] + N[2] * q[5] + N[3] * q[7];
}

void ancf_element_ref_init(const ancf_element_params *p, double L, const double q0[8], ancf_element_ref *ref)
{
    double dS[4], ddS[4], z[4];
    ancf_axial_d2 E;
    ancf_bending_d2 B;
    memset(ref, 0, sizeof *ref);
    ref->L = L;
    const double il = 1.0 / L, il2 = il * il;
    for (int k = 0; k < p->axial.n; k++) {
        shape_at(&p->axial, k, il, il2, dS, ddS);
        combine(dS, q0, z);
        ancf_axial_eval(p->form.axial, z[0], z[1], &E);
        ref->eps_a[k] = E.v;
    }
    for (int k = 0; k < p->bending.n; k++) {
        shape_at(&p->bending, k, il, il2, dS, ddS);
        combine(dS, q0, z);
        combine(ddS, q0, z + 2);
        ancf_axial_eval(p->form.axial, z[0], z[1], &E);
        ref->eps_b[k] = E.v;
        ancf_bending_eval(p->form.bending, z, &B);
        ref->k_b[k] = B.v;
    }
}

/* St. Venant-Kirchhoff bending-point density (Eq. 83 integrated over the cross section):
   psi = EI (3 e + 1) k^2 / 2 + EI4 k^4 / 8, e = Green strain - ref, k = K - K0, whose
   derivative is Eq. 83's d psi = EI ((3e+1) k dk + 3/2 k^2 de) + EI4 k^3/2 dk. (The axial part
   EA e^2/2 is integrated at the axial points, like the decoupled forms.) Returns psi. */
static double svk_bending_point(const ancf_element_params *p, const ancf_axial_d2 *E, double e,
                                const ancf_bending_d2 *B, double k, double g[4], double H[4][4])
{
    const double EI = p->EI, EI4 = p->EI4;
    const double c = 3.0 * e + 1.0;
    const double ge = 1.5 * EI * k * k;                   /* d psi / d e */
    const double gk = EI * c * k + 0.5 * EI4 * k * k * k; /* d psi / d k */
    const double hek = 3.0 * EI * k;                      /* d2 psi / de dk (d2/de2 = 0) */
    const double hkk = EI * c + 1.5 * EI4 * k * k;
    const double Eg[4] = {E->g[0], E->g[1], 0.0, 0.0};
    for (int i = 0; i < 4; i++) {
        g[i] = ge * Eg[i] + gk * B->g[i];
        for (int j = 0; j < 4; j++)
            H[i][j] = gk * B->h[i][j] + hek * (Eg[i] * B->g[j] + B->g[i] * Eg[j]) + hkk * B->g[i] * B->g[j];
    }
    H[0][0] += ge * E->h[0];
    H[0][1] += ge * E->h[1];
    H[1][0] += ge * E->h[1];
    H[1][1] += ge * E->h[2];
    return 0.5 * EI * c * k * k + 0.125 * EI4 * k * k * k * k;
}

double ancf_element_internal(const ancf_element_params *p, const ancf_element_ref *ref, const double q[8],
                             double f[8], double K[64])
{
    const double L = ref->L, il = 1.0 / L, il2 = il * il;
    double dS[4], ddS[4], z[4];
    double Kb[10][4]; /* upper block pairs (a <= b), each 2x2 row-major */
    ancf_axial_d2 E;
    ancf_bending_d2 B;
    double U = 0.0;
    if (f) memset(f, 0, 8 * sizeof *f);
    if (K) memset(Kb, 0, sizeof Kb);

    /* Axial term: psi = EA (e - e_ref)^2 / 2 (Eq. 16, 53, first term of Eq. 83);
       g = EA e de, H = EA (de de^T + e d2e) on r' only, so K_(ab) = w S'_a S'_b H. */
    for (int k = 0; k < p->axial.n; k++) {
        const double w = L * p->axial.w[k];
        shape_at(&p->axial, k, il, il2, dS, ddS);
        combine(dS, q, z);
        ancf_axial_eval(p->form.axial, z[0], z[1], &E);
        const double e = E.v - ref->eps_a[k];
        const double Ne = p->EA * e;
        U += w * 0.5 * Ne * e;
        if (f) {
            const double g0 = w * Ne * E.g[0], g1 = w * Ne * E.g[1];
            for (int a = 0; a < 4; a++) {
                f[2 * a] += dS[a] * g0;
                f[2 * a + 1] += dS[a] * g1;
            }
        }
        if (K) {
            const double h00 = w * (p->EA * E.g[0] * E.g[0] + Ne * E.h[0]);
            const double h01 = w * (p->EA * E.g[0] * E.g[1] + Ne * E.h[1]);
            const double h11 = w * (p->EA * E.g[1] * E.g[1] + Ne * E.h[2]);
            for (int pr = 0; pr < 10; pr++) {
                const double s = dS[k_pa[pr]] * dS[k_pb[pr]];
                Kb[pr][0] += s * h00;
                Kb[pr][1] += s * h01;
                Kb[pr][2] += s * h01;
                Kb[pr][3] += s * h11;
            }
        }
    }

    /* Bending term: psi = EI (k - k_ref)^2 / 2 (Eq. 16, 53) or the SVK coupling (Eq. 83). */
    for (int k = 0; k < p->bending.n; k++) {
        const double w = L * p->bending.w[k];
        double g[4], H[4][4];
        shape_at(&p->bending, k, il, il2, dS, ddS);
        combine(dS, q, z);
        combine(ddS, q, z + 2);
        if (K || p->form.energy == ANCF_ENERGY_SVK) ancf_bending_eval(p->form.bending, z, &B);
        else ancf_bending_eval_grad(p->form.bending, z, &B); /* residual only: no Hessian */
        const double kb = B.v - ref->k_b[k];
        if (p->form.energy == ANCF_ENERGY_SVK) {
            ancf_axial_eval(p->form.axial, z[0], z[1], &E);
            U += w * svk_bending_point(p, &E, E.v - ref->eps_b[k], &B, kb, g, H);
        } else {
            const double Me = p->EI * kb;
            U += w * 0.5 * Me * kb;
            for (int i = 0; i < 4; i++) g[i] = Me * B.g[i];
            if (K)
                for (int i = 0; i < 4; i++)
                    for (int j = i; j < 4; j++) H[i][j] = H[j][i] = p->EI * B.g[i] * B.g[j] + Me * B.h[i][j];
        }
        if (f)
            for (int a = 0; a < 4; a++) {
                f[2 * a] += w * (dS[a] * g[0] + ddS[a] * g[2]);
                f[2 * a + 1] += w * (dS[a] * g[1] + ddS[a] * g[3]);
            }
        if (K) {
            /* T_a[i][c] = w (S'_a H[i][c] + S''_a H[2+i][c]); block (a,b) = T_a[.][0..1] S'_b + T_a[.][2..3] S''_b */
            double T[4][2][4];
            for (int a = 0; a < 4; a++)
                for (int i = 0; i < 2; i++)
                    for (int c = 0; c < 4; c++) T[a][i][c] = w * (dS[a] * H[i][c] + ddS[a] * H[2 + i][c]);
            for (int pr = 0; pr < 10; pr++) {
                const int a = k_pa[pr], b = k_pb[pr];
                for (int i = 0; i < 2; i++)
                    for (int j = 0; j < 2; j++) Kb[pr][2 * i + j] += T[a][i][j] * dS[b] + T[a][i][2 + j] * ddS[b];
            }
        }
    }
    if (K) {
        for (int pr = 0; pr < 10; pr++) {
            const int a = k_pa[pr], b = k_pb[pr];
            for (int i = 0; i < 2; i++)
                for (int j = 0; j < 2; j++) {
                    /* diagonal blocks: use the upper entry for both (i, j) and (j, i) */
                    const double v = (a == b && i > j) ? Kb[pr][2 * j + i] : Kb[pr][2 * i + j];
                    K[(2 * a + i) * 8 + 2 * b + j] = v;
                    K[(2 * b + j) * 8 + 2 * a + i] = v;
                }
        }
    }
    return U;
}

void ancf_element_mass(double rhoA, double L, double M[64])
{
    /* S^T S is of degree 6 in x: the 4-point Gauss rule integrates it exactly. */
    const double *xi, *wt;
    double S[4];
    memset(M, 0, 64 * sizeof *M);
    ancf_gauss_rule(4, &xi, &wt);
    for (int k = 0; k < 4; k++) {
        const double w = 0.5 * L * wt[k] * rhoA;
        ancf_shape(L, 0.5 * L * (xi[k] + 1.0), S, NULL, NULL);
        for (int a = 0; a < 4; a++)
            for (int b = 0; b < 4; b++) {
                const double m = w * S[a] * S[b];
                M[(2 * a) * 8 + 2 * b] += m;
                M[(2 * a + 1) * 8 + 2 * b + 1] += m;
            }
    }
}

void ancf_element_distributed_load(double L, const double b[2], double f[8])
{
    /* int S dx over [0, L] = (L/2, L^2/12, L/2, -L^2/12), exact. */
    const double iS[4] = {0.5 * L, L * L / 12.0, 0.5 * L, -L * L / 12.0};
    for (int a = 0; a < 4; a++) {
        f[2 * a] = iS[a] * b[0];
        f[2 * a + 1] = iS[a] * b[1];
    }
}

void ancf_element_resultants(const ancf_element_params *p, double L, const double q0[8], const double q[8],
                             double x, ancf_resultants *out)
{
    double dS[4], ddS[4], z[4], z0[4];
    ancf_axial_d2 E, E0;
    ancf_bending_d2 B, B0;
    ancf_shape(L, x, NULL, dS, ddS);
    combine(dS, q0, z0);
    combine(ddS, q0, z0 + 2);
    combine(dS, q, z);
    combine(ddS, q, z + 2);
    ancf_axial_eval(p->form.axial, z[0], z[1], &E);
    ancf_axial_eval(p->form.axial, z0[0], z0[1], &E0);
    ancf_bending_eval(p->form.bending, z, &B);
    ancf_bending_eval(p->form.bending, z0, &B0);
    const double e = E.v - E0.v, k = B.v - B0.v;
    out->strain = e;
    out->curvature = k;
    if (p->form.energy == ANCF_ENERGY_SVK) {
        /* N from the first Piola-Kirchhoff stress (Eq. 79): EA e |r'| + 3/2 EI K^2 |r'|.
           M is the energy-conjugate couple d psi / dK = EI (3e + 1) K + EI4 K^3 / 2. Integrating
           y S11 F11 over the section in full gives M^(P1) = -EI (e + |r'|^2) K - EI4 K^3 / 2
           = -d psi / dK (|r'|^2 = 2e + 1); the printed Eq. 81, -EI K |r'|^2 + EI4 K^3 / 2,
           lacks the e K term and has the opposite sign on K^3. We report -M^(P1), which keeps
           the sign convention of Eq. 55 so that all formulations compare directly. */
        const double lam = sqrt(z[0] * z[0] + z[1] * z[1]);
        out->N = p->EA * e * lam + 1.5 * p->EI * k * k * lam;
        out->M = p->EI * (3.0 * e + 1.0) * k + 0.5 * p->EI4 * k * k * k;
    } else {
        out->N = p->EA * e; /* Eq. 54 (Biot) or Eq. 20 (Green) */
        out->M = p->EI * k; /* Eq. 56 (material K) or Eq. 19 (geometric kappa) */
    }
}
