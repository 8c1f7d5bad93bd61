/* Size reduction of an acute mesh (Theorem 4, `--guarantee acute`) that keeps its
 * bounds: every triangle with aspect ratio <= 5/3, hence every angle in
 * [36.87, 79.61] degrees (docs/theorem4.md, Sec. 6).
 *
 * Vertex removal alone removes nothing from these meshes (docs/coarsening.md, "Not
 * coarsened"), so this pass collapses edges to a *new* position: the two end points
 * become one vertex placed where the worst triangle of the merged star is best (a
 * search over a convex feasible set) while the vertices around it move too, and it
 * moves vertices when that lowers the worst aspect ratio of their star. Input points (the
 * first n_input vertices) are never moved or removed; the root box's corners stay,
 * vertices on its sides move only along them. A change is made only when every new
 * triangle is counterclockwise by the exact orientation test and has a floating-point
 * aspect ratio <= max_aspect (< 5/3 by far more than the rounding of that test), so
 * the result is a valid conforming triangulation of the same box.
 * Module prefix qtm_acute_reduce_. No state, thread-safe. */
#ifndef QTM_IMPROVE_ACUTE_REDUCE_H
#define QTM_IMPROVE_ACUTE_REDUCE_H
#include "../core.h"
#include "../size/size_field.h"

typedef struct qtm_acute_reduce_params {
    double max_aspect;  /* every new triangle: aspect ratio <= this (< 5/3) */
    double max_edge;    /* every new edge at most this long (0: no limit) */
    qtm__size size;     /* every new edge at most the user's size field at its midpoint */
    int max_rounds;     /* rounds of (collapse, smoothing) sweeps, >= 1 */
} qtm_acute_reduce_params;

typedef struct qtm_acute_reduce_stats {
    size_t nv_before, ne_before, nv_after, ne_after;
    size_t collapses, attempts, moves;
    int rounds;
} qtm_acute_reduce_stats;

/* The parameters that keep Theorem 4's bounds: max_aspect 1.6665 (the mesher's own
 * per-triangle check), max_edge = opt->max_size. */
void qtm_acute_reduce_params_for(const qtm_options *opt, qtm_acute_reduce_params *p);

/* Reduces m (2D triangles, counterclockwise, conforming, covering an axis-parallel
 * box: the acute mesher's output) in place and compacts its arrays; vertices
 * 0..n_input-1 keep their indices and coordinates, the others keep their relative
 * order. The mesh must have no segment edges, region attributes or markers (the
 * acute mesher makes none). stats may be NULL. Returns QTM_OK; QTM_ERR_NOMEM (mesh
 * unchanged); QTM_ERR_LIMIT when cancelled (mesh valid, partly reduced);
 * QTM_ERR_USAGE for bad parameters or an unsupported mesh; QTM_ERR_INTERNAL when the
 * final per-triangle re-check fails (never expected). */
qtm_status qtm_acute_reduce(qtm_context *ctx, qtm_mesh *m, const qtm_acute_reduce_params *p,
                            qtm_acute_reduce_stats *stats);

#endif
