/* Pure bending of a clamped beam by an end moment: the exact circular-arc solution. */
#ifndef ANCF_REFERENCE_CIRCLE_BENDING_H
#define ANCF_REFERENCE_CIRCLE_BENDING_H

/* A beam of reference length L, clamped at p0 with tangent angle th0 (radians, from +x),
   reference curvature k0, bending stiffness EI, loaded only by an end torque M. Every section
   carries the moment M and no force, so the axial strain is zero (N = EA eps = 0, exactly for
   any strain measure that vanishes at |r'| = 1: Biot and Green) and the material curvature is
   K = k0 + M / EI everywhere (Eq. 55): the deformed centreline is the arc of curvature K and
   length L. Writes r(L) into tip: p0 + ((sin(th0 + K L) - sin th0) / K, (cos th0 -
   cos(th0 + K L)) / K), evaluated without cancellation for small |K L|. Returns K. */
double ancf_circle_bending_tip(double L, double th0, double k0, double EI, double M, const double p0[2],
                               double tip[2]);

#endif
