/* The `ancf study KIND` commands: convergence, work-precision and stability sweeps of a scene. */
#ifndef ANCF_STUDY_COMMANDS_H
#define ANCF_STUDY_COMMANDS_H

#include "app.h"

/* Each takes the arguments after KIND (see study_sweep.h for the shared options) and returns
   an exit status: APP_OK, APP_BAD_INPUT (bad options or scene), APP_FAILED (output could not
   be written). Runs that fail inside a sweep are reported in the table, not as a failure. */
int study_convergence(app_ctx *ctx, int argc, char **argv);
int study_work_precision(app_ctx *ctx, int argc, char **argv);
int study_stability(app_ctx *ctx, int argc, char **argv);

#endif
