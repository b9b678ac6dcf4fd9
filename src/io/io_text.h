/* Message text helpers of the io layer: one-line error formatting, clipping, numbers. */
#ifndef ANCF_IO_TEXT_H
#define ANCF_IO_TEXT_H

#include <stddef.h>

#if defined(__GNUC__)
#define IO_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define IO_PRINTF(f, a)
#endif

/* Longest piece of user text (key, string value, override) quoted in a message, in bytes. */
#define IO_CLIP 48

/* Formats into err[0..n) (nothing if err is NULL or n is 0), then replaces every control
   byte by '?' so the message is always exactly one line. */
void io_errf(char *err, size_t n, const char *fmt, ...) IO_PRINTF(3, 4);

/* Copies at most max bytes of src[0..len) into dst[0..n), cut at a UTF-8 character
   boundary and followed by "..." when clipped; control bytes become '?'. */
void io_clip(char *dst, size_t n, const char *src, size_t len, size_t max);

/* Writes the shortest of %.15g / %.17g that reads back as v ("inf", "-inf", "nan" for
   non-finite values). */
void io_format_number(char *dst, size_t n, double v);

#endif
