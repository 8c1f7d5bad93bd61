/* The mesh checker: validity and quality of a 2D triangle mesh, computed from the
 * arrays alone (nothing is trusted from the generator). Used by `qtmesh check`, by
 * `qtmesh mesh --stats`, and by the library's own tests as an oracle.
 *
 * Usage (tests):
 *     qtm_check_report rep;
 *     if (qtm_check_mesh(ctx, mesh, input_xy, n_input, &rep) != QTM_OK) ... (no memory)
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

#define QTM_CHECK_MAX_SAMPLES 200000
#define QTM_CHECK_ANGLE_TOL 1e-9 /* degrees */
/* Segment chains may pass through vertices this far (relative to the diameter of the
 * input points) from the segment: Steiner points splitting a slanted segment are
 * rounded to doubles. Same rule and value as meshcheck.py. */
#define QTM_CHECK_SEGMENT_TOL 1e-9
/* Relative tolerance of the meshed area against the domain's area (rounding only). */
#define QTM_CHECK_AREA_TOL 1e-9

typedef struct qtm_check_report {
    qtm_quality quality;            /* the qtm_mesh_quality report; its angle histogram
                                       uses Triangle's bins: [0,10) ... [70,80), [80,90]
                                       (right angles there), (90,100] ... (170,180] */
    size_t num_vertices, num_elements;
    size_t num_bad_elements;        /* a corner out of range, or repeated corners */
    size_t num_nonfinite;           /* used vertices with NaN or infinite coordinates */
    size_t num_duplicate_vertices;  /* used vertices at the same point as an earlier one */
    size_t num_inverted;            /* clockwise triangles */
    size_t num_zero_area;           /* triangles with exactly collinear corners */
    size_t num_edges;               /* distinct edges */
    size_t num_boundary_edges;      /* edges in exactly one triangle */
    size_t num_nonmanifold_edges;   /* edges in three or more triangles */
    size_t num_folded_edges;        /* edges used twice in the same direction */
    size_t num_hanging;             /* vertices strictly inside a boundary edge */
    size_t num_boundary_crossings;  /* pairs of boundary edges whose interiors cross */
    size_t num_winding_samples;     /* sample points tested for coverage */
    size_t num_winding_bad;         /* samples covered by != 1 layer */
    size_t num_unused_vertices;     /* vertices in no element (not an error) */
    size_t num_input;               /* input points checked (0 without input) */
    size_t num_missing_input;       /* input points not found bit-exact (-0 == +0) */
    double area_sum_abs;            /* sum of |triangle area| */
    double area_boundary;           /* signed area enclosed by the boundary chain */
    int overlap;                    /* boundary crossings or bad windings found */
    int valid;                      /* all validity conditions above hold */
    int meets_nonobtuse;            /* max angle <= 90 + 1e-9 */
    int meets_acute;                /* angles in [36.87-1e-9, 80+1e-9], aspect <= 5/3+1e-12 */
    int meets_aspect4;              /* aspect <= 4 (1 + 1e-12) */
    int meets_polygon;              /* aspect <= 5 (1 + 1e-12), angles >= atan(1/3) = 18.43
                                       (Theorems 6-8's bound when no input angle is smaller) */
    size_t num_segments;            /* input segments checked (qtm_check_mesh_pslg) */
    size_t num_missing_segments;    /* segments that are not a chain of mesh edges */
    size_t num_holes;               /* hole points checked */
    size_t num_covered_holes;       /* hole points strictly inside some triangle */
    /* Triangle's rule for a polygonal domain (src/check/domain_required.h): input
     * points and segments with the domain on neither side need not be meshed */
    size_t num_input_outside;       /* input points in the vertex list, in no triangle */
    size_t num_segments_outside;    /* segments with the domain on neither side, not meshed */
    double domain_area;             /* the input's domain area (0: not known) */
    int area_mismatch;              /* area_sum_abs differs from domain_area by more
                                       than QTM_CHECK_AREA_TOL relative */
    /* First offender of each kind, for messages (-1: none). */
    long long first_bad_element, first_inverted, first_zero_area;
    long long first_nonmanifold[2], first_folded[2], first_hanging, first_hanging_edge[2];
    long long first_missing_input, first_duplicate_vertex;
    long long first_missing_segment, first_covered_hole;
} qtm_check_report;

/* Checks m (2D triangles). input_pts holds n_input points (x,y pairs) that must all be
 * vertices of m, bit-exact; pass NULL, 0 to skip that check. Fills *rep (always fully
 * initialised, also on failure). Returns QTM_OK when the report was computed (whether
 * or not the mesh is valid), QTM_ERR_USAGE for a mesh that is not 2D triangles,
 * QTM_ERR_LIMIT for more than 2^32-1 half-edges, QTM_ERR_NOMEM out of memory. */
qtm_status qtm_check_mesh(qtm_context *ctx, const qtm_mesh *m, const double *input_pts,
                          size_t n_input, qtm_check_report *rep);

/* PSLG input for qtm_check_mesh_pslg: segments as pairs of 0-based indices into the
 * input points, hole points (x, y pairs). */
typedef struct qtm_check_pslg {
    const uint32_t *segments;
    size_t nseg;
    const double *holes;
    size_t nholes;
} qtm_check_pslg;

/* qtm_check_mesh plus, when pslg is not NULL: every segment must be a chain of mesh
 * edges between the vertices of its two input points (needs input_pts), through
 * vertices within QTM_CHECK_SEGMENT_TOL * (diameter of the input points) of the
 * segment, and no hole point may lie strictly inside a triangle. Both are part of
 * "valid". */
qtm_status qtm_check_mesh_pslg(qtm_context *ctx, const qtm_mesh *m, const double *input_pts,
                               size_t n_input, const qtm_check_pslg *pslg,
                               qtm_check_report *rep);

/* Fills the "meets_*" fields of rep from rep->quality (used by qtm_check_mesh). */
void qtm_check_requirements(qtm_check_report *rep);

#endif
