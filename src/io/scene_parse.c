/* The top level of a scene file: name, description, beam, supports, loads, study, accuracy. */
#include "io/scene_schema.h"

static const char *const root_keys[] = {"name", "description", "beam", "supports", "loads",
                                        "study", "accuracy", NULL};

int sc_parse_scene(sc_ctx *c, const cJSON *root)
{
    ancf_scene_def *d = c->def;
    const cJSON *v;
    if (!cJSON_IsObject(root)) {
        char got[IO_CLIP + 32];
        sc_got(c, "", root, got, sizeof got);
        return sc_fail(c, "", "expected a JSON object at the top level, got %s", got);
    }
    if (!sc_keys(c, root, "", root_keys, NULL)) return 0;
    /* beam.elements or study.dt may be missing; "accuracy": null is no accuracy key (so that
       --set accuracy=null runs a sized scene on a fixed mesh) */
    const cJSON *acc = sc_member(root, "accuracy");
    c->accuracy = acc != NULL && !cJSON_IsNull(acc);
    if ((v = sc_member(root, "name")) && !sc_string(c, v, "name", d->name, sizeof d->name))
        return 0;
    if ((v = sc_member(root, "description")) &&
        !sc_string(c, v, "description", d->description, sizeof d->description))
        return 0;
    if (!sc_require(c, root, "", "beam", &v) || !sc_parse_beam(c, v, "beam")) return 0;
    if ((v = sc_member(root, "supports")) && !sc_parse_supports(c, v, "supports")) return 0;
    if ((v = sc_member(root, "loads")) && !sc_parse_loads(c, v, "loads")) return 0;
    if ((v = sc_member(root, "study")) && !sc_parse_study(c, v, "study")) return 0;
    if (c->accuracy && !sc_parse_accuracy(c, acc, "accuracy")) return 0;
    return 1;
}
