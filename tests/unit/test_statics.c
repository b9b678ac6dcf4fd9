/* Model, assembly and static solver checks without scene files: assembled tangent against
   central differences of the assembled residual (with a rotated clamp frame and a torque),
   linear-theory limit, frame invariance of an inclined cantilever, each linear solver
   backend giving the same answer, and a structure without supports reported as singular. */
#include <math.h>
#include <string.h>

#include "core/alloc.h"
#include "fem/assembly.h"
#include "fem/sampling.h"
#include "solve/statics.h"
#include "test_macros.h"

static void cantilever(ancf_scene_def *d, int ne, double angle_deg, double F)
{
    ancf_scene_def_defaults(d);
    const double c = cos(angle_deg * 3.14159265358979323846 / 180.0), s = sin(angle_deg * 3.14159265358979323846 / 180.0);
    d->geometry.type = ANCF_GEOM_LINE;
    d->geometry.start[0] = 1.0;
    d->geometry.start[1] = -0.5;
    d->geometry.end[0] = 1.0 + 2.0 * c;
    d->geometry.end[1] = -0.5 + 2.0 * s;
    d->elements = ne;
    d->section.geometric = 1;
    d->section.E = 2.07e11;
    d->section.width = d->section.height = 0.1;
    d->section.EA = 2.07e11 * 0.01;
    d->section.EI = 2.07e11 * 1e-4 / 12.0;
    d->section.EI4 = 2.07e11 * 0.1 * 1e-5 / 80.0;
    d->n_supports = 1;
    d->supports[0].at.kind = ANCF_AT_START;
    d->supports[0].type = ANCF_SUPPORT_CLAMPED;
    d->n_loads = 1;
    d->loads[0].type = ANCF_LOAD_FORCE;
    d->loads[0].at.kind = ANCF_AT_END;
    /* force perpendicular to the axis (clockwise normal) */
    d->loads[0].value[0] = F * s;
    d->loads[0].value[1] = -F * c;
}

static ancf_status solve(const ancf_scene_def *d, const ancf_linsolver_ops *ops, ancf_sample *end, ancf_static_result *res)
{
    ancf_model *m;
    char err[256];
    ENSURE(ancf_model_build(d, &m, err, sizeof err) == ANCF_OK);
    ancf_newton nw;
    ENSURE(ancf_newton_init(&nw, m, ops) == ANCF_OK);
    double *u = ancf_calloc((size_t)m->neq + 1, sizeof *u);
    ancf_static_options o;
    ancf_static_options_from_def(&d->study, &o);
    ancf_status st = ancf_static_solve(&nw, &o, u, res);
    ancf_model_expand(m, u, nw.q);
    const ancf_at_def at = {ANCF_AT_END, 0, 0};
    ancf_sample_at(m, nw.q, &at, end);
    ancf_free(u);
    ancf_newton_free(&nw);
    ancf_model_free(m);
    return st;
}

/* dr/du of the assembled system against central differences, relative 1e-6 of max |K|. */
static void check_assembled_tangent(const ancf_scene_def *d)
{
    ancf_model *m;
    char err[256];
    ENSURE(ancf_model_build(d, &m, err, sizeof err) == ANCF_OK);
    ancf_system s;
    ENSURE(ancf_system_init(m, &s) == ANCF_OK);
    const int n = m->neq;
    double *u = ancf_calloc((size_t)n, sizeof *u), *q = ancf_calloc((size_t)m->ndof, sizeof *q);
    double *r = ancf_calloc((size_t)n, sizeof *r), *rp = ancf_calloc((size_t)n, sizeof *rp);
    double *rm = ancf_calloc((size_t)n, sizeof *rm);
    for (int i = 0; i < n; i++) u[i] = 0.05 * sin(1.7 * i + 0.3); /* a bent, stretched state */
    ancf_model_expand(m, u, q);
    ancf_system_assemble(m, &s, q, 0.7, r, NULL, 1);
    double kmax = 0;
    for (int k = 0; k < s.nnz; k++) kmax = fmax(kmax, fabs(s.values[k]));
    double worst = 0;
    for (int j = 0; j < n; j++) {
        const double h = 1e-7, uj = u[j];
        u[j] = uj + h;
        ancf_model_expand(m, u, q);
        ancf_system_assemble(m, &s, q, 0.7, rp, NULL, 0);
        u[j] = uj - h;
        ancf_model_expand(m, u, q);
        ancf_system_assemble(m, &s, q, 0.7, rm, NULL, 0);
        u[j] = uj;
        for (int i = 0; i < n; i++) {
            const double fd = (rp[i] - rm[i]) / (2 * h);
            /* tangent entry (i, j), 0 outside the pattern */
            double kij = 0;
            for (int k = s.colptr[j]; k < s.colptr[j + 1]; k++)
                if (s.rowind[k] == i) kij = s.values[k];
            worst = fmax(worst, fabs(fd - kij) / kmax);
        }
    }
    /* values were overwritten by the residual-only calls? no: want_tangent = 0 keeps them */
    ENSURE_SMALL(worst, 1e-6);
    ancf_free(u);
    ancf_free(q);
    ancf_free(r);
    ancf_free(rp);
    ancf_free(rm);
    ancf_system_free(&s);
    ancf_model_free(m);
}

int main(void)
{
    ancf_scene_def d;
    ancf_sample end;
    ancf_static_result res;

    /* Assembled tangent with an inclined (rotated-frame) clamp, a torque and both formulations */
    for (int f = 0; f < 3; f++) {
        cantilever(&d, 5, 30.0, 1e5);
        d.formulation.energy = f == 2 ? ANCF_ENERGY_SVK : ANCF_ENERGY_DECOUPLED;
        d.formulation.axial = f == 0 ? ANCF_AXIAL_BIOT : ANCF_AXIAL_GREEN;
        d.formulation.bending = f == 1 ? ANCF_BENDING_GEOMETRIC : ANCF_BENDING_MATERIAL;
        d.n_loads = 2;
        d.loads[1].type = ANCF_LOAD_TORQUE;
        d.loads[1].at.kind = ANCF_AT_S;
        d.loads[1].at.s = 0.7; /* inside an element */
        d.loads[1].value[0] = 3e5;
        check_assembled_tangent(&d);
    }

    /* Linear limit: F L^3 / (3 EI) (cubic Hermite elements are nodally exact in linear theory). */
    {
        const double F = 1.0, L = 2.0, EI = 2.07e11 * 1e-4 / 12.0;
        cantilever(&d, 4, 0.0, F);
        d.study.load_steps = 1;
        ENSURE(solve(&d, NULL, &end, &res) == ANCF_OK);
        const double w = F * L * L * L / (3 * EI);
        ENSURE_SMALL((-end.uy - w) / w, 1e-8);
    }

    /* Frame invariance: the same cantilever inclined by 37 degrees, clamped with a rotated
       slope frame, gives the same displacement magnitude (relative 1e-12). */
    {
        cantilever(&d, 16, 0.0, 1293750.0);
        ENSURE(solve(&d, NULL, &end, &res) == ANCF_OK);
        const double ux0 = end.ux, uy0 = end.uy;
        cantilever(&d, 16, 37.0, 1293750.0);
        ENSURE(solve(&d, NULL, &end, &res) == ANCF_OK);
        const double c = cos(37.0 * 3.14159265358979323846 / 180.0), s = sin(37.0 * 3.14159265358979323846 / 180.0);
        const double ax = c * end.ux + s * end.uy, tr = -s * end.ux + c * end.uy;
        ENSURE_SMALL(ax - ux0, 1e-11);
        ENSURE_SMALL(tr - uy0, 1e-11);
    }

    /* Step cutting: a 40-fold load in one step diverges; the step is halved and the final
       state equals that of 40 small steps (unique elastic equilibrium) to 1e-10 m. */
    {
        cantilever(&d, 64, 0.0, 40 * 1293750.0);
        d.study.load_steps = 40;
        ENSURE(solve(&d, NULL, &end, &res) == ANCF_OK);
        const double ux = end.ux, uy = end.uy;
        d.study.load_steps = 1;
        ENSURE(solve(&d, NULL, &end, &res) == ANCF_OK);
        ENSURE(res.rejected_steps >= 1);
        ENSURE(res.converged);
        ENSURE_SMALL(end.ux - ux, 1e-10);
        ENSURE_SMALL(end.uy - uy, 1e-10);
    }

    /* Every backend gives the same result (relative 1e-12) */
    {
        cantilever(&d, 32, 0.0, 1293750.0);
        ENSURE(solve(&d, ancf_linsolver_find("dense"), &end, &res) == ANCF_OK);
        const double uy_dense = end.uy;
        for (const ancf_linsolver_ops *const *o = ancf_linsolver_all(); *o; o++) {
            ENSURE(solve(&d, *o, &end, &res) == ANCF_OK);
            ENSURE_SMALL(end.uy - uy_dense, 1e-12);
        }
    }

    /* After the first factorisation the Newton loop allocates nothing, neither through the
       project's allocator nor inside SuiteSparse (default backend CHOLMOD). */
    {
        cantilever(&d, 64, 0.0, 1293750.0);
        ancf_model *m;
        char err[256];
        ENSURE(ancf_model_build(&d, &m, err, sizeof err) == ANCF_OK);
        ancf_newton nw;
        ENSURE(ancf_newton_init(&nw, m, NULL) == ANCF_OK);
        double *u = ancf_calloc((size_t)m->neq, sizeof *u);
        ancf_newton_report rep;
        ENSURE(ancf_newton_solve(&nw, u, 0.25, 1e-10, 25, &rep) == ANCF_OK); /* first factor */
        const size_t before = ancf_alloc_count(), lib_before = ancf_linalg_lib_alloc_count();
        for (int k = 2; k <= 4; k++) ENSURE(ancf_newton_solve(&nw, u, 0.25 * k, 1e-10, 25, &rep) == ANCF_OK);
        ENSURE(ancf_alloc_count() == before);
        ENSURE(ancf_linalg_lib_alloc_count() == lib_before); /* inside CHOLMOD too */
        ancf_free(u);
        ancf_newton_free(&nw);
        ancf_model_free(m);
    }

    /* A load increment below the residual's round-off floor still gets a Newton update: the
       floor is a bound and must not stand in for convergence (regression: fine meshes with
       growing load steps accepted unconverged states). */
    {
        cantilever(&d, 64, 0.0, 1293750.0);
        ancf_model *m;
        char err[256];
        ENSURE(ancf_model_build(&d, &m, err, sizeof err) == ANCF_OK);
        ancf_newton nw;
        ENSURE(ancf_newton_init(&nw, m, NULL) == ANCF_OK);
        double *u = ancf_calloc((size_t)m->neq, sizeof *u);
        ancf_newton_report rep;
        ENSURE(ancf_newton_solve(&nw, u, 0.5, 1e-10, 25, &rep) == ANCF_OK);
        double floor_, rn;
        ancf_newton_residual(&nw, u, 0.5 + 1e-9, &rn, &floor_);
        ENSURE(rn < floor_); /* the premise: the increment's residual is below the floor */
        ENSURE(ancf_newton_solve(&nw, u, 0.5 + 1e-9, 1e-10, 25, &rep) == ANCF_OK);
        ENSURE(rep.iterations >= 1);
        ancf_free(u);
        ancf_newton_free(&nw);
        ancf_model_free(m);
    }

    /* No supports: singular tangent, reported as such, no crash; state stays the reference. */
    {
        cantilever(&d, 4, 0.0, 1000.0);
        d.n_supports = 0;
        for (const ancf_linsolver_ops *const *o = ancf_linsolver_all(); *o; o++) {
            const ancf_status st = solve(&d, *o, &end, &res);
            ENSURE(st == ANCF_ERR_SINGULAR);
            ENSURE(!res.converged);
            ENSURE(end.ux == 0.0 && end.uy == 0.0);
        }
    }
    TEST_EXIT();
}
