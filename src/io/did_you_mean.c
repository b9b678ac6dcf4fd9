/* "Did you mean" suggestions for misspelt keys and names, by optimal string alignment distance. */
#include "io/did_you_mean.h"

#include <ctype.h>
#include <string.h>

#define DYM_MAX 64 /* longer words get no suggestion */

static int lower(char c)
{
    return tolower((unsigned char)c);
}

static int min3(int a, int b, int c)
{
    int m = a < b ? a : b;
    return m < c ? m : c;
}

/* Optimal string alignment distance (Levenshtein plus adjacent transpositions), ignoring case. */
static int osa_distance(const char *a, size_t na, const char *b, size_t nb)
{
    int rows[3][DYM_MAX + 1];
    int *prev2 = rows[0], *prev = rows[1], *cur = rows[2];
    size_t i, j;
    for (j = 0; j <= nb; j++) prev[j] = (int)j;
    for (i = 1; i <= na; i++) {
        int *t;
        cur[0] = (int)i;
        for (j = 1; j <= nb; j++) {
            int cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
            cur[j] = min3(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost);
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
                lower(a[i - 2]) == lower(b[j - 1]) && prev2[j - 2] + 1 < cur[j])
                cur[j] = prev2[j - 2] + 1;
        }
        t = prev2;
        prev2 = prev;
        prev = cur;
        cur = t;
    }
    return prev[nb];
}

const char *io_did_you_mean(const char *word, const char *const *candidates)
{
    const char *best = NULL;
    int best_d = 1 << 30;
    size_t nw = strlen(word);
    if (nw == 0 || nw > DYM_MAX) return NULL;
    for (; *candidates; candidates++) {
        size_t nc = strlen(*candidates), longer;
        int d;
        if (nc > DYM_MAX) continue;
        d = osa_distance(word, nw, *candidates, nc);
        longer = nw > nc ? nw : nc;
        if (d <= 2 && (size_t)d * 3 <= longer && d < best_d) {
            best = *candidates;
            best_d = d;
        }
    }
    return best;
}
