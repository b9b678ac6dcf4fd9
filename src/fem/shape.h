/* Cubic Hermite shape functions of the planar ANCF cable element (Eq. 7) and derivatives. */
#ifndef ANCF_SHAPE_H
#define ANCF_SHAPE_H

/* Values S, first S' and second S'' derivatives with respect to x of the four shape
   functions at x in [0, L] (Eq. 7). S1, S3 multiply the nodal positions r1, r2 and S2, S4 the
   nodal slopes r1', r2'; the element vector is q = [r1 r1' r2 r2'] (Eq. 2, 4).
   Any of the outputs may be NULL. */
void ancf_shape(double L, double x, double S[4], double dS[4], double ddS[4]);

/* r(x), r'(x), r''(x) of an element with coordinates q[8]; any output may be NULL. */
void ancf_shape_eval(double L, double x, const double q[8], double r[2], double rp[2], double rpp[2]);

#endif
