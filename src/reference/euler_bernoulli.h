/* Analytic Euler-Bernoulli beam vibration: clamped-free and free-free roots, and the
   clamped-free beam-column under a compressive axial dead load. */
#ifndef ANCF_REFERENCE_EULER_BERNOULLI_H
#define ANCF_REFERENCE_EULER_BERNOULLI_H

/* k-th root (k >= 1) of the frequency equation, beta_k L, with omega_k = (beta_k L)^2
   sqrt(EI / (rhoA L^4)): clamped-free cos x cosh x = -1 (1.8751, 4.6941, 7.8548, ...),
   free-free cos x cosh x = 1 without the rigid-body root 0 (4.7300, 7.8532, ...). Newton in
   long double from the asymptotic root (2k - 1) pi / 2 resp. (2k + 1) pi / 2, converged to
   rounding. Returns 0 for k < 1. */
double ancf_eb_cantilever_root(int k);
double ancf_eb_free_free_root(int k);

/* First dimensionless frequency Omega = omega L^2 sqrt(rhoA / EI) of a clamped-free
   Euler-Bernoulli beam under a compressive axial dead (constant-direction) end load with
   p = P L^2 / EI (0 <= p < pi^2 / 4, the Euler load), k-th mode (k >= 1):
   EI w'''' + P w'' + rhoA w_tt = 0, w(0) = w'(0) = 0, w''(L) = 0, EI w'''(L) + P w'(L) = 0.
   Root of the 2x2 frequency determinant found by scanning and bisection in long double.
   Returns 0 when p is out of range or no root is found. */
double ancf_eb_beam_column_cantilever(double p, int k);

#endif
