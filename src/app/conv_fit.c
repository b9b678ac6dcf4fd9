/* Order fits and Richardson extrapolation for convergence studies. */
#include "conv_fit.h"

#include <math.h>

int conv_fit_order(const double *n, const double *err, int k, double floor_err, double ceil_err, double *order,
                   double *log_c, int *i0, int *i1)
{
    int best0 = 0, best1 = -1;
    for (int a = 0; a < k; a++) {
        if (!(err[a] > floor_err) || !(err[a] < ceil_err)) continue;
        int b = a;
        while (b + 1 < k && err[b + 1] > floor_err && err[b] / err[b + 1] >= 1.5) b++;
        /* The error stopped falling above round-off (a model error, not discretisation): the
           last point of the run already feels that plateau. */
        if (b + 1 < k && err[b + 1] > floor_err && isfinite(err[b + 1])) b--;
        if (b - a > best1 - best0) {
            best0 = a;
            best1 = b;
        }
    }
    if (best1 - best0 < 2) return 0;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const int m = best1 - best0 + 1;
    for (int i = best0; i <= best1; i++) {
        const double x = log(n[i]), y = log(err[i]);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    *order = -(m * sxy - sx * sy) / (m * sxx - sx * sx);
    *log_c = (sy + *order * sx) / m;
    *i0 = best0;
    *i1 = best1;
    return 1;
}

static double dist(const double *a, const double *b, int dim)
{
    return dim == 2 ? hypot(a[0] - b[0], a[1] - b[1]) : fabs(a[0] - b[0]);
}

/* (n1^-p - n2^-p) / (n2^-p - n3^-p), increasing in p for n1 < n2 < n3. */
static double ratio_of(double p, double n1, double n2, double n3)
{
    const double a = pow(n1, -p), b = pow(n2, -p), c = pow(n3, -p);
    return (a - b) / (b - c);
}

int conv_richardson(const double *n, const double (*v)[2], int dim, int k, double noise, double v_inf[2],
                    double *order)
{
    for (int i = k - 3; i >= 0; i--) {
        const double d1 = dist(v[i], v[i + 1], dim), d2 = dist(v[i + 1], v[i + 2], dim);
        if (!(d2 > noise) || !(d1 >= 1.5 * d2) || !isfinite(d1)) continue;
        const double rho = d1 / d2;
        double lo = 0.05, hi = 30;
        if (!(ratio_of(lo, n[i], n[i + 1], n[i + 2]) < rho) || !(ratio_of(hi, n[i], n[i + 1], n[i + 2]) > rho)) continue;
        for (int it = 0; it < 200 && hi - lo > 1e-12; it++) {
            const double mid = 0.5 * (lo + hi);
            if (ratio_of(mid, n[i], n[i + 1], n[i + 2]) < rho) lo = mid;
            else hi = mid;
        }
        const double p = 0.5 * (lo + hi);
        const double b = pow(n[i + 1], -p), c = pow(n[i + 2], -p), w = c / (b - c);
        for (int j = 0; j < dim; j++) v_inf[j] = v[i + 2][j] - (v[i + 1][j] - v[i + 2][j]) * w;
        *order = p;
        return i + 2;
    }
    return -1;
}
