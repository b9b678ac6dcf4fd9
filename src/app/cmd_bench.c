/* `ancf bench`: static solve timings of a scene (default: the cantilever) per element count,
   linear solver, number of load steps and assembly threads; best of N repetitions. Prints
   figures, asserts none. */
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "core/alloc.h"
#include "fem/assembly.h"
#include "fem/model.h"
#include "io/scene_io.h"
#include "solve/statics.h"

#define BENCH_MAX_LIST 32

/* Parses "a,b,c" integers >= lo into out; returns the count or -1. */
static int parse_int_list(const char *s, int *out, int max, int lo)
{
    int n = 0;
    while (*s) {
        char *end;
        long v = strtol(s, &end, 10);
        if (end == s || v < lo || v > 10000000 || n >= max) return -1;
        out[n++] = (int)v;
        s = end;
        if (*s == ',') s++;
        else if (*s) return -1;
    }
    return n;
}

static int parse_name_list(char *s, const char **out, int max)
{
    int n = 0;
    for (char *tok = strtok(s, ","); tok; tok = strtok(NULL, ",")) {
        if (n >= max) return -1;
        out[n++] = tok;
    }
    return n;
}

int cmd_bench(app_ctx *ctx, int argc, char **argv)
{
    int elements[BENCH_MAX_LIST] = {16, 32, 64, 128, 256, 512, 1024}, n_el = 7;
    int steps[BENCH_MAX_LIST] = {1, 10}, n_steps = 2;
    int threads[BENCH_MAX_LIST] = {0}, n_thr = 1; /* 0 = the automatic choice */
    const char *solvers[BENCH_MAX_LIST];
    int n_solvers = 0, repeat = 5, dense_max = 64;
    const char *scene = NULL;
    char solver_buf[256] = "";
    for (int i = 0; i < argc; i += 2) { /* every option takes one value */
        const char *opt = argv[i];
        const char *val = i + 1 < argc ? argv[i + 1] : NULL;
        int bad = !val;
        if (!bad && strcmp(opt, "--elements") == 0)
            bad = (n_el = parse_int_list(val, elements, BENCH_MAX_LIST, 1)) < 1;
        else if (!bad && strcmp(opt, "--steps") == 0)
            bad = (n_steps = parse_int_list(val, steps, BENCH_MAX_LIST, 1)) < 1;
        else if (!bad && strcmp(opt, "--threads") == 0)
            bad = (n_thr = parse_int_list(val, threads, BENCH_MAX_LIST, 0)) < 1;
        else if (!bad && strcmp(opt, "--repeat") == 0) bad = (repeat = atoi(val)) < 1 || repeat > 1000;
        else if (!bad && strcmp(opt, "--scene") == 0) scene = val;
        else if (!bad && strcmp(opt, "--solvers") == 0) {
            snprintf(solver_buf, sizeof solver_buf, "%s", val);
            bad = (n_solvers = parse_name_list(solver_buf, solvers, BENCH_MAX_LIST)) < 1;
            for (int k = 0; !bad && k < n_solvers; k++) bad = ancf_linsolver_find(solvers[k]) == NULL;
            dense_max = 1 << 30;
        } else {
            fprintf(ctx->err, "bench: unknown option or missing value '%s'\n", opt);
            return APP_BAD_INPUT;
        }
        if (bad) {
            fprintf(ctx->err, "bench: bad value for %s: '%s'\n", opt, val ? val : "");
            return APP_BAD_INPUT;
        }
    }
    if (n_solvers == 0)
        for (const ancf_linsolver_ops *const *o = ancf_linsolver_all(); *o && n_solvers < BENCH_MAX_LIST; o++)
            solvers[n_solvers++] = (*o)->name;

    fprintf(ctx->out, "static solve of %s, tolerance 1e-10, best of %d runs (dense only up to %d elements)\n",
            scene ? scene : "the default cantilever scene", repeat, dense_max);
    fprintf(ctx->out,
            "assembly threads: %s (--threads LIST, 0 = automatic: serial below %d elements, ANCF_THREADS caps it)\n",
            n_thr == 1 && threads[0] == 0 ? "automatic" : "as listed", ANCF_ASSEMBLY_PARALLEL_MIN);
    fprintf(ctx->out, "%8s %-8s %6s %7s %6s %6s %10s %12s %12s %12s\n", "elements", "solver", "steps", "threads",
            "taken", "iters", "total ms", "asm us/el/it", "fs us/el/it", "all us/el/it");
    int rc = APP_OK;
    for (int ie = 0; ie < n_el; ie++)
        for (int is = 0; is < n_solvers; is++)
            for (int ist = 0; ist < n_steps * n_thr; ist++) {
                const int nthr = threads[ist % n_thr];
                const ancf_linsolver_ops *ops = ancf_linsolver_find(solvers[is]);
                if (strcmp(ops->name, "dense") == 0 && elements[ie] > dense_max) continue;
                char o1[64], o2[64];
                snprintf(o1, sizeof o1, "beam.elements=%d", elements[ie]);
                snprintf(o2, sizeof o2, "study.load_steps=%d", steps[ist / n_thr]);
                const char *ov[2] = {o1, o2};
                ancf_scene_def def;
                char err[512];
                ancf_status st = scene ? ancf_scene_load_file(scene, ov, 2, &def, err, sizeof err)
                                       : ancf_scene_load_string(ancf_default_scene_json, "(default scene)", ov, 2,
                                                                &def, err, sizeof err);
                ancf_model *m = NULL;
                if (st == ANCF_OK) st = ancf_model_build(&def, &m, err, sizeof err);
                if (st != ANCF_OK) {
                    fprintf(ctx->err, "bench: %s\n", err);
                    return APP_BAD_INPUT;
                }
                ancf_newton nw;
                double *u = ancf_calloc((size_t)m->neq + 1, sizeof *u);
                if (!u || ancf_newton_init(&nw, m, ops) != ANCF_OK) {
                    fprintf(ctx->err, "bench: cannot set up %s\n", ops->name);
                    ancf_free(u);
                    ancf_model_free(m);
                    return APP_FAILED;
                }
                if (ancf_system_set_threads(&nw.sys, nthr) != ANCF_OK)
                    fprintf(ctx->err, "bench: cannot start %d threads; assembling serially\n", nthr);
                ancf_static_options opt;
                ancf_static_options_from_def(&def.study, &opt);
                ancf_static_result best = {0}, r;
                for (int k = 0; k < repeat; k++) {
                    memset(u, 0, (size_t)m->neq * sizeof *u);
                    ancf_static_solve(&nw, &opt, u, &r);
                    if (k == 0 || r.time_s < best.time_s) best = r;
                }
                const double per = 1e6 / ((double)elements[ie] * (best.iterations > 0 ? best.iterations : 1));
                fprintf(ctx->out, "%8d %-8s %6d %7d %6d %6d %10.3f %12.3f %12.3f %12.3f%s\n", elements[ie], ops->name,
                        steps[ist / n_thr], ancf_system_threads(&nw.sys), best.load_steps, best.iterations,
                        1e3 * best.time_s, best.time_assembly * per,
                        (best.time_factor + best.time_solve) * per, best.time_s * per,
                        best.converged ? "" : "  NOT CONVERGED");
                if (!best.converged) rc = APP_FAILED;
                ancf_newton_free(&nw);
                ancf_free(u);
                ancf_model_free(m);
            }
    return rc;
}
