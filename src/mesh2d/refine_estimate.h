/* An early estimate of the polygon mesher's size, before the tree is built (issue 11,
 * bounded time): inputs whose bounded-aspect mesh is huge (two squares 1e-9 apart, a
 * comb with 1e-5 slits, stars with thin spikes) are refused within seconds with the
 * estimate instead of running for minutes into the memory limit.
 *
 * What is counted: rule C3 splits every box whose piece of segment s is within
 * 2 sqrt(2) l of a feature foreign to s, so the leaf holding a point x of s has a side
 * l(x) < d(x) / (2 sqrt 2), d(x) the distance from x to the nearest foreign feature,
 * and s passes through at least  integral over s of dx / (sqrt 2 l(x))  >=
 * integral of 2 / d(x) dx  leaves. That integral, summed over the segments, is the
 * estimate: a count of leaves along the segments alone (every such leaf is in the
 * domain or on its boundary and carries at least one mesh vertex), so it stays below
 * the mesh's vertex count; docs/size-estimate.md has it next to the real counts.
 *
 * How it is integrated cheaply: d is bounded below on a piece pq of s by the piece's
 * nearest-foreign distance dmin, and above by the distance to that nearest feature f,
 * which is convex along the line (f is a point or a segment), hence at most its value
 * at p or q. A piece whose bounds are within a factor 2 (or that is short next to
 * dmin) counts length / upper bound; other pieces are halved. A constant gap along a
 * whole segment is one query, so the cost grows with the number of vertices and the
 * log of the spread, not with the count; the count stops as soon as it passes the
 * limit. Prefix qtm_refine_estimate. */
#ifndef QTM_REFINE_ESTIMATE_H
#define QTM_REFINE_ESTIMATE_H

#include "../core.h"
#include "../pslg/pslg.h"

/* The polygon mesher's peak memory per estimated leaf, measured (docs/size-estimate.md):
 * 1413 bytes on a 50-tip star (534 MB, estimate 3.78e5), 930 on tests/data/poly/
 * comb.poly; with the default vertex limit an estimate beyond memory / this is
 * refused. */
#define QTM_BYTES_PER_ESTIMATED_LEAF 1536.0

typedef struct qtm_refine_estimate_result {
    double leaves;     /* the estimate: the lower count of leaves along the segments,
                          or the number of input vertices when larger */
    int stopped;       /* 1: stopped early, the count passed the limit */
    int too_fine;      /* 1: a foreign feature closer than the precision scale: stopped
                          without a verdict (the mesher reports such inputs itself) */
} qtm_refine_estimate_result;

/* Counts for g (the PSLG the refinement will see) until the count passes limit.
 * hfine: the precision scale (the finest box side the mesher may use): pieces nearer
 * than that to a foreign feature stop the count with too_fine. QTM_ERR_CANCELLED when
 * the progress callback asked to stop (message set); else QTM_OK. */
qtm_status qtm_refine_estimate(qtm_context *ctx, const qtm_pslg *g, double hfine, double limit,
                               qtm_refine_estimate_result *r);

/* The refinement's single call: estimates and fails with QTM_ERR_LIMIT (the vertex
 * limit's message, with the estimate) when it passes max_vertices (0: no limit), or,
 * when ctx->mem_budget is set (the default limit), memory / QTM_BYTES_PER_ESTIMATED_LEAF
 * (a message naming the memory). Records the estimate in ctx->size_estimate. */
qtm_status qtm_refine_estimate_check(qtm_context *ctx, const qtm_pslg *g, double hfine, size_t max_vertices);

#endif
