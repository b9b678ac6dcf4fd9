/* OSMesa backend: a 3.3 core profile context from Mesa's off-screen library (llvmpipe). */
#include <stdio.h>
#include <stdlib.h>

#include <GL/osmesa.h>

#include "render/glctx.h"

struct rd_glctx {
    OSMesaContext ctx;
    unsigned char dummy[4 * 4 * 4]; /* OSMesa needs a colour buffer to make current; we never
                                       draw into it (all drawing goes to FBOs) */
};

static rd_glctx *osmesa_create(char *err, size_t errlen)
{
    rd_glctx *c = calloc(1, sizeof *c);
    if (!c) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    const int attribs[] = {OSMESA_FORMAT,         OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                           OSMESA_STENCIL_BITS,   0,           OSMESA_ACCUM_BITS, 0,
                           OSMESA_PROFILE,        OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    c->ctx = OSMesaCreateContextAttribs(attribs, NULL);
    if (!c->ctx) {
        snprintf(err, errlen, "OSMesa: cannot create an OpenGL 3.3 core context");
        free(c);
        return NULL;
    }
    if (!OSMesaMakeCurrent(c->ctx, c->dummy, GL_UNSIGNED_BYTE, 4, 4)) {
        snprintf(err, errlen, "OSMesa: cannot make the context current");
        OSMesaDestroyContext(c->ctx);
        free(c);
        return NULL;
    }
    return c;
}

static void osmesa_destroy(rd_glctx *c)
{
    if (!c) return;
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(c->ctx);
    free(c);
}

static rd_gl_proc osmesa_getproc(const char *name) { return (rd_gl_proc)OSMesaGetProcAddress(name); }

const rd_glctx_backend rd_glctx_osmesa = {"osmesa", osmesa_create, osmesa_destroy, osmesa_getproc};
