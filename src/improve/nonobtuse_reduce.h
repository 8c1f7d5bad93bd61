/* Size reduction for nonobtuse meshes (Theorem 2) beyond src/improve/coarsen.c
 * (docs/nonobtuse.md sec. 4).
 *
 * The coarsening pass removes a vertex only when its link polygon has a triangulation
 * by diagonals within the bound, and moves a vertex only to its link's centroid; under
 * the tight bound of Theorem 2 (aspect <= 2, no obtuse angle) it stalls where a vertex
 * could go only if a neighbour moved. This pass adds two moves with freely placed
 * points: an edge uw of two interior Steiner vertices is collapsed to the point q that
 * minimises the worst aspect ratio of the fan from q over the edge's link polygon
 * (one vertex and two triangles fewer), and an interior Steiner vertex moves to the
 * point that minimises the worst aspect ratio of its star. A change is made only when
 * every new triangle is counterclockwise by the exact orientation test and has a
 * computed aspect ratio <= 2 (1 - 1e-9), so strictly below 2 (far above rounding),
 * hence no angle of 90 degrees or more. Rounds of this pass alternate with
 * qtm_coarsen. Input points (0..n_input-1) are never moved or removed, and boundary
 * vertices are never touched. Module prefix qtm_nonobtuse_reduce. No state. */
#ifndef QTM_IMPROVE_NONOBTUSE_REDUCE_H
#define QTM_IMPROVE_NONOBTUSE_REDUCE_H
#include "coarsen.h"

typedef struct qtm_nonobtuse_reduce_stats {
    size_t collapses; /* edges collapsed to a new point */
    size_t moves;     /* vertices moved */
    int rounds;       /* rounds of (this pass, qtm_coarsen) run */
} qtm_nonobtuse_reduce_stats;

/* Reduces m (2D triangles, counterclockwise, conforming, without segment edges or
 * vertex attributes: the point mesher's output in the root box) in place, with the
 * bound and edge limit of p (p->nonobtuse must be 1), then compacts it like
 * qtm_coarsen (vertices 0..n_input-1 keep their indices and coordinates; the others
 * keep their relative order). stats may be NULL. Returns QTM_OK; QTM_ERR_NOMEM (mesh
 * still valid) out of memory; QTM_ERR_LIMIT when cancelled (mesh valid); QTM_ERR_USAGE
 * for a mesh or parameters it does not handle (mesh unchanged). */
qtm_status qtm_nonobtuse_reduce(qtm_context *ctx, qtm_mesh *m, const qtm_coarsen_params *p,
                                qtm_nonobtuse_reduce_stats *stats);

#endif
