/* The effective scene (scene text with "path=value" overrides applied) re-emitted as JSON. */
#ifndef ANCF_SCENE_SAVE_H
#define ANCF_SCENE_SAVE_H

#include <stddef.h>

#include "core/status.h"

/* Writes the effective scene of text (a scene that loads; source names it in messages) with
   overrides[0..n) applied as ancf_scene_load_string does, as JSON: the whole scene for path
   NULL or "", else the value at that JSON path ("beam.section", "loads[0].value"). Numbers
   keep their spelling from the text or the override; a value goes on one line when it fits
   in 88 columns, else one member per line, indented by 2. On success *out is a NUL-terminated
   string ending in a newline, to be freed with ancf_free. Errors: ANCF_ERR_INVALID with one
   line in err ("beam.elemnts: not in the scene (did you mean 'beam.elements'?)", or the
   loader's message for a bad override), ANCF_ERR_NOMEM. Does not validate the schema. */
ancf_status ancf_scene_emit(const char *text, const char *source, const char *const *overrides,
                            int n_overrides, const char *path, char **out, char *err,
                            size_t errlen);

/* Calls fn once for the JSON path of every value of the effective scene, in document order
   ("beam", "beam.geometry", "beam.geometry.type", ..., "loads[0].value"); is_container is 1
   for objects and arrays. Returns ANCF_OK, ANCF_ERR_INVALID (text or an override does not
   parse) or ANCF_ERR_NOMEM. */
ancf_status ancf_scene_paths(const char *text, const char *const *overrides, int n_overrides,
                             void (*fn)(void *user, const char *path, int is_container),
                             void *user);

#endif
