/* Line plots: linear or logarithmic axes with nice ticks, grid, axis labels with units,
   series with line styles and markers, legend with notes, title. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/colormap.h"
#include "render/legend.h"
#include "render/render_internal.h"

typedef struct {
    int log;
    double lo, hi;   /* data range of the axis (log: of the values, not of log10) */
    double p0, p1;   /* pixel coordinates of lo and hi */
} axis;

static double axis_map(double v, const void *ctx)
{
    const axis *a = ctx;
    const double f = a->log ? (log10(v) - log10(a->lo)) / (log10(a->hi) - log10(a->lo)) : (v - a->lo) / (a->hi - a->lo);
    return a->p0 + f * (a->p1 - a->p0);
}

static int usable(double v, int log) { return isfinite(v) && (!log || v > 0); }

static rd_color series_color(const rd_series *s)
{
    if (s->color < 0) return RD_INK;
    unsigned char c[3];
    rd_palette(s->color, c);
    return rd_rgb(c[0], c[1], c[2]);
}

/* Range of the data on one axis, widened to nice values; 0 if there is no usable point. */
static int data_range(const rd_plot *p, int yaxis, int log, double *lo, double *hi)
{
    double a = INFINITY, b = -INFINITY;
    for (int i = 0; i < p->n_series; i++) {
        const rd_series *s = &p->series[i];
        for (int j = 0; j < s->n; j++) {
            const double x = s->x[j], y = s->y[j];
            if (!usable(x, p->x_log) || !usable(y, p->y_log)) continue;
            const double v = yaxis ? y : x;
            a = fmin(a, v);
            b = fmax(b, v);
        }
    }
    if (!(a <= b)) return 0;
    if (log) {
        double k0 = floor(log10(a) + 1e-9), k1 = ceil(log10(b) - 1e-9);
        if (k1 <= k0) k1 = k0 + 1;
        *lo = pow(10.0, k0);
        *hi = pow(10.0, k1);
    } else {
        rd_nice_range(&a, &b, 6);
        *lo = a;
        *hi = b;
    }
    return 1;
}

ancf_status rd_draw_plot(rd_renderer *r, const rd_plot *p, char *err, size_t errlen)
{
    axis ax = {p->x_log, 0, 1, 0, 1}, ay = {p->y_log, 0, 1, 0, 1};
    if (!p || p->n_series < 1 || !data_range(p, 0, p->x_log, &ax.lo, &ax.hi) ||
        !data_range(p, 1, p->y_log, &ay.lo, &ay.hi)) {
        snprintf(err, errlen, "nothing to plot: no series has a drawable point");
        return ANCF_ERR_INVALID;
    }
    rd_begin(r);
    rd_canvas *c = &r->canvas;
    const double u = rd_unit(r);
    const int W = r->width, H = r->height;
    const int fs_title = rd_font_px(r, 22), fs_sub = rd_font_px(r, 15), fs_lab = rd_font_px(r, 16);
    const int fs_tick = rd_font_px(r, 14);
    const double top = 14 * u + 1.25 * fs_title + (p->subtitle ? 1.3 * fs_sub : 0) + 16 * u;
    const double bottom = 14 * u + 1.3 * fs_tick + 1.3 * fs_lab + 16 * u;
    const double right = 28 * u;

    /* y ticks first: their labels set the left margin */
    rd_ticks ty, tx;
    const double ah = H - top - bottom;
    if (p->y_log)
        rd_ticks_log(ay.lo, ay.hi, &ty);
    else
        rd_ticks_linear(ay.lo, ay.hi, (int)fmax(3, ah / (70 * u)), &ty);
    double lw = 0;
    for (int i = 0; i < ty.n; i++) {
        char lab[64];
        rd_tick_label(&ty, ty.v[i], lab, sizeof lab);
        lw = fmax(lw, cv_text_width(c, lab, fs_tick));
    }
    const double left = 18 * u + 1.3 * fs_lab + lw + 16 * u;
    const double area[4] = {left, top, W - right, H - bottom};
    const double aw = area[2] - area[0];
    if (!(aw > 40 && ah > 40)) {
        snprintf(err, errlen, "image too small for the layout");
        return ANCF_ERR_INVALID;
    }
    if (p->x_log)
        rd_ticks_log(ax.lo, ax.hi, &tx);
    else
        rd_ticks_linear(ax.lo, ax.hi, (int)fmax(3, aw / (110 * u)), &tx);
    ax.p0 = area[0];
    ax.p1 = area[2];
    ay.p0 = area[3];
    ay.p1 = area[1];

    const double ex = rd_draw_axis(r, area, 0, &tx, axis_map, &ax, 1);
    const double ey = rd_draw_axis(r, area, 1, &ty, axis_map, &ay, 1);
    cv_rect_outline(c, area[0], area[1], aw, ah, fmax(1.0, u), RD_INK);
    char lab[160];
    rd_axis_label(p->x_quantity ? p->x_quantity : "x", p->x_unit, p->x_log ? 0 : tx.exponent, lab, sizeof lab);
    cv_text(c, 0.5 * (area[0] + area[2]), area[3] + ex + 4 * u, lab, fs_lab, RD_INK, RD_CENTER, RD_TOP, 0);
    rd_axis_label(p->y_quantity ? p->y_quantity : "y", p->y_unit, p->y_log ? 0 : ty.exponent, lab, sizeof lab);
    cv_text(c, area[0] - ey - 8 * u, 0.5 * (area[1] + area[3]), lab, fs_lab, RD_INK, RD_CENTER, RD_BOTTOM, 1);

    /* Series. */
    size_t npts_all = 0;
    for (int i = 0; i < p->n_series; i++) npts_all += (size_t)(p->series[i].n > 0 ? p->series[i].n : 0);
    double *pts = malloc(2 * (npts_all + 1) * sizeof *pts);
    if (!pts) {
        snprintf(err, errlen, "out of memory");
        return ANCF_ERR_NOMEM;
    }
    int np = 0;
    for (int i = 0; i < p->n_series; i++) {
        const rd_series *s = &p->series[i];
        const rd_color col = series_color(s);
        const double width = (s->width > 0 ? s->width : 2.0) * u;
        int start = np;
        for (int j = 0; j <= s->n; j++) {
            const int ok = j < s->n && usable(s->x[j], p->x_log) && usable(s->y[j], p->y_log);
            if (ok) {
                pts[2 * np] = axis_map(s->x[j], &ax);
                pts[2 * np + 1] = axis_map(s->y[j], &ay);
                np++;
            }
            if (!ok || j == s->n) { /* a gap or the end: draw the run so far */
                const int n = np - start;
                if (n >= 2) {
                    if (s->line == RD_LINE_SOLID)
                        cv_polyline(c, &pts[2 * start], n, width, col, 0);
                    else if (s->line == RD_LINE_DASHED)
                        cv_polyline_dashed(c, &pts[2 * start], n, width, col, 9 * u, 6 * u);
                    else if (s->line == RD_LINE_DOTTED)
                        cv_polyline_dashed(c, &pts[2 * start], n, width, col, 2.5 * u, 4 * u);
                }
                start = np;
            }
        }
    }
    /* markers on top of all lines */
    int q = 0;
    for (int i = 0; i < p->n_series; i++) {
        const rd_series *s = &p->series[i];
        const rd_color col = series_color(s);
        for (int j = 0; j < s->n; j++) {
            if (!usable(s->x[j], p->x_log) || !usable(s->y[j], p->y_log)) continue;
            if (s->marker != RD_MARK_NONE) {
                rd_marker_draw(c, s->marker, pts[2 * q], pts[2 * q + 1], 5.0 * u, rd_rgb(255, 255, 255));
                rd_marker_draw(c, s->marker, pts[2 * q], pts[2 * q + 1], 3.8 * u, col);
            }
            q++;
        }
    }

    /* Legend. */
    rd_legend_entry *e = calloc((size_t)p->n_series + 1, sizeof *e);
    if (!e) {
        free(pts);
        snprintf(err, errlen, "out of memory");
        return ANCF_ERR_NOMEM;
    }
    int ne = 0;
    for (int i = 0; i < p->n_series; i++) {
        const rd_series *s = &p->series[i];
        if (!s->label) continue;
        e[ne++] = (rd_legend_entry){s->label, series_color(s), 0, s->line, s->marker, s->width};
    }
    rd_legend(r, area, e, ne, p->notes, p->n_notes, pts, np);
    free(e);
    free(pts);

    if (p->title) cv_text(c, area[0], 14 * u, p->title, fs_title, RD_INK, RD_LEFT, RD_TOP, 0);
    if (p->subtitle) cv_text(c, area[0], 14 * u + 1.25 * fs_title + 2 * u, p->subtitle, fs_sub, RD_GREY, RD_LEFT, RD_TOP, 0);
    return rd_submit(r, err, errlen);
}
