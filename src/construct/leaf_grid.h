/* Triangulation of the leaves of a 2:1 face-balanced quadtree on the grid of box
 * corners and side midpoints (Theorems 1 and 2), with the vertex numbering of
 * src/construct/grid_vertices.h: walk 1 lists the grid vertices in key order and counts,
 * walk 2 emits. A leaf without a warped corner gets its pattern (the best triangulation
 * of the box with its split sides' midpoints, by the construction's rule); a leaf with
 * a corner warped to a point gets the better of the min-max-aspect diagonal
 * triangulation and a centre fan of its actual polygon; a leaf a construction owns
 * (Theorem 2's cells) is left to that construction's hooks. */
#ifndef QTM_LEAF_GRID_H
#define QTM_LEAF_GRID_H

#include "construction.h"
#include "grid_vertices.h"
#include "../geom/polygon_triangulate.h"

/* Box positions, counterclockwise from the lower-left corner, in half-box units. */
enum { QTM_POS_CENTRE = 8 };
extern const int qtm_grid_pos_xy[9][2];

typedef struct qtm_grid_pattern {
    int ntri;
    int centre;               /* uses the box centre */
    int tri[QTM_POLY_MAX][3]; /* box positions */
} qtm_grid_pattern;

typedef enum {
    QTM_GRID_BEST_PATTERNS, /* Theorem 1: the min-max-aspect triangulation (worst 2.5) */
    QTM_GRID_RIGHT_PATTERNS /* Theorem 2: isosceles right triangles only (a centre fan) */
} qtm_grid_rule;

typedef struct qtm_leaf_grid {
    qtm_point_mesh *pm;
    int F;               /* finest tree level in use */
    int G;               /* level of the vertex keys (F + 1: midpoints and centres) */
    qtm_grid_pattern pat[16];
    double warped_bound; /* largest aspect ratio allowed in a box with a warped corner */
    qtm_keylist V;       /* sorted keys (level G) of the grid vertices; vertex n + i */
    qtm_keylist W;       /* sorted keys of the warped corners ... */
    uint32_t *wpt;       /* ... and the input point each one moved to */
    uint8_t *mask;       /* split sides of each leaf, in walk order */
    size_t nleaves;
    size_t vcur, wcur;   /* walk-2 cursors */
    /* Leaves a construction takes over (NULL: none). Both walks visit leaves in Morton
     * order; rewind is called before each. */
    void *owner;
    void (*own_rewind)(void *owner);
    /* walk 1: is the leaf with this anchor the construction's? Then its triangle count
     * and whether its anchor is a vertex */
    int (*own_count)(void *owner, int L, qtm_key anchor, size_t *tris, int *anchor_used);
    /* walk 2: emits the leaf if it is the construction's (*owned = 1) */
    qtm_status (*own_emit)(void *owner, int L, qtm_key b, qtm_key anchor, int *owned);
} qtm_leaf_grid;

/* The 16 box patterns (one per set of split sides) by rule. */
qtm_status qtm_grid_init(qtm_leaf_grid *g, qtm_point_mesh *pm, qtm_grid_rule rule, double warped_bound);
/* After refinement: F and G from the points' levels (checks that nothing is split
 * below the finest point level). */
qtm_status qtm_grid_set_levels(qtm_leaf_grid *g);
/* Morton key (level G) of box position p (qtm_grid_pos_xy) of leaf (L, b). */
qtm_key qtm_grid_position_key(const qtm_leaf_grid *g, int L, qtm_key b, int p);
/* Key (level G) of the lower-left corner of cell (cx, cy) of level L. */
qtm_key qtm_grid_cell_key(const qtm_leaf_grid *g, int L, int64_t cx, int64_t cy);
/* Vertex id of the grid vertex with key k, at or after the walk-2 cursor; -1 if none. */
int qtm_grid_vertex(qtm_leaf_grid *g, qtm_key k, uint32_t *out);
/* The two walks: every leaf's triangles into pm->m (first the n points, then the grid
 * vertices in key order, then centres and construction vertices as they are made). */
qtm_status qtm_grid_emit(qtm_leaf_grid *g);
void qtm_grid_free(qtm_leaf_grid *g);

#endif
