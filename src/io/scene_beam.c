/* beam: element count, formulation presets and strain parts, quadrature. */
/* (geometry and section have their own files) */
#include <string.h>

#include "io/scene_schema.h"

#define MAX_ELEMENTS 1000000L

static const char *const beam_keys[] = {"geometry", "elements", "formulation", "strain",
                                        "section", "quadrature", NULL};
static const char *const formulations[] = {"proposed", "berzeri-shabana",
                                           "st-venant-kirchhoff", NULL};
static const char *const strain_keys[] = {"axial", "bending", NULL};
static const char *const axial_names[] = {"biot", "green", NULL};
static const char *const bending_names[] = {"material", "geometric", NULL};
static const char *const quadrature_keys[] = {"axial", "bending", NULL};

/* The presets, in the order of formulations[]. */
static const struct {
    ancf_energy_kind energy;
    ancf_axial_measure axial;
    ancf_bending_measure bending;
} presets[] = {
    {ANCF_ENERGY_DECOUPLED, ANCF_AXIAL_BIOT, ANCF_BENDING_MATERIAL},
    {ANCF_ENERGY_DECOUPLED, ANCF_AXIAL_GREEN, ANCF_BENDING_GEOMETRIC},
    {ANCF_ENERGY_SVK, ANCF_AXIAL_GREEN, ANCF_BENDING_MATERIAL},
};

static int parse_strain(sc_ctx *c, const cJSON *s, const char *path, ancf_formulation_def *f)
{
    char p[JPATH_MAX];
    const cJSON *v;
    int i;
    if (!sc_object(c, s, path) || !sc_keys(c, s, path, strain_keys, NULL)) return 0;
    if (f->energy == ANCF_ENERGY_SVK)
        return sc_fail(c, path,
                       "cannot be combined with the st-venant-kirchhoff formulation, whose "
                       "strain measures are fixed (use 'proposed' or 'berzeri-shabana')");
    if ((v = sc_member(s, "axial"))) {
        sc_path_key(p, path, "axial");
        if (!sc_enum(c, v, p, "axial strain", axial_names, &i)) return 0;
        f->axial = i == 0 ? ANCF_AXIAL_BIOT : ANCF_AXIAL_GREEN;
    }
    if ((v = sc_member(s, "bending"))) {
        sc_path_key(p, path, "bending");
        if (!sc_enum(c, v, p, "bending strain", bending_names, &i)) return 0;
        f->bending = i == 0 ? ANCF_BENDING_MATERIAL : ANCF_BENDING_GEOMETRIC;
    }
    return 1;
}

static int parse_quadrature(sc_ctx *c, const cJSON *q, const char *path, ancf_formulation_def *f)
{
    char p[JPATH_MAX];
    const cJSON *v;
    if (!sc_object(c, q, path) || !sc_keys(c, q, path, quadrature_keys, NULL)) return 0;
    if ((v = sc_member(q, "axial"))) {
        sc_path_key(p, path, "axial");
        if (!sc_int(c, v, p, 1, ANCF_MAX_GAUSS, 0, NULL, &f->quad_axial)) return 0;
    }
    if ((v = sc_member(q, "bending"))) {
        sc_path_key(p, path, "bending");
        if (!sc_int(c, v, p, 1, ANCF_MAX_GAUSS, 0, NULL, &f->quad_bending)) return 0;
    }
    return 1;
}

int sc_parse_beam(sc_ctx *c, const cJSON *beam, const char *path)
{
    ancf_scene_def *d = c->def;
    char p[JPATH_MAX];
    const cJSON *v;
    if (!sc_object(c, beam, path) || !sc_keys(c, beam, path, beam_keys, NULL)) return 0;

    if (!sc_require(c, beam, path, "geometry", &v)) return 0;
    sc_path_key(p, path, "geometry");
    if (!sc_parse_geometry(c, v, p, &d->geometry, &c->length)) return 0;
    c->closed = d->geometry.type == ANCF_GEOM_CIRCLE;

    /* with an accuracy key the element count may be left to the program (elements stays 0,
       nodes unknown: 0) */
    if (c->accuracy && !sc_member(beam, "elements")) {
        d->elements = 0;
        c->nodes = 0;
    } else {
        if (!sc_require(c, beam, path, "elements", &v)) return 0;
        sc_path_key(p, path, "elements");
        if (!sc_int(c, v, p, 1, 0, MAX_ELEMENTS, NULL, &d->elements)) return 0;
        if (c->closed && d->elements < 3)
            return sc_fail(c, p, "a circle needs at least 3 elements, got %d", d->elements);
        c->nodes = c->closed ? d->elements : d->elements + 1;
    }

    if ((v = sc_member(beam, "formulation"))) {
        int i;
        sc_path_key(p, path, "formulation");
        if (!sc_enum(c, v, p, "formulation", formulations, &i)) return 0;
        d->formulation.energy = presets[i].energy;
        d->formulation.axial = presets[i].axial;
        d->formulation.bending = presets[i].bending;
    }
    if ((v = sc_member(beam, "strain"))) {
        sc_path_key(p, path, "strain");
        if (!parse_strain(c, v, p, &d->formulation)) return 0;
    }

    if (!sc_require(c, beam, path, "section", &v)) return 0;
    sc_path_key(p, path, "section");
    if (!sc_parse_section(c, v, p, &d->section)) return 0;
    if (d->formulation.energy == ANCF_ENERGY_SVK && !d->section.geometric)
        return sc_fail(c, p,
                       "the st-venant-kirchhoff formulation needs the geometric section form "
                       "(E, width, height), not the resultants EA, EI: it uses EI4 = E*W*H^5/80");

    if ((v = sc_member(beam, "quadrature"))) {
        sc_path_key(p, path, "quadrature");
        if (!parse_quadrature(c, v, p, &d->formulation)) return 0;
    }
    return 1;
}
