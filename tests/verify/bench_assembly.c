/* Benchmark: parallel element assembly of the cantilever (scenes/cantilever-tip-load.json):
   time per assembly call (residual + tangent) on 1 and T threads per element count, median of
   repeats with the two interleaved so machine load hits both alike (and the ratio of the
   fastest batches, what an idle machine gives), the break-even element
   count, the full static solve on 1 and T threads, and the pattern build (ancf_system_init).
   Column "others %": the CPU time other processes took meanwhile, as a share of all CPUs
   (from /proc/stat), so figures measured on a busy machine can be told apart. Prints figures,
   asserts nothing.
   usage: bench_assembly [--threads T] [--repeat N] [--solve LIST] [--init LIST] [ELEMENTS...] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

#include "core/alloc.h"
#include "core/thread_pool.h"
#include "core/timer.h"
#include "fem/assembly.h"
#include "io/scene_io.h"
#include "solve/statics.h"

#define MAX_LIST 32

static ancf_model *load(int elements, ancf_scene_def *def)
{
    char el[64], err[512];
    snprintf(el, sizeof el, "beam.elements=%d", elements);
    const char *ov[1] = {el};
    ancf_model *m = NULL;
    if (ancf_scene_load_file(SCENES_DIR "/cantilever-tip-load.json", ov, 1, def, err, sizeof err) != ANCF_OK ||
        ancf_model_build(def, &m, err, sizeof err) != ANCF_OK) {
        fprintf(stderr, "bench_assembly: %s\n", err);
        return NULL;
    }
    return m;
}

/* CPU seconds used by the whole machine (Linux /proc/stat, -1 if unavailable) and by this
   process: the difference over a measurement is the load of other processes. */
static double machine_busy(void)
{
    FILE *f = fopen("/proc/stat", "r");
    if (!f) return -1;
    unsigned long long v[8] = {0};
    const int n = fscanf(f, "cpu %llu %llu %llu %llu %llu %llu %llu %llu", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
                         &v[6], &v[7]);
    fclose(f);
    if (n < 4) return -1;
    const double ticks = 100.0; /* USER_HZ */
    return (double)(v[0] + v[1] + v[2] + v[5] + v[6] + v[7]) / ticks;
}

static double own_cpu(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec + (double)ru.ru_stime.tv_sec +
           1e-6 * (double)ru.ru_stime.tv_usec;
}

typedef struct {
    double wall, busy, own;
} load_probe;

static load_probe probe(void) { return (load_probe){ancf_now(), machine_busy(), own_cpu()}; }

/* "others %" text: other processes' CPU time since p as a share of all CPUs, "-" when unknown
   or the interval is too short for /proc/stat's 10 ms ticks. */
static const char *others_text(double f, char buf[16])
{
    if (f < 0) return "-";
    snprintf(buf, 16, "%.0f", 100 * f);
    return buf;
}

/* CPUs' worth of other processes' work since p (as a fraction of all CPUs), -1 if unknown. */
static double others_since(load_probe p)
{
    const load_probe q = probe();
    if (p.busy < 0 || q.busy < 0 || q.wall - p.wall < 0.2) return -1;
    const double other = (q.busy - p.busy) - (q.own - p.own);
    const double f = other / ((q.wall - p.wall) * ancf_cpu_count());
    return f < 0 ? 0 : f;
}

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

/* Seconds per call of `calls` assemblies at (q, lambda 1) with the tangent. */
static double time_calls(const ancf_model *m, ancf_system *s, const double *q, double *r, double *rabs, int calls)
{
    const double t0 = ancf_now();
    for (int k = 0; k < calls; k++) ancf_system_assemble(m, s, q, 1.0, r, rabs, 1);
    return (ancf_now() - t0) / calls;
}

/* Assembly time per call on 1 and nt threads: medians and minima of repeat interleaved
   batches. */
static void bench_assembly(int elements, int nt, int repeat, double *t1, double *tn, double *b1, double *bn)
{
    ancf_scene_def def;
    ancf_model *m = load(elements, &def);
    *t1 = *tn = 0;
    if (!m) return;
    ancf_system s1, sn;
    if (ancf_system_init(m, &s1) != ANCF_OK || ancf_system_init(m, &sn) != ANCF_OK) return;
    ancf_system_set_threads(&s1, 1);
    ancf_system_set_threads(&sn, nt);
    double *q = ancf_calloc((size_t)m->ndof, sizeof *q), *u = ancf_calloc((size_t)m->neq + 1, sizeof *u);
    double *r = ancf_calloc((size_t)m->neq + 1, sizeof *r), *rabs = ancf_calloc((size_t)m->neq + 1, sizeof *rabs);
    for (int i = 0; i < m->neq; i++) u[i] = 1e-3 * (double)(i % 7);
    ancf_model_expand(m, u, q);
    /* batches of about 20 ms on one thread */
    const double once = time_calls(m, &s1, q, r, rabs, 3);
    int calls = (int)(0.02 / (once > 1e-9 ? once : 1e-9));
    if (calls < 1) calls = 1;
    if (calls > 20000) calls = 20000;
    time_calls(m, &sn, q, r, rabs, calls); /* warm up the pool */
    double *a = ancf_calloc((size_t)repeat, sizeof *a), *b = ancf_calloc((size_t)repeat, sizeof *b);
    for (int k = 0; k < repeat; k++) {
        a[k] = time_calls(m, &s1, q, r, rabs, calls);
        b[k] = time_calls(m, &sn, q, r, rabs, calls);
    }
    *t1 = median(a, repeat); /* sorts a */
    *tn = median(b, repeat);
    *b1 = a[0];
    *bn = b[0];
    ancf_free(a);
    ancf_free(b);
    ancf_free(q);
    ancf_free(u);
    ancf_free(r);
    ancf_free(rabs);
    ancf_system_free(&s1);
    ancf_system_free(&sn);
    ancf_model_free(m);
}

/* Full static solve (the scene's 10 load steps, tolerance 1e-10) on t threads: median total
   and assembly seconds over repeat runs, timed whether or not it converges (the same
   iterations on any thread count). */
static int bench_solve(int elements, int t, int repeat, double *total, double *assembly, int *iters,
                       ancf_status *status)
{
    ancf_scene_def def;
    ancf_model *m = load(elements, &def);
    if (!m) return 0;
    ancf_newton nw;
    if (ancf_newton_init(&nw, m, NULL) != ANCF_OK) return 0;
    ancf_system_set_threads(&nw.sys, t);
    double *u = ancf_calloc((size_t)m->neq + 1, sizeof *u);
    double *tt = ancf_calloc((size_t)repeat, sizeof *tt), *ta = ancf_calloc((size_t)repeat, sizeof *ta);
    ancf_static_options opt;
    ancf_static_options_from_def(&def.study, &opt);
    for (int k = 0; k < repeat; k++) {
        ancf_static_result res;
        memset(u, 0, (size_t)m->neq * sizeof *u);
        *status = ancf_static_solve(&nw, &opt, u, &res);
        tt[k] = res.time_s;
        ta[k] = res.time_assembly;
        *iters = res.iterations;
    }
    *total = median(tt, repeat);
    *assembly = median(ta, repeat);
    ancf_free(tt);
    ancf_free(ta);
    ancf_free(u);
    ancf_newton_free(&nw);
    ancf_model_free(m);
    return 1;
}

static int parse_list(const char *s, int *out)
{
    int n = 0;
    while (*s && n < MAX_LIST) {
        char *end;
        const long v = strtol(s, &end, 10);
        if (end == s || v < 1) return -1;
        out[n++] = (int)v;
        s = *end == ',' ? end + 1 : end;
    }
    return n;
}

int main(int argc, char **argv)
{
    int sizes[MAX_LIST] = {8, 16, 32, 48, 64, 96, 128, 192, 256, 512, 1024, 4096, 10000}, n_sizes = 13;
    int solve[MAX_LIST] = {16, 32, 64, 256, 1024, 10000}, n_solve = 6;
    int init[MAX_LIST] = {10000, 100000}, n_init = 2;
    int nt = 2, repeat = 15, user_sizes = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--threads") == 0 && i + 1 < argc) nt = atoi(argv[++i]);
        else if (strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) repeat = atoi(argv[++i]);
        else if (strcmp(argv[i], "--solve") == 0 && i + 1 < argc) n_solve = parse_list(argv[++i], solve);
        else if (strcmp(argv[i], "--init") == 0 && i + 1 < argc) n_init = parse_list(argv[++i], init);
        else if (atoi(argv[i]) > 0) {
            if (!user_sizes) n_sizes = 0;
            user_sizes = 1;
            if (n_sizes < MAX_LIST) sizes[n_sizes++] = atoi(argv[i]);
        } else {
            fprintf(stderr, "unknown option %s\n", argv[i]);
            return 2;
        }
    }
    if (nt < 2 || repeat < 1 || n_solve < 0 || n_init < 0) {
        fprintf(stderr, "bad option value\n");
        return 2;
    }
    printf("parallel assembly of the cantilever (residual + tangent), 1 vs %d threads, median of %d interleaved "
           "batches; %d CPUs available, ANCF_THREADS %s\n",
           nt, repeat, ancf_cpu_count(), getenv("ANCF_THREADS") ? getenv("ANCF_THREADS") : "unset");
    printf("%8s %12s %12s %9s %12s %14s %9s\n", "elements", "1 thread us", "T threads us", "speed-up", "us/el (1)",
           "best speed-up", "others %");
    int break_even = 0;
    for (int k = 0; k < n_sizes; k++) {
        double t1, tn, b1, bn;
        const load_probe p0 = probe();
        bench_assembly(sizes[k], nt, repeat, &t1, &tn, &b1, &bn);
        if (t1 <= 0) return 1;
        char ob[16];
        printf("%8d %12.2f %12.2f %9.2f %12.3f %14.2f %9s\n", sizes[k], 1e6 * t1, 1e6 * tn, t1 / tn,
               1e6 * t1 / sizes[k], b1 / bn, others_text(others_since(p0), ob));
        if (tn < t1 && !break_even) break_even = sizes[k];
        if (tn >= t1) break_even = 0;
    }
    if (break_even)
        printf("break-even: %d threads faster from %d elements on (of the sizes measured); automatic rule from %d\n",
               nt, break_even, ANCF_ASSEMBLY_PARALLEL_MIN);
    else
        printf("break-even: %d threads never faster at the largest size measured\n", nt);

    printf("\nstatic solve of the cantilever (10 load steps, tolerance 1e-10, default linear solver), median of 3\n");
    printf("%8s %7s %6s %10s %10s %10s %9s  %s\n", "elements", "threads", "iters", "total ms", "asm ms", "rest ms",
           "others %", "status");
    for (int k = 0; k < n_solve; k++)
        for (int t = 1; t <= nt; t += nt - 1) {
            double total = 0, as = 0;
            int it = 0;
            ancf_status st = ANCF_OK;
            const load_probe p0 = probe();
            if (!bench_solve(solve[k], t, 3, &total, &as, &it, &st)) {
                printf("%8d %7d failed to set up\n", solve[k], t);
                continue;
            }
            char ob[16];
            printf("%8d %7d %6d %10.1f %10.1f %10.1f %9s  %s\n", solve[k], t, it, 1e3 * total, 1e3 * as,
                   1e3 * (total - as), others_text(others_since(p0), ob),
                   st == ANCF_OK ? "converged" : ancf_status_str(st));
        }

    printf("\nstarting the threads (ancf_system_set_threads from 1 to %d: ranges, masks, pool), median of 5\n", nt);
    printf("%8s %10s\n", "elements", "start us");
    for (int k = 0; k < n_solve; k++) {
        ancf_scene_def def;
        ancf_model *m = load(solve[k], &def);
        ancf_system s;
        if (!m || ancf_system_init(m, &s) != ANCF_OK) return 1;
        double t[5];
        for (int r = 0; r < 5; r++) {
            ancf_system_set_threads(&s, 1);
            const double t0 = ancf_now();
            ancf_system_set_threads(&s, nt);
            t[r] = ancf_now() - t0;
        }
        printf("%8d %10.1f\n", solve[k], 1e6 * median(t, 5));
        ancf_system_free(&s);
        ancf_model_free(m);
    }

    printf("\npattern build (ancf_system_init, serial part; thread start excluded), median of 5\n");
    printf("%8s %10s %10s %9s\n", "elements", "nnz", "init ms", "others %");
    setenv("ANCF_THREADS", "1", 1);
    for (int k = 0; k < n_init; k++) {
        ancf_scene_def def;
        ancf_model *m = load(init[k], &def);
        if (!m) return 1;
        double t[5];
        int nnz = 0;
        const load_probe p0 = probe();
        for (int r = 0; r < 5; r++) {
            ancf_system s;
            const double t0 = ancf_now();
            const ancf_status st = ancf_system_init(m, &s);
            t[r] = ancf_now() - t0;
            nnz = s.nnz;
            if (st == ANCF_OK) ancf_system_free(&s);
        }
        char ob[16];
        printf("%8d %10d %10.2f %9s\n", init[k], nnz, 1e3 * median(t, 5), others_text(others_since(p0), ob));
        ancf_model_free(m);
    }
    return 0;
}
