/* "at": where on the beam a support or load acts, checked against the parsed beam. */
#include <stdio.h>
#include <string.h>

#include "io/did_you_mean.h"
#include "io/scene_schema.h"

/* Arc lengths this close beyond the end (relative) count as the end, for round-off. */
#define S_SLACK 1e-12

static const char *const at_names[] = {"start", "end", "middle", NULL};
static const char *const at_keys[] = {"node", "s", NULL};
static const char at_forms[] = "'start', 'end', 'middle', {\"node\": i} or {\"s\": arc_length}";

static int parse_at_name(sc_ctx *c, const cJSON *v, const char *path, ancf_at_def *out)
{
    char clipped[IO_CLIP + 8];
    const char *hint;
    int i;
    for (i = 0; at_names[i]; i++)
        if (strcmp(at_names[i], v->valuestring) == 0) break;
    if (!at_names[i]) {
        io_clip(clipped, sizeof clipped, v->valuestring, strlen(v->valuestring), IO_CLIP);
        hint = io_did_you_mean(v->valuestring, at_names);
        if (hint)
            return sc_fail(c, path, "unknown position '%s' (did you mean '%s'?)", clipped, hint);
        return sc_fail(c, path, "unknown position '%s' (expected %s)", clipped, at_forms);
    }
    if (i == 2) {
        out->kind = ANCF_AT_MIDDLE;
        out->s = c->length / 2;
    } else if (c->closed) {
        out->kind = ANCF_AT_NODE; /* both ends of a ring are node 0 */
    } else if (i == 0) {
        out->kind = ANCF_AT_START;
    } else {
        out->kind = ANCF_AT_END;
        out->node = c->nodes - 1; /* -1 while the element count is unknown (accuracy) */
        out->s = c->length;
    }
    return 1;
}

int sc_parse_at(sc_ctx *c, const cJSON *v, const char *path, ancf_at_def *out)
{
    char p[JPATH_MAX], expect[128], got[IO_CLIP + 32];
    const cJSON *node, *s;
    memset(out, 0, sizeof *out);
    if (cJSON_IsString(v)) return parse_at_name(c, v, path, out);
    if (!cJSON_IsObject(v)) {
        sc_got(c, path, v, got, sizeof got);
        return sc_fail(c, path, "expected %s, got %s", at_forms, got);
    }
    if (!sc_keys(c, v, path, at_keys, NULL)) return 0;
    node = sc_member(v, "node");
    s = sc_member(v, "s");
    if (node && s) return sc_fail(c, path, "give either 'node' or 's', not both");
    if (node) {
        sc_path_key(p, path, "node");
        if (c->nodes == 0) /* beam.elements left to the accuracy key */
            return sc_fail(c, p,
                           "a node index needs beam.elements, which this scene leaves to the accuracy key; "
                           "give the point as {\"s\": arc_length}");
        snprintf(expect, sizeof expect, "a node index from 0 to %d (the beam has %d nodes)",
                 c->nodes - 1, c->nodes);
        out->kind = ANCF_AT_NODE;
        return sc_int(c, node, p, 0, c->nodes - 1, 0, expect, &out->node);
    }
    if (s) {
        char len[40];
        sc_path_key(p, path, "s");
        io_format_number(len, sizeof len, c->length);
        snprintf(expect, sizeof expect, "an arc length from 0 to %s (the beam's length)", len);
        if (!sc_number(c, s, p, expect, &out->s)) return 0;
        if (out->s < 0 || out->s > c->length * (1 + S_SLACK)) {
            sc_got(c, p, s, got, sizeof got);
            return sc_fail(c, p, "expected %s, got %s", expect, got);
        }
        if (out->s > c->length) out->s = c->length;
        out->kind = ANCF_AT_S;
        return 1;
    }
    return sc_fail(c, path, "expected {\"node\": i} or {\"s\": arc_length}, got an empty object");
}
