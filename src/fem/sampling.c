/* Evaluation of position, rotation and resultants from the shape functions at any point. */
#include "fem/sampling.h"

#include <math.h>

#include "fem/shape.h"

void ancf_sample_element(const ancf_model *m, const double *q, int e, double x, ancf_sample *out)
{
    double qe[8], q0e[8], r[2], rp[2], r0[2], rp0[2];
    const double L = m->refs[e].L;
    ancf_model_gather(m, e, q, qe);
    ancf_model_gather(m, e, m->q0, q0e);
    ancf_shape_eval(L, x, qe, r, rp, NULL);
    ancf_shape_eval(L, x, q0e, r0, rp0, NULL);
    ancf_resultants res;
    ancf_element_resultants(&m->params, L, q0e, qe, x, &res);
    out->s = m->s_node[m->conn[e][0]] + x;
    out->x = r[0];
    out->y = r[1];
    out->ux = r[0] - r0[0];
    out->uy = r[1] - r0[1];
    out->rotation = atan2(rp0[0] * rp[1] - rp0[1] * rp[0], rp0[0] * rp[0] + rp0[1] * rp[1]);
    out->N = res.N;
    out->M = res.M;
    out->strain = res.strain;
    out->curvature = res.curvature;
}

int ancf_sample_at(const ancf_model *m, const double *q, const ancf_at_def *at, ancf_sample *out)
{
    int e, node;
    double x;
    if (!ancf_model_locate(m, at, &e, &x, &node)) return 0;
    ancf_sample_element(m, q, e, x, out);
    return 1;
}

void ancf_sample_uniform(const ancf_model *m, const double *q, int k, ancf_sample *out)
{
    for (int i = 0; i < k; i++) {
        ancf_at_def at = {ANCF_AT_S, 0, m->length * (double)i / (k - 1)};
        ancf_sample_at(m, q, &at, &out[i]);
        if (i == k - 1 && m->closed) out[i].s = m->length;
    }
}
