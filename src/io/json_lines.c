/* Path -> line map of a JSON text: a small scanner records where every value starts. */
/* cJSON keeps no positions; --set overrides graft their values onto the same tree. */
#include "io/json_lines.h"

#include <string.h>

#include "core/alloc.h"

typedef struct {
    const char *s;
    size_t len, pos;
    int line;
} scanner;

static int new_node(jl_map *m)
{
    jl_node *nd;
    if (m->n == m->cap) {
        int cap = m->cap ? 2 * m->cap : 64;
        jl_node *grown;
        if (cap < m->cap) return -1;
        grown = ancf_calloc((size_t)cap, sizeof *grown);
        if (!grown) return -1;
        if (m->n) memcpy(grown, m->nodes, (size_t)m->n * sizeof *grown);
        ancf_free(m->nodes);
        m->nodes = grown;
        m->cap = cap;
    }
    nd = &m->nodes[m->n];
    memset(nd, 0, sizeof *nd);
    nd->parent = nd->first_child = nd->last_child = nd->next = -1;
    nd->index = -1;
    nd->line = 1;
    nd->origin = -1;
    return m->n++;
}

jl_result jl_init(jl_map *m)
{
    m->nodes = NULL;
    m->n = m->cap = 0;
    return new_node(m) == 0 ? JL_OK : JL_NOMEM;
}

void jl_free(jl_map *m)
{
    ancf_free(m->nodes);
    m->nodes = NULL;
    m->n = m->cap = 0;
}

static int link_child(jl_map *m, int parent, int origin)
{
    int id = new_node(m);
    jl_node *p;
    if (id < 0) return -1;
    p = &m->nodes[parent];
    m->nodes[id].parent = parent;
    m->nodes[id].origin = origin;
    if (p->last_child >= 0)
        m->nodes[p->last_child].next = id;
    else
        p->first_child = id;
    p->last_child = id;
    p->n_children++;
    return id;
}

int jl_add_child(jl_map *m, int node, const jpath_comp *c, int origin)
{
    int id = link_child(m, node, origin);
    if (id < 0) return -1;
    if (c->index >= 0) {
        m->nodes[id].index = m->nodes[node].n_children - 1;
    } else {
        m->nodes[id].key = c->key;
        m->nodes[id].key_len = c->key_len;
    }
    m->nodes[id].line = 0;
    return id;
}

void jl_reset(jl_map *m, int node, int origin)
{
    jl_node *nd = &m->nodes[node];
    nd->first_child = nd->last_child = -1;
    nd->n_children = 0;
    nd->line = 0;
    nd->origin = origin;
    nd->num = NULL;
    nd->num_len = 0;
}

/* ---- key comparison (decodes JSON escapes the way cJSON does) ---- */

static unsigned hex4(const char *h)
{
    unsigned v = 0;
    int i;
    for (i = 0; i < 4; i++) {
        char ch = h[i];
        v <<= 4;
        if (ch >= '0' && ch <= '9')
            v |= (unsigned)(ch - '0');
        else if (ch >= 'a' && ch <= 'f')
            v |= (unsigned)(ch - 'a' + 10);
        else if (ch >= 'A' && ch <= 'F')
            v |= (unsigned)(ch - 'A' + 10);
        else
            return 0;
    }
    return v;
}

/* Decodes one character of the escaped key at raw[*i] into out; returns its byte count,
   0 at a decoded NUL (where cJSON's C string ends) or on a malformed escape. */
static size_t decode_one(const char *raw, size_t len, size_t *i, unsigned char out[4])
{
    unsigned long cp;
    if (raw[*i] != '\\') {
        out[0] = (unsigned char)raw[(*i)++];
        return out[0] ? 1 : 0;
    }
    if (*i + 1 >= len) return 0;
    switch (raw[*i + 1]) {
    case 'b': out[0] = '\b'; break;
    case 'f': out[0] = '\f'; break;
    case 'n': out[0] = '\n'; break;
    case 'r': out[0] = '\r'; break;
    case 't': out[0] = '\t'; break;
    case '"': case '\\': case '/': out[0] = (unsigned char)raw[*i + 1]; break;
    case 'u':
        if (*i + 6 > len) return 0;
        cp = hex4(raw + *i + 2);
        *i += 6;
        if (cp >= 0xD800 && cp <= 0xDBFF) {
            unsigned long lo;
            if (*i + 6 > len || raw[*i] != '\\' || raw[*i + 1] != 'u') return 0;
            lo = hex4(raw + *i + 2);
            if (lo < 0xDC00 || lo > 0xDFFF) return 0;
            *i += 6;
            cp = 0x10000 + (((cp & 0x3FF) << 10) | (lo & 0x3FF));
        }
        if (cp == 0) return 0;
        if (cp < 0x80) {
            out[0] = (unsigned char)cp;
            return 1;
        }
        if (cp < 0x800) {
            out[0] = (unsigned char)(0xC0 | (cp >> 6));
            out[1] = (unsigned char)(0x80 | (cp & 0x3F));
            return 2;
        }
        if (cp < 0x10000) {
            out[0] = (unsigned char)(0xE0 | (cp >> 12));
            out[1] = (unsigned char)(0x80 | ((cp >> 6) & 0x3F));
            out[2] = (unsigned char)(0x80 | (cp & 0x3F));
            return 3;
        }
        out[0] = (unsigned char)(0xF0 | (cp >> 18));
        out[1] = (unsigned char)(0x80 | ((cp >> 12) & 0x3F));
        out[2] = (unsigned char)(0x80 | ((cp >> 6) & 0x3F));
        out[3] = (unsigned char)(0x80 | (cp & 0x3F));
        return 4;
    default:
        return 0;
    }
    *i += 2;
    return 1;
}

static int key_equals(const jl_node *nd, const char *key, size_t key_len)
{
    size_t i = 0, j = 0;
    if (!nd->key) return 0;
    if (!nd->key_escaped) return nd->key_len == key_len && memcmp(nd->key, key, key_len) == 0;
    while (i < nd->key_len) {
        unsigned char buf[4];
        size_t k, nb = decode_one(nd->key, nd->key_len, &i, buf);
        if (nb == 0) break;
        if (j + nb > key_len) return 0;
        for (k = 0; k < nb; k++)
            if ((unsigned char)key[j + k] != buf[k]) return 0;
        j += nb;
    }
    return j == key_len;
}

int jl_child(const jl_map *m, int node, const jpath_comp *c)
{
    int id;
    for (id = m->nodes[node].first_child; id >= 0; id = m->nodes[id].next) {
        const jl_node *nd = &m->nodes[id];
        if (c->index >= 0 ? nd->index == c->index
                          : (nd->index < 0 && key_equals(nd, c->key, c->key_len)))
            return id;
    }
    return -1;
}

int jl_member_nth(const jl_map *m, int node, const char *key, int nth)
{
    size_t len = strlen(key);
    int id;
    for (id = m->nodes[node].first_child; id >= 0; id = m->nodes[id].next) {
        const jl_node *nd = &m->nodes[id];
        if (nd->index < 0 && key_equals(nd, key, len) && nth-- == 0) return id;
    }
    return -1;
}

int jl_lookup(const jl_map *m, const char *path, int *exact)
{
    const char *p = path, *end = path + strlen(path);
    int node = 0, r;
    jpath_comp c;
    *exact = 0;
    while ((r = jpath_next(&p, path, end, &c)) == 1) {
        int child = jl_child(m, node, &c);
        if (child < 0) return node;
        node = child;
    }
    *exact = r == 0;
    return node;
}

/* ---- the scanner ---- */

static void advance(scanner *sc)
{
    if (sc->s[sc->pos] == '\n') sc->line++;
    sc->pos++;
}

static void skip_ws(scanner *sc)
{
    while (sc->pos < sc->len && (unsigned char)sc->s[sc->pos] <= 32) advance(sc);
}

/* At an opening quote: skips the string, returning the body span. */
static jl_result scan_string(scanner *sc, const char **body, size_t *body_len)
{
    size_t start;
    advance(sc);
    start = sc->pos;
    while (sc->pos < sc->len && sc->s[sc->pos] != '"') {
        if (sc->s[sc->pos] == '\\') {
            advance(sc);
            if (sc->pos >= sc->len) return JL_SYNTAX;
        }
        advance(sc);
    }
    if (sc->pos >= sc->len) return JL_SYNTAX;
    *body = sc->s + start;
    *body_len = sc->pos - start;
    advance(sc);
    return JL_OK;
}

static int is_number_byte(char ch)
{
    return (ch >= '0' && ch <= '9') || ch == '+' || ch == '-' || ch == 'e' || ch == 'E' ||
           ch == '.';
}

static jl_result scan_value(jl_map *m, scanner *sc, int node, int origin, int depth, int *line);

static jl_result scan_container(jl_map *m, scanner *sc, int node, int origin, int depth,
                                int *line)
{
    char close = sc->s[sc->pos] == '{' ? '}' : ']';
    if (depth + 1 > JL_MAX_DEPTH) {
        *line = sc->line;
        return JL_TOO_DEEP;
    }
    advance(sc);
    skip_ws(sc);
    if (sc->pos < sc->len && sc->s[sc->pos] == close) {
        advance(sc);
        return JL_OK;
    }
    for (;;) {
        int child;
        jl_result r;
        skip_ws(sc);
        if (sc->pos >= sc->len) return JL_SYNTAX;
        if (close == '}') {
            const char *key;
            size_t key_len;
            if (sc->s[sc->pos] != '"') return JL_SYNTAX;
            if ((r = scan_string(sc, &key, &key_len)) != JL_OK) return r;
            skip_ws(sc);
            if (sc->pos >= sc->len || sc->s[sc->pos] != ':') return JL_SYNTAX;
            advance(sc);
            if ((child = link_child(m, node, origin)) < 0) return JL_NOMEM;
            m->nodes[child].key = key;
            m->nodes[child].key_len = key_len;
            m->nodes[child].key_escaped = memchr(key, '\\', key_len) != NULL;
        } else {
            if ((child = link_child(m, node, origin)) < 0) return JL_NOMEM;
            m->nodes[child].index = m->nodes[node].n_children - 1;
        }
        if ((r = scan_value(m, sc, child, origin, depth + 1, line)) != JL_OK) return r;
        skip_ws(sc);
        if (sc->pos >= sc->len) return JL_SYNTAX;
        if (sc->s[sc->pos] == ',') {
            advance(sc);
            continue;
        }
        if (sc->s[sc->pos] != close) return JL_SYNTAX;
        advance(sc);
        return JL_OK;
    }
}

static jl_result scan_value(jl_map *m, scanner *sc, int node, int origin, int depth, int *line)
{
    char ch;
    skip_ws(sc);
    if (sc->pos >= sc->len) return JL_SYNTAX;
    m->nodes[node].line = sc->line;
    m->nodes[node].origin = origin;
    ch = sc->s[sc->pos];
    if (ch == '{' || ch == '[') return scan_container(m, sc, node, origin, depth, line);
    if (ch == '"') {
        const char *body;
        size_t body_len;
        return scan_string(sc, &body, &body_len);
    }
    if (ch == '-' || (ch >= '0' && ch <= '9')) {
        size_t start = sc->pos;
        while (sc->pos < sc->len && is_number_byte(sc->s[sc->pos])) sc->pos++;
        m->nodes[node].num = sc->s + start;
        m->nodes[node].num_len = sc->pos - start;
        return JL_OK;
    }
    {
        static const char *const words[] = {"true", "false", "null"};
        size_t i;
        for (i = 0; i < 3; i++) {
            size_t wl = strlen(words[i]);
            if (sc->len - sc->pos >= wl && memcmp(sc->s + sc->pos, words[i], wl) == 0) {
                sc->pos += wl;
                return JL_OK;
            }
        }
    }
    return JL_SYNTAX;
}

jl_result jl_scan(jl_map *m, int node, const char *text, size_t len, int origin, int depth,
                  int *line)
{
    scanner sc;
    sc.s = text;
    sc.len = len;
    sc.pos = 0;
    sc.line = 1;
    if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0) sc.pos = 3;
    return scan_value(m, &sc, node, origin, depth, line);
}

int jl_line_of(const char *text, size_t off)
{
    int line = 1;
    size_t i;
    for (i = 0; i < off; i++)
        if (text[i] == '\n') line++;
    return line;
}

int jl_too_deep_before(const char *text, size_t stop, int *line)
{
    size_t i;
    int depth = 0, ln = 1, in_string = 0;
    for (i = 0; i < stop; i++) {
        char ch = text[i];
        if (ch == '\n') ln++;
        if (in_string) {
            if (ch == '\\' && i + 1 < stop) {
                if (text[i + 1] == '\n') ln++;
                i++;
            } else if (ch == '"') {
                in_string = 0;
            }
        } else if (ch == '"') {
            in_string = 1;
        } else if (ch == '{' || ch == '[') {
            if (++depth > JL_MAX_DEPTH) {
                *line = ln;
                return 1;
            }
        } else if (ch == '}' || ch == ']') {
            depth--;
        }
    }
    return 0;
}
