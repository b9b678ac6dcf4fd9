/* Euler-Bernoulli frequency equations: cos x cosh x = -+1 and the axially loaded cantilever. */
#include "reference/euler_bernoulli.h"

#include <math.h>

static const long double k_pi_l = 3.141592653589793238462643383279503L;

/* Newton on g(x) = cos x cosh x - c; divided by cosh x for the large roots:
   h(x) = cos x - c / cosh x, h'(x) = -sin x + c tanh x / cosh x. */
static double newton_root(long double x, long double c)
{
    for (int it = 0; it < 60; it++) {
        const long double ch = coshl(x);
        const long double h = cosl(x) - c / ch;
        const long double dh = -sinl(x) + c * tanhl(x) / ch;
        const long double dx = h / dh;
        x -= dx;
        if (fabsl(dx) <= 1e-19L * fabsl(x)) break;
    }
    return (double)x;
}

double ancf_eb_cantilever_root(int k)
{
    if (k < 1) return 0.0;
    return newton_root((2 * k - 1) * k_pi_l / 2, -1.0L);
}

double ancf_eb_free_free_root(int k)
{
    if (k < 1) return 0.0;
    return newton_root((2 * k + 1) * k_pi_l / 2, 1.0L);
}

/* Determinant of the clamped-free beam-column (L = EI = 1, compressive p, frequency W):
   w = C1 cos ax + C2 sin ax + C3 cosh bx + C4 sinh bx solves w'''' + p w'' - W^2 w = 0 with
   a^2 = (D + p) / 2, b^2 = (D - p) / 2, D = sqrt(p^2 + 4 W^2). The clamp gives C3 = -C1,
   C4 = -(a/b) C2; the free end's moment w''(1) = 0 and transverse force w'''(1) + p w'(1) = 0
   (the dead load stays axial, so its transverse component in the deformed state is p w')
   leave the 2x2 system whose determinant vanishes at the natural frequencies. Rows are
   divided by cosh b to keep them O(1). For p = 0 it reduces to 2 (1 + cos a cosh a). */
static long double beam_column_det(long double p, long double W)
{
    const long double D = sqrtl(p * p + 4 * W * W);
    const long double a = sqrtl((D + p) / 2), b = sqrtl((D - p) / 2);
    const long double ca = cosl(a), sa = sinl(a), ch = coshl(b), sh = sinhl(b);
    /* moment row */
    const long double m1 = (-a * a * ca - b * b * ch) / ch;
    const long double m2 = (-a * a * sa - a * b * sh) / ch;
    /* shear row: w''' + p w' with C3 = -C1, C4 = -(a/b) C2 */
    const long double s1 = (a * a * a * sa - b * b * b * sh - p * a * sa - p * b * sh) / ch;
    const long double s2 = (-a * a * a * ca - a * b * b * ch + p * a * ca - p * a * ch) / ch;
    return m1 * s2 - m2 * s1;
}

double ancf_eb_beam_column_cantilever(double p, int k)
{
    const long double pe = k_pi_l * k_pi_l / 4;
    if (!(p >= 0) || !(p < (double)pe) || k < 1) return 0.0;
    /* scan W on a geometric-then-linear grid fine enough to separate the roots (spacing of
       consecutive roots in W is > 10 for k >= 2; the first root may approach 0 as p -> pe) */
    long double w0 = 1e-9L, f0 = beam_column_det((long double)p, w0);
    int found = 0;
    for (long double w1 = w0; w1 < 1e5L;) {
        w1 = w1 < 1.0L ? w1 * 1.05L : w1 + 0.05L;
        const long double f1 = beam_column_det((long double)p, w1);
        if ((f0 < 0) != (f1 < 0)) {
            if (++found == k) {
                long double lo = w0, hi = w1, flo = f0;
                for (int it = 0; it < 200 && hi - lo > 1e-19L * hi; it++) {
                    const long double mid = 0.5L * (lo + hi), fm = beam_column_det((long double)p, mid);
                    if ((fm < 0) == (flo < 0)) {
                        lo = mid;
                        flo = fm;
                    } else {
                        hi = mid;
                    }
                }
                return (double)(0.5L * (lo + hi));
            }
        }
        w0 = w1;
        f0 = f1;
    }
    return 0.0;
}
