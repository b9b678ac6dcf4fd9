/* Text: the embedded DejaVu Sans rasterised by FreeType (grayscale, light hinting) into a
   glyph atlas that gpu.c uploads as a texture. The only file that includes FreeType is
   font.c. Internal to src/render. */
#ifndef ANCF_RENDER_FONT_H
#define ANCF_RENDER_FONT_H

#include <stddef.h>

#define RD_ATLAS_SIZE 2048

typedef struct {
    unsigned code;    /* Unicode code point */
    int size;         /* pixel size */
    unsigned index;   /* FreeType glyph index */
    int x, y, w, h;   /* bitmap rectangle in the atlas */
    int left, top;    /* bitmap origin relative to the pen: left, and top above the baseline */
    long advance;     /* horizontal advance, 26.6 fixed point */
} rd_glyph;

typedef struct rd_font rd_font;

/* Loads the embedded font; NULL with a message on failure. */
rd_font *rd_font_create(char *err, size_t errlen);
void rd_font_free(rd_font *f);

/* The glyph of code at pixel size (rasterised into the atlas on first use); a missing glyph
   gives the font's .notdef box. NULL only when the atlas or the cache is full (thousands of
   glyphs: not reached by the page layouts, whose font sizes are capped). */
const rd_glyph *rd_font_glyph(rd_font *f, unsigned code, int size);

/* Kerning between two glyph indices at a size, 26.6 fixed point (0 without a kern table). */
long rd_font_kerning(rd_font *f, unsigned left, unsigned right, int size);

/* Ascender and descender (positive, below the baseline) of a size, pixels. */
void rd_font_metrics(rd_font *f, int size, int *ascent, int *descent);

/* Width of a UTF-8 string at a size, pixels (as laid out by the canvas). */
double rd_font_width(rd_font *f, const char *utf8, int size);

/* The atlas (RD_ATLAS_SIZE^2 bytes, coverage 0..255, rows of RD_ATLAS_SIZE bytes) and the
   rows [*y0, *y1) that changed since the last call (empty: *y0 == *y1); the change is then
   forgotten. */
const unsigned char *rd_font_atlas(rd_font *f, int *y0, int *y1);

/* Decodes the next code point of a UTF-8 string, advancing *s (invalid bytes give U+FFFD). */
unsigned rd_utf8_next(const char **s);

#endif
