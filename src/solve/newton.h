/* Generic Newton-Raphson on the reduced equilibrium r(u, lambda) = 0 of a model, with the
   linear solver's symbolic analysis done once and the workspace allocated once. */
#ifndef ANCF_NEWTON_H
#define ANCF_NEWTON_H

#include "core/status.h"
#include "fem/assembly.h"
#include "fem/model.h"
#include "linalg/linsolve.h"

/* Counters and timings accumulated over all solves of one context. */
typedef struct {
    int iterations;       /* Newton updates (= linear solves) */
    int factorizations;
    int assemblies;
    double time_assembly, time_factor, time_solve; /* seconds */
} ancf_newton_stats;

/* Result of the last Newton solve. */
typedef struct {
    int iterations;
    double residual;       /* ||r||_2 at the returned state */
    double residual_floor; /* round-off floor of ||r||_2 at the returned state */
    double increment;      /* last scaled increment max_i |du_i| / scale_i */
} ancf_newton_report;

typedef struct {
    const ancf_model *model;
    ancf_system sys;
    ancf_csc A; /* view on sys arrays */
    const ancf_linsolver_ops *ops;
    void *lctx;
    double *q;     /* full coordinates, ndof */
    double *r;     /* residual, neq */
    double *rabs;  /* absolute force contributions, neq */
    double *du;    /* increment, neq */
    double *scale; /* increment scale per equation: beam length for positions, 1 for slopes */
    double *qabs;  /* |q| per equation, for the round-off floor */
    ancf_newton_stats stats;
} ancf_newton;

/* Creates the context: pattern, scatter map, symbolic analysis, workspace. ops NULL = default. */
ancf_status ancf_newton_init(ancf_newton *nw, const ancf_model *m, const ancf_linsolver_ops *ops);
/* Frees everything the context owns. */
void ancf_newton_free(ancf_newton *nw);

/* Solves r(u, lambda) = 0 starting from u (neq, updated in place). Converged when the scaled
   increment is <= tol AND ||r||_2 <= max(tol * ||lambda p||_2, floor), with p the dead plus torque
   load at the starting state, and floor estimates
   the round-off of r (8 eps (|| |K| |q| ||_2 + || sum |f_e| ||_2)): below it the residual
   cannot be resolved in double precision. Returns ANCF_ERR_NOT_FINITE, ANCF_ERR_DIVERGED
   (residual grew 1e8-fold or the increment exceeded 1e3 beam lengths), ANCF_ERR_MAX_ITER or
   the linear solver's ANCF_ERR_SINGULAR; u is then the last iterate (the caller keeps the
   last converged state). Allocates nothing. */
ancf_status ancf_newton_solve(ancf_newton *nw, double *u, double lambda, double tol, int max_iter,
                              ancf_newton_report *rep);

/* Residual and round-off floor of the state u at load factor lambda (no factorisation). */
void ancf_newton_residual(ancf_newton *nw, const double *u, double lambda, double *norm, double *floor);

#endif
