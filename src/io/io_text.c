/* Message text helpers of the io layer: one-line error formatting, clipping, numbers. */
#include "io/io_text.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Length of the valid UTF-8 sequence at s (1 for ASCII), or 0 when it is not valid. */
static size_t utf8_len(const unsigned char *s)
{
    size_t n, i;
    if (s[0] < 0x80) return 1;
    if (s[0] >= 0xC2 && s[0] <= 0xDF)
        n = 2;
    else if (s[0] >= 0xE0 && s[0] <= 0xEF)
        n = 3;
    else if (s[0] >= 0xF0 && s[0] <= 0xF4)
        n = 4;
    else
        return 0;
    for (i = 1; i < n; i++)
        if ((s[i] & 0xC0) != 0x80) return 0;
    return n;
}

/* Control bytes and bytes that are not valid UTF-8 become '?': one printable line. */
static void sanitize(char *s)
{
    while (*s) {
        unsigned char *u = (unsigned char *)s;
        size_t n = utf8_len(u);
        if (n == 0 || (n == 1 && (u[0] < 0x20 || u[0] == 0x7f))) {
            *s++ = '?';
        } else {
            s += n;
        }
    }
}

void io_errf(char *err, size_t n, const char *fmt, ...)
{
    va_list ap;
    if (!err || n == 0) return;
    va_start(ap, fmt);
    vsnprintf(err, n, fmt, ap);
    va_end(ap);
    sanitize(err);
}

void io_clip(char *dst, size_t n, const char *src, size_t len, size_t max)
{
    size_t take = len, i;
    int clipped = 0;
    if (n == 0) return;
    if (take > max) {
        take = max;
        /* do not cut a multi-byte character: back up over continuation bytes */
        while (take > 0 && ((unsigned char)src[take] & 0xC0) == 0x80) take--;
        clipped = 1;
    }
    if (take > n - 1) take = n - 1;
    for (i = 0; i < take; i++) {
        unsigned char ch = (unsigned char)src[i];
        dst[i] = (ch < 0x20 || ch == 0x7f) ? '?' : (char)ch;
    }
    dst[take] = '\0';
    if (clipped && take + 3 < n) memcpy(dst + take, "...", 4);
}

void io_format_number(char *dst, size_t n, double v)
{
    if (isnan(v)) {
        snprintf(dst, n, "nan");
    } else if (isinf(v)) {
        snprintf(dst, n, v > 0 ? "inf" : "-inf");
    } else {
        char buf[40];
        snprintf(buf, sizeof buf, "%.15g", v);
        if (strtod(buf, NULL) != v) snprintf(buf, sizeof buf, "%.17g", v);
        snprintf(dst, n, "%s", buf);
    }
}
