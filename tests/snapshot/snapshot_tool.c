/* Snapshot test helper. `probe [BACKEND]`: exit 0 if an OpenGL context can be created, 77
   (meson's skip) if not. `compare GOLDEN ACTUAL DIFF [TOL [FRACTION]]`: decoded pixels of
   ACTUAL must match GOLDEN within TOL per channel (default 8 of 255) except for at most
   FRACTION of the pixels (default 0.002); on failure writes DIFF (golden greyed, differing
   pixels red) and exits 1. With ANCF_UPDATE_SNAPSHOTS=1 ACTUAL is copied over GOLDEN instead.
   `identical A B`: the two images' pixels are equal (backend comparison).
   `crop IN OUT X Y W H K`: a K-times enlarged region, for looking at details. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/render.h"

static int probe(const char *backend)
{
    rd_options o = rd_default_options();
    o.width = o.height = 64;
    if (backend && !rd_backend_parse(backend, &o.backend)) {
        fprintf(stderr, "probe: unknown backend '%s'\n", backend);
        return 2;
    }
    if (!rd_backend_compiled(o.backend)) {
        printf("backend %s not compiled in: skipping\n", backend ? backend : "auto");
        return 77;
    }
    rd_renderer *r = NULL;
    char err[1024];
    const ancf_status st = rd_renderer_create(&o, &r, err, sizeof err);
    if (st == ANCF_ERR_UNSUPPORTED) {
        printf("no OpenGL context (%s): skipping\n", err);
        return 77;
    }
    if (st != ANCF_OK) { /* e.g. a bad ANCF_GL_BACKEND: an error, not a reason to skip */
        fprintf(stderr, "probe: %s\n", err);
        return 1;
    }
    printf("%s: %s\n", rd_renderer_backend(r), rd_renderer_gl_info(r));
    rd_renderer_free(r);
    return 0;
}

static int copy_file(const char *from, const char *to)
{
    rd_image img;
    char err[512];
    if (rd_png_read(from, &img, err, sizeof err) != ANCF_OK) {
        fprintf(stderr, "%s\n", err);
        return 0;
    }
    /* re-encode at level 9 with the original's metadata dropped: goldens stay small and
       carry no version string that would change with every release */
    rd_png_options po = rd_png_default_options();
    po.level = 9;
    const ancf_status st = rd_png_write(to, &img, &po, err, sizeof err);
    rd_image_free(&img);
    if (st != ANCF_OK) fprintf(stderr, "%s\n", err);
    return st == ANCF_OK;
}

static int compare(const char *golden, const char *actual, const char *diff, int tol, double max_fraction)
{
    const char *upd = getenv("ANCF_UPDATE_SNAPSHOTS");
    if (upd && strcmp(upd, "1") == 0) {
        if (!copy_file(actual, golden)) return 1;
        printf("updated %s (look at it before committing)\n", golden);
        return 0;
    }
    rd_image g, a;
    char err[512];
    if (rd_png_read(golden, &g, err, sizeof err) != ANCF_OK) {
        fprintf(stderr, "golden: %s (regenerate with ANCF_UPDATE_SNAPSHOTS=1)\n", err);
        return 1;
    }
    if (rd_png_read(actual, &a, err, sizeof err) != ANCF_OK) {
        fprintf(stderr, "actual: %s\n", err);
        rd_image_free(&g);
        return 1;
    }
    if (g.width != a.width || g.height != a.height) {
        fprintf(stderr, "size %dx%d, golden %dx%d\n", a.width, a.height, g.width, g.height);
        rd_image_free(&g);
        rd_image_free(&a);
        return 1;
    }
    const size_t n = (size_t)g.width * (size_t)g.height;
    size_t bad = 0;
    int worst = 0;
    for (size_t i = 0; i < n; i++) {
        int d = 0;
        for (int c = 0; c < 3; c++) {
            const int e = abs((int)g.rgba[4 * i + c] - (int)a.rgba[4 * i + c]);
            if (e > d) d = e;
        }
        if (d > worst) worst = d;
        if (d > tol) bad++;
    }
    const double frac = (double)bad / (double)n;
    printf("%s: %zu of %zu pixels differ by more than %d (%.4f%%; limit %.4f%%), largest difference %d\n", actual,
           bad, n, tol, 100 * frac, 100 * max_fraction, worst);
    int rc = 0;
    if (frac > max_fraction) {
        for (size_t i = 0; i < n; i++) {
            int d = 0;
            for (int c = 0; c < 3; c++) {
                const int e = abs((int)g.rgba[4 * i + c] - (int)a.rgba[4 * i + c]);
                if (e > d) d = e;
            }
            unsigned char *p = &g.rgba[4 * i];
            if (d > tol) {
                p[0] = 255;
                p[1] = p[2] = 0;
            } else {
                const unsigned char y = (unsigned char)(191 + (p[0] + p[1] + p[2]) / 12);
                p[0] = p[1] = p[2] = y;
            }
        }
        rd_png_options po = rd_png_default_options();
        if (rd_png_write(diff, &g, &po, err, sizeof err) == ANCF_OK)
            fprintf(stderr, "FAIL: see %s (actual) and %s (diff, red = differs)\n", actual, diff);
        else
            fprintf(stderr, "FAIL (and the diff image could not be written: %s)\n", err);
        rc = 1;
    }
    rd_image_free(&g);
    rd_image_free(&a);
    return rc;
}

static int identical(const char *pa, const char *pb)
{
    rd_image a, b;
    char err[512];
    if (rd_png_read(pa, &a, err, sizeof err) != ANCF_OK || rd_png_read(pb, &b, err, sizeof err) != ANCF_OK) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    size_t bad = 0;
    if (a.width == b.width && a.height == b.height) {
        for (size_t i = 0; i < (size_t)a.width * (size_t)a.height; i++)
            if (memcmp(&a.rgba[4 * i], &b.rgba[4 * i], 3) != 0) bad++;
    } else {
        bad = 1;
    }
    printf("%s vs %s: %zu pixels differ\n", pa, pb, bad);
    rd_image_free(&a);
    rd_image_free(&b);
    return bad ? 1 : 0;
}

/* Writes the w x h region at (x, y) of IN, enlarged k times, to OUT (for looking closely). */
static int crop(const char *in, const char *out, int x, int y, int w, int h, int k)
{
    rd_image a;
    char err[512];
    if (rd_png_read(in, &a, err, sizeof err) != ANCF_OK || w < 1 || h < 1 || k < 1) return 1;
    rd_image b = {w * k, h * k, calloc(4 * (size_t)w * (size_t)h * (size_t)(k * k), 1)};
    for (int j = 0; j < b.height; j++)
        for (int i = 0; i < b.width; i++) {
            const int sx = x + i / k, sy = y + j / k;
            if (sx < 0 || sy < 0 || sx >= a.width || sy >= a.height) continue;
            memcpy(&b.rgba[4 * ((size_t)j * (size_t)b.width + (size_t)i)], &a.rgba[4 * ((size_t)sy * (size_t)a.width + (size_t)sx)], 4);
        }
    const ancf_status st = rd_png_write(out, &b, NULL, err, sizeof err);
    rd_image_free(&a);
    rd_image_free(&b);
    return st == ANCF_OK ? 0 : 1;
}

int main(int argc, char **argv)
{
    if (argc == 9 && strcmp(argv[1], "crop") == 0)
        return crop(argv[2], argv[3], atoi(argv[4]), atoi(argv[5]), atoi(argv[6]), atoi(argv[7]), atoi(argv[8]));
    if (argc >= 2 && strcmp(argv[1], "probe") == 0) return probe(argc >= 3 ? argv[2] : NULL);
    if (argc >= 5 && strcmp(argv[1], "compare") == 0)
        return compare(argv[2], argv[3], argv[4], argc >= 6 ? atoi(argv[5]) : 8, argc >= 7 ? atof(argv[6]) : 0.002);
    if (argc == 4 && strcmp(argv[1], "identical") == 0) return identical(argv[2], argv[3]);
    fprintf(stderr, "usage: snapshot_tool probe [BACKEND] | compare GOLDEN ACTUAL DIFF [TOL [FRACTION]] | "
                    "identical A B\n");
    return 2;
}
