/* Exact tip of a clamped beam bent by a pure end moment (circular arc). */
#include "reference/circle_bending.h"

#include <math.h>

/* sin(x) / x and (1 - cos x) / x, by their Taylor series near 0 (relative error < 1e-17 for
   |x| < 1e-3), else directly. (1 - cos x) = 2 sin^2(x / 2) avoids the cancellation. */
static double sinc(double x) { return fabs(x) < 1e-3 ? 1 - x * x / 6 * (1 - x * x / 20) : sin(x) / x; }
static double cosc(double x)
{
    if (fabs(x) < 1e-3) return x / 2 * (1 - x * x / 12);
    const double s = sin(x / 2);
    return 2 * s * s / x;
}

double ancf_circle_bending_tip(double L, double th0, double k0, double EI, double M, const double p0[2],
                               double tip[2])
{
    const double K = k0 + M / EI, phi = K * L;
    /* integral of (cos, sin)(th0 + K s) over [0, L], rotated by th0:
       L (sinc(phi), cosc(phi)) in the frame of the start tangent */
    const double a = L * sinc(phi), b = L * cosc(phi);
    tip[0] = p0[0] + a * cos(th0) - b * sin(th0);
    tip[1] = p0[1] + a * sin(th0) + b * cos(th0);
    return K;
}
