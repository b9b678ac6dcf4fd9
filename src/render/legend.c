/* Legend layout and drawing, markers. */
#include "render/legend.h"

#include <math.h>

void rd_marker_draw(rd_canvas *c, rd_marker m, double x, double y, double rad, rd_color col)
{
    switch (m) {
    case RD_MARK_CIRCLE: cv_disc(c, x, y, rad, col); break;
    case RD_MARK_SQUARE: cv_rect(c, x - 0.85 * rad, y - 0.85 * rad, 1.7 * rad, 1.7 * rad, col); break;
    case RD_MARK_TRIANGLE:
        cv_triangle(c, x, y - 1.2 * rad, x + 1.05 * rad, y + 0.65 * rad, x - 1.05 * rad, y + 0.65 * rad, col);
        break;
    case RD_MARK_DIAMOND:
        cv_triangle(c, x, y - 1.25 * rad, x + 1.0 * rad, y, x, y + 1.25 * rad, col);
        cv_triangle(c, x, y - 1.25 * rad, x, y + 1.25 * rad, x - 1.0 * rad, y, col);
        break;
    default: break;
    }
}

void rd_legend(rd_renderer *r, const double area[4], const rd_legend_entry *e, int n, const char *const *notes,
               int n_notes, const double *pts, int npts)
{
    if (n + n_notes <= 0) return;
    rd_canvas *c = &r->canvas;
    const double u = rd_unit(r);
    const int fs = rd_font_px(r, 14);
    const double row = 1.45 * fs, sample = 34 * u, pad = 8 * u;
    double tw = 0;
    for (int i = 0; i < n; i++) tw = fmax(tw, sample + 8 * u + cv_text_width(c, e[i].label, fs));
    for (int i = 0; i < n_notes; i++) tw = fmax(tw, cv_text_width(c, notes[i], fs));
    const double w = tw + 2 * pad, h = (n + n_notes) * row + 2 * pad - 0.3 * fs;
    const double m = 10 * u;
    /* candidate corners: top right, top left, bottom right, bottom left */
    const double cx[4] = {area[2] - m - w, area[0] + m, area[2] - m - w, area[0] + m};
    const double cy[4] = {area[1] + m, area[1] + m, area[3] - m - h, area[3] - m - h};
    int best = 0, best_count = -1;
    for (int k = 0; k < 4; k++) {
        int count = 0;
        for (int i = 0; i < npts; i++) {
            const double px = pts[2 * i], py = pts[2 * i + 1];
            if (px >= cx[k] - m && px <= cx[k] + w + m && py >= cy[k] - m && py <= cy[k] + h + m) count++;
        }
        if (best_count < 0 || count < best_count) {
            best = k;
            best_count = count;
        }
    }
    const double x = cx[best], y = cy[best];
    cv_rect(c, x, y, w, h, rd_rgb(255, 255, 255));
    cv_rect_outline(c, x, y, w, h, fmax(1.0, u), rd_rgb(190, 190, 190));
    for (int i = 0; i < n; i++) {
        const double yc = y + pad + (i + 0.5) * row - 0.15 * fs;
        const double x0 = x + pad, x1 = x0 + sample;
        if (e[i].swatch) {
            cv_rect(c, x0, yc - 0.3 * fs, sample, 0.6 * fs, e[i].color);
        } else {
            const double lw = (e[i].width > 0 ? e[i].width : 2.0) * u;
            const double seg[4] = {x0, yc, x1, yc};
            if (e[i].line == RD_LINE_SOLID)
                cv_polyline(c, seg, 2, lw, e[i].color, 0);
            else if (e[i].line == RD_LINE_DASHED)
                cv_polyline_dashed(c, seg, 2, lw, e[i].color, 8 * u, 5 * u);
            else if (e[i].line == RD_LINE_DOTTED)
                cv_polyline_dashed(c, seg, 2, lw, e[i].color, 2 * u, 4 * u);
            rd_marker_draw(c, e[i].marker, 0.5 * (x0 + x1), yc, 4.0 * u, e[i].color);
        }
        cv_text(c, x1 + 8 * u, yc, e[i].label, fs, RD_INK, RD_LEFT, RD_MIDDLE, 0);
    }
    for (int i = 0; i < n_notes; i++) {
        const double yc = y + pad + (n + i + 0.5) * row - 0.15 * fs;
        cv_text(c, x + pad, yc, notes[i], fs, RD_INK, RD_LEFT, RD_MIDDLE, 0);
    }
}
