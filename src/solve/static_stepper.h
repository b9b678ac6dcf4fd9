/* The static load stepping of statics.c advanced one accepted load step at a time (REPL `step`). */
#ifndef ANCF_STATIC_STEPPER_H
#define ANCF_STATIC_STEPPER_H

#include "solve/statics.h"

/* Stepping state. The increments follow ancf_static_solve exactly (first increment
   1 / load_steps, halved and retried from the last converged state after a failure, grown by
   1.5 after a step converging in <= 4 iterations, the last one cut to land on 1), so stepping
   from the reference to load factor 1 gives the same state as ancf_static_solve. */
typedef struct {
    ancf_newton *nw;
    ancf_static_options opt;
    double *u;            /* the caller's state (neq): always the last converged state */
    double *u_conv;       /* owned copy of it */
    double lambda;        /* load factor of u */
    double dl;            /* next load-factor increment */
    int load_steps;       /* steps accepted since init */
    int rejected_steps;   /* attempts cut back since init */
    ancf_newton_stats s0; /* nw->stats at init */
    double time_s;        /* wall time spent in ancf_static_stepper_step */
    ancf_newton_report last; /* the last Newton solve (accepted or not) */
    int last_iterations;  /* Newton iterations of the last accepted step */
} ancf_static_stepper;

/* Starts stepping the model of nw from the state u (neq, converged at load factor lambda in
   [0, 1]; zeros and 0 = the reference). u stays the caller's and is updated by every step.
   Returns ANCF_OK, ANCF_ERR_INVALID for a bad lambda or options, or ANCF_ERR_NOMEM. */
ancf_status ancf_static_stepper_init(ancf_static_stepper *s, ancf_newton *nw, const ancf_static_options *o,
                                     double *u, double lambda);

/* Advances to the next converged load factor: one accepted step, failed attempts halved and
   retried as in ancf_static_solve (o->progress is called before each attempt; nonzero stops
   with ANCF_ERR_INTERRUPTED). Returns ANCF_OK, ANCF_ERR_INVALID when the load factor is
   already 1, or the failure (ANCF_ERR_SINGULAR at the unloaded reference, ANCF_ERR_STEP_TOO_SMALL,
   ANCF_ERR_NOMEM); on failure u and lambda keep the last converged state. */
ancf_status ancf_static_stepper_step(ancf_static_stepper *s);

/* 1 when the load factor has reached 1. */
int ancf_static_stepper_done(const ancf_static_stepper *s);

/* Fills res as ancf_static_solve would for everything stepped since init, with status st;
   evaluates the strain energy of u (so nw->q holds the expanded state afterwards). */
void ancf_static_stepper_result(ancf_static_stepper *s, ancf_status st, ancf_static_result *res);

/* Frees what the stepper owns (not u, not nw). */
void ancf_static_stepper_free(ancf_static_stepper *s);

#endif
