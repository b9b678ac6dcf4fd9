/* Scene JSON -> ancf_scene_def, strictly validated; the only layer that includes cJSON. */
#ifndef ANCF_SCENE_IO_H
#define ANCF_SCENE_IO_H

#include <stddef.h>

#include "core/status.h"
#include "fem/scene_def.h"

/* Loads and validates a scene file. overrides are n strings "json.path=value" (value is
   parsed as JSON, or taken as a string when it is not valid JSON) applied before validation.
   On success fills *out (ancf_scene_def_defaults() for what the file leaves out); on error
   leaves *out untouched, returns ANCF_ERR_IO (cannot open or read), ANCF_ERR_NOMEM or
   ANCF_ERR_INVALID and writes one line, without a newline, to err (cut to errlen):
   "FILE:LINE: json.path: message", "FILE:LINE: syntax error near '...'", or for a value
   that came from an override "--set json.path: message". LINE is where the value at the
   path starts; for a missing key, where its parent object starts. Files over 4 MiB or with
   NUL bytes are rejected; nesting is limited to 64 levels. */
ancf_status ancf_scene_load_file(const char *path, const char *const *overrides, int n_overrides,
                                 ancf_scene_def *out, char *err, size_t errlen);

/* Same as ancf_scene_load_file for the NUL-terminated text already in memory; source (NULL:
   "<string>") names it in messages. */
ancf_status ancf_scene_load_string(const char *text, const char *source,
                                   const char *const *overrides, int n_overrides,
                                   ancf_scene_def *out, char *err, size_t errlen);

#endif
