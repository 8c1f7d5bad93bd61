/* Mesh size reduction that keeps every guarantee of the mode (docs/coarsening.md).
 *
 * Removes Steiner vertices (never the input points 0..n_input-1, never a corner of the
 * root box) and re-triangulates each removed vertex's star with the min-max aspect
 * ratio triangulation of its link polygon (src/mesh2d/polygon_triangulate.h); flips
 * edges when that strictly lowers the larger aspect ratio of the two triangles, and
 * moves Steiner vertices off the boundary to the centroid of their link when that
 * lowers the worst aspect ratio of their star; both open more removals. Input points
 * are never moved or removed. A change is made only when every new triangle is
 * counterclockwise by the exact orientation test and meets the quality bound, so the
 * result is a valid conforming triangulation of the same domain (the root box, whose
 * sides stay straight: a vertex on a side is removed only when its two neighbours on
 * the side are collinear with it), with the input points first, unchanged and in order.
 * Module prefix qtm_coarsen_. No state, thread-safe. */
#ifndef QTM_IMPROVE_COARSEN_H
#define QTM_IMPROVE_COARSEN_H
#include "../core.h"
#include "../size/size_field.h"

typedef struct qtm_coarsen_params {
    double max_aspect;  /* every new triangle: aspect ratio <= this (paper definition) */
    int nonobtuse;      /* 1: every new triangle also has no angle above 90 degrees */
    double max_edge;    /* every new edge at most this long (0: no limit) */
    qtm__size size;     /* every new edge at most the user's size field at its midpoint */
    int max_rounds;     /* rounds of (removals, flip sweep, smoothing sweep); >= 1 */
    int smooth;         /* 1: move Steiner vertices off the boundary to the centroid
                           of their link when that improves their star */
    int collapse;       /* 1: also collapse edges between two interior Steiner
                           vertices (both removed and their joint link polygon
                           re-triangulated, or one moved to the edge's midpoint and
                           its link fanned from there), from the second round on */
    double min_angle_deg; /* every new triangle: smallest angle >= this (0: no test) */
    int keep_area;      /* 1: no new triangle larger than the largest one it replaces
                           (keeps per-region area limits without knowing them) */
    int fix_boundary;   /* 1: vertices on the boundary are never removed or moved
                           (a window of a larger mesh: its boundary is shared) */
} qtm_coarsen_params;

typedef struct qtm_coarsen_stats {
    size_t nv_before, ne_before, nv_after, ne_after;
    size_t removed;     /* vertices removed */
    size_t flips;       /* edges flipped */
    size_t moved;       /* smoothing moves */
    size_t attempts;    /* removal attempts */
    int rounds;         /* rounds run */
} qtm_coarsen_stats;

/* The parameters that keep the guarantee of opt->guarantee: aspect <= 4 for
 * QTM_GUARANTEE_ASPECT; aspect <= 2 and no obtuse angle for QTM_GUARANTEE_NONOBTUSE;
 * max_edge = opt->max_size. Returns 0, or -1 for a guarantee the pass cannot keep
 * (the caller then leaves the mesh alone). */
int qtm_coarsen_params_for(const qtm_options *opt, qtm_coarsen_params *p);

/* The parameters for a mesh of a polygonal domain (Theorems 6-8, aspect guarantee):
 * aspect <= 5 and smallest angle >= atan(1/3) = 18.43 degrees for every new triangle
 * (triangles at input angles below that are never replaced: any replacement would
 * have the small angle), max_edge = opt->max_size, keep_area as given (1 when the
 * input has region area limits). Returns -1 for the other guarantees. */
int qtm_coarsen_params_for_polygon(const qtm_options *opt, int keep_area, qtm_coarsen_params *p);

/* Coarsens m (2D triangles, counterclockwise, conforming, as made by the meshers) in
 * place and compacts its arrays: nv and ne shrink, vertices 0..n_input-1 keep their
 * indices and coordinates, the other surviving vertices keep their relative order;
 * elem_attr and vert_marker, when present, follow their elements and vertices.
 * Segment edges (m->edges, m->edge_marker) are kept: no edge is flipped across them, a
 * vertex on one is removed only between two collinear records with equal markers
 * (they become one record), and each side of the segment is re-triangulated on its
 * own; triangles keep their region attribute (elem_attr). A mesh with more than
 * 2^32-3 elements is left as it is.
 * stats may be NULL. Returns QTM_OK; QTM_ERR_NOMEM (mesh unchanged) when out of
 * memory; QTM_ERR_LIMIT when the progress callback cancelled (mesh then valid but only
 * partly coarsened); QTM_ERR_USAGE for bad parameters or a mesh that is not 2D
 * triangles. Cost O(k) for k triangles (bounded degree, bounded rounds). */
qtm_status qtm_coarsen(qtm_context *ctx, qtm_mesh *m, const qtm_coarsen_params *p,
                       qtm_coarsen_stats *stats);

#endif
