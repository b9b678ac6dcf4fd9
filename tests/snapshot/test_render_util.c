/* Pure parts of the renderer: nice ticks, labels with SI prefixes, colour maps (monotonic
   lightness for the sequential map, a light neutral centre and symmetric lightness for the
   diverging one), image size limits, field names. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "render/colormap.h"
#include "render/render.h"
#include "render/ticks.h"
#include "test_macros.h"

int main(void)
{
    ENSURE_CLOSE(rd_nice_step(0, 2, 10), 0.2, 1e-15);
    ENSURE_CLOSE(rd_nice_step(0, 1.93e6, 6), 2e5, 1e-6);
    ENSURE_CLOSE(rd_nice_step(-1.2, 0.05, 5), 0.2, 1e-15);
    double lo = -0.013, hi = 2.31;
    rd_nice_range(&lo, &hi, 6);
    ENSURE_CLOSE(lo, -0.5, 1e-12);
    ENSURE_CLOSE(hi, 2.5, 1e-12);

    rd_ticks t;
    rd_ticks_linear(-1.93e6, 28.9, 5, &t);
    ENSURE(t.exponent == 6);
    ENSURE(t.n >= 3 && t.v[t.n - 1] == 0); /* 0 is a tick (no -0) */
    char lab[64];
    rd_tick_label(&t, -1.5e6, lab, sizeof lab);
    ENSURE(strcmp(lab, "\xe2\x88\x92" "1.5") == 0);
    rd_tick_label(&t, 0, lab, sizeof lab);
    ENSURE(strcmp(lab, "0.0") == 0);
    rd_axis_label("M", "N m", t.exponent, lab, sizeof lab);
    ENSURE(strcmp(lab, "M [MN m]") == 0);
    rd_axis_label("strain", "-", -3, lab, sizeof lab);
    ENSURE(strcmp(lab, "strain [10\xe2\x81\xbb\xc2\xb3]") == 0);
    rd_axis_label("x", "m", 0, lab, sizeof lab);
    ENSURE(strcmp(lab, "x [m]") == 0);
    for (int i = 0; i < t.n; i++) ENSURE(t.v[i] >= -1.93e6 && t.v[i] <= 28.9);

    rd_ticks_log(3e-12, 0.5, &t);
    ENSURE(t.log && t.n >= 5);
    rd_tick_label(&t, 1e-6, lab, sizeof lab);
    ENSURE(strcmp(lab, "10\xe2\x81\xbb\xe2\x81\xb6") == 0);

    rd_format_si(1293750, "N", lab, sizeof lab);
    ENSURE(strcmp(lab, "1.29 MN") == 0);
    rd_format_si(-250, "N m", lab, sizeof lab);
    ENSURE(strcmp(lab, "\xe2\x88\x92" "250 N m") == 0);
    rd_format_si(0, "N", lab, sizeof lab);
    ENSURE(strcmp(lab, "0 N") == 0);

    /* Sequential map: lightness strictly increasing (perceptually ordered). */
    double prev = -1;
    int mono = 1;
    for (int i = 0; i < 256; i++) {
        double rgb[3];
        rd_cmap_eval(RD_CMAP_SEQUENTIAL, i / 255.0, rgb);
        const double L = rd_srgb_lightness(rgb);
        if (!(L > prev)) mono = 0;
        prev = L;
    }
    ENSURE(mono);
    /* Diverging map: lightness rises to a light, neutral centre and falls symmetrically. */
    double c[3], a[3], b[3];
    rd_cmap_eval(RD_CMAP_DIVERGING, 0.5, c);
    ENSURE(rd_srgb_lightness(c) > 85);
    ENSURE(fabs(c[0] - c[2]) < 0.05);
    for (int i = 0; i < 128; i++) {
        rd_cmap_eval(RD_CMAP_DIVERGING, i / 255.0, a);
        rd_cmap_eval(RD_CMAP_DIVERGING, 1 - i / 255.0, b);
        ENSURE_SMALL(rd_srgb_lightness(a) - rd_srgb_lightness(b), 4.0);
    }
    rd_cmap_eval(RD_CMAP_DIVERGING, 0, a);
    rd_cmap_eval(RD_CMAP_DIVERGING, 1, b);
    ENSURE(a[2] > a[0] && b[0] > b[2]); /* negative blue, positive red */

    char err[128];
    ENSURE(rd_check_size(1280, 720, err, sizeof err));
    ENSURE(!rd_check_size(0, 0, err, sizeof err));
    ENSURE(!rd_check_size(100000, 100000, err, sizeof err));
    ENSURE(!rd_check_size(8192, 8192, err, sizeof err)); /* side ok, too many pixels */
    rd_field f;
    ENSURE(rd_field_parse("curvature", &f) && f == RD_FIELD_CURVATURE);
    ENSURE(!rd_field_parse("n", &f));
    ENSURE(rd_field_is_signed(-1, 1) && !rd_field_is_signed(-1, 1e-5) && !rd_field_is_signed(0, 1));
    TEST_EXIT();
}
