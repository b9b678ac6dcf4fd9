/* JSON path strings such as "loads[0].value": splitting into components and building them. */
#ifndef ANCF_IO_JSON_PATH_H
#define ANCF_IO_JSON_PATH_H

#include <stddef.h>

/* Longest path the loader builds for a message; longer ones are cut (lines still resolve
   to the nearest ancestor). */
#define JPATH_MAX 512

/* One component: an object member (key[0..key_len), index -1) or an array element (index >= 0,
   key NULL). */
typedef struct {
    const char *key;
    size_t key_len;
    long index;
} jpath_comp;

/* Reads the next component of the path text [begin, end) at *p and advances *p. Grammar:
   the first component is a key or "[digits]"; then ".key" or "[digits]"; a key is one or
   more bytes other than '.', '[' and ']'; an index has at most 9 digits. Returns 1 for a
   component, 0 at the end, -1 when the text is malformed. */
int jpath_next(const char **p, const char *begin, const char *end, jpath_comp *c);

/* Writes parent + ".key" (just key at the top level, parent "") into out[0..n). Returns 0
   (and a cut path) when it does not fit. */
int jpath_key(char *out, size_t n, const char *parent, const char *key, size_t key_len);

/* Writes parent + "[i]" into out[0..n). Returns 0 (and a cut path) when it does not fit. */
int jpath_index(char *out, size_t n, const char *parent, long i);

#endif
