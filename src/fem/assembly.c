/* Sparsity pattern, scatter map and numeric assembly of the reduced system; the element loop
   runs on a thread pool with each value summed in element order, so any thread count gives the
   serial result bit for bit. */
#include "fem/assembly.h"

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/thread_pool.h"
#include "fem/shape.h"

/* Element ranges per thread: more than one lets a thread that starts late take fewer; but
   at least RANGE_MIN elements in a range (each claim costs a shared-counter round trip). */
#define RANGES_PER_THREAD 4
#define RANGE_MIN 32

/* A contiguous element range [e0, e1), assembled by whichever thread claims it. A value or
   equation belongs to the range of its first contributor (in the serial order), which adds to
   it directly, in element order. Contributions of the range to values and equations of
   earlier ranges are deferred to the buffers here (in element order) and added after the
   parallel part, range by range, so every sum keeps the serial order. Only elements with
   elem_min < e0 ("mixed" elements: for a chain the first of the range, and the closing
   element of a ring) hold such entries. */
typedef struct {
    int e0, e1;
    int n_mixed;           /* mixed elements of the range, ascending ... */
    int *mixed;            /* ... their indices, */
    uint64_t *mixed_vmask; /* ... bit 8 i + j when entry (i, j) is added directly, */
    unsigned char *mixed_rmask; /* ... bit i when coordinate i is added directly */
    int cap_v, cap_r, n_v, n_r;
    int *vk;    /* deferred tangent contributions: index into values ... */
    double *vv; /* ... and value */
    int *ri;    /* deferred residual contributions: equation ... */
    double *rf; /* ... and force */
} asm_range;

struct ancf_assembly_work {
    int ne;                    /* elements */
    int *eptr, *elist;         /* equation c -> its elements elist[eptr[c] .. eptr[c+1]), ascending */
    int *elem_min;             /* n_elements: earliest first contributor of the element's entries */
    uint64_t *first_mask;      /* n_elements: bit 8 i + j when entry (i, j) is its value's first */
    unsigned char *first_rmask;/* n_elements: bit i when coordinate i is its equation's first */
    double *energy;            /* n_elements: element strain energies of the last call */
    int orphan_eqs;            /* equations no element touches (initialised serially) */
    ancf_thread_pool *pool;    /* NULL when serial */
    int n_ranges;              /* element ranges the threads claim one at a time */
    asm_range *ranges;
    void *range_mem;           /* mixed-element masks and deferred buffers of all ranges */
    /* arguments of the current call, read by the workers */
    const ancf_model *m;
    ancf_system *s;
    const double *q;
    double lambda;
    double *r, *rabs;
    int want_tangent;
};

/* Sorts a short array ascending (columns hold about a dozen rows). */
static void sort_short(int *a, int n)
{
    for (int i = 1; i < n; i++) {
        const int v = a[i];
        int j = i - 1;
        while (j >= 0 && a[j] > v) {
            a[j + 1] = a[j];
            j--;
        }
        a[j + 1] = v;
    }
}

/* 1 if eq[k] is valid and not repeated among eq[0..k-1]. */
static int new_eq(const int *eq, int k)
{
    if (eq[k] < 0) return 0;
    for (int k2 = 0; k2 < k; k2++)
        if (eq[k2] == eq[k]) return 0;
    return 1;
}

/* The pattern from the connectivity: equation -> elements (ascending), then per column the
   distinct rows of those elements, sorted; the scatter map through a row -> position table;
   with it, the first contributor of every value (first_mask, elem_min) and equation. */
static ancf_status build_pattern(const ancf_model *m, ancf_system *s, struct ancf_assembly_work *w)
{
    const int ne = m->n_elements, n = s->n;
    int *loc = ancf_malloc(((size_t)n + 1) * sizeof *loc);
    int *firstw = ancf_malloc(((size_t)n + 1) * sizeof *firstw);
    int *claim = ancf_malloc(((size_t)n + 1) * sizeof *claim);
    ancf_status st = ANCF_ERR_NOMEM;
    w->eptr = ancf_calloc((size_t)n + 1, sizeof *w->eptr);
    if (!loc || !firstw || !claim || !w->eptr) goto done;
    int *eptr = w->eptr;
    for (int e = 0; e < ne; e++)
        for (int k = 0; k < 8; k++)
            if (new_eq(s->elem_eq + 8 * e, k)) eptr[s->elem_eq[8 * e + k] + 1]++;
    for (int c = 0; c < n; c++) eptr[c + 1] += eptr[c];
    w->elist = ancf_malloc(((size_t)eptr[n] + 1) * sizeof *w->elist);
    if (!w->elist) goto done;
    int *elist = w->elist;
    for (int c = 0; c < n; c++) loc[c] = eptr[c]; /* fill position */
    for (int e = 0; e < ne; e++)
        for (int k = 0; k < 8; k++)
            if (new_eq(s->elem_eq + 8 * e, k)) elist[loc[s->elem_eq[8 * e + k]]++] = e;
    /* column counts: distinct rows over the elements of each column (loc marks the column) */
    for (int c = 0; c < n; c++) loc[c] = -1;
    size_t nnz = 0;
    for (int c = 0; c < n; c++) {
        for (int p = eptr[c]; p < eptr[c + 1]; p++) {
            const int *eq = s->elem_eq + 8 * elist[p];
            for (int k = 0; k < 8; k++)
                if (eq[k] >= 0 && loc[eq[k]] != c) {
                    loc[eq[k]] = c;
                    nnz++;
                }
        }
        if (nnz > INT_MAX) goto done;
        s->colptr[c + 1] = (int)nnz;
    }
    s->nnz = (int)nnz;
    s->rowind = ancf_malloc((nnz + 1) * sizeof *s->rowind);
    s->values = ancf_calloc(nnz + 1, sizeof *s->values);
    if (!s->rowind || !s->values) goto done;
    for (int c = 0; c < n; c++) loc[c] = -1;
    for (int c = 0; c < n; c++) {
        int pos = s->colptr[c];
        for (int p = eptr[c]; p < eptr[c + 1]; p++) {
            const int *eq = s->elem_eq + 8 * elist[p];
            for (int k = 0; k < 8; k++)
                if (eq[k] >= 0 && loc[eq[k]] != c) {
                    loc[eq[k]] = c;
                    s->rowind[pos++] = eq[k];
                }
        }
        sort_short(s->rowind + s->colptr[c], s->colptr[c + 1] - s->colptr[c]);
    }
    /* scatter: entry (i, j) of element e lies in column eq[j] at the position of row eq[i];
       fixed columns map to -1 */
    for (int e = 0; e < ne; e++) {
        w->elem_min[e] = e;
        const int *eq = s->elem_eq + 8 * e;
        for (int j = 0; j < 8; j++)
            if (eq[j] < 0)
                for (int i = 0; i < 8; i++) s->scatter[64 * e + 8 * i + j] = -1;
    }
    for (int c = 0; c < n; c++) {
        for (int k = s->colptr[c]; k < s->colptr[c + 1]; k++) {
            loc[s->rowind[k]] = k;
            firstw[s->rowind[k]] = -1;
        }
        for (int p = eptr[c]; p < eptr[c + 1]; p++) {
            const int e = elist[p];
            const int *eq = s->elem_eq + 8 * e;
            int lo = w->elem_min[e], rfirst = p == eptr[c];
            for (int j = 0; j < 8; j++) {
                if (eq[j] != c) continue;
                if (rfirst) { /* the first coordinate of equation c in its first element */
                    w->first_rmask[e] |= (unsigned char)(1u << j);
                    rfirst = 0;
                }
                for (int i = 0; i < 8; i++) {
                    const int row = eq[i], l = 8 * i + j;
                    if (row < 0) {
                        s->scatter[64 * e + l] = -1;
                        continue;
                    }
                    s->scatter[64 * e + l] = loc[row];
                    if (firstw[row] < 0) { /* first contributor of this value, serial order */
                        firstw[row] = e;
                        claim[row] = l;
                        w->first_mask[e] |= (uint64_t)1 << l;
                    } else if (firstw[row] == e && l < claim[row]) { /* repeated coordinate */
                        w->first_mask[e] &= ~((uint64_t)1 << claim[row]);
                        w->first_mask[e] |= (uint64_t)1 << l;
                        claim[row] = l;
                    }
                    if (firstw[row] < lo) lo = firstw[row];
                }
            }
            w->elem_min[e] = lo;
        }
        w->orphan_eqs += eptr[c + 1] == eptr[c];
    }
    st = ANCF_OK;
done:
    ancf_free(loc);
    ancf_free(firstw);
    ancf_free(claim);
    return st;
}

ancf_status ancf_system_init(const ancf_model *m, ancf_system *s)
{
    memset(s, 0, sizeof *s);
    const int ne = m->n_elements;
    s->n = m->neq;
    s->threads = 1;
    struct ancf_assembly_work *w = s->work = ancf_calloc(1, sizeof *s->work);
    s->elem_eq = ancf_malloc(((size_t)ne * 8 + 1) * sizeof *s->elem_eq);
    s->scatter = ancf_malloc(((size_t)ne * 64 + 1) * sizeof *s->scatter);
    s->colptr = ancf_calloc((size_t)s->n + 1, sizeof *s->colptr);
    if (w) {
        w->ne = ne;
        w->elem_min = ancf_malloc(((size_t)ne + 1) * sizeof *w->elem_min);
        w->first_mask = ancf_calloc((size_t)ne + 1, sizeof *w->first_mask);
        w->first_rmask = ancf_calloc((size_t)ne + 1, sizeof *w->first_rmask);
        w->energy = ancf_calloc((size_t)ne + 1, sizeof *w->energy);
    }
    if (!w || !s->elem_eq || !s->scatter || !s->colptr || !w->elem_min || !w->first_mask || !w->first_rmask ||
        !w->energy) {
        ancf_system_free(s);
        return ANCF_ERR_NOMEM;
    }
    for (int e = 0; e < ne; e++) {
        int *eq = s->elem_eq + 8 * e;
        for (int k = 0; k < 8; k++) eq[k] = m->eq[ANCF_NODE_DOFS * m->conn[e][k / 4] + k % 4];
    }
    const ancf_status st = build_pattern(m, s, w);
    if (st != ANCF_OK) {
        ancf_system_free(s);
        return st;
    }
    (void)ancf_system_set_threads(s, 0); /* on failure the system stays serial */
    return ANCF_OK;
}

/* Stops the pool and frees the ranges (the system becomes serial). */
static void drop_threads(ancf_system *s)
{
    struct ancf_assembly_work *w = s->work;
    s->threads = 1;
    if (!w) return;
    ancf_thread_pool_destroy(w->pool);
    ancf_free(w->ranges);
    ancf_free(w->range_mem);
    w->pool = NULL;
    w->n_ranges = 0;
    w->ranges = NULL;
    w->range_mem = NULL;
}

void ancf_system_free(ancf_system *s)
{
    struct ancf_assembly_work *w = s->work;
    if (w) {
        drop_threads(s);
        ancf_free(w->eptr);
        ancf_free(w->elist);
        ancf_free(w->elem_min);
        ancf_free(w->first_mask);
        ancf_free(w->first_rmask);
        ancf_free(w->energy);
        ancf_free(w);
    }
    ancf_free(s->colptr);
    ancf_free(s->rowind);
    ancf_free(s->values);
    ancf_free(s->elem_eq);
    ancf_free(s->scatter);
    memset(s, 0, sizeof *s);
}

int ancf_assembly_auto_threads(int n_elements)
{
    if (n_elements < ANCF_ASSEMBLY_PARALLEL_MIN) return 1;
    const int avail = ancf_threads_available();
    const int by_size = n_elements / (ANCF_ASSEMBLY_PARALLEL_MIN / 2);
    const int t = avail < by_size ? avail : by_size;
    return t > 1 ? t : 1;
}

int ancf_system_threads(const ancf_system *s) { return s->threads > 1 ? s->threads : 1; }

/* First element (in element order) adding to the value at (row, col): the first element of
   column col that has coordinate row. */
static int first_of_value(const ancf_system *s, const struct ancf_assembly_work *w, int row, int col)
{
    for (int p = w->eptr[col]; p < w->eptr[col + 1]; p++) {
        const int *eq = s->elem_eq + 8 * w->elist[p];
        for (int k = 0; k < 8; k++)
            if (eq[k] == row) return w->elist[p];
    }
    return INT_MAX; /* not reached for an entry of the pattern */
}

/* Direct-add masks of element e in a range starting at a; adds its deferred counts. */
static void mixed_masks(const ancf_system *s, const struct ancf_assembly_work *w, int e, int a, uint64_t *vmask,
                        unsigned char *rmask, int *cap_v, int *cap_r)
{
    const int *eq = s->elem_eq + 8 * e;
    *vmask = 0;
    *rmask = 0;
    for (int i = 0; i < 8; i++) {
        if (eq[i] < 0) continue;
        if (w->elist[w->eptr[eq[i]]] >= a) *rmask |= (unsigned char)(1u << i);
        else ++*cap_r;
        for (int j = 0; j < 8; j++) {
            if (eq[j] < 0) continue;
            if (first_of_value(s, w, eq[i], eq[j]) >= a) *vmask |= (uint64_t)1 << (8 * i + j);
            else ++*cap_v;
        }
    }
}

ancf_status ancf_system_set_threads(ancf_system *s, int n)
{
    if (n < 0 || !s->work) return ANCF_ERR_INVALID;
    struct ancf_assembly_work *w = s->work;
    const int ne = w->ne;
    int t = n == 0 ? ancf_assembly_auto_threads(ne) : n;
    if (t > ANCF_ASSEMBLY_MAX_THREADS) t = ANCF_ASSEMBLY_MAX_THREADS;
    if (t > ne) t = ne;
    if (t < 1) t = 1;
    if (t == ancf_system_threads(s) && (t == 1 || w->pool)) return ANCF_OK;
    drop_threads(s);
    if (t == 1) return ANCF_OK;
    /* contiguous ranges, RANGES_PER_THREAD per thread, claimed dynamically so a thread slow
       to start (a busy machine) costs little; count their mixed elements and what they defer */
    int nr = t * RANGES_PER_THREAD;
    if (ne / nr < RANGE_MIN) nr = ne / RANGE_MIN > t ? ne / RANGE_MIN : t;
    if (nr > ne) nr = ne;
    w->ranges = ancf_calloc((size_t)nr, sizeof *w->ranges);
    if (!w->ranges) return ANCF_ERR_NOMEM;
    w->n_ranges = nr;
    size_t n_mixed = 0, n_def = 0;
    for (int k = 0; k < nr; k++) {
        asm_range *rg = &w->ranges[k];
        rg->e0 = (int)((long long)ne * k / nr);
        rg->e1 = (int)((long long)ne * (k + 1) / nr);
        for (int e = rg->e0; e < rg->e1; e++)
            if (w->elem_min[e] < rg->e0) {
                uint64_t vm;
                unsigned char rm;
                rg->n_mixed++;
                mixed_masks(s, w, e, rg->e0, &vm, &rm, &rg->cap_v, &rg->cap_r);
            }
        n_mixed += (size_t)rg->n_mixed;
        n_def += (size_t)rg->cap_v + (size_t)rg->cap_r;
    }
    /* one block: 8-byte items first (masks, deferred values), then ints, then bytes */
    const size_t bytes = (n_mixed + n_def) * 8 + (n_mixed + n_def) * sizeof(int) + n_mixed + 8;
    w->range_mem = ancf_malloc(bytes);
    if (!w->range_mem) {
        drop_threads(s);
        return ANCF_ERR_NOMEM;
    }
    uint64_t *mp = w->range_mem;
    double *dp = (double *)(mp + n_mixed);
    int *ip = (int *)(dp + n_def);
    unsigned char *bp = (unsigned char *)(ip + n_mixed + n_def);
    for (int k = 0; k < nr; k++) {
        asm_range *rg = &w->ranges[k];
        rg->mixed_vmask = mp;
        mp += rg->n_mixed;
        rg->vv = dp;
        dp += rg->cap_v;
        rg->rf = dp;
        dp += rg->cap_r;
        rg->mixed = ip;
        ip += rg->n_mixed;
        rg->vk = ip;
        ip += rg->cap_v;
        rg->ri = ip;
        ip += rg->cap_r;
        rg->mixed_rmask = bp;
        bp += rg->n_mixed;
        int cv = 0, cr = 0, im = 0;
        for (int e = rg->e0; e < rg->e1; e++)
            if (w->elem_min[e] < rg->e0) {
                rg->mixed[im] = e;
                mixed_masks(s, w, e, rg->e0, &rg->mixed_vmask[im], &rg->mixed_rmask[im], &cv, &cr);
                im++;
            }
    }
    w->pool = ancf_thread_pool_create(t);
    if (!w->pool) {
        drop_threads(s);
        return ANCF_ERR_UNSUPPORTED;
    }
    s->threads = t;
    return ANCF_OK;
}

/* Expresses an element vector/matrix in the nodal bases: slope rows/columns of a rotated node
   are multiplied by its frame R = [t n]: f_loc = R^T f, K_loc = T^T K T. */
static void to_nodal_basis(const ancf_model *m, int e, double f[8], double *K)
{
    for (int k = 0; k < 2; k++) {
        const int node = m->conn[e][k];
        if (!m->rotated[node]) continue;
        const double *fr = m->frame + 4 * node;
        const int a = 4 * k + 2; /* slope rows a, a+1 */
        if (f) {
            const double fx = f[a], fy = f[a + 1];
            f[a] = fr[0] * fx + fr[1] * fy;
            f[a + 1] = fr[2] * fx + fr[3] * fy;
        }
        if (K) {
            for (int j = 0; j < 8; j++) { /* rows */
                const double kx = K[8 * a + j], ky = K[8 * (a + 1) + j];
                K[8 * a + j] = fr[0] * kx + fr[1] * ky;
                K[8 * (a + 1) + j] = fr[2] * kx + fr[3] * ky;
            }
            for (int i = 0; i < 8; i++) { /* columns */
                const double kx = K[8 * i + a], ky = K[8 * i + a + 1];
                K[8 * i + a] = fr[0] * kx + fr[1] * ky;
                K[8 * i + a + 1] = fr[2] * kx + fr[3] * ky;
            }
        }
    }
}

/* Torque load: work M theta, theta = atan2(r'_y, r'_x); with a = r', g = |a|^2:
   d theta/da = (-a_y, a_x)/g; d2 theta/da2 = [[2 a_x a_y, a_y^2 - a_x^2], [., -2 a_x a_y]]/g^2.
   Generalised force M S'^T dtheta/da; its tangent contribution -lambda M S'^T H S'. */
static void torque_terms(const ancf_model *m, const ancf_torque_load *t, const double *q, double fe[8], double Ke[64])
{
    double qe[8], dS[4], a[2];
    ancf_model_gather(m, t->elem, q, qe);
    ancf_shape(m->refs[t->elem].L, t->x, NULL, dS, NULL);
    ancf_shape_eval(m->refs[t->elem].L, t->x, qe, NULL, a, NULL);
    const double g = a[0] * a[0] + a[1] * a[1];
    const double d[2] = {-a[1] / g, a[0] / g};
    const double H[2][2] = {{2 * a[0] * a[1] / (g * g), (a[1] * a[1] - a[0] * a[0]) / (g * g)},
                            {(a[1] * a[1] - a[0] * a[0]) / (g * g), -2 * a[0] * a[1] / (g * g)}};
    for (int i = 0; i < 8; i++) fe[i] = t->value * dS[i / 2] * d[i % 2];
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++) Ke[8 * i + j] = t->value * dS[i / 2] * dS[j / 2] * H[i % 2][j % 2];
}

/* Gather -> kernel -> nodal basis -> scatter over the elements [rg->e0, rg->e1): values and
   equations of the range are written here (the first contribution starting from the initial
   value, as the serial loop does), contributions to earlier ranges' are deferred to rg. */
static void assemble_range(struct ancf_assembly_work *w, asm_range *rg)
{
    const ancf_model *m = w->m;
    ancf_system *s = w->s;
    const double lambda = w->lambda;
    double *r = w->r, *rabs = w->rabs, *values = s->values;
    const int want_tangent = w->want_tangent;
    int im = 0; /* next mixed element */
    rg->n_v = rg->n_r = 0;
    for (int e = rg->e0; e < rg->e1; e++) {
        double qe[8], fe[8], Ke[64];
        ancf_model_gather(m, e, w->q, qe);
        w->energy[e] = ancf_element_internal(&m->params, &m->refs[e], qe, fe, want_tangent ? Ke : NULL);
        to_nodal_basis(m, e, fe, want_tangent ? Ke : NULL);
        const int *eq = s->elem_eq + 8 * e;
        const int *sc = s->scatter + 64 * e;
        const unsigned rfirst = w->first_rmask[e];
        const uint64_t vfirst = w->first_mask[e];
        unsigned rdirect = 0xffu;
        uint64_t vdirect = ~(uint64_t)0;
        if (im < rg->n_mixed && rg->mixed[im] == e) {
            rdirect = rg->mixed_rmask[im];
            vdirect = rg->mixed_vmask[im];
            im++;
        }
        for (int i = 0; i < 8; i++) {
            const int qi = eq[i];
            if (qi < 0) continue;
            if ((rdirect >> i) & 1u) {
                const int first = (rfirst >> i) & 1u;
                r[qi] = (first ? -lambda * m->fext[qi] : r[qi]) + fe[i];
                if (rabs) rabs[qi] = (first ? fabs(lambda * m->fext[qi]) : rabs[qi]) + fabs(fe[i]);
            } else {
                rg->ri[rg->n_r] = qi;
                rg->rf[rg->n_r++] = fe[i];
            }
        }
        if (!want_tangent) continue;
        for (int k = 0; k < 64; k++) {
            const int v = sc[k];
            if (v < 0) continue;
            if ((vdirect >> k) & 1u) {
                values[v] = (((vfirst >> k) & 1u) ? 0.0 : values[v]) + Ke[k];
            } else {
                rg->vk[rg->n_v] = v;
                rg->vv[rg->n_v++] = Ke[k];
            }
        }
    }
}

static void assemble_item(void *arg, int item)
{
    struct ancf_assembly_work *w = arg;
    assemble_range(w, &w->ranges[item]);
}

double ancf_system_assemble(const ancf_model *m, ancf_system *s, const double *q, double lambda,
                            double *r, double *rabs, int want_tangent)
{
    struct ancf_assembly_work *w = s->work;
    const int ne = m->n_elements;
    if (w->orphan_eqs) /* equations no element touches keep the load term alone */
        for (int i = 0; i < s->n; i++)
            if (w->eptr[i + 1] == w->eptr[i]) {
                r[i] = -lambda * m->fext[i];
                if (rabs) rabs[i] = fabs(lambda * m->fext[i]);
            }
    w->m = m;
    w->s = s;
    w->q = q;
    w->lambda = lambda;
    w->r = r;
    w->rabs = rabs;
    w->want_tangent = want_tangent;
    if (w->pool) {
        ancf_thread_pool_for(w->pool, w->n_ranges, assemble_item, w);
        for (int t = 1; t < w->n_ranges; t++) { /* deferred sums, in element order */
            const asm_range *rg = &w->ranges[t];
            for (int k = 0; k < rg->n_r; k++) {
                r[rg->ri[k]] += rg->rf[k];
                if (rabs) rabs[rg->ri[k]] += fabs(rg->rf[k]);
            }
            for (int k = 0; k < rg->n_v; k++) s->values[rg->vk[k]] += rg->vv[k];
        }
    } else {
        asm_range all = {0};
        all.e1 = ne;
        assemble_range(w, &all);
    }
    double U = 0.0;
    for (int e = 0; e < ne; e++) U += w->energy[e];
    for (int k = 0; k < m->n_torques; k++) {
        const ancf_torque_load *t = &m->torques[k];
        double fe[8], Ke[64];
        torque_terms(m, t, q, fe, Ke);
        to_nodal_basis(m, t->elem, fe, Ke);
        const int *eq = s->elem_eq + 8 * t->elem;
        for (int i = 0; i < 8; i++)
            if (eq[i] >= 0) {
                r[eq[i]] -= lambda * fe[i];
                if (rabs) rabs[eq[i]] += fabs(lambda * fe[i]);
            }
        if (want_tangent) {
            const int *sc = s->scatter + 64 * t->elem;
            for (int k2 = 0; k2 < 64; k2++)
                if (sc[k2] >= 0) s->values[sc[k2]] -= lambda * Ke[k2];
        }
    }
    return U;
}

void ancf_system_load(const ancf_model *m, const ancf_system *s, const double *q, double *p)
{
    memcpy(p, m->fext, (size_t)s->n * sizeof *p);
    for (int k = 0; k < m->n_torques; k++) {
        const ancf_torque_load *t = &m->torques[k];
        double fe[8], Ke[64];
        torque_terms(m, t, q, fe, Ke);
        to_nodal_basis(m, t->elem, fe, NULL);
        const int *eq = s->elem_eq + 8 * t->elem;
        for (int i = 0; i < 8; i++)
            if (eq[i] >= 0) p[eq[i]] += fe[i];
    }
}

void ancf_system_assemble_mass(const ancf_model *m, const ancf_system *s, double *values)
{
    memset(values, 0, (size_t)s->nnz * sizeof *values);
    for (int e = 0; e < m->n_elements; e++) {
        double Me[64];
        ancf_element_mass(m->rhoA, m->refs[e].L, Me);
        to_nodal_basis(m, e, NULL, Me);
        const int *sc = s->scatter + 64 * e;
        for (int k = 0; k < 64; k++)
            if (sc[k] >= 0) values[sc[k]] += Me[k];
    }
}
