/* Linearised vibration K_T(q) phi = omega^2 M phi: rigid-body modes, degenerate groups, mode shapes. */
#include "solve/modal.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "core/alloc.h"
#include "core/timer.h"
#include "fem/assembly.h"

static const double k_two_pi = 6.28318530717958647692;

void ancf_modal_options_default(ancf_modal_options *o)
{
    memset(o, 0, sizeof *o);
    o->modes = 6;
    ancf_eigen_options_default(&o->eig);
    o->rigid_rtol = ANCF_MODAL_RIGID_RTOL;
    o->degenerate_rtol = ANCF_MODAL_DEGENERATE_RTOL;
}

void ancf_modal_result_free(ancf_modal_result *r)
{
    if (!r) return;
    ancf_free(r->omega2);
    ancf_free(r->vectors);
    ancf_free(r->omega2_scale);
    ancf_free(r->modes);
    memset(r, 0, sizeof *r);
}

/* Rigid-body test. omega^2 = phi'K phi for M-normalised phi is a sum of terms whose sizes
   add up to |phi|'|K||phi| (the pair's omega2_scale); for a rigid mode they cancel exactly
   and the computed omega^2 (a Rayleigh-Ritz value, see linalg/eigen.c) is their round-off.
   Measured |omega^2| / scale, free ring, 10 to 10000 elements, dense and sparse: rigid
   modes 1e-19 .. 3e-17 (<= 0.13 eps); the lowest elastic mode 3.6e-5 (10 elements), 1e-6
   (80), 2.6e-10 (1000), 2.5e-14 (10000: the bending terms ~h^-4 nearly cancel, and that
   mode is itself only known to ~1e-3 in double precision). The default rtol 1e-15
   (ANCF_MODAL_RIGID_RTOL, ~4.5 eps) lies between, with a factor >= 25 to either side up to
   10000 ring elements (beyond ~20000 the round-off of K blurs the lowest ring modes into
   rigid ones; their frequencies are meaningless there anyway). A pre-stressed mode near a
   stability limit counts as rigid only when it is zero to within ~1e-15 of its terms. */
static double omega2_scale(const ancf_csc *K, const double *phi)
{
    double s = 0.0;
    for (int j = 0; j < K->n; j++) {
        double cj = 0.0;
        for (int p = K->colptr[j]; p < K->colptr[j + 1]; p++) cj += fabs(K->values[p]) * fabs(phi[K->rowind[p]]);
        s += cj * fabs(phi[j]);
    }
    return s;
}

/* Frequency in Hz of omega^2; an unstable (negative) omega^2 gives a negative number. */
static double to_hz(double w2)
{
    return w2 >= 0 ? sqrt(w2) / k_two_pi : -sqrt(-w2) / k_two_pi;
}

/* Moves the rigid pairs (|omega^2_j| <= rtol scale_j) in front, keeping the order within both
   parts (scale permuted alongside); returns their count. Unstable modes (omega^2 < 0 and not
   rigid) stay among the elastic ones. tmps: k doubles. */
static int sort_rigid_first(ancf_eigen_result *e, double *scale, double rtol, double *tmpv, double *tmps,
                            double *tmpx)
{
    const int n = e->n, k = e->k;
    int nr = 0;
    /* stable partition through scratch copies */
    int w = 0;
    for (int pass = 0; pass < 2; pass++)
        for (int j = 0; j < k; j++) {
            const int rigid = fabs(e->values[j]) <= rtol * scale[j];
            if (rigid != (pass == 0)) continue;
            if (pass == 0) nr++;
            tmpv[w] = e->values[j];
            tmps[w] = scale[j];
            memcpy(tmpx + (size_t)w * (size_t)n, e->vectors + (size_t)j * (size_t)n, (size_t)n * sizeof *tmpx);
            w++;
        }
    memcpy(e->values, tmpv, (size_t)k * sizeof *tmpv);
    memcpy(scale, tmps, (size_t)k * sizeof *tmps);
    memcpy(e->vectors, tmpx, (size_t)k * (size_t)n * sizeof *tmpx);
    return nr;
}

/* Sign convention for reproducible shapes: the entry of largest magnitude is positive. */
static void fix_sign(double *x, int n)
{
    int imax = 0;
    for (int i = 1; i < n; i++)
        if (fabs(x[i]) > fabs(x[imax])) imax = i;
    if (x[imax] < 0)
        for (int i = 0; i < n; i++) x[i] = -x[i];
}

/* Round-off allowance of the degeneracy test, in units of the pairs' omega2_scale: two
   computed omega^2 cannot be told apart below a few eps of the terms that cancel in them.
   Measured on the free ring (exactly degenerate pairs, after the Rayleigh-Ritz refinement):
   the two computed omega^2 of a pair differ by up to 3e-12 (relative) at 80 elements, 2e-9
   at 1000 and 7e-6 at 10000, that is 1e-2, 2e-3 and 1e-3 of eps * scale: a pure relative
   test (ANCF_MODAL_DEGENERATE_RTOL = 1e-7) cannot serve fine meshes, and eps * scale leaves
   a margin of >= 70 (it is 0.9 % of omega^2 for the ring's lowest mode at 10000 elements,
   about the accuracy of that omega^2 itself). */
#define DEGENERATE_ROUNDOFF DBL_EPSILON

/* Groups the elastic pairs nr .. k-1: consecutive omega^2 within rtol (relative to the
   larger magnitude) plus the round-off allowance of the group's first one. Counts only
   complete groups: a group is complete when a distinct pair follows it or the whole spectrum
   (k == neq) is known.
   Writes up to max_modes groups into modes (may be NULL to count). */
static int group_modes(const double *w2, const double *scale, int nr, int k, int neq, double rtol,
                       int max_modes, ancf_modal_mode *modes)
{
    int count = 0;
    for (int i = nr; i < k && count < max_modes;) {
        int j = i + 1;
        while (j < k && fabs(w2[j] - w2[i]) <= rtol * fmax(fabs(w2[i]), fabs(w2[j])) +
                                                   DEGENERATE_ROUNDOFF * fmax(scale[i], scale[j]))
            j++;
        if (j == k && k < neq) break; /* the group may continue beyond the computed pairs */
        if (modes) {
            ancf_modal_mode *g = &modes[count];
            double mean = 0.0;
            for (int t = i; t < j; t++) mean += w2[t];
            mean /= (double)(j - i);
            double spread = 0.0;
            for (int t = i; t < j; t++)
                if (mean != 0.0) spread = fmax(spread, fabs(w2[t] - mean) / fabs(mean));
            g->first = i;
            g->multiplicity = j - i;
            g->omega2 = mean;
            g->frequency_hz = to_hz(mean);
            g->spread = spread;
        }
        count++;
        i = j;
    }
    return count;
}

/* Automatic shift: -min(EI / (rhoA L^4), EA / (rhoA L^2)) over the whole beam length L. The
   lowest elastic omega^2 of a beam is a multiple (>= 1 for the usual supports: cantilever
   12.4, free-free 500, ring 1e4 in bending; 2.5 axially) of one of these, so the shift lies
   below the elastic spectrum but not far from it, where shift-invert converges fastest. */
double ancf_modal_auto_shift(const ancf_model *m, int with_mass)
{
    const double L = m->length, rA = with_mass ? m->rhoA : 1.0 / L;
    double s = INFINITY;
    if (m->params.EI > 0) s = fmin(s, m->params.EI / (rA * L * L * L * L));
    if (m->params.EA > 0) s = fmin(s, m->params.EA / (rA * L * L));
    return isfinite(s) && s > 0 ? -s : -1.0;
}

ancf_status ancf_modal_solve(const ancf_model *m, const double *q, double lambda,
                             const ancf_modal_options *o, ancf_modal_result *r)
{
    memset(r, 0, sizeof *r);
    ancf_modal_options def;
    if (!o) {
        ancf_modal_options_default(&def);
        o = &def;
    }
    if (!m || m->neq < 1 || o->modes < 1 || !(m->rhoA > 0)) return ANCF_ERR_INVALID;
    const double rigid_rtol = o->rigid_rtol > 0 ? o->rigid_rtol : ANCF_MODAL_RIGID_RTOL;
    const double deg_rtol = o->degenerate_rtol > 0 ? o->degenerate_rtol : ANCF_MODAL_DEGENERATE_RTOL;
    const double t_start = ancf_now();
    const int neq = m->neq;
    ancf_system s;
    ancf_status st = ancf_system_init(m, &s);
    if (st != ANCF_OK) return st;
    double *mv = ancf_malloc(((size_t)s.nnz + 1) * sizeof *mv);
    double *res = ancf_malloc(((size_t)neq + 1) * sizeof *res);
    double *tmpv = NULL, *tmps = NULL, *tmpx = NULL, *scale = NULL;
    ancf_eigen_result er;
    memset(&er, 0, sizeof er);
    if (!mv || !res) {
        st = ANCF_ERR_NOMEM;
        goto done;
    }
    ancf_system_assemble(m, &s, q ? q : m->q0, lambda, res, NULL, 1);
    ancf_system_assemble_mass(m, &s, mv);
    r->time_assembly = ancf_now() - t_start;
    const ancf_csc K = {s.n, s.nnz, s.colptr, s.rowind, s.values};
    const ancf_csc M = {s.n, s.nnz, s.colptr, s.rowind, mv};
    const double shift = o->shift < 0 ? o->shift : ancf_modal_auto_shift(m, 1);

    /* A free planar beam has 3 rigid modes and a ring's elastic modes come in pairs: 2 modes
       + 4 pairs usually suffice; otherwise double until o->modes groups are complete. */
    int nev = 2 * o->modes + 4;
    if (nev > neq) nev = neq;
    const double t_eig = ancf_now();
    int nr = 0;
    for (;;) {
        ancf_eigen_result_free(&er);
        st = ancf_eigen_lowest(&K, &M, nev, shift, &o->eig, &er);
        r->restarts += er.restarts;
        r->operator_applies += er.operator_applies;
        r->factorizations += er.factorizations;
        if (st != ANCF_OK) goto done;
        ancf_free(tmpv);
        ancf_free(tmps);
        ancf_free(tmpx);
        ancf_free(scale);
        tmpv = ancf_malloc((size_t)er.k * sizeof *tmpv);
        tmps = ancf_malloc((size_t)er.k * sizeof *tmps);
        scale = ancf_malloc((size_t)er.k * sizeof *scale);
        tmpx = ancf_malloc((size_t)er.k * (size_t)neq * sizeof *tmpx);
        if (!tmpv || !tmps || !scale || !tmpx) {
            st = ANCF_ERR_NOMEM;
            goto done;
        }
        for (int j = 0; j < er.k; j++) scale[j] = omega2_scale(&K, er.vectors + (size_t)j * (size_t)neq);
        nr = sort_rigid_first(&er, scale, rigid_rtol, tmpv, tmps, tmpx);
        const int found = group_modes(er.values, scale, nr, er.k, neq, deg_rtol, o->modes, NULL);
        if (found >= o->modes || er.k >= neq) break;
        nev = 2 * nev > neq ? neq : 2 * nev;
    }
    r->time_eigen = ancf_now() - t_eig;
    r->neq = neq;
    r->n_pairs = er.k;
    r->n_rigid = nr;
    r->used = er.used;
    r->shift = er.shift;
    for (int j = 0; j < er.k; j++) fix_sign(er.vectors + (size_t)j * (size_t)neq, neq);
    r->omega2 = er.values;
    r->vectors = er.vectors;
    r->omega2_scale = scale;
    er.values = er.vectors = NULL;
    scale = NULL;
    r->modes = ancf_calloc((size_t)o->modes, sizeof *r->modes);
    if (!r->modes) {
        st = ANCF_ERR_NOMEM;
        goto done;
    }
    r->n_modes = group_modes(r->omega2, r->omega2_scale, nr, r->n_pairs, neq, deg_rtol, o->modes, r->modes);
done:
    ancf_eigen_result_free(&er);
    ancf_free(tmpv);
    ancf_free(tmps);
    ancf_free(tmpx);
    ancf_free(scale);
    ancf_free(mv);
    ancf_free(res);
    ancf_system_free(&s);
    if (st != ANCF_OK) ancf_modal_result_free(r);
    else r->time_s = ancf_now() - t_start;
    return st;
}

double ancf_modal_shape(const ancf_model *m, const double *u_base, const double *phi,
                        double amplitude, double *work, double *q_out)
{
    /* expand is affine: expand(phi) - q0 = T phi, the full-coordinate shape */
    ancf_model_expand(m, phi, q_out);
    double dmax = 0.0;
    for (int nd = 0; nd < m->n_nodes; nd++) {
        const double *a = q_out + ANCF_NODE_DOFS * nd, *b = m->q0 + ANCF_NODE_DOFS * nd;
        dmax = fmax(dmax, hypot(a[0] - b[0], a[1] - b[1]));
    }
    const double a = dmax > 0 ? amplitude / dmax : 0.0;
    for (int i = 0; i < m->neq; i++) work[i] = (u_base ? u_base[i] : 0.0) + a * phi[i];
    ancf_model_expand(m, work, q_out);
    return a;
}
