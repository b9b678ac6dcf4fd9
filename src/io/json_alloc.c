/* cJSON allocation hooks over ancf_malloc / ancf_free that remember a failed allocation. */
#include "io/json_alloc.h"

#include <stddef.h>

#include <cjson/cJSON.h>

#include "core/alloc.h"

static int g_oom;

static void *json_malloc(size_t size)
{
    void *p = ancf_malloc(size);
    if (!p) g_oom = 1;
    return p;
}

void io_json_begin(void)
{
    static cJSON_Hooks hooks = {json_malloc, ancf_free};
    cJSON_InitHooks(&hooks);
    g_oom = 0;
}

int io_json_out_of_memory(void) { return g_oom; }
