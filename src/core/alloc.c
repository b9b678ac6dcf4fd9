/* Default allocation hooks over malloc/free with an allocation counter. */
#include "alloc.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static ancf_allocator g_alloc;
static int g_has_alloc;
static size_t g_count;

void ancf_set_allocator(const ancf_allocator *a)
{
    if (a) {
        g_alloc = *a;
        g_has_alloc = 1;
    } else {
        g_has_alloc = 0;
    }
}

void *ancf_malloc(size_t size)
{
    if (size == 0) size = 1;
    g_count++;
    return g_has_alloc ? g_alloc.alloc(size, g_alloc.user) : malloc(size);
}

void *ancf_calloc(size_t n, size_t size)
{
    if (size != 0 && n > SIZE_MAX / size) return NULL;
    void *p = ancf_malloc(n * size);
    if (p && n * size > 0) memset(p, 0, n * size);
    return p;
}

void ancf_free(void *ptr)
{
    if (!ptr) return;
    if (g_has_alloc)
        g_alloc.free(ptr, g_alloc.user);
    else
        free(ptr);
}

size_t ancf_alloc_count(void) { return g_count; }
