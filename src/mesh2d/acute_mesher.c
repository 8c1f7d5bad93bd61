/* Theorem 4 (paper Sec. 4): acute triangulations from a strongly balanced quadtree and
 * the acute tiles (acute_tiles.h); each input point is a vertex of a point block, 2x2
 * boxes of the tree triangulated as one (acute_block.h), or, only when the tests ask
 * for it (qtm__mesh_acute_force_k), of a point tile placed by grid shifting with a
 * local shifted quadtree, the earlier construction (docs/theorem4.md).
 *
 * Every face of the output is one of the nine tiles of Lemma 5, a point block or (grid
 * shifting) the point tile, placed on a square leaf whose four sides are each labelled
 *   b  when a leaf of the same size shares it exactly (or it is on the root's boundary),
 *   a  when two leaves of half the size cover it,
 *   c  when it is one half of a side of a leaf of twice the size;
 * anything else is an internal error (the construction guarantees one of the three).
 * For a tree and the point blocks (whose boxes are leaves of the tree) the labels are
 * read off the tree and the tiles emitted during its Morton-order walk (emit_stream);
 * the grid-shifted blocks are not aligned to their own size, so for them the leaves
 * are collected as squares on one lattice (level V of the root box, sides 2^e lattice
 * units) and labelled from that leaf set (emit_all).
 * Tiles glue because a side's deformed vertices depend only on its label: a vertex is
 * named by its undeformed position in units of 1/12 lattice unit and created once (hash
 * map), so both tiles get the same id and bit-identical coordinates; during the walk a
 * name is dropped once no later leaf can touch it (docs/theorem4.md, Sec. 1a). */
#include "acute_mesher.h"
#include "acute_block.h"
#include "acute_tiles.h"
#include "key_map.h"
#include "../geom/nearest.h"
#include "../geom/predicates.h"
#include "../tree/point_refine.h"
#include "../tree/root_box.h"
#include "../tree/size_split.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

static qtm_key pack2(uint64_t x, uint64_t y) { return (qtm_key)x | ((qtm_key)y << 64); }

/* ---- the leaf set ---- */
#define NO_POINT UINT32_MAX

typedef struct aleaf {
    uint64_t x, y;  /* lower-left corner, lattice units */
    uint32_t point; /* input point carried by this leaf's point tile, or NO_POINT */
    uint8_t e;      /* side 2^e lattice units */
    uint8_t dead;   /* replaced by a shifted block */
} aleaf;

typedef struct abuild {
    qtm_context *ctx;
    int V;             /* lattice level: unit = side / 2^V */
    double origin[2];
    double side;
    double unit;       /* lattice unit, side / 2^V (set by emit_stream / emit_all) */
    aleaf *leaf;
    size_t nleaf, capleaf;
    qtm_kmap lmap;         /* corner -> leaf index */
    qtm_kmap vmap;         /* vertex name (12 * undeformed position) -> vertex id */
    qtm_acute_tile_inst *tiles;    /* placed tile per label string (base-3 code), */
    unsigned char tile_state[81];  /* made on first use: 0 not yet, 1 made, 2 none */
    qtm_acute_block_cells cells;   /* the point block's cells, for qtm_acute_block_find */
    qtm_mesh *m;
    size_t n;          /* input points (vertices 0..n-1) */
    const double *pts;
    size_t max_vertices; /* 0: none (counts Steiner vertices) */
} abuild;

static qtm_status nomem(abuild *b)
{
    if (b->m && b->m->nv >= UINT32_MAX - 1)
        return qtm__fail(b->ctx, QTM_ERR_LIMIT, "the mesh would have more than 2^32 vertices");
    return qtm__fail(b->ctx, QTM_ERR_NOMEM, "out of memory in the acute mesher");
}

static int add_leaf(abuild *b, uint64_t x, uint64_t y, int e, uint32_t point)
{
    if (b->nleaf == b->capleaf) {
        size_t cap = b->capleaf ? 2 * b->capleaf : 4096;
        aleaf *l = realloc(b->leaf, cap * sizeof *l);
        if (!l)
            return -1;
        b->leaf = l;
        b->capleaf = cap;
    }
    if (b->nleaf >= UINT32_MAX - 1)
        return -1;
    aleaf *l = &b->leaf[b->nleaf];
    l->x = x;
    l->y = y;
    l->e = (uint8_t)e;
    l->point = point;
    l->dead = 0;
    if (qtm_kmap_put(&b->lmap, pack2(x, y), (uint32_t)b->nleaf))
        return -1;
    b->nleaf++;
    return 0;
}

/* Is there a live leaf with corner (x, y) and side 2^e?  Coordinates may be out of the
 * lattice (then no). */
static int leaf_is(const abuild *b, int64_t x, int64_t y, int e)
{
    int64_t N = (int64_t)1 << b->V;
    if (x < 0 || y < 0 || x >= N || y >= N || e < 0)
        return 0;
    uint32_t i;
    if (!qtm_kmap_get(&b->lmap, pack2((uint64_t)x, (uint64_t)y), &i))
        return 0;
    return !b->leaf[i].dead && b->leaf[i].e == e;
}

/* Label of side `side` (0 top, 1 right, 2 bottom, 3 left) of leaf l, or 0 if the
 * neighbours across it fit none of a, b, c. */
static char side_label(const abuild *b, const aleaf *l, int side)
{
    int e = l->e;
    int64_t s = (int64_t)1 << e, h = s / 2, x = (int64_t)l->x, y = (int64_t)l->y, N = (int64_t)1 << b->V;
    switch (side) {
    case 0: /* top */
        if (y + s == N || leaf_is(b, x, y + s, e))
            return 'b';
        if (e > 0 && leaf_is(b, x, y + s, e - 1) && leaf_is(b, x + h, y + s, e - 1))
            return 'a';
        if (leaf_is(b, x, y + s, e + 1) || leaf_is(b, x - s, y + s, e + 1))
            return 'c';
        return 0;
    case 1: /* right */
        if (x + s == N || leaf_is(b, x + s, y, e))
            return 'b';
        if (e > 0 && leaf_is(b, x + s, y, e - 1) && leaf_is(b, x + s, y + h, e - 1))
            return 'a';
        if (leaf_is(b, x + s, y, e + 1) || leaf_is(b, x + s, y - s, e + 1))
            return 'c';
        return 0;
    case 2: /* bottom */
        if (y == 0 || leaf_is(b, x, y - s, e))
            return 'b';
        if (e > 0 && leaf_is(b, x, y - h, e - 1) && leaf_is(b, x + h, y - h, e - 1))
            return 'a';
        if (leaf_is(b, x, y - 2 * s, e + 1) || leaf_is(b, x - s, y - 2 * s, e + 1))
            return 'c';
        return 0;
    default: /* left */
        if (x == 0 || leaf_is(b, x - s, y, e))
            return 'b';
        if (e > 0 && leaf_is(b, x - h, y, e - 1) && leaf_is(b, x - h, y + h, e - 1))
            return 'a';
        if (leaf_is(b, x - 2 * s, y, e + 1) || leaf_is(b, x - 2 * s, y - s, e + 1))
            return 'c';
        return 0;
    }
}

static double lattice_coord(const abuild *b, int a, double X)
{
    return b->origin[a] + X * b->unit;
}

static int new_vertex(abuild *b, double x, double y, uint32_t *id)
{
    qtm_mesh *m = b->m;
    if (m->nv >= UINT32_MAX - 1 || qtm__mesh_reserve_vertices(m, m->nv + 1))
        return -1;
    m->coords[2 * m->nv] = x;
    m->coords[2 * m->nv + 1] = y;
    *id = (uint32_t)m->nv++;
    return 0;
}

static int emit(abuild *b, uint32_t p, uint32_t q, uint32_t r)
{
    return qtm__mesh_add_triangle(b->m, p, q, r);
}

/* Undeformed position of perimeter key k (units of 1/12 side) in the unit box. */
static void key_position(int k, int *px, int *py)
{
    if (k < 12) {
        *px = k;
        *py = 0;
    } else if (k < 24) {
        *px = 12;
        *py = k - 12;
    } else if (k < 36) {
        *px = 36 - k;
        *py = 12;
    } else {
        *px = 0;
        *py = 48 - k;
    }
}

#define QUALITY_CHECK 1.6665 /* < 5/3 */

/* Emits triangles tri[0..nt) over vertex ids id[] of a tile on a square of side 2^e
 * lattice units.  Every triangle is checked as it is made (exact orientation; aspect in
 * floating point, scale-free): the tiles are exact, this guards the rounding of their
 * vertices to doubles and the moved point vertex.  aspect <= QUALITY_CHECK also gives
 * every angle in [asin(1/1.6665), 2 atan(1.6665/2)] = [36.874, 79.6] degrees. */
static qtm_status emit_checked(abuild *b, const uint32_t *id, const int (*tri)[3], int nt, int e)
{
    const double *co = b->m->coords;
    double scale = ldexp(1.0, -ilogb(ldexp(b->side, e - b->V)));
    for (int k = 0; k < nt; k++) {
        const double *P = &co[2 * id[tri[k][0]]], *Q = &co[2 * id[tri[k][1]]], *R = &co[2 * id[tri[k][2]]];
        double u0 = (Q[0] - P[0]) * scale, u1 = (Q[1] - P[1]) * scale;
        double v0 = (R[0] - P[0]) * scale, v1 = (R[1] - P[1]) * scale;
        double w0 = v0 - u0, w1 = v1 - u1;
        double cr = u0 * v1 - u1 * v0;
        double lu = u0 * u0 + u1 * u1, lv = v0 * v0 + v1 * v1, lw = w0 * w0 + w1 * w1;
        double lmax = lu > lv ? (lu > lw ? lu : lw) : (lv > lw ? lv : lw);
        if (qtm_pred_orient2d(P, Q, R) <= 0 || !(lmax <= QUALITY_CHECK * cr))
            return qtm__fail(b->ctx, QTM_ERR_INTERNAL,
                             "internal error: acute tile triangle at (%.17g, %.17g) has aspect %.6g (rounding?)", P[0],
                             P[1], cr > 0 ? lmax / cr : INFINITY);
        if (emit(b, id[tri[k][0]], id[tri[k][1]], id[tri[k][2]]))
            return nomem(b);
    }
    return QTM_OK;
}

/* The vertex named by undeformed position (nx, ny) (1/12 lattice units): found, or
 * created at lattice coordinates (X, Y). */
static int named_vertex(abuild *b, uint64_t nx, uint64_t ny, double X, double Y, uint32_t *id)
{
    int found;
    qtm_kentry *slot = qtm_kmap_slot(&b->vmap, pack2(nx, ny), &found);
    if (!slot)
        return -1;
    if (found) {
        *id = slot->v;
        return 0;
    }
    if (new_vertex(b, lattice_coord(b, 0, X), lattice_coord(b, 1, Y), id))
        return -1;
    slot->v = *id;
    return 0;
}

/* The point block whose lower-left box is (x, y) with side s = 2^e lattice units
 * (docs/theorem4.md, Sec. 2): a 2x2 block of boxes carrying input point `point`,
 * triangulated by the variant of acute_block.h whose cell contains the point's offset.
 * Its four boxes stay leaves of the tree, so the twelve boxes around see b sides; the
 * caller has checked that the four are leaves whose eight outer sides are b. */
static qtm_status emit_block(abuild *b, uint64_t x0, uint64_t y0, int e, uint32_t point)
{
    const uint64_t s = (uint64_t)1 << e;
    const double *p = &b->pts[2 * point];
    double side2 = ldexp(b->side, e + 1 - b->V); /* block side */
    double d[2];
    for (int a = 0; a < 2; a++)
        d[a] = (p[a] - lattice_coord(b, a, (double)(a ? y0 : x0) + (double)s)) / side2;
    qtm_acute_block_inst t;
    if (qtm_acute_block_find(&b->cells, d[0], d[1], &t))
        return qtm__fail(b->ctx, QTM_ERR_INTERNAL, "internal error: point %lu is too far from its block's centre",
                         (unsigned long)point + 1);
    uint32_t id[QTM_ACUTE_BLOCK_MAX_VERTS];
    for (int i = 0; i < t.nv; i++) {
        double X = (double)x0 + 2.0 * t.v[i][0] * (double)s, Y = (double)y0 + 2.0 * t.v[i][1] * (double)s;
        if (i == t.point_vertex) {
            /* the input point replaces the vertex: check it is within its cell */
            for (int a = 0; a < 2; a++) {
                double c = lattice_coord(b, a, a ? Y : X);
                if (!(fabs(p[a] - c) <= t.r * side2))
                    return qtm__fail(b->ctx, QTM_ERR_INTERNAL,
                                     "internal error: point %lu is not within its cell of the point block",
                                     (unsigned long)point + 1);
            }
            id[i] = point;
        } else if (i >= QTM_ACUTE_BLOCK_NB) {
            if (new_vertex(b, lattice_coord(b, 0, X), lattice_coord(b, 1, Y), &id[i]))
                return nomem(b);
        } else {
            /* boundary vertex at a multiple of s/3: named like the b sides around */
            uint64_t nx = 12 * x0 + 4 * s * (uint64_t)t.six[i][0], ny = 12 * y0 + 4 * s * (uint64_t)t.six[i][1];
            if (t.six[i][0] % 3 == 0 && t.six[i][1] % 3 == 0) { /* box corner: exact lattice point */
                X = (double)(x0 + s * (uint64_t)(t.six[i][0] / 3));
                Y = (double)(y0 + s * (uint64_t)(t.six[i][1] / 3));
            }
            if (named_vertex(b, nx, ny, X, Y, &id[i]))
                return nomem(b);
        }
    }
    if (b->max_vertices && b->m->nv - b->n > b->max_vertices)
        return qtm__fail_vertex_limit(b->ctx, "the mesh needs more than the vertex limit of %zu",
                         b->max_vertices);
    return emit_checked(b, id, t.tri, t.nt, e);
}

/* The labels of leaf l from the leaf set; 0, with an error set, if a side has none. */
static qtm_status leafset_labels(abuild *b, const aleaf *l, char lab[4])
{
    for (int side = 0; side < 4; side++) {
        lab[side] = side_label(b, l, side);
        if (!lab[side])
            return qtm__fail(b->ctx, QTM_ERR_INTERNAL,
                             "internal error: leaf (%llu, %llu, 2^%d) has no label on side %d (not strongly balanced)",
                             (unsigned long long)l->x, (unsigned long long)l->y, l->e, side);
    }
    return QTM_OK;
}

/* The placed tile for labels lab, made once per label string (placing one costs about
 * as much as emitting it); NULL if there is none (an internal error) or, with b->tiles
 * still NULL, out of memory. */
static const qtm_acute_tile_inst *cached_tile(abuild *b, const char lab[4])
{
    if (!b->tiles && !(b->tiles = malloc(81 * sizeof *b->tiles)))
        return NULL;
    int code = 0;
    for (int i = 0; i < 4; i++) {
        if (lab[i] < 'a' || lab[i] > 'c')
            return NULL;
        code = 3 * code + (lab[i] - 'a');
    }
    if (!b->tile_state[code])
        b->tile_state[code] = qtm_acute_tile_get(lab, &b->tiles[code]) ? 2 : 1;
    return b->tile_state[code] == 1 ? &b->tiles[code] : NULL;
}

/* The tile of labels lab (top, right, bottom, left) on leaf l. */
static qtm_status emit_leaf(abuild *b, const aleaf *l, const char lab[4])
{
    qtm_acute_tile_inst pt;
    const qtm_acute_tile_inst *tp;
    if (l->point != NO_POINT) {
        if (memcmp(lab, "bbbb", 4) != 0)
            return qtm__fail(b->ctx, QTM_ERR_INTERNAL, "internal error: the box of point %lu is not a bbbb box",
                             (unsigned long)l->point + 1);
        qtm_acute_point_tile_get(&pt);
        tp = &pt;
    } else if (!(tp = cached_tile(b, lab))) {
        return b->tiles ? qtm__fail(b->ctx, QTM_ERR_INTERNAL, "internal error: no acute tile for labels %c%c%c%c",
                                    lab[0], lab[1], lab[2], lab[3])
                        : nomem(b);
    }
    const qtm_acute_tile_inst *t = tp;
    const uint64_t s = (uint64_t)1 << l->e;
    const double sd = (double)s; /* products by a power of two are exact: as ldexp */
    uint32_t id[QTM_ACUTE_MAX_VERTS];
    for (int i = 0; i < t->nv; i++) {
        if (i == t->point_vertex) {
            /* the input point replaces the centre: check it is within delta */
            double lsz = ldexp(b->side, l->e - b->V);
            for (int a = 0; a < 2; a++) {
                double c = lattice_coord(b, a, (double)(a ? l->y : l->x) + 0.5 * (double)s);
                if (!(fabs(b->pts[2 * l->point + a] - c) <= t->delta[i] * lsz))
                    return qtm__fail(b->ctx, QTM_ERR_INTERNAL,
                                     "internal error: point %lu is not within delta of its tile's centre",
                                     (unsigned long)l->point + 1);
            }
            id[i] = l->point;
            continue;
        }
        if (i >= t->nb) { /* interior Steiner vertex of this tile */
            double X = (double)l->x + t->v[i][0] * sd, Y = (double)l->y + t->v[i][1] * sd;
            if (new_vertex(b, lattice_coord(b, 0, X), lattice_coord(b, 1, Y), &id[i]))
                return nomem(b);
            continue;
        }
        int px, py;
        key_position(t->key[i], &px, &py);
        uint64_t nx = 12 * l->x + s * (uint64_t)px, ny = 12 * l->y + s * (uint64_t)py;
        int found;
        qtm_kentry *slot = qtm_kmap_slot(&b->vmap, pack2(nx, ny), &found);
        if (!slot)
            return nomem(b);
        if (found) {
            id[i] = slot->v;
            continue;
        }
        double X, Y;
        if ((px == 0 || px == 12) && (py == 0 || py == 12)) { /* corner: exact lattice point */
            X = (double)(l->x + s * (uint64_t)(px / 12));
            Y = (double)(l->y + s * (uint64_t)(py / 12));
        } else {
            X = (double)l->x + t->v[i][0] * sd;
            Y = (double)l->y + t->v[i][1] * sd;
        }
        if (new_vertex(b, lattice_coord(b, 0, X), lattice_coord(b, 1, Y), &id[i]))
            return nomem(b);
        slot->v = id[i];
    }
    if (b->max_vertices && b->m->nv - b->n > b->max_vertices)
        return qtm__fail_vertex_limit(b->ctx, "the mesh needs more than the vertex limit of %zu",
                         b->max_vertices);
    return emit_checked(b, id, t->tri, t->nt, l->e);
}

static qtm_status emit_all(abuild *b)
{
    b->unit = ldexp(b->side, -b->V);
    for (size_t i = 0; i < b->nleaf; i++) {
        if (b->leaf[i].dead)
            continue;
        char lab[4];
        qtm_status st = leafset_labels(b, &b->leaf[i], lab);
        if (st == QTM_OK)
            st = emit_leaf(b, &b->leaf[i], lab);
        if (st != QTM_OK)
            return st;
        if (qtm__tick(b->ctx, "triangulate", 0.5 + 0.5 * (double)i / (double)b->nleaf))
            return qtm__fail(b->ctx, QTM_ERR_CANCELLED, "cancelled");
    }
    return QTM_OK;
}

typedef struct walk_add {
    abuild *b;
    int fail;
} walk_add;

static int add_tree_leaf(void *user, qtm_walk *w, int L, qtm_key k)
{
    (void)w;
    walk_add *wa = user;
    uint64_t X[2];
    qtm_key_decode(2, k, X);
    int sh = wa->b->V - L;
    if (add_leaf(wa->b, X[0] << sh, X[1] << sh, sh, NO_POINT)) {
        wa->fail = 1;
        return 1;
    }
    return 0;
}

static void abuild_free(abuild *b)
{
    free(b->leaf);
    qtm_kmap_free(&b->lmap);
    qtm_kmap_free(&b->vmap);
    free(b->tiles);
    b->tiles = NULL;
}

/* ---- streaming: the tiles straight from the tree walk ----
 *
 * When every face is a leaf of the tree itself (a plain tree, or the point blocks, whose
 * boxes are leaves), the leaves are labelled from the tree and emitted during its
 * depth-first walk, in Morton order, with no leaf array and no corner map.  The vertex
 * names then need to be kept only while a later leaf can still use them: a name lies on
 * the boundary of the leaves that use it, so once every lattice cell touching it has
 * been walked it is dead; in Morton order the cells walked are those with a key below
 * the end of the current leaf, and the largest key among the (up to four) cells
 * touching a point is that of the cell at its upper right (clipped to the root).  Dead
 * names are swept out when the map has doubled, so it holds about the walk's frontier
 * instead of every boundary vertex (at 1e5 points: 1.5e7 names, ~300 MB, before). */

/* A box of a point block: its Morton key at the lattice level, its level, and
 * 4 * point + box (0 its lower-left box, 1..3 the others). */
typedef struct block_box {
    qtm_key key;
    uint32_t tag;
    int level;
} block_box;

static int block_box_cmp(const void *a, const void *b)
{
    const block_box *p = a, *q = b;
    return (p->key > q->key) - (p->key < q->key);
}

typedef struct astream {
    abuild *b;
    block_box *boxes;  /* the point blocks' boxes, by key: the walk meets them in order */
    size_t nboxes, next_box;
    size_t done, nleaves;
    size_t sweep_at;   /* sweep the names when the map holds this many */
    qtm_kentry *scratch;   /* the survivors of a sweep */
    size_t nscratch;
    qtm_status st;
} astream;

/* Label of side `side` (0 top, 1 right, 2 bottom, 3 left) of leaf (L, c) of the walk's
 * tree: b for a same-size leaf (or the root's boundary), a for a split neighbour whose
 * two children along the side are leaves, c when the neighbour's parent is a leaf; 0 if
 * none of these (the tree is not strongly balanced). */
static char tree_label(const qtm_walk *w, int L, qtm_key k, const uint64_t c[2], int side)
{
    static const unsigned near[4][2] = {{0, 1}, {0, 2}, {2, 3}, {1, 3}}; /* children along the side */
    const uint64_t last = ((uint64_t)1 << L) - 1;
    const qtm_key one = qtm_key2_xunit(0);
    qtm_key nk; /* the neighbour's key by Morton arithmetic: no encoding per side */
    switch (side) {
    case 0:
        if (c[1] == last)
            return 'b';
        nk = qtm_key2_add_y(k, one << 1);
        break;
    case 1:
        if (c[0] == last)
            return 'b';
        nk = qtm_key2_add_x(k, one);
        break;
    case 2:
        if (c[1] == 0)
            return 'b';
        nk = qtm_key2_sub_y(k, one << 1);
        break;
    default:
        if (c[0] == 0)
            return 'b';
        nk = qtm_key2_sub_x(k, one);
        break;
    }
    if (qtm_walk_is_split(w, L, nk))
        return qtm_walk_is_split(w, L + 1, qtm_key_child(2, nk, near[side][0])) ||
                       qtm_walk_is_split(w, L + 1, qtm_key_child(2, nk, near[side][1]))
                   ? 0
                   : 'a';
    if ((nk >> 2) == (k >> 2) || qtm_walk_is_split(w, L - 1, nk >> 2))
        return 'b'; /* a sibling, or its parent is split: a leaf of the same size */
    return L >= 2 && qtm_walk_is_split(w, L - 2, nk >> 4) ? 'c' : 0;
}

static qtm_status tree_labels(abuild *b, const qtm_walk *w, int L, qtm_key k, const uint64_t c[2], char lab[4])
{
    for (int side = 0; side < 4; side++) {
        lab[side] = tree_label(w, L, k, c, side);
        if (!lab[side])
            return qtm__fail(b->ctx, QTM_ERR_INTERNAL,
                             "internal error: leaf (%llu, %llu) of level %d has no label on side %d (not strongly "
                             "balanced)",
                             (unsigned long long)c[0], (unsigned long long)c[1], L, side);
    }
    return QTM_OK;
}

/* The point block whose lower-left box is leaf (L, c): its four boxes must be leaves of
 * level L, and the eight sides to the outside b (docs/theorem4.md, Sec. 2.1). */
static int block_fits_tree(const qtm_walk *w, int L, const uint64_t c[2])
{
    static const int outer[4][2] = {{2, 3}, {1, 2}, {0, 3}, {0, 1}}; /* sides to the outside, per box */
    for (int q = 0; q < 4; q++) {
        uint64_t cq[2] = {c[0] + (uint64_t)(q & 1), c[1] + (uint64_t)(q >> 1)};
        qtm_key k = qtm_key_encode(2, cq);
        if (L < 1 || qtm_walk_is_split(w, L, k) || !qtm_walk_is_split(w, L - 1, k >> 2) ||
            tree_label(w, L, k, cq, outer[q][0]) != 'b' || tree_label(w, L, k, cq, outer[q][1]) != 'b')
            return 0;
    }
    return 1;
}

/* Sweeps no sooner than this (names alive at once on uniform points: about 2900 at
 * 1e4, 7400 at 1e5, 13000 at 3e5: the walk's frontier, ~sqrt of the leaves). */
#define SWEEP_MIN ((size_t)1 << 13)

/* Drops the vertex names no leaf from Morton key `walked` (lattice level V) on can
 * use, and sizes the map for twice the survivors. */
static int sweep_names(astream *as, qtm_key walked)
{
    abuild *b = as->b;
    qtm_kmap *m = &b->vmap;
    const uint64_t last = ((uint64_t)1 << b->V) - 1;
    if (as->nscratch < m->n) {
        free(as->scratch);
        as->nscratch = 0;
        if (!(as->scratch = malloc(m->n * sizeof *as->scratch)))
            return -1;
        as->nscratch = m->n;
    }
    /* cell c is walked iff its Morton key is below `walked`, the first cell not
     * walked, w: compare in the axis of the highest differing bit (y wins a tie: its
     * bits sit above x's) instead of encoding every key */
    const qtm_key total = (qtm_key)1 << (2 * b->V);
    uint64_t w[2] = {0, 0};
    if (walked < total)
        qtm_key_decode(2, walked, w);
    size_t live = 0;
    for (size_t i = 0; i < m->cap && walked < total; i++) {
        if (qtm_kentry_empty(&m->e[i]))
            continue;
        uint64_t cx = m->e[i].lo / 12, cy = m->e[i].hi / 12;
        cx = cx < last ? cx : last;
        cy = cy < last ? cy : last;
        uint64_t dx = cx ^ w[0], dy = cy ^ w[1];
        int walked_cell = (dy >= dx || dy > (dx ^ dy)) ? cy < w[1] : cx < w[0]; /* msb(dy) >= msb(dx)? */
        if (!walked_cell)
            as->scratch[live++] = m->e[i];
    }
    /* next sweep after half the survivors more (at least SWEEP_MIN / 2): the table
     * stays at 2.7 to 5.3 times the survivors and a sweep costs a few slots per name */
    as->sweep_at = live + (live / 2 > SWEEP_MIN / 2 ? live / 2 : SWEEP_MIN / 2);
    size_t cap = 1024;
    while (cap < 2 * (as->sweep_at + 1))
        cap *= 2;
    if (cap != m->cap) { /* reused when the size stays: no fresh pages per sweep */
        qtm_kentry *e = malloc(cap * sizeof *e);
        if (!e)
            return -1;
        free(m->e);
        m->e = e;
        m->cap = cap;
    }
    for (size_t i = 0; i < cap; i++)
        m->e[i].lo = m->e[i].hi = UINT64_MAX;
    m->n = 0;
    for (size_t i = 0; i < live; i++)
        if (qtm_kmap_put(m, pack2(as->scratch[i].lo, as->scratch[i].hi), as->scratch[i].v))
            return -1;
    return 0;
}

static int stream_leaf(void *user, qtm_walk *w, int L, qtm_key k)
{
    astream *as = user;
    abuild *b = as->b;
    uint64_t c[2];
    qtm_key_decode(2, k, c);
    int e = b->V - L;
    uint64_t x = c[0] << e, y = c[1] << e;
    qtm_key start = k << (2 * e); /* the leaf's first lattice cell */
    if (as->next_box < as->nboxes && as->boxes[as->next_box].key < start) {
        as->st = qtm__fail(b->ctx, QTM_ERR_INTERNAL, "internal error: a box of the block of point %lu is not a leaf",
                           (unsigned long)as->boxes[as->next_box].tag / 4 + 1);
        return 1;
    }
    if (as->next_box < as->nboxes && as->boxes[as->next_box].key == start) {
        const block_box *bb = &as->boxes[as->next_box++];
        uint32_t point = bb->tag / 4, q = bb->tag % 4;
        if (bb->level != L)
            as->st = qtm__fail(b->ctx, QTM_ERR_INTERNAL, "internal error: a box of the block of point %lu is not a leaf",
                               (unsigned long)point + 1);
        else if (q == 0) {
            if (!block_fits_tree(w, L, c))
                as->st = qtm__fail(b->ctx, QTM_ERR_INTERNAL,
                                   "internal error: the block of point %lu is not four boxes with same-size neighbours",
                                   (unsigned long)point + 1);
            else
                as->st = emit_block(b, x, y, e, point);
        }
    } else {
        char lab[4];
        as->st = tree_labels(b, w, L, k, c, lab);
        if (as->st == QTM_OK) {
            aleaf l = {x, y, NO_POINT, (uint8_t)e, 0};
            as->st = emit_leaf(b, &l, lab);
        }
    }
    if (as->st != QTM_OK)
        return 1;
    if (b->vmap.n >= as->sweep_at && sweep_names(as, (k + 1) << (2 * e))) {
        as->st = nomem(b);
        return 1;
    }
    as->done++;
    if (qtm__tick(b->ctx, "triangulate", 0.5 + 0.5 * (double)as->done / (double)as->nleaves)) {
        as->st = qtm__fail(b->ctx, QTM_ERR_CANCELLED, "cancelled");
        return 1;
    }
    return 0;
}

/* Emits every leaf of the closed tree t (lattice level b->V), each point block of
 * as->boxes as one piece. */
static qtm_status emit_stream(abuild *b, const qtm_tree *t, astream *as)
{
    as->b = b;
    as->st = QTM_OK;
    as->sweep_at = SWEEP_MIN;
    b->unit = ldexp(b->side, -b->V);
    as->nleaves = qtm_tree_num_leaves(t);
    qtm_tree_walk_leaves(t, stream_leaf, as);
    free(as->scratch);
    as->scratch = NULL;
    if (as->st == QTM_OK && as->next_box != as->nboxes)
        as->st = qtm__fail(b->ctx, QTM_ERR_INTERNAL, "internal error: %zu of the %zu point block boxes are not leaves",
                           as->nboxes - as->next_box, as->nboxes);
    return as->st;
}

/* Deepest leaf level of a closed tree. */
static int tree_depth(const qtm_tree *t)
{
    int V = 0;
    for (int L = 0; L < t->nlevels; L++)
        if (t->n[L])
            V = L + 1;
    return V;
}

qtm_status qtm_acute_mesh_tree(qtm_context *ctx, const qtm_tree *t, const double origin[2], double side,
                               qtm_mesh **out)
{
    *out = NULL;
    if (!t || t->d != 2 || !t->closed)
        return qtm__fail(ctx, QTM_ERR_USAGE, "acute tree mesh: a closed 2D tree is needed");
    abuild b;
    memset(&b, 0, sizeof b);
    b.ctx = ctx;
    b.V = tree_depth(t);
    if (b.V > 52)
        return qtm__fail(ctx, QTM_ERR_USAGE, "acute tree mesh: tree too deep (%d levels)", b.V);
    b.origin[0] = origin[0];
    b.origin[1] = origin[1];
    b.side = side;
    b.m = qtm__mesh_new(2, 3, 0, 0);
    qtm_status st = b.m ? QTM_OK : nomem(&b);
    astream as;
    memset(&as, 0, sizeof as);
    if (st == QTM_OK)
        st = emit_stream(&b, t, &as);
    abuild_free(&b);
    if (st != QTM_OK) {
        qtm_mesh_free(b.m);
        return st;
    }
    *out = b.m;
    return QTM_OK;
}

/* ---------------------------------------------------------------------------------
 * Theorem 4 with input points (docs/theorem4.md).
 *
 * Point blocks (the default): point p gets the 2x2 block of boxes of side l (the level
 * its separation needs) centred at the l-grid point nearest p, so p is within l/2 of
 * the block's centre per axis, which the variants of acute_block.h cover; the global
 * tree has the 4x4 boxes of side l around that centre as nodes, so the block's four
 * boxes are leaves with same-size neighbours (b sides all round); they stay in the leaf
 * set (for the labels of the boxes around) and are triangulated as one by the variant.
 *
 * Grid shifting (the earlier construction, now only for qtm__mesh_acute_force_k): point p
 * gets a point box P of side l (level Lp) on a shifted grid: P's corner lies on the
 * grid of cells h = l / 2^k (level Lp + k, k = 0..4), chosen so that P's centre is
 * within delta * l of p (delta = 0.054; k = 4 always works since h/2 = l/32 < 0.054 l;
 * smaller k, a coarser seam, when p happens to allow it).  Around P, a local quadtree
 * (root S of side 8l with P as its l-cell (3,3), aligned to P) restricted to a square
 * region R of h-cells: P and its 4 side neighbours are leaves of side l, every cell of
 * R along R's boundary is a leaf of side h, the rest is the coarsest strong balance
 * (a template per k, the same for every point).  The global tree is the coarsest
 * strongly balanced tree having the ring of h-cells just outside R as nodes; its
 * leaves inside R are replaced by the template.  Across R's boundary both sides are
 * h-cells of the same grid (b labels), so every face is a standard tile and P carries
 * the point tile. */

#define LOCAL_M 3  /* S has side 2^3 l = 8 l */
#define LOCAL_P 3  /* P is the l-cell (3,3) of S */
#define MAX_K 4    /* h = l / 2^k, k <= MAX_K */
#define MAX_J 8    /* P may be up to 2^MAX_J times finer than the separation needs */
#define POINT_DELTA 0.054
#ifndef ACUTE_LEVEL_COST
#define ACUTE_LEVEL_COST 36 /* leaves per extra level of grading (measured) */
#endif

typedef struct tleaf {
    uint32_t x, y; /* h units inside S */
    uint8_t e;     /* side 2^e h */
} tleaf;

typedef struct templ {
    tleaf *leaf;
    long n, pidx;
    uint32_t r0, r1; /* R = [r0, r1)^2 in h units of S */
} templ;

/* Template for shift depth k with grading margin g (h units) around the 3l x 3l block of
 * P and its neighbours.  Returns 0, -1 out of memory, -2 when P or a side neighbour is
 * not a leaf of side l (g too small). */
static int local_template(int k, uint32_t g, templ *out)
{
    const int M = LOCAL_M + k; /* local levels: S is level 0, h-cells level M */
    const uint32_t L1 = 1u << k;  /* l in h units */
    qtm_tree lt;
    if (qtm_tree_init(&lt, 2, M))
        return -1;
    uint32_t r0 = LOCAL_P * L1 - L1 - g, r1 = LOCAL_P * L1 + 2 * L1 + g;
    int bad = 0;
    for (uint32_t i = r0; i < r1 && !bad; i++) {
        uint64_t c[4][2] = {{i, r0}, {i, r1 - 1}, {r0, i}, {r1 - 1, i}};
        for (int j = 0; j < 4 && !bad; j++)
            bad = qtm_tree_add_node(&lt, M, qtm_key_encode(2, c[j]));
    }
    static const int nb[5][2] = {{0, 0}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (int j = 0; j < 5 && !bad && LOCAL_M > 0; j++) {
        uint64_t c[2] = {(uint64_t)(LOCAL_P + nb[j][0]), (uint64_t)(LOCAL_P + nb[j][1])};
        bad = qtm_tree_add_node(&lt, LOCAL_M, qtm_key_encode(2, c));
    }
    if (bad || qtm_tree_close(&lt, 2)) {
        qtm_tree_free(&lt);
        return -1;
    }
    for (int j = 0; j < 5; j++) {
        uint64_t c[2] = {(uint64_t)(LOCAL_P + nb[j][0]), (uint64_t)(LOCAL_P + nb[j][1])};
        if (!qtm_tree_is_leaf(&lt, LOCAL_M, qtm_key_encode(2, c))) {
            qtm_tree_free(&lt);
            return -2;
        }
    }
    size_t nl = qtm_tree_num_leaves(&lt);
    tleaf *tl = malloc(nl * sizeof *tl);
    if (!tl) {
        qtm_tree_free(&lt);
        return -1;
    }
    /* the leaves inside R, by a plain recursion over the (small) local tree */
    long n = 0;
    out->pidx = -1;
    struct {
        int L;
        uint32_t x, y;
    } stack[3 * (LOCAL_M + MAX_K) + 4];
    int sp = 0;
    stack[sp].L = 0;
    stack[sp].x = stack[sp].y = 0;
    sp++;
    while (sp > 0) {
        sp--;
        int L = stack[sp].L;
        uint32_t x = stack[sp].x, y = stack[sp].y;
        int e = M - L;
        if ((x + 1) << e <= r0 || x << e >= r1 || (y + 1) << e <= r0 || y << e >= r1)
            continue; /* outside R */
        uint64_t c[2] = {x, y};
        if (L < M && qtm_tree_is_split(&lt, L, qtm_key_encode(2, c))) {
            for (uint32_t q = 0; q < 4; q++) {
                stack[sp].L = L + 1;
                stack[sp].x = 2 * x + (q & 1);
                stack[sp].y = 2 * y + (q >> 1);
                sp++;
            }
            continue;
        }
        if (x << e < r0 || (x + 1) << e > r1 || y << e < r0 || (y + 1) << e > r1) { /* straddles R */
            free(tl);
            qtm_tree_free(&lt);
            return -2;
        }
        tl[n].x = x << e;
        tl[n].y = y << e;
        tl[n].e = (uint8_t)e;
        if (L == LOCAL_M && x == LOCAL_P && y == LOCAL_P)
            out->pidx = n;
        n++;
    }
    qtm_tree_free(&lt);
    out->leaf = tl;
    out->n = n;
    out->r0 = r0;
    out->r1 = r1;
    if (out->pidx < 0) {
        free(tl);
        out->leaf = NULL;
        return -2;
    }
    return 0;
}

/* The template of each k with the smallest grading margin that works. */
static int build_templates(templ T[MAX_K + 1])
{
    for (int k = 0; k <= MAX_K; k++) {
        int rc = -2;
        for (uint32_t g = (1u << k) - 1; g <= 4u << k && rc == -2; g++)
            rc = local_template(k, g, &T[k]);
        if (rc)
            return rc;
    }
    return 0;
}

typedef struct apoint {
    int block;     /* 1: a point block (Lh: level of its boxes; o: its centre, box units) */
    int Lh;        /* level of the h-grid */
    int k;         /* h = l / 2^k */
    uint64_t o[2]; /* S's origin, h units at level Lh */
} apoint;

typedef struct amesher {
    abuild b;
    qtm_root root;
    size_t n;
    const double *pts;
    apoint *pt;
    templ T[MAX_K + 1];
    qtm_tree tree;
    int force_k; /* tests: grid shifting with only this shift depth (-1: point blocks) */
    double sep2; /* SEP2_BLOCK or SEP2_SHIFT */
} amesher;

/* Separation (docs/theorem4.md, Sec. 2.4).  Grid shifting: point p gets the first level
 * whose box side l has Euclidean nn > 8 sqrt(2) l (margin 1e-9), so two points are more
 * than 8 max(l1, l2) apart in the max norm; the region R plus its ring lies within
 * 2.6 l of its point, so two rings are at least 2.8 max(l1, l2) >= 44 h apart.
 * Point blocks: a pairwise rule on the levels and block centres g, |g_p - g_q|_inf >= 2 l
 * for two points of one level (their blocks B are then disjoint) and >= 3 l1 + 2 l2
 * when l2 < l1 (the finer point's 4x4 node boxes are then at least l1 from the coarser
 * one's, which by the locality lemma are never split); see assign_block_levels. */
#define SEP2_BLOCK 1.0 /* first guess per point: max-norm nn > l */
#define SEP2_SHIFT 128.0

static int required_level(const qtm_root *r, double nn2, double sep2)
{
    int L = 0, e;
    frexp(r->side, &e);
    while (L < r->finest) {
        double l = ldexp(qtm_root_box_side(r, L), -e);
        if (sep2 * l * l * (1.0 + 1e-9) < nn2)
            break;
        L++;
    }
    return L;
}

/* Marks the global leaves inside the lattice rectangle [x0,x1) x [y0,y1) dead. */
static qtm_status discard_in(amesher *am, int L, uint64_t kx, uint64_t ky, const uint64_t S[4])
{
    abuild *b = &am->b;
    int sh = b->V - L;
    uint64_t x0 = kx << sh, x1 = (kx + 1) << sh, y0 = ky << sh, y1 = (ky + 1) << sh;
    if (x1 <= S[0] || x0 >= S[2] || y1 <= S[1] || y0 >= S[3])
        return QTM_OK;
    uint64_t c[2] = {kx, ky};
    if (L < am->tree.nlevels && qtm_tree_is_split(&am->tree, L, qtm_key_encode(2, c))) {
        for (int q = 0; q < 4; q++) {
            qtm_status st = discard_in(am, L + 1, 2 * kx + (uint64_t)(q & 1), 2 * ky + (uint64_t)(q >> 1), S);
            if (st != QTM_OK)
                return st;
        }
        return QTM_OK;
    }
    uint32_t i;
    if (x0 < S[0] || x1 > S[2] || y0 < S[1] || y1 > S[3] || !qtm_kmap_get(&b->lmap, pack2(x0, y0), &i))
        return qtm__fail(b->ctx, QTM_ERR_INTERNAL, "internal error: a tree leaf straddles a shifted block");
    b->leaf[i].dead = 1;
    return QTM_OK;
}

/* Chooses the point box of point i: among the levels Lp = L + j (j = 0..MAX_J, finer
 * than the separation needs) and shift depths k (h = l / 2^k) for which P's centre can
 * be put within delta*l of the point, the one of least estimated size: the template's
 * leaves twice (inside R and the graded ring outside it) plus about 36 leaves for each
 * extra level of grading.  k = 4 always fits (h/2 = l/32 < 0.054 l).  Returns 0 or -1
 * when no choice fits double precision. */
static int choose_point_box(amesher *am, size_t i, int L, apoint *ap)
{
    const qtm_root *r = &am->root;
    long best = -1;
    for (int j = 0; j <= MAX_J; j++)
        for (int k = 0; k <= MAX_K; k++) {
            if (am->force_k >= 0 && k != am->force_k)
                continue;
            /* The point box must be at least 2^12 ulps wide (root.finest: the point tile
             * has the least margin), the h-grid at least 2^10 ulps (finest + 2; the
             * nine tiles have a 6% margin, and every triangle is checked anyway). */
            int Lh = L + j + k;
            if (L + j > r->finest || Lh > r->finest + 2 || Lh > 57)
                break;
            long cost = 2 * am->T[k].n + ACUTE_LEVEL_COST * (long)j;
            if (best >= 0 && cost >= best)
                continue;
            double h = qtm_root_box_side(r, Lh), half = ldexp(1.0, k - 1);
            /* tolerance in h units, less a margin for the rounding of u */
            double tol = POINT_DELTA * ldexp(1.0, k) - 0.01;
            int ok = 1;
            uint64_t o[2];
            for (int a = 0; a < 2 && ok; a++) {
                double u = (am->pts[2 * i + a] - r->origin[a]) / h;
                double q = floor(u - half + 0.5); /* P's corner: centre q + half nearest u */
                double os = q - (double)(LOCAL_P << k);
                ok = fabs(q + half - u) <= tol && os >= 2.0 && os + (double)(8 << k) + 2.0 <= ldexp(1.0, Lh);
                o[a] = ok ? (uint64_t)os : 0;
            }
            if (ok) {
                best = cost;
                ap->Lh = Lh;
                ap->k = k;
                ap->o[0] = o[0];
                ap->o[1] = o[1];
            }
        }
    return best >= 0 ? 0 : -1;
}

/* The point block of point i (docs/theorem4.md, Sec. 2): the 2x2 block of boxes of side
 * l centred at the l-grid point nearest the point (offset <= l/2 per axis, which the
 * variants of acute_block.h cover), at the first level Lp = L + j (Lp <= root.finest,
 * for precision) where the 4x4 boxes around its centre are inside the root box and the
 * offset is covered; in practice Lp = L.  Returns 0, or -1 when no level fits. */
static int choose_point_block(amesher *am, size_t i, int L, apoint *ap)
{
    const qtm_root *r = &am->root;
    for (int Lp = L; Lp <= L + MAX_J && Lp <= r->finest && Lp <= 57; Lp++) {
        double l = qtm_root_box_side(r, Lp);
        int ok = 1;
        uint64_t g[2];
        for (int a = 0; a < 2 && ok; a++) {
            double u = (am->pts[2 * i + a] - r->origin[a]) / l;
            double c = floor(u + 0.5);
            ok = c >= 2.0 && c + 2.0 <= ldexp(1.0, Lp) && fabs(u - c) <= 0.5 + 1e-6;
            g[a] = ok ? (uint64_t)c : 0;
            ap->o[a] = g[a];
        }
        if (ok && qtm_acute_block_find(&am->b.cells, (am->pts[2 * i] - r->origin[0]) / (2 * l) - 0.5 * (double)g[0],
                                      (am->pts[2 * i + 1] - r->origin[1]) / (2 * l) - 0.5 * (double)g[1], NULL) == 0) {
            ap->block = 1;
            ap->Lh = Lp;
            ap->k = 0;
            return 0;
        }
    }
    return -1;
}

/* Are the blocks of points c and f (level of c <= level of f) separated enough, on the
 * block centres g (integers at their levels, compared exactly at f's level): one level,
 * |g_c - g_f|_inf >= 2 l; else >= 3 l_c + 2 l_f (docs/theorem4.md, Sec. 2.4)? */
static int pair_ok(int Lc, const uint64_t gc0[2], int Lf, const uint64_t gf[2])
{
    int s = Lf - Lc; /* 0..57, so every shift below stays under 2^60 */
    uint64_t need = s ? (3ULL << s) + 2 : 2;
    for (int a = 0; a < 2; a++) {
        uint64_t gc = gc0[a] << s;
        if ((gc > gf[a] ? gc - gf[a] : gf[a] - gc) >= need)
            return 1;
    }
    return 0;
}

/* A point in the lookup of assign_block_levels: its block (level, centre), its cell of
 * side 8 l at that level, and its scaled position, together so that the scan touches
 * only this array. */
typedef struct cellpt {
    int lev;
    int64_t cx, cy;
    size_t i;
    uint64_t g[2];
    double p[2];
} cellpt;

static int cellpt_cmp(const void *a, const void *b)
{
    const cellpt *p = a, *q = b;
    if (p->lev != q->lev)
        return p->lev < q->lev ? -1 : 1;
    if (p->cx != q->cx)
        return p->cx < q->cx ? -1 : 1;
    if (p->cy != q->cy)
        return p->cy < q->cy ? -1 : 1;
    return 0;
}

/* First entry of the sorted array not less than key. */
static size_t cellpt_lower(const cellpt *a, size_t n, const cellpt *key)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (cellpt_cmp(&a[mid], key) < 0)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

/* Point blocks: assigns every point its block level (am->pt[i], via choose_point_block)
 * so that pair_ok holds for every pair (docs/theorem4.md, Sec. 2.4).  Start: lev[i] is
 * the first level with max-norm nn > l (or the --max-size level).  Then, in rounds,
 * every point that fails pair_ok with a point of its level or finer moves one level
 * finer; levels only get finer, so this ends (at the latest at root.finest), and never
 * finer than the first level with nn > 5 l, where pair_ok cannot fail.  Lookup: per
 * level, the points bucketed in cells of side 8 l (the rule's distances are below
 * 5 l), sorted by (level, cell).  Returns QTM_OK, QTM_ERR_INPUT with the failing
 * point's index + 1 in *bad, or QTM_ERR_NOMEM. */
static qtm_status assign_block_levels(amesher *am, const double *sp, int *lev, size_t *bad)
{
    const qtm_root *r = &am->root;
    const size_t n = am->n;
    int e;
    frexp(r->side, &e);
    double so[2] = {ldexp(r->origin[0], -e), ldexp(r->origin[1], -e)};
    cellpt *cp = malloc(n * sizeof *cp), *tmp = NULL;
    unsigned char *levs = calloc(64, 1), *dirty = malloc(n), *scan = malloc(n);
    qtm_status st = QTM_OK;
    if (!cp || !levs || !dirty || !scan) {
        st = QTM_ERR_NOMEM;
        goto out;
    }
    memset(dirty, 1, n);
    /* Each round only the points that moved get a new block and a new place in the
     * sorted array (the others keep both: choose_point_block is a function of the
     * level); the rounds needed grow slowly with n (13 at 1e4 uniform points, 15 at
     * 1e5) and most move few points. */
    for (size_t round = 0;; round++) {
        size_t nd = 0;
        for (size_t i = 0; i < n; i++)
            if (dirty[i]) {
                if (lev[i] > r->finest || choose_point_block(am, i, lev[i], &am->pt[i])) {
                    *bad = i + 1;
                    st = QTM_ERR_INPUT;
                    goto out;
                }
                nd++;
            }
        /* the entries that did not move stay sorted: compact them to the front, sort
         * the moved ones in tmp, and merge from the back */
        size_t keep = 0;
        if (round > 0) {
            free(tmp);
            if (!(tmp = malloc((nd ? nd : 1) * sizeof *tmp))) {
                st = QTM_ERR_NOMEM;
                goto out;
            }
            for (size_t j = 0; j < n; j++)
                if (!dirty[cp[j].i])
                    cp[keep++] = cp[j];
        }
        size_t nm = 0;
        for (size_t i = 0; i < n; i++) {
            if (!dirty[i])
                continue;
            cellpt *c = round > 0 ? &tmp[nm++] : &cp[i];
            int L = am->pt[i].Lh;
            double side = 8.0 * ldexp(qtm_root_box_side(r, L), -e);
            c->lev = L;
            c->cx = (int64_t)floor((sp[2 * i] - so[0]) / side);
            c->cy = (int64_t)floor((sp[2 * i + 1] - so[1]) / side);
            c->i = i;
            c->g[0] = am->pt[i].o[0];
            c->g[1] = am->pt[i].o[1];
            c->p[0] = sp[2 * i];
            c->p[1] = sp[2 * i + 1];
        }
        if (round == 0) {
            qsort(cp, n, sizeof *cp, cellpt_cmp);
        } else {
            qsort(tmp, nm, sizeof *tmp, cellpt_cmp);
            for (size_t w = n, a = keep, m = nm; m > 0;) /* backward merge: cp[keep..n) is free */
                cp[--w] = a > 0 && cellpt_cmp(&cp[a - 1], &tmp[m - 1]) > 0 ? cp[--a] : tmp[--m];
        }
        memset(levs, 0, 64);
        for (size_t j = 0; j < n; j++)
            levs[cp[j].lev] = 1;
        /* Which points to scan as the finer point f: all in the first round; then a
         * pair can only fail anew if one of its points moved, so the moved points and
         * the finer-or-equal points near them (those whose scan would meet them: in
         * the 3 x 3 cells of side 8 l around a moved point at its level), unless a
         * level far finer than a moved point's makes that search wide (then all). */
        int full = round == 0;
        if (!full) {
            memcpy(scan, dirty, n);
            for (size_t m = 0; m < nm && !full; m++) {
                const cellpt *q = &tmp[m];
                for (int Lf = q->lev; Lf < 64 && !full; Lf++) {
                    int d = Lf - q->lev;
                    if (!levs[Lf])
                        continue;
                    if (d > 4) {
                        full = 1;
                        break;
                    }
                    int64_t x0 = (q->cx > 0 ? q->cx - 1 : 0) << d, x1 = ((q->cx + 2) << d) - 1;
                    int64_t y0 = (q->cy > 0 ? q->cy - 1 : 0) << d, y1 = ((q->cy + 2) << d) - 1;
                    for (int64_t x = x0; x <= x1; x++) {
                        cellpt key = {Lf, x, y0, 0, {0, 0}, {0, 0}};
                        for (size_t k = cellpt_lower(cp, n, &key);
                             k < n && cp[k].lev == Lf && cp[k].cx == x && cp[k].cy <= y1; k++)
                            scan[cp[k].i] = 1;
                    }
                }
            }
        }
        memset(dirty, 0, n);
        size_t moved = 0;
        /* f the finer point, look for coarser ones; in sorted order, so that the
         * searches of consecutive points stay in the same part of the array */
        for (size_t j = 0; j < n; j++) {
            const cellpt *f = &cp[j];
            if (!full && !scan[f->i])
                continue;
            for (int Lc = 0; Lc <= f->lev; Lc++) {
                if (!levs[Lc])
                    continue;
                double c = 8.0 * ldexp(qtm_root_box_side(r, Lc), -e);
                int64_t fx = (int64_t)floor((f->p[0] - so[0]) / c), fy = (int64_t)floor((f->p[1] - so[1]) / c);
                for (int64_t x = fx - 1; x <= fx + 1; x++) {
                    /* cells (x, fy-1..fy+1) are consecutive in the sorted order */
                    cellpt key = {Lc, x, fy - 1, 0, {0, 0}, {0, 0}};
                    for (size_t k = cellpt_lower(cp, n, &key);
                         k < n && cp[k].lev == Lc && cp[k].cx == x && cp[k].cy <= fy + 1; k++) {
                        size_t p = cp[k].i;
                        if (p != f->i && lev[p] <= cp[k].lev && !pair_ok(Lc, cp[k].g, f->lev, f->g)) {
                            lev[p] = cp[k].lev + 1; /* mark: finer next round */
                            dirty[p] = 1;
                            moved++;
                        }
                    }
                }
            }
        }
        if (!moved)
            break;
    }
out:
    free(cp);
    free(tmp);
    free(levs);
    free(dirty);
    free(scan);
    return st;
}

static qtm_status too_close(abuild *b, const double *pts, size_t i)
{
    return qtm__fail(b->ctx, QTM_ERR_INPUT,
                     "point %zu (%.17g, %.17g) is too close to another point for double precision at "
                     "this coordinate magnitude (the acute mode needs boxes below half the distance, 2^12 ulps wide)",
                     i + 1, pts[2 * i], pts[2 * i + 1]);
}

static qtm_status acute_run(amesher *am, const qtm_options *opt)
{
    abuild *b = &am->b;
    const size_t n = am->n;
    qtm_root *r = &am->root;
    double *nn2 = malloc(n * sizeof *nn2);
    double *scaled = malloc(2 * n * sizeof *scaled);
    am->pt = malloc(n * sizeof *am->pt);
    if (!nn2 || !scaled || !am->pt) {
        free(nn2);
        free(scaled);
        return nomem(b);
    }
    /* the shifted templates serve only the grid shifting of the tests */
    int brc = am->force_k >= 0 ? build_templates(am->T) : 0;
    if (brc) {
        free(nn2);
        free(scaled);
        return brc == -1 ? nomem(b) : qtm__fail(b->ctx, QTM_ERR_INTERNAL, "internal error: no local template");
    }
    int scale_exp;
    frexp(r->side, &scale_exp);
    for (size_t i = 0; i < 2 * n; i++)
        scaled[i] = ldexp(am->pts[i], -scale_exp);
    if ((am->force_k < 0 ? qtm_nearest_neighbours_max : qtm_nearest_neighbours)(2, n, scaled, nn2, NULL)) {
        free(nn2);
        free(scaled);
        return nomem(b);
    }
    /* --max-size: every box of max_size_level is a node, so the points' constructions
     * are at that level or finer (coarser ones would be split) */
    int max_size_level = 0;
    if (opt && opt->max_size > 0.0) {
        /* every tile edge is shorter than 2 box sides */
        int L = 0;
        while (L < r->finest && 2.0 * qtm_root_box_side(r, L) > opt->max_size)
            L++;
        if (2.0 * qtm_root_box_side(r, L) > opt->max_size || L > 14) {
            free(nn2);
            free(scaled);
            return qtm__fail(b->ctx, QTM_ERR_LIMIT,
                             "max_size %g needs boxes of level %d (%.3g wide): too many for the limits",
                             opt->max_size, L, qtm_root_box_side(r, L));
        }
        max_size_level = L;
    }
    /* the user's size field: tile edges are shorter than 2 box sides; a point's block
     * and the ring of boxes that grades into it (within 7 boxes) are at a level
     * whose boxes the field's rule does not split */
    qtm_size_split rule;
    qtm_size_split_init(&rule, b->ctx, opt, r, 2.0, 1.0, r->finest - 1);
    int field = qtm__size_on(&rule.size);
    int Vmax = 0;
    qtm_status st = QTM_OK;
    int *lev = malloc(n * sizeof *lev);
    if (!lev)
        st = nomem(b);
    for (size_t i = 0; i < n && st == QTM_OK; i++) {
        int L = required_level(r, nn2[i], am->sep2);
        double l = ldexp(qtm_root_box_side(r, L), -scale_exp);
        L = L > max_size_level ? L : max_size_level;
        if (field && (L = qtm_size_split_point_level(&rule, am->pts + 2 * i, L, 7.0)) < 0) {
            st = rule.st;
            break;
        }
        lev[i] = L;
        am->pt[i].block = 0;
        if (!(am->sep2 * l * l * (1.0 + 1e-9) < nn2[i]) ||
            (am->force_k >= 0 && choose_point_box(am, i, L, &am->pt[i])))
            st = too_close(b, am->pts, i);
    }
    for (int again = 1; st == QTM_OK && am->force_k < 0 && again;) {
        size_t bad = 0;
        st = assign_block_levels(am, scaled, lev, &bad);
        if (st == QTM_ERR_NOMEM)
            st = nomem(b);
        else if (st != QTM_OK)
            st = too_close(b, am->pts, bad - 1);
        /* a sampled field (a callback) may still split a box of a block's 4x4: that
         * point moves one level finer and the blocks are assigned again */
        again = 0;
        for (size_t i = 0; i < n && st == QTM_OK && field; i++)
            for (int q = 0; q < 16 && st == QTM_OK; q++) {
                uint64_t c[2] = {am->pt[i].o[0] - 2 + (uint64_t)(q & 3), am->pt[i].o[1] - 2 + (uint64_t)(q >> 2)};
                int s = qtm_size_split_rule(&rule, am->pt[i].Lh, qtm_key_encode(2, c));
                if (s < 0)
                    st = rule.st;
                else if (s > 0) {
                    lev[i] = am->pt[i].Lh + 1;
                    again = 1;
                    break;
                }
            }
    }
    rule.nsplits = 0;
    rule.depth = 0;
    for (size_t i = 0; i < n && st == QTM_OK; i++)
        Vmax = am->pt[i].Lh > Vmax ? am->pt[i].Lh : Vmax;
    free(lev);
    free(scaled);
    free(nn2);
    if (st != QTM_OK)
        return st;
    b->V = Vmax;
    b->origin[0] = r->origin[0];
    b->origin[1] = r->origin[1];
    b->side = r->side;
    /* global tree: the nodes of every point's construction */
    if (max_size_level > b->V)
        b->V = max_size_level;
    if (field) { /* a dry run for the depth of the field's leaves, then the splits */
        int rc = qtm_tree_seed_rule(NULL, 2, qtm_size_split_rule, &rule);
        if (rc)
            return rule.st;
        b->V = rule.depth > b->V ? rule.depth : b->V;
        rule.nsplits = 0;
    }
    if (qtm_tree_init(&am->tree, 2, b->V))
        return nomem(b);
    if (field) {
        int rc = qtm_tree_seed_rule(&am->tree, 2, qtm_size_split_rule, &rule);
        if (rc)
            return rc == -1 ? nomem(b) : rule.st;
    }
    for (int L = 0; L < max_size_level; L++) /* every box of max_size_level is a node */
        for (uint64_t y = 0; y < (1ULL << L); y++)
            for (uint64_t x = 0; x < (1ULL << L); x++) {
                uint64_t c[2] = {x, y};
                if (qtm_tree_add_split(&am->tree, L, qtm_key_encode(2, c)))
                    return nomem(b);
            }
    for (size_t i = 0; i < n; i++) {
        const apoint *ap = &am->pt[i];
        if (ap->block) { /* the 4x4 boxes of side l around the block's centre */
            for (uint64_t y = ap->o[1] - 2; y < ap->o[1] + 2; y++)
                for (uint64_t x = ap->o[0] - 2; x < ap->o[0] + 2; x++) {
                    uint64_t cc[2] = {x, y};
                    if (qtm_tree_add_node(&am->tree, ap->Lh, qtm_key_encode(2, cc)))
                        return nomem(b);
                }
            continue;
        }
        const templ *T = &am->T[ap->k];
        int64_t x0 = (int64_t)(ap->o[0] + T->r0), y0 = (int64_t)(ap->o[1] + T->r0), W = (int64_t)(T->r1 - T->r0);
        for (int64_t t = -1; t <= W; t++) {
            int64_t c[4][2] = {{x0 + t, y0 - 1}, {x0 + t, y0 + W}, {x0 - 1, y0 + t}, {x0 + W, y0 + t}};
            for (int j = 0; j < 4; j++) {
                uint64_t cc[2] = {(uint64_t)c[j][0], (uint64_t)c[j][1]};
                if (qtm_tree_add_node(&am->tree, ap->Lh, qtm_key_encode(2, cc)))
                    return nomem(b);
            }
        }
    }
    if (qtm__progress(b->ctx, "refine", 0.2))
        return qtm__fail(b->ctx, QTM_ERR_CANCELLED, "cancelled");
    if (qtm_tree_close(&am->tree, 2))
        return nomem(b);
    if (qtm__progress(b->ctx, "triangulate", 0.4))
        return qtm__fail(b->ctx, QTM_ERR_CANCELLED, "cancelled");
    /* vertices 0..n-1: the input points, bit-exact */
    if (qtm__mesh_reserve_vertices(b->m, n))
        return nomem(b);
    memcpy(b->m->coords, am->pts, 2 * n * sizeof(double));
    b->m->nv = n;
    if (am->force_k < 0) { /* point blocks: every face is a leaf or a block of leaves */
        astream as;
        memset(&as, 0, sizeof as);
        if (!(as.boxes = malloc(4 * n * sizeof *as.boxes)))
            return nomem(b);
        for (size_t i = 0; i < n && st == QTM_OK; i++) {
            const apoint *ap = &am->pt[i];
            if (!ap->block)
                st = qtm__fail(b->ctx, QTM_ERR_INTERNAL, "internal error: point %zu has no block", i + 1);
            for (int q = 0; q < 4 && st == QTM_OK; q++) {
                uint64_t c[2] = {(ap->o[0] - 1 + (uint64_t)(q & 1)) << (b->V - ap->Lh),
                                 (ap->o[1] - 1 + (uint64_t)(q >> 1)) << (b->V - ap->Lh)};
                block_box *bb = &as.boxes[as.nboxes++];
                bb->key = qtm_key_encode(2, c);
                bb->tag = (uint32_t)(4 * i + (size_t)q);
                bb->level = ap->Lh;
            }
        }
        if (st == QTM_OK)
            qsort(as.boxes, as.nboxes, sizeof *as.boxes, block_box_cmp);
        for (size_t j = 1; j < as.nboxes && st == QTM_OK; j++)
            if (as.boxes[j].key == as.boxes[j - 1].key)
                st = qtm__fail(b->ctx, QTM_ERR_INTERNAL, "internal error: points %lu and %lu share a block box",
                               (unsigned long)as.boxes[j - 1].tag / 4 + 1, (unsigned long)as.boxes[j].tag / 4 + 1);
        if (st == QTM_OK)
            st = emit_stream(b, &am->tree, &as);
        free(as.boxes);
        return st;
    }
    walk_add wa = {b, 0};
    qtm_tree_walk_leaves(&am->tree, add_tree_leaf, &wa);
    if (wa.fail)
        return nomem(b);
    /* replace the leaves inside each R by the shifted template */
    for (size_t i = 0; i < n && st == QTM_OK; i++) {
        const apoint *ap = &am->pt[i];
        int sh = b->V - ap->Lh;
        const templ *T = &am->T[ap->k];
        uint64_t R[4] = {(ap->o[0] + T->r0) << sh, (ap->o[1] + T->r0) << sh, (ap->o[0] + T->r1) << sh,
                         (ap->o[1] + T->r1) << sh};
        st = discard_in(am, 0, 0, 0, R);
        for (long k = 0; k < T->n && st == QTM_OK; k++)
            if (add_leaf(b, (ap->o[0] + T->leaf[k].x) << sh, (ap->o[1] + T->leaf[k].y) << sh, T->leaf[k].e + sh,
                         k == T->pidx ? (uint32_t)i : NO_POINT))
                st = nomem(b);
    }
    if (st != QTM_OK)
        return st;
    return emit_all(b);
}

static qtm_status mesh_acute(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, int force_k,
                             qtm_mesh **out)
{
    *out = NULL;
    if (n < 2)
        return qtm__fail(ctx, QTM_ERR_INPUT, "at least two distinct points are needed (got %zu)", n);
    if (n >= UINT32_MAX / 4)
        return qtm__fail(ctx, QTM_ERR_LIMIT, "too many points (%zu)", n);
    amesher am;
    memset(&am, 0, sizeof am);
    am.n = n;
    am.pts = pts;
    am.b.ctx = ctx;
    am.b.n = n;
    am.b.pts = pts;
    am.b.max_vertices = opt ? opt->max_vertices : 0;
    am.force_k = force_k;
    qtm_acute_block_cells_init(&am.b.cells);
    am.sep2 = force_k >= 0 ? SEP2_SHIFT : SEP2_BLOCK;
    if (qtm_root_init_2d(ctx, &am.root, n, pts) != QTM_OK)
        return QTM_ERR_INPUT;
    am.b.m = qtm__mesh_new(2, 3, 0, 0);
    qtm_status st = am.b.m ? acute_run(&am, opt) : nomem(&am.b);
    free(am.pt);
    for (int k = 0; k <= MAX_K; k++)
        free(am.T[k].leaf);
    if (am.tree.d)
        qtm_tree_free(&am.tree);
    abuild_free(&am.b);
    if (st != QTM_OK) {
        qtm_mesh_free(am.b.m);
        return st;
    }
    am.b.m->n_input = n;
    *out = am.b.m;
    return QTM_OK;
}

qtm_status qtm_mesh_acute(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, qtm_mesh **out)
{
    return mesh_acute(ctx, n, pts, opt, -1, out);
}

qtm_status qtm__mesh_acute_force_k(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, int k,
                                   qtm_mesh **out)
{
    *out = NULL;
    if (k < 0 || k > MAX_K)
        return qtm__fail(ctx, QTM_ERR_USAGE, "shift depth %d out of range", k);
    return mesh_acute(ctx, n, pts, opt, k, out);
}
