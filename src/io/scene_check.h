/* Validation context and typed value checks shared by the scene schema files. */
/* Every failure becomes one "SOURCE:LINE: json.path: message" or "--set json.path: message". */
#ifndef ANCF_IO_SCENE_CHECK_H
#define ANCF_IO_SCENE_CHECK_H

#include <stddef.h>

#include <cjson/cJSON.h>

#include "fem/scene_def.h"
#include "io/io_text.h"
#include "io/json_lines.h"
#include "io/json_path.h"

typedef struct {
    const char *source;       /* file name (or caller's label) used in messages */
    const jl_map *lines;
    char *err;
    size_t errlen;
    int failed;               /* set by the first failure; later ones are ignored */
    ancf_scene_def *def;
    /* known once beam is parsed; used by "at" */
    double length;            /* arc length of the centreline */
    int nodes;                /* number of nodes */
    int closed;               /* 1 for a circle */
    int accuracy;             /* 1: the scene has an "accuracy" key, so beam.elements (or a
                                 dynamic study's dt) may be left out; nodes is 0 until known */
} sc_ctx;

/* Reports a failure at path (the line is that of the deepest part of path that exists; a
   path set by --set is reported as "--set path"). Returns 0 so callers can `return sc_fail`. */
int sc_fail(sc_ctx *c, const char *path, const char *fmt, ...) IO_PRINTF(3, 4);

/* Like sc_fail for the nth member named key of the object at parent (its own line); the
   printed path is parent.key with the key clipped. */
int sc_fail_member(sc_ctx *c, const char *parent, const char *key, int nth, const char *fmt,
                   ...) IO_PRINTF(5, 6);

/* Describes v for "got ...": a number as written, "the string \"...\"", "an array", ... */
void sc_got(const sc_ctx *c, const char *path, const cJSON *v, char *buf, size_t n);

/* Fails unless v is an object / an array. */
int sc_object(sc_ctx *c, const cJSON *v, const char *path);
int sc_array(sc_ctx *c, const cJSON *v, const char *path);

/* Checks that every member of obj is in the NULL-terminated list keys and none is repeated.
   what, when not NULL, names the variant the list belongs to ("a 'line' geometry"). */
int sc_keys(sc_ctx *c, const cJSON *obj, const char *path, const char *const *keys,
            const char *what);

/* The member key of obj, or NULL (case-sensitive). */
const cJSON *sc_member(const cJSON *obj, const char *key);

/* Sets *out to the member key of obj; fails with "missing required key" when absent. */
int sc_require(sc_ctx *c, const cJSON *obj, const char *path, const char *key,
               const cJSON **out);

/* Child path helpers (cut paths still resolve to an ancestor's line). */
void sc_path_key(char *out, const char *parent, const char *key);
void sc_path_index(char *out, const char *parent, long i);

/* A finite number; expect describes what was wanted ("a number", "a positive number"). */
int sc_number(sc_ctx *c, const cJSON *v, const char *path, const char *expect, double *out);

/* A finite number > 0. */
int sc_positive(sc_ctx *c, const cJSON *v, const char *path, double *out);

/* An integer in [lo, hi] ("expected an integer >= lo" when hi is unbounded, i.e. hi <
   lo; "expected an integer from lo to hi" otherwise; expect, when not NULL, replaces that
   text). cap > 0 is a sanity limit on top, reported as "too large". */
int sc_int(sc_ctx *c, const cJSON *v, const char *path, long lo, long hi, long cap,
           const char *expect, int *out);

/* A string that fits buf[0..n) with its terminator. */
int sc_string(sc_ctx *c, const cJSON *v, const char *path, char *buf, size_t n);

/* A string from the NULL-terminated list names; *out is its index. noun names the kind of
   value in messages ("formulation"). */
int sc_enum(sc_ctx *c, const cJSON *v, const char *path, const char *noun,
            const char *const *names, int *out);

/* An array of exactly two finite numbers; shape documents it ("[x, y]"). */
int sc_vec2(sc_ctx *c, const cJSON *v, const char *path, const char *shape, double out[2]);

/* Writes "'a', 'b' or 'c'" for a NULL-terminated list. */
void sc_list_names(char *buf, size_t n, const char *const *names, const char *quote,
                   const char *last_sep);

#endif
