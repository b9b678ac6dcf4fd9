/* Gauss-Legendre rules computed from Legendre polynomial roots (Golub-Welsch not needed at n <= 10). */
#include "fem/quadrature.h"

#include <math.h>

static double g_points[ANCF_MAX_GAUSS + 1][ANCF_MAX_GAUSS];
static double g_weights[ANCF_MAX_GAUSS + 1][ANCF_MAX_GAUSS];
static int g_ready[ANCF_MAX_GAUSS + 1];

/* P_n(x) and its derivative by the three-term recurrence, in long double for accuracy. */
static void legendre(int n, long double x, long double *p, long double *dp)
{
    long double p0 = 1.0L, p1 = x;
    if (n == 0) {
        *p = 1.0L;
        *dp = 0.0L;
        return;
    }
    for (int k = 2; k <= n; k++) {
        long double pk = ((2.0L * k - 1.0L) * x * p1 - (k - 1.0L) * p0) / k;
        p0 = p1;
        p1 = pk;
    }
    *p = p1;
    *dp = n * (x * p1 - p0) / (x * x - 1.0L);
}

static void build_rule(int n)
{
    const long double pi = 3.141592653589793238462643383279502884L;
    for (int i = 0; i < n; i++) {
        /* Tricomi's initial guess, then Newton to convergence. */
        long double x = cosl(pi * (i + 0.75L) / (n + 0.5L));
        long double p, dp;
        for (int it = 0; it < 100; it++) {
            legendre(n, x, &p, &dp);
            long double dx = p / dp;
            x -= dx;
            if (fabsl(dx) < 1e-19L) break;
        }
        legendre(n, x, &p, &dp);
        /* ascending order: i-th root from the left */
        g_points[n][n - 1 - i] = (double)x;
        g_weights[n][n - 1 - i] = (double)(2.0L / ((1.0L - x * x) * dp * dp));
    }
    if (n % 2 == 1) g_points[n][n / 2] = 0.0;
    g_ready[n] = 1;
}

int ancf_gauss_rule(int n, const double **points, const double **weights)
{
    if (n < 1 || n > ANCF_MAX_GAUSS) return 0;
    if (!g_ready[n]) build_rule(n);
    *points = g_points[n];
    *weights = g_weights[n];
    return 1;
}
