/* GL resources of a renderer: the two shader programs, vertex buffer, colour-map and glyph
   textures, the multisampled framebuffer and its single-sample resolve target; drawing of a
   canvas and readback. Internal to src/render. */
#ifndef ANCF_RENDER_GPU_H
#define ANCF_RENDER_GPU_H

#include <stddef.h>

#include "render/canvas.h"
#include "render/gl_api.h"

typedef struct {
    rd_gl gl;
    GLuint prog_geom, prog_text;
    GLint geom_size, text_size, text_atlas_size;
    GLuint vao, vbo;
    size_t vbo_bytes;
    GLuint tex_cmap, tex_atlas;
    GLuint fbo_ms, rb_ms, fbo_res, rb_res;
    int width, height, samples, max_samples;
    char info[256]; /* GL_RENDERER, GL_VERSION */
} rd_gpu;

/* Loads the GL functions through getproc, checks for 3.3, compiles the embedded shaders and
   creates the textures. 0 with a message on failure. */
int rd_gpu_init(rd_gpu *g, rd_gl_getproc getproc, char *err, size_t errlen);
/* (Re)creates the framebuffers for w x h with `samples` samples (1 = no MSAA). */
int rd_gpu_target(rd_gpu *g, int w, int h, int samples, char *err, size_t errlen);
/* Clears to the canvas background and draws its commands in order, then resolves. */
int rd_gpu_draw(rd_gpu *g, const rd_canvas *c, rd_font *font, char *err, size_t errlen);
/* Reads the resolved image into rgba (4 * w * h bytes, rows top to bottom); 0 if out of memory. */
int rd_gpu_read(rd_gpu *g, unsigned char *rgba);
/* Deletes the GL objects (the context must still be current). */
void rd_gpu_free(rd_gpu *g);

#endif
