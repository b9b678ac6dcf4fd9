/* study (type "eigen"): the eigen study's keys, parsed into ancf_eigen_def. */
#ifndef ANCF_IO_SCENE_STUDY_EIGEN_H
#define ANCF_IO_SCENE_STUDY_EIGEN_H

#include "io/scene_check.h"

/* Parses an "eigen" study object v at path into out->eigen (and the static keys load_steps,
   tolerance, max_iterations, linear_solver used by "about": "static" and "load_path"),
   filling the defaults for absent keys first (6 modes about the reference, automatic solver
   and shift, vibration on, amplitude 0.05, no buckling, no load path; a "load_path" object
   defaults to 10 steps up to load factor 1). Vibration needs a mass (beam.section.density or
   rhoA); one of vibration, buckling, load_path must be asked for. Returns 1, or 0 after sc_fail. */
int sc_parse_study_eigen(sc_ctx *c, const cJSON *v, const char *path, ancf_study_def *out);

#endif
