/* Path -> line map of a JSON text: a small scanner records where every value starts. */
/* cJSON keeps no positions; --set overrides graft their values onto the same tree. */
#ifndef ANCF_IO_JSON_LINES_H
#define ANCF_IO_JSON_LINES_H

#include <stddef.h>

#include "io/json_path.h"

/* Deepest nesting of objects and arrays a scene may use (the schema needs 4). */
#define JL_MAX_DEPTH 64

/* One value of the text. Nodes are addressed by index; node 0 is the root value. */
typedef struct {
    int parent, first_child, last_child, next;
    int n_children;
    long index;          /* array element index; -1 for an object member and for the root */
    const char *key;     /* member name: the raw body of the JSON string, or plain bytes */
    size_t key_len;
    int key_escaped;     /* 1: key holds JSON escapes (decoded when compared) */
    int line;            /* 1-based line where the value starts (in the text it came from) */
    int origin;          /* -1: the scene text; k >= 0: the value of overrides[k] */
    const char *num;     /* a number value as written, else NULL */
    size_t num_len;
} jl_node;

typedef struct {
    jl_node *nodes;
    int n, cap;
} jl_map;

typedef enum { JL_OK, JL_NOMEM, JL_TOO_DEEP, JL_SYNTAX } jl_result;

/* Makes an empty map holding only the root node (origin -1, line 1). JL_NOMEM on failure. */
jl_result jl_init(jl_map *m);

/* Frees the map's storage (the texts it points into are the caller's). */
void jl_free(jl_map *m);

/* Scans the one JSON value in text[0..len) (already accepted by cJSON; bytes <= 32 are
   whitespace as in cJSON, a UTF-8 BOM is skipped) into node `node`, adding its members and
   elements as children tagged with `origin`. depth is the nesting depth of `node` (0 for the
   root). Returns JL_TOO_DEEP with *line set when containers nest deeper than JL_MAX_DEPTH.
   The map points into text, which must outlive it. */
jl_result jl_scan(jl_map *m, int node, const char *text, size_t len, int origin, int depth,
                  int *line);

/* First child of node matching c (member name or element index), or -1. */
int jl_child(const jl_map *m, int node, const jpath_comp *c);

/* Appends a child named by c (the key bytes are kept by pointer) with the given origin and
   returns it, or -1 when out of memory. An element child gets the next free index. */
int jl_add_child(jl_map *m, int node, const jpath_comp *c, int origin);

/* Makes node a leaf of the given origin (children dropped, line 0, no number text). */
void jl_reset(jl_map *m, int node, int origin);

/* The nth (0-based) member of object node named key (a C string), or -1. */
int jl_member_nth(const jl_map *m, int node, const char *key, int nth);

/* The node of the deepest prefix of path that exists (the root for ""); *exact says whether
   the whole path was found. */
int jl_lookup(const jl_map *m, const char *path, int *exact);

/* 1-based line of byte offset off in text. */
int jl_line_of(const char *text, size_t off);

/* For text that cJSON rejected at offset stop: returns 1 and the line when containers
   nest deeper than JL_MAX_DEPTH before stop, else 0. */
int jl_too_deep_before(const char *text, size_t stop, int *line);

#endif
