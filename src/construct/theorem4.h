/* Theorem 4 (Bern, Eppstein, Gilbert 1994, Sec. 4): triangulations with every angle in
 * [36.87, 80] degrees and aspect ratio <= 5/3, from a strongly balanced quadtree tiled
 * with the Theorem 4 tiles of src/construct/theorem4_tiles.h. The point-set construction is
 * qtm_theorem4 (construction.h), run by src/mesh_pipeline.c. Design and proof:
 * docs/theorem4.md. */
#ifndef QTM_THEOREM4_H
#define QTM_THEOREM4_H
#include "../core.h"
#include "../tree/tree.h"

/* Unwarped Theorem 4 tiling of every leaf of the strongly balanced 2D tree t
 * (qtm_tree_close(t, 2) done) over the root box [origin, origin + side]^2: one tile per
 * leaf, chosen by its side labels; vertices shared exactly between neighbouring tiles;
 * triangles counterclockwise.  Returns QTM_ERR_USAGE if the tree is not 2D or is too
 * deep (more than 52 levels), QTM_ERR_INTERNAL if a leaf has no tile (the tree is not
 * strongly balanced), QTM_ERR_NOMEM. */
qtm_status qtm_theorem4_tile_tree(qtm_context *ctx, const qtm_tree *t, const double origin[2], double side,
                                  qtm_mesh **out);

/* The test hook qtm__test_theorem4_grid_shift (src/test_hooks.h) runs qtm_theorem4 with
 * test_variant = k + 1, k <= this. */
#define QTM_THEOREM4_MAX_SHIFT_DEPTH 4

#endif
