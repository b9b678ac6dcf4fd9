/* Test helper for the path-following tests: load a scene with overrides, follow its path
   study as `ancf run` does, keep model and result. */
#ifndef ANCF_TEST_PATH_SCENE_H
#define ANCF_TEST_PATH_SCENE_H

#include "fem/model.h"
#include "solve/path.h"

typedef struct {
    ancf_model *model;
    ancf_newton nw;
    ancf_path ps;
    ancf_path_options opt;
    ancf_path_result res;
    double *u;
    double ref; /* |loads[0].value|: "load" = load factor * ref */
    ancf_status status;
} path_scene;

/* Loads SCENES_DIR/name with the overrides, follows its path study; returns 0 when the scene
   or the setup fails (printing why); the run's status is in out->status. */
int path_scene_run(const char *name, const char *const *overrides, int n, path_scene *out);
/* Frees what path_scene_run made. */
void path_scene_free(path_scene *s);

#endif
