/* Shader programs, buffers, textures and framebuffers; the only drawing code that calls GL. */
#include "render/gpu.h"

#include <stdio.h>
#include <string.h>

#include "render/colormap.h"
#include "render/font.h"

extern const char ancf_shader_geom_vert[], ancf_shader_geom_frag[];
extern const char ancf_shader_text_vert[], ancf_shader_text_frag[];

static GLuint compile(rd_gpu *g, GLenum type, const char *src, const char *name, char *err, size_t errlen)
{
    const GLuint s = g->gl.CreateShader(type);
    g->gl.ShaderSource(s, 1, &src, NULL);
    g->gl.CompileShader(s);
    GLint ok = 0;
    g->gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[512] = "";
        g->gl.GetShaderInfoLog(s, sizeof log, NULL, log);
        snprintf(err, errlen, "shader %s does not compile: %s", name, log);
        g->gl.DeleteShader(s);
        return 0;
    }
    return s;
}

static GLuint program(rd_gpu *g, const char *vs, const char *fs, const char *name, char *err, size_t errlen)
{
    const GLuint v = compile(g, GL_VERTEX_SHADER, vs, name, err, errlen);
    if (!v) return 0;
    const GLuint f = compile(g, GL_FRAGMENT_SHADER, fs, name, err, errlen);
    if (!f) {
        g->gl.DeleteShader(v);
        return 0;
    }
    const GLuint p = g->gl.CreateProgram();
    g->gl.AttachShader(p, v);
    g->gl.AttachShader(p, f);
    g->gl.LinkProgram(p);
    g->gl.DeleteShader(v);
    g->gl.DeleteShader(f);
    GLint ok = 0;
    g->gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[512] = "";
        g->gl.GetProgramInfoLog(p, sizeof log, NULL, log);
        snprintf(err, errlen, "shader program %s does not link: %s", name, log);
        g->gl.DeleteProgram(p);
        return 0;
    }
    return p;
}

static GLuint texture(rd_gpu *g, GLenum filter)
{
    GLuint t;
    g->gl.GenTextures(1, &t);
    g->gl.BindTexture(GL_TEXTURE_2D, t);
    g->gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)filter);
    g->gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)filter);
    g->gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    g->gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

int rd_gpu_init(rd_gpu *g, rd_gl_getproc getproc, char *err, size_t errlen)
{
    memset(g, 0, sizeof *g);
    const char *missing = rd_gl_load(&g->gl, getproc);
    if (missing) {
        snprintf(err, errlen, "the OpenGL context lacks %s", missing);
        return 0;
    }
    rd_gl *gl = &g->gl;
    GLint major = 0, minor = 0;
    gl->GetIntegerv(GL_MAJOR_VERSION, &major);
    gl->GetIntegerv(GL_MINOR_VERSION, &minor);
    snprintf(g->info, sizeof g->info, "%s, OpenGL %s", (const char *)gl->GetString(GL_RENDERER),
             (const char *)gl->GetString(GL_VERSION));
    if (major < 3 || (major == 3 && minor < 3)) {
        snprintf(err, errlen, "OpenGL 3.3 needed, the context has %d.%d (%s)", major, minor, g->info);
        return 0;
    }
    gl->GetIntegerv(GL_MAX_SAMPLES, &g->max_samples);
    g->prog_geom = program(g, ancf_shader_geom_vert, ancf_shader_geom_frag, "geom", err, errlen);
    if (!g->prog_geom) return 0;
    g->prog_text = program(g, ancf_shader_text_vert, ancf_shader_text_frag, "text", err, errlen);
    if (!g->prog_text) return 0;
    g->geom_size = gl->GetUniformLocation(g->prog_geom, "u_size");
    g->text_size = gl->GetUniformLocation(g->prog_text, "u_size");
    g->text_atlas_size = gl->GetUniformLocation(g->prog_text, "u_atlas_size");
    gl->UseProgram(g->prog_geom);
    gl->Uniform1i(gl->GetUniformLocation(g->prog_geom, "u_cmap"), 0);
    gl->UseProgram(g->prog_text);
    gl->Uniform1i(gl->GetUniformLocation(g->prog_text, "u_atlas"), 1);
    gl->Uniform2f(g->text_atlas_size, (float)RD_ATLAS_SIZE, (float)RD_ATLAS_SIZE);

    gl->GenVertexArrays(1, &g->vao);
    gl->BindVertexArray(g->vao);
    gl->GenBuffers(1, &g->vbo);
    gl->BindBuffer(GL_ARRAY_BUFFER, g->vbo);
    gl->VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(rd_vertex), (const void *)offsetof(rd_vertex, x));
    gl->VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(rd_vertex), (const void *)offsetof(rd_vertex, a));
    gl->VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(rd_vertex), (const void *)offsetof(rd_vertex, rgba));
    for (GLuint i = 0; i < 3; i++) gl->EnableVertexAttribArray(i);

    gl->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl->PixelStorei(GL_PACK_ALIGNMENT, 4);
    static unsigned char table[2 * RD_CMAP_SIZE * 4];
    rd_cmap_table(table);
    gl->ActiveTexture(GL_TEXTURE0);
    g->tex_cmap = texture(g, GL_LINEAR);
    gl->TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, RD_CMAP_SIZE, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, table);
    gl->ActiveTexture(GL_TEXTURE1);
    g->tex_atlas = texture(g, GL_NEAREST);
    gl->TexImage2D(GL_TEXTURE_2D, 0, GL_R8, RD_ATLAS_SIZE, RD_ATLAS_SIZE, 0, GL_RED, GL_UNSIGNED_BYTE, NULL);
    gl->ActiveTexture(GL_TEXTURE0);
    if (gl->GetError() != GL_NO_ERROR) {
        snprintf(err, errlen, "OpenGL error while setting up the renderer");
        return 0;
    }
    return 1;
}

static void free_target(rd_gpu *g)
{
    rd_gl *gl = &g->gl;
    if (g->fbo_ms) gl->DeleteFramebuffers(1, &g->fbo_ms);
    if (g->rb_ms) gl->DeleteRenderbuffers(1, &g->rb_ms);
    if (g->fbo_res) gl->DeleteFramebuffers(1, &g->fbo_res);
    if (g->rb_res) gl->DeleteRenderbuffers(1, &g->rb_res);
    g->fbo_ms = g->rb_ms = g->fbo_res = g->rb_res = 0;
}

static int make_fbo(rd_gpu *g, int samples, GLuint *fbo, GLuint *rb)
{
    rd_gl *gl = &g->gl;
    gl->GenRenderbuffers(1, rb);
    gl->BindRenderbuffer(GL_RENDERBUFFER, *rb);
    if (samples > 1)
        gl->RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, g->width, g->height);
    else
        gl->RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, g->width, g->height);
    gl->GenFramebuffers(1, fbo);
    gl->BindFramebuffer(GL_FRAMEBUFFER, *fbo);
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, *rb);
    return gl->CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE && gl->GetError() == GL_NO_ERROR;
}

int rd_gpu_target(rd_gpu *g, int w, int h, int samples, char *err, size_t errlen)
{
    free_target(g);
    GLint max_rb = 0;
    g->gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
    if (w > max_rb || h > max_rb) {
        snprintf(err, errlen, "image size %dx%d exceeds the renderer's limit of %d pixels per side", w, h, (int)max_rb);
        return 0;
    }
    if (samples > g->max_samples) samples = g->max_samples;
    if (samples < 1) samples = 1;
    g->width = w;
    g->height = h;
    g->samples = samples;
    if (!make_fbo(g, 1, &g->fbo_res, &g->rb_res) || (samples > 1 && !make_fbo(g, samples, &g->fbo_ms, &g->rb_ms))) {
        snprintf(err, errlen, "cannot create a %dx%d framebuffer (%d samples)", w, h, samples);
        free_target(g);
        return 0;
    }
    return 1;
}

int rd_gpu_draw(rd_gpu *g, const rd_canvas *c, rd_font *font, char *err, size_t errlen)
{
    rd_gl *gl = &g->gl;
    gl->BindFramebuffer(GL_FRAMEBUFFER, g->samples > 1 ? g->fbo_ms : g->fbo_res);
    gl->Viewport(0, 0, g->width, g->height);
    gl->ClearColor(c->background.r / 255.0f, c->background.g / 255.0f, c->background.b / 255.0f, 1.0f);
    gl->Clear(GL_COLOR_BUFFER_BIT);
    gl->Enable(GL_BLEND);
    gl->BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    if (g->samples > 1) gl->Enable(GL_MULTISAMPLE);

    int y0 = 0, y1 = 0;
    const unsigned char *atlas = rd_font_atlas(font, &y0, &y1);
    if (y1 > y0) { /* upload the rows with new glyphs only */
        gl->ActiveTexture(GL_TEXTURE1);
        gl->BindTexture(GL_TEXTURE_2D, g->tex_atlas);
        gl->TexSubImage2D(GL_TEXTURE_2D, 0, 0, y0, RD_ATLAS_SIZE, y1 - y0, GL_RED, GL_UNSIGNED_BYTE,
                          atlas + (size_t)y0 * RD_ATLAS_SIZE);
    }
    gl->ActiveTexture(GL_TEXTURE1);
    gl->BindTexture(GL_TEXTURE_2D, g->tex_atlas);
    gl->ActiveTexture(GL_TEXTURE0);
    gl->BindTexture(GL_TEXTURE_2D, g->tex_cmap);

    gl->BindVertexArray(g->vao);
    gl->BindBuffer(GL_ARRAY_BUFFER, g->vbo);
    const size_t bytes = c->n * sizeof(rd_vertex);
    gl->BufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(bytes ? bytes : sizeof(rd_vertex)), c->n ? c->v : NULL,
                   GL_STREAM_DRAW);
    gl->UseProgram(g->prog_geom);
    gl->Uniform2f(g->geom_size, (float)g->width, (float)g->height);
    gl->UseProgram(g->prog_text);
    gl->Uniform2f(g->text_size, (float)g->width, (float)g->height);
    for (size_t i = 0; i < c->ncmd; i++) {
        gl->UseProgram(c->cmd[i].text ? g->prog_text : g->prog_geom);
        gl->DrawArrays(GL_TRIANGLES, (GLint)c->cmd[i].first, (GLsizei)c->cmd[i].count);
    }
    if (g->samples > 1) {
        gl->BindFramebuffer(GL_READ_FRAMEBUFFER, g->fbo_ms);
        gl->BindFramebuffer(GL_DRAW_FRAMEBUFFER, g->fbo_res);
        gl->BlitFramebuffer(0, 0, g->width, g->height, 0, 0, g->width, g->height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    const GLenum e = gl->GetError();
    if (e != GL_NO_ERROR) {
        snprintf(err, errlen, "OpenGL error 0x%x while drawing", (unsigned)e);
        return 0;
    }
    return 1;
}

int rd_gpu_read(rd_gpu *g, unsigned char *rgba)
{
    rd_gl *gl = &g->gl;
    gl->BindFramebuffer(GL_READ_FRAMEBUFFER, g->fbo_res);
    gl->ReadBuffer(GL_COLOR_ATTACHMENT0);
    /* The shaders draw with y down in clip space, so GL's first (bottom) row holds the
       image's top row: the rows come out top to bottom. */
    gl->ReadPixels(0, 0, g->width, g->height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    return 1;
}

void rd_gpu_free(rd_gpu *g)
{
    rd_gl *gl = &g->gl;
    if (!gl->DeleteProgram) return;
    free_target(g);
    if (g->prog_geom) gl->DeleteProgram(g->prog_geom);
    if (g->prog_text) gl->DeleteProgram(g->prog_text);
    if (g->vbo) gl->DeleteBuffers(1, &g->vbo);
    if (g->vao) gl->DeleteVertexArrays(1, &g->vao);
    if (g->tex_cmap) gl->DeleteTextures(1, &g->tex_cmap);
    if (g->tex_atlas) gl->DeleteTextures(1, &g->tex_atlas);
    memset(g, 0, sizeof *g);
}
