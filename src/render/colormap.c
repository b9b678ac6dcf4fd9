/* Colour maps. Sequential: viridis (van der Walt & Smith, CC0) as the degree-6 polynomial fit
   widely used in shaders (within 0.02 of the published table, L* increasing monotonically).
   Diverging: K. Moreland, "Diverging color maps for scientific visualization" (2009), computed
   with his Msh interpolation between the published cool and warm end points. */
#include "render/colormap.h"

#include <math.h>

static const double k_pi = 3.14159265358979323846;

static double clamp01(double v) { return v < 0 ? 0 : v > 1 ? 1 : v; }

static void viridis(double t, double rgb[3])
{
    static const double c[7][3] = {
        {0.2777273272234177, 0.005407344544966578, 0.3340998053353061},
        {0.1050930431085774, 1.404613529898575, 1.384590162594685},
        {-0.3308618287255563, 0.214847559468213, 0.09509516302823659},
        {-4.634230498983486, -5.799100973351585, -19.33244095627987},
        {6.228269936347081, 14.17993336680509, 56.69055260068105},
        {4.776384997670288, -13.74514537774601, -65.35303263337234},
        {-5.435455855934631, 4.645852612178535, 26.3124352495832},
    };
    for (int k = 0; k < 3; k++) {
        double v = c[6][k];
        for (int i = 5; i >= 0; i--) v = v * t + c[i][k];
        rgb[k] = clamp01(v);
    }
}

/* --- sRGB <-> CIELAB (D65) <-> Msh ---------------------------------------------------- */

static const double k_white[3] = {0.95047, 1.0, 1.08883};

static double to_linear(double c) { return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4); }
static double to_srgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055; }

static double lab_f(double t)
{
    const double d = 6.0 / 29.0;
    return t > d * d * d ? cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
}

static double lab_finv(double t)
{
    const double d = 6.0 / 29.0;
    return t > d ? t * t * t : 3 * d * d * (t - 4.0 / 29.0);
}

static void srgb_to_lab(const double rgb[3], double lab[3])
{
    const double r = to_linear(rgb[0]), g = to_linear(rgb[1]), b = to_linear(rgb[2]);
    const double xyz[3] = {0.4124564 * r + 0.3575761 * g + 0.1804375 * b,
                           0.2126729 * r + 0.7151522 * g + 0.0721750 * b,
                           0.0193339 * r + 0.1191920 * g + 0.9503041 * b};
    const double fx = lab_f(xyz[0] / k_white[0]), fy = lab_f(xyz[1] / k_white[1]), fz = lab_f(xyz[2] / k_white[2]);
    lab[0] = 116 * fy - 16;
    lab[1] = 500 * (fx - fy);
    lab[2] = 200 * (fy - fz);
}

static void lab_to_srgb(const double lab[3], double rgb[3])
{
    const double fy = (lab[0] + 16) / 116, fx = fy + lab[1] / 500, fz = fy - lab[2] / 200;
    const double X = k_white[0] * lab_finv(fx), Y = k_white[1] * lab_finv(fy), Z = k_white[2] * lab_finv(fz);
    const double lin[3] = {3.2404542 * X - 1.5371385 * Y - 0.4985314 * Z,
                           -0.9692660 * X + 1.8760108 * Y + 0.0415560 * Z,
                           0.0556434 * X - 0.2040259 * Y + 1.0572252 * Z};
    for (int k = 0; k < 3; k++) rgb[k] = clamp01(to_srgb(clamp01(lin[k])));
}

double rd_srgb_lightness(const double rgb[3])
{
    double lab[3];
    srgb_to_lab(rgb, lab);
    return lab[0];
}

static void lab_to_msh(const double lab[3], double msh[3])
{
    msh[0] = sqrt(lab[0] * lab[0] + lab[1] * lab[1] + lab[2] * lab[2]);
    msh[1] = msh[0] > 1e-3 ? acos(lab[0] / msh[0]) : 0;
    msh[2] = msh[1] > 1e-3 ? atan2(lab[2], lab[1]) : 0;
}

static void msh_to_lab(const double msh[3], double lab[3])
{
    lab[0] = msh[0] * cos(msh[1]);
    lab[1] = msh[0] * sin(msh[1]) * cos(msh[2]);
    lab[2] = msh[0] * sin(msh[1]) * sin(msh[2]);
}

/* Hue of the unsaturated end so that the interpolation does not turn through a bad hue. */
static double adjust_hue(const double msh[3], double m_unsat)
{
    if (msh[0] >= m_unsat) return msh[2];
    const double spin = msh[1] * sqrt(m_unsat * m_unsat - msh[0] * msh[0]) / (msh[0] * sin(msh[1]));
    return msh[2] > -k_pi / 3 ? msh[2] + spin : msh[2] - spin;
}

static void moreland(double t, double rgb[3])
{
    static const double cool[3] = {0.230, 0.299, 0.754}, warm[3] = {0.706, 0.016, 0.150};
    double lab1[3], lab2[3], m1[3], m2[3];
    srgb_to_lab(cool, lab1);
    srgb_to_lab(warm, lab2);
    lab_to_msh(lab1, m1);
    lab_to_msh(lab2, m2);
    /* Both ends saturated and hues far apart: pass through an unsaturated (white) middle. */
    double dh = fabs(m1[2] - m2[2]);
    if (dh > k_pi) dh = 2 * k_pi - dh;
    if (m1[1] > 0.05 && m2[1] > 0.05 && dh > k_pi / 3) {
        double mid = fmax(fmax(m1[0], m2[0]), 88.0);
        if (t < 0.5) {
            m2[0] = mid;
            m2[1] = 0;
            m2[2] = 0;
            t *= 2;
        } else {
            m1[0] = mid;
            m1[1] = 0;
            m1[2] = 0;
            t = 2 * t - 1;
        }
    }
    if (m1[1] < 0.05 && m2[1] > 0.05)
        m1[2] = adjust_hue(m2, m1[0]);
    else if (m2[1] < 0.05 && m1[1] > 0.05)
        m2[2] = adjust_hue(m1, m2[0]);
    double m[3], lab[3];
    for (int k = 0; k < 3; k++) m[k] = (1 - t) * m1[k] + t * m2[k];
    msh_to_lab(m, lab);
    lab_to_srgb(lab, rgb);
}

void rd_cmap_eval(rd_cmap_id id, double t, double rgb[3])
{
    t = clamp01(t);
    if (id == RD_CMAP_DIVERGING)
        moreland(t, rgb);
    else
        viridis(t, rgb);
}

void rd_cmap_table(unsigned char out[2 * RD_CMAP_SIZE * 4])
{
    for (int m = 0; m < 2; m++)
        for (int i = 0; i < RD_CMAP_SIZE; i++) {
            double rgb[3];
            rd_cmap_eval((rd_cmap_id)m, (double)i / (RD_CMAP_SIZE - 1), rgb);
            unsigned char *p = out + 4 * (m * RD_CMAP_SIZE + i);
            for (int k = 0; k < 3; k++) p[k] = (unsigned char)lround(255.0 * rgb[k]);
            p[3] = 255;
        }
}

void rd_palette(int k, unsigned char rgb[3])
{
    /* Okabe & Ito (2008), without yellow (too light on white), in an order that keeps the
       first colours far apart. */
    static const unsigned char pal[7][3] = {{0, 114, 178},  {213, 94, 0},   {0, 158, 115}, {204, 121, 167},
                                            {230, 159, 0},  {86, 180, 233}, {0, 0, 0}};
    const int i = ((k % 7) + 7) % 7;
    for (int c = 0; c < 3; c++) rgb[c] = pal[i][c];
}
