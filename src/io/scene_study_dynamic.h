/* study (type "dynamic"): the time-integration study's keys, parsed into ancf_dynamic_def. */
#ifndef ANCF_IO_SCENE_STUDY_DYNAMIC_H
#define ANCF_IO_SCENE_STUDY_DYNAMIC_H

#include "io/scene_check.h"

/* Parses a "dynamic" study object v at path into out->dynamic (and out->linear_solver),
   filling the defaults for absent keys first (trapezoidal, output_every = dt, rho_inf = 0.8,
   modified Newton, tolerance 1e-10, 25 iterations, fixed step, at rest, no extra points).
   Needs the beam parsed (points, mass). With an accuracy key in the scene (c->accuracy) dt
   may be absent: it stays 0 for the sizing to choose. Returns 1, or 0 after sc_fail. */
int sc_parse_study_dynamic(sc_ctx *c, const cJSON *v, const char *path, ancf_study_def *out);

#endif
