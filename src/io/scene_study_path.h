/* study (type "path"): the path-following study's keys, parsed into ancf_path_def. */
#ifndef ANCF_IO_SCENE_STUDY_PATH_H
#define ANCF_IO_SCENE_STUDY_PATH_H

#include "io/scene_check.h"

/* Parses a "path" study object v at path into out->path (and the Newton keys tolerance,
   max_iterations, linear_solver of out), filling the defaults for absent keys first
   (arc length, cylindrical, automatic step, 100 steps, 6 target iterations, step ratio 10,
   detection on, control = the point of loads[0] and its larger component). Needs the beam,
   supports and loads parsed. Returns 1, or 0 after sc_fail. */
int sc_parse_study_path(sc_ctx *c, const cJSON *v, const char *path, ancf_study_def *out);

#endif
