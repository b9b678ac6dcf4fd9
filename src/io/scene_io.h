/* Scene JSON -> ancf_scene_def, strictly validated; the only layer that includes cJSON. */
#ifndef ANCF_SCENE_IO_H
#define ANCF_SCENE_IO_H

#include <stddef.h>

#include "core/status.h"
#include "fem/scene_def.h"

/* Loads and validates a scene file. overrides are n strings "json.path=value" (value is
   parsed as JSON, or taken as a string when it is not valid JSON) applied before validation.
   On error returns ANCF_ERR_IO (cannot read) or ANCF_ERR_INVALID and writes one line to err:
   "FILE:LINE: json.path: message" (for an override: "--set json.path: message"). */
ancf_status ancf_scene_load_file(const char *path, const char *const *overrides, int n_overrides,
                                 ancf_scene_def *out, char *err, size_t errlen);

/* Same as ancf_scene_load_file for text already in memory; source names it in messages. */
ancf_status ancf_scene_load_string(const char *text, const char *source,
                                   const char *const *overrides, int n_overrides,
                                   ancf_scene_def *out, char *err, size_t errlen);

#endif
