/* Test helper: a scene file of scenes/ (or a scene text) with overrides -> its model. */
#ifndef ANCF_TEST_SCENE_MODEL_H
#define ANCF_TEST_SCENE_MODEL_H

#include "fem/model.h"

/* Loads SCENES_DIR/name (or, when text is not NULL, that scene text named name) with the
   overrides and builds its model; NULL on failure (printing why on stderr). */
ancf_model *test_scene_model(const char *name, const char *text, const char *const *overrides, int n);

#endif
