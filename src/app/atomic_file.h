/* Atomic file output: write a temporary file beside the target, then rename it over. */
#ifndef ANCF_ATOMIC_FILE_H
#define ANCF_ATOMIC_FILE_H

#include <stddef.h>
#include <stdio.h>

/* Writes the whole content to f; returns 1 on success. */
typedef int (*app_file_writer)(FILE *f, const void *user);

/* Writes path atomically: writer fills a temporary file in the same directory, which is
   flushed, synced and renamed over path. On any failure the temporary file is removed, path is
   untouched (a previous good file survives), err gets "cannot write PATH: reason", and 0 is
   returned. */
int app_write_atomic(const char *path, app_file_writer writer, const void *user, char *err, size_t errlen);

#endif
