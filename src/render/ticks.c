/* Tick placement and number formatting for plot axes and colour bars. */
#include "render/ticks.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const char k_minus[] = "\xe2\x88\x92"; /* U+2212 MINUS SIGN */

double rd_nice_step(double lo, double hi, int target)
{
    double span = hi - lo;
    if (!(span > 0)) span = fabs(hi) > 0 ? fabs(hi) : 1;
    if (target < 1) target = 1;
    const double raw = span / target;
    const double mag = pow(10.0, floor(log10(raw)));
    const double r = raw / mag;
    const double nice = r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10;
    return nice * mag;
}

void rd_nice_range(double *lo, double *hi, int target)
{
    if (!(*hi > *lo)) {
        const double d = fabs(*lo) > 0 ? 0.1 * fabs(*lo) : 1;
        *lo -= d;
        *hi += d;
    }
    const double step = rd_nice_step(*lo, *hi, target);
    *lo = floor(*lo / step + 1e-9) * step;
    *hi = ceil(*hi / step - 1e-9) * step;
}

void rd_ticks_linear(double lo, double hi, int target, rd_ticks *t)
{
    rd_ticks_step(lo, hi, rd_nice_step(lo, hi, target), t);
}

void rd_ticks_step(double lo, double hi, double step, rd_ticks *t)
{
    memset(t, 0, sizeof *t);
    if (!(hi > lo) || !(step > 0)) {
        t->v[0] = lo;
        t->n = 1;
        t->step = 1;
        return;
    }
    while ((hi - lo) / step > RD_MAX_TICKS - 2) step *= 2;
    t->step = step;
    const double eps = 1e-9 * (hi - lo);
    const double k0 = ceil((lo - eps) / step), k1 = floor((hi + eps) / step);
    for (double k = k0; k <= k1 && t->n < RD_MAX_TICKS; k++) {
        double v = k * step;
        if (fabs(v) < 1e-12 * step) v = 0; /* no -0 */
        t->v[t->n++] = v;
    }
    const double big = fmax(fabs(lo), fabs(hi));
    int e = 0;
    if (big >= 1e4 || big < 1e-2) e = 3 * (int)floor(log10(big) / 3.0);
    t->exponent = e;
    const double s = step / pow(10.0, e);
    const int d = -(int)floor(log10(s) + 1e-9);
    t->decimals = d > 0 ? d : 0;
}

void rd_ticks_log(double lo, double hi, rd_ticks *t)
{
    memset(t, 0, sizeof *t);
    t->log = 1;
    int k0 = (int)floor(log10(lo) + 1e-9), k1 = (int)ceil(log10(hi) - 1e-9);
    if (k1 <= k0) k1 = k0 + 1;
    int every = 1;
    while ((k1 - k0) / every > 8) every++;
    for (int k = k0; k <= k1; k++) {
        const double v = pow(10.0, k);
        if (k % every == 0 && v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9) && t->n < RD_MAX_TICKS) t->v[t->n++] = v;
        if (k1 - k0 <= 6 && every == 1)
            for (int m = 2; m <= 9 && t->n_minor < RD_MAX_TICKS; m++) {
                const double w = m * v;
                if (w >= lo && w <= hi) t->minor[t->n_minor++] = w;
            }
    }
    /* Too few decades inside: fall back to labelling the ends' decades anyway. */
    if (t->n == 0) t->v[t->n++] = pow(10.0, k0 + 1 <= k1 ? k0 + 1 : k0);
}

void rd_superscript(int k, char *buf, size_t n)
{
    static const char *const digits[10] = {"\xe2\x81\xb0", "\xc2\xb9",     "\xc2\xb2",     "\xc2\xb3",
                                           "\xe2\x81\xb4", "\xe2\x81\xb5", "\xe2\x81\xb6", "\xe2\x81\xb7",
                                           "\xe2\x81\xb8", "\xe2\x81\xb9"};
    char tmp[16];
    snprintf(tmp, sizeof tmp, "%d", k < 0 ? -k : k);
    size_t len = strlen(buf);
    if (k < 0 && len + 3 < n) {
        memcpy(buf + len, "\xe2\x81\xbb", 3); /* superscript minus */
        len += 3;
    }
    for (const char *p = tmp; *p; p++) {
        const char *d = digits[*p - '0'];
        const size_t dl = strlen(d);
        if (len + dl >= n) break;
        memcpy(buf + len, d, dl);
        len += dl;
    }
    buf[len] = '\0';
}

/* printf of v with a real minus sign. */
static void format_number(double v, int decimals, char *buf, size_t n)
{
    char tmp[64];
    snprintf(tmp, sizeof tmp, "%.*f", decimals, fabs(v));
    /* a value that rounds to zero is printed without a sign */
    int zero = 1;
    for (const char *p = tmp; *p; p++)
        if (*p >= '1' && *p <= '9') zero = 0;
    snprintf(buf, n, "%s%s", (v < 0 && !zero) ? k_minus : "", tmp);
}

void rd_tick_label(const rd_ticks *t, double v, char *buf, size_t n)
{
    if (t->log) {
        const int k = (int)lround(log10(v));
        snprintf(buf, n, "10");
        rd_superscript(k, buf, n);
        return;
    }
    format_number(v / pow(10.0, t->exponent), t->decimals, buf, n);
}

static const char *si_prefix(int e)
{
    switch (e) {
    case -12: return "p";
    case -9: return "n";
    case -6: return "\xc2\xb5";
    case -3: return "m";
    case 3: return "k";
    case 6: return "M";
    case 9: return "G";
    case 12: return "T";
    default: return NULL;
    }
}

static int prefixable(const char *unit)
{
    static const char *const ok[] = {"N", "N m", "m", "J", "s", "W", NULL};
    for (int i = 0; ok[i]; i++)
        if (strcmp(unit, ok[i]) == 0) return 1;
    return 0;
}

void rd_axis_label(const char *quantity, const char *unit, int exponent, char *buf, size_t n)
{
    const int has_unit = unit && unit[0] && strcmp(unit, "-") != 0;
    const char *pre = si_prefix(exponent);
    if (exponent == 0) {
        if (has_unit)
            snprintf(buf, n, "%s [%s]", quantity, unit);
        else
            snprintf(buf, n, "%s", quantity);
    } else if (has_unit && pre && prefixable(unit)) {
        snprintf(buf, n, "%s [%s%s]", quantity, pre, unit);
    } else {
        char p[32] = "10";
        rd_superscript(exponent, p, sizeof p);
        if (has_unit)
            snprintf(buf, n, "%s [%s %s]", quantity, p, unit);
        else
            snprintf(buf, n, "%s [%s]", quantity, p);
    }
}

void rd_format_si(double v, const char *unit, char *buf, size_t n)
{
    const double a = fabs(v);
    int e = 0;
    if (a > 0) {
        e = 3 * (int)floor(log10(a * (1 + 1e-12)) / 3.0);
        if (e > 12) e = 12;
        if (e < -12) e = -12;
        if (!prefixable(unit) && e != 0) e = 0;
    }
    const double m = v / pow(10.0, e);
    const double am = fabs(m);
    const int decimals = am == 0 || am >= 100 ? 0 : am >= 10 ? 1 : 2;
    char num[96];
    format_number(m, decimals, num, sizeof num);
    if (e == 0 && a > 0 && (a < 1e-2 || a >= 1e5)) /* unit without prefixes: use 1.2e-04 */
        snprintf(num, sizeof num, "%s%.2e", v < 0 ? k_minus : "", a);
    const char *pre = e ? si_prefix(e) : "";
    if (!unit || !unit[0] || strcmp(unit, "-") == 0)
        snprintf(buf, n, "%s", num);
    else
        snprintf(buf, n, "%s %s%s", num, pre, unit);
}
