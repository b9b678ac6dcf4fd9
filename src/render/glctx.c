/* Which off-screen context backends were compiled in (meson options osmesa / egl). */
#include "render/glctx.h"

const rd_glctx_backend *rd_glctx_backend_for(rd_backend b)
{
    switch (b) {
#ifdef RD_HAVE_OSMESA
    case RD_BACKEND_OSMESA: return &rd_glctx_osmesa;
#endif
#ifdef RD_HAVE_EGL
    case RD_BACKEND_EGL: return &rd_glctx_egl;
#endif
    default: return NULL;
    }
}
