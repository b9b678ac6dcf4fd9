/* Model construction: meshing of line/arc/circle geometry, reference strains, dof map with
   nodal slope frames for supports, consistent nodal loads. */
#include "fem/model.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/alloc.h"
#include "fem/shape.h"

static const double k_pi = 3.14159265358979323846;

static ancf_status fail(char *err, size_t errlen, const char *msg)
{
    if (err && errlen) snprintf(err, errlen, "%s", msg);
    return ANCF_ERR_INVALID;
}

/* Places the nodes exactly on the curve with unit tangent slopes, so that the element
   coordinate x is the reference arc length (|r'| = 1 at the nodes). */
static void mesh_geometry(ancf_model *m)
{
    const ancf_geometry_def *g = &m->def.geometry;
    const int ne = m->n_elements;
    double Le;
    if (g->type == ANCF_GEOM_LINE) {
        const double dx = g->end[0] - g->start[0], dy = g->end[1] - g->start[1];
        const double len = hypot(dx, dy);
        Le = len / ne;
        for (int i = 0; i < m->n_nodes; i++) {
            const double t = (double)i / ne;
            double *q = m->q0 + ANCF_NODE_DOFS * i;
            q[0] = g->start[0] + t * dx;
            q[1] = g->start[1] + t * dy;
            q[2] = dx / len;
            q[3] = dy / len;
        }
        m->length = len;
    } else {
        const double a0 = g->type == ANCF_GEOM_ARC ? g->start_angle_deg * k_pi / 180.0 : 0.0;
        const double sweep = g->type == ANCF_GEOM_ARC ? g->sweep_deg * k_pi / 180.0 : 2.0 * k_pi;
        const double sgn = sweep > 0 ? 1.0 : -1.0;
        Le = g->radius * fabs(sweep) / ne;
        for (int i = 0; i < m->n_nodes; i++) {
            const double phi = a0 + sweep * (double)i / ne;
            double *q = m->q0 + ANCF_NODE_DOFS * i;
            q[0] = g->center[0] + g->radius * cos(phi);
            q[1] = g->center[1] + g->radius * sin(phi);
            q[2] = -sgn * sin(phi);
            q[3] = sgn * cos(phi);
        }
        m->length = g->radius * fabs(sweep);
    }
    for (int e = 0; e < ne; e++) {
        m->conn[e][0] = e;
        m->conn[e][1] = (e + 1) % m->n_nodes;
        double qe[8];
        ancf_model_gather(m, e, m->q0, qe);
        ancf_element_ref_init(&m->params, Le, qe, &m->refs[e]);
    }
    for (int i = 0; i < m->n_nodes; i++) m->s_node[i] = Le * i;
}

void ancf_model_gather(const ancf_model *m, int e, const double *q, double qe[8])
{
    const double *a = q + ANCF_NODE_DOFS * m->conn[e][0];
    const double *b = q + ANCF_NODE_DOFS * m->conn[e][1];
    memcpy(qe, a, 4 * sizeof *qe);
    memcpy(qe + 4, b, 4 * sizeof *qe);
}

int ancf_model_locate(const ancf_model *m, const ancf_at_def *at, int *elem, double *x, int *node)
{
    const int ne = m->n_elements;
    const double Le = m->refs[0].L;
    double s;
    switch (at->kind) {
    case ANCF_AT_START: s = 0.0; break;
    case ANCF_AT_END: s = m->closed ? 0.0 : m->length; break;
    case ANCF_AT_MIDDLE: s = 0.5 * m->length; break;
    case ANCF_AT_NODE:
        if (at->node < 0 || at->node >= m->n_nodes) return 0;
        s = m->s_node[at->node];
        break;
    case ANCF_AT_S: s = at->s; break;
    default: return 0;
    }
    if (!(s >= -1e-12 * m->length && s <= m->length * (1.0 + 1e-12))) return 0;
    int e = (int)floor(s / Le);
    if (e < 0) e = 0;
    if (e >= ne) e = ne - 1;
    double xl = s - Le * e;
    const double snap = 1e-9 * Le;
    *node = -1;
    if (fabs(xl) <= snap) {
        xl = 0.0;
        *node = m->conn[e][0];
    } else if (fabs(xl - Le) <= snap) {
        xl = Le;
        *node = m->conn[e][1];
    }
    if (xl < 0) xl = 0;
    if (xl > Le) xl = Le;
    *elem = e;
    *x = xl;
    return 1;
}

/* Marks the fixed nodal coordinates of one support. */
static ancf_status apply_support(ancf_model *m, int i, unsigned char *fixed, char *err, size_t errlen)
{
    const ancf_support_def *sd = &m->def.supports[i];
    char msg[256];
    int e, node;
    double x;
    if (!ancf_model_locate(m, &sd->at, &e, &x, &node)) {
        snprintf(msg, sizeof msg, "supports[%d].at: point is not on the beam", i);
        return fail(err, errlen, msg);
    }
    if (node < 0) {
        snprintf(msg, sizeof msg,
                 "supports[%d].at: a support must be at a node (this point lies inside element %d)", i, e);
        return fail(err, errlen, msg);
    }
    unsigned char *f = fixed + ANCF_NODE_DOFS * node;
    switch (sd->type) {
    case ANCF_SUPPORT_PINNED: f[0] = f[1] = 1; break;
    case ANCF_SUPPORT_FIX:
        if (m->rotated[node] && (sd->fix_mask & (ANCF_FIX_SLOPE_X | ANCF_FIX_SLOPE_Y))) {
            snprintf(msg, sizeof msg,
                     "supports[%d].fix: node %d already has a slope-direction clamp; "
                     "use \"slope\": \"vector\" on the clamp to fix the whole slope", i, node);
            return fail(err, errlen, msg);
        }
        for (int c = 0; c < 4; c++)
            if (sd->fix_mask & (1u << c)) f[c] = 1;
        break;
    case ANCF_SUPPORT_CLAMPED:
        f[0] = f[1] = 1;
        if (sd->slope_vector) {
            f[2] = f[3] = 1;
        } else {
            /* Slope direction fixed, slope length free (as in the paper): express the slope
               in the frame (t, n) of the reference tangent and fix its n component. */
            if ((f[2] || f[3]) && !m->rotated[node]) {
                snprintf(msg, sizeof msg,
                         "supports[%d]: node %d already has a fixed slope component", i, node);
                return fail(err, errlen, msg);
            }
            const double *q = m->q0 + ANCF_NODE_DOFS * node;
            const double len = hypot(q[2], q[3]);
            double *fr = m->frame + 4 * node;
            fr[0] = q[2] / len;
            fr[1] = q[3] / len;
            fr[2] = -fr[1];
            fr[3] = fr[0];
            m->rotated[node] = 1;
            f[3] = 1;
        }
        break;
    }
    return ANCF_OK;
}

/* Adds the consistent nodal load S(x)^T F of element e into a full-coordinate vector. */
static void add_point_force(const ancf_model *m, int e, double x, const double F[2], double *full)
{
    double S[4];
    ancf_shape(m->refs[e].L, x, S, NULL, NULL);
    for (int k = 0; k < 2; k++) {
        double *nd = full + ANCF_NODE_DOFS * m->conn[e][k];
        nd[0] += S[2 * k] * F[0];
        nd[1] += S[2 * k] * F[1];
        nd[2] += S[2 * k + 1] * F[0];
        nd[3] += S[2 * k + 1] * F[1];
    }
}

static ancf_status build_loads(ancf_model *m, char *err, size_t errlen)
{
    char msg[256];
    double *full = ancf_calloc((size_t)m->ndof, sizeof *full);
    m->torques = ancf_calloc((size_t)m->def.n_loads + 1, sizeof *m->torques);
    if (!full || !m->torques) {
        ancf_free(full);
        return ANCF_ERR_NOMEM;
    }
    for (int i = 0; i < m->def.n_loads; i++) {
        const ancf_load_def *ld = &m->def.loads[i];
        int e, node;
        double x;
        if (ld->type == ANCF_LOAD_GRAVITY) {
            if (!(m->rhoA > 0)) {
                ancf_free(full);
                snprintf(msg, sizeof msg,
                         "loads[%d]: gravity needs a mass: give beam.section.density or rhoA", i);
                return fail(err, errlen, msg);
            }
            const double b[2] = {m->rhoA * ld->value[0], m->rhoA * ld->value[1]};
            for (int el = 0; el < m->n_elements; el++) {
                double fe[8];
                ancf_element_distributed_load(m->refs[el].L, b, fe);
                for (int k = 0; k < 8; k++) full[ANCF_NODE_DOFS * m->conn[el][k / 4] + k % 4] += fe[k];
            }
            continue;
        }
        if (!ancf_model_locate(m, &ld->at, &e, &x, &node)) {
            ancf_free(full);
            snprintf(msg, sizeof msg, "loads[%d].at: point is not on the beam", i);
            return fail(err, errlen, msg);
        }
        if (ld->type == ANCF_LOAD_FORCE) {
            add_point_force(m, e, x, ld->value, full);
        } else {
            ancf_torque_load *t = &m->torques[m->n_torques++];
            t->elem = e;
            t->x = x;
            t->value = ld->value[0];
        }
    }
    /* Reduce: rotate slopes into the nodal frames and drop fixed coordinates. */
    for (int n = 0; n < m->n_nodes; n++) {
        const double *fr = m->frame + 4 * n;
        const double *f = full + ANCF_NODE_DOFS * n;
        const double loc[4] = {f[0], f[1], fr[0] * f[2] + fr[1] * f[3], fr[2] * f[2] + fr[3] * f[3]};
        for (int c = 0; c < 4; c++) {
            const int q = m->eq[ANCF_NODE_DOFS * n + c];
            if (q >= 0) m->fext[q] = loc[c];
        }
    }
    ancf_free(full);
    return ANCF_OK;
}

ancf_status ancf_model_build(const ancf_scene_def *def, ancf_model **out, char *err, size_t errlen)
{
    *out = NULL;
    if (def->elements < 1 && def->accuracy.given)
        return fail(err, errlen, "beam.elements: left to the scene's accuracy key, which `run` (and the REPL's "
                                 "load) sizes; give a fixed mesh here (--set beam.elements=N)");
    if (def->elements < 1) return fail(err, errlen, "beam.elements: expected an integer >= 1");
    if (def->geometry.type == ANCF_GEOM_CIRCLE && def->elements < 3)
        return fail(err, errlen, "beam.elements: a circle needs at least 3 elements");
    if (def->formulation.energy == ANCF_ENERGY_SVK && !(def->section.EI4 > 0))
        return fail(err, errlen,
                    "beam.section: st-venant-kirchhoff needs the geometric section (E, width, height)");
    ancf_model *m = ancf_calloc(1, sizeof *m);
    if (!m) return ANCF_ERR_NOMEM;
    m->def = *def;
    m->n_elements = def->elements;
    m->closed = def->geometry.type == ANCF_GEOM_CIRCLE;
    m->n_nodes = m->closed ? def->elements : def->elements + 1;
    m->ndof = ANCF_NODE_DOFS * m->n_nodes;
    m->params.form = def->formulation;
    m->params.EA = def->section.EA;
    m->params.EI = def->section.EI;
    m->params.EI4 = def->section.EI4;
    if (!ancf_element_params_init(&m->params)) {
        ancf_free(m);
        return fail(err, errlen, "beam.quadrature: expected 1 to 10 Gauss points per term");
    }
    m->rhoA = def->section.rhoA;
    m->conn = ancf_calloc((size_t)m->n_elements, sizeof *m->conn);
    m->q0 = ancf_calloc((size_t)m->ndof, sizeof *m->q0);
    m->refs = ancf_calloc((size_t)m->n_elements, sizeof *m->refs);
    m->s_node = ancf_calloc((size_t)m->n_nodes, sizeof *m->s_node);
    m->frame = ancf_calloc((size_t)m->n_nodes * 4, sizeof *m->frame);
    m->rotated = ancf_calloc((size_t)m->n_nodes, 1);
    m->eq = ancf_calloc((size_t)m->ndof, sizeof *m->eq);
    unsigned char *fixed = ancf_calloc((size_t)m->ndof, 1);
    if (!m->conn || !m->q0 || !m->refs || !m->s_node || !m->frame || !m->rotated || !m->eq || !fixed) {
        ancf_free(fixed);
        ancf_model_free(m);
        return ANCF_ERR_NOMEM;
    }
    for (int n = 0; n < m->n_nodes; n++) {
        m->frame[4 * n + 0] = 1.0;
        m->frame[4 * n + 3] = 1.0;
    }
    mesh_geometry(m);
    ancf_status st = ANCF_OK;
    for (int i = 0; i < def->n_supports && st == ANCF_OK; i++) st = apply_support(m, i, fixed, err, errlen);
    if (st == ANCF_OK) {
        m->neq = 0;
        for (int c = 0; c < m->ndof; c++) m->eq[c] = fixed[c] ? -1 : m->neq++;
        m->fext = ancf_calloc((size_t)m->neq + 1, sizeof *m->fext);
        st = m->fext ? build_loads(m, err, errlen) : ANCF_ERR_NOMEM;
    }
    ancf_free(fixed);
    if (st != ANCF_OK) {
        ancf_model_free(m);
        return st;
    }
    *out = m;
    return ANCF_OK;
}

void ancf_model_free(ancf_model *m)
{
    if (!m) return;
    ancf_free(m->conn);
    ancf_free(m->q0);
    ancf_free(m->refs);
    ancf_free(m->s_node);
    ancf_free(m->frame);
    ancf_free(m->rotated);
    ancf_free(m->eq);
    ancf_free(m->fext);
    ancf_free(m->torques);
    ancf_free(m);
}

void ancf_model_expand(const ancf_model *m, const double *u, double *q)
{
    for (int n = 0; n < m->n_nodes; n++) {
        const int *eq = m->eq + ANCF_NODE_DOFS * n;
        const double *q0 = m->q0 + ANCF_NODE_DOFS * n;
        double *qn = q + ANCF_NODE_DOFS * n;
        double d[4];
        for (int c = 0; c < 4; c++) d[c] = eq[c] >= 0 ? u[eq[c]] : 0.0;
        qn[0] = q0[0] + d[0];
        qn[1] = q0[1] + d[1];
        if (m->rotated[n]) {
            const double *fr = m->frame + 4 * n; /* slope = q0' + d_t t + d_n n */
            qn[2] = q0[2] + (fr[0] * d[2] + fr[2] * d[3]);
            qn[3] = q0[3] + (fr[1] * d[2] + fr[3] * d[3]);
        } else {
            qn[2] = q0[2] + d[2];
            qn[3] = q0[3] + d[3];
        }
    }
}
