/* The OpenGL 3.3 core functions the renderer uses, loaded through the context's
   get-proc-address so that no GL library is linked directly (OSMesa and EGL each provide
   their own dispatch). Internal to src/render. */
#ifndef ANCF_RENDER_GL_API_H
#define ANCF_RENDER_GL_API_H

#include <GL/glcorearb.h>

#include "render/glctx.h"

/* X(type, name) for every function: PFN<NAME>PROC is the pointer type from glcorearb.h. */
#define RD_GL_FUNCTIONS(X)                                                    \
    X(PFNGLGETSTRINGPROC, GetString)                                          \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                      \
    X(PFNGLGETERRORPROC, GetError)                                            \
    X(PFNGLVIEWPORTPROC, Viewport)                                            \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                        \
    X(PFNGLCLEARPROC, Clear)                                                  \
    X(PFNGLENABLEPROC, Enable)                                                \
    X(PFNGLDISABLEPROC, Disable)                                              \
    X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                          \
    X(PFNGLFINISHPROC, Finish)                                                \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                              \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                        \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                              \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)              \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                \
    X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                            \
    X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                      \
    X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                            \
    X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                      \
    X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
    X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                              \
    X(PFNGLREADBUFFERPROC, ReadBuffer)                                        \
    X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                                      \
    X(PFNGLREADPIXELSPROC, ReadPixels)                                        \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                      \
    X(PFNGLCREATESHADERPROC, CreateShader)                                    \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                    \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                  \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                      \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                            \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                    \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                  \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                    \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                      \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                    \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                          \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                  \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                        \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                        \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                          \
    X(PFNGLUNIFORM2FPROC, Uniform2f)                                          \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                              \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                        \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                              \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                        \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                  \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                        \
    X(PFNGLBUFFERDATAPROC, BufferData)                                        \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                      \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)              \
    X(PFNGLDRAWARRAYSPROC, DrawArrays)                                        \
    X(PFNGLGENTEXTURESPROC, GenTextures)                                      \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                                      \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                  \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                        \
    X(PFNGLTEXSUBIMAGE2DPROC, TexSubImage2D)                                  \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)

typedef struct {
#define RD_GL_MEMBER(type, name) type name;
    RD_GL_FUNCTIONS(RD_GL_MEMBER)
#undef RD_GL_MEMBER
} rd_gl;

/* Fills every pointer of gl through getproc; returns NULL on success or the name ("glXxx")
   of the first function the context does not provide. */
const char *rd_gl_load(rd_gl *gl, rd_gl_getproc getproc);

#endif
