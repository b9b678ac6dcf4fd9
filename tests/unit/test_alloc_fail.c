/* Allocation failures: with an allocator (ancf_set_allocator) that fails from its Nth call on,
   every N from 0 up to the allocations of a whole run, each run (load a scene file with
   overrides, build the model, then a static solve and the scene re-emitted as JSON (save), a
   path, a short dynamic run, dense and sparse eigen solves, linearised buckling and a load
   path) must stop with ANCF_ERR_NOMEM at the stage that failed, never crash, and free every
   block it got (counted here; the build-sanitize and valgrind runs check the rest).
   Allocations of the third-party libraries themselves (SuiteSparse, ARPACK, LAPACKE) do not
   go through the hooks and are not failed; cJSON's do (src/io/json_alloc.c). */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "io/scene_io.h"
#include "io/scene_save.h"
#include "solve/dynamics.h"
#include "solve/modal.h"
#include "solve/path.h"
#include "solve/statics.h"
#include "test_macros.h"

/* ---- the failing allocator ---- */

typedef struct {
    long limit;  /* calls 0 .. limit-1 succeed, the later ones fail */
    long calls;  /* allocation calls so far */
    long live;   /* blocks handed out and not yet freed */
    long failed; /* calls refused */
} fail_alloc;

static void *fa_alloc(size_t size, void *user)
{
    fail_alloc *f = user;
    if (f->calls++ >= f->limit) {
        f->failed++;
        return NULL;
    }
    void *p = malloc(size);
    if (p) f->live++;
    return p;
}

static void fa_free(void *ptr, void *user)
{
    fail_alloc *f = user;
    f->live--;
    free(ptr);
}

/* ---- the runs: each returns the status of the stage that stopped it (ANCF_OK: all done) ---- */

typedef enum {
    RUN_STATIC, RUN_PATH, RUN_DYNAMIC, RUN_EIGEN_DENSE, RUN_EIGEN_SPARSE, RUN_BUCKLING, RUN_COUNT
} run_kind;

static const char *const run_names[RUN_COUNT] = {"static + save", "path", "dynamic", "eigen-dense",
                                                 "eigen-sparse", "buckling + path"};

typedef struct {
    const char *scene;
    const char *overrides[4];
    int n_overrides;
} run_scene;

static const run_scene run_scenes[RUN_COUNT] = {
    {"cantilever-tip-load.json", {"beam.elements=8", "study.load_steps=2"}, 2},
    {"arch-215.json", {"beam.elements=12", "study.max_steps=8"}, 2},
    {"flexible-pendulum.json", {"beam.elements=6", "study.t_end=0.01", "study.dt=0.001", "study.output_every=0.001"}, 4},
    {"ring-eigen.json", {"beam.elements=10", "study.modes=3"}, 2},
    {"ring-eigen.json", {"beam.elements=24", "study.modes=3"}, 2},
    {"column-buckling.json", {"beam.elements=8", "study.load_path.steps=2"}, 2},
};

static char *scene_text; /* of the static run's scene, for the save stage (read with malloc) */

static char *read_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    char *buf = malloc(1 << 16);
    const size_t n = buf ? fread(buf, 1, (1 << 16) - 1, f) : 0;
    fclose(f);
    if (buf) buf[n] = '\0';
    return buf;
}

/* Load the scene file and build the model (the message of a failure in err). */
static ancf_status load_model(run_kind k, ancf_model **m, char *err, size_t n)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", SCENES_DIR, run_scenes[k].scene);
    ancf_scene_def def;
    *m = NULL;
    ancf_status st = ancf_scene_load_file(path, run_scenes[k].overrides, run_scenes[k].n_overrides, &def, err, n);
    if (st != ANCF_OK) return st;
    return ancf_model_build(&def, m, err, n);
}

static ancf_status run_static(ancf_model *m, char *err, size_t n)
{
    ancf_newton nw;
    ancf_status st = ancf_newton_init(&nw, m, NULL);
    if (st != ANCF_OK) return st;
    double *u = ancf_calloc((size_t)m->neq, sizeof *u);
    if (!u) {
        ancf_newton_free(&nw);
        return ANCF_ERR_NOMEM;
    }
    ancf_static_options o;
    ancf_static_options_from_def(&m->def.study, &o);
    ancf_static_result r;
    st = ancf_static_solve(&nw, &o, u, &r);
    ancf_free(u);
    ancf_newton_free(&nw);
    if (st != ANCF_OK) return st;
    char *json = NULL; /* what `save` writes */
    st = ancf_scene_emit(scene_text, "scene", run_scenes[RUN_STATIC].overrides, run_scenes[RUN_STATIC].n_overrides,
                         NULL, &json, err, n);
    if (st == ANCF_OK && !(json && json[0] == '{')) st = ANCF_ERR_INVALID;
    ancf_free(json);
    return st;
}

static ancf_status run_path(ancf_model *m, char *err, size_t n)
{
    ancf_newton nw;
    ancf_status st = ancf_newton_init(&nw, m, NULL);
    if (st != ANCF_OK) return st;
    double *u = ancf_calloc((size_t)m->neq, sizeof *u);
    if (!u) {
        ancf_newton_free(&nw);
        return ANCF_ERR_NOMEM;
    }
    ancf_path_options o;
    ancf_path_options_from_def(&m->def.study, ancf_path_reference_load(&m->def), &o);
    ancf_path ps;
    st = ancf_path_init(&ps, &nw, &o, err, n);
    if (st == ANCF_OK) {
        ancf_path_result r;
        st = ancf_path_run(&ps, u, &r);
        ancf_path_free(&ps);
    }
    ancf_free(u);
    ancf_newton_free(&nw);
    return st;
}

static ancf_status run_dynamic(ancf_model *m)
{
    ancf_dynamic_options o;
    ancf_dynamic_options_from_def(&m->def.study.dynamic, &o);
    ancf_dynamics d;
    ancf_status st = ancf_dynamics_init(&d, m, NULL, &o);
    if (st != ANCF_OK) return st;
    ancf_dynamic_result r;
    st = ancf_dynamics_run(&d, NULL, &r);
    ancf_dynamics_free(&d);
    return st;
}

static ancf_status run_eigen(ancf_model *m, ancf_eigen_method method)
{
    ancf_modal_options o;
    ancf_modal_options_default(&o);
    o.modes = m->def.study.eigen.modes;
    o.eig.method = method;
    ancf_modal_result r;
    memset(&r, 0, sizeof r);
    const ancf_status st = ancf_modal_solve(m, NULL, 0.0, &o, &r);
    ancf_modal_result_free(&r);
    return st;
}

static ancf_status run_buckling(ancf_model *m)
{
    ancf_buckling_result b;
    memset(&b, 0, sizeof b);
    ancf_status st = ancf_modal_buckling(m, m->def.study.eigen.modes, NULL, &b);
    ancf_buckling_result_free(&b);
    if (st != ANCF_OK) return st;
    ancf_newton nw;
    st = ancf_newton_init(&nw, m, NULL);
    if (st != ANCF_OK) return st;
    double *u = ancf_calloc((size_t)m->neq, sizeof *u);
    if (!u) {
        ancf_newton_free(&nw);
        return ANCF_ERR_NOMEM;
    }
    ancf_load_path_options o;
    memset(&o, 0, sizeof o);
    o.steps = m->def.study.eigen.path_steps;
    o.max_load_factor = m->def.study.eigen.path_max_load_factor;
    o.modes = 2;
    ancf_static_options_from_def(&m->def.study, &o.statics);
    ancf_modal_options_default(&o.modal);
    ancf_load_path_result r;
    memset(&r, 0, sizeof r);
    st = ancf_modal_load_path(&nw, &o, u, &r);
    if (st == ANCF_OK && r.status != ANCF_OK) st = r.status;
    ancf_load_path_result_free(&r);
    ancf_free(u);
    ancf_newton_free(&nw);
    return st;
}

/* One whole run of kind k; *stage says which part returned the status. */
static ancf_status run(run_kind k, const char **stage, char *err, size_t n)
{
    ancf_model *m = NULL;
    err[0] = '\0';
    *stage = "load and build";
    ancf_status st = load_model(k, &m, err, n);
    if (st == ANCF_OK) {
        *stage = run_names[k];
        switch (k) {
        case RUN_STATIC: st = run_static(m, err, n); break;
        case RUN_PATH: st = run_path(m, err, n); break;
        case RUN_DYNAMIC: st = run_dynamic(m); break;
        case RUN_EIGEN_DENSE: st = run_eigen(m, ANCF_EIGEN_DENSE); break;
        case RUN_EIGEN_SPARSE: st = run_eigen(m, ANCF_EIGEN_SPARSE); break;
        case RUN_BUCKLING: st = run_buckling(m); break;
        case RUN_COUNT: break;
        }
    }
    ancf_model_free(m);
    return st;
}

/* Runs k under the failing allocator with the given limit. */
static ancf_status run_limited(run_kind k, long limit, fail_alloc *f, const char **stage, char *err, size_t n)
{
    memset(f, 0, sizeof *f);
    f->limit = limit;
    const ancf_allocator a = {fa_alloc, fa_free, f};
    ancf_set_allocator(&a);
    const ancf_status st = run(k, stage, err, n);
    ancf_set_allocator(NULL);
    return st;
}

int main(void)
{
    long total_trials = 0;
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", SCENES_DIR, run_scenes[RUN_STATIC].scene);
    scene_text = read_file(path);
    ENSURE(scene_text != NULL);
    if (!scene_text) TEST_EXIT();
    for (int k = 0; k < RUN_COUNT; k++) {
        fail_alloc f;
        const char *stage;
        char err[1024];
        /* the whole run without failures: its number of allocations */
        ancf_status st = run_limited((run_kind)k, LONG_MAX, &f, &stage, err, sizeof err);
        if (st != ANCF_OK) fprintf(stderr, "%s: %s failed: %s %s\n", run_names[k], stage, ancf_status_str(st), err);
        ENSURE(st == ANCF_OK);
        ENSURE(f.live == 0);
        const long allocations = f.calls;
        ENSURE(allocations > 0);
        int bad = 0;
        for (long limit = 0; limit < allocations; limit++) {
            st = run_limited((run_kind)k, limit, &f, &stage, err, sizeof err);
            total_trials++;
            const int ok = st == ANCF_ERR_NOMEM && f.failed > 0 && f.live == 0;
            if (!ok && bad++ < 10)
                fprintf(stderr, "%s: allocation %ld failing: %s returned '%s' (%s), %ld blocks not freed\n",
                        run_names[k], limit, stage, ancf_status_str(st), err, f.live);
            ENSURE(ok);
        }
        printf("%-16s %4ld allocations through the hooks; failing each of them: %s\n", run_names[k], allocations,
               bad ? "FAILED" : "ANCF_ERR_NOMEM, nothing leaked");
    }
    printf("%ld runs with a failing allocation\n", total_trials);
    free(scene_text);
    TEST_EXIT();
}
