/* Static path following: arc-length (Crisfield, cylindrical or spherical) and displacement
   control, adaptive steps, critical points from the tangent's inertia refined on the
   detected interval, and equilibria at requested load levels. */
#ifndef ANCF_PATH_H
#define ANCF_PATH_H

#include "solve/newton.h"

#define ANCF_PATH_MAX_LEVELS 16
#define ANCF_PATH_MAX_CRITICAL 32
#define ANCF_PATH_MAX_EQUILIBRIA 64

typedef enum { ANCF_PATH_ARC_LENGTH, ANCF_PATH_DISPLACEMENT } ancf_path_method;
typedef enum { ANCF_PATH_CYLINDRICAL, ANCF_PATH_SPHERICAL } ancf_path_constraint;
typedef enum { ANCF_CRITICAL_LIMIT, ANCF_CRITICAL_BIFURCATION } ancf_critical_kind;

/* How the path is followed and when it stops. Unknowns are measured in the scaled norm of
   Newton's increment test (positions / beam length, slopes as they are). */
typedef struct {
    ancf_path_method method;
    ancf_path_constraint constraint; /* arc length only */
    ancf_at_def control;   /* point whose displacement is reported (and controlled) */
    int component;         /* 0 = x, 1 = y: the controlled / reported component */
    /* First step: arc length: the load-factor increment of the first predictor (its sign
       gives the direction; 0 = automatic, 0.1 * max_load_factor or 0.1); displacement
       control: the signed displacement increment in m (0 = automatic). */
    double step;
    double max_load_factor;  /* > 0: stop on the point where lambda reaches it (landed on) */
    double max_displacement; /* > 0: stop once |controlled displacement| >= it (m) */
    int max_steps;           /* accepted steps */
    int target_iterations;   /* adaptive step: desired corrector iterations per step */
    double max_step_ratio;   /* step <= this multiple of the first one */
    double min_step_ratio;   /* give up (ANCF_ERR_STEP_TOO_SMALL) below this fraction */
    double tolerance;        /* corrector: as ancf_newton_solve, plus |dlambda| */
    int max_iterations;      /* corrector iterations per step */
    int detect;              /* detect and refine critical points (needs inertia) */
    int stop_after_critical; /* > 0: stop once this many critical points were found */
    int n_levels;            /* equilibria wanted at these load factors */
    double levels[ANCF_PATH_MAX_LEVELS];
} ancf_path_options;

/* A converged point of the traced path. */
typedef struct {
    double lambda;
    double control;      /* controlled displacement component (m) */
    double disp[2];      /* displacement [ux, uy] of the control point (m) */
    int negative;        /* negative pivots of the tangent there, -1 if unknown */
    int iterations;      /* corrector iterations of the step that reached it */
    double step;         /* that step's arc length (scaled norm) or displacement increment */
} ancf_path_point;

/* A limit point (the load passes an extremum: dlambda/ds changes sign) or a bifurcation
   (the number of negative pivots changes while the load keeps its direction). */
typedef struct {
    ancf_critical_kind kind;
    int after_point;     /* lies between path points after_point and after_point + 1 */
    double lambda, control, disp[2];
    double eigenvalue;   /* smallest eigenvalue of the scaled tangent at the returned point */
    double bracket;      /* width of the final bracket, as a fraction of the step's chord */
    int refined;         /* 1: the refinement converged */
    int iterations;      /* refinement points solved */
    int negative_before, negative_after;
} ancf_critical_point;

/* An equilibrium on the path at a requested load level. */
typedef struct {
    double lambda, control, disp[2];
    int after_point;
    int negative;        /* negative pivots there, -1 if unknown */
    double residual;     /* ||r||_2 of the returned state */
} ancf_path_equilibrium;

typedef struct {
    ancf_status status;       /* ANCF_OK when a stopping criterion was reached */
    const char *stop_reason;  /* "max_load_factor", "max_displacement", "max_steps",
                                 "stop_after_critical", or what failed */
    int inertia;              /* 1: the backend reported inertia (detection was possible) */
    int n_points;             /* points[0] is the start */
    const ancf_path_point *points;
    int n_critical;
    const ancf_critical_point *critical;
    int n_equilibria;
    const ancf_path_equilibrium *equilibria;
    int steps, rejected_steps;
    int iterations, factorizations; /* all linear solves / factorisations, refinement included */
    int refine_iterations;    /* corrector iterations spent refining critical points and levels */
    double weight;            /* load weight of the spherical constraint / direction test */
    double time_s, time_assembly, time_factor, time_solve, time_refine;
} ancf_path_result;

/* Path-following context: the Newton context it drives, options, workspace. */
typedef struct {
    ancf_newton *nw;
    ancf_path_options opt;
    int n;
    double *ws;      /* one block holding every work vector below */
    double *wu;      /* 1 / scale^2 per equation: the metric */
    double *gx, *gy; /* displacement of the control point = g . u */
    double *ua, *tA; /* current path point and its tangent K^-1 p */
    double *tB;      /* tangent at the new point */
    double *du, *dur, *dup, *p, *tmp;
    double *lo, *hi, *uc, *un, *base, *xe; /* refinement: bracket ends, best, trial, base, eigenvector */
    double *dir, dir_lam; /* chord of the segment being refined */
    ancf_path_point *points;
    int cap_points;
    ancf_critical_point critical[ANCF_PATH_MAX_CRITICAL];
    ancf_path_equilibrium equilibria[ANCF_PATH_MAX_EQUILIBRIA];
    int have_inertia;
    double w;        /* load weight of the direction metric and the spherical constraint */
    double lscale;   /* load-factor scale of the |dlambda| convergence test */
    double last_rn;  /* ||r|| of the last assembled state */
} ancf_path;

/* Options with the defaults: arc length, cylindrical, automatic first step, 100 steps,
   6 target iterations, step ratio 10 / 1e-6, tolerance 1e-10, 25 iterations, detection on. */
void ancf_path_options_default(ancf_path_options *o);

/* Options from a scene's path study (ancf_path_def plus tolerance, max_iterations); the
   report_loads become load factors by dividing by load_ref. Zeros keep the defaults. */
void ancf_path_options_from_def(const ancf_study_def *d, double load_ref, ancf_path_options *o);

/* The load whose multiples a path reports: |loads[0].value| (force |F|, torque |M|, gravity
   |g|), 1 without loads; "load" = load factor * this. */
double ancf_path_reference_load(const ancf_scene_def *d);

/* The control functional g of a point's displacement component (x 0, y 1): the displacement
   is g . u exactly (q = q0 + T u is affine). Returns 0 if the point is not on the beam, -1 if
   the component is fixed by the supports (g = 0), 1 otherwise. */
int ancf_path_control_vector(const ancf_model *m, const ancf_at_def *at, int component, double *g);

/* Prepares path following on nw's model: checks the options (err gets a one-line reason for
   ANCF_ERR_INVALID: control point not on the beam, controlled coordinate fixed, no load to
   scale, bad numbers) and allocates all workspace. */
ancf_status ancf_path_init(ancf_path *ps, ancf_newton *nw, const ancf_path_options *o, char *err, size_t errlen);

/* Follows the path from u (neq, at load factor 0; normally zeros = the reference) until a
   stopping criterion; u ends as the last path point. Each step: tangent t = K^-1 p at the
   last point, predictor along +-t, corrector on the constraint, then factor at the new point
   for its inertia and next tangent. Failed steps are halved and retried. The result's arrays
   point into ps (valid until ancf_path_free). Allocates nothing. */
ancf_status ancf_path_run(ancf_path *ps, double *u, ancf_path_result *res);

/* Frees the workspace (not the Newton context). */
void ancf_path_free(ancf_path *ps);

#endif
