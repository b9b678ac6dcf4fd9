/* The studies `run` can perform, one file each: static, path, eigen, dynamic. */
#ifndef ANCF_STUDY_H
#define ANCF_STUDY_H

#include "app.h"
#include "fem/model.h"
#include "scene_args.h"
#include "solve/modal.h"

/* Each runs the study of model m (built from the scene of a), reports on ctx->out as text or
   JSON (a->json) and returns an exit status (APP_OK, APP_FAILED when the solver failed). */
int study_run_static(app_ctx *ctx, const scene_args *a, ancf_model *m);
/* Dynamic study: also writes study.csv when set; Ctrl-C stops it at the last completed step. */
int study_run_dynamic(app_ctx *ctx, const scene_args *a, ancf_model *m);
/* Path study: traced path, critical points (limit / bifurcation), equilibria at given loads;
   a bad control (fixed coordinate, point off the beam, no load) is APP_BAD_INPUT. */
int study_run_path(app_ctx *ctx, const scene_args *a, ancf_model *m);
/* Eigen study: vibration modes (about the reference or a static state), linearised buckling,
   lowest tangent eigenvalues along a load path; mode shapes in --json with --samples K. */
int study_run_eigen(app_ctx *ctx, const scene_args *a, ancf_model *m);
/* The modal options of an eigen study (modes, solver, shift, tolerances). */
void study_modal_options(const ancf_eigen_def *e, ancf_modal_options *mo);

#endif
