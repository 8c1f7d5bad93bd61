/* Internal to Theorem 2 (paper Sec. 3.1): the state shared by theorem2.c (the stages:
 * levels, the refinement with overlap moves) and theorem2_cells.c (grid shifting, the
 * cells each point's construction takes, the Lemma 3 gadget and the ring). */
#ifndef QTM_THEOREM2_H
#define QTM_THEOREM2_H

#include "construction.h"
#include "leaf_grid.h"
#include <stdint.h>

/* Cells taken by the Lemma 3 construction of one point. */
enum { CLAIM_GADGET = 1, CLAIM_RECT = 2, CLAIM_QUIET = 3 };
typedef struct claim {
    uint64_t anchor_lo, anchor_hi; /* key (level G) of the cell's lower-left corner (two
                                      halves: 24 bytes a claim instead of 32) */
    uint32_t point;
    uint8_t role;       /* CLAIM_* */
    uint8_t side;       /* CLAIM_RECT: 0 bottom, 1 right, 2 top, 3 left of G */
    uint8_t anchor_used;/* the cell's lower-left corner is a vertex of the construction */
    uint8_t level;
} claim;

typedef struct theorem2 {
    qtm_leaf_grid g;     /* the leaves no construction takes, and the vertex numbering */
    qtm_point_mesh *pm;
    int lean;            /* for the reduction: coarser levels first and the table gadgets
                            (docs/nonobtuse.md secs. 3-4); 0 (--raw): the construction of
                            docs/theorem2.md as it was */
    uint8_t *from;       /* 2 per point: the coarsest levels of its coarse and of its
                            shifted construction (qtm__t2_place; one array: one cache miss) */
    uint8_t *safe;       /* 2 per point: the levels from which its coarse and its shifted
                            construction provably meet no other point's (the max-norm
                            separation of docs/theorem2.md); coarser levels are tried first
                            and kept when no two constructions overlap */
    claim *claims;       /* the cells each point's construction takes, sorted */
    size_t nclaims, ccur;
} theorem2;

int qtm__t2_place(const theorem2 *s, size_t i, int L, int64_t y[2], int64_t c[2]);
int qtm__t2_block_shape(void *user, size_t i, int L, int *seed_lo, int *seed_hi, int *chk_lo, int *chk_hi);
qtm_status qtm__t2_build_claims(theorem2 *s);
/* Marks in hit[] (n bytes, zeroed first) every point whose construction at its current
 * level shares a cell with another point's construction of the same level; returns
 * the number of points marked, -1 out of memory. */
long qtm__t2_find_overlaps(const theorem2 *s, uint8_t *hit);
const claim *qtm__t2_claim_of(theorem2 *s, int L, qtm_key anchor);
qtm_status qtm__t2_emit_gadget(theorem2 *s, const claim *cl);
qtm_status qtm__t2_emit_rect(theorem2 *s, int L, qtm_key b, const claim *cl);

#endif
