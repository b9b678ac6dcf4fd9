/* Options and output shared by the drawing commands (render, plot, and those to come): image
   size, GL backend, PNG level, output paths, renderer creation, PNG writing with metadata. */
#ifndef ANCF_RENDER_CLI_H
#define ANCF_RENDER_CLI_H

#include "app.h"
#include "render/render.h"

typedef struct {
    int width, height;
    rd_backend backend;
    int png_level;
} render_cli;

/* 1280 x 720, backend auto, PNG level 6. */
void render_cli_defaults(render_cli *o);

/* If argv[*i] is --size WxH, --backend NAME or --png-level L, consumes it (and its value,
   advancing *i) and returns 1; returns 0 if it is not one of them and -1 after reporting a
   bad value on ctx->err. */
int render_cli_option(app_ctx *ctx, const char *cmd, int argc, char **argv, int *i, render_cli *o);

/* 1 if path names a PNG file (ends in .png), else it is a directory. */
int render_cli_is_file(const char *path);

/* Checks that the directory that will receive the output exists and is writable (for a
   file: its parent). Returns APP_OK or APP_BAD_INPUT (reported). */
int render_cli_check_out(app_ctx *ctx, const char *cmd, const char *path);

/* Creates the renderer; APP_FAILED (reported) when no GL context can be created. */
int render_cli_renderer(app_ctx *ctx, const char *cmd, const render_cli *o, rd_renderer **out);

/* Reads the renderer's image and writes it atomically to path with the text chunks
   (plus Software = "ancf VERSION"). Returns APP_OK or APP_FAILED (reported). */
int render_cli_write(app_ctx *ctx, const char *cmd, rd_renderer *r, const char *path, const rd_png_text *meta,
                     int n_meta, int level);

/* A file-name-safe copy of s (letters, digits, '.', '-', '_'; others become '_'). */
void render_cli_safe_name(const char *s, char *buf, size_t n);

#endif
