/* Nearest foreign neighbours (paper Sec. 5), by branch and bound over the PSLG's
 * bucketing quadtree. Distances are Euclidean (never larger than the paper's
 * geodesic distance, so refining with them can only over-refine) and computed in
 * floating point: the mesher compares them with a relative margin. */
#include "pslg.h"
#include "pslg_node.h"
#include <math.h>

typedef struct fquery {
    const qtm_pslg *g;
    int is_vertex;         /* 1: the query is vertex v; 0: a piece of segment s */
    uint32_t v, s, s0, s1; /* s0, s1: the segment's endpoints */
    const double *p, *q;   /* the piece (p == q for a vertex) */
    double bx0, by0, bx1, by1; /* its bounding box, translated */
    double best;           /* squared distance found so far */
    uint32_t item;         /* its item (s < nseg segment, nseg + v vertex) */
} fquery;

static double pt_seg_d2(const double *x, const double *a, const double *b)
{
    double ux = b[0] - a[0], uy = b[1] - a[1], wx = x[0] - a[0], wy = x[1] - a[1];
    double uu = ux * ux + uy * uy, t = uu > 0 ? (wx * ux + wy * uy) / uu : 0;
    t = t < 0 ? 0 : (t > 1 ? 1 : t);
    double dx = wx - t * ux, dy = wy - t * uy;
    return dx * dx + dy * dy;
}

/* Squared distance between segments ab and cd that do not cross. */
static double seg_seg_d2(const double *a, const double *b, const double *c, const double *d)
{
    double r = pt_seg_d2(a, c, d);
    r = fmin(r, pt_seg_d2(b, c, d));
    r = fmin(r, pt_seg_d2(c, a, b));
    return fmin(r, pt_seg_d2(d, a, b));
}

static double box_lb(const fquery *f, const qtm_pslg_node *nd)
{
    double t = f->g->tol;
    double dx = fmax(0.0, fmax(nd->x0 - t - f->bx1, f->bx0 - nd->x1 - t));
    double dy = fmax(0.0, fmax(nd->y0 - t - f->by1, f->by0 - nd->y1 - t));
    return dx * dx + dy * dy;
}

static void visit_leaf(fquery *f, const qtm_pslg_node *nd)
{
    const qtm_pslg *g = f->g;
    const uint32_t *it = g->items + nd->first;
    for (uint32_t i = 0; i < nd->count; i++) {
        double d2;
        if (it[i] >= g->nseg) {
            uint32_t w = it[i] - (uint32_t)g->nseg;
            if (f->is_vertex ? w == f->v : (w == f->s0 || w == f->s1))
                continue;
            const double *x = g->pts + 2 * (size_t)w;
            d2 = f->is_vertex ? (x[0] - f->p[0]) * (x[0] - f->p[0]) +
                                    (x[1] - f->p[1]) * (x[1] - f->p[1])
                              : pt_seg_d2(x, f->p, f->q);
        } else {
            uint32_t t = it[i], t0 = g->seg[2 * t], t1 = g->seg[2 * t + 1];
            if (f->is_vertex ? (t0 == f->v || t1 == f->v)
                             : (t0 == f->s0 || t0 == f->s1 || t1 == f->s0 || t1 == f->s1))
                continue;
            const double *a = g->pts + 2 * (size_t)t0, *b = g->pts + 2 * (size_t)t1;
            d2 = f->is_vertex ? pt_seg_d2(f->p, a, b) : seg_seg_d2(f->p, f->q, a, b);
        }
        if (d2 < f->best) {
            f->best = d2;
            f->item = it[i];
        }
    }
}

static void visit(fquery *f, int32_t ni)
{
    const qtm_pslg_node *nd = &f->g->nodes[ni];
    if (nd->child < 0) {
        visit_leaf(f, nd);
        return;
    }
    /* children nearest first */
    double lb[4];
    int ord[4] = {0, 1, 2, 3};
    for (int k = 0; k < 4; k++)
        lb[k] = box_lb(f, &f->g->nodes[nd->child + k]);
    for (int i = 1; i < 4; i++)
        for (int j = i; j > 0 && lb[ord[j]] < lb[ord[j - 1]]; j--) {
            int tmp = ord[j];
            ord[j] = ord[j - 1];
            ord[j - 1] = tmp;
        }
    for (int k = 0; k < 4; k++)
        if (lb[ord[k]] < f->best)
            visit(f, nd->child + ord[k]);
}

static double run(fquery *f)
{
    const qtm_pslg *g = f->g;
    f->bx0 = fmin(f->p[0], f->q[0]) - g->cx;
    f->bx1 = fmax(f->p[0], f->q[0]) - g->cx;
    f->by0 = fmin(f->p[1], f->q[1]) - g->cy;
    f->by1 = fmax(f->p[1], f->q[1]) - g->cy;
    f->best = INFINITY;
    f->item = UINT32_MAX;
    if (g->nnodes)
        visit(f, 0);
    return f->best;
}

double qtm_pslg_foreign_dist2_vertex(const qtm_pslg *g, uint32_t v)
{
    const double *p = g->pts + 2 * (size_t)v;
    fquery f = {g, 1, g->canon[v], 0, 0, 0, p, p, 0, 0, 0, 0, 0, 0};
    return run(&f);
}

double qtm_pslg_foreign_dist2_piece(const qtm_pslg *g, uint32_t s, const double p[2],
                                    const double q[2])
{
    fquery f = {g, 0, 0, s, g->seg[2 * s], g->seg[2 * s + 1], p, q, 0, 0, 0, 0, 0, 0};
    return run(&f);
}

double qtm_pslg_foreign_nearest_piece(const qtm_pslg *g, uint32_t s, const double p[2], const double q[2],
                                      uint32_t *item)
{
    fquery f = {g, 0, 0, s, g->seg[2 * s], g->seg[2 * s + 1], p, q, 0, 0, 0, 0, 0, 0};
    double d2 = run(&f);
    *item = f.item;
    return d2;
}

double qtm_pslg_item_dist2_point(const qtm_pslg *g, uint32_t item, const double x[2])
{
    if (item >= g->nseg) {
        const double *w = g->pts + 2 * (size_t)(item - g->nseg);
        return (w[0] - x[0]) * (w[0] - x[0]) + (w[1] - x[1]) * (w[1] - x[1]);
    }
    return pt_seg_d2(x, g->pts + 2 * (size_t)g->seg[2 * item], g->pts + 2 * (size_t)g->seg[2 * item + 1]);
}
