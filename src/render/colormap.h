/* Colour maps: perceptual sequential (viridis) and diverging (Moreland's cool-warm, centred
   on zero), and a qualitative palette for plot series (Okabe-Ito). Pure functions, no GL. */
#ifndef ANCF_RENDER_COLORMAP_H
#define ANCF_RENDER_COLORMAP_H

#define RD_CMAP_SIZE 256

typedef enum { RD_CMAP_SEQUENTIAL = 0, RD_CMAP_DIVERGING = 1 } rd_cmap_id;

/* Colour of map id at t in [0, 1] (clamped), as sRGB components in [0, 1]. */
void rd_cmap_eval(rd_cmap_id id, double t, double rgb[3]);

/* Fills the RD_CMAP_SIZE x 2 RGBA8 table uploaded as the colour map texture: row 0 the
   sequential map, row 1 the diverging one; entry i is the map at t = i / (RD_CMAP_SIZE - 1). */
void rd_cmap_table(unsigned char out[2 * RD_CMAP_SIZE * 4]);

/* CIE L* (D65) of an sRGB colour in [0, 1]^3. */
double rd_srgb_lightness(const double rgb[3]);

/* Qualitative series colour k (cycled), sRGB bytes. */
void rd_palette(int k, unsigned char rgb[3]);

#endif
