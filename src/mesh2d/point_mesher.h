/* Internal to the point mesher (Theorems 1 and 2): the state shared by
 * aspect_mesher.c (pipeline, refinement, vertex numbering, Theorem 1 warping) and
 * nonobtuse_construction.c (Theorem 2's grid shifting and Lemma 3 gadget). */
#ifndef QTM_POINT_MESHER_H
#define QTM_POINT_MESHER_H

#include "../core.h"
#include "../tree/root_box.h"
#include "../tree/tree.h"
#include "grid_vertices.h"
#include "polygon_triangulate.h"
#include <stdint.h>

/* Box positions, counterclockwise from the lower-left corner, in half-box units. */
enum { POS_CENTRE = 8 };
extern const int qtm__pm_pos_xy[9][2];

#define ASPECT_BOUND 4.0

typedef struct pattern {
    int ntri;
    int centre;               /* uses the box centre */
    int tri[QTM_POLY_MAX][3]; /* box positions */
} pattern;

/* Theorem 2: cells taken by the Lemma 3 construction of one point. */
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

typedef struct mesher {
    qtm_context *ctx;
    const qtm_options *opt;
    size_t n;
    const double *pts;
    qtm_root root;
    int F;          /* finest tree level in use */
    int G;          /* level of the vertex keys (F + 1: midpoints and centres) */
    qtm_tree tree;
    uint64_t *pos;  /* n*2 integer coordinates at level root.finest */
    int *level;
    qtm_mesh *m;
    pattern pat[16];
    qtm_keylist V;       /* sorted keys (level G) of the grid vertices; vertex n + i */
    qtm_keylist W;       /* sorted keys of the warped corners ... */
    uint32_t *wpt;       /* ... and the input point each one moved to */
    uint8_t *mask;       /* split sides of each leaf, in walk order */
    size_t nleaves;
    size_t vcur, wcur;     /* walk-2 cursors */
    int nonobtuse;       /* Theorem 2 instead of Theorem 1 */
    int lean;            /* Theorem 2 for the reduction: coarser levels first and the
                            table gadgets (docs/nonobtuse.md secs. 3-4); 0 (--raw): the
                            construction of docs/theorem2.md as it was */
    int uniform_level;   /* max_size: every box of this level is a node (0: off) */
    struct qtm_size_split *size_rule; /* the user's size field as a split rule (NULL: none) */
    uint8_t *from;       /* nonobtuse, 2 per point: the coarsest levels of its coarse and of its
                            shifted construction (qtm__pm_place; one array: one cache miss) */
    uint8_t *safe;       /* nonobtuse, 2 per point: the levels from which its coarse and its
                            shifted construction provably meet no other point's (the
                            max-norm separation of docs/theorem2.md); coarser levels are
                            tried first and kept when no two constructions overlap */
    claim *claims;       /* nonobtuse: the cells each point's construction takes, sorted */
    size_t nclaims, ccur;
} mesher;


qtm_status qtm__pm_nomem(mesher *s);
/* Morton key (level G) of box position p (qtm__pm_pos_xy) of leaf (L, b). */
qtm_key qtm__pm_position_key(const mesher *s, int L, qtm_key b, int p);
/* Appends a triangle; -1 out of memory. */
int qtm__pm_emit(mesher *s, uint32_t a, uint32_t b, uint32_t c);

/* Theorem 2 (nonobtuse_construction.c). */
int qtm__pm_place(const mesher *s, size_t i, int L, int64_t y[2], int64_t c[2]);
int qtm__pm_block_shape(void *user, size_t i, int L, int *seed_lo, int *seed_hi, int *chk_lo, int *chk_hi);
qtm_status qtm__pm_build_claims(mesher *s);
/* Marks in hit[] (n bytes, zeroed first) every point whose construction at its current
 * level shares a cell with another point's construction of the same level; returns
 * the number of points marked, -1 out of memory. */
long qtm__pm_find_overlaps(const mesher *s, uint8_t *hit);
const claim *qtm__pm_claim_of(mesher *s, int L, qtm_key anchor);
qtm_status qtm__pm_emit_gadget(mesher *s, const claim *cl);
qtm_status qtm__pm_emit_rect(mesher *s, int L, qtm_key b, const claim *cl);

#endif
