/* The renderer object shared by the drawing files (beam_view.c, plot.c) and helpers for the
   page layout they share. Internal to src/render. */
#ifndef ANCF_RENDER_INTERNAL_H
#define ANCF_RENDER_INTERNAL_H

#include "render/canvas.h"
#include "render/font.h"
#include "render/glctx.h"
#include "render/gpu.h"
#include "render/render.h"
#include "render/ticks.h"

struct rd_renderer {
    const rd_glctx_backend *backend;
    rd_glctx *ctx;
    rd_gpu gpu;
    rd_font *font;
    rd_canvas canvas;
    int width, height, samples;
    unsigned char *pixels; /* 4 * width * height, valid when have_pixels */
    int have_pixels, drawn;
};

/* Starts a frame: empties the canvas (white background). */
void rd_begin(rd_renderer *r);
/* Draws the canvas into the framebuffer. */
ancf_status rd_submit(rd_renderer *r, char *err, size_t errlen);

/* Layout unit: 1 at 1280 x 720, scaled with the image (0.6 to 4). */
double rd_unit(const rd_renderer *r);
/* Font size in pixels for a nominal size at 1280 x 720 (at least 10). */
int rd_font_px(const rd_renderer *r, double nominal);

/* Common colours. */
#define RD_INK rd_rgb(20, 20, 20)
#define RD_GREY rd_rgb(110, 110, 110)
#define RD_GRID rd_rgb(228, 228, 228)

/* Draws one axis' ticks and labels along a side of the rectangle (x0, y0, x1, y1) in pixels:
   side 0 bottom, 1 left, 2 right; map takes a value to the pixel coordinate along the side.
   Draws grid lines across the rectangle when grid is set. Returns the label extent (pixels
   away from the side) so the axis title can be placed beyond it. */
typedef double (*rd_axis_map)(double v, const void *ctx);
double rd_draw_axis(rd_renderer *r, const double rect[4], int side, const rd_ticks *ticks, rd_axis_map map,
                    const void *ctx, int grid);

#endif
