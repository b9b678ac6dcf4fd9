/* Test helper for the dynamics tests: a scene as a time-integration problem, end-point probes. */
#ifndef ANCF_TEST_DYN_UTIL_H
#define ANCF_TEST_DYN_UTIL_H

#include "fem/model.h"
#include "solve/dynamics.h"

#define DYN_PROBE_MAX 16

typedef struct {
    ancf_model *model;
    ancf_dynamic_options opt; /* the scene's dynamic study */
    const ancf_linsolver_ops *ops;
} dyn_problem;

/* Loads SCENES_DIR/name with the overrides and builds the model; 0 on failure (printed). */
int dyn_problem_load(const char *name, const char *const *overrides, int n, dyn_problem *p);
void dyn_problem_free(dyn_problem *p);

/* Records the end point's displacement at the output times equal (to 1e-9 s) to times[]. */
typedef struct {
    const ancf_model *model;
    int n;
    double times[DYN_PROBE_MAX];
    double ux[DYN_PROBE_MAX], uy[DYN_PROBE_MAX];
    int found[DYN_PROBE_MAX];
    double last_t, last_ux, last_uy;  /* the last output */
} dyn_probe;

void dyn_probe_init(dyn_probe *pr, const ancf_model *m, int n, const double *times);
/* ancf_dyn_callbacks.output for a dyn_probe. */
void dyn_probe_output(void *user, const ancf_dyn_state *s);

/* Integrates p with options o (p->opt when NULL), recording into pr (may be NULL); with
   omega not NULL also estimates omega_max first. Returns the run's status. */
ancf_status dyn_run(const dyn_problem *p, const ancf_dynamic_options *o, dyn_probe *pr, ancf_dynamic_result *res,
                    double *omega);

#endif
