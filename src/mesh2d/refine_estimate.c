/* The polygon mesher's early size estimate (refine_estimate.h: what is counted and
 * why it stays below the mesh's size). */
#include "refine_estimate.h"
#include <math.h>

#define STACK 256 /* pieces pending on one segment (depth first: depth <= ~2 x 64) */

/* The count along segment e, added to *sum until it passes limit. 1: stopped (limit),
 * 2: too fine, -1 cancelled, 0 done. */
static int along_segment(qtm_context *ctx, const qtm_pslg *g, uint32_t e, double dfine, double limit, double *sum)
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
        double q[2] = {t1 == 1.0 ? B[0] : A[0] + t1 * (B[0] - A[0]), t1 == 1.0 ? B[1] : A[1] + t1 * (B[1] - A[1])};
        if (t0 == 0.0) {
            p[0] = A[0];
            p[1] = A[1];
        }
        if (qtm__tick_w(ctx, "refine", 0.05, 64))
            return -1;
        uint32_t item;
        double d2 = qtm_pslg_foreign_nearest_piece(g, e, p, q, &item);
        if (item == UINT32_MAX)
            continue; /* nothing foreign: no C3 split on this piece */
        double dmin = sqrt(d2), l = len * (t1 - t0);
        if (!(dmin > dfine))
            return 2;
        /* d(x) <= the distance to that feature, convex along the piece: at most its
         * larger end value; and d(x) <= dmin + l (d is 1-Lipschitz) */
        double up = sqrt(fmax(qtm_pslg_item_dist2_point(g, item, p), qtm_pslg_item_dist2_point(g, item, q)));
        up = fmin(up, dmin + l);
        if (up <= 2.0 * dmin || n + 2 > STACK || t1 - t0 < 0x1p-60) {
            *sum += 2.0 * l / up;
            if (*sum > limit)
                return 1;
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
    r->leaves = 0.0;
    r->stopped = 0;
    r->too_fine = 0;
    double dfine = 2.0 * sqrt(2.0) * hfine;
    for (uint32_t e = 0; e < g->nseg; e++) {
        int k = along_segment(ctx, g, e, dfine, limit, &r->leaves);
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
                         r.leaves, r.stopped ? ", counted until it passed the memory" : "",
                         QTM_BYTES_PER_ESTIMATED_LEAF, mem / 0x1p30);
    return qtm__fail_vertex_limit(ctx,
                                  "the mesh needs at least %.3g vertices (estimated before refining: the leaves rule C3 "
                                  "makes along the segments%s), more than the vertex limit %zu",
                                  r.leaves, r.stopped ? ", counted until it passed the limit" : "", max_vertices);
}
