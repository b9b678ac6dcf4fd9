/* cJSON's allocation hooks for the io layer: ancf_malloc / ancf_free, with a flag that tells a
   parse that failed for lack of memory from one that failed on the text. */
#ifndef ANCF_IO_JSON_ALLOC_H
#define ANCF_IO_JSON_ALLOC_H

/* Routes cJSON's allocations through ancf_malloc / ancf_free and clears the out-of-memory
   flag; call before each cJSON parse or build. Not thread-safe (cJSON's hooks are global). */
void io_json_begin(void);

/* 1 when a cJSON allocation failed since the last io_json_begin. */
int io_json_out_of_memory(void);

#endif
