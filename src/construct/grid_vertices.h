/* Vertex numbering without a hash table.
 *
 * Every vertex of the (unwarped) quadtree subdivision, except those on the root's top
 * and right sides, is owned by exactly one leaf: the leaf containing the point just
 * above and to the right of it. A leaf owns its lower-left corner and the midpoints of
 * its split bottom and left sides, which are the anchors of its children 0, 1 and 2, so
 * their Morton keys (at the vertex level G) fall inside the leaf's key range in that
 * order. Listing them during a Morton-order walk therefore yields all vertex keys
 * already sorted; the root's top and right sides follow (their keys are larger). Every
 * other reference a leaf makes (its other corners and midpoints) has a larger key than
 * its anchor, so it is found by galloping forward from a cursor that moves with the
 * walk: sequential memory access, O(log distance) per lookup. Warped corners are kept
 * in a second sorted list and resolve to the input point. */
#ifndef QTM_GRID_VERTICES_H
#define QTM_GRID_VERTICES_H

#include "../tree/tree_key.h"
#include <stddef.h>
#include <stdint.h>

typedef struct qtm_keylist {
    qtm_key *k;
    size_t n, cap;
} qtm_keylist;

int qtm_keylist_push(qtm_keylist *l, qtm_key k);
void qtm_keylist_free(qtm_keylist *l);
/* Index of key in l at or after *hint (galloping forward), or -1. Moves *hint to the
 * first index whose key is >= key when move is set. */
ptrdiff_t qtm_keylist_find_fwd(const qtm_keylist *l, size_t *hint, qtm_key key, int move);

#endif
