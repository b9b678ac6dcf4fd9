/* Beam views: sampled centrelines drawn as ribbons coloured by a field, ghosted reference,
   supports and loads, equal-aspect axes in metres, colour bar, legend or tags, title. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fem/shape.h"
#include "render/colormap.h"
#include "render/legend.h"
#include "render/render_internal.h"

static const double k_pi = 3.14159265358979323846;

void rd_beam_view_defaults(rd_beam_view *v)
{
    memset(v, 0, sizeof *v);
    v->field = RD_FIELD_NONE;
    v->map = RD_MAP_AUTO;
    v->ghost_reference = 1;
    v->show_supports = 1;
    v->show_loads = 1;
    v->min_width_px = 6;
}

/* One sampled point of a centreline: position, unit normal (left of the tangent), value. */
typedef struct {
    double x, y, nx, ny, v;
} bpt;

static int samples_per_element(const rd_beam_view *v, const ancf_model *m)
{
    if (v->samples_per_element > 0) return v->samples_per_element;
    /* about 512 segments along the beam (a few pixels each), at least 2 per element:
       thinner triangles only cost time in the rasteriser */
    int k = (512 + m->n_elements - 1) / m->n_elements;
    return k < 2 ? 2 : k > 256 ? 256 : k;
}

/* Samples configuration q of model m: n_elements * (k + 1) points, element by element (both
   ends of every element, so fields that jump at nodes show the jump). 0 on a non-finite
   coordinate. */
static int sample_config(const ancf_model *m, const double *q, rd_field f, int k, bpt *out)
{
    for (int e = 0; e < m->n_elements; e++) {
        double qe[8];
        ancf_model_gather(m, e, q, qe);
        const double L = m->refs[e].L;
        for (int j = 0; j <= k; j++) {
            const double x = L * j / k;
            double r[2], rp[2];
            ancf_shape_eval(L, x, qe, r, rp, NULL);
            const double len = hypot(rp[0], rp[1]);
            bpt *p = &out[e * (k + 1) + j];
            p->x = r[0];
            p->y = r[1];
            p->nx = len > 0 ? -rp[1] / len : 0;
            p->ny = len > 0 ? rp[0] / len : 0;
            p->v = 0;
            if (f != RD_FIELD_NONE) {
                ancf_sample s;
                ancf_sample_element(m, q, e, x, &s);
                p->v = rd_field_value(f, &s);
            }
            if (!isfinite(p->x) || !isfinite(p->y) || !isfinite(p->v)) return 0;
        }
    }
    return 1;
}

/* Section height used for the ribbon: the geometric height, or the equivalent rectangle's
   sqrt(12 EI / EA). */
static double section_height(const ancf_model *m)
{
    const ancf_section_def *s = &m->def.section;
    if (s->geometric && s->height > 0) return s->height;
    if (s->EA > 0 && s->EI > 0) return sqrt(12 * s->EI / s->EA);
    return 0;
}

static double field_at(const ancf_model *m, const double *q, rd_field f, int e, double x)
{
    ancf_sample s;
    ancf_sample_element(m, q, e, x, &s);
    return rd_field_value(f, &s);
}

/* Golden-section search for the extreme of sign * field on [a, b] of element e. */
static double refine_extreme(const ancf_model *m, const double *q, rd_field f, int e, double a, double b, double sign)
{
    const double g = 0.5 * (sqrt(5.0) - 1);
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = sign * field_at(m, q, f, e, x1), f2 = sign * field_at(m, q, f, e, x2);
    for (int it = 0; it < 30; it++) {
        if (f1 > f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = sign * field_at(m, q, f, e, x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = sign * field_at(m, q, f, e, x2);
        }
    }
    /* the ends are candidates too (golden section never evaluates them) */
    const double fa = sign * field_at(m, q, f, e, a), fb = sign * field_at(m, q, f, e, b);
    return sign * fmax(fmax(f1, f2), fmax(fa, fb));
}

/* Range of the field over a sampled configuration: the samples' extremes, sharpened by a
   golden-section search around every interior local extreme that comes within 5 % of the
   range of the sampled extreme (an extreme between two samples is then not missed). */
static void field_range(const ancf_model *m, const double *q, rd_field f, const bpt *p, int k, double *lo,
                        double *hi)
{
    const int ne = m->n_elements;
    double a = INFINITY, b = -INFINITY;
    for (int i = 0; i < ne * (k + 1); i++) {
        a = fmin(a, p[i].v);
        b = fmax(b, p[i].v);
    }
    const double near = 0.05 * (b - a);
    double ra = a, rb = b;
    for (int e = 0; e < ne; e++) {
        const bpt *pe = &p[e * (k + 1)];
        const double L = m->refs[e].L;
        for (int j = 0; j <= k; j++) {
            /* a sample that is a local extreme among its neighbours in the element (the end
               samples have one): the true extreme lies within a sample interval of it */
            const int j0 = j > 0 ? j - 1 : 0, j1 = j < k ? j + 1 : k;
            const double v0 = pe[j0].v, v1 = pe[j].v, v2 = pe[j1].v;
            if (v1 >= v0 && v1 >= v2 && v1 >= b - near)
                rb = fmax(rb, refine_extreme(m, q, f, e, L * j0 / k, L * j1 / k, 1.0));
            if (v1 <= v0 && v1 <= v2 && v1 <= a + near)
                ra = fmin(ra, refine_extreme(m, q, f, e, L * j0 / k, L * j1 / k, -1.0));
        }
    }
    *lo = ra;
    *hi = rb;
}

void rd_beam_bounds(const rd_beam_view *v, double box[4])
{
    box[0] = box[1] = INFINITY;
    box[2] = box[3] = -INFINITY;
    for (int c = 0 - (v->ghost_reference ? 1 : 0); c < v->n_configs; c++) {
        const ancf_model *m = v->configs[c < 0 ? 0 : c].model;
        const double *q = c < 0 ? m->q0 : v->configs[c].q;
        const int k = samples_per_element(v, m);
        bpt *p = malloc((size_t)m->n_elements * (size_t)(k + 1) * sizeof *p);
        if (!p) continue;
        if (sample_config(m, q, RD_FIELD_NONE, k, p)) {
            const double hw = 0.5 * section_height(m);
            for (int i = 0; i < m->n_elements * (k + 1); i++) {
                box[0] = fmin(box[0], p[i].x - hw);
                box[1] = fmin(box[1], p[i].y - hw);
                box[2] = fmax(box[2], p[i].x + hw);
                box[3] = fmax(box[3], p[i].y + hw);
            }
        }
        free(p);
    }
}

void rd_beam_field_range(const rd_beam_view *v, double *min, double *max)
{
    *min = INFINITY;
    *max = -INFINITY;
    if (v->field == RD_FIELD_NONE) {
        *min = *max = 0;
        return;
    }
    for (int c = 0; c < v->n_configs; c++) {
        const ancf_model *m = v->configs[c].model;
        const int k = samples_per_element(v, m);
        bpt *p = malloc((size_t)m->n_elements * (size_t)(k + 1) * sizeof *p);
        if (!p) continue;
        if (sample_config(m, v->configs[c].q, v->field, k, p)) {
            double a, b;
            field_range(m, v->configs[c].q, v->field, p, k, &a, &b);
            *min = fmin(*min, a);
            *max = fmax(*max, b);
        }
        free(p);
    }
    if (!(*min <= *max)) *min = *max = 0;
}

int rd_field_is_signed(double lo, double hi)
{
    return lo < 0 && hi > 0 && fmin(-lo, hi) >= 0.01 * fmax(-lo, hi);
}

/* Colour bar limits and map for the data range [lo, hi]. */
static void bar_limits(const rd_beam_view *v, double lo, double hi, double *b0, double *b1, rd_map_kind *map)
{
    if (v->fixed_range && v->range[1] > v->range[0]) {
        lo = v->range[0];
        hi = v->range[1];
    }
    const double big = fmax(fabs(lo), fabs(hi));
    rd_map_kind k = v->map;
    /* Signed: both signs present, the smaller side at least 1 % of the larger (so that
       round-off or a tiny discretisation residue, like M at a free end, does not switch maps). */
    if (k == RD_MAP_AUTO) k = rd_field_is_signed(lo, hi) ? RD_MAP_DIVERGING : RD_MAP_SEQUENTIAL;
    if (!(hi - lo > 1e-12 * big) || big == 0) { /* constant field: a small band around it */
        const double d = big > 0 ? 0.05 * big : 1.0;
        lo -= d;
        hi += d;
        if (big == 0) k = RD_MAP_DIVERGING;
    }
    if (k == RD_MAP_DIVERGING && !(v->fixed_range && v->range[1] > v->range[0])) {
        const double a = fmax(fabs(lo), fabs(hi));
        lo = -a;
        hi = a;
    }
    *b0 = lo;
    *b1 = hi;
    *map = k;
}

static const char *formulation_name(const ancf_formulation_def *f, char *buf, size_t n)
{
    if (f->energy == ANCF_ENERGY_SVK) return "St. Venant-Kirchhoff";
    if (f->axial == ANCF_AXIAL_BIOT && f->bending == ANCF_BENDING_MATERIAL) return "proposed";
    if (f->axial == ANCF_AXIAL_GREEN && f->bending == ANCF_BENDING_GEOMETRIC) return "Berzeri-Shabana";
    snprintf(buf, n, "%s strain + %s curvature", f->axial == ANCF_AXIAL_BIOT ? "Biot" : "Green",
             f->bending == ANCF_BENDING_MATERIAL ? "material" : "geometric");
    return buf;
}

/* World -> pixel transform of the plot area. */
typedef struct {
    double s, cx, cy, pcx, pcy;
} xform;

static double px_x(const xform *t, double x) { return t->pcx + (x - t->cx) * t->s; }
static double px_y(const xform *t, double y) { return t->pcy - (y - t->cy) * t->s; }
static double map_x(double v, const void *ctx) { return px_x(ctx, v); }
static double map_y(double v, const void *ctx) { return px_y(ctx, v); }

typedef struct {
    const ancf_model *m;
    bpt *p;  /* n_elements * (k + 1) */
    int k;
    double hw; /* ribbon half width, world */
} sampled;

static void bbox_add(double b[4], double x, double y)
{
    b[0] = fmin(b[0], x);
    b[1] = fmin(b[1], y);
    b[2] = fmax(b[2], x);
    b[3] = fmax(b[3], y);
}

/* Draws a ribbon: flat colour (map < 0) or coloured by t = (v - b0) / (b1 - b0). */
static void draw_ribbon(rd_renderer *r, const xform *t, const sampled *sm, rd_color fill, rd_color edge, int map,
                        double b0, double b1, double edge_w)
{
    rd_canvas *c = &r->canvas;
    const int k = sm->k, ne = sm->m->n_elements;
    const double hw = sm->hw;
    for (int e = 0; e < ne; e++) {
        const bpt *p = &sm->p[e * (k + 1)];
        for (int j = 0; j < k; j++) {
            const bpt *a = &p[j], *b = &p[j + 1];
            const double xy[12] = {px_x(t, a->x + hw * a->nx), px_y(t, a->y + hw * a->ny),
                                   px_x(t, b->x + hw * b->nx), px_y(t, b->y + hw * b->ny),
                                   px_x(t, b->x - hw * b->nx), px_y(t, b->y - hw * b->ny),
                                   px_x(t, a->x - hw * a->nx), px_y(t, a->y - hw * a->ny)};
            if (map < 0) {
                cv_triangle(c, xy[0], xy[1], xy[2], xy[3], xy[4], xy[5], fill);
                cv_triangle(c, xy[0], xy[1], xy[4], xy[5], xy[6], xy[7], fill);
            } else {
                const double ta = (a->v - b0) / (b1 - b0), tb = (b->v - b0) / (b1 - b0);
                const double t1[3] = {ta, tb, tb}, t2[3] = {ta, tb, ta};
                const double tri1[6] = {xy[0], xy[1], xy[2], xy[3], xy[4], xy[5]};
                const double tri2[6] = {xy[0], xy[1], xy[4], xy[5], xy[6], xy[7]};
                cv_triangle_map(c, tri1, t1, map);
                cv_triangle_map(c, tri2, t2, map);
            }
        }
    }
    /* Outline: both edges along the whole beam, end caps for an open beam. */
    const int closed = sm->m->closed;
    double *xy = malloc(2 * (size_t)ne * (size_t)k * 2 * sizeof *xy + 4 * sizeof *xy);
    if (!xy) {
        c->failed = 1;
        return;
    }
    for (int side = -1; side <= 1; side += 2) {
        int n = 0;
        for (int e = 0; e < ne; e++)
            for (int j = (e == 0 ? 0 : 1); j <= k; j++) {
                if (closed && e == ne - 1 && j == k) continue;
                const bpt *a = &sm->p[e * (k + 1) + j];
                xy[2 * n] = px_x(t, a->x + side * hw * a->nx);
                xy[2 * n + 1] = px_y(t, a->y + side * hw * a->ny);
                n++;
            }
        cv_polyline(c, xy, n, edge_w, edge, closed);
    }
    if (!closed) {
        const bpt *a = &sm->p[0], *b = &sm->p[ne * (k + 1) - 1];
        cv_line(c, px_x(t, a->x + hw * a->nx), px_y(t, a->y + hw * a->ny), px_x(t, a->x - hw * a->nx),
                px_y(t, a->y - hw * a->ny), edge_w, edge);
        cv_line(c, px_x(t, b->x + hw * b->nx), px_y(t, b->y + hw * b->ny), px_x(t, b->x - hw * b->nx),
                px_y(t, b->y - hw * b->ny), edge_w, edge);
    }
    free(xy);
}

/* Position (world) and unit tangent of configuration q at a point; 0 if not on the beam. */
static int point_on(const ancf_model *m, const double *q, const ancf_at_def *at, double p[2], double tan[2])
{
    int e, node;
    double x;
    if (!ancf_model_locate(m, at, &e, &x, &node)) return 0;
    double qe[8], rp[2];
    ancf_model_gather(m, e, q, qe);
    ancf_shape_eval(m->refs[e].L, x, qe, p, rp, NULL);
    const double l = hypot(rp[0], rp[1]);
    tan[0] = l > 0 ? rp[0] / l : 1;
    tan[1] = l > 0 ? rp[1] / l : 0;
    return 1;
}

/* Hatched ground line from (x0, y0) to (x1, y1) (pixels) with hatches on the side (hx, hy). */
static void hatched_line(rd_canvas *c, double x0, double y0, double x1, double y1, double hx, double hy, double u)
{
    const double lw = 1.6 * u;
    cv_line(c, x0, y0, x1, y1, 2.2 * u, RD_INK);
    const double len = hypot(x1 - x0, y1 - y0);
    const int n = (int)fmax(3, floor(len / (7 * u)));
    const double dx = (x1 - x0) / len, dy = (y1 - y0) / len;
    const double hl = 9 * u;
    for (int i = 0; i <= n; i++) {
        const double f = (double)i / n;
        const double px = x0 + f * (x1 - x0), py = y0 + f * (y1 - y0);
        /* 45 degrees between the hatch side and the line direction */
        const double ex = (hx - dx) / sqrt(2.0), ey = (hy - dy) / sqrt(2.0);
        cv_line(c, px, py, px + hl * ex, py + hl * ey, lw, RD_INK);
    }
}

/* Support symbols (pixels): clamp = wall with hatching, pin = triangle on hatched ground,
   roller = triangle with a gap, slope-only fixes = small square. */
static void draw_support(rd_renderer *r, const xform *t, const ancf_model *m, const double *q,
                         const ancf_support_def *sd, double ribbon_px)
{
    rd_canvas *c = &r->canvas;
    const double u = rd_unit(r);
    double p[2], tan[2];
    if (!point_on(m, q, &sd->at, p, tan)) return;
    const double X = px_x(t, p[0]), Y = px_y(t, p[1]);
    const double tx = tan[0], ty = -tan[1]; /* pixel tangent */
    unsigned mask = 0;
    if (sd->type == ANCF_SUPPORT_CLAMPED) mask = 15;
    else if (sd->type == ANCF_SUPPORT_PINNED) mask = ANCF_FIX_X | ANCF_FIX_Y;
    else mask = sd->fix_mask;
    const int pos = (mask & ANCF_FIX_X ? 1 : 0) + (mask & ANCF_FIX_Y ? 2 : 0);
    const int slope = (mask & (ANCF_FIX_SLOPE_X | ANCF_FIX_SLOPE_Y)) != 0;
    if (pos == 3 && slope) {
        int e, node;
        double x;
        ancf_model_locate(m, &sd->at, &e, &x, &node);
        const double half = fmax(20 * u, 1.3 * ribbon_px);
        const double nx = -ty, ny = tx;
        if (!m->closed && (node == 0 || node == m->n_nodes - 1)) {
            /* at an end: the wall across the tangent, hatching away from the beam */
            const double ox = node ? tx : -tx, oy = node ? ty : -ty;
            hatched_line(c, X + half * nx, Y + half * ny, X - half * nx, Y - half * ny, ox, oy, u);
        } else {
            /* inside the beam (or on a ring): a wall along the beam on its outer side */
            double gx = 0, gy = 0; /* centre of the configuration, pixels */
            for (int i = 0; i < m->n_nodes; i++) {
                gx += px_x(t, q[ANCF_NODE_DOFS * i]);
                gy += px_y(t, q[ANCF_NODE_DOFS * i + 1]);
            }
            gx /= m->n_nodes;
            gy /= m->n_nodes;
            double side = (X - gx) * nx + (Y - gy) * ny;
            side = side < 0 ? -1 : 1;
            const double ox = side * nx, oy = side * ny, d = 0.5 * ribbon_px + 1.5 * u;
            const double wx = X + ox * d, wy = Y + oy * d;
            hatched_line(c, wx + half * tx, wy + half * ty, wx - half * tx, wy - half * ty, ox, oy, u);
        }
        return;
    }
    const double s = 11 * u;
    if (pos == 3 || pos == 1 || pos == 2) {
        /* triangle pointing at the node from below (pin) or from the fixed direction */
        double dx = 0, dy = 1; /* pixel direction from the node to the base: down */
        if (pos == 1) {
            dx = -1;
            dy = 0;
        }
        const double bx = X + dx * (1.7 * s), by = Y + dy * (1.7 * s);
        const double qx = -dy, qy = dx;
        cv_triangle(c, X, Y, bx + qx * s, by + qy * s, bx - qx * s, by - qy * s, RD_INK);
        cv_triangle(c, X + dx * 0.35 * s, Y + dy * 0.35 * s, bx + qx * 0.72 * s + dx * -0.15 * s,
                    by + qy * 0.72 * s + dy * -0.15 * s, bx - qx * 0.72 * s + dx * -0.15 * s,
                    by - qy * 0.72 * s + dy * -0.15 * s, rd_rgb(255, 255, 255));
        const double gap = pos == 3 ? 0 : 0.45 * s;
        const double gx = bx + dx * gap, gy = by + dy * gap;
        hatched_line(c, gx + qx * 1.4 * s, gy + qy * 1.4 * s, gx - qx * 1.4 * s, gy - qy * 1.4 * s, dx, dy, u);
        cv_disc(c, X, Y, 3.2 * u, rd_rgb(255, 255, 255));
        cv_circle(c, X, Y, 3.2 * u, 1.5 * u, RD_INK);
        return;
    }
    if (slope) {
        cv_rect(c, X - 5 * u, Y - 5 * u, 10 * u, 10 * u, RD_INK);
    }
}

/* Pixel extent of the symbols around the configuration (added to the framing). */
#define SYMBOL_PAD_PX 40.0
#define ARROW_PX 80.0

static const rd_color k_load_color = {200, 40, 30, 255};
static const rd_color k_label_bg = {255, 255, 255, 235}; /* behind labels that may cross shapes */

/* Force arrows and torque arcs of the last configuration, gravity in the corner. */
static void draw_loads(rd_renderer *r, const xform *t, const rd_config *cf, double ribbon_px, const double area[4])
{
    rd_canvas *c = &r->canvas;
    const double u = rd_unit(r);
    const int fs = rd_font_px(r, 14);
    const ancf_model *m = cf->model;
    const double lf = cf->load_factor;
    for (int i = 0; i < m->def.n_loads; i++) {
        const ancf_load_def *ld = &m->def.loads[i];
        char lab[96], val[64];
        if (ld->type == ANCF_LOAD_GRAVITY) {
            const double g = hypot(ld->value[0], ld->value[1]) * lf;
            if (!(g > 0)) continue;
            const double dx = ld->value[0] / hypot(ld->value[0], ld->value[1]);
            const double dy = -ld->value[1] / hypot(ld->value[0], ld->value[1]);
            const double x0 = area[0] + 34 * u, y0 = area[1] + 34 * u, L = 24 * u;
            cv_arrow(c, x0 - dx * L, y0 - dy * L, x0 + dx * L, y0 + dy * L, 2.2 * u, 10 * u, k_load_color);
            snprintf(lab, sizeof lab, "g = %.3g m/s\xc2\xb2", g);
            cv_text(c, x0 + 30 * u, y0, lab, fs, k_load_color, RD_LEFT, RD_MIDDLE, 0);
            continue;
        }
        double p[2], tan[2];
        if (!point_on(m, cf->q, &ld->at, p, tan)) continue;
        const double X = px_x(t, p[0]), Y = px_y(t, p[1]);
        if (ld->type == ANCF_LOAD_FORCE) {
            const double fx = ld->value[0] * lf, fy = ld->value[1] * lf, F = hypot(fx, fy);
            if (!(F > 0)) continue;
            const double dx = fx / F, dy = -fy / F;
            const double gap = 0.5 * ribbon_px + 3 * u, L = ARROW_PX * u;
            const double tipx = X - dx * gap, tipy = Y - dy * gap;
            const double tailx = tipx - dx * L, taily = tipy - dy * L;
            cv_arrow(c, tailx, taily, tipx, tipy, 3.0 * u, 14 * u, k_load_color);
            rd_format_si(F, "N", val, sizeof val);
            snprintf(lab, sizeof lab, "F = %s", val);
            const int ha = -dx > 0.4 ? RD_LEFT : -dx < -0.4 ? RD_RIGHT : RD_CENTER;
            const int va = -dy > 0.4 ? RD_TOP : -dy < -0.4 ? RD_BOTTOM : RD_MIDDLE;
            cv_text_boxed(c, tailx - dx * 7 * u, taily - dy * 7 * u, lab, fs, k_load_color, k_label_bg, 2 * u, ha, va);
        } else if (ld->type == ANCF_LOAD_TORQUE) {
            const double M = ld->value[0] * lf;
            if (!(M != 0)) continue;
            const double R = fmax(22 * u, 0.5 * ribbon_px + 10 * u);
            const int n = 48;
            double xy[2 * 49];
            /* 270 degrees; counter-clockwise on screen (= in the world) for M > 0 */
            const double sgn = M > 0 ? -1 : 1, a0 = M > 0 ? 0.75 * k_pi : 0.25 * k_pi;
            for (int j = 0; j <= n; j++) {
                const double a = a0 + sgn * 1.5 * k_pi * j / n;
                xy[2 * j] = X + R * cos(a);
                xy[2 * j + 1] = Y + R * sin(a);
            }
            cv_polyline(c, xy, n - 3, 2.6 * u, k_load_color, 0);
            cv_arrow(c, xy[2 * (n - 4)], xy[2 * (n - 4) + 1], xy[2 * n], xy[2 * n + 1], 2.6 * u, 12 * u,
                     k_load_color);
            rd_format_si(fabs(M), "N m", val, sizeof val);
            snprintf(lab, sizeof lab, "M = %s%s", M < 0 ? "\xe2\x88\x92" : "", val);
            cv_text_boxed(c, X + R + 6 * u, Y - R, lab, fs, k_load_color, k_label_bg, 2 * u, RD_LEFT, RD_BOTTOM);
        }
    }
}

/* Colour bar block at the right: width it needs (pixels), and drawing. */
typedef struct {
    rd_ticks ticks;
    char title[96];
    double width;
} colour_bar;

static void bar_prepare(rd_renderer *r, const rd_beam_view *v, double b0, double b1, double bar_h, colour_bar *cb)
{
    const double u = rd_unit(r);
    const int fs = rd_font_px(r, 14), fst = rd_font_px(r, 15);
    int target = (int)(bar_h / (55 * u));
    rd_ticks_linear(b0, b1, target < 3 ? 3 : target, &cb->ticks);
    rd_axis_label(rd_field_name(v->field), rd_field_unit(v->field), cb->ticks.exponent, cb->title, sizeof cb->title);
    double lw = 0;
    for (int i = 0; i < cb->ticks.n; i++) {
        char lab[64];
        rd_tick_label(&cb->ticks, cb->ticks.v[i], lab, sizeof lab);
        lw = fmax(lw, cv_text_width(&r->canvas, lab, fs));
    }
    const double bar_w = 20 * u;
    cb->width = 26 * u + fmax(bar_w + 10 * u + lw, cv_text_width(&r->canvas, cb->title, fst)) + 16 * u;
}

static double bar_map(double v, const void *ctx)
{
    const double *b = ctx; /* b0, b1, y_bottom, y_top */
    return b[2] + (v - b[0]) / (b[1] - b[0]) * (b[3] - b[2]);
}

static void bar_draw(rd_renderer *r, const colour_bar *cb, double x, double y0, double y1, double b0, double b1,
                     int map)
{
    rd_canvas *c = &r->canvas;
    const double u = rd_unit(r);
    const int fst = rd_font_px(r, 15);
    const double w = 20 * u;
    const double xy1[6] = {x, y1, x + w, y1, x + w, y0}, t1[3] = {0, 0, 1};
    const double xy2[6] = {x, y1, x + w, y0, x, y0}, t2[3] = {0, 1, 1};
    cv_triangle_map(c, xy1, t1, map);
    cv_triangle_map(c, xy2, t2, map);
    cv_rect_outline(c, x, y0, w, y1 - y0, fmax(1.0, u), RD_INK);
    const double rect[4] = {x, y0, x + w, y1};
    const double ctx[4] = {b0, b1, y1, y0};
    rd_draw_axis(r, rect, 2, &cb->ticks, bar_map, ctx, 0);
    cv_text(c, x, y0 - 16 * u, cb->title, fst, RD_INK, RD_LEFT, RD_BOTTOM, 0);
}

ancf_status rd_draw_beam(rd_renderer *r, const rd_beam_view *v, rd_beam_info *info, char *err, size_t errlen)
{
    if (!v || v->n_configs < 1 || !v->configs) {
        snprintf(err, errlen, "nothing to draw: no configuration");
        return ANCF_ERR_INVALID;
    }
    if (v->field < 0 || v->field >= RD_FIELD_COUNT) {
        snprintf(err, errlen, "unknown field");
        return ANCF_ERR_INVALID;
    }
    const int nc = v->n_configs;
    const int ghost = v->ghost_reference ? 1 : 0;
    sampled *sm = calloc((size_t)(nc + 1), sizeof *sm);
    if (!sm) {
        snprintf(err, errlen, "out of memory");
        return ANCF_ERR_NOMEM;
    }
    ancf_status st = ANCF_OK;
    double lo = INFINITY, hi = -INFINITY;
    double bb[4] = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    /* sm[0] is the reference (when ghosted), sm[1..nc] the configurations */
    for (int i = 1 - ghost; i <= nc; i++) {
        const rd_config *cf = &v->configs[i == 0 ? 0 : i - 1];
        const ancf_model *m = cf->model;
        sm[i].m = m;
        sm[i].k = samples_per_element(v, m);
        sm[i].p = malloc((size_t)m->n_elements * (size_t)(sm[i].k + 1) * sizeof *sm[i].p);
        if (!sm[i].p) {
            snprintf(err, errlen, "out of memory");
            st = ANCF_ERR_NOMEM;
            goto done;
        }
        if (!sample_config(m, i == 0 ? m->q0 : cf->q, i == 0 ? RD_FIELD_NONE : v->field, sm[i].k, sm[i].p)) {
            snprintf(err, errlen, "configuration %d has non-finite coordinates or field values", i);
            st = ANCF_ERR_INVALID;
            goto done;
        }
        const double h = section_height(m);
        sm[i].hw = 0.5 * h;
        for (int j = 0; j < m->n_elements * (sm[i].k + 1); j++) bbox_add(bb, sm[i].p[j].x, sm[i].p[j].y);
        if (i > 0 && v->field != RD_FIELD_NONE) {
            double a, b;
            field_range(m, cf->q, v->field, sm[i].p, sm[i].k, &a, &b);
            lo = fmin(lo, a);
            hi = fmax(hi, b);
        }
    }
    if (!(lo <= hi)) lo = hi = 0;
    double b0 = 0, b1 = 1;
    rd_map_kind mk = RD_MAP_SEQUENTIAL;
    if (v->field != RD_FIELD_NONE) bar_limits(v, lo, hi, &b0, &b1, &mk);

    rd_begin(r);
    rd_canvas *c = &r->canvas;
    const double u = rd_unit(r);
    const int W = r->width, H = r->height;
    const int fs_title = rd_font_px(r, 22), fs_sub = rd_font_px(r, 15), fs_lab = rd_font_px(r, 16);

    /* Page layout. */
    const double top = 14 * u + 1.25 * fs_title + 1.3 * fs_sub + 14 * u;
    const double bottom = 14 * u + 1.3 * rd_font_px(r, 14) + 1.3 * fs_lab + 14 * u;
    double left = 0;
    colour_bar cb;
    memset(&cb, 0, sizeof cb);
    double right = 24 * u;
    const double bar_h_guess = H - top - bottom - 40 * u;
    if (v->field != RD_FIELD_NONE) {
        bar_prepare(r, v, b0, b1, bar_h_guess, &cb);
        right = cb.width;
    }
    /* The left margin holds y tick labels: estimate from the widest plausible label. */
    left = 22 * u + 1.3 * fs_lab + cv_text_width(c, "\xe2\x88\x92" "0.00", rd_font_px(r, 14)) + 12 * u;
    const double area[4] = {left, top, W - right, H - bottom};
    const double aw = area[2] - area[0], ah = area[3] - area[1];
    if (!(aw > 40 && ah > 40)) {
        snprintf(err, errlen, "image too small for the layout");
        st = ANCF_ERR_INVALID;
        goto done;
    }

    /* Framing: equal aspect, the shapes' box plus room (in pixels) for ribbons and symbols. */
    double hw_max = 0;
    for (int i = 1 - ghost; i <= nc; i++) hw_max = fmax(hw_max, sm[i].hw);
    const rd_config *last = &v->configs[nc - 1];
    int has_force = 0;
    for (int i = 0; i < last->model->def.n_loads && v->show_loads; i++)
        if (last->model->def.loads[i].type == ANCF_LOAD_FORCE && (last->load_factor != 0 || v->fixed_box)) has_force = 1;
    if (v->fixed_box) {
        bbox_add(bb, v->box[0], v->box[1]);
        bbox_add(bb, v->box[2], v->box[3]);
    }
    xform t = {1, 0.5 * (bb[0] + bb[2]), 0.5 * (bb[1] + bb[3]), 0.5 * (area[0] + area[2]),
               0.5 * (area[1] + area[3])};
    /* Three passes: the scale from the shapes alone, then with the symbols' pixel room
       converted at the previous scale (it converges at once: the room is small). */
    for (int it = 0; it < 3; it++) {
        double fb[4];
        memcpy(fb, bb, sizeof fb);
        const double extra = it == 0 ? hw_max : fmax(hw_max, 0.5 * v->min_width_px * u / t.s) + SYMBOL_PAD_PX * u / t.s;
        fb[0] -= extra;
        fb[1] -= extra;
        fb[2] += extra;
        fb[3] += extra;
        for (int i = 0; it > 0 && has_force && i < last->model->def.n_loads; i++) {
            const ancf_load_def *ld = &last->model->def.loads[i];
            double p[2], tan[2];
            if (ld->type != ANCF_LOAD_FORCE || !point_on(last->model, last->q, &ld->at, p, tan)) continue;
            const double F = hypot(ld->value[0], ld->value[1]);
            if (!(F > 0)) continue;
            /* arrow, its label beyond the tail, and the gap at the tip */
            const double L = (ARROW_PX * u + 3.2 * rd_font_px(r, 14) + 12 * u) / t.s + extra;
            const double dx = ld->value[0] / F, dy = ld->value[1] / F;
            if (v->fixed_box) { /* the same room in every frame: the box widened against the force */
                if (dx > 0) fb[0] -= L * dx; else fb[2] -= L * dx;
                if (dy > 0) fb[1] -= L * dy; else fb[3] -= L * dy;
            } else {
                bbox_add(fb, p[0] - dx * L, p[1] - dy * L);
            }
        }
        const double bw = fmax(fb[2] - fb[0], 1e-9), bh = fmax(fb[3] - fb[1], 1e-9);
        t.s = fmin((aw - 8 * u) / bw, (ah - 8 * u) / bh);
        t.cx = 0.5 * (fb[0] + fb[2]);
        t.cy = 0.5 * (fb[1] + fb[3]);
    }
    const double view[4] = {t.cx - 0.5 * aw / t.s, t.cy - 0.5 * ah / t.s, t.cx + 0.5 * aw / t.s,
                            t.cy + 0.5 * ah / t.s};
    /* Ribbon width: the section to scale, at least min_width_px. */
    for (int i = 1 - ghost; i <= nc; i++) sm[i].hw = fmax(sm[i].hw, 0.5 * v->min_width_px * u / t.s);

    /* Axes (same tick step on both, since the aspect is equal). */
    rd_ticks tx, ty;
    const double step = fmax(rd_nice_step(view[0], view[2], (int)fmax(3, aw / (110 * u))),
                             rd_nice_step(view[1], view[3], (int)fmax(3, ah / (80 * u))));
    rd_ticks_step(view[0], view[2], step, &tx);
    rd_ticks_step(view[1], view[3], step, &ty);
    tx.exponent = ty.exponent = 0;
    const int dec = -(int)floor(log10(step) + 1e-9);
    tx.decimals = ty.decimals = dec > 0 ? dec : 0;
    const double rect[4] = {area[0], area[1], area[2], area[3]};
    const double ex = rd_draw_axis(r, rect, 0, &tx, map_x, &t, 1);
    const double ey = rd_draw_axis(r, rect, 1, &ty, map_y, &t, 1);
    cv_rect_outline(c, area[0], area[1], aw, ah, fmax(1.0, u), RD_INK);
    cv_text(c, 0.5 * (area[0] + area[2]), area[3] + ex + 4 * u, "x [m]", fs_lab, RD_INK, RD_CENTER, RD_TOP, 0);
    cv_text(c, area[0] - ey - 8 * u, 0.5 * (area[1] + area[3]), "y [m]", fs_lab, RD_INK, RD_CENTER, RD_BOTTOM, 1);

    /* Shapes. */
    const double edge_w = fmax(1.0, 1.2 * u);
    if (ghost) draw_ribbon(r, &t, &sm[0], rd_rgb(218, 218, 218), rd_rgb(165, 165, 165), -1, 0, 1, edge_w);
    for (int i = 1; i <= nc; i++) {
        if (v->field != RD_FIELD_NONE) {
            draw_ribbon(r, &t, &sm[i], RD_INK, rd_rgb(45, 45, 45), mk == RD_MAP_DIVERGING ? 1 : 0, b0, b1, edge_w);
        } else {
            unsigned char pc[3];
            rd_palette(nc > 1 ? i - 1 : 0, pc);
            const rd_color fill = rd_rgb(pc[0], pc[1], pc[2]);
            draw_ribbon(r, &t, &sm[i], fill, rd_rgb(pc[0] / 2, pc[1] / 2, pc[2] / 2), -1, 0, 1, edge_w);
        }
    }
    const double ribbon_px = 2 * sm[nc].hw * t.s;
    if (v->show_supports)
        for (int i = 0; i < last->model->def.n_supports; i++)
            draw_support(r, &t, last->model, last->q, &last->model->def.supports[i], ribbon_px);
    if (v->show_loads) draw_loads(r, &t, last, ribbon_px, area);

    /* Legend (flat shapes) or tags (coloured shapes) for labelled configurations. */
    int n_labels = 0;
    for (int i = 0; i < nc; i++) n_labels += v->configs[i].label != NULL;
    if (n_labels > 0) {
        if (v->field == RD_FIELD_NONE) {
            rd_legend_entry e[33];
            int ne = 0;
            if (ghost) e[ne++] = (rd_legend_entry){"reference", rd_rgb(200, 200, 200), 1, RD_LINE_SOLID, RD_MARK_NONE, 0};
            for (int i = 0; i < nc && ne < 33; i++) {
                if (!v->configs[i].label) continue;
                unsigned char pc[3];
                rd_palette(nc > 1 ? i : 0, pc);
                e[ne++] = (rd_legend_entry){v->configs[i].label, rd_rgb(pc[0], pc[1], pc[2]), 1, RD_LINE_SOLID,
                                            RD_MARK_NONE, 0};
            }
            /* points to avoid: every 4th sample of every shape */
            int np = 0;
            for (int i = 1 - ghost; i <= nc; i++) np += sm[i].m->n_elements * (sm[i].k + 1) / 4 + 1;
            double *pts = malloc(2 * (size_t)np * sizeof *pts);
            if (pts) {
                int q = 0;
                for (int i = 1 - ghost; i <= nc; i++)
                    for (int j = 0; j < sm[i].m->n_elements * (sm[i].k + 1) && q < np; j += 4) {
                        pts[2 * q] = px_x(&t, sm[i].p[j].x);
                        pts[2 * q + 1] = px_y(&t, sm[i].p[j].y);
                        q++;
                    }
                rd_legend(r, area, e, ne, NULL, 0, pts, q);
                free(pts);
            }
        } else {
            for (int i = 0; i < nc; i++) {
                if (!v->configs[i].label) continue;
                const sampled *s = &sm[i + 1];
                const bpt *p = &s->p[s->m->n_elements * (s->k + 1) - 1];
                cv_text_boxed(c, px_x(&t, p->x) + 0.5 * ribbon_px + 6 * u, px_y(&t, p->y), v->configs[i].label,
                              rd_font_px(r, 14), RD_INK, k_label_bg, 2 * u, RD_LEFT, RD_MIDDLE);
            }
        }
    }

    /* Colour bar. */
    if (v->field != RD_FIELD_NONE) {
        const double y0 = area[1] + 40 * u, y1 = area[3] - 6 * u;
        bar_prepare(r, v, b0, b1, y1 - y0, &cb);
        bar_draw(r, &cb, area[2] + 26 * u, y0, y1, b0, b1, mk == RD_MAP_DIVERGING ? 1 : 0);
    }

    /* Title and subtitle. */
    {
        const ancf_model *m = last->model;
        char title[256], sub[512], fb2[96];
        if (v->title)
            snprintf(title, sizeof title, "%s", v->title);
        else if (v->field != RD_FIELD_NONE)
            snprintf(title, sizeof title, "%s: %s", m->def.name, rd_field_title(v->field));
        else
            snprintf(title, sizeof title, "%s", m->def.name);
        if (v->subtitle) {
            snprintf(sub, sizeof sub, "%s", v->subtitle);
        } else {
            int n = snprintf(sub, sizeof sub, "%s, %d elements, load factor %.4g",
                             formulation_name(&m->def.formulation, fb2, sizeof fb2), m->n_elements, last->load_factor);
            if (v->field != RD_FIELD_NONE && n > 0 && (size_t)n < sizeof sub) {
                char a[64], b[64];
                rd_format_si(lo, rd_field_unit(v->field), a, sizeof a);
                rd_format_si(hi, rd_field_unit(v->field), b, sizeof b);
                snprintf(sub + n, sizeof sub - (size_t)n, "; %s from %s to %s", rd_field_name(v->field), a, b);
            }
        }
        cv_text(c, area[0], 14 * u, title, fs_title, RD_INK, RD_LEFT, RD_TOP, 0);
        cv_text(c, area[0], 14 * u + 1.25 * fs_title + 2 * u, sub, fs_sub, RD_GREY, RD_LEFT, RD_TOP, 0);
    }

    st = rd_submit(r, err, errlen);
    if (info) {
        info->data_min = lo;
        info->data_max = hi;
        info->bar_min = b0;
        info->bar_max = b1;
        info->map = mk;
        memcpy(info->view, view, sizeof view);
    }
done:
    for (int i = 0; i <= nc; i++) free(sm[i].p);
    free(sm);
    return st;
}
