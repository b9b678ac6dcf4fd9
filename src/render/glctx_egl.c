/* EGL backend: a 3.3 core context on Mesa's surfaceless platform (no window system, no
   surface: drawing goes to FBOs). Mesa is asked for its software rasteriser (llvmpipe) so that
   the pixels equal OSMesa's and the goldens', unless ANCF_GL_HARDWARE=1 is set. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "render/glctx.h"

struct rd_glctx {
    EGLDisplay dpy;
    EGLContext ctx;
};

static int has_extension(const char *list, const char *name)
{
    const size_t n = strlen(name);
    for (const char *p = list; p && (p = strstr(p, name)) != NULL; p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
    return 0;
}

static rd_glctx *egl_create(char *err, size_t errlen)
{
    const char *hw = getenv("ANCF_GL_HARDWARE");
    if (!(hw && strcmp(hw, "1") == 0)) setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
    const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_MESA_platform_surfaceless") || !has_extension(client, "EGL_EXT_platform_base")) {
        snprintf(err, errlen, "EGL: the surfaceless platform (EGL_MESA_platform_surfaceless) is not available");
        return NULL;
    }
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!get_display) {
        snprintf(err, errlen, "EGL: eglGetPlatformDisplayEXT missing");
        return NULL;
    }
    rd_glctx *c = calloc(1, sizeof *c);
    if (!c) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    c->dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    EGLint major = 0, minor = 0;
    if (c->dpy == EGL_NO_DISPLAY || !eglInitialize(c->dpy, &major, &minor)) {
        snprintf(err, errlen, "EGL: cannot initialise the surfaceless display (error 0x%x)", (unsigned)eglGetError());
        free(c);
        return NULL;
    }
    if (!has_extension(eglQueryString(c->dpy, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context") ||
        !eglBindAPI(EGL_OPENGL_API)) {
        snprintf(err, errlen, "EGL: desktop OpenGL without a surface is not supported by this driver");
        eglTerminate(c->dpy);
        free(c);
        return NULL;
    }
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    c->ctx = eglCreateContext(c->dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (c->ctx == EGL_NO_CONTEXT || !eglMakeCurrent(c->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, c->ctx)) {
        snprintf(err, errlen, "EGL: cannot create an OpenGL 3.3 core context (error 0x%x)", (unsigned)eglGetError());
        if (c->ctx != EGL_NO_CONTEXT) eglDestroyContext(c->dpy, c->ctx);
        eglTerminate(c->dpy);
        free(c);
        return NULL;
    }
    return c;
}

/* The display is not terminated: EGL displays belong to the process (a later
   eglInitialize of the same display is a no-op), and eglTerminate would unload Mesa's driver
   before exit, so that the driver's own small caches could no longer be attributed by
   LeakSanitizer and would show up as leaks of unknown origin. */
static void egl_destroy(rd_glctx *c)
{
    if (!c) return;
    eglMakeCurrent(c->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(c->dpy, c->ctx);
    eglReleaseThread();
    free(c);
}

static rd_gl_proc egl_getproc(const char *name) { return (rd_gl_proc)eglGetProcAddress(name); }

const rd_glctx_backend rd_glctx_egl = {"egl", egl_create, egl_destroy, egl_getproc};
