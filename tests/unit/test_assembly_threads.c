/* Assembly pattern and threads: the directly built CSC pattern and scatter map against the
   sort-everything reference construction; residual, |f| sums, tangent and energy bit-identical
   (memcmp) for 1 to 4 threads and equal to the plain serial loop; a static solve with 1 and
   2 threads ending in the same bits; no allocation while assembling on threads. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/thread_pool.h"
#include "fem/assembly.h"
#include "solve/statics.h"
#include "test_macros.h"

#define PI 3.14159265358979323846

static void section(ancf_scene_def *d)
{
    d->section.geometric = 1;
    d->section.E = 2.07e11;
    d->section.width = d->section.height = 0.1;
    d->section.density = 7850;
    d->section.EA = 2.07e11 * 0.01;
    d->section.EI = 2.07e11 * 1e-4 / 12.0;
    d->section.EI4 = 2.07e11 * 0.1 * 1e-5 / 80.0;
    d->section.rhoA = 7850 * 0.01;
}

/* The cantilever of Sec. 4.2: 2 m, clamped at the start, tip force. */
static void line_mesh(ancf_scene_def *d, int ne)
{
    ancf_scene_def_defaults(d);
    d->geometry.type = ANCF_GEOM_LINE;
    d->geometry.end[0] = 2.0;
    d->elements = ne;
    section(d);
    d->n_supports = 1;
    d->supports[0].at.kind = ANCF_AT_START;
    d->supports[0].type = ANCF_SUPPORT_CLAMPED;
    d->n_loads = 1;
    d->loads[0].type = ANCF_LOAD_FORCE;
    d->loads[0].at.kind = ANCF_AT_END;
    d->loads[0].value[1] = -1293750.0;
}

/* A quarter arc clamped where its tangent is no axis (nodal change of basis), pinned at the
   end, with a tip force and, if torque, a torque at the middle. */
static void arc_mesh(ancf_scene_def *d, int ne, int torque)
{
    ancf_scene_def_defaults(d);
    d->geometry.type = ANCF_GEOM_ARC;
    d->geometry.radius = 1.5;
    d->geometry.start_angle_deg = 30.0;
    d->geometry.sweep_deg = 90.0;
    d->elements = ne;
    section(d);
    d->n_supports = 2;
    d->supports[0].at.kind = ANCF_AT_START;
    d->supports[0].type = ANCF_SUPPORT_CLAMPED;
    d->supports[1].at.kind = ANCF_AT_END;
    d->supports[1].type = ANCF_SUPPORT_PINNED;
    d->n_loads = 1 + (torque != 0);
    d->loads[0].type = ANCF_LOAD_FORCE;
    d->loads[0].at.kind = ANCF_AT_END;
    d->loads[0].value[0] = 1e5;
    d->loads[0].value[1] = -2e5;
    if (torque) {
        d->loads[1].type = ANCF_LOAD_TORQUE;
        d->loads[1].at.kind = ANCF_AT_MIDDLE;
        d->loads[1].value[0] = 3e4;
    }
}

/* A closed ring (closing element from the last node to node 0), held by a fix support. */
static void circle_mesh(ancf_scene_def *d, int ne)
{
    ancf_scene_def_defaults(d);
    d->geometry.type = ANCF_GEOM_CIRCLE;
    d->geometry.radius = 1.0;
    d->elements = ne;
    section(d);
    d->n_supports = 2;
    d->supports[0].at.kind = ANCF_AT_START;
    d->supports[0].type = ANCF_SUPPORT_FIX;
    d->supports[0].fix_mask = ANCF_FIX_X | ANCF_FIX_Y | ANCF_FIX_SLOPE_Y;
    d->supports[1].at.kind = ANCF_AT_NODE;
    d->supports[1].at.node = ne / 2;
    d->supports[1].type = ANCF_SUPPORT_FIX;
    d->supports[1].fix_mask = ANCF_FIX_X;
    d->n_loads = 1;
    d->loads[0].type = ANCF_LOAD_GRAVITY;
    d->loads[0].value[1] = -9.81;
}

static ancf_model *build(const ancf_scene_def *d)
{
    ancf_model *m = NULL;
    char err[256];
    if (ancf_model_build(d, &m, err, sizeof err) != ANCF_OK) {
        fprintf(stderr, "model: %s\n", err);
        ENSURE(0);
        return NULL;
    }
    return m;
}

/* ---- reference pattern: every (column, row) pair sorted and deduplicated ---- */

typedef struct {
    int col, row;
} entry;

static int cmp_entry(const void *a, const void *b)
{
    const entry *x = a, *y = b;
    if (x->col != y->col) return x->col < y->col ? -1 : 1;
    return (x->row > y->row) - (x->row < y->row);
}

static void check_pattern(const ancf_model *m, const char *what)
{
    ancf_system s;
    ENSURE(ancf_system_init(m, &s) == ANCF_OK);
    const int ne = m->n_elements, n = m->neq;
    int *eq = malloc((size_t)ne * 8 * sizeof *eq);
    entry *ent = malloc((size_t)ne * 64 * sizeof *ent);
    size_t cnt = 0;
    for (int e = 0; e < ne; e++) {
        for (int k = 0; k < 8; k++) eq[8 * e + k] = m->eq[ANCF_NODE_DOFS * m->conn[e][k / 4] + k % 4];
        for (int i = 0; i < 8; i++)
            for (int j = 0; j < 8; j++)
                if (eq[8 * e + i] >= 0 && eq[8 * e + j] >= 0) ent[cnt++] = (entry){eq[8 * e + j], eq[8 * e + i]};
    }
    qsort(ent, cnt, sizeof *ent, cmp_entry);
    size_t nnz = 0;
    for (size_t k = 0; k < cnt; k++)
        if (nnz == 0 || ent[k].col != ent[nnz - 1].col || ent[k].row != ent[nnz - 1].row) ent[nnz++] = ent[k];
    int *colptr = calloc((size_t)n + 1, sizeof *colptr);
    for (size_t k = 0; k < nnz; k++) colptr[ent[k].col + 1]++;
    for (int c = 0; c < n; c++) colptr[c + 1] += colptr[c];
    int ok = s.n == n && (size_t)s.nnz == nnz && memcmp(s.colptr, colptr, ((size_t)n + 1) * sizeof *colptr) == 0 &&
             memcmp(s.elem_eq, eq, (size_t)ne * 8 * sizeof *eq) == 0;
    for (size_t k = 0; ok && k < nnz; k++) ok = s.rowind[k] == ent[k].row;
    for (int e = 0; ok && e < ne; e++)
        for (int i = 0; i < 8; i++)
            for (int j = 0; j < 8; j++) {
                int want = -1;
                if (eq[8 * e + i] >= 0 && eq[8 * e + j] >= 0) {
                    const int c = eq[8 * e + j];
                    for (int k = colptr[c]; k < colptr[c + 1]; k++)
                        if (ent[k].row == eq[8 * e + i]) want = k;
                }
                if (s.scatter[64 * e + 8 * i + j] != want) ok = 0;
            }
    if (!ok) fprintf(stderr, "pattern differs from the reference: %s, %d elements\n", what, ne);
    ENSURE(ok);
    free(eq);
    free(ent);
    free(colptr);
    ancf_system_free(&s);
}

/* ---- reference assembly: the plain serial loop (no torques) ---- */

static void nodal_basis(const ancf_model *m, int e, double f[8], double *K)
{
    for (int k = 0; k < 2; k++) {
        const int node = m->conn[e][k];
        if (!m->rotated[node]) continue;
        const double *fr = m->frame + 4 * node;
        const int a = 4 * k + 2;
        const double fx = f[a], fy = f[a + 1];
        f[a] = fr[0] * fx + fr[1] * fy;
        f[a + 1] = fr[2] * fx + fr[3] * fy;
        for (int j = 0; j < 8; j++) {
            const double kx = K[8 * a + j], ky = K[8 * (a + 1) + j];
            K[8 * a + j] = fr[0] * kx + fr[1] * ky;
            K[8 * (a + 1) + j] = fr[2] * kx + fr[3] * ky;
        }
        for (int i = 0; i < 8; i++) {
            const double kx = K[8 * i + a], ky = K[8 * i + a + 1];
            K[8 * i + a] = fr[0] * kx + fr[1] * ky;
            K[8 * i + a + 1] = fr[2] * kx + fr[3] * ky;
        }
    }
}

static double serial_reference(const ancf_model *m, const ancf_system *s, const double *q, double lambda, double *r,
                               double *rabs, double *values)
{
    double U = 0.0;
    for (int i = 0; i < s->n; i++) {
        r[i] = -lambda * m->fext[i];
        rabs[i] = fabs(lambda * m->fext[i]);
    }
    memset(values, 0, (size_t)s->nnz * sizeof *values);
    for (int e = 0; e < m->n_elements; e++) {
        double qe[8], fe[8], Ke[64];
        ancf_model_gather(m, e, q, qe);
        U += ancf_element_internal(&m->params, &m->refs[e], qe, fe, Ke);
        nodal_basis(m, e, fe, Ke);
        const int *eq = s->elem_eq + 8 * e;
        for (int i = 0; i < 8; i++)
            if (eq[i] >= 0) {
                r[eq[i]] += fe[i];
                rabs[eq[i]] += fabs(fe[i]);
            }
        const int *sc = s->scatter + 64 * e;
        for (int k = 0; k < 64; k++)
            if (sc[k] >= 0) values[sc[k]] += Ke[k];
    }
    return U;
}

/* ---- bit-identity over thread counts ---- */

typedef struct {
    double *r, *rabs, *values, U, U2;
    double *r2; /* residual-only call, rabs NULL */
} result;

static void alloc_result(result *o, const ancf_system *s)
{
    o->r = calloc((size_t)s->n + 1, sizeof *o->r);
    o->r2 = calloc((size_t)s->n + 1, sizeof *o->r2);
    o->rabs = calloc((size_t)s->n + 1, sizeof *o->rabs);
    o->values = calloc((size_t)s->nnz + 1, sizeof *o->values);
}

static void free_result(result *o)
{
    free(o->r);
    free(o->r2);
    free(o->rabs);
    free(o->values);
}

static int same(const result *a, const result *b, const ancf_system *s)
{
    return memcmp(a->r, b->r, (size_t)s->n * sizeof *a->r) == 0 &&
           memcmp(a->r2, b->r2, (size_t)s->n * sizeof *a->r2) == 0 &&
           memcmp(a->rabs, b->rabs, (size_t)s->n * sizeof *a->rabs) == 0 &&
           memcmp(a->values, b->values, (size_t)s->nnz * sizeof *a->values) == 0 &&
           memcmp(&a->U, &b->U, sizeof a->U) == 0 && memcmp(&a->U2, &b->U2, sizeof a->U2) == 0;
}

static void check_threads(const ancf_model *m, const char *what, int has_torque)
{
    ancf_system s;
    ENSURE(ancf_system_init(m, &s) == ANCF_OK);
    double *u = calloc((size_t)m->neq + 1, sizeof *u), *q = calloc((size_t)m->ndof, sizeof *q);
    for (int i = 0; i < m->neq; i++) u[i] = 0.02 * sin(1.7 * i + 0.3) + 0.01 * cos(0.37 * i); /* bent, stretched */
    ancf_model_expand(m, u, q);
    result ref, got;
    alloc_result(&ref, &s);
    alloc_result(&got, &s);
    for (int t = 1; t <= 4; t++) {
        ENSURE(ancf_system_set_threads(&s, t) == ANCF_OK);
        ENSURE(ancf_system_threads(&s) == (t < m->n_elements ? t : m->n_elements));
        result *o = t == 1 ? &ref : &got;
        for (int rep = 0; rep < 2; rep++) { /* the second call starts from the first's values */
            const size_t a0 = ancf_alloc_count();
            o->U = ancf_system_assemble(m, &s, q, 0.7, o->r, o->rabs, 1);
            memcpy(o->values, s.values, (size_t)s.nnz * sizeof *s.values);
            o->U2 = ancf_system_assemble(m, &s, q, 0.3, o->r2, NULL, 0);
            ENSURE(ancf_alloc_count() == a0); /* nothing allocated while assembling on threads */
            ENSURE(memcmp(o->values, s.values, (size_t)s.nnz * sizeof *s.values) == 0); /* kept */
        }
        if (t > 1 && !same(&ref, &got, &s)) {
            fprintf(stderr, "%s, %d elements: %d threads differ from 1\n", what, m->n_elements, t);
            ENSURE(0);
        }
    }
    if (!has_torque) { /* T = 1 is the plain serial loop, bit for bit */
        result pl;
        alloc_result(&pl, &s);
        pl.U = serial_reference(m, &s, q, 0.7, pl.r, pl.rabs, pl.values);
        const int ok = pl.U == ref.U && memcmp(pl.r, ref.r, (size_t)s.n * sizeof *pl.r) == 0 &&
                       memcmp(pl.rabs, ref.rabs, (size_t)s.n * sizeof *pl.r) == 0 &&
                       memcmp(pl.values, ref.values, (size_t)s.nnz * sizeof *pl.values) == 0;
        if (!ok) fprintf(stderr, "%s, %d elements: differs from the plain serial loop\n", what, m->n_elements);
        ENSURE(ok);
        free_result(&pl);
    }
    free_result(&ref);
    free_result(&got);
    free(u);
    free(q);
    ancf_system_free(&s);
}

/* Static solve of the cantilever (10 load steps) on t threads; final reduced coordinates. */
static double *solve_cantilever(int ne, int t, ancf_static_result *res, int *neq)
{
    ancf_scene_def d;
    line_mesh(&d, ne);
    ancf_model *m = build(&d);
    if (!m) return NULL;
    ancf_newton nw;
    ENSURE(ancf_newton_init(&nw, m, NULL) == ANCF_OK);
    ENSURE(ancf_system_set_threads(&nw.sys, t) == ANCF_OK);
    ENSURE(ancf_system_threads(&nw.sys) == t);
    double *u = calloc((size_t)m->neq + 1, sizeof *u);
    *neq = m->neq;
    ancf_static_options o;
    ancf_static_options_from_def(&d.study, &o);
    ENSURE(ancf_static_solve(&nw, &o, u, res) == ANCF_OK);
    /* after the first factorisation the Newton loop allocates nothing, threads included */
    ancf_newton_report rep;
    double *u2 = calloc((size_t)m->neq + 1, sizeof *u2);
    ENSURE(ancf_newton_solve(&nw, u2, 0.25, 1e-10, 25, &rep) == ANCF_OK);
    const size_t a0 = ancf_alloc_count();
    for (int k = 2; k <= 4; k++) ENSURE(ancf_newton_solve(&nw, u2, 0.25 * k, 1e-10, 25, &rep) == ANCF_OK);
    ENSURE(ancf_alloc_count() == a0);
    free(u2);
    ancf_newton_free(&nw);
    ancf_model_free(m);
    return u;
}

/* The pool's parallel loop: every item exactly once per call, over many back-to-back calls
   (workers that wake late must not take items of the next call or miss any). */
typedef struct {
    int *hits;
    int call;
} pool_check;

static void pool_item(void *arg, int item)
{
    pool_check *c = arg;
    c->hits[item] += c->call;
}

static void check_pool(int threads)
{
    ancf_thread_pool *p = ancf_thread_pool_create(threads);
    ENSURE(p && ancf_thread_pool_size(p) == threads);
    if (!p) return;
    enum { N = 13, CALLS = 3000 };
    int hits[N] = {0};
    pool_check c = {hits, 0};
    for (int k = 1; k <= CALLS; k++) {
        c.call = k;
        ancf_thread_pool_for(p, 1 + k % N, pool_item, &c);
    }
    int ok = 1;
    for (int i = 0; i < N; i++) {
        long sum = 0;
        for (int k = 1; k <= CALLS; k++)
            if (i < 1 + k % N) sum += k;
        ok = ok && hits[i] == sum;
    }
    ENSURE(ok);
    ancf_thread_pool_destroy(p);
}

int main(void)
{
    ancf_scene_def d;
    ancf_model *m;

    check_pool(2);
    check_pool(3);
    ENSURE(ancf_thread_pool_create(1) == NULL);

    /* pattern against the reference construction */
    const int counts[] = {1, 2, 3, 5, 16, 101};
    for (size_t k = 0; k < sizeof counts / sizeof *counts; k++) {
        line_mesh(&d, counts[k]);
        if ((m = build(&d))) check_pattern(m, "line, clamped");
        ancf_model_free(m);
        line_mesh(&d, counts[k]);
        d.n_supports = 0;
        if ((m = build(&d))) check_pattern(m, "line, free");
        ancf_model_free(m);
        arc_mesh(&d, counts[k], 1);
        if ((m = build(&d))) check_pattern(m, "arc, rotated clamp + pin");
        ancf_model_free(m);
        if (counts[k] >= 3) {
            circle_mesh(&d, counts[k]);
            if ((m = build(&d))) check_pattern(m, "circle, fix supports");
            ancf_model_free(m);
        }
    }

    /* threads: bit-identical results, including fewer elements than threads and counts not
       divisible by the thread count */
    const int tcounts[] = {1, 2, 3, 4, 5, 7, 64, 129, 1001};
    for (size_t k = 0; k < sizeof tcounts / sizeof *tcounts; k++) {
        line_mesh(&d, tcounts[k]);
        if ((m = build(&d))) check_threads(m, "line", 0);
        ancf_model_free(m);
        arc_mesh(&d, tcounts[k], 0);
        if ((m = build(&d))) check_threads(m, "arc", 0);
        ancf_model_free(m);
        arc_mesh(&d, tcounts[k], 1);
        if ((m = build(&d))) check_threads(m, "arc with torque", 1);
        ancf_model_free(m);
        if (tcounts[k] >= 3) {
            circle_mesh(&d, tcounts[k]);
            if ((m = build(&d))) check_threads(m, "circle", 0);
            ancf_model_free(m);
        }
    }

    /* the full static solve ends in the same bits on 1 and 2 threads */
    {
        const int ne = 150;
        ancf_static_result r1, r2;
        int n1 = 0, n2 = 0;
        double *u1 = solve_cantilever(ne, 1, &r1, &n1), *u2 = solve_cantilever(ne, 2, &r2, &n2);
        ENSURE(u1 && u2 && n1 == n2 && n1 > 0);
        if (u1 && u2 && n1 == n2) {
            ENSURE(r1.iterations == r2.iterations);
            ENSURE(memcmp(u1, u2, (size_t)n1 * sizeof *u1) == 0);
        }
        free(u1);
        free(u2);
    }

    /* the automatic rule */
    ENSURE(ancf_assembly_auto_threads(1) == 1);
    ENSURE(ancf_assembly_auto_threads(ANCF_ASSEMBLY_PARALLEL_MIN - 1) == 1);
    ENSURE(ancf_assembly_auto_threads(1000000) == ancf_threads_available());
    ENSURE(ancf_threads_available() >= 1 && ancf_threads_available() <= ancf_cpu_count());
    setenv("ANCF_THREADS", "1", 1);
    ENSURE(ancf_threads_available() == 1);
    ENSURE(ancf_assembly_auto_threads(1000000) == 1);
    line_mesh(&d, 4 * ANCF_ASSEMBLY_PARALLEL_MIN);
    if ((m = build(&d))) {
        ancf_system s;
        ENSURE(ancf_system_init(m, &s) == ANCF_OK);
        ENSURE(ancf_system_threads(&s) == 1); /* ANCF_THREADS=1 keeps it serial */
        ENSURE(ancf_system_set_threads(&s, 2) == ANCF_OK); /* an explicit count is honoured */
        ENSURE(ancf_system_threads(&s) == 2);
        ENSURE(ancf_system_set_threads(&s, -1) == ANCF_ERR_INVALID);
        ancf_system_free(&s);
    }
    ancf_model_free(m);
    unsetenv("ANCF_THREADS");
    TEST_EXIT();
}
