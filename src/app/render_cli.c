/* Shared option parsing, output checks and PNG writing of the drawing commands. */
#include "render_cli.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

void render_cli_defaults(render_cli *o)
{
    o->width = 1280;
    o->height = 720;
    o->backend = RD_BACKEND_AUTO;
    o->png_level = 6;
}

int render_cli_option(app_ctx *ctx, const char *cmd, int argc, char **argv, int *i, render_cli *o)
{
    const char *s = argv[*i];
    const int is_size = strcmp(s, "--size") == 0, is_backend = strcmp(s, "--backend") == 0,
              is_level = strcmp(s, "--png-level") == 0;
    if (!is_size && !is_backend && !is_level) return 0;
    if (*i + 1 >= argc) {
        fprintf(ctx->err, "%s: %s needs a value\n", cmd, s);
        return -1;
    }
    const char *v = argv[++*i];
    if (is_size) {
        char *end = NULL;
        errno = 0;
        const long w = strtol(v, &end, 10);
        long h = -1;
        if (end && (*end == 'x' || *end == 'X')) h = strtol(end + 1, &end, 10);
        if (errno || !end || *end != '\0' || h < 0 || w < 0 || w > 1000000 || h > 1000000) {
            fprintf(ctx->err, "%s: --size %s: expected WIDTHxHEIGHT in pixels, e.g. 1280x720\n", cmd, v);
            return -1;
        }
        char err[160];
        if (!rd_check_size((int)w, (int)h, err, sizeof err)) {
            fprintf(ctx->err, "%s: --size %s: %s\n", cmd, v, err);
            return -1;
        }
        o->width = (int)w;
        o->height = (int)h;
    } else if (is_backend) {
        if (!rd_backend_parse(v, &o->backend)) {
            fprintf(ctx->err, "%s: --backend %s: expected auto, osmesa or egl\n", cmd, v);
            return -1;
        }
        if (!rd_backend_compiled(o->backend)) {
            fprintf(ctx->err, "%s: --backend %s: this build has no %s backend\n", cmd, v, v);
            return -1;
        }
    } else {
        char *end = NULL;
        const long l = strtol(v, &end, 10);
        if (!end || *end != '\0' || end == v || l < 0 || l > 9) {
            fprintf(ctx->err, "%s: --png-level %s: expected an integer from 0 (fastest) to 9 (smallest)\n", cmd, v);
            return -1;
        }
        o->png_level = (int)l;
    }
    return 1;
}

int render_cli_is_file(const char *path)
{
    const size_t n = strlen(path);
    return n > 4 && (strcmp(path + n - 4, ".png") == 0 || strcmp(path + n - 4, ".PNG") == 0);
}

int render_cli_check_out(app_ctx *ctx, const char *cmd, const char *path)
{
    char dir[4096];
    if (render_cli_is_file(path)) {
        const char *slash = strrchr(path, '/');
        if (!slash)
            snprintf(dir, sizeof dir, ".");
        else if (slash == path)
            snprintf(dir, sizeof dir, "/");
        else
            snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
    } else {
        snprintf(dir, sizeof dir, "%s", path);
    }
    struct stat st;
    if (stat(dir, &st) != 0) {
        fprintf(ctx->err, "%s: --out %s: directory '%s': %s\n", cmd, path, dir, strerror(errno));
        return APP_BAD_INPUT;
    }
    if (!S_ISDIR(st.st_mode)) {
        fprintf(ctx->err, "%s: --out %s: '%s' is not a directory (a file name must end in .png)\n", cmd, path, dir);
        return APP_BAD_INPUT;
    }
    if (access(dir, W_OK) != 0) {
        fprintf(ctx->err, "%s: --out %s: directory '%s' is not writable: %s\n", cmd, path, dir, strerror(errno));
        return APP_BAD_INPUT;
    }
    return APP_OK;
}

int render_cli_renderer(app_ctx *ctx, const char *cmd, const render_cli *o, rd_renderer **out)
{
    rd_options ro = rd_default_options();
    ro.backend = o->backend;
    ro.width = o->width;
    ro.height = o->height;
    char err[1200];
    const ancf_status st = rd_renderer_create(&ro, out, err, sizeof err);
    if (st != ANCF_OK) {
        fprintf(ctx->err, "%s: %s\n", cmd, err);
        return st == ANCF_ERR_INVALID ? APP_BAD_INPUT : APP_FAILED;
    }
    return APP_OK;
}

int render_cli_write(app_ctx *ctx, const char *cmd, rd_renderer *r, const char *path, const rd_png_text *meta,
                     int n_meta, int level)
{
    rd_image img;
    if (rd_renderer_pixels(r, &img) != ANCF_OK) {
        fprintf(ctx->err, "%s: no image to write\n", cmd);
        return APP_FAILED;
    }
    rd_png_text text[40];
    int n = 0;
    text[n++] = (rd_png_text){"Software", "ancf " ANCF_VERSION};
    text[n++] = (rd_png_text){"version", ANCF_VERSION};
    for (int i = 0; i < n_meta && n < 40; i++) text[n++] = meta[i];
    rd_png_options po = rd_png_default_options();
    po.level = level;
    po.text = text;
    po.n_text = n;
    char err[600];
    if (rd_png_write(path, &img, &po, err, sizeof err) != ANCF_OK) {
        fprintf(ctx->err, "%s: %s\n", cmd, err);
        return APP_FAILED;
    }
    return APP_OK;
}

void render_cli_safe_name(const char *s, char *buf, size_t n)
{
    size_t k = 0;
    for (; *s && k + 1 < n; s++) {
        const char ch = *s;
        const int ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '.' ||
                       ch == '-' || ch == '_';
        buf[k++] = ok ? ch : '_';
    }
    if (k == 0 && n > 1) buf[k++] = '_';
    buf[k] = '\0';
}
