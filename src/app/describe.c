/* Names of formulations as used in scene files. */
#include "describe.h"

#include <stdio.h>

const char *describe_formulation(const ancf_formulation_def *f, char *buf, int len)
{
    if (f->energy == ANCF_ENERGY_SVK) return "st-venant-kirchhoff";
    if (f->axial == ANCF_AXIAL_BIOT && f->bending == ANCF_BENDING_MATERIAL) return "proposed";
    if (f->axial == ANCF_AXIAL_GREEN && f->bending == ANCF_BENDING_GEOMETRIC) return "berzeri-shabana";
    snprintf(buf, (size_t)len, "%s+%s", f->axial == ANCF_AXIAL_BIOT ? "biot" : "green",
             f->bending == ANCF_BENDING_MATERIAL ? "material" : "geometric");
    return buf;
}
