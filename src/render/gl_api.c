/* Loading of the GL 3.3 core function table through a context's get-proc-address. */
#include "render/gl_api.h"

#include <string.h>

const char *rd_gl_load(rd_gl *gl, rd_gl_getproc getproc)
{
    memset(gl, 0, sizeof *gl);
    rd_gl_proc p;
    /* void (*)(void) is the generic function pointer type: casts from it are well defined. */
#define RD_GL_LOAD(type, name)   \
    p = getproc("gl" #name);     \
    if (!p) return "gl" #name;   \
    gl->name = (type)p;
    RD_GL_FUNCTIONS(RD_GL_LOAD)
#undef RD_GL_LOAD
    return NULL;
}
