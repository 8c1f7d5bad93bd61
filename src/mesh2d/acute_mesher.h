/* Theorem 4 (Bern, Eppstein, Gilbert 1994, Sec. 4): triangulations with every angle in
 * [36.87, 80] degrees and aspect ratio <= 5/3, from a strongly balanced quadtree tiled
 * with the acute tiles of src/mesh2d/acute_tiles.h.  Design and proof: docs/theorem4.md. */
#ifndef QTM_ACUTE_MESHER_H
#define QTM_ACUTE_MESHER_H
#include "../core.h"
#include "../tree/tree.h"

/* Unwarped acute triangulation of every leaf of the strongly balanced 2D tree t
 * (qtm_tree_close(t, 2) done) over the root box [origin, origin + side]^2: one tile per
 * leaf, chosen by its side labels; vertices shared exactly between neighbouring tiles;
 * triangles counterclockwise.  Returns QTM_ERR_USAGE if the tree is not 2D or is too
 * deep (more than 52 levels), QTM_ERR_INTERNAL if a leaf has no tile (the tree is not
 * strongly balanced), QTM_ERR_NOMEM. */
qtm_status qtm_acute_mesh_tree(qtm_context *ctx, const qtm_tree *t, const double origin[2], double side,
                               qtm_mesh **out);

/* Theorem 4 for a planar point set: pts holds n >= 2 distinct finite points (2n
 * doubles).  On success *out holds a mesh of the whole root box whose first n vertices
 * are pts, bit-exact, in order; every triangle has aspect ratio <= 5/3 and angles in
 * [36.87, 80) degrees.  Each input point is a vertex of a point block (2x2 boxes of the
 * quadtree, acute_block.h; docs/theorem4.md). */
qtm_status qtm_mesh_acute(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, qtm_mesh **out);

/* For tests: as qtm_mesh_acute, but with the earlier construction instead of point
 * blocks: every point gets the grid-shifted point tile with shift depth k (h = l / 2^k, 0..4; k = 4 always fits, smaller k only at
 * the levels where the point allows it, so an input may be refused with QTM_ERR_INPUT). */
qtm_status qtm__mesh_acute_force_k(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, int k,
                                   qtm_mesh **out);

#endif
