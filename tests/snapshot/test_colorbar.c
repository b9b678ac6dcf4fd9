/* The colour bar of a beam view spans exactly the field's range, computed here independently
   from the model (dense sampling of every element with the fem layer): [min, max] for a
   one-signed field with the sequential map, [-max|v|, max|v|] for a signed one with the
   diverging map. Skips (77) when no OpenGL context can be created.
   usage: test_colorbar CANTILEVER.json RING.json */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/alloc.h"
#include "fem/sampling.h"
#include "io/scene_io.h"
#include "render/render.h"
#include "solve/statics.h"
#include "test_macros.h"

typedef struct {
    ancf_model *m;
    ancf_newton nw;
    double *u;
} solved;

static int solve(const char *path, const char *override, solved *s)
{
    ancf_scene_def def;
    char err[512];
    const char *ov[1] = {override};
    if (ancf_scene_load_file(path, ov, override ? 1 : 0, &def, err, sizeof err) != ANCF_OK ||
        ancf_model_build(&def, &s->m, err, sizeof err) != ANCF_OK) {
        fprintf(stderr, "%s\n", err);
        return 0;
    }
    if (ancf_newton_init(&s->nw, s->m, NULL) != ANCF_OK) return 0;
    s->u = ancf_calloc((size_t)s->m->neq + 1, sizeof *s->u);
    ancf_static_options o;
    ancf_static_options_from_def(&def.study, &o);
    ancf_static_result res;
    if (ancf_static_solve(&s->nw, &o, s->u, &res) != ANCF_OK) return 0;
    ancf_model_expand(s->m, s->u, s->nw.q);
    return 1;
}

static void solved_free(solved *s)
{
    ancf_newton_free(&s->nw);
    ancf_free(s->u);
    ancf_model_free(s->m);
}

/* min and max of field f over 401 points per element */
static void dense_range(const ancf_model *m, const double *q, rd_field f, double *lo, double *hi)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    for (int e = 0; e < m->n_elements; e++)
        for (int j = 0; j <= 400; j++) {
            ancf_sample s;
            ancf_sample_element(m, q, e, m->refs[e].L * j / 400.0, &s);
            const double v = rd_field_value(f, &s);
            *lo = fmin(*lo, v);
            *hi = fmax(*hi, v);
        }
}

/* expect_signed: 1 / 0, or -1 to decide from the dense range */
static void check(rd_renderer *r, const char *name, const solved *s, rd_field f, int expect_signed)
{
    const rd_config cfg = {s->m, s->nw.q, 1.0, NULL};
    rd_beam_view v;
    rd_beam_view_defaults(&v);
    v.configs = &cfg;
    v.n_configs = 1;
    v.field = f;
    rd_beam_info info;
    char err[256];
    ENSURE(rd_draw_beam(r, &v, &info, err, sizeof err) == ANCF_OK);
    double lo, hi;
    dense_range(s->m, s->nw.q, f, &lo, &hi);
    const double span = hi - lo, big = fmax(fabs(lo), fabs(hi));
    /* The renderer sharpens its sampled extremes by a local search; the dense sampling here
       (401 points per element) resolves an interior extreme to well below 1e-5 of the span. */
    const double tol = 1e-5 * span;
    if (expect_signed < 0) expect_signed = rd_field_is_signed(lo, hi);
    printf("%-28s %-9s data [%.9g, %.9g]  drawn data [%.9g, %.9g]  bar [%.9g, %.9g]  %s\n", name,
           rd_field_name(f), lo, hi, info.data_min, info.data_max, info.bar_min, info.bar_max,
           info.map == RD_MAP_DIVERGING ? "diverging" : "sequential");
    ENSURE_CLOSE(info.data_min, lo, tol);
    ENSURE_CLOSE(info.data_max, hi, tol);
    if (expect_signed) {
        ENSURE(info.map == RD_MAP_DIVERGING);
        ENSURE_CLOSE(info.bar_min, -big, tol);
        ENSURE_CLOSE(info.bar_max, big, tol);
        ENSURE(info.bar_min == -info.bar_max);
    } else {
        ENSURE(info.map == RD_MAP_SEQUENTIAL);
        ENSURE_CLOSE(info.bar_min, lo, tol);
        ENSURE_CLOSE(info.bar_max, hi, tol);
        ENSURE(info.bar_min == info.data_min && info.bar_max == info.data_max);
    }
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: test_colorbar CANTILEVER.json RING.json\n");
        return 2;
    }
    rd_options o = rd_default_options();
    o.width = 640;
    o.height = 360;
    rd_renderer *r = NULL;
    char err[1024];
    const ancf_status st = rd_renderer_create(&o, &r, err, sizeof err);
    if (st != ANCF_OK) {
        printf("%s%s\n", err, st == ANCF_ERR_UNSUPPORTED ? ": skipping" : "");
        return st == ANCF_ERR_UNSUPPORTED ? 77 : 1;
    }
    solved cp, cb, ring, fine;
    ENSURE(solve(argv[1], NULL, &cp));
    ENSURE(solve(argv[1], "beam.elements=256", &fine)); /* 2 samples per element */
    ENSURE(solve(argv[1], "beam.formulation=berzeri-shabana", &cb));
    ENSURE(solve(argv[2], NULL, &ring));
    if (test_failures) TEST_EXIT();
    check(r, "cantilever proposed", &cp, RD_FIELD_N, 0);
    check(r, "cantilever proposed", &cp, RD_FIELD_M, 0);
    check(r, "cantilever proposed", &cp, RD_FIELD_CURVATURE, 0);
    check(r, "cantilever berzeri-shabana", &cb, RD_FIELD_N, 0);
    check(r, "cantilever berzeri-shabana", &cb, RD_FIELD_M, 0);
    check(r, "ring", &ring, RD_FIELD_M, 1);
    check(r, "ring", &ring, RD_FIELD_N, -1);
    check(r, "cantilever 256 elements", &fine, RD_FIELD_N, -1);
    check(r, "cantilever 256 elements", &fine, RD_FIELD_STRAIN, -1);

    /* A fixed range (animations) is used as given. */
    const rd_config cfg = {cp.m, cp.nw.q, 1.0, NULL};
    rd_beam_view v;
    rd_beam_view_defaults(&v);
    v.configs = &cfg;
    v.n_configs = 1;
    v.field = RD_FIELD_M;
    v.fixed_range = 1;
    v.range[0] = -3e6;
    v.range[1] = 1e6;
    rd_beam_info info;
    ENSURE(rd_draw_beam(r, &v, &info, err, sizeof err) == ANCF_OK);
    ENSURE(info.bar_min == -3e6 && info.bar_max == 1e6);

    solved_free(&cp);
    solved_free(&cb);
    solved_free(&ring);
    solved_free(&fine);
    rd_renderer_free(r);
    TEST_EXIT();
}
