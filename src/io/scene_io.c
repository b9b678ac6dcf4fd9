/* Scene loading entry points: read, parse, map lines, apply --set, validate. */
#include "io/scene_io.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "core/alloc.h"
#include "io/io_text.h"
#include "io/json_alloc.h"
#include "io/json_lines.h"
#include "io/scene_overrides.h"
#include "io/scene_schema.h"

/* Scene files are small; anything bigger is a mistake (and would cost memory in cJSON). */
#define SCENE_MAX_BYTES ((size_t)4 << 20)

static int is_space(char ch)
{
    return (unsigned char)ch <= 32; /* cJSON's notion of whitespace */
}

/* 1 when the text ends inside a string or with objects / arrays still open. */
static int ends_open(const char *text, size_t len)
{
    size_t i;
    long depth = 0;
    int in_string = 0;
    for (i = 0; i < len; i++) {
        char ch = text[i];
        if (in_string) {
            if (ch == '\\')
                i++;
            else if (ch == '"')
                in_string = 0;
        } else if (ch == '"') {
            in_string = 1;
        } else if (ch == '{' || ch == '[') {
            depth++;
        } else if (ch == '}' || ch == ']') {
            depth--;
        }
    }
    return in_string || depth > 0;
}

/* "FILE:LINE: syntax error near '...'" for the offset where cJSON stopped. */
static void syntax_error(const char *source, const char *text, size_t len, size_t pos,
                         char *err, size_t errlen)
{
    char near[IO_CLIP + 8];
    size_t i, n;
    for (i = 0; i < len && is_space(text[i]); i++) {}
    if (i == len) {
        io_errf(err, errlen, "%s:1: syntax error: the file is empty", source);
        return;
    }
    if (pos > len) pos = len;
    if (pos == len && ends_open(text, len)) {
        while (pos > 0 && is_space(text[pos - 1])) pos--;
        io_errf(err, errlen, "%s:%d: syntax error: unexpected end of file", source,
                jl_line_of(text, pos));
        return;
    }
    /* cJSON often stops just past the offending token: step back over whitespace to it */
    if (pos == len || is_space(text[pos])) {
        size_t q = pos;
        while (q > 0 && is_space(text[q - 1])) q--;
        if (q > 0) pos = q - 1;
        while (pos < len && is_space(text[pos])) pos++;
    }
    for (n = 0; pos + n < len && n < 20 && text[pos + n] != '\n' && text[pos + n] != '\r'; n++) {}
    io_clip(near, sizeof near, text + pos, n, 20);
    io_errf(err, errlen, "%s:%d: syntax error near '%s'", source, jl_line_of(text, pos), near);
}

/* Parses text[0..len) (NUL-terminated at len) into *root, or fills err. */
static ancf_status parse_json(const char *text, size_t len, const char *source, cJSON **root,
                              char *err, size_t errlen)
{
    const char *end = NULL, *nul = memchr(text, '\0', len);
    int line;
    size_t pos;
    if (nul) {
        io_errf(err, errlen, "%s:%d: syntax error: NUL byte in the file", source,
                jl_line_of(text, (size_t)(nul - text)));
        return ANCF_ERR_INVALID;
    }
    io_json_begin();
    *root = cJSON_ParseWithLengthOpts(text, len + 1, &end, 0);
    pos = end && end >= text ? (size_t)(end - text) : 0;
    if (!*root && io_json_out_of_memory()) {
        io_errf(err, errlen, "%s: out of memory", source);
        return ANCF_ERR_NOMEM;
    }
    if (*root) {
        while (pos < len && is_space(text[pos])) pos++;
        if (pos == len) return ANCF_OK;
        cJSON_Delete(*root);
        *root = NULL;
    } else if (jl_too_deep_before(text, pos < len ? pos : len, &line)) {
        io_errf(err, errlen, "%s:%d: nesting deeper than %d levels", source, line, JL_MAX_DEPTH);
        return ANCF_ERR_INVALID;
    }
    syntax_error(source, text, len, pos, err, errlen);
    return ANCF_ERR_INVALID;
}

static ancf_status load_text(const char *text, size_t len, const char *source,
                             const char *const *overrides, int n_overrides, ancf_scene_def *out,
                             char *err, size_t errlen)
{
    ancf_scene_def def;
    cJSON *root = NULL;
    jl_map map;
    ancf_status st;
    int line = 1;
    jl_result jr;

    if (!source) source = "<string>";
    if (err && errlen) err[0] = '\0';
    st = parse_json(text, len, source, &root, err, errlen);
    if (st != ANCF_OK) return st;
    if (jl_init(&map) != JL_OK) {
        cJSON_Delete(root);
        io_errf(err, errlen, "%s: out of memory", source);
        return ANCF_ERR_NOMEM;
    }
    jr = jl_scan(&map, 0, text, len, -1, 0, &line);
    if (jr == JL_TOO_DEEP) {
        io_errf(err, errlen, "%s:%d: nesting deeper than %d levels", source, line, JL_MAX_DEPTH);
        st = ANCF_ERR_INVALID;
    } else if (jr == JL_NOMEM) {
        io_errf(err, errlen, "%s: out of memory", source);
        st = ANCF_ERR_NOMEM;
    } else if (jr != JL_OK) {
        /* cJSON accepted what the scanner did not: a bug here, but report it, never crash */
        io_errf(err, errlen, "%s:1: syntax error (unsupported JSON construct)", source);
        st = ANCF_ERR_INVALID;
    }
    if (st == ANCF_OK && cJSON_IsObject(root) && n_overrides > 0)
        st = io_apply_overrides(root, &map, overrides, n_overrides, err, errlen);
    if (st == ANCF_OK) {
        sc_ctx c;
        memset(&c, 0, sizeof c);
        c.source = source;
        c.lines = &map;
        c.err = err;
        c.errlen = errlen;
        c.def = &def;
        ancf_scene_def_defaults(&def);
        if (sc_parse_scene(&c, root))
            *out = def;
        else
            st = ANCF_ERR_INVALID;
    }
    jl_free(&map);
    cJSON_Delete(root);
    return st;
}

ancf_status ancf_scene_load_string(const char *text, const char *source,
                                   const char *const *overrides, int n_overrides,
                                   ancf_scene_def *out, char *err, size_t errlen)
{
    if (!text) {
        io_errf(err, errlen, "%s: no scene text", source ? source : "<string>");
        return ANCF_ERR_INVALID;
    }
    return load_text(text, strlen(text), source, overrides, n_overrides, out, err, errlen);
}

ancf_status ancf_scene_load_file(const char *path, const char *const *overrides, int n_overrides,
                                 ancf_scene_def *out, char *err, size_t errlen)
{
    FILE *f;
    char *buf = NULL;
    size_t len = 0, cap = 0;
    ancf_status st;
    if (err && errlen) err[0] = '\0';
    if (!path) {
        io_errf(err, errlen, "(null): cannot open: %s", strerror(EINVAL));
        return ANCF_ERR_IO;
    }
    f = fopen(path, "rb");
    if (!f) {
        io_errf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return ANCF_ERR_IO;
    }
    for (;;) {
        size_t got;
        if (len == cap) {
            size_t ncap = cap ? 2 * cap : 16384;
            char *grown;
            if (cap > SCENE_MAX_BYTES) {
                fclose(f);
                ancf_free(buf);
                io_errf(err, errlen, "%s: file too large (the limit is %zu MiB)", path,
                        SCENE_MAX_BYTES >> 20);
                return ANCF_ERR_INVALID;
            }
            grown = ancf_malloc(ncap + 1);
            if (!grown) {
                fclose(f);
                ancf_free(buf);
                io_errf(err, errlen, "%s: out of memory", path);
                return ANCF_ERR_NOMEM;
            }
            if (len) memcpy(grown, buf, len);
            ancf_free(buf);
            buf = grown;
            cap = ncap;
        }
        errno = 0;
        got = fread(buf + len, 1, cap - len, f);
        len += got;
        if (got == 0) break;
    }
    if (ferror(f)) {
        int e = errno;
        fclose(f);
        ancf_free(buf);
        io_errf(err, errlen, "%s: cannot read: %s", path, strerror(e ? e : EIO));
        return ANCF_ERR_IO;
    }
    fclose(f);
    if (len > SCENE_MAX_BYTES) {
        ancf_free(buf);
        io_errf(err, errlen, "%s: file too large (the limit is %zu MiB)", path,
                SCENE_MAX_BYTES >> 20);
        return ANCF_ERR_INVALID;
    }
    buf[len] = '\0';
    st = load_text(buf, len, path, overrides, n_overrides, out, err, errlen);
    ancf_free(buf);
    return st;
}
