/* Extensible elastica reference solution: planar cantilever under a dead tip force of any direction. */
#ifndef ANCF_REFERENCE_ELASTICA_H
#define ANCF_REFERENCE_ELASTICA_H

/*
 * Problem (Gerstmayr & Irschik 2008, Sec. 4.2, Eqs. 67-71, generalised to any force direction):
 * a straight beam of reference length L, clamped at the origin with its undeformed axis along +x,
 * axial stiffness EA, bending stiffness EI, no shear deformation, loaded at the free end x = L by
 * a dead (constant-direction) force F = (Fx, Fy). It is the continuum limit of the paper's
 * "proposed" ANCF element (Biot axial strain and material curvature K, Eqs. 53-55).
 *
 * Sign conventions (all global, right-handed, e3 out of the plane):
 *   x in [0, L]   reference (material) coordinate, the arc length of the undeformed axis.
 *   theta(x)      rotation of the cross section / tangent t = (cos theta, sin theta), measured
 *                 counter-clockwise from +x; theta(0) = 0. (The paper measures theta clockwise:
 *                 theta_paper = -theta for its downward load.)
 *   eps = N / EA  axial (Biot) strain, stretch |r'| = 1 + eps  (the paper's "lambda" in Eq. 68).
 *   N = F . t     normal force, tension positive.
 *   Q = F . n     transverse section force, n = (-sin theta, cos theta).
 *   K = theta'    material curvature d theta / dx (Eq. 36: K = (r' x r'').e3 / |r'|^2).
 *   M = EI K      bending moment (Eq. 55), counter-clockwise positive. It is the moment that the
 *                 part (x, L] exerts on the part [0, x]: M(x) = ((r(L) - r(x)) x F).e3.
 *   The clamp exerts on the beam the reaction force -F and the reaction moment -M(0).
 *   For a beam along another direction, rotate F into this frame and the results back.
 *
 * Method: shooting from the free end on the tip angle (backward integration stays well
 * conditioned for any load magnitude, forward shooting from the clamp does not), Newton with the
 * variational equations, continuation in the load fraction; long double arithmetic (x86-64:
 * 64-bit mantissa) and a 5-stage Gauss-Legendre collocation method (order 10) on a fixed grid.
 * Tip values and sampled fields are good to about 16 significant digits (relative to each
 * field's largest magnitude) with the automatic step count; see elastica.c for the derivation.
 *
 * Branch: for large loads several equilibria exist; the solver follows the one connected to the
 * unloaded state by continuation in the load fraction, rejecting steps that land on an unstable
 * equilibrium (Jacobi test) or turn the tip too far. A force exactly along the axis (Fy == 0)
 * gives the straight configuration r = (1 + Fx / EA) x, which is on that path, even beyond the
 * buckling load. A compressive force within ~1e-15 rad of the axis beyond the buckling load
 * cannot be resolved in long double (the imperfect bifurcation is sharper than rounding) and
 * fails with ANCF_ERR_STEP_TOO_SMALL; 1e-12 rad and more work.
 *
 * Cost: a few ms for Table 1; grows like sqrt(|F| L^2 / EI) (automatic step count) times the
 * number of load steps (tens for large or nearly axial compressive loads).
 *
 * Nothing here prints or allocates; all functions are reentrant.
 */

#include <stddef.h>

#include "core/status.h"

/* The physical problem. */
typedef struct {
    double length;   /* L > 0 */
    double EA;       /* axial stiffness > 0; INFINITY gives the inextensible elastica */
    double EI;       /* bending stiffness > 0, finite */
    double force[2]; /* dead tip force (Fx, Fy), finite, |F| < EA (stretch stays positive) */
} ancf_elastica_problem;

/* Numerical settings; start from ancf_elastica_default_options(). */
typedef struct {
    int steps;                  /* integration steps over [0, L]; 0 = automatic (>= 64, grows
                                   with sqrt(|F| L^2 / EI)); at most ANCF_ELASTICA_MAX_STEPS */
    int max_iterations;         /* Newton iterations per load step (default 30) */
    int max_load_steps;         /* attempted continuation steps, accepted + rejected (default 2000) */
    double initial_load_step;   /* first load fraction increment in (0, 1]; 0 = automatic */
    double max_rotation_step;   /* largest accepted change of the tip rotation per load step,
                                   radians (default 0.5); guards against jumping branches */
} ancf_elastica_options;

#define ANCF_ELASTICA_MAX_STEPS 1000000

/* Result of ancf_elastica_solve; also the input of the sampling functions. */
typedef struct {
    ancf_elastica_problem problem; /* copy of the problem as given */
    long double load_fraction;     /* 1 on success; after a continuation failure the fraction mu
                                      of the load at which the fields below (and sampling) hold:
                                      force mu F */
    int steps;                     /* integration steps actually used */
    double tip_position[2];        /* r(L) */
    double tip_displacement[2];    /* (ux, uy) = r(L) - (L, 0); Table 1 lists (-ux, -uy) */
    double tip_rotation;           /* theta(L), radians */
    double tip_normal_force;       /* N(L) = F . t(L) */
    double root_moment;            /* M(0) = EI theta'(0) = (r(L) x F).e3 */
    double reaction_moment;        /* moment of the clamp on the beam = -M(0) */
    double reaction_force[2];      /* force of the clamp on the beam = -F */
    double root_rotation_error;    /* theta(0) of the converged shot (the shooting residual,
                                      radians; ~1e-18) */
    int iterations;                /* Newton corrections summed over all accepted load steps */
    int load_steps;                /* accepted continuation steps */
    int rejected_steps;            /* rejected (halved) continuation steps */
    /* Full-precision state for sampling; filled by ancf_elastica_solve, treat as opaque. */
    long double psi_tip;           /* theta(L) minus the direction angle of F */
    long double tip_ld[2];         /* r(L) / L */
} ancf_elastica_solution;

/* Fields at one reference coordinate. */
typedef struct {
    double x;            /* reference coordinate in [0, L] */
    double position[2];  /* r(x) */
    double displacement[2]; /* r(x) - (x, 0) */
    double theta;        /* rotation of the section, radians */
    double N;            /* normal force F . t */
    double Q;            /* transverse section force F . n */
    double M;            /* bending moment EI K */
    double eps;          /* axial strain N / EA */
    double K;            /* material curvature theta' */
} ancf_elastica_point;

/* Default options (automatic steps and first load step, 30 Newton iterations, 2000 load steps,
   0.5 rad rotation guard). */
ancf_elastica_options ancf_elastica_default_options(void);

/* Fills a problem for a rectangular section: EA = E b h, EI = E b h^3 / 12. */
ancf_elastica_problem ancf_elastica_rect_problem(double length, double E, double width,
                                                 double height, double fx, double fy);

/* Solves the problem (opt NULL = defaults) into *out. Returns ANCF_OK, ANCF_ERR_INVALID for bad
   input (non-positive L/EA/EI, non-finite values, |F| >= EA, bad options),
   ANCF_ERR_STEP_TOO_SMALL if the continuation could not proceed (Newton failure at tiny load
   increments), ANCF_ERR_MAX_ITER if max_load_steps was exhausted. On a continuation failure
   *out describes the last converged state, at the force load_fraction * F (sampling still works);
   on ANCF_ERR_INVALID it holds the problem and zeros. */
ancf_status ancf_elastica_solve(const ancf_elastica_problem *problem,
                                const ancf_elastica_options *opt,
                                ancf_elastica_solution *out);

/* Samples the converged solution at n reference coordinates x[i] in [0, L] (any order; sorted
   input costs one pass over the beam). Each point is integrated from the fixed step grid of the
   solve, so its accuracy equals that of the tip values and r(L) sampled equals tip_position
   exactly, r(0) = 0 exactly. Returns ANCF_ERR_INVALID for a NULL pointer with n > 0, an x
   outside [0, L] (or NaN) or a solution not filled by ancf_elastica_solve; out is then only
   partly filled. */
ancf_status ancf_elastica_sample(const ancf_elastica_solution *sol, const double *x, size_t n,
                                 ancf_elastica_point *out);

/* Samples n >= 2 equally spaced points x_i = i L / (n - 1), i = 0..n-1 (n == 1: the tip). */
ancf_status ancf_elastica_sample_uniform(const ancf_elastica_solution *sol, size_t n,
                                         ancf_elastica_point *out);

#endif
