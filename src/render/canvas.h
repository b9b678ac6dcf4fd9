/* A 2-D command list in pixel coordinates (origin top left, y down): filled triangles with a
   flat colour or a colour-map value per vertex, thick polylines, discs, arrows and text. It
   only records vertices; gpu.c draws them in order. Internal to src/render. */
#ifndef ANCF_RENDER_CANVAS_H
#define ANCF_RENDER_CANVAS_H

#include <stddef.h>

#include "render/font.h"

typedef struct {
    unsigned char r, g, b, a;
} rd_color;

/* One vertex for both programs: geometry uses (a, b) = (colour-map t, map row; row -1: flat
   colour), text uses (a, b) = atlas texel coordinates. */
typedef struct {
    float x, y, a, b;
    unsigned char rgba[4];
} rd_vertex;

typedef struct {
    int text; /* 0 geometry program, 1 text program */
    size_t first, count;
} rd_draw_cmd;

typedef struct {
    rd_vertex *v;
    size_t n, cap;
    rd_draw_cmd *cmd;
    size_t ncmd, capcmd;
    rd_font *font;
    int width, height;
    rd_color background;
    int failed; /* an allocation failed: the frame is incomplete */
} rd_canvas;

enum { RD_LEFT = -1, RD_CENTER = 0, RD_RIGHT = 1 };              /* horizontal anchor */
enum { RD_TOP = -1, RD_MIDDLE = 0, RD_BASELINE = 1, RD_BOTTOM = 2 }; /* vertical anchor */

/* Empties the list for a new frame of w x h pixels on background bg. */
void cv_reset(rd_canvas *c, int w, int h, rd_color bg);
/* Frees the arrays (not the font). */
void cv_free(rd_canvas *c);

static inline rd_color rd_rgb(int r, int g, int b)
{
    rd_color c = {(unsigned char)r, (unsigned char)g, (unsigned char)b, 255};
    return c;
}

/* Flat triangle. */
void cv_triangle(rd_canvas *c, double x0, double y0, double x1, double y1, double x2, double y2, rd_color col);
/* Triangle coloured by colour map row `map` at values t0..t2 in [0, 1]. */
void cv_triangle_map(rd_canvas *c, const double xy[6], const double t[3], int map);
/* Axis-aligned filled rectangle. */
void cv_rect(rd_canvas *c, double x, double y, double w, double h, rd_color col);
/* Rectangle outline of line width lw, drawn inside the rectangle. */
void cv_rect_outline(rd_canvas *c, double x, double y, double w, double h, double lw, rd_color col);
/* Polyline of n points xy[2i], xy[2i+1] with mitred joins (bevelled when sharp). */
void cv_polyline(rd_canvas *c, const double *xy, int n, double width, rd_color col, int closed);
/* Dashed polyline: dash and gap lengths in pixels measured along the line. */
void cv_polyline_dashed(rd_canvas *c, const double *xy, int n, double width, rd_color col, double dash,
                        double gap);
/* Straight segment with square-cut ends. */
void cv_line(rd_canvas *c, double x0, double y0, double x1, double y1, double width, rd_color col);
/* Filled disc, and circle outline. */
void cv_disc(rd_canvas *c, double cx, double cy, double r, rd_color col);
void cv_circle(rd_canvas *c, double cx, double cy, double r, double width, rd_color col);
/* Arrow from (x0, y0) to its tip (x1, y1): shaft of width w and a head of length hl. */
void cv_arrow(rd_canvas *c, double x0, double y0, double x1, double y1, double w, double hl, rd_color col);

/* Draws UTF-8 text anchored at (x, y); rotate = 1 turns it 90 degrees counter-clockwise (text
   reads bottom to top; the anchors then refer to the rotated box). Returns the width. */
double cv_text(rd_canvas *c, double x, double y, const char *s, int size, rd_color col, int halign, int valign,
               int rotate);
/* cv_text (unrotated) over a filled box of colour bg with a margin of pad pixels. */
double cv_text_boxed(rd_canvas *c, double x, double y, const char *s, int size, rd_color col, rd_color bg,
                     double pad, int halign, int valign);
/* Width of the text in pixels at a size. */
double cv_text_width(rd_canvas *c, const char *s, int size);

#endif
