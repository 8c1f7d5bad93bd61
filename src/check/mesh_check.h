/* The mesh checker on raw arrays, under the public qtm_check_mesh (include/
 * qtmesh_check.h, which defines qtm_check_report): the library's own tests use it as an
 * oracle on point arrays that are no qtm_input. These functions write the whole report
 * (rep->size is set to sizeof, whatever the caller put there).
 *
 * Usage (tests):
 *     qtm_check_report rep;
 *     if (qtm_check_mesh_points(ctx, mesh, input_xy, n_input, &rep) != QTM_OK) ... (no memory)
 *     assert(rep.valid && rep.meets_aspect4);
 *
 * What "valid" means (all must hold):
 *  - every element corner is a vertex index < nv and the three corners are distinct;
 *  - every used vertex has finite coordinates, and no two used vertices coincide;
 *  - every triangle is counterclockwise with nonzero area (exact orientation test);
 *  - no edge is in more than two triangles, and an edge in two triangles is used in
 *    opposite directions (no folds);
 *  - no used vertex lies strictly inside a boundary edge (hanging vertex, T-junction;
 *    a vertex inside an interior edge always makes an overlap as well);
 *  - no overlap: boundary edges do not cross each other, and the centroid of the
 *    triangle next to each boundary edge (up to QTM_CHECK_MAX_SAMPLES of them, fewer
 *    when there are very many boundary edges) is covered exactly once (winding number
 *    of the boundary chain == 1);
 *  - with input points: every input point is a vertex, bit-exact (-0 and +0 are one point);
 *  - with a PSLG (qtm_check_mesh_pslg): every segment is a chain of mesh edges through
 *    vertices within QTM_CHECK_SEGMENT_TOL * diameter of it; hole points are uncovered.
 * Unused vertices are counted but do not make a mesh invalid.
 * Cost: O(n log n) time and about 40 bytes per triangle of extra memory (5e7
 * triangles: under a minute on one core). */
#ifndef QTM_CHECK_MESH_CHECK_H
#define QTM_CHECK_MESH_CHECK_H

#include "../core.h"
#include "../geom/tolerances.h"
#include "qtmesh_check.h"

#define QTM_CHECK_MAX_SAMPLES 200000
#define QTM_CHECK_ANGLE_TOL 1e-9 /* degrees */
/* Segment chains may pass through vertices this far from the segment (relative to
 * the diameter of the input points; src/geom/tolerances.h). */
#define QTM_CHECK_SEGMENT_TOL QTM_SEGMENT_TOL
/* Relative tolerance of the meshed area against the domain's area (rounding only). */
#define QTM_CHECK_AREA_TOL 1e-9

/* Checks m (2D triangles). input_pts holds n_input points (x,y pairs) that must all be
 * vertices of m, bit-exact; pass NULL, 0 to skip that check. Fills *rep (always fully
 * initialised, also on failure). Returns QTM_OK when the report was computed (whether
 * or not the mesh is valid), QTM_ERR_USAGE for a mesh that is not 2D triangles,
 * QTM_ERR_LIMIT for more than 2^32-1 half-edges, QTM_ERR_NOMEM out of memory. */
qtm_status qtm_check_mesh_points(qtm_context *ctx, const qtm_mesh *m, const double *input_pts,
                                 size_t n_input, qtm_check_report *rep);

/* PSLG input for qtm_check_mesh_pslg: segments as pairs of 0-based indices into the
 * input points, hole points (x, y pairs). */
typedef struct qtm_check_pslg {
    const uint32_t *segments;
    size_t nseg;
    const double *holes;
    size_t nholes;
} qtm_check_pslg;

/* qtm_check_mesh_points plus, when pslg is not NULL: every segment must be a chain of mesh
 * edges between the vertices of its two input points (needs input_pts), through
 * vertices within QTM_CHECK_SEGMENT_TOL * (diameter of the input points) of the
 * segment, and no hole point may lie strictly inside a triangle. Both are part of
 * "valid". */
qtm_status qtm_check_mesh_pslg(qtm_context *ctx, const qtm_mesh *m, const double *input_pts,
                               size_t n_input, const qtm_check_pslg *pslg,
                               qtm_check_report *rep);

/* Fills the "meets_*" fields of rep from rep->quality (used by qtm_check_mesh_points). */
void qtm_check_requirements(qtm_check_report *rep);

#endif
