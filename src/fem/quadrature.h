/* Gauss-Legendre quadrature rules on [-1, 1] with 1..ANCF_MAX_GAUSS points. */
#ifndef ANCF_QUADRATURE_H
#define ANCF_QUADRATURE_H

#include "fem/scene_def.h"

/* Points and weights of the n-point rule (1 <= n <= ANCF_MAX_GAUSS); returns 0 on a bad n.
   Computed once by Newton iteration on the Legendre polynomial to full double precision. */
int ancf_gauss_rule(int n, const double **points, const double **weights);

#endif
