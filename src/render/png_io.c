/* PNG output (atomic: temporary file + rename) with text metadata, and PNG input for the
   snapshot tests; the only file that includes libpng. */
#include <errno.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <png.h>

#include "render/render.h"

rd_png_options rd_png_default_options(void)
{
    rd_png_options o = {6, NULL, 0, 0};
    return o;
}

typedef struct {
    char *msg;
    size_t len;
} png_err_ctx;

static void on_png_error(png_structp png, png_const_charp msg)
{
    png_err_ctx *e = png_get_error_ptr(png);
    if (e && e->msg) snprintf(e->msg, e->len, "libpng: %s", msg);
    png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

static int is_ascii(const char *s)
{
    for (; *s; s++)
        if ((unsigned char)*s >= 0x80) return 0;
    return 1;
}

/* Writes the image to an open stream; 0 on failure (message in err). */
static int write_png_stream(FILE *f, const rd_image *img, const rd_png_options *o, char *err, size_t errlen)
{
    png_err_ctx ectx = {err, errlen};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ectx, on_png_error, on_png_warning);
    if (!png) {
        snprintf(err, errlen, "libpng: cannot create the writer");
        return 0;
    }
    png_infop info = png_create_info_struct(png);
    png_textp volatile text = NULL;
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        snprintf(err, errlen, "libpng: cannot create the writer");
        return 0;
    }
    /* volatile: read after a longjmp back here */
    volatile int ok = 0;
    if (setjmp(png_jmpbuf(png))) goto done;
    png_init_io(png, f);
    png_set_compression_level(png, o->level < 0 ? 0 : o->level > 9 ? 9 : o->level);
    /* The "up" filter alone: as small as libpng's adaptive choice for these images (flat
       areas, horizontal and vertical edges) and twice as fast to encode. */
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_set_IHDR(png, info, (png_uint_32)img->width, (png_uint_32)img->height, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (o->n_text > 0) {
        png_textp t = calloc((size_t)o->n_text, sizeof *t);
        text = t;
        if (!t) {
            snprintf(err, errlen, "out of memory");
            goto done;
        }
        for (int i = 0; i < o->n_text; i++) {
            t[i].compression = is_ascii(o->text[i].value) ? PNG_TEXT_COMPRESSION_NONE : PNG_ITXT_COMPRESSION_NONE;
            t[i].key = (png_charp)(uintptr_t)o->text[i].key;
            t[i].text = (png_charp)(uintptr_t)o->text[i].value;
        }
        png_set_text(png, info, t, o->n_text);
    }
    png_write_info(png, info);
    png_set_filler(png, 0, PNG_FILLER_AFTER); /* input rows are RGBA; drop the alpha byte */
    for (int y = 0; y < img->height; y++) {
        if (o->fail_after_rows > 0 && y == o->fail_after_rows) {
            snprintf(err, errlen, "write failed after %d rows (test hook)", y);
            goto done;
        }
        png_write_row(png, img->rgba + (size_t)y * 4 * (size_t)img->width);
    }
    png_write_end(png, NULL);
    ok = 1;
done:
    png_destroy_write_struct(&png, &info);
    free((void *)text);
    return ok;
}

ancf_status rd_png_write(const char *path, const rd_image *img, const rd_png_options *opt, char *err,
                         size_t errlen)
{
    const rd_png_options def = rd_png_default_options();
    const rd_png_options *o = opt ? opt : &def;
    if (!img || !img->rgba || img->width <= 0 || img->height <= 0) {
        snprintf(err, errlen, "%s: no image to write", path);
        return ANCF_ERR_INVALID;
    }
    /* The temporary file sits beside the target so that rename() is atomic. */
    const char *slash = strrchr(path, '/');
    const size_t dirlen = slash ? (size_t)(slash - path) + 1 : 0;
    const size_t n = strlen(path) + 16;
    char *tmp = malloc(n);
    if (!tmp) {
        snprintf(err, errlen, "out of memory");
        return ANCF_ERR_NOMEM;
    }
    snprintf(tmp, n, "%.*s.%s.XXXXXX", (int)dirlen, path, slash ? slash + 1 : path);
    const int fd = mkstemp(tmp);
    if (fd < 0) {
        snprintf(err, errlen, "cannot create a file in '%.*s': %s", dirlen ? (int)dirlen : 1, dirlen ? path : ".",
                 strerror(errno));
        free(tmp);
        return ANCF_ERR_IO;
    }
    const mode_t mask = umask(022);
    umask(mask);
    (void)fchmod(fd, 0666 & ~mask); /* mkstemp makes 0600; a failure only leaves it so */
    FILE *f = fdopen(fd, "wb");
    if (!f) {
        snprintf(err, errlen, "%s: %s", tmp, strerror(errno));
        close(fd);
        unlink(tmp);
        free(tmp);
        return ANCF_ERR_IO;
    }
    int ok = write_png_stream(f, img, o, err, errlen);
    if (fflush(f) != 0 && ok) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        ok = 0;
    }
    if (fclose(f) != 0 && ok) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        ok = 0;
    }
    if (ok && rename(tmp, path) != 0) {
        snprintf(err, errlen, "cannot write '%s': %s", path, strerror(errno));
        ok = 0;
    }
    if (!ok) unlink(tmp);
    free(tmp);
    return ok ? ANCF_OK : ANCF_ERR_IO;
}

ancf_status rd_png_read(const char *path, rd_image *img, char *err, size_t errlen)
{
    memset(img, 0, sizeof *img);
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&pi, path)) {
        snprintf(err, errlen, "%s: %s", path, pi.message);
        return ANCF_ERR_IO;
    }
    pi.format = PNG_FORMAT_RGBA;
    unsigned char *buf = malloc(PNG_IMAGE_SIZE(pi));
    if (!buf) {
        png_image_free(&pi);
        snprintf(err, errlen, "out of memory");
        return ANCF_ERR_NOMEM;
    }
    if (!png_image_finish_read(&pi, NULL, buf, 0, NULL)) {
        snprintf(err, errlen, "%s: %s", path, pi.message);
        free(buf);
        png_image_free(&pi);
        return ANCF_ERR_IO;
    }
    img->width = (int)pi.width;
    img->height = (int)pi.height;
    img->rgba = buf;
    png_image_free(&pi);
    return ANCF_OK;
}

int rd_png_read_text(const char *path, const char *key, char *buf, size_t n)
{
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, on_png_error, on_png_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    volatile int found = 0;
    if (!png || !info) goto done;
    if (setjmp(png_jmpbuf(png))) goto done;
    png_init_io(png, f);
    png_read_info(png, info);
    png_textp text = NULL;
    int nt = 0;
    png_get_text(png, info, &text, &nt);
    for (int i = 0; i < nt; i++)
        if (strcmp(text[i].key, key) == 0) {
            snprintf(buf, n, "%s", text[i].text);
            found = 1;
            break;
        }
done:
    if (png) png_destroy_read_struct(&png, info ? &info : NULL, NULL);
    fclose(f);
    return found;
}

void rd_image_free(rd_image *img)
{
    if (!img) return;
    free(img->rgba);
    img->rgba = NULL;
    img->width = img->height = 0;
}
