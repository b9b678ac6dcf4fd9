/* Minimal streaming JSON writer for the program's --json results (numbers with 17 digits). */
#ifndef ANCF_JSON_WRITER_H
#define ANCF_JSON_WRITER_H

#include <stdio.h>

typedef struct {
    FILE *out;
    int depth;
    int need_comma[32];
} json_writer;

/* Starts writing to out. */
void jw_init(json_writer *w, FILE *out);
/* Opens an object/array, as a member named key when inside an object (key NULL in arrays). */
void jw_object(json_writer *w, const char *key);
void jw_array(json_writer *w, const char *key);
/* Closes the innermost object/array. */
void jw_end(json_writer *w, char close);
/* Members / elements: numbers (non-finite as null), integers, booleans, strings, vectors. */
void jw_number(json_writer *w, const char *key, double v);
void jw_int(json_writer *w, const char *key, long v);
void jw_bool(json_writer *w, const char *key, int v);
void jw_string(json_writer *w, const char *key, const char *s);
void jw_vec2(json_writer *w, const char *key, double a, double b);

#endif
