/* JSON path strings such as "loads[0].value": splitting into components and building them. */
#include "io/json_path.h"

#include <stdio.h>
#include <string.h>

int jpath_next(const char **p, const char *begin, const char *end, jpath_comp *c)
{
    const char *s = *p;
    if (s >= end) return 0;
    if (*s == '[') {
        long v = 0;
        int digits = 0;
        s++;
        while (s < end && *s >= '0' && *s <= '9') {
            if (++digits > 9) return -1;
            v = v * 10 + (*s - '0');
            s++;
        }
        if (digits == 0 || s >= end || *s != ']') return -1;
        c->key = NULL;
        c->key_len = 0;
        c->index = v;
        *p = s + 1;
        return 1;
    }
    if (s == begin) {
        if (*s == '.') return -1;
    } else {
        if (*s != '.') return -1;
        s++;
    }
    {
        const char *k = s;
        while (s < end && *s != '.' && *s != '[' && *s != ']') s++;
        if (s == k) return -1;
        c->key = k;
        c->key_len = (size_t)(s - k);
        c->index = -1;
        *p = s;
        return 1;
    }
}

int jpath_key(char *out, size_t n, const char *parent, const char *key, size_t key_len)
{
    int w;
    if (parent[0])
        w = snprintf(out, n, "%s.%.*s", parent, (int)key_len, key);
    else
        w = snprintf(out, n, "%.*s", (int)key_len, key);
    return w >= 0 && (size_t)w < n;
}

int jpath_index(char *out, size_t n, const char *parent, long i)
{
    int w = snprintf(out, n, "%s[%ld]", parent, i);
    return w >= 0 && (size_t)w < n;
}
