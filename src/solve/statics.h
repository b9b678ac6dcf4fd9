/* Static equilibrium by Newton-Raphson with adaptive load stepping. */
#ifndef ANCF_STATICS_H
#define ANCF_STATICS_H

#include "solve/newton.h"

typedef struct {
    int load_steps;     /* initial number of equal load increments (>= 1) */
    double tolerance;   /* Newton tolerance, see ancf_newton_solve */
    int max_iterations; /* per load step */
    double min_increment; /* smallest load-factor increment before giving up (default 1e-6) */
    int allow_growth;   /* grow the increment by 1.5 after steps converging in <= 4 iterations */
    /* Progress and interrupt hook (NULL = none): called before each load-step attempt with the
       load factor of the last converged state; a nonzero return stops the solve with
       ANCF_ERR_INTERRUPTED, u keeping that state (the REPL's Ctrl-C and progress bar). */
    int (*progress)(void *user, double lambda, int load_steps);
    void *progress_user;
} ancf_static_options;

typedef struct {
    ancf_status status;
    int converged;      /* reached load factor 1 */
    double lambda;      /* load factor of the returned (last converged) state */
    int load_steps;     /* accepted steps */
    int rejected_steps; /* steps cut back after a failure */
    int iterations;     /* Newton iterations over all accepted and rejected steps */
    int factorizations;
    double time_s, time_assembly, time_factor, time_solve;
    double residual, residual_floor, increment; /* of the final Newton iterate */
    double energy;      /* strain energy of the returned state */
} ancf_static_result;

/* Options from a scene's static study (load_steps, tolerance, max_iterations), growth on. */
void ancf_static_options_from_def(const ancf_study_def *d, ancf_static_options *o);

/* Solves the model's static problem from u (neq, normally zeros = reference) up to load
   factor 1. A failed step (divergence, NaN, iteration limit, singular tangent) is halved and
   retried from the last converged state; u always holds the last converged state. A singular
   tangent at the unloaded reference is reported at once as ANCF_ERR_SINGULAR (unstable
   structure: supports missing). */
ancf_status ancf_static_solve(ancf_newton *nw, const ancf_static_options *o, double *u, ancf_static_result *res);

#endif
