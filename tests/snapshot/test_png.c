/* PNG output: round trip of pixels and text metadata, atomic replacement (a failed write
   leaves the previous file untouched and no temporary file), unwritable directories. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "render/render.h"
#include "test_macros.h"

static long file_size(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 ? (long)st.st_size : -1;
}

static int read_all(const char *p, unsigned char **buf, long *n)
{
    FILE *f = fopen(p, "rb");
    if (!f) return 0;
    *n = file_size(p);
    *buf = malloc((size_t)*n + 1);
    const int ok = *buf && fread(*buf, 1, (size_t)*n, f) == (size_t)*n;
    fclose(f);
    return ok;
}

/* Number of directory entries other than . and .. */
static int dir_entries(const char *d)
{
    DIR *dir = opendir(d);
    int n = 0;
    if (!dir) return -1;
    for (struct dirent *e; (e = readdir(dir)) != NULL;)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) n++;
    closedir(dir);
    return n;
}

int main(void)
{
    char dir[] = "/tmp/ancf-test-png-XXXXXX";
    ENSURE(mkdtemp(dir) != NULL);
    char path[256], bad[300];
    snprintf(path, sizeof path, "%s/image.png", dir);

    rd_image img = {97, 61, malloc(4 * 97 * 61)};
    for (int y = 0; y < img.height; y++)
        for (int x = 0; x < img.width; x++) {
            unsigned char *p = &img.rgba[4 * (y * img.width + x)];
            p[0] = (unsigned char)(x * 2);
            p[1] = (unsigned char)(y * 4);
            p[2] = (unsigned char)((x * y) & 255);
            p[3] = 255;
        }
    const rd_png_text text[] = {{"scene", "cantilever-tip-load"}, {"Title", "N \xe2\x88\x92 test"}};
    rd_png_options o = rd_png_default_options();
    o.text = text;
    o.n_text = 2;
    char err[512];
    ENSURE(rd_png_write(path, &img, &o, err, sizeof err) == ANCF_OK);

    rd_image back;
    ENSURE(rd_png_read(path, &back, err, sizeof err) == ANCF_OK);
    ENSURE(back.width == img.width && back.height == img.height);
    int same = 1;
    for (int i = 0; i < img.width * img.height && back.rgba; i++)
        if (memcmp(&back.rgba[4 * i], &img.rgba[4 * i], 4) != 0) same = 0;
    ENSURE(same);
    rd_image_free(&back);
    char val[128];
    ENSURE(rd_png_read_text(path, "scene", val, sizeof val) && strcmp(val, "cantilever-tip-load") == 0);
    ENSURE(rd_png_read_text(path, "Title", val, sizeof val) && strcmp(val, "N \xe2\x88\x92 test") == 0);
    ENSURE(!rd_png_read_text(path, "absent", val, sizeof val));

    /* A write that fails half way leaves the good file as it was and nothing else. */
    unsigned char *before = NULL, *after = NULL;
    long nb = 0, na = 0;
    ENSURE(read_all(path, &before, &nb));
    o.fail_after_rows = 20;
    for (int x = 0; x < 4 * img.width * img.height; x++) img.rgba[x] ^= 0x55;
    ENSURE(rd_png_write(path, &img, &o, err, sizeof err) == ANCF_ERR_IO);
    printf("failed write reports: %s\n", err);
    ENSURE(read_all(path, &after, &na));
    ENSURE(na == nb && before && after && memcmp(before, after, (size_t)nb) == 0);
    ENSURE(dir_entries(dir) == 1);
    free(before);
    free(after);

    /* A file that does not exist yet is not created by a failed write. */
    char path2[300];
    snprintf(path2, sizeof path2, "%s/never.png", dir);
    ENSURE(rd_png_write(path2, &img, &o, err, sizeof err) == ANCF_ERR_IO);
    ENSURE(access(path2, F_OK) != 0);
    ENSURE(dir_entries(dir) == 1);

    /* Unwritable locations: a missing directory, a path through a regular file. */
    o.fail_after_rows = 0;
    snprintf(bad, sizeof bad, "%s/missing/x.png", dir);
    ENSURE(rd_png_write(bad, &img, &o, err, sizeof err) == ANCF_ERR_IO);
    printf("missing directory reports: %s\n", err);
    snprintf(bad, sizeof bad, "%s/x.png", path);
    ENSURE(rd_png_write(bad, &img, &o, err, sizeof err) == ANCF_ERR_IO);
    printf("path through a file reports: %s\n", err);
    ENSURE(dir_entries(dir) == 1);

    /* Compression levels only change the size. */
    o.level = 0;
    ENSURE(rd_png_write(path, &img, &o, err, sizeof err) == ANCF_OK);
    const long s0 = file_size(path);
    o.level = 9;
    ENSURE(rd_png_write(path, &img, &o, err, sizeof err) == ANCF_OK);
    const long s9 = file_size(path);
    printf("size at level 0: %ld bytes, level 9: %ld bytes\n", s0, s9);
    ENSURE(s9 < s0);

    unlink(path);
    rmdir(dir);
    free(img.rgba);
    TEST_EXIT();
}
