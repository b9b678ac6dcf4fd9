/* Human-readable names of scene settings for output. */
#ifndef ANCF_DESCRIBE_H
#define ANCF_DESCRIBE_H

#include "fem/scene_def.h"

/* "proposed", "berzeri-shabana", "st-venant-kirchhoff", or "AXIAL+BENDING" for mixed parts. */
const char *describe_formulation(const ancf_formulation_def *f, char *buf, int len);

#endif
