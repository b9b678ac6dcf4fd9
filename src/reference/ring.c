/* Free inextensible ring: f_n = n (n^2 - 1) / sqrt(n^2 + 1) sqrt(EI / (rhoA r^4)) / (2 pi). */
#include "reference/ring.h"

#include <math.h>

/* Derivation (in-plane, thin ring, radius r, angle theta, radial w and tangential v
   displacements): inextensibility v' = -w ('= d/dtheta) and the change of curvature
   kappa = (w'' + w) / r^2 give the energies U = EI/(2 r^3) int (w'' + w)^2 dtheta and
   T = rhoA r/2 int (w_t^2 + v_t^2) dtheta. With w = n A sin(n theta), v = A cos(n theta):
   U = pi EI A^2 n^2 (n^2 - 1)^2 / (2 r^3), T_max = pi rhoA r omega^2 A^2 (n^2 + 1) / 2, so
   omega_n^2 = EI n^2 (n^2 - 1)^2 / (rhoA r^4 (n^2 + 1)). */
double ancf_ring_frequency_hz(int n, double EI, double rhoA, double r)
{
    if (n < 2 || !(EI > 0) || !(rhoA > 0) || !(r > 0)) return 0.0;
    const double nn = (double)n;
    const double two_pi = 6.28318530717958647692;
    return nn * (nn * nn - 1.0) / sqrt(nn * nn + 1.0) * sqrt(EI / (rhoA * r * r * r * r)) / two_pi;
}
