/* Solving a scene without printing, for commands that draw or plot results (render, plot):
   the static solve, the sequence of equal load steps, and the elastica reference of a
   cantilever scene. */
#ifndef ANCF_SCENE_SOLVE_H
#define ANCF_SCENE_SOLVE_H

#include "app.h"
#include "fem/model.h"
#include "reference/elastica.h"
#include "solve/dynamics.h"
#include "solve/statics.h"

typedef struct {
    ancf_model *model;
    ancf_newton nw;
    double *u;  /* reduced displacement, neq */
    double *q;  /* full coordinates of the last converged state (owned by nw), ndof */
    ancf_static_result res;
} app_solved;

/* Builds the model of def and solves its static study (load stepping as in `run`). Reports
   on ctx->err with the prefix cmd. Returns APP_OK, APP_BAD_INPUT (the model cannot be built)
   or APP_FAILED (the solve did not converge; *out then holds the last converged state and
   must still be freed). */
int app_solve_static(app_ctx *ctx, const char *cmd, const ancf_scene_def *def, app_solved *out);

/* Builds the model and solver of def without solving (u = 0, q = reference). */
int app_solved_init(app_ctx *ctx, const char *cmd, const ancf_scene_def *def, app_solved *out);

/* From the state in s, solves the equilibria at load factors k / steps, k = 1..steps (each
   step halved up to 20 times when Newton fails), calling fn(user, k, lambda, q) after each;
   fn returning nonzero stops. Returns APP_OK or APP_FAILED (reported on ctx->err). */
typedef int (*app_step_fn)(void *user, int k, double lambda, const double *q);
int app_static_steps(app_ctx *ctx, const char *cmd, app_solved *s, int steps, app_step_fn fn, void *user);

void app_solved_free(app_solved *s);

/* Path study of s's scene (path following from the reference as in `run`), then the states of
   its equilibria at the reported loads (study.report_loads): each found by re-tracing the
   path to the point before it and solving Newton at its load there (then from the point
   after it), accepted when its controlled displacement matches the reported one. Writes up
   to max states into q (max x ndof) and their load factors into lambda; *n gets the number.
   Returns APP_OK, APP_BAD_INPUT (bad path options) or APP_FAILED (reported on ctx->err). */
int app_path_equilibria(app_ctx *ctx, const char *cmd, app_solved *s, int max, double *q, double *lambda, int *n);

/* Dynamic study of model m (options from its scene; t_end > 0 replaces study.t_end), calling
   fn(user, state) at t = 0 and every output time (and at the final state when the run stops
   early). Ctrl-C stops it. Returns APP_OK when it reached t_end, APP_BAD_INPUT for bad
   options, APP_FAILED otherwise (reported on ctx->err). */
typedef void (*app_dyn_fn)(void *user, const ancf_dyn_state *s);
int app_run_dynamic(app_ctx *ctx, const char *cmd, const ancf_model *m, double t_end, app_dyn_fn fn, void *user);

/* The extensible-elastica problem of a cantilever scene (straight beam clamped at its start,
   one force at its end, any direction), with the beam's start point and unit axis t mapping
   local results to global ones; 0 with the reason in *why otherwise. (cmd_reference.c has
   the same recogniser.) */
int app_elastica_problem(const ancf_scene_def *d, ancf_elastica_problem *p, double start[2], double t[2],
                         const char **why);

#endif
