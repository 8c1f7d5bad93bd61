/* The 2^d-tree as a set of split boxes, one sorted key array per level.
 *
 * A box (L, k) is a node of the tree iff L == 0 (the root) or its parent (L-1, k>>d)
 * is split; it is a leaf iff it is a node and not split. Keeping only the split boxes
 * per level makes refinement, 2:1 balance and neighbour lookups array operations
 * (sorts and binary searches), with no per-box allocation. Written once for any
 * d in [1, 3]; the tests run it in 2D and 3D. */
#ifndef QTM_TREE_H
#define QTM_TREE_H

#include "tree_key.h"
#include <stddef.h>

typedef struct qtm_tree {
    int d;
    int nlevels;        /* split boxes may exist at levels 0..nlevels-1 */
    qtm_key **split;    /* split[L]: keys of split boxes at level L (sorted after close) */
    size_t *n, *cap;
    size_t *nsorted;    /* split[L][0..nsorted[L]) is sorted, unique and closed */
    int closed;         /* 1 after qtm_tree_close, 0 after any add */
    int closed_balance; /* balance mode the sorted prefixes were closed under */
    struct qtm_context *ctx; /* set by a caller that wants qtm_tree_close cancellable
                                (its progress callback asked every 4096 keys); NULL */
} qtm_tree;

/* Boxes up to level maxlevel may exist (so splits up to maxlevel-1). Returns 0, or
 * -1 when out of memory or maxlevel is beyond qtm_key_max_level(d). */
int qtm_tree_init(qtm_tree *t, int d, int maxlevel);
void qtm_tree_free(qtm_tree *t);
/* Forgets all splits (keeps the memory). */
void qtm_tree_clear(qtm_tree *t);
/* Marks box (L, k) as split (L < nlevels). Returns 0 or -1 out of memory. */
int qtm_tree_add_split(qtm_tree *t, int L, qtm_key k);
/* Marks the parent of box (L, k) split, i.e. makes (L, k) a node. L >= 1. */
static inline int qtm_tree_add_node(qtm_tree *t, int L, qtm_key k)
{
    return qtm_tree_add_split(t, L - 1, qtm_key_parent(t->d, k));
}
/* Closes the split set: every split box's parent is split (a tree) and, with
 * balance == 1, every split box's 2d face neighbours are nodes (2:1 face balance: no
 * leaf shares a face with a box two levels finer); with balance == 2 all 3^d - 1
 * neighbours, faces, edges and corners (strong balance, paper Sec. 4). The result is
 * the coarsest tree that contains the requested nodes. Incremental: only what was added
 * since the last close is sorted (then merged) and propagated, so closing again after a
 * few additions costs little more than a pass over the arrays. Returns 0, -1 out of
 * memory, or -2 when t->ctx's progress callback asked to stop (the tree is then
 * unclosed: only freeing it is allowed). */
int qtm_tree_close(qtm_tree *t, int balance);

/* Returns the spare capacity of the level arrays (closing reserves room for every
 * box a new split may force): for a tree that is complete and kept a while. */
void qtm_tree_trim(qtm_tree *t);

int qtm_tree_is_split(const qtm_tree *t, int L, qtm_key k);
/* The same, galloping from *hint (an index into level L's array) and leaving there the
 * position of k or of the next larger key: O(log distance) for lookups near the
 * previous one. */
int qtm_tree_is_split_near(const qtm_tree *t, int L, qtm_key k, size_t *hint);
int qtm_tree_is_node(const qtm_tree *t, int L, qtm_key k);
static inline int qtm_tree_is_leaf(const qtm_tree *t, int L, qtm_key k)
{
    return qtm_tree_is_node(t, L, k) && !qtm_tree_is_split(t, L, k);
}
/* Number of leaves. */
size_t qtm_tree_num_leaves(const qtm_tree *t);
/* The leaf containing the box (L, k) (or that box, if it is a leaf), or -1 in *leaf_level
 * when (L, k) is split (the region is covered by finer leaves). */
void qtm_tree_leaf_containing(const qtm_tree *t, int L, qtm_key k, int *leaf_level, qtm_key *leaf);

/* Test oracles (slow, direct definitions). */
/* Sorted and unique per level, every split box's parent split: a valid complete tree
 * whose leaves tile the root exactly (volume sum checked). */
int qtm_tree_is_complete(const qtm_tree *t);
/* No leaf shares a face with a leaf more than one level finer. */
int qtm_tree_is_balanced(const qtm_tree *t);
/* No leaf touches (face, edge or corner) a leaf more than one level finer. */
int qtm_tree_is_strongly_balanced(const qtm_tree *t);

/* Depth-first walk of the leaves in Morton (z-) order. The walk keeps one cursor per
 * level into the split arrays, so "is this child split" costs O(1) amortised, and
 * qtm_walk_is_split looks up boxes near the walk (face neighbours) by galloping from
 * the cursor: O(log distance) instead of O(log n). */
typedef struct qtm_walk {
    const qtm_tree *t;
    size_t cur[128];
} qtm_walk;
/* fn returns 0 to go on, non-zero to stop the walk (that value is returned). */
typedef int (*qtm_leaf_fn)(void *user, qtm_walk *w, int level, qtm_key leaf);
int qtm_tree_walk_leaves(const qtm_tree *t, qtm_leaf_fn fn, void *user);
int qtm_walk_is_split(const qtm_walk *w, int level, qtm_key k);
/* 2D: which sides of leaf (level, b) have a split same-size neighbour across them:
 * bit 0 bottom, 1 right, 2 top, 3 left (sides on the root's boundary are unsplit). */
int qtm_walk_split_sides2(const qtm_walk *w, int level, qtm_key b);

#endif
