/* Sampling of the deformed state along the beam: r(s), rotation, N(s), M(s), strains. */
#ifndef ANCF_SAMPLING_H
#define ANCF_SAMPLING_H

#include "fem/model.h"

typedef struct {
    double s;            /* reference arc length */
    double x, y;         /* current position */
    double ux, uy;       /* displacement from the reference position */
    double rotation;     /* rotation of the tangent relative to the reference tangent (rad) */
    double N, M;         /* the formulation's own resultants (element.h) */
    double strain, curvature;
} ancf_sample;

/* Samples element e at local coordinate x for full coordinates q. */
void ancf_sample_element(const ancf_model *m, const double *q, int e, double x, ancf_sample *out);
/* Samples a point given as in the scene format; returns 0 if it is not on the beam. */
int ancf_sample_at(const ancf_model *m, const double *q, const ancf_at_def *at, ancf_sample *out);
/* Samples k >= 2 points equally spaced in s over the whole beam (both ends included). */
void ancf_sample_uniform(const ancf_model *m, const double *q, int k, ancf_sample *out);

#endif
