/* Strain measures of the cable element as functions of r' = (a1, a2) and r'' = (b1, b2), each
   with its gradient and Hessian: the parts the formulations are built from. Inline, because
   they are evaluated at every Gauss point of every assembly. */
#ifndef ANCF_STRAIN_H
#define ANCF_STRAIN_H

#include <math.h>

#include "fem/scene_def.h"

/* Axial measure of r' only: value, gradient g = d/dr', Hessian h = (d2/da1a1, d2/da1a2, d2/da2a2). */
typedef struct {
    double v, g[2], h[3];
} ancf_axial_d2;

/* Bending measure of z = (a1, a2, b1, b2): value, gradient, symmetric Hessian. */
typedef struct {
    double v, g[4], h[4][4];
} ancf_bending_d2;

/* Axial strain at the centreline: Biot eps0 = |r'| - 1 (Eq. 45) with d eps0 = t = r'/|r'|
   (Eq. 61) and d2 eps0 = (I - t t^T)/|r'|; or Green eps = (r'.r' - 1)/2 (Eq. 17) with
   d eps = r', d2 eps = I. Biot requires |r'| > 0. */
static inline void ancf_axial_eval(ancf_axial_measure m, double a1, double a2, ancf_axial_d2 *o)
{
    const double g = a1 * a1 + a2 * a2;
    if (m == ANCF_AXIAL_GREEN) {
        o->v = 0.5 * (g - 1.0);
        o->g[0] = a1;
        o->g[1] = a2;
        o->h[0] = 1.0;
        o->h[1] = 0.0;
        o->h[2] = 1.0;
        return;
    }
    const double lam = sqrt(g), il = 1.0 / lam;
    const double t1 = a1 * il, t2 = a2 * il;
    o->v = lam - 1.0;
    o->g[0] = t1;
    o->g[1] = t2;
    o->h[0] = (1.0 - t1 * t1) * il;
    o->h[1] = -t1 * t2 * il;
    o->h[2] = (1.0 - t2 * t2) * il;
}

/* Bending measure k = f g^p with f = (r' x r'').e3 = a1 b2 - a2 b1 and g = |r'|^2:
   material K (Eq. 36, variation Eq. 62-64) has p = -1; the signed geometric curvature kappa
   (Eq. 18) has p = -3/2.
     dk  = g^p df + p f g^(p-1) dg
     d2k = g^p d2f + p g^(p-1) (df dg^T + dg df^T) + p (p-1) f g^(p-2) dg dg^T + p f g^(p-1) d2g
   with df = (b2, -b1, -a2, a1), dg = (2 a1, 2 a2, 0, 0), d2g = 2 I on the r' block and the
   only non-zero d2f entries d2f/da1db2 = 1, d2f/da2db1 = -1. */
static inline void ancf_bending_eval(ancf_bending_measure m, const double z[4], ancf_bending_d2 *o)
{
    const double a1 = z[0], a2 = z[1], b1 = z[2], b2 = z[3];
    const double f = a1 * b2 - a2 * b1;
    const double g = a1 * a1 + a2 * a2;
    const double df[4] = {b2, -b1, -a2, a1};
    const double dg0 = 2.0 * a1, dg1 = 2.0 * a2;
    double p, gp;
    if (m == ANCF_BENDING_GEOMETRIC) {
        p = -1.5;
        gp = 1.0 / (g * sqrt(g));
    } else {
        p = -1.0;
        gp = 1.0 / g;
    }
    const double gp1 = gp / g;
    const double c1 = p * gp1, c2 = p * (p - 1.0) * f * gp1 / g, c3 = p * f * gp1;
    o->v = f * gp;
    o->g[0] = gp * df[0] + c3 * dg0;
    o->g[1] = gp * df[1] + c3 * dg1;
    o->g[2] = gp * df[2];
    o->g[3] = gp * df[3];
    /* r'-r' block */
    o->h[0][0] = c1 * 2.0 * df[0] * dg0 + c2 * dg0 * dg0 + 2.0 * c3;
    o->h[0][1] = c1 * (df[0] * dg1 + dg0 * df[1]) + c2 * dg0 * dg1;
    o->h[1][1] = c1 * 2.0 * df[1] * dg1 + c2 * dg1 * dg1 + 2.0 * c3;
    /* r'-r'' block: c1 dg_i df_j (i in r', j in r'') plus d2f */
    o->h[0][2] = c1 * dg0 * df[2];
    o->h[0][3] = c1 * dg0 * df[3] + gp;
    o->h[1][2] = c1 * dg1 * df[2] - gp;
    o->h[1][3] = c1 * dg1 * df[3];
    /* r''-r'' block vanishes: k is linear in r'' */
    o->h[2][2] = o->h[2][3] = o->h[3][3] = 0.0;
    o->h[1][0] = o->h[0][1];
    o->h[2][0] = o->h[0][2];
    o->h[3][0] = o->h[0][3];
    o->h[2][1] = o->h[1][2];
    o->h[3][1] = o->h[1][3];
    o->h[3][2] = o->h[2][3];
}

/* Value and gradient only of the bending measure (as ancf_bending_eval, without the Hessian;
   o->h is left untouched): the residual-only path of the kernel. */
static inline void ancf_bending_eval_grad(ancf_bending_measure m, const double z[4], ancf_bending_d2 *o)
{
    const double a1 = z[0], a2 = z[1], b1 = z[2], b2 = z[3];
    const double f = a1 * b2 - a2 * b1;
    const double g = a1 * a1 + a2 * a2;
    double p, gp;
    if (m == ANCF_BENDING_GEOMETRIC) {
        p = -1.5;
        gp = 1.0 / (g * sqrt(g));
    } else {
        p = -1.0;
        gp = 1.0 / g;
    }
    const double c3 = p * f * gp / g; /* p f g^(p-1) */
    o->v = f * gp;
    o->g[0] = gp * b2 + c3 * 2.0 * a1;
    o->g[1] = -gp * b1 + c3 * 2.0 * a2;
    o->g[2] = -gp * a2;
    o->g[3] = gp * a1;
}

#endif
