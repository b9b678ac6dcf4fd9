/* Streaming JSON writer with string escaping and round-trip number formatting. */
#include "json_writer.h"

#include <math.h>

void jw_init(json_writer *w, FILE *out)
{
    w->out = out;
    w->depth = 0;
    w->need_comma[0] = 0;
}

static void put_string(FILE *out, const char *s)
{
    fputc('"', out);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        switch (*p) {
        case '"': fputs("\\\"", out); break;
        case '\\': fputs("\\\\", out); break;
        case '\n': fputs("\\n", out); break;
        case '\t': fputs("\\t", out); break;
        case '\r': fputs("\\r", out); break;
        default:
            if (*p < 0x20) fprintf(out, "\\u%04x", *p);
            else fputc(*p, out);
        }
    }
    fputc('"', out);
}

static void prefix(json_writer *w, const char *key)
{
    if (w->need_comma[w->depth]) fputc(',', w->out);
    w->need_comma[w->depth] = 1;
    if (key) {
        put_string(w->out, key);
        fputc(':', w->out);
    }
}

static void jw_open(json_writer *w, const char *key, char c)
{
    prefix(w, key);
    fputc(c, w->out);
    if (w->depth < 31) w->depth++;
    w->need_comma[w->depth] = 0;
}

void jw_object(json_writer *w, const char *key) { jw_open(w, key, '{'); }
void jw_array(json_writer *w, const char *key) { jw_open(w, key, '['); }

void jw_end(json_writer *w, char close)
{
    fputc(close, w->out);
    if (w->depth > 0) w->depth--;
    if (w->depth == 0) fputc('\n', w->out);
}

static void put_number(FILE *out, double v)
{
    if (isfinite(v)) fprintf(out, "%.17g", v);
    else fputs("null", out);
}

void jw_number(json_writer *w, const char *key, double v)
{
    prefix(w, key);
    put_number(w->out, v);
}

void jw_int(json_writer *w, const char *key, long v)
{
    prefix(w, key);
    fprintf(w->out, "%ld", v);
}

void jw_bool(json_writer *w, const char *key, int v)
{
    prefix(w, key);
    fputs(v ? "true" : "false", w->out);
}

void jw_string(json_writer *w, const char *key, const char *s)
{
    prefix(w, key);
    put_string(w->out, s);
}

void jw_vec2(json_writer *w, const char *key, double a, double b)
{
    prefix(w, key);
    fputc('[', w->out);
    put_number(w->out, a);
    fputc(',', w->out);
    put_number(w->out, b);
    fputc(']', w->out);
}
