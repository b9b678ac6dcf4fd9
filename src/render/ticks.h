/* Axis ticks ("nice" 1-2-5 steps, decades for log axes) and number/label formatting with a
   common power of ten per axis (SI prefixes where the unit takes them). Pure, no GL. */
#ifndef ANCF_RENDER_TICKS_H
#define ANCF_RENDER_TICKS_H

#include <stddef.h>

#define RD_MAX_TICKS 64

typedef struct {
    double v[RD_MAX_TICKS];     /* major tick values, increasing */
    int n;
    double minor[RD_MAX_TICKS]; /* minor ticks (log axes: 2..9 x 10^k) */
    int n_minor;
    double step;                /* linear: tick spacing */
    int exponent;               /* labels show v / 10^exponent (a multiple of 3, or 0) */
    int decimals;               /* digits after the point in labels */
    int log;                    /* 1: decade ticks, labels 10^k */
} rd_ticks;

/* Step for about target ticks over [lo, hi]: 1, 2 or 5 times a power of ten. */
double rd_nice_step(double lo, double hi, int target);

/* Widens [*lo, *hi] to multiples of the nice step for target ticks (an empty range gets a
   small symmetric one). */
void rd_nice_range(double *lo, double *hi, int target);

/* Linear ticks at multiples of the nice step inside [lo, hi] (ends included within 1e-9 of
   the span), with the labels' exponent and decimals. */
void rd_ticks_linear(double lo, double hi, int target, rd_ticks *t);

/* Linear ticks at multiples of a given step inside [lo, hi] (as rd_ticks_linear). */
void rd_ticks_step(double lo, double hi, double step, rd_ticks *t);

/* Decade ticks for 0 < lo < hi (every k-th decade when there are many), minor ticks when the
   range spans few decades. */
void rd_ticks_log(double lo, double hi, rd_ticks *t);

/* Label of tick value v ("1.5", "−0.25", "10⁻³"); UTF-8. */
void rd_tick_label(const rd_ticks *t, double v, char *buf, size_t n);

/* Axis label "quantity [unit]" with the ticks' exponent folded in: an SI prefix for the units
   N, N m, m, J, s, W ("N [MN]"), else "strain [10⁻⁶]" / "E [10³ J]". unit NULL or "" gives
   the bare quantity (with "[10ⁿ]" when scaled). */
void rd_axis_label(const char *quantity, const char *unit, int exponent, char *buf, size_t n);

/* Value with 3 significant digits and an SI prefix: "1.29 MN", "−250 N m", "0 N". */
void rd_format_si(double v, const char *unit, char *buf, size_t n);

/* Appends the UTF-8 superscript of integer k ("⁻¹²") to buf. */
void rd_superscript(int k, char *buf, size_t n);

#endif
