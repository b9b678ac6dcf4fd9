/* Compares a transcript with its expected text: tokens equal, numbers within a tolerance. */
/* usage: compare_transcript [--rel R] [--abs A] EXPECTED ACTUAL
   Both files are split into lines and each line into tokens: runs of non-blank characters,
   with each of [ ] ( ) { } , ; = a token of its own. Tokens must be equal, except that
   - two numbers (tokens strtod reads whole that contain a digit) agree when
     |a - b| <= max(R max(|a|, |b|), A)   (defaults R = 1e-6, A = 1e-9), and
   - the expected token "*" matches any one token (timings, round-off-level residuals).
   Exit status 0 when they agree, 1 with the first difference on stderr, 2 on a usage or
   file error.
   compare_transcript --update EXPECTED ACTUAL writes ACTUAL's lines to EXPECTED, keeping each
   old expected line that still agrees (so its "*" tokens survive a refresh). */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_LINE 65536
#define MAX_TOKENS 4096

static double g_rel = 1e-6, g_abs = 1e-9;

static int is_punct(char c) { return strchr("[](){},;=", c) != NULL && c != '\0'; }

/* Splits line into tokens (pointers into buf, which gets a copy with NULs). */
static int tokenize(const char *line, char *buf, char **tok, int max)
{
    int n = 0;
    char *o = buf;
    for (const char *p = line; *p;) {
        if (isspace((unsigned char)*p)) {
            p++;
            continue;
        }
        if (n == max) break;
        tok[n++] = o;
        if (is_punct(*p)) {
            *o++ = *p++;
        } else {
            while (*p && !isspace((unsigned char)*p) && !is_punct(*p)) *o++ = *p++;
        }
        *o++ = '\0';
    }
    return n;
}

static int as_number(const char *t, double *v)
{
    char *end = NULL;
    if (!strpbrk(t, "0123456789")) return 0;
    *v = strtod(t, &end);
    return end != t && *end == '\0';
}

static int tokens_agree(const char *e, const char *a, double *diff)
{
    double x, y;
    *diff = -1;
    if (strcmp(e, "*") == 0 || strcmp(e, a) == 0) return 1;
    if (as_number(e, &x) && as_number(a, &y)) {
        const double d = fabs(x - y), scale = fmax(fabs(x), fabs(y));
        *diff = d;
        return d <= fmax(g_rel * scale, g_abs);
    }
    return 0;
}

/* Reads the next line without its newline; 0 at the end. */
static int next_line(FILE *f, char *buf, size_t n)
{
    if (!fgets(buf, (int)n, f)) return 0;
    buf[strcspn(buf, "\r\n")] = '\0';
    return 1;
}

static int lines_agree(const char *el, const char *al)
{
    static char eb[MAX_LINE + MAX_TOKENS], ab[MAX_LINE + MAX_TOKENS];
    static char *et[MAX_TOKENS], *at[MAX_TOKENS];
    const int ne = tokenize(el, eb, et, MAX_TOKENS), na = tokenize(al, ab, at, MAX_TOKENS);
    double diff;
    if (ne != na) return 0;
    for (int k = 0; k < ne; k++)
        if (!tokens_agree(et[k], at[k], &diff)) return 0;
    return 1;
}

/* --update: the new expected text, old lines kept where they still agree. */
static int update(const char *ename, const char *aname)
{
    FILE *ef = fopen(ename, "r"), *af = fopen(aname, "r");
    if (!af) {
        fprintf(stderr, "compare_transcript: cannot open %s\n", aname);
        return 2;
    }
    size_t cap = 1 << 20, n = 0;
    char *out = malloc(cap);
    static char el[MAX_LINE], al[MAX_LINE];
    while (out && next_line(af, al, sizeof al)) {
        const int he = ef && next_line(ef, el, sizeof el);
        const char *keep = he && lines_agree(el, al) ? el : al;
        const size_t k = strlen(keep);
        if (n + k + 2 > cap) {
            char *grown = realloc(out, 2 * cap + k);
            if (!grown) break;
            out = grown;
            cap = 2 * cap + k;
        }
        memcpy(out + n, keep, k);
        n += k;
        out[n++] = '\n';
    }
    if (ef) fclose(ef);
    fclose(af);
    FILE *w = out ? fopen(ename, "w") : NULL;
    if (!w || fwrite(out, 1, n, w) != n || fclose(w) != 0) {
        fprintf(stderr, "compare_transcript: cannot write %s\n", ename);
        free(out);
        return 2;
    }
    free(out);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc == 4 && strcmp(argv[1], "--update") == 0) return update(argv[2], argv[3]);
    int i = 1;
    for (; i + 1 < argc && argv[i][0] == '-' && argv[i][1] == '-'; i += 2) {
        if (strcmp(argv[i], "--rel") == 0) g_rel = atof(argv[i + 1]);
        else if (strcmp(argv[i], "--abs") == 0) g_abs = atof(argv[i + 1]);
        else break;
    }
    if (argc - i != 2) {
        fprintf(stderr, "usage: compare_transcript [--rel R] [--abs A] EXPECTED ACTUAL\n");
        return 2;
    }
    const char *ename = argv[i], *aname = argv[i + 1];
    FILE *ef = fopen(ename, "r"), *af = fopen(aname, "r");
    if (!ef || !af) {
        fprintf(stderr, "compare_transcript: cannot open %s\n", !ef ? ename : aname);
        return 2;
    }
    static char el[MAX_LINE], al[MAX_LINE], eb[MAX_LINE + MAX_TOKENS], ab[MAX_LINE + MAX_TOKENS];
    static char *et[MAX_TOKENS], *at[MAX_TOKENS];
    int line = 0, status = 0;
    for (;;) {
        const int he = next_line(ef, el, sizeof el), ha = next_line(af, al, sizeof al);
        line++;
        if (!he && !ha) break;
        if (!he || !ha) {
            fprintf(stderr, "%s:%d: %s has %s lines\n  %s: %s\n", ename, line, aname, he ? "fewer" : "more",
                    he ? ename : aname, he ? el : al);
            status = 1;
            break;
        }
        const int ne = tokenize(el, eb, et, MAX_TOKENS), na = tokenize(al, ab, at, MAX_TOKENS);
        int bad = ne != na ? -1 : 0;
        double diff = -1;
        for (int k = 0; !bad && k < ne; k++)
            if (!tokens_agree(et[k], at[k], &diff)) bad = k + 1;
        if (bad) {
            fprintf(stderr, "%s:%d: differs from %s:%d", ename, line, aname, line);
            if (bad > 0) fprintf(stderr, " at token %d ('%s' vs '%s'", bad, et[bad - 1], at[bad - 1]);
            if (bad > 0 && diff >= 0) fprintf(stderr, ", |difference| %.3g beyond rel %.3g / abs %.3g", diff, g_rel, g_abs);
            if (bad > 0) fprintf(stderr, ")");
            else fprintf(stderr, " (%d vs %d tokens)", ne, na);
            fprintf(stderr, "\n  expected: %s\n  actual:   %s\n", el, al);
            status = 1;
            break;
        }
    }
    fclose(ef);
    fclose(af);
    return status;
}
