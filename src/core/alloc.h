/* Allocation hooks: every layer allocates through these so tests can count or fail them. */
#ifndef ANCF_ALLOC_H
#define ANCF_ALLOC_H

#include <stddef.h>

typedef struct {
    void *(*alloc)(size_t size, void *user);
    void (*free)(void *ptr, void *user);
    void *user;
} ancf_allocator;

/* Replaces the allocator (NULL restores malloc/free). Not thread-safe; call at start-up. */
void ancf_set_allocator(const ancf_allocator *a);

/* Allocates size bytes (uninitialised); NULL on failure or size 0 overflow. */
void *ancf_malloc(size_t size);
/* Allocates n*size zeroed bytes with overflow check; NULL on failure. */
void *ancf_calloc(size_t n, size_t size);
/* Frees memory from ancf_malloc/ancf_calloc; NULL is ignored. */
void ancf_free(void *ptr);
/* Number of allocations made so far (for tests asserting the Newton loop allocates nothing). */
size_t ancf_alloc_count(void);

#endif
