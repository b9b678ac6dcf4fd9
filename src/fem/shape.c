/* Hermite shape functions (Eq. 7): S1 = 1-3x^2/L^2+2x^3/L^3, S2 = x-2x^2/L+x^3/L^2, ... */
#include "fem/shape.h"

void ancf_shape(double L, double x, double S[4], double dS[4], double ddS[4])
{
    const double u = x / L; /* in [0, 1] */
    if (S) {
        S[0] = 1.0 - 3.0 * u * u + 2.0 * u * u * u;
        S[1] = L * (u - 2.0 * u * u + u * u * u);
        S[2] = 3.0 * u * u - 2.0 * u * u * u;
        S[3] = L * (-u * u + u * u * u);
    }
    if (dS) {
        dS[0] = (-6.0 * u + 6.0 * u * u) / L;
        dS[1] = 1.0 - 4.0 * u + 3.0 * u * u;
        dS[2] = (6.0 * u - 6.0 * u * u) / L;
        dS[3] = -2.0 * u + 3.0 * u * u;
    }
    if (ddS) {
        ddS[0] = (-6.0 + 12.0 * u) / (L * L);
        ddS[1] = (-4.0 + 6.0 * u) / L;
        ddS[2] = (6.0 - 12.0 * u) / (L * L);
        ddS[3] = (-2.0 + 6.0 * u) / L;
    }
}

static void combine(const double N[4], const double q[8], double out[2])
{
    out[0] = N[0] * q[0] + N[1] * q[2] + N[2] * q[4] + N[3] * q[6];
    out[1] = N[0] * q[1] + N[1] * q[3] + N[2] * q[5] + N[3] * q[7];
}

void ancf_shape_eval(double L, double x, const double q[8], double r[2], double rp[2], double rpp[2])
{
    double S[4], dS[4], ddS[4];
    ancf_shape(L, x, S, dS, ddS);
    if (r) combine(S, q, r);
    if (rp) combine(dS, q, rp);
    if (rpp) combine(ddS, q, rpp);
}
