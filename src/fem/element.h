/* Planar two-node ANCF cable element: energy, internal force, analytic tangent, mass,
   resultants, for the decoupled (proposed, Berzeri-Shabana, mixed) and St. Venant-Kirchhoff
   formulations. Fixed-size stack arrays only; nothing here allocates. */
#ifndef ANCF_ELEMENT_H
#define ANCF_ELEMENT_H

#include "fem/scene_def.h"

/* Shape-function derivatives at the Gauss points of one rule, in the unit coordinate u = x/L:
   S'_a = d1[k][a] / L^(a even), S''_a = d2[k][a] / L^(2 - a odd) (see shape.c). */
typedef struct {
    int n;
    double u[ANCF_MAX_GAUSS], w[ANCF_MAX_GAUSS]; /* point in [0, 1], weight summing to 1 */
    double d1[ANCF_MAX_GAUSS][4], d2[ANCF_MAX_GAUSS][4];
} ancf_quad_table;

/* Material and formulation data shared by all elements of a beam. */
typedef struct {
    ancf_formulation_def form;
    double EA, EI, EI4; /* EI4 = E W H^5 / 80, used by St. Venant-Kirchhoff only (Eq. 81, 83) */
    ancf_quad_table axial, bending; /* filled by ancf_element_params_init */
} ancf_element_params;

/* Fills the quadrature tables of p from p->form (call after setting form; 0 on a bad rule). */
int ancf_element_params_init(ancf_element_params *p);

/* Per-element reference data: length and the reference strains at the Gauss points, so that a
   curved reference configuration is stress free. */
typedef struct {
    double L;
    double eps_a[ANCF_MAX_GAUSS]; /* reference axial measure at the axial points */
    double eps_b[ANCF_MAX_GAUSS]; /* reference axial measure at the bending points (SVK) */
    double k_b[ANCF_MAX_GAUSS];   /* reference bending measure at the bending points */
} ancf_element_ref;

/* Stress resultants and strains at one point, with each formulation's own definitions. */
typedef struct {
    double N;         /* normal force: EA eps0 (Eq. 54), EA eps_Green (Eq. 20), or Eq. 79 */
    double M;         /* bending moment: EI (K - K0) (Eq. 56), EI kappa (Eq. 19), or SVK below */
    double strain;    /* the formulation's axial strain measure minus its reference value */
    double curvature; /* the formulation's bending measure minus its reference value */
} ancf_resultants;

/* Evaluates the reference strains of an element of length L with reference coordinates q0. */
void ancf_element_ref_init(const ancf_element_params *p, double L, const double q0[8], ancf_element_ref *ref);

/* Strain energy of the element at q; adds nothing, overwrites f = dU/dq (if not NULL) and the
   row-major 8x8 tangent K = d2U/dq2 (if not NULL). Returns the energy. */
double ancf_element_internal(const ancf_element_params *p, const ancf_element_ref *ref, const double q[8],
                             double f[8], double K[64]);

/* Consistent mass matrix rhoA * int S^T S dx (Eq. 12), row-major 8x8. */
void ancf_element_mass(double rhoA, double L, double M[64]);

/* Consistent nodal load of a constant distributed force density b (N/m): int S^T b dx (Eq. 14). */
void ancf_element_distributed_load(double L, const double b[2], double f[8]);

/* Resultants at reference coordinate x in [0, L] of the element (q0 = reference, q = current). */
void ancf_element_resultants(const ancf_element_params *p, double L, const double q0[8], const double q[8],
                             double x, ancf_resultants *out);

#endif
