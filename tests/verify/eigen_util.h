/* Test helper for the eigen tests: scene (file or text) with overrides -> model and modal options. */
#ifndef ANCF_TEST_EIGEN_UTIL_H
#define ANCF_TEST_EIGEN_UTIL_H

#include "fem/model.h"
#include "solve/modal.h"

/* Loads SCENES_DIR/name (or, when text is not NULL, that scene text) with the overrides and
   builds its model; NULL on failure (printing why). */
ancf_model *eigen_load(const char *name, const char *text, const char *const *overrides, int n);

/* Modal options from the model's eigen study (modes, solver, shift, tolerances). */
void eigen_options(const ancf_model *m, ancf_modal_options *o);

/* Vibration about the static solution of the model's loads (load factor 1): static solve,
   then ancf_modal_solve at the solution. Returns the status of the first failing step. */
ancf_status eigen_about_static(const ancf_model *m, const ancf_modal_options *o, ancf_modal_result *r);

#endif
