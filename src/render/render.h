/* Off-screen rendering of beam states and line plots into images, on the CPU (Mesa llvmpipe
   through OSMesa or EGL surfaceless), and PNG output. The one header the app includes from
   src/render; no GL, EGL, FreeType or libpng type appears here. Drawing reads a const view of
   the state (model + coordinates) and never calls a solver. One renderer per process at a
   time; not thread-safe. */
#ifndef ANCF_RENDER_H
#define ANCF_RENDER_H

#include <stddef.h>

#include "core/status.h"
#include "fem/sampling.h"

/* --- renderer ---------------------------------------------------------------------------- */

typedef enum { RD_BACKEND_AUTO, RD_BACKEND_OSMESA, RD_BACKEND_EGL } rd_backend;

#define RD_MIN_SIZE 64
#define RD_MAX_SIDE 8192
#define RD_MAX_PIXELS (7680L * 4320L) /* 8K UHD */

typedef struct {
    rd_backend backend; /* AUTO: the environment variable ANCF_GL_BACKEND (osmesa | egl), else
                           OSMesa, then EGL, whichever is compiled in and works */
    int width, height;  /* pixels, checked by rd_check_size */
    int samples;        /* MSAA samples: 4 by default, 1 = off (clamped to what GL offers) */
} rd_options;

/* Defaults: AUTO, 1280 x 720, 4 samples. */
rd_options rd_default_options(void);

/* Parses "auto" | "osmesa" | "egl"; 0 if unknown. */
int rd_backend_parse(const char *s, rd_backend *out);
/* 1 if the backend was compiled in (AUTO: if any was). */
int rd_backend_compiled(rd_backend b);

/* 1 if w x h is a valid image size (RD_MIN_SIZE..RD_MAX_SIDE per side, at most RD_MAX_PIXELS),
   else 0 with the reason in err. */
int rd_check_size(int w, int h, char *err, size_t errlen);

typedef struct rd_renderer rd_renderer;

/* Creates the GL context, framebuffers, shaders and font. Returns ANCF_ERR_INVALID (bad size),
   ANCF_ERR_UNSUPPORTED (no GL context could be created: the message says why for each
   backend tried), ANCF_ERR_NOMEM, or ANCF_OK with *out set. */
ancf_status rd_renderer_create(const rd_options *opt, rd_renderer **out, char *err, size_t errlen);
/* Frees everything (NULL ignored). */
void rd_renderer_free(rd_renderer *r);
/* Changes the image size (framebuffers are reallocated). */
ancf_status rd_renderer_resize(rd_renderer *r, int width, int height, char *err, size_t errlen);
/* "osmesa" or "egl"; and GL_RENDERER / GL_VERSION of the context. */
const char *rd_renderer_backend(const rd_renderer *r);
const char *rd_renderer_gl_info(const rd_renderer *r);

/* An RGBA8 image, rows top to bottom, stride 4 * width. */
typedef struct {
    int width, height;
    unsigned char *rgba;
} rd_image;

/* The pixels of the last drawing (owned by the renderer; valid until the next draw, resize
   or free). */
ancf_status rd_renderer_pixels(rd_renderer *r, rd_image *img);

/* --- beam views ---------------------------------------------------------------------------- */

typedef enum { RD_FIELD_NONE, RD_FIELD_N, RD_FIELD_M, RD_FIELD_STRAIN, RD_FIELD_CURVATURE, RD_FIELD_COUNT } rd_field;

/* Parses "N" | "M" | "strain" | "curvature" | "none" (exact); 0 if unknown. */
int rd_field_parse(const char *s, rd_field *out);
/* Short name ("N"), long name ("normal force"), unit ("N", "N m", "-", "1/m"). */
const char *rd_field_name(rd_field f);
const char *rd_field_title(rd_field f);
const char *rd_field_unit(rd_field f);
/* The field's value in a sample (0 for RD_FIELD_NONE). */
double rd_field_value(rd_field f, const ancf_sample *s);

typedef enum { RD_MAP_AUTO, RD_MAP_SEQUENTIAL, RD_MAP_DIVERGING } rd_map_kind;

/* One configuration of a beam: the model (reference, supports, loads) and its full
   coordinates q (ndof). */
typedef struct {
    const ancf_model *model;
    const double *q;
    double load_factor; /* scales the loads drawn with this configuration */
    const char *label;  /* legend entry / tag (NULL: none) */
} rd_config;

typedef struct {
    const rd_config *configs; /* drawn in order; supports and loads on the last one */
    int n_configs;
    rd_field field;
    rd_map_kind map;     /* AUTO: diverging (symmetric about 0) when rd_field_is_signed,
                            else sequential over [min, max] */
    int fixed_range;     /* 1: colour bar over range[0..1] (e.g. the same in every frame) */
    double range[2];
    int fixed_box;       /* 1: frame at least box (x0, y0, x1, y1, metres), with room for the
                            load arrows on their sides, so that every frame of an animation
                            has the same view (see rd_beam_bounds) */
    double box[4];
    int ghost_reference; /* draw the reference shape of the first configuration (default 1) */
    int show_supports, show_loads; /* default 1 */
    int samples_per_element; /* intervals per element along the centreline, 0 = automatic
                                (about 512 along the beam, at least 2 per element); the
                                field's range is sharpened between samples by a local search */
    double min_width_px; /* ribbon: the section height to scale, at least this wide (default 6) */
    const char *title;    /* NULL: "<scene name>: <field title>" */
    const char *subtitle; /* NULL: formulation, elements, load factor and the field's range */
} rd_beam_view;

/* Defaults: no configurations, field none, AUTO map, ghost, supports and loads shown. */
void rd_beam_view_defaults(rd_beam_view *v);

/* What a beam drawing used. */
typedef struct {
    double data_min, data_max; /* the field over all sampled points of all configurations */
    double bar_min, bar_max;   /* colour bar limits */
    rd_map_kind map;           /* the resolved map */
    double view[4];            /* world rectangle of the plot area: x0, y0, x1, y1 (m) */
} rd_beam_info;

/* 1 if a field over [lo, hi] counts as signed (drawn with the diverging map, symmetric about
   zero): both signs occur and the smaller side reaches 1 % of the larger. */
int rd_field_is_signed(double lo, double hi);

/* Bounding box (x0, y0, x1, y1, metres) of the view's configurations (and the ghosted
   reference) including the section's half height; the union over all frames of an
   animation, passed as fixed_box, keeps the view still. */
void rd_beam_bounds(const rd_beam_view *v, double box[4]);

/* Range of the view's field over its configurations, sampled as rd_draw_beam samples them
   (for a colour bar shared by several frames). */
void rd_beam_field_range(const rd_beam_view *v, double *min, double *max);

/* Draws the view: framed in metres with equal aspect, ghosted reference, ribbons coloured by
   the field, colour bar, supports, loads, title. Fills info when not NULL. */
ancf_status rd_draw_beam(rd_renderer *r, const rd_beam_view *v, rd_beam_info *info, char *err, size_t errlen);

/* --- line plots ------------------------------------------------------------------------------ */

typedef enum { RD_LINE_SOLID, RD_LINE_DASHED, RD_LINE_DOTTED, RD_LINE_NONE } rd_line_style;
typedef enum { RD_MARK_NONE, RD_MARK_CIRCLE, RD_MARK_SQUARE, RD_MARK_TRIANGLE, RD_MARK_DIAMOND } rd_marker;

typedef struct {
    const double *x, *y; /* n points; non-finite points (and <= 0 on log axes) are skipped */
    int n;
    const char *label;   /* legend entry (NULL: not in the legend) */
    int color;           /* palette index (rd_palette), -1 black */
    rd_line_style line;
    rd_marker marker;
    double width;        /* line width in pixels at 1280 x 720 (0: 2); draw wide series first
                            to keep coinciding curves visible */
} rd_series;

typedef struct {
    const char *title, *subtitle;
    const char *x_quantity, *x_unit; /* axis label "quantity [unit]", unit scaled with the ticks */
    const char *y_quantity, *y_unit;
    int x_log, y_log;
    const rd_series *series;
    int n_series;
    const char *const *notes; /* extra lines under the legend (NULL-free, n_notes) */
    int n_notes;
} rd_plot;

/* Draws the plot: nice ticks (decades on log axes), grid, labels, legend placed where it
   covers the fewest points. ANCF_ERR_INVALID when no series has a drawable point. */
ancf_status rd_draw_plot(rd_renderer *r, const rd_plot *p, char *err, size_t errlen);

/* --- PNG ---------------------------------------------------------------------------------------- */

typedef struct {
    const char *key, *value;
} rd_png_text;

typedef struct {
    int level;               /* zlib level 0..9 (default 6) */
    const rd_png_text *text; /* tEXt chunks (Latin-1 keys, UTF-8 values go to iTXt) */
    int n_text;
    int fail_after_rows;     /* testing: > 0 makes the write fail after that many rows */
} rd_png_options;

/* Defaults: level 6, no text. */
rd_png_options rd_png_default_options(void);

/* Writes img as an 8-bit RGB PNG to path atomically: into a temporary file in the same
   directory, renamed over path only when complete, so a failure leaves no file and never
   replaces an existing good one. ANCF_ERR_IO with the reason in err on failure. */
ancf_status rd_png_write(const char *path, const rd_image *img, const rd_png_options *opt, char *err,
                         size_t errlen);

/* Reads a PNG (any format libpng decodes) into a newly allocated RGBA8 image (free with
   rd_image_free). */
ancf_status rd_png_read(const char *path, rd_image *img, char *err, size_t errlen);
/* Reads one tEXt/iTXt value of a PNG into buf; 0 if absent. */
int rd_png_read_text(const char *path, const char *key, char *buf, size_t n);
void rd_image_free(rd_image *img);

#endif
