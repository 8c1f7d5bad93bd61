/* Refinement of the 2^d-tree around points (paper Sec. 2, C1-C3, and Sec. 6).
 *
 * Given for each point a required level (from C1/C2: its leaf must be small enough to
 * separate it from its nearest neighbour), computes the coarsest 2:1 face-balanced tree
 * in which each point's leaf is surrounded by 3^d - 1 leaves of its own size (the
 * "extended neighbours" of C3), raising a point's level while any box of its 3^d block
 * is split. This is the minimal tree the paper's splitting process produces; the block
 * condition is applied to the point's own box (not to all children of every crowded
 * box), which is all the warping step needs. */
#ifndef QTM_POINT_REFINE_H
#define QTM_POINT_REFINE_H

#include "tree.h"
#include <stddef.h>

/* pos: n*d integer coordinates of the points at level `finest`; level[i]: required level
 * on entry, final level on exit (<= finest). The block around each point's box has
 * radius `radius` (1: the 3^d block of Theorem 1; larger for the constructions of
 * Theorems 2 and 4); `balance` is passed to qtm_tree_close (1 face, 2 strong).
 * Returns 0; -1 out of memory; -2 when a point would need a level deeper than finest
 * (*bad set to that point). */
int qtm_refine_points(qtm_tree *t, size_t n, const uint64_t *pos, int finest, int *level, int radius,
                      int balance, int uniform_level, size_t *bad);
/* uniform_level > 0: additionally every box of that level is a node (a uniform upper
 * bound on box size, for a user size field). */

/* A block of any shape: for point i at level L, shape writes per axis the offsets (in
 * boxes of level L, relative to the point's box) of the boxes to seed as nodes,
 * [seed_lo, seed_hi], and of those that must not be split, [chk_lo, chk_hi]; a point is
 * raised while one of the latter is split, or while shape returns non-zero (no block at
 * that level). The shape may change with L; the initial levels must have a block. */
typedef int (*qtm_block_shape)(void *user, size_t i, int L, int *seed_lo, int *seed_hi, int *chk_lo, int *chk_hi);
int qtm_refine_points_shaped(qtm_tree *t, size_t n, const uint64_t *pos, int finest, int *level, qtm_block_shape shape,
                             void *user, int balance, int uniform_level, size_t *bad);

/* A user size rule (docs/size-field.md): before the points' blocks are seeded, every
 * box for which rule(user, L, k) returns 1 is split, from the root down, so the tree
 * starts from the coarsest subdivision the rule asks for (the fixpoint only adds
 * splits, so it stays met); the rule returns 0 to leave a box, -1 to fail (it keeps
 * its own message). */
typedef int (*qtm_split_rule)(void *user, int L, qtm_key k);
/* Splits in t (d dimensions) every box the rule asks for, from the root down; t NULL:
 * only runs the rule (e.g. to learn how deep it goes). 0, -1 out of memory, -4 the
 * rule failed. */
int qtm_tree_seed_rule(qtm_tree *t, int d, qtm_split_rule rule, void *user);
/* qtm_refine_points_shaped with a size rule (NULL: none); -4 when the rule failed. */
int qtm_refine_points_sized(qtm_tree *t, size_t n, const uint64_t *pos, int finest, int *level, qtm_block_shape shape,
                            void *user, int balance, int uniform_level, qtm_split_rule rule, void *rule_user,
                            size_t *bad);

/* qtm_refine_points with a size rule. */
int qtm_refine_points_radius_sized(qtm_tree *t, size_t n, const uint64_t *pos, int finest, int *level, int radius,
                                   int balance, int uniform_level, qtm_split_rule rule, void *rule_user, size_t *bad);

/* Key of the level-L box containing point i. */
qtm_key qtm_point_box(int d, const uint64_t *pos_i, int finest, int L);

#endif
