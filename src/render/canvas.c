/* Recording of 2-D primitives as triangles (with joins, dashes, arrows) and text quads. */
#include "render/canvas.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double k_pi = 3.14159265358979323846;

void cv_reset(rd_canvas *c, int w, int h, rd_color bg)
{
    c->n = 0;
    c->ncmd = 0;
    c->width = w;
    c->height = h;
    c->background = bg;
    c->failed = 0;
}

void cv_free(rd_canvas *c)
{
    free(c->v);
    free(c->cmd);
    c->v = NULL;
    c->cmd = NULL;
    c->n = c->cap = c->ncmd = c->capcmd = 0;
}

/* Room for k more vertices of program `text`; NULL (and c->failed) when out of memory. */
static rd_vertex *push(rd_canvas *c, size_t k, int text)
{
    if (c->failed) return NULL;
    if (c->n + k > c->cap) {
        size_t cap = c->cap ? 2 * c->cap : 4096;
        while (cap < c->n + k) cap *= 2;
        rd_vertex *v = realloc(c->v, cap * sizeof *v);
        if (!v) {
            c->failed = 1;
            return NULL;
        }
        c->v = v;
        c->cap = cap;
    }
    if (c->ncmd == 0 || c->cmd[c->ncmd - 1].text != text) {
        if (c->ncmd == c->capcmd) {
            const size_t cap = c->capcmd ? 2 * c->capcmd : 64;
            rd_draw_cmd *d = realloc(c->cmd, cap * sizeof *d);
            if (!d) {
                c->failed = 1;
                return NULL;
            }
            c->cmd = d;
            c->capcmd = cap;
        }
        c->cmd[c->ncmd].text = text;
        c->cmd[c->ncmd].first = c->n;
        c->cmd[c->ncmd].count = 0;
        c->ncmd++;
    }
    rd_vertex *v = c->v + c->n;
    c->n += k;
    c->cmd[c->ncmd - 1].count += k;
    return v;
}

static void setv(rd_vertex *v, double x, double y, double a, double b, rd_color col)
{
    v->x = (float)x;
    v->y = (float)y;
    v->a = (float)a;
    v->b = (float)b;
    v->rgba[0] = col.r;
    v->rgba[1] = col.g;
    v->rgba[2] = col.b;
    v->rgba[3] = col.a;
}

void cv_triangle(rd_canvas *c, double x0, double y0, double x1, double y1, double x2, double y2, rd_color col)
{
    rd_vertex *v = push(c, 3, 0);
    if (!v) return;
    setv(&v[0], x0, y0, 0, -1, col);
    setv(&v[1], x1, y1, 0, -1, col);
    setv(&v[2], x2, y2, 0, -1, col);
}

void cv_triangle_map(rd_canvas *c, const double xy[6], const double t[3], int map)
{
    rd_vertex *v = push(c, 3, 0);
    if (!v) return;
    const rd_color white = {255, 255, 255, 255};
    for (int i = 0; i < 3; i++) {
        const double ti = t[i] < 0 ? 0 : t[i] > 1 ? 1 : t[i];
        setv(&v[i], xy[2 * i], xy[2 * i + 1], ti, map, white);
    }
}

static void quad(rd_canvas *c, const double p[8], rd_color col)
{
    cv_triangle(c, p[0], p[1], p[2], p[3], p[4], p[5], col);
    cv_triangle(c, p[0], p[1], p[4], p[5], p[6], p[7], col);
}

void cv_rect(rd_canvas *c, double x, double y, double w, double h, rd_color col)
{
    const double p[8] = {x, y, x + w, y, x + w, y + h, x, y + h};
    quad(c, p, col);
}

void cv_rect_outline(rd_canvas *c, double x, double y, double w, double h, double lw, rd_color col)
{
    cv_rect(c, x, y, w, lw, col);
    cv_rect(c, x, y + h - lw, w, lw, col);
    cv_rect(c, x, y + lw, lw, h - 2 * lw, col);
    cv_rect(c, x + w - lw, y + lw, lw, h - 2 * lw, col);
}

void cv_line(rd_canvas *c, double x0, double y0, double x1, double y1, double width, rd_color col)
{
    double dx = x1 - x0, dy = y1 - y0;
    const double len = hypot(dx, dy);
    if (!(len > 0)) return;
    const double nx = -dy / len * 0.5 * width, ny = dx / len * 0.5 * width;
    const double p[8] = {x0 + nx, y0 + ny, x1 + nx, y1 + ny, x1 - nx, y1 - ny, x0 - nx, y0 - ny};
    quad(c, p, col);
}

/* Unit normal (-dy, dx) of the segment a -> b. */
static void seg_normal(const double *a, const double *b, double n[2])
{
    const double dx = b[0] - a[0], dy = b[1] - a[1], l = hypot(dx, dy);
    n[0] = -dy / l;
    n[1] = dx / l;
}

void cv_polyline(rd_canvas *c, const double *xy_in, int n_in, double width, rd_color col, int closed)
{
    if (n_in < 2) return;
    /* Drop repeated points (zero-length segments have no direction). */
    double *xy = malloc(2 * (size_t)(n_in + 1) * sizeof *xy);
    if (!xy) {
        c->failed = 1;
        return;
    }
    int n = 0;
    for (int i = 0; i < n_in; i++) {
        if (n > 0 && hypot(xy_in[2 * i] - xy[2 * n - 2], xy_in[2 * i + 1] - xy[2 * n - 1]) < 1e-6) continue;
        xy[2 * n] = xy_in[2 * i];
        xy[2 * n + 1] = xy_in[2 * i + 1];
        n++;
    }
    if (closed && n > 2 && hypot(xy[0] - xy[2 * n - 2], xy[1] - xy[2 * n - 1]) < 1e-6) n--;
    if (n < 2) {
        free(xy);
        return;
    }
    const double hw = 0.5 * width;
    const int nseg = closed ? n : n - 1;
    for (int s = 0; s < nseg; s++) {
        const double *a = &xy[2 * s], *b = &xy[2 * ((s + 1) % n)];
        double nrm[2];
        seg_normal(a, b, nrm);
        double off[2][2]; /* offset vectors at a and at b */
        for (int end = 0; end < 2; end++) {
            const int i = end ? (s + 1) % n : s;
            const int has_other = closed || (end ? i < n - 1 : i > 0);
            off[end][0] = nrm[0] * hw;
            off[end][1] = nrm[1] * hw;
            if (!has_other) continue;
            const double *o = end ? &xy[2 * ((i + 1) % n)] : &xy[2 * ((i - 1 + n) % n)];
            double n2[2];
            if (end)
                seg_normal(b, o, n2);
            else
                seg_normal(o, a, n2);
            double m[2] = {nrm[0] + n2[0], nrm[1] + n2[1]};
            const double ml = hypot(m[0], m[1]);
            if (ml < 1e-9) continue;
            m[0] /= ml;
            m[1] /= ml;
            const double d = m[0] * nrm[0] + m[1] * nrm[1];
            if (d > 0.5) { /* mitre up to 2x the half width */
                off[end][0] = m[0] * hw / d;
                off[end][1] = m[1] * hw / d;
            } else if (end) { /* bevel: fill the wedge at the joint once */
                const double *p = b;
                cv_triangle(c, p[0], p[1], p[0] + nrm[0] * hw, p[1] + nrm[1] * hw, p[0] + n2[0] * hw,
                            p[1] + n2[1] * hw, col);
                cv_triangle(c, p[0], p[1], p[0] - nrm[0] * hw, p[1] - nrm[1] * hw, p[0] - n2[0] * hw,
                            p[1] - n2[1] * hw, col);
            }
        }
        const double q[8] = {a[0] + off[0][0], a[1] + off[0][1], b[0] + off[1][0], b[1] + off[1][1],
                             b[0] - off[1][0], b[1] - off[1][1], a[0] - off[0][0], a[1] - off[0][1]};
        quad(c, q, col);
    }
    free(xy);
}

void cv_polyline_dashed(rd_canvas *c, const double *xy, int n, double width, rd_color col, double dash, double gap)
{
    if (n < 2 || !(dash > 0) || !(gap >= 0)) return;
    double *piece = malloc(2 * (size_t)(n + 2) * sizeof *piece);
    if (!piece) {
        c->failed = 1;
        return;
    }
    int on = 1, np = 0;
    double left = dash; /* length left in the current dash or gap */
    piece[np++] = xy[0];
    piece[np++] = xy[1];
    for (int i = 0; i + 1 < n; i++) {
        double ax = xy[2 * i], ay = xy[2 * i + 1];
        const double bx = xy[2 * i + 2], by = xy[2 * i + 3];
        double seg = hypot(bx - ax, by - ay);
        while (seg > left) {
            const double f = left / seg;
            ax += f * (bx - ax);
            ay += f * (by - ay);
            seg -= left;
            if (on) {
                piece[np++] = ax;
                piece[np++] = ay;
                cv_polyline(c, piece, np / 2, width, col, 0);
                np = 0;
            } else {
                np = 0;
                piece[np++] = ax;
                piece[np++] = ay;
            }
            on = !on;
            left = on ? dash : gap;
        }
        left -= seg;
        if (on) {
            piece[np++] = bx;
            piece[np++] = by;
        }
    }
    if (on && np >= 4) cv_polyline(c, piece, np / 2, width, col, 0);
    free(piece);
}

static int circle_segments(double r)
{
    int k = (int)ceil(2 * k_pi * r / 3.0);
    return k < 12 ? 12 : k > 128 ? 128 : k;
}

void cv_disc(rd_canvas *c, double cx, double cy, double r, rd_color col)
{
    const int k = circle_segments(r);
    for (int i = 0; i < k; i++) {
        const double a0 = 2 * k_pi * i / k, a1 = 2 * k_pi * (i + 1) / k;
        cv_triangle(c, cx, cy, cx + r * cos(a0), cy + r * sin(a0), cx + r * cos(a1), cy + r * sin(a1), col);
    }
}

void cv_circle(rd_canvas *c, double cx, double cy, double r, double width, rd_color col)
{
    const int k = circle_segments(r);
    double xy[2 * 128];
    for (int i = 0; i < k; i++) {
        xy[2 * i] = cx + r * cos(2 * k_pi * i / k);
        xy[2 * i + 1] = cy + r * sin(2 * k_pi * i / k);
    }
    cv_polyline(c, xy, k, width, col, 1);
}

void cv_arrow(rd_canvas *c, double x0, double y0, double x1, double y1, double w, double hl, rd_color col)
{
    const double dx = x1 - x0, dy = y1 - y0, len = hypot(dx, dy);
    if (!(len > 0)) return;
    const double ux = dx / len, uy = dy / len;
    if (hl > len) hl = len;
    const double hw = 0.45 * hl;
    const double bx = x1 - ux * hl, by = y1 - uy * hl;
    cv_line(c, x0, y0, bx + ux * 0.5, by + uy * 0.5, w, col);
    cv_triangle(c, x1, y1, bx - uy * hw, by + ux * hw, bx + uy * hw, by - ux * hw, col);
}

double cv_text_width(rd_canvas *c, const char *s, int size) { return rd_font_width(c->font, s, size); }

double cv_text(rd_canvas *c, double x, double y, const char *s, int size, rd_color col, int halign, int valign,
               int rotate)
{
    const double w = rd_font_width(c->font, s, size);
    int ascent, descent;
    rd_font_metrics(c->font, size, &ascent, &descent);
    /* local frame: along the text (lx) and down (ly), origin at the pen's start on the baseline */
    double ox = halign == RD_LEFT ? 0 : halign == RD_CENTER ? -0.5 * w : -w;
    double oy = valign == RD_TOP ? ascent : valign == RD_MIDDLE ? 0.365 * size : valign == RD_BOTTOM ? -descent : 0;
    const double ax = floor(x + 0.5), ay = floor(y + 0.5);
    const double bx = floor(ox + 0.5), by = floor(oy + 0.5);
    long pen = 0;
    unsigned prev = 0;
    while (*s) {
        const rd_glyph *g = rd_font_glyph(c->font, rd_utf8_next(&s), size);
        if (!g) { /* atlas full: fail the frame rather than drop text silently */
            c->failed = 1;
            return w;
        }
        pen += rd_font_kerning(c->font, prev, g->index, size);
        prev = g->index;
        if (g->w > 0 && g->h > 0) {
            const double lx0 = bx + (double)((pen + 32) >> 6) + g->left, ly0 = by - g->top;
            const double lx1 = lx0 + g->w, ly1 = ly0 + g->h;
            double px[4], py[4];
            const double lx[4] = {lx0, lx1, lx1, lx0}, ly[4] = {ly0, ly0, ly1, ly1};
            for (int k = 0; k < 4; k++) {
                px[k] = rotate ? ax + ly[k] : ax + lx[k];
                py[k] = rotate ? ay - lx[k] : ay + ly[k];
            }
            const double u[4] = {g->x, g->x + g->w, g->x + g->w, g->x}, v[4] = {g->y, g->y, g->y + g->h, g->y + g->h};
            rd_vertex *vx = push(c, 6, 1);
            if (!vx) return w;
            static const int order[6] = {0, 1, 2, 0, 2, 3};
            for (int k = 0; k < 6; k++) setv(&vx[k], px[order[k]], py[order[k]], u[order[k]], v[order[k]], col);
        }
        pen += g->advance;
    }
    return w;
}

double cv_text_boxed(rd_canvas *c, double x, double y, const char *s, int size, rd_color col, rd_color bg,
                     double pad, int halign, int valign)
{
    const double w = rd_font_width(c->font, s, size);
    int ascent, descent;
    rd_font_metrics(c->font, size, &ascent, &descent);
    const double x0 = halign == RD_LEFT ? x : halign == RD_CENTER ? x - 0.5 * w : x - w;
    const double base = valign == RD_TOP ? y + ascent : valign == RD_MIDDLE ? y + 0.365 * size
                        : valign == RD_BOTTOM ? y - descent : y;
    /* the box spans the digits' and capitals' height plus the descender */
    cv_rect(c, x0 - pad, base - 0.76 * size - pad, w + 2 * pad, 0.76 * size + 0.24 * size + 2 * pad, bg);
    return cv_text(c, x, y, s, size, col, halign, valign, 0);
}
