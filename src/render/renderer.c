/* Renderer lifecycle: backend choice, GL set-up, image size, frame submission, readback;
   field names and the axis helper shared by beam views and plots. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/render_internal.h"

rd_options rd_default_options(void)
{
    rd_options o = {RD_BACKEND_AUTO, 1280, 720, 4};
    return o;
}

int rd_backend_parse(const char *s, rd_backend *out)
{
    static const char *const names[] = {"auto", "osmesa", "egl"};
    for (int i = 0; i < 3; i++)
        if (strcmp(s, names[i]) == 0) {
            *out = (rd_backend)i;
            return 1;
        }
    return 0;
}

int rd_backend_compiled(rd_backend b)
{
    if (b == RD_BACKEND_AUTO) return rd_glctx_backend_for(RD_BACKEND_OSMESA) || rd_glctx_backend_for(RD_BACKEND_EGL);
    return rd_glctx_backend_for(b) != NULL;
}

int rd_check_size(int w, int h, char *err, size_t errlen)
{
    if (w < RD_MIN_SIZE || h < RD_MIN_SIZE || w > RD_MAX_SIDE || h > RD_MAX_SIDE) {
        snprintf(err, errlen, "image size %dx%d: each side must be %d to %d pixels", w, h, RD_MIN_SIZE, RD_MAX_SIDE);
        return 0;
    }
    if ((long)w * h > RD_MAX_PIXELS) {
        snprintf(err, errlen, "image size %dx%d: at most %ld pixels (7680x4320)", w, h, (long)RD_MAX_PIXELS);
        return 0;
    }
    return 1;
}

/* Tries one backend: context, GL set-up, font, framebuffers. */
static ancf_status try_backend(rd_renderer *r, const rd_glctx_backend *be, char *err, size_t errlen)
{
    r->ctx = be->create(err, errlen);
    if (!r->ctx) return ANCF_ERR_UNSUPPORTED;
    r->backend = be;
    if (!rd_gpu_init(&r->gpu, be->getproc, err, errlen)) return ANCF_ERR_UNSUPPORTED;
    if (!rd_gpu_target(&r->gpu, r->width, r->height, r->samples, err, errlen)) return ANCF_ERR_INVALID;
    return ANCF_OK;
}

static void release_gl(rd_renderer *r)
{
    if (r->ctx) {
        rd_gpu_free(&r->gpu);
        r->backend->destroy(r->ctx);
    }
    r->ctx = NULL;
    r->backend = NULL;
}

ancf_status rd_renderer_create(const rd_options *opt, rd_renderer **out, char *err, size_t errlen)
{
    const rd_options def = rd_default_options();
    const rd_options *o = opt ? opt : &def;
    *out = NULL;
    if (!rd_check_size(o->width, o->height, err, errlen)) return ANCF_ERR_INVALID;
    rd_backend want = o->backend;
    if (want == RD_BACKEND_AUTO) {
        const char *env = getenv("ANCF_GL_BACKEND");
        if (env && *env && !rd_backend_parse(env, &want)) {
            snprintf(err, errlen, "ANCF_GL_BACKEND=%s: expected auto, osmesa or egl", env);
            return ANCF_ERR_INVALID;
        }
    }
    const rd_backend order_auto[2] = {RD_BACKEND_OSMESA, RD_BACKEND_EGL};
    const rd_backend *order = want == RD_BACKEND_AUTO ? order_auto : &want;
    const int n_order = want == RD_BACKEND_AUTO ? 2 : 1;

    rd_renderer *r = calloc(1, sizeof *r);
    if (!r) {
        snprintf(err, errlen, "out of memory");
        return ANCF_ERR_NOMEM;
    }
    r->width = o->width;
    r->height = o->height;
    r->samples = o->samples > 0 ? o->samples : 4;
    r->font = rd_font_create(err, errlen);
    if (!r->font) {
        free(r);
        return ANCF_ERR_UNSUPPORTED;
    }
    r->canvas.font = r->font;
    char why[1024] = "";
    ancf_status st = ANCF_ERR_UNSUPPORTED;
    for (int i = 0; i < n_order; i++) {
        const rd_glctx_backend *be = rd_glctx_backend_for(order[i]);
        char e[400];
        if (!be) {
            snprintf(e, sizeof e, "%s: not compiled in", order[i] == RD_BACKEND_OSMESA ? "osmesa" : "egl");
            st = ANCF_ERR_UNSUPPORTED;
        } else {
            st = try_backend(r, be, e, sizeof e);
            if (st == ANCF_OK) break;
            release_gl(r);
        }
        const size_t len = strlen(why);
        snprintf(why + len, sizeof why - len, "%s%s", len ? "; " : "", e);
        if (st == ANCF_ERR_INVALID) break;
    }
    if (st != ANCF_OK) {
        snprintf(err, errlen, "%s%s", st == ANCF_ERR_UNSUPPORTED ? "no OpenGL 3.3 context: " : "", why);
        rd_renderer_free(r);
        return st;
    }
    r->pixels = malloc(4 * (size_t)r->width * (size_t)r->height);
    if (!r->pixels) {
        snprintf(err, errlen, "out of memory for a %dx%d image", r->width, r->height);
        rd_renderer_free(r);
        return ANCF_ERR_NOMEM;
    }
    *out = r;
    return ANCF_OK;
}

void rd_renderer_free(rd_renderer *r)
{
    if (!r) return;
    release_gl(r);
    cv_free(&r->canvas);
    rd_font_free(r->font);
    free(r->pixels);
    free(r);
}

ancf_status rd_renderer_resize(rd_renderer *r, int width, int height, char *err, size_t errlen)
{
    if (!rd_check_size(width, height, err, errlen)) return ANCF_ERR_INVALID;
    if (width == r->width && height == r->height) return ANCF_OK;
    unsigned char *p = malloc(4 * (size_t)width * (size_t)height);
    if (!p) {
        snprintf(err, errlen, "out of memory for a %dx%d image", width, height);
        return ANCF_ERR_NOMEM;
    }
    if (!rd_gpu_target(&r->gpu, width, height, r->samples, err, errlen)) {
        free(p);
        /* restore the previous target */
        char e2[64];
        rd_gpu_target(&r->gpu, r->width, r->height, r->samples, e2, sizeof e2);
        return ANCF_ERR_INVALID;
    }
    free(r->pixels);
    r->pixels = p;
    r->width = width;
    r->height = height;
    r->have_pixels = r->drawn = 0;
    return ANCF_OK;
}

const char *rd_renderer_backend(const rd_renderer *r) { return r->backend ? r->backend->name : "none"; }
const char *rd_renderer_gl_info(const rd_renderer *r) { return r->gpu.info; }

ancf_status rd_renderer_pixels(rd_renderer *r, rd_image *img)
{
    if (!r->drawn) return ANCF_ERR_INVALID;
    if (!r->have_pixels) {
        if (!rd_gpu_read(&r->gpu, r->pixels)) return ANCF_ERR_NOMEM;
        r->have_pixels = 1;
    }
    img->width = r->width;
    img->height = r->height;
    img->rgba = r->pixels;
    return ANCF_OK;
}

void rd_begin(rd_renderer *r)
{
    cv_reset(&r->canvas, r->width, r->height, rd_rgb(255, 255, 255));
    r->have_pixels = r->drawn = 0;
}

ancf_status rd_submit(rd_renderer *r, char *err, size_t errlen)
{
    if (r->canvas.failed) {
        snprintf(err, errlen, "out of memory while drawing (or the glyph atlas is full)");
        return ANCF_ERR_NOMEM;
    }
    if (!rd_gpu_draw(&r->gpu, &r->canvas, r->font, err, errlen)) return ANCF_ERR_IO;
    r->drawn = 1;
    return ANCF_OK;
}

double rd_unit(const rd_renderer *r)
{
    const double u = fmin(r->width / 1280.0, r->height / 720.0);
    return u < 0.6 ? 0.6 : u > 4 ? 4 : u;
}

int rd_font_px(const rd_renderer *r, double nominal)
{
    const int px = (int)lround(nominal * rd_unit(r));
    return px < 10 ? 10 : px;
}

/* --- fields ---------------------------------------------------------------------------------- */

static const char *const k_field_names[RD_FIELD_COUNT] = {"none", "N", "M", "strain", "curvature"};
static const char *const k_field_titles[RD_FIELD_COUNT] = {"no field", "normal force N", "bending moment M",
                                                           "axial strain", "curvature"};
static const char *const k_field_units[RD_FIELD_COUNT] = {"", "N", "N m", "-", "1/m"};

int rd_field_parse(const char *s, rd_field *out)
{
    for (int i = 0; i < RD_FIELD_COUNT; i++)
        if (strcmp(s, k_field_names[i]) == 0) {
            *out = (rd_field)i;
            return 1;
        }
    return 0;
}

const char *rd_field_name(rd_field f) { return f >= 0 && f < RD_FIELD_COUNT ? k_field_names[f] : "?"; }
const char *rd_field_title(rd_field f) { return f >= 0 && f < RD_FIELD_COUNT ? k_field_titles[f] : "?"; }
const char *rd_field_unit(rd_field f) { return f >= 0 && f < RD_FIELD_COUNT ? k_field_units[f] : ""; }

double rd_field_value(rd_field f, const ancf_sample *s)
{
    switch (f) {
    case RD_FIELD_N: return s->N;
    case RD_FIELD_M: return s->M;
    case RD_FIELD_STRAIN: return s->strain;
    case RD_FIELD_CURVATURE: return s->curvature;
    default: return 0;
    }
}

/* --- axes ---------------------------------------------------------------------------------------- */

double rd_draw_axis(rd_renderer *r, const double rect[4], int side, const rd_ticks *t, rd_axis_map map,
                    const void *ctx, int grid)
{
    rd_canvas *c = &r->canvas;
    const double u = rd_unit(r);
    const int fs = rd_font_px(r, 14);
    const double tick = 6 * u, lw = fmax(1.0, u);
    double extent = 0;
    for (int pass = 0; pass < 2; pass++) {
        const int n = pass ? t->n : t->n_minor;
        const double *v = pass ? t->v : t->minor;
        for (int i = 0; i < n; i++) {
            const double p = map(v[i], ctx);
            const double len = pass ? tick : 0.6 * tick;
            if (side == 0) {
                if (p < rect[0] - 0.5 || p > rect[2] + 0.5) continue;
                if (grid && pass) cv_line(c, p, rect[1], p, rect[3], lw, RD_GRID);
                cv_line(c, p, rect[3], p, rect[3] + len, lw, RD_INK);
            } else {
                if (p < rect[1] - 0.5 || p > rect[3] + 0.5) continue;
                if (grid && pass) cv_line(c, rect[0], p, rect[2], p, lw, RD_GRID);
                if (side == 1)
                    cv_line(c, rect[0] - len, p, rect[0], p, lw, RD_INK);
                else
                    cv_line(c, rect[2], p, rect[2] + len, p, lw, RD_INK);
            }
            if (!pass) continue;
            char lab[64];
            rd_tick_label(t, v[i], lab, sizeof lab);
            if (side == 0) {
                cv_text(c, p, rect[3] + tick + 3 * u, lab, fs, RD_INK, RD_CENTER, RD_TOP, 0);
                extent = fmax(extent, tick + 3 * u + fs * 1.2);
            } else if (side == 1) {
                const double w = cv_text(c, rect[0] - tick - 4 * u, p, lab, fs, RD_INK, RD_RIGHT, RD_MIDDLE, 0);
                extent = fmax(extent, tick + 4 * u + w);
            } else {
                const double w = cv_text(c, rect[2] + tick + 4 * u, p, lab, fs, RD_INK, RD_LEFT, RD_MIDDLE, 0);
                extent = fmax(extent, tick + 4 * u + w);
            }
        }
    }
    return extent;
}
