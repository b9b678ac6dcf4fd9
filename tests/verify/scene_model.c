/* Test helper implementation: io -> model. */
#include "scene_model.h"

#include <stdio.h>

#include "io/scene_io.h"

ancf_model *test_scene_model(const char *name, const char *text, const char *const *overrides, int n)
{
    char path[1024], err[1024];
    ancf_scene_def def;
    ancf_status st;
    if (text) {
        st = ancf_scene_load_string(text, name, overrides, n, &def, err, sizeof err);
    } else {
        snprintf(path, sizeof path, "%s/%s", SCENES_DIR, name);
        st = ancf_scene_load_file(path, overrides, n, &def, err, sizeof err);
    }
    ancf_model *m = NULL;
    if (st == ANCF_OK) st = ancf_model_build(&def, &m, err, sizeof err);
    if (st != ANCF_OK) {
        fprintf(stderr, "%s: %s\n", name, err);
        return NULL;
    }
    return m;
}
