/* Render benchmark (meson benchmark): median time per frame, split into drawing (geometry,
   text, MSAA resolve), readback and PNG encoding + atomic write, at 1280x720 and 1920x1080 and
   several PNG levels; and frames per second of an animation of a 128-element beam (load steps
   of the cantilever; the pendulum will replace it when dynamics lands).
   usage: bench_render SCENE.json [OUT_DIR] [FRAMES] [SAMPLES] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/timer.h"
#include "io/scene_io.h"
#include "render/render.h"
#include "solve/statics.h"

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

typedef struct {
    ancf_model *m;
    ancf_newton nw;
    double *u;
} solved;

static int solve(const char *path, const char *ov, solved *s)
{
    ancf_scene_def def;
    char err[512];
    const char *o[1] = {ov};
    if (ancf_scene_load_file(path, o, ov ? 1 : 0, &def, err, sizeof err) != ANCF_OK ||
        ancf_model_build(&def, &s->m, err, sizeof err) != ANCF_OK || ancf_newton_init(&s->nw, s->m, NULL) != ANCF_OK) {
        fprintf(stderr, "%s\n", err);
        return 0;
    }
    s->u = ancf_calloc((size_t)s->m->neq + 1, sizeof *s->u);
    ancf_static_options so;
    ancf_static_options_from_def(&def.study, &so);
    ancf_static_result res;
    ancf_static_solve(&s->nw, &so, s->u, &res);
    ancf_model_expand(s->m, s->u, s->nw.q);
    return 1;
}

/* Times n frames of view v written to path: medians of draw, readback, png (ms). */
static int time_frames(rd_renderer *r, const rd_beam_view *v, const char *path, int level, int n, double out[3])
{
    double *t = calloc(3 * (size_t)n, sizeof *t);
    char err[512];
    rd_png_options po = rd_png_default_options();
    po.level = level;
    for (int i = -2; i < n; i++) { /* two warm-up frames */
        const double t0 = ancf_now();
        if (rd_draw_beam(r, v, NULL, err, sizeof err) != ANCF_OK) {
            fprintf(stderr, "%s\n", err);
            free(t);
            return 0;
        }
        rd_image img;
        const double t1 = ancf_now();
        rd_renderer_pixels(r, &img);
        const double t2 = ancf_now();
        if (rd_png_write(path, &img, &po, err, sizeof err) != ANCF_OK) {
            fprintf(stderr, "%s\n", err);
            free(t);
            return 0;
        }
        const double t3 = ancf_now();
        if (i < 0) continue;
        t[i] = 1e3 * (t1 - t0);
        t[n + i] = 1e3 * (t2 - t1);
        t[2 * n + i] = 1e3 * (t3 - t2);
    }
    for (int k = 0; k < 3; k++) out[k] = median(t + k * n, n);
    free(t);
    return 1;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_render SCENE.json [OUT_DIR] [FRAMES] [SAMPLES]\n");
        return 2;
    }
    const char *dir = argc >= 3 ? argv[2] : "/tmp";
    const int n = argc >= 4 ? atoi(argv[3]) : 30;
    rd_options o = rd_default_options();
    if (argc >= 5) o.samples = atoi(argv[4]);
    rd_renderer *r = NULL;
    char err[1024];
    const ancf_status st = rd_renderer_create(&o, &r, err, sizeof err);
    if (st != ANCF_OK) {
        printf("%s%s\n", err, st == ANCF_ERR_UNSUPPORTED ? ": skipping" : "");
        return st == ANCF_ERR_UNSUPPORTED ? 77 : 1;
    }
    printf("renderer: %s, %s, %d samples per pixel\n", rd_renderer_backend(r), rd_renderer_gl_info(r), o.samples);
    solved s16, s128;
    if (!solve(argv[1], NULL, &s16) || !solve(argv[1], "beam.elements=128", &s128)) return 1;
    char path[512];
    snprintf(path, sizeof path, "%s/bench_render.png", dir);
    printf("median of %d frames, ms: draw = geometry + text + MSAA resolve; read = glReadPixels;\n"
           "png = encode + atomic write\n", n);
    printf("%-10s %-9s %5s %8s %8s %8s %9s\n", "size", "elements", "level", "draw", "read", "png", "total");
    const int sizes[2][2] = {{1280, 720}, {1920, 1080}};
    const int levels[3] = {1, 6, 9};
    for (int si = 0; si < 2; si++) {
        if (rd_renderer_resize(r, sizes[si][0], sizes[si][1], err, sizeof err) != ANCF_OK) return 1;
        for (int li = 0; li < 3; li++) {
            const rd_config cfg = {s16.m, s16.nw.q, 1.0, NULL};
            rd_beam_view v;
            rd_beam_view_defaults(&v);
            v.configs = &cfg;
            v.n_configs = 1;
            v.field = RD_FIELD_M;
            double t[3];
            if (!time_frames(r, &v, path, levels[li], n, t)) return 1;
            char sz[32];
            snprintf(sz, sizeof sz, "%dx%d", sizes[si][0], sizes[si][1]);
            printf("%-10s %-9d %5d %8.2f %8.2f %8.2f %9.2f\n", sz, 16, levels[li], t[0], t[1], t[2], t[0] + t[1] + t[2]);
        }
    }
    /* animation stand-in: 128 elements, a new state every frame is not needed for timing */
    if (rd_renderer_resize(r, 1280, 720, err, sizeof err) != ANCF_OK) return 1;
    const rd_config cfg = {s128.m, s128.nw.q, 1.0, NULL};
    rd_beam_view v;
    rd_beam_view_defaults(&v);
    v.configs = &cfg;
    v.n_configs = 1;
    v.field = RD_FIELD_M;
    v.fixed_range = 1;
    v.range[0] = -2e6;
    v.range[1] = 0;
    double t[3];
    if (!time_frames(r, &v, path, 6, n, t)) return 1;
    printf("animation, 128 elements, 1280x720, PNG level 6: draw %.2f + read %.2f + png %.2f = %.2f ms per frame"
           " = %.1f frames/s\n", t[0], t[1], t[2], t[0] + t[1] + t[2], 1e3 / (t[0] + t[1] + t[2]));
    remove(path);
    ancf_free(s16.u);
    ancf_free(s128.u);
    ancf_newton_free(&s16.nw);
    ancf_newton_free(&s128.nw);
    ancf_model_free(s16.m);
    ancf_model_free(s128.m);
    rd_renderer_free(r);
    return 0;
}
