/* The background-mesh size field (qtm_size_field): a triangle mesh with a length per
 * vertex, interpolated linearly, +INFINITY outside. Triangles are found through a
 * bucket grid over the vertices' bounding box (about one cell per triangle, each
 * triangle listed in the cells its bounding box meets). */
#include "size_field.h"
#include "../geom/predicates.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

struct qtm_size_field {
    size_t nv, nt;
    double *xy, *h;
    uint32_t *tri;
    double x0, y0, cw, ch; /* grid origin and cell size */
    double icw, ich;       /* 1 / cell size */
    size_t gx, gy;
    size_t *cstart;        /* gx*gy + 1: cell c lists cidx[cstart[c] .. cstart[c+1]-1] */
    uint32_t *cidx;
};

void qtm_size_field_free(qtm_size_field *f)
{
    if (!f)
        return;
    free(f->xy);
    free(f->h);
    free(f->tri);
    free(f->cstart);
    free(f->cidx);
    free(f);
}

static size_t cell_x(const qtm_size_field *f, double x)
{
    double c = floor((x - f->x0) * f->icw);
    return !(c > 0) ? 0 : c >= (double)f->gx ? f->gx - 1 : (size_t)c;
}

static size_t cell_y(const qtm_size_field *f, double y)
{
    double c = floor((y - f->y0) * f->ich);
    return !(c > 0) ? 0 : c >= (double)f->gy ? f->gy - 1 : (size_t)c;
}

static const double *V(const qtm_size_field *f, size_t t, int i) { return f->xy + 2 * (size_t)f->tri[3 * t + i]; }

static void tri_bbox(const qtm_size_field *f, size_t t, double lo[2], double hi[2])
{
    for (int a = 0; a < 2; a++) {
        lo[a] = fmin(V(f, t, 0)[a], fmin(V(f, t, 1)[a], V(f, t, 2)[a]));
        hi[a] = fmax(V(f, t, 0)[a], fmax(V(f, t, 1)[a], V(f, t, 2)[a]));
    }
}

/* The grid: two passes over the triangles' cell ranges (count, then fill). */
static int build_grid(qtm_size_field *f)
{
    double x1 = -INFINITY, y1 = -INFINITY;
    f->x0 = f->y0 = INFINITY;
    for (size_t i = 0; i < f->nv; i++) {
        f->x0 = fmin(f->x0, f->xy[2 * i]);
        f->y0 = fmin(f->y0, f->xy[2 * i + 1]);
        x1 = fmax(x1, f->xy[2 * i]);
        y1 = fmax(y1, f->xy[2 * i + 1]);
    }
    double g = ceil(sqrt((double)f->nt));
    f->gx = f->gy = g < 1 ? 1 : g > 4096 ? 4096 : (size_t)g;
    f->cw = (x1 - f->x0) / (double)f->gx;
    f->ch = (y1 - f->y0) / (double)f->gy;
    if (!(f->cw > 0))
        f->cw = 1;
    if (!(f->ch > 0))
        f->ch = 1;
    f->icw = 1 / f->cw;
    f->ich = 1 / f->ch;
    size_t nc = f->gx * f->gy;
    f->cstart = calloc(nc + 1, sizeof *f->cstart);
    if (!f->cstart)
        return -1;
    for (int pass = 0; pass < 2; pass++) {
        for (size_t t = 0; t < f->nt; t++) {
            double lo[2], hi[2];
            tri_bbox(f, t, lo, hi);
            size_t a0 = cell_x(f, lo[0]), a1 = cell_x(f, hi[0]), b0 = cell_y(f, lo[1]), b1 = cell_y(f, hi[1]);
            for (size_t b = b0; b <= b1; b++)
                for (size_t a = a0; a <= a1; a++) {
                    size_t c = b * f->gx + a;
                    if (pass == 0)
                        f->cstart[c + 1]++;
                    else
                        f->cidx[f->cstart[c]++] = (uint32_t)t;
                }
        }
        if (pass == 0) {
            for (size_t c = 0; c < nc; c++)
                f->cstart[c + 1] += f->cstart[c];
            f->cidx = malloc((f->cstart[nc] ? f->cstart[nc] : 1) * sizeof *f->cidx);
            if (!f->cidx)
                return -1;
        } else { /* cstart[c] now holds the end of cell c: shift back */
            for (size_t c = nc; c > 0; c--)
                f->cstart[c] = f->cstart[c - 1];
            f->cstart[0] = 0;
        }
    }
    return 0;
}

/* Barycentric weights of p in triangle t (unnormalised: twice the sub-areas). */
static void weights(const qtm_size_field *f, size_t t, const double p[2], double w[3])
{
    for (int i = 0; i < 3; i++) {
        const double *b = V(f, t, (i + 1) % 3), *c = V(f, t, (i + 2) % 3);
        w[i] = (b[0] - p[0]) * (c[1] - p[1]) - (b[1] - p[1]) * (c[0] - p[0]);
    }
}

static double interp(const qtm_size_field *f, size_t t, const double w[3])
{
    const uint32_t *T = f->tri + 3 * t;
    double w0 = w[0] > 0 ? w[0] : 0, w1 = w[1] > 0 ? w[1] : 0, w2 = w[2] > 0 ? w[2] : 0;
    return (w0 * f->h[T[0]] + w1 * f->h[T[1]] + w2 * f->h[T[2]]) / (w0 + w1 + w2);
}

double qtm_size_field_eval(const double *x, int dim, void *user)
{
    const qtm_size_field *f = user;
    if (!f || !x || dim != 2)
        return NAN;
    size_t c = cell_y(f, x[1]) * f->gx + cell_x(f, x[0]);
    for (size_t k = f->cstart[c]; k < f->cstart[c + 1]; k++) {
        size_t t = f->cidx[k];
        double w[3];
        weights(f, t, x, w);
        double tol = -1e-12 * (w[0] + w[1] + w[2]); /* the sum is twice the area, > 0 */
        if (w[0] >= tol && w[1] >= tol && w[2] >= tol)
            return interp(f, t, w);
    }
    return INFINITY;
}

/* Clips polygon p (n vertices) to the half-plane s * (coordinate a - v) <= 0. */
static int clip(double (*p)[2], int n, int a, double v, double s, double (*q)[2])
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        const double *u = p[i], *w = p[(i + 1) % n];
        double du = s * (u[a] - v), dw = s * (w[a] - v);
        if (du <= 0) {
            q[m][0] = u[0];
            q[m++][1] = u[1];
        }
        if ((du < 0 && dw > 0) || (du > 0 && dw < 0)) {
            double r = du / (du - dw);
            q[m][a] = v;
            q[m][1 - a] = u[1 - a] + r * (w[1 - a] - u[1 - a]);
            m++;
        }
    }
    return m;
}

double qtm__size_field_box_min(const qtm_size_field *f, const double lo[2], const double hi[2], double where[2])
{
    double best = INFINITY;
    size_t a0 = cell_x(f, lo[0]), a1 = cell_x(f, hi[0]), b0 = cell_y(f, lo[1]), b1 = cell_y(f, hi[1]);
    for (size_t b = b0; b <= b1; b++)
        for (size_t a = a0; a <= a1; a++) {
            size_t c = b * f->gx + a;
            for (size_t k = f->cstart[c]; k < f->cstart[c + 1]; k++) {
                size_t t = f->cidx[k];
                double tl[2], th[2];
                tri_bbox(f, t, tl, th);
                if (tl[0] > hi[0] || th[0] < lo[0] || tl[1] > hi[1] || th[1] < lo[1])
                    continue;
                /* a triangle clipped by four sides has at most 7 vertices */
                double P[8][2], Q[8][2];
                int n = 3;
                for (int i = 0; i < 3; i++) {
                    P[i][0] = V(f, t, i)[0];
                    P[i][1] = V(f, t, i)[1];
                }
                n = clip(P, n, 0, lo[0], -1, Q);
                n = clip(Q, n, 0, hi[0], 1, P);
                n = clip(P, n, 1, lo[1], -1, Q);
                n = clip(Q, n, 1, hi[1], 1, P);
                for (int i = 0; i < n; i++) {
                    double w[3];
                    weights(f, t, P[i], w);
                    double v = interp(f, t, w);
                    if (v < best) {
                        best = v;
                        where[0] = P[i][0];
                        where[1] = P[i][1];
                    }
                }
            }
        }
    return best;
}

/* Directed edge record for the overlap test. */
typedef struct dedge {
    uint32_t lo, hi, t;
    int dir;
} dedge;

static int cmp_edge(const void *a, const void *b)
{
    const dedge *x = a, *y = b;
    if (x->lo != y->lo)
        return x->lo < y->lo ? -1 : 1;
    if (x->hi != y->hi)
        return x->hi < y->hi ? -1 : 1;
    return x->t < y->t ? -1 : (x->t > y->t);
}

static int strictly_inside(const qtm_size_field *f, size_t t, const double p[2])
{
    return qtm_pred_orient2d(V(f, t, 0), V(f, t, 1), p) > 0 && qtm_pred_orient2d(V(f, t, 1), V(f, t, 2), p) > 0 &&
           qtm_pred_orient2d(V(f, t, 2), V(f, t, 0), p) > 0;
}

/* The first triangle other than self (and not having vertex `corner`, UINT32_MAX:
 * none) with p strictly inside; SIZE_MAX none. */
static size_t covered_by(const qtm_size_field *f, const double p[2], size_t self, uint32_t corner)
{
    size_t c = cell_y(f, p[1]) * f->gx + cell_x(f, p[0]);
    for (size_t k = f->cstart[c]; k < f->cstart[c + 1]; k++) {
        size_t t = f->cidx[k];
        const uint32_t *T = f->tri + 3 * t;
        if (t == self || T[0] == corner || T[1] == corner || T[2] == corner)
            continue;
        if (strictly_inside(f, t, p))
            return t;
    }
    return SIZE_MAX;
}

/* Records the culprit of a failed build. */
static void blame(int *kind, size_t *index, int k, size_t i)
{
    *kind = k;
    *index = i;
}

/* Consistency: every edge in at most two triangles, once per direction; no vertex or
 * centroid strictly inside another triangle. */
static qtm_status check_overlaps(qtm_context *ctx, const qtm_size_field *f, int *kind, size_t *index)
{
    dedge *e = malloc(3 * f->nt * sizeof *e);
    if (!e)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory building a size field of %zu triangles", f->nt);
    for (size_t t = 0; t < f->nt; t++)
        for (int i = 0; i < 3; i++) {
            uint32_t a = f->tri[3 * t + i], b = f->tri[3 * t + (i + 1) % 3];
            dedge *d = e + 3 * t + i;
            d->lo = a < b ? a : b;
            d->hi = a < b ? b : a;
            d->dir = a < b;
            d->t = (uint32_t)t;
        }
    qsort(e, 3 * f->nt, sizeof *e, cmp_edge);
    qtm_status st = QTM_OK;
    for (size_t k = 0; k + 1 < 3 * f->nt && st == QTM_OK; k++) {
        if (e[k].lo != e[k + 1].lo || e[k].hi != e[k + 1].hi)
            continue;
        if (e[k].dir == e[k + 1].dir)
        {
            blame(kind, index, QTM__SF_BAD_TRIANGLE, e[k + 1].t);
            st = qtm__fail(ctx, QTM_ERR_INPUT,
                           "size field: triangles %u and %u overlap: they have an edge in the same direction",
                           e[k].t + 1, e[k + 1].t + 1);
        }
        else if (k + 2 < 3 * f->nt && e[k + 2].lo == e[k].lo && e[k + 2].hi == e[k].hi)
        {
            blame(kind, index, QTM__SF_BAD_TRIANGLE, e[k + 2].t);
            st = qtm__fail(ctx, QTM_ERR_INPUT,
                           "size field: triangles %u, %u and %u overlap: they share an edge", e[k].t + 1,
                           e[k + 1].t + 1, e[k + 2].t + 1);
        }
    }
    free(e);
    for (size_t i = 0; i < f->nv && st == QTM_OK; i++) {
        size_t t = covered_by(f, f->xy + 2 * i, SIZE_MAX, (uint32_t)i);
        if (t != SIZE_MAX) {
            blame(kind, index, QTM__SF_BAD_TRIANGLE, t);
            st = qtm__fail(ctx, QTM_ERR_INPUT, "size field: triangle %zu overlaps others: vertex %zu is inside it",
                           t + 1, i + 1);
        }
    }
    for (size_t t = 0; t < f->nt && st == QTM_OK; t++) {
        double c[2] = {(V(f, t, 0)[0] + V(f, t, 1)[0] + V(f, t, 2)[0]) / 3,
                       (V(f, t, 0)[1] + V(f, t, 1)[1] + V(f, t, 2)[1]) / 3};
        size_t u = strictly_inside(f, t, c) ? covered_by(f, c, t, UINT32_MAX) : SIZE_MAX;
        if (u != SIZE_MAX) {
            blame(kind, index, QTM__SF_BAD_TRIANGLE, t);
            st = qtm__fail(ctx, QTM_ERR_INPUT, "size field: triangles %zu and %zu overlap", u + 1, t + 1);
        }
    }
    return st;
}

qtm_status qtm__size_field_build(qtm_context *ctx, size_t nv, const double *xy, const double *h, size_t nt,
                                 const uint32_t *tri, qtm_size_field **out, int *bad_kind, size_t *bad_index)
{
    *bad_kind = QTM__SF_BAD_NONE;
    *bad_index = 0;
    if (!out)
        return qtm__fail(ctx, QTM_ERR_USAGE, "size field: out is NULL");
    *out = NULL;
    if (nt == 0)
        return qtm__fail(ctx, QTM_ERR_INPUT, "size field: the background mesh has no triangles");
    if (!xy || !h || !tri)
        return qtm__fail(ctx, QTM_ERR_USAGE, "size field: NULL vertices, lengths or triangles");
    if (nv >= UINT32_MAX || nt >= UINT32_MAX / 3)
        return qtm__fail(ctx, QTM_ERR_LIMIT, "size field: %zu vertices and %zu triangles is more than supported", nv,
                         nt);
    for (size_t i = 0; i < nv; i++) {
        blame(bad_kind, bad_index, QTM__SF_BAD_VERTEX, i);
        if (!isfinite(xy[2 * i]) || !isfinite(xy[2 * i + 1]))
            return qtm__fail(ctx, QTM_ERR_INPUT, "size field: vertex %zu has a coordinate that is not finite", i + 1);
        if (!(h[i] > 0) || isinf(h[i]))
            return qtm__fail(ctx, QTM_ERR_INPUT,
                             "size field: vertex %zu has length %g: lengths must be finite and positive", i + 1, h[i]);
    }
    for (size_t t = 0; t < nt; t++) {
        const uint32_t *T = tri + 3 * t;
        blame(bad_kind, bad_index, QTM__SF_BAD_TRIANGLE, t);
        for (int i = 0; i < 3; i++)
            if (T[i] >= nv)
                return qtm__fail(ctx, QTM_ERR_INPUT,
                                 "size field: triangle %zu has vertex index %u (0-based), not one of the %zu vertices",
                                 t + 1, T[i], nv);
        if (T[0] == T[1] || T[1] == T[2] || T[2] == T[0])
            return qtm__fail(ctx, QTM_ERR_INPUT, "size field: triangle %zu repeats a vertex (degenerate)", t + 1);
        int o = qtm_pred_orient2d(xy + 2 * (size_t)T[0], xy + 2 * (size_t)T[1], xy + 2 * (size_t)T[2]);
        if (o == 0)
            return qtm__fail(ctx, QTM_ERR_INPUT, "size field: triangle %zu is degenerate (zero area)", t + 1);
        if (o < 0)
            return qtm__fail(ctx, QTM_ERR_INPUT,
                             "size field: triangle %zu is clockwise (inverted): triangles must be counterclockwise",
                             t + 1);
    }
    blame(bad_kind, bad_index, QTM__SF_BAD_NONE, 0);
    qtm_size_field *f = calloc(1, sizeof *f);
    if (f) {
        f->nv = nv;
        f->nt = nt;
        f->xy = malloc(2 * (nv ? nv : 1) * sizeof *f->xy);
        f->h = malloc((nv ? nv : 1) * sizeof *f->h);
        f->tri = malloc(3 * nt * sizeof *f->tri);
    }
    if (!f || !f->xy || !f->h || !f->tri) {
        qtm_size_field_free(f);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory building a size field of %zu triangles", nt);
    }
    memcpy(f->xy, xy, 2 * nv * sizeof *xy);
    memcpy(f->h, h, nv * sizeof *h);
    memcpy(f->tri, tri, 3 * nt * sizeof *tri);
    if (build_grid(f)) {
        qtm_size_field_free(f);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory building a size field of %zu triangles", nt);
    }
    qtm_status st = check_overlaps(ctx, f, bad_kind, bad_index);
    if (st != QTM_OK) {
        qtm_size_field_free(f);
        return st;
    }
    *out = f;
    return QTM_OK;
}

qtm_status qtm_size_field_new(qtm_context *ctx, size_t nv, const double *xy, const double *h, size_t nt,
                              const uint32_t *tri, qtm_size_field **out)
{
    int kind;
    size_t index;
    return qtm__size_field_build(ctx, nv, xy, h, nt, tri, out, &kind, &index);
}
