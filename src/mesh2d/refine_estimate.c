/* The polygon mesher's early size estimate (refine_estimate.h: what is counted and
 * why it stays below the mesh's size). */
#include "refine_estimate.h"
#include <math.h>

#define STACK 256 /* pieces pending on one segment (depth first: depth <= ~2 x 64) */
/* Past the limit the count goes on for this many queries more (a fraction of a
 * second), so the message gives a figure beyond the limit, not the limit itself. */
#define EXTRA_QUERIES ((size_t)1 << 18)

typedef struct count {
    double sum, limit, dfine;
    size_t past; /* queries made since the sum passed the limit */
} count;

/* The count along segment e, added to c->sum. 1: stopped (past the limit), 2: too
 * fine, -1 cancelled, 0 done. */
static int along_segment(qtm_context *ctx, const qtm_pslg *g, uint32_t e, count *c)
{
    const double *A = g->pts + 2 * (size_t)g->seg[2 * e], *B = g->pts + 2 * (size_t)g->seg[2 * e + 1];
    double len = hypot(B[0] - A[0], B[1] - A[1]);
    double st[STACK][2];
    int n = 0;
    st[n][0] = 0.0;
    st[n][1] = 1.0;
    n++;
    while (n > 0) {
        n--;
        double t0 = st[n][0], t1 = st[n][1];
        double p[2] = {A[0] + t0 * (B[0] - A[0]), A[1] + t0 * (B[1] - A[1])};
        double q[2] = {A[0] + t1 * (B[0] - A[0]), A[1] + t1 * (B[1] - A[1])};
        if (t0 == 0.0) { /* the ends exactly */
            p[0] = A[0];
            p[1] = A[1];
        }
        if (t1 == 1.0) {
            q[0] = B[0];
            q[1] = B[1];
        }
        if (qtm__tick_w(ctx, "refine", 0.05, 64))
            return -1;
        if (c->sum > c->limit && ++c->past > EXTRA_QUERIES)
            return 1;
        uint32_t item;
        double d2 = qtm_pslg_foreign_nearest_piece(g, e, p, q, &item);
        if (item == UINT32_MAX)
            continue; /* nothing foreign: no C3 split on this piece */
        double dmin = sqrt(d2), l = len * (t1 - t0);
        if (!(dmin > c->dfine))
            return 2;
        /* d(x) <= the distance to that feature, convex along the piece: at most its
         * larger end value; and d(x) <= dmin + l (d is 1-Lipschitz) */
        double up = sqrt(fmax(qtm_pslg_item_dist2_point(g, item, p), qtm_pslg_item_dist2_point(g, item, q)));
        up = fmin(up, dmin + l);
        if (up <= 2.0 * dmin || n + 2 > STACK || t1 - t0 < 0x1p-60) {
            c->sum += 2.0 * l / up;
            continue;
        }
        double tm = 0.5 * (t0 + t1);
        st[n][0] = tm; /* the second half is taken after the first */
        st[n][1] = t1;
        n++;
        st[n][0] = t0;
        st[n][1] = tm;
        n++;
    }
    return 0;
}

qtm_status qtm_refine_estimate(qtm_context *ctx, const qtm_pslg *g, double hfine, double limit,
                               qtm_refine_estimate_result *r)
{
    count c = {0.0, limit, 2.0 * sqrt(2.0) * hfine, 0};
    r->stopped = 0;
    r->too_fine = 0;
    for (uint32_t e = 0; e < g->nseg; e++) {
        int k = along_segment(ctx, g, e, &c);
        if (k < 0)
            return qtm__fail(ctx, QTM_ERR_CANCELLED, "cancelled");
        if (k == 1) {
            r->stopped = 1;
            break;
        }
        if (k == 2) {
            r->too_fine = 1;
            break;
        }
    }
    /* every input vertex is a mesh vertex (point sets in their hull: most of the mesh
     * is around the points, which C3 along the hull does not see) */
    double nu = 0;
    for (size_t i = 0; i < g->nv; i++)
        nu += g->canon[i] == i;
    r->leaves = fmax(c.sum, nu);
    return QTM_OK;
}

qtm_status qtm_refine_estimate_check(qtm_context *ctx, const qtm_pslg *g, double hfine, size_t max_vertices)
{
    /* with the default limit, memory too: the run's peak per estimated leaf */
    double mem = ctx ? ctx->mem_budget : 0, fits = mem > 0 ? mem / QTM_BYTES_PER_ESTIMATED_LEAF : INFINITY;
    double limit = fmin(max_vertices ? (double)max_vertices : INFINITY, fits);
    qtm_refine_estimate_result r;
    qtm_status st = qtm_refine_estimate(ctx, g, hfine, limit, &r);
    if (ctx)
        ctx->size_estimate = r.leaves;
    if (st != QTM_OK || r.too_fine || !(r.leaves > limit))
        return st;
    if (r.leaves > fits)
        return qtm__fail(ctx, QTM_ERR_LIMIT,
                         "the mesh needs at least %.3g vertices (estimated before refining: the leaves rule C3 "
                         "makes along the segments%s); at the measured ~%.0f bytes per estimated vertex that is "
                         "more than this machine's %.1f GiB of memory (qtm_options.max_vertices sets a limit "
                         "instead)",
                         r.leaves, r.stopped ? ", a count stopped past the limit" : "",
                         QTM_BYTES_PER_ESTIMATED_LEAF, mem / 0x1p30);
    return qtm__fail_vertex_limit(ctx,
                                  "the mesh needs at least %.3g vertices (estimated before refining: the leaves rule C3 "
                                  "makes along the segments%s), more than the vertex limit %zu",
                                  r.leaves, r.stopped ? ", a count stopped past the limit" : "", max_vertices);
}
