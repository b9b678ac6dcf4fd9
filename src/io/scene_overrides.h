/* --set overrides: "json.path=value" strings applied to the parsed tree before validation. */
#ifndef ANCF_IO_SCENE_OVERRIDES_H
#define ANCF_IO_SCENE_OVERRIDES_H

#include <stddef.h>

#include <cjson/cJSON.h>

#include "core/status.h"
#include "io/json_lines.h"

/* Applies overrides[0..n) in order to the object root: each sets the value at its path,
   creating missing objects and arrays on the way (an array index may be one past the end,
   which appends). The value is parsed as JSON, or taken as a string when it is not JSON
   (a value starting with '{', '[' or '"' must be valid JSON). The map gets the new values
   tagged with their override's index, so later messages say "--set path". The override
   strings must outlive the map. Returns ANCF_OK, or ANCF_ERR_INVALID / ANCF_ERR_NOMEM
   with one line in err ("--set json.path: message"). */
ancf_status io_apply_overrides(cJSON *root, jl_map *m, const char *const *overrides, int n,
                               char *err, size_t errlen);

#endif
