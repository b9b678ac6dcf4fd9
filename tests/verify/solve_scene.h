/* Test helper: load a scene file with overrides, solve its static study, keep the state. */
#ifndef ANCF_TEST_SOLVE_SCENE_H
#define ANCF_TEST_SOLVE_SCENE_H

#include "fem/model.h"
#include "fem/sampling.h"
#include "solve/statics.h"

typedef struct {
    ancf_model *model;
    ancf_newton nw;
    double *u;
    double *q; /* full coordinates of the solution (owned by nw) */
    ancf_static_result res;
    ancf_status status;
} solved_scene;

/* Loads SCENES_DIR/name with the given overrides and solves it; returns 0 on any failure
   (printing why). */
int solve_scene(const char *name, const char *const *overrides, int n, solved_scene *out);
/* Frees what solve_scene made. */
void solved_scene_free(solved_scene *s);
/* Sample at the end of the beam. */
ancf_sample solved_scene_end(const solved_scene *s);

#endif
