/* Legend boxes for beam views and plots, placed in the corner of an area that covers the
   fewest data points. Internal to src/render. */
#ifndef ANCF_RENDER_LEGEND_H
#define ANCF_RENDER_LEGEND_H

#include "render/render_internal.h"

typedef struct {
    const char *label;
    rd_color color;
    int swatch;          /* 1: a filled box (beam shapes), 0: a line sample with marker */
    rd_line_style line;
    rd_marker marker;
    double width;        /* line width at 1280 x 720 (0: 2) */
} rd_legend_entry;

/* Draws the entries (and notes: extra text lines below them) in a box inside area
   (x0, y0, x1, y1), at the corner with the fewest of the n pixel points pts[2i], pts[2i+1]. */
void rd_legend(rd_renderer *r, const double area[4], const rd_legend_entry *e, int n, const char *const *notes,
               int n_notes, const double *pts, int npts);

/* Draws a plot marker of radius rad at (x, y). */
void rd_marker_draw(rd_canvas *c, rd_marker m, double x, double y, double rad, rd_color col);

#endif
