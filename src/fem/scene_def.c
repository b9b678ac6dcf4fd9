/* Defaults of the scene definition, as documented in DESIGN.md's scene format. */
#include "fem/scene_def.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void ancf_scene_def_defaults(ancf_scene_def *d)
{
    memset(d, 0, sizeof *d);
    d->geometry.type = ANCF_GEOM_LINE;
    d->elements = 0;
    d->formulation.energy = ANCF_ENERGY_DECOUPLED;
    d->formulation.axial = ANCF_AXIAL_BIOT;
    d->formulation.bending = ANCF_BENDING_MATERIAL;
    d->formulation.quad_axial = 5;
    d->formulation.quad_bending = 3;
    d->study.type = ANCF_STUDY_STATIC;
    d->study.load_steps = 10;
    d->study.tolerance = 1e-10;
    d->study.max_iterations = 25;
    strcpy(d->study.linear_solver, "default");
    d->accuracy.start_elements = 2;
    d->accuracy.max_elements = 4096;
}

int ancf_quantity_parse(const char *text, ancf_quantity_def *q)
{
    memset(q, 0, sizeof *q);
    if (strcmp(text, "tip") == 0) q->kind = ANCF_Q_TIP;
    else if (strcmp(text, "tip.x") == 0) q->kind = ANCF_Q_TIP_X;
    else if (strcmp(text, "tip.y") == 0) q->kind = ANCF_Q_TIP_Y;
    else if (strcmp(text, "critical-load") == 0) q->kind = ANCF_Q_CRITICAL_LOAD;
    else if (strncmp(text, "frequency", 9) == 0) {
        q->kind = ANCF_Q_FREQUENCY;
        q->mode = 1;
        if (text[9] == ':') {
            char *end;
            const long k = strtol(text + 10, &end, 10);
            if (end == text + 10 || *end != '\0' || k < 1 || k > 1000) return 0;
            q->mode = (int)k;
        } else if (text[9] != '\0') {
            return 0;
        }
    } else {
        return 0;
    }
    return 1;
}

const char *ancf_quantity_name(const ancf_quantity_def *q, char *buf, size_t n)
{
    static const char *const names[] = {"tip", "tip.x", "tip.y", "critical-load", "frequency"};
    if (q->kind == ANCF_Q_FREQUENCY) snprintf(buf, n, "frequency:%d", q->mode);
    else snprintf(buf, n, "%s", names[q->kind]);
    return buf;
}

int ancf_quantity_fits(const ancf_quantity_def *q, int study, int vibration, const char **need)
{
    switch (q->kind) {
    case ANCF_Q_CRITICAL_LOAD:
        *need = "a path study";
        return study == ANCF_STUDY_PATH;
    case ANCF_Q_FREQUENCY:
        *need = "an eigen study with vibration modes";
        return study == ANCF_STUDY_EIGEN && vibration;
    default:
        *need = "a static or dynamic study";
        return study == ANCF_STUDY_STATIC || study == ANCF_STUDY_DYNAMIC;
    }
}
