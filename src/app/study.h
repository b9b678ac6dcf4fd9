/* The studies `run` can perform, one file each: static, path, eigen, dynamic. */
#ifndef ANCF_STUDY_H
#define ANCF_STUDY_H

#include "app.h"
#include "fem/model.h"
#include "scene_args.h"

/* Each runs the study of model m (built from the scene of a), reports on ctx->out as text or
   JSON (a->json) and returns an exit status (APP_OK, APP_FAILED when the solver failed). */
int study_run_static(app_ctx *ctx, const scene_args *a, ancf_model *m);

#endif
