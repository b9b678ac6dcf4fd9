/* FreeType glyph rasterisation into a shelf-packed atlas, cached by (code point, size). */
#include "render/font.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ft2build.h>
#include FT_FREETYPE_H

extern const unsigned char ancf_font_dejavu_sans[];
extern const unsigned long ancf_font_dejavu_sans_size;

#define CACHE_SIZE 4096 /* power of two */

struct rd_font {
    FT_Library lib;
    FT_Face face;
    int cur_size;
    unsigned char *atlas;
    int shelf_x, shelf_y, shelf_h;
    int dirty0, dirty1; /* changed rows [dirty0, dirty1) */
    rd_glyph cache[CACHE_SIZE];
    unsigned char used[CACHE_SIZE];
    int n_cached;
};

rd_font *rd_font_create(char *err, size_t errlen)
{
    rd_font *f = calloc(1, sizeof *f);
    if (!f) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    f->atlas = calloc(RD_ATLAS_SIZE, RD_ATLAS_SIZE);
    if (!f->atlas || FT_Init_FreeType(&f->lib)) {
        snprintf(err, errlen, "cannot initialise FreeType");
        free(f->atlas);
        free(f);
        return NULL;
    }
    if (FT_New_Memory_Face(f->lib, ancf_font_dejavu_sans, (FT_Long)ancf_font_dejavu_sans_size, 0, &f->face)) {
        snprintf(err, errlen, "cannot load the embedded font (DejaVu Sans)");
        FT_Done_FreeType(f->lib);
        free(f->atlas);
        free(f);
        return NULL;
    }
    f->shelf_x = f->shelf_y = 1; /* keep a blank border */
    f->dirty0 = 0;
    f->dirty1 = RD_ATLAS_SIZE;
    return f;
}

void rd_font_free(rd_font *f)
{
    if (!f) return;
    FT_Done_Face(f->face);
    FT_Done_FreeType(f->lib);
    free(f->atlas);
    free(f);
}

static void set_size(rd_font *f, int size)
{
    if (f->cur_size == size) return;
    FT_Set_Pixel_Sizes(f->face, 0, (FT_UInt)size);
    f->cur_size = size;
}

/* Places a w x h bitmap in the atlas; 0 if full. */
static int atlas_place(rd_font *f, int w, int h, int *x, int *y)
{
    if (w + 2 > RD_ATLAS_SIZE || h + 2 > RD_ATLAS_SIZE) return 0;
    if (f->shelf_x + w + 1 > RD_ATLAS_SIZE) {
        f->shelf_y += f->shelf_h + 1;
        f->shelf_x = 1;
        f->shelf_h = 0;
    }
    if (f->shelf_y + h + 1 > RD_ATLAS_SIZE) return 0;
    *x = f->shelf_x;
    *y = f->shelf_y;
    f->shelf_x += w + 1;
    if (h > f->shelf_h) f->shelf_h = h;
    return 1;
}

const rd_glyph *rd_font_glyph(rd_font *f, unsigned code, int size)
{
    unsigned hsh = (code * 2654435761u) ^ ((unsigned)size * 40503u);
    unsigned i = hsh & (CACHE_SIZE - 1);
    while (f->used[i]) {
        if (f->cache[i].code == code && f->cache[i].size == size) return &f->cache[i];
        i = (i + 1) & (CACHE_SIZE - 1);
    }
    if (f->n_cached >= CACHE_SIZE / 2) return NULL;
    set_size(f, size);
    const FT_UInt index = FT_Get_Char_Index(f->face, code);
    if (FT_Load_Glyph(f->face, index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT)) return NULL;
    const FT_GlyphSlot s = f->face->glyph;
    rd_glyph g = {code, size, index, 0, 0, (int)s->bitmap.width, (int)s->bitmap.rows, s->bitmap_left,
                  s->bitmap_top, (long)s->advance.x};
    if (g.w > 0 && g.h > 0) {
        if (!atlas_place(f, g.w, g.h, &g.x, &g.y)) return NULL;
        for (int r = 0; r < g.h; r++)
            memcpy(f->atlas + (size_t)(g.y + r) * RD_ATLAS_SIZE + g.x, s->bitmap.buffer + (ptrdiff_t)r * s->bitmap.pitch,
                   (size_t)g.w);
        if (f->dirty0 == f->dirty1) {
            f->dirty0 = g.y;
            f->dirty1 = g.y + g.h;
        } else {
            if (g.y < f->dirty0) f->dirty0 = g.y;
            if (g.y + g.h > f->dirty1) f->dirty1 = g.y + g.h;
        }
    }
    f->cache[i] = g;
    f->used[i] = 1;
    f->n_cached++;
    return &f->cache[i];
}

long rd_font_kerning(rd_font *f, unsigned left, unsigned right, int size)
{
    if (!FT_HAS_KERNING(f->face) || !left || !right) return 0;
    set_size(f, size);
    FT_Vector k;
    if (FT_Get_Kerning(f->face, left, right, FT_KERNING_DEFAULT, &k)) return 0;
    return (long)k.x;
}

void rd_font_metrics(rd_font *f, int size, int *ascent, int *descent)
{
    set_size(f, size);
    *ascent = (int)((f->face->size->metrics.ascender + 63) >> 6);
    *descent = (int)((-f->face->size->metrics.descender + 63) >> 6);
}

double rd_font_width(rd_font *f, const char *utf8, int size)
{
    long pen = 0;
    unsigned prev = 0;
    while (*utf8) {
        const rd_glyph *g = rd_font_glyph(f, rd_utf8_next(&utf8), size);
        if (!g) continue;
        pen += rd_font_kerning(f, prev, g->index, size) + g->advance;
        prev = g->index;
    }
    return (double)pen / 64.0;
}

const unsigned char *rd_font_atlas(rd_font *f, int *y0, int *y1)
{
    *y0 = f->dirty0;
    *y1 = f->dirty1;
    f->dirty0 = f->dirty1 = 0;
    return f->atlas;
}

unsigned rd_utf8_next(const char **s)
{
    const unsigned char *p = (const unsigned char *)*s;
    unsigned c = p[0];
    int n = 0;
    if (c < 0x80) {
        *s += 1;
        return c;
    } else if ((c & 0xE0) == 0xC0) {
        c &= 0x1F;
        n = 1;
    } else if ((c & 0xF0) == 0xE0) {
        c &= 0x0F;
        n = 2;
    } else if ((c & 0xF8) == 0xF0) {
        c &= 0x07;
        n = 3;
    } else {
        *s += 1;
        return 0xFFFD;
    }
    for (int i = 1; i <= n; i++) {
        if ((p[i] & 0xC0) != 0x80) {
            *s += i;
            return 0xFFFD;
        }
        c = (c << 6) | (p[i] & 0x3F);
    }
    *s += n + 1;
    return c;
}
