/* Observed order of convergence: least-squares fit over the asymptotic range, Richardson
   extrapolation from three discretisations, and the smallest discretisation reaching a
   tolerance. */
#ifndef ANCF_CONV_FIT_H
#define ANCF_CONV_FIT_H

/* Least-squares slope p of log(err) = c - p log(n) over the longest run of points (n
   ascending) in the asymptotic range: error below ceil_err (coarser meshes are
   pre-asymptotic), falling by at least 1.5x per step and above round-off (floor_err); the
   last point before a plateau is left out (it already feels it). Returns 1 with p, the run
   [*i0, *i1] and the constant *c (log scale), or 0 if fewer than 3 points qualify. */
int conv_fit_order(const double *n, const double *err, int k, double floor_err, double ceil_err, double *order,
                   double *log_c, int *i0, int *i1);

/* Richardson extrapolation of values v[i] (dim components, row i) computed at resolutions
   n[i] (ascending, e.g. element counts or 1 / dt), from the finest three consecutive ones
   i, i+1, i+2 whose differences shrink by at least 1.5x (converging) and exceed noise (an
   absolute size): with d1 = v[i] - v[i+1], d2 = v[i+1] - v[i+2] and error ~ C n^-p, p solves
   (n_i^-p - n_{i+1}^-p) / (n_{i+1}^-p - n_{i+2}^-p) = |d1| / |d2| (bisection on [0.05, 30];
   p = log(|d1| / |d2|) / log r for a constant ratio r), and v_inf = v[i+2] - d2 n_{i+2}^-p /
   (n_{i+1}^-p - n_{i+2}^-p). Returns the index i + 2 of the finest point used (>= 2) with
   v_inf and p, or -1 if no such triple exists. */
int conv_richardson(const double *n, const double (*v)[2], int dim, int k, double noise, double v_inf[2],
                    double *order);

#endif
