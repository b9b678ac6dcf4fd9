/* Analytic in-plane bending frequencies of a free, inextensible thin circular ring. */
#ifndef ANCF_REFERENCE_RING_H
#define ANCF_REFERENCE_RING_H

/* Frequency (Hz) of the n-th in-plane flexural mode (n >= 2 waves around the ring) of a free
   circular ring of centreline radius r, bending stiffness EI and mass per length rhoA,
   without axial strain, shear or rotary inertia (Hoppe 1871; Love, Treatise, Sec. 294):
       f_n = n (n^2 - 1) / sqrt(n^2 + 1) * sqrt(EI / (rhoA r^4)) / (2 pi).
   Each n is a degenerate pair (cos n theta, sin n theta). n = 0, 1 are no flexural modes
   (the inextensible ring has no n = 0 motion; n = 1 is a rigid translation): returns 0 for
   n < 2 and for non-positive data. */
double ancf_ring_frequency_hz(int n, double EI, double rhoA, double r);

#endif
