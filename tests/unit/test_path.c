/* Path solver and curved-beam checks without scene files: arc and circle meshing, the load
   vector p(q) against the assembled residual, the tangent of an arc with an inclined clamp and
   a torque against differences, the control functional against sampling, the
   critical load independent of the constraint (cylindrical, spherical, displacement
   control), landing on max_load_factor, no allocation in the continuation loop, a backend
   without inertia, and option errors. */
#include <math.h>
#include <string.h>

#include "core/alloc.h"
#include "fem/assembly.h"
#include "fem/sampling.h"
#include "fem/shape.h"
#include "solve/path.h"
#include "test_macros.h"

static const double PI = 3.14159265358979323846;

/* 215 degree arch of the paper's Sec. 4.4 (R = 100, EI = 1e6, EA = 1e8), hinged left,
   clamped right (whole slope), reference load 1000 N down at the apex. */
static void arch(ancf_scene_def *d, int ne)
{
    ancf_scene_def_defaults(d);
    d->geometry.type = ANCF_GEOM_ARC;
    d->geometry.radius = 100.0;
    d->geometry.start_angle_deg = 197.5;
    d->geometry.sweep_deg = -215.0;
    d->elements = ne;
    d->section.EA = 1e8;
    d->section.EI = 1e6;
    d->n_supports = 2;
    d->supports[0].at.kind = ANCF_AT_START;
    d->supports[0].type = ANCF_SUPPORT_PINNED;
    d->supports[1].at.kind = ANCF_AT_END;
    d->supports[1].type = ANCF_SUPPORT_CLAMPED;
    d->supports[1].slope_vector = 1;
    d->n_loads = 1;
    d->loads[0].type = ANCF_LOAD_FORCE;
    d->loads[0].at.kind = ANCF_AT_MIDDLE;
    d->loads[0].value[1] = -1000.0;
}

typedef struct {
    ancf_model *m;
    ancf_newton nw;
    ancf_path ps;
    double *u;
    ancf_path_result res;
} run;

static ancf_status start(const ancf_scene_def *d, const ancf_linsolver_ops *ops, const ancf_path_options *o, run *r)
{
    char err[256];
    memset(r, 0, sizeof *r);
    if (ancf_model_build(d, &r->m, err, sizeof err) != ANCF_OK) return ANCF_ERR_INVALID;
    if (ancf_newton_init(&r->nw, r->m, ops) != ANCF_OK) return ANCF_ERR_INVALID;
    r->u = ancf_calloc((size_t)r->m->neq + 1, sizeof *r->u);
    return ancf_path_init(&r->ps, &r->nw, o, err, sizeof err);
}

static void finish(run *r)
{
    ancf_path_free(&r->ps);
    ancf_newton_free(&r->nw);
    ancf_free(r->u);
    ancf_model_free(r->m);
}

/* First critical load (N) of the 32-element arch with the given options. */
static double arch_critical(const ancf_path_options *o, int *kind)
{
    ancf_scene_def d;
    arch(&d, 32);
    run r;
    double F = NAN;
    ENSURE(start(&d, NULL, o, &r) == ANCF_OK);
    ENSURE(ancf_path_run(&r.ps, r.u, &r.res) == ANCF_OK);
    if (r.res.n_critical >= 1) {
        F = 1000.0 * r.res.critical[0].lambda;
        *kind = (int)r.res.critical[0].kind;
        ENSURE(r.res.critical[0].refined);
    }
    finish(&r);
    return F;
}

int main(void)
{
    ancf_scene_def d;
    char err[256];

    /* Arc meshing: nodes on the circle, unit tangent slopes in the sweep's sense, element
       length R |sweep| / n, stress free in the reference (zero residual without loads), and
       the reference curvature of the interpolated arc close to -1/R (clockwise sweep). */
    {
        arch(&d, 12);
        d.n_loads = 0;
        ancf_model *m;
        ENSURE(ancf_model_build(&d, &m, err, sizeof err) == ANCF_OK);
        const double R = 100.0, dphi = -215.0 / 12 * PI / 180.0;
        ENSURE_SMALL(m->length - R * 215.0 * PI / 180.0, 1e-9);
        for (int i = 0; i < m->n_nodes; i++) {
            const double phi = 197.5 * PI / 180.0 + dphi * i, *q = m->q0 + 4 * i;
            ENSURE_SMALL(q[0] - R * cos(phi), 1e-10);
            ENSURE_SMALL(q[1] - R * sin(phi), 1e-10);
            ENSURE_SMALL(q[2] - sin(phi), 1e-14); /* clockwise: tangent (sin, -cos) */
            ENSURE_SMALL(q[3] + cos(phi), 1e-14);
            ENSURE_SMALL(m->s_node[i] - R * fabs(dphi) * i, 1e-9);
        }
        /* the cubic interpolant's curvature is O(h^2) off: within dphi^2 / 12 (measured 0.0041
           at dphi = 0.31 rad) */
        for (int e = 0; e < m->n_elements; e++)
            for (int k = 0; k < m->params.bending.n; k++) ENSURE_SMALL(m->refs[e].k_b[k] * R + 1.0, dphi * dphi / 12);
        ancf_system s;
        ENSURE(ancf_system_init(m, &s) == ANCF_OK);
        double *r = ancf_calloc((size_t)m->neq, sizeof *r);
        double rmax = 0.0;
        ancf_system_assemble(m, &s, m->q0, 1.0, r, NULL, 0);
        for (int i = 0; i < m->neq; i++) rmax = fmax(rmax, fabs(r[i]));
        ENSURE_SMALL(rmax, 1e-6); /* N, against element forces of order EA = 1e8 */
        ancf_free(r);
        ancf_system_free(&s);
        ancf_model_free(m);
    }
    /* Closed circle: the last element ends on node 0, ends coincide. */
    {
        ancf_scene_def_defaults(&d);
        d.geometry.type = ANCF_GEOM_CIRCLE;
        d.geometry.radius = 0.5;
        d.elements = 7;
        d.section.EA = 1e6;
        d.section.EI = 1.0;
        ancf_model *m;
        ENSURE(ancf_model_build(&d, &m, err, sizeof err) == ANCF_OK);
        ENSURE(m->n_nodes == 7 && m->conn[6][1] == 0 && m->closed);
        ENSURE_SMALL(m->length - PI, 1e-14);
        ancf_model_free(m);
    }

    /* p(q) = f_ext + f_torque(q) equals r(q, 0) - r(q, 1) of the assembly (affine in lambda),
       also in a deformed state with the inclined (rotated-frame) clamp of an arc. */
    {
        arch(&d, 6);
        d.supports[1].slope_vector = 0; /* slope-direction clamp on an inclined tangent */
        d.n_loads = 2;
        d.loads[1].type = ANCF_LOAD_TORQUE;
        d.loads[1].at.kind = ANCF_AT_S;
        d.loads[1].at.s = 55.0; /* inside an element */
        d.loads[1].value[0] = 3e4;
        ancf_model *m;
        ENSURE(ancf_model_build(&d, &m, err, sizeof err) == ANCF_OK);
        ancf_system s;
        ENSURE(ancf_system_init(m, &s) == ANCF_OK);
        const int n = m->neq;
        double *u = ancf_calloc((size_t)n, sizeof *u), *q = ancf_calloc((size_t)m->ndof, sizeof *q);
        double *p = ancf_calloc((size_t)n, sizeof *p), *r0 = ancf_calloc((size_t)n, sizeof *r0);
        double *r1 = ancf_calloc((size_t)n, sizeof *r1), *g = ancf_calloc((size_t)n, sizeof *g);
        for (int i = 0; i < n; i++) u[i] = 0.3 * sin(1.3 * i + 0.2);
        ancf_model_expand(m, u, q);
        ancf_system_load(m, &s, q, p);
        ancf_system_assemble(m, &s, q, 0.0, r0, NULL, 0);
        ancf_system_assemble(m, &s, q, 1.0, r1, NULL, 0);
        double worst = 0.0, pmax = 0.0, fmax_ = 0.0;
        for (int i = 0; i < n; i++) {
            worst = fmax(worst, fabs(p[i] - (r0[i] - r1[i])));
            pmax = fmax(pmax, fabs(p[i]));
            fmax_ = fmax(fmax_, fabs(r0[i]));
        }
        ENSURE(pmax > 0);
        ENSURE_SMALL(worst, 1e-13 * fmax_); /* the difference of two assemblies rounds at |f_int| */
        /* control functional: g . u = displacement of a point inside the first element (whose
           first node is the pinned one) and at the rotated clamp node's neighbourhood */
        const double spots[3] = {3.0, 0.5 * m->length, m->length - 7.0};
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < 2; c++) {
                const ancf_at_def at = {ANCF_AT_S, 0, spots[k]};
                ENSURE(ancf_path_control_vector(m, &at, c, g) == 1);
                ancf_sample smp;
                ENSURE(ancf_sample_at(m, q, &at, &smp));
                double gu = 0.0;
                for (int i = 0; i < n; i++) gu += g[i] * u[i];
                ENSURE_SMALL(gu - (c == 0 ? smp.ux : smp.uy), 1e-12);
            }
        /* the assembled tangent (with the torque's configuration-dependent term, Eq. 15/23, and
           the rotated clamp frame) against central differences of r at this deformed state */
        {
            const double lam = 0.8, hfd = 1e-6;
            ancf_system_assemble(m, &s, q, lam, r0, NULL, 1);
            double kmax = 0.0, worst_k = 0.0;
            for (int k = 0; k < s.nnz; k++) kmax = fmax(kmax, fabs(s.values[k]));
            for (int j = 0; j < n; j++) {
                const double uj = u[j];
                u[j] = uj + hfd;
                ancf_model_expand(m, u, q);
                ancf_system_assemble(m, &s, q, lam, r1, NULL, 0);
                u[j] = uj - hfd;
                ancf_model_expand(m, u, q);
                ancf_system_assemble(m, &s, q, lam, p, NULL, 0);
                u[j] = uj;
                for (int i = 0; i < n; i++) {
                    double kij = 0.0;
                    for (int k = s.colptr[j]; k < s.colptr[j + 1]; k++)
                        if (s.rowind[k] == i) kij = s.values[k];
                    worst_k = fmax(worst_k, fabs((r1[i] - p[i]) / (2 * hfd) - kij) / kmax);
                }
            }
            ancf_model_expand(m, u, q);
            ENSURE_SMALL(worst_k, 1e-6);
        }
        /* the pinned start cannot move: its functional is empty */
        const ancf_at_def at0 = {ANCF_AT_START, 0, 0.0};
        ENSURE(ancf_path_control_vector(m, &at0, 1, g) == -1);
        ancf_free(u);
        ancf_free(q);
        ancf_free(p);
        ancf_free(r0);
        ancf_free(r1);
        ancf_free(g);
        ancf_system_free(&s);
        ancf_model_free(m);
    }

    /* The critical load does not depend on how the path is followed: cylindrical and
       spherical arc length and displacement control of the apex (monotone up to the limit
       point) refine the same limit point (1e-6 N). */
    {
        ancf_path_options o;
        ancf_path_options_default(&o);
        o.control.kind = ANCF_AT_MIDDLE;
        o.control.s = 0.5 * 100.0 * 215.0 * PI / 180.0;
        o.component = 1;
        o.step = 0.1;
        o.max_steps = 200;
        o.stop_after_critical = 1;
        int k1 = -1, k2 = -1, k3 = -1;
        const double f_cyl = arch_critical(&o, &k1);
        o.constraint = ANCF_PATH_SPHERICAL;
        const double f_sph = arch_critical(&o, &k2);
        o.method = ANCF_PATH_DISPLACEMENT;
        o.step = -5.0;
        const double f_dsp = arch_critical(&o, &k3);
        printf("32-element arch: critical load %.9f (cylindrical) %.9f (spherical) %.9f (displacement control) N\n",
               f_cyl, f_sph, f_dsp);
        ENSURE(k1 == ANCF_CRITICAL_LIMIT && k2 == ANCF_CRITICAL_LIMIT && k3 == ANCF_CRITICAL_LIMIT);
        ENSURE_CLOSE(f_sph, f_cyl, 1e-6);
        ENSURE_CLOSE(f_dsp, f_cyl, 1e-6);
    }

    /* Landing on max_load_factor exactly; the continuation loop allocates nothing (second run,
       after CHOLMOD's first factorisation); a backend without inertia still traces the path. */
    {
        arch(&d, 16);
        ancf_path_options o;
        ancf_path_options_default(&o);
        o.control.kind = ANCF_AT_MIDDLE;
        o.control.s = 0.5 * 100.0 * 215.0 * PI / 180.0;
        o.max_load_factor = 0.5;
        o.step = 0.07;
        o.n_levels = 1;
        o.levels[0] = 0.3;
        run r;
        ENSURE(start(&d, NULL, &o, &r) == ANCF_OK);
        ENSURE(ancf_path_run(&r.ps, r.u, &r.res) == ANCF_OK);
        ENSURE(strcmp(r.res.stop_reason, "max_load_factor") == 0);
        ENSURE(r.res.points[r.res.n_points - 1].lambda == 0.5);
        ENSURE(r.res.n_equilibria == 1 && r.res.equilibria[0].lambda == 0.3);
        ENSURE(r.res.inertia);
        const double uy_end = r.res.points[r.res.n_points - 1].disp[1];
        const int steps = r.res.steps;
        memset(r.u, 0, (size_t)r.m->neq * sizeof *r.u);
        const size_t before = ancf_alloc_count(), lib_before = ancf_linalg_lib_alloc_count();
        ENSURE(ancf_path_run(&r.ps, r.u, &r.res) == ANCF_OK);
        ENSURE(ancf_alloc_count() == before);
        ENSURE(ancf_linalg_lib_alloc_count() == lib_before);
        ENSURE(r.res.steps == steps);
        finish(&r);
        ENSURE(start(&d, &ancf_linsolver_klu, &o, &r) == ANCF_OK);
        ENSURE(ancf_path_run(&r.ps, r.u, &r.res) == ANCF_OK);
        ENSURE(!r.res.inertia && r.res.points[1].negative == -1);
        ENSURE_SMALL(r.res.points[r.res.n_points - 1].disp[1] - uy_end, 1e-8);
        finish(&r);
    }

    /* Option errors: displacement control of a fixed coordinate, no load to scale. */
    {
        arch(&d, 8);
        ancf_path_options o;
        ancf_path_options_default(&o);
        o.method = ANCF_PATH_DISPLACEMENT;
        o.control.kind = ANCF_AT_START; /* pinned */
        o.component = 0;
        run r;
        ENSURE(start(&d, NULL, &o, &r) == ANCF_ERR_INVALID);
        finish(&r);
        o.method = ANCF_PATH_ARC_LENGTH;
        d.n_loads = 0;
        ENSURE(start(&d, NULL, &o, &r) == ANCF_ERR_INVALID);
        finish(&r);
    }
    TEST_EXIT();
}
