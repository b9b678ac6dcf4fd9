/* Defaults of the scene definition, as documented in DESIGN.md's scene format. */
#include "fem/scene_def.h"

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
}
