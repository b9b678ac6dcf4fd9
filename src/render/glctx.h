/* Off-screen OpenGL 3.3 core contexts without a display: OSMesa or EGL surfaceless, behind one
   interface, chosen at build time (meson options osmesa / egl) and at run time. The context
   has no usable default framebuffer: everything is drawn into framebuffer objects (gpu.c).
   Internal to src/render. */
#ifndef ANCF_RENDER_GLCTX_H
#define ANCF_RENDER_GLCTX_H

#include <stddef.h>

#include "core/status.h"
#include "render/render.h"

/* A context's function lookup: returns NULL for an unknown name. No GL header is needed
   here, so each backend can include its own (OSMesa's gl.h clashes with glcorearb.h). */
typedef void (*rd_gl_proc)(void);
typedef rd_gl_proc (*rd_gl_getproc)(const char *name);

typedef struct rd_glctx rd_glctx;

/* One backend's entry points (glctx_osmesa.c, glctx_egl.c). */
typedef struct {
    const char *name;
    /* Creates and makes current a 3.3+ core context; NULL with a message in err on failure. */
    rd_glctx *(*create)(char *err, size_t errlen);
    void (*destroy)(rd_glctx *c);
    rd_gl_getproc getproc;
} rd_glctx_backend;

extern const rd_glctx_backend rd_glctx_osmesa; /* defined when built with OSMesa */
extern const rd_glctx_backend rd_glctx_egl;    /* defined when built with EGL */

/* The compiled-in backend for b (RD_BACKEND_AUTO is not a backend), or NULL. */
const rd_glctx_backend *rd_glctx_backend_for(rd_backend b);

#endif
