/* Quadtree mesher for polygonal domains (paper Sec. 5, Theorems 6-7). See
 * pslg_mesher.h and docs/theorem6-8.md.
 *
 * Pipeline:
 *  1. refine: each input vertex's leaf is smaller than its nearest foreign feature
 *     (C1, Euclidean distance) and surrounded by 24 leaves of its size (5x5 block);
 *     each leaf meeting a segment is smaller than the distance from the piece inside
 *     it to the segment's foreign features (C3); a leaf meeting two segments that
 *     share a vertex v is no larger than v's leaf; 2:1 balance over all 8 neighbours.
 *  2. warp: the nearest leaf corner of each input vertex moves to it; then, in
 *     rounds, every crossing of a segment with an edge of the (warped) subdivision
 *     moves the nearer endpoint of that edge along the edge onto the segment (closest
 *     crossings first, each vertex moves once). The moved vertex is recorded as lying
 *     on the segment (symbolically: it is never tested against that segment again).
 *  3. faces: each leaf polygon gets the crossings that survive as new vertices, is
 *     cut along the segment pieces inside it (chords between consecutive vertices on
 *     one segment), each piece is triangulated (best aspect ratio, polygon_triangulate)
 *     and kept iff the centroid of its largest triangle is inside the domain (exact).
 *  4. every triangle is checked against the bound as it is made, and against the size
 *     field (opt->max_size, region max_area): boxes are first refined to the size
 *     limits of an unwarped box; leaves whose triangles still miss are split and
 *     everything is redone (size retry). */
#include "pslg_mesher.h"
#include "refine_estimate.h"
#include "../geom/polygon_triangulate.h"
#include "../geom/predicates.h"
#include "../geom/tri_quality.h"
#include "../pslg/pslg.h"
#include "../size/size_field.h"
#include "../tree/key_sort.h"
#include "../tree/point_refine.h"
#include "../tree/root_box.h"
#include "../improve/coarsen_window.h"
#include "../util/huge_pages.h"
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h> /* sysconf: the default thread count */
#ifdef QTM_PSLG_TIMING /* development only: CPU time of the reduction on stderr */
#include <stdio.h>
#include <time.h>
#endif

#define SEP2 (s->sep2)   /* C1/C3: nearest foreign > 2 sqrt(2) l (8), or more on the retry */
#define MAX_ON 64        /* segments one leaf polygon reaches (bits of pvert.on); a leaf may
                          * have any number of candidates (its box expanded by its side
                          * meets them), mesh_leaf keeps those its polygon touches */
#define MAX_PV 64        /* vertices of one leaf polygon */
#ifndef FAR_MOVE
#define FAR_MOVE 0.7 /* repair: farthest move of the far endpoint (edge lengths) */
#endif
#define QTM_ERR_SIZE_RETRY ((qtm_status)101) /* internal: split the missed leaves, redo */
#ifndef WINDOW_LEAVES
#define WINDOW_LEAVES 65536 /* leaves per reduction window (reduce while emitting) */
#endif
#define TAG_FREE (-1)
#define TAG_INPUT (-2)

static const int pos_xy[8][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};

typedef struct vstate {
    double ox, oy;  /* original grid position (exact) */
    double x, y;    /* current position */
    int32_t tag;    /* TAG_FREE, TAG_INPUT (input vertex inp), or the segment it moved onto */
    uint32_t inp;
    int forbid;     /* repair passes: 1 must not move onto a segment, 2 released (may move,
                     * never forbidden again), 3 moves first when a crossing is near */
    uint32_t mid;   /* its mesh vertex once looked up in this build (UINT32_MAX: not yet) */
} vstate;

/* Open-addressing hash from a point to its index i in a coordinate array (the point
 * is xy[2i], xy[2i+1]: the mesh's own coordinates, not a copy). */
typedef struct phash {
    size_t cap;        /* power of two */
    size_t n;
    uint32_t *val;     /* cap, UINT32_MAX empty */
} phash;

typedef struct leaf {
    qtm_key anchor;    /* key at level `finest` of the lower-left corner: Morton order */
    uint64_t x, y;     /* the box's integer position at its level (the key, decoded) */
    int L;
    int mask;
    uint32_t c0, c1;   /* candidate segments: cand[c0 .. c1-1] */
} leaf;

typedef struct inc {
    qtm_key anchor;
    uint32_t s;
} inc;

typedef struct edge_seg {
    uint32_t a, b, s;
    int half; /* a half of a split side (one end is the side's midpoint) */
} edge_seg;

typedef struct sside {
    uint32_t c1, m, c2; /* a split side of a leaf: corners and midpoint */
    double h;           /* the leaf's side */
} sside;

typedef struct mover {
    double t;
    uint32_t v;
    int32_t s;
    double x, y;
} mover;

typedef struct sbox {
    int L;
    qtm_key k;
} sbox;

/* The triangulation of an unwarped leaf with no segment near: its corners in box
 * units are exactly pos_xy / 2 (grid coordinates are exact dyadic numbers), so it
 * depends only on the split-side mask. */
typedef struct leaf_tpl {
    int made, n, nt, centre;
    int tri[QTM_POLY_MAX][3];
    double cpt[2];
    double v[8][2]; /* the corners, to check a leaf against */
} leaf_tpl;

typedef struct pm {
    qtm_context *ctx;
    const qtm_input *in;
    const qtm_options *opt;
    const qtm_pslg *g;
    size_t nu;             /* unique points */
    double *upts;
    uint32_t *canon_u;     /* raw point -> unique index */
    uint32_t *u_canon;     /* unique index -> canonical raw index */
    qtm_root root;
    double hs[128];        /* qtm_root_box_side by level (ldexp once, not per corner) */
    int finest;
    qtm_tree tree;
    uint64_t *pos;
    int *level;
    leaf *lv;
    size_t nl, lcap;
    uint32_t *cand;
    size_t ncand;
    vstate *vs;
    size_t nvs, vcap;
    phash mv;              /* final position -> mesh vertex */
    qtm_mesh *m;
    uint32_t *eg;          /* segment edges: 3 per edge (a, b, segment) */
    size_t neg, egcap;
    double amax, angmin;   /* the bound */
    double worst_aspect, worst_angle;
    int acute;             /* beta < 90 */
    size_t attr_cap;
    int collect;           /* repair pass: record misses instead of failing */
    size_t nfail, nforbid; /* misses seen and vertices newly forbidden in this pass */
    int pass;              /* repair pass (for messages) */
    int acute_miss;        /* bound_fail reported "not supported yet" */
    double sep2;           /* (separation / side)^2 of C1 and C3 */
    /* each leaf's grid vertices by position index 0..7 (pos_xy; UINT32_MAX: not found
     * yet or absent), lvn[i] = 1 once all are found; and what the evaluation-only
     * repair passes need to redo only the leaves that change */
    uint32_t *lslot;       /* 8 per leaf */
    unsigned char *lvn;
    int build;             /* this pass makes the mesh (else only checks the bound) */
    unsigned char *lfail;  /* per leaf: a triangle missed the bound when last evaluated */
    unsigned char *vdirty; /* per vstate: moved or retagged by this pass's warp */
    double max_edge;       /* opt->max_size, 0 none */
    qtm__size size;        /* opt->size_field: every edge <= h at its midpoint */
    size_t size_splits;    /* boxes split by the size field (vertex limit) */
    double *lim;           /* per face: largest box side (INFINITY: no size bound) */
    uint32_t *sbuf;        /* size descent: stack of item lists */
    size_t nsbuf, sbcap;
    const sbox *forced;    /* size retry: boxes to split (leaves that missed before) */
    size_t nforced;
    sbox *miss;            /* leaves with a triangle over the size bound in this pass */
    size_t nmiss, misscap;
    int32_t *lface;        /* per leaf without candidate segments: its face (leaf_faces) */
    leaf_tpl tpl[16];      /* unwarped leaves' triangulations by split-side mask */
    /* per (mask, level): the template's triangles' aspect ratio and smallest angle
     * (coordinate differences are exactly box units times the side, so these are the
     * same in every such leaf), and 0 not known yet, 1 known, 2 not reusable */
    double (*tplq)[QTM_POLY_MAX][2];
    unsigned char *tplq_st;
    size_t c3_splits;      /* boxes split by C3 so far (limit and cancel checks) */
    /* reduce while emitting (opt->coarsen): every WINDOW_LEAVES leaves the triangles
     * made since the last window are reduced with their boundary fixed (so the raw mesh
     * is never held whole), and a last qtm_coarsen over the result does the seams */
    int reduce;
    int windows;           /* reduce in windows (else one qtm_coarsen at the end) */
    int threads;           /* 2: the windows are reduced by a second thread and, when it
                            * falls behind, by this one between windows (same result:
                            * windows are put at the same points either way) */
    qtm_coarsen_params cp;
    qtm__cwp cw;           /* the windows in flight */
    size_t w_t0, w_nv0, w_neg0; /* where the current window starts */
#ifdef QTM_PSLG_TIMING
    double t_win;
#endif
} pm;

#ifdef QTM_PSLG_TIMING /* the mesher thread's CPU time at the ends of the stages */
static double pm_cpu(void)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
#define PM_STAGE(name) fprintf(stderr, "pslg stage %-8s ends at %.3f s (mesher thread CPU)\n", name, pm_cpu())
#else
#define PM_STAGE(name) ((void)0)
#endif

static qtm_status nomem(pm *s)
{
    return qtm__fail(s->ctx, QTM_ERR_NOMEM, "out of memory meshing %zu segments", s->in->nseg);
}

/* ---- point hash ------------------------------------------------------------ */

#if defined(__GNUC__) || defined(__clang__)
#define PM_PREFETCH(p) __builtin_prefetch(p)
#else
#define PM_PREFETCH(p) ((void)(p))
#endif

static uint64_t hbits(double x, double y)
{
    uint64_t a, b;
    x = x == 0 ? 0.0 : x; /* -0 == 0 */
    y = y == 0 ? 0.0 : y;
    memcpy(&a, &x, 8);
    memcpy(&b, &y, 8);
    /* splitmix64 finaliser (grid coordinates have many trailing zero bits) */
    uint64_t h = a ^ (b << 32 | b >> 32) ^ (b >> 7) ^ 0x9E3779B97F4A7C15ULL;
    h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ULL;
    h = (h ^ (h >> 27)) * 0x94D049BB133111EBULL;
    return h ^ (h >> 31);
}

/* Doubles the table (at least 1024 slots, and at least min_cap rounded up to a power
 * of two). */
static int phash_grow(phash *h, const double *xy, size_t min_cap)
{
    size_t nc = h->cap ? 2 * h->cap : 1024;
    while (nc < min_cap)
        nc *= 2;
    uint32_t *val = malloc(nc * sizeof *val);
    if (!val)
        return -1;
    qtm__huge_hint(val, nc * sizeof *val);
    for (size_t i = 0; i < nc; i++)
        val[i] = UINT32_MAX;
    for (size_t i = 0; i < h->cap; i++) {
        uint32_t v = h->val[i];
        if (v == UINT32_MAX)
            continue;
        size_t j = hbits(xy[2 * (size_t)v], xy[2 * (size_t)v + 1]) & (nc - 1);
        while (val[j] != UINT32_MAX)
            j = (j + 1) & (nc - 1);
        val[j] = v;
    }
    free(h->val);
    h->val = val;
    h->cap = nc;
    return 0;
}

/* Finds (x, y) among the points xy[2 val] of the table; when absent and ins !=
 * UINT32_MAX inserts it with value ins (the caller then stores the point as xy[2 ins]
 * before the next call). Returns the value, UINT32_MAX when absent (not inserted),
 * UINT32_MAX - 1 out of memory. */
static uint32_t phash_get(phash *h, const double *xy, double x, double y, uint32_t ins)
{
    if ((h->n + 1) * 2 > h->cap && phash_grow(h, xy, 0))
        return UINT32_MAX - 1;
    size_t j = hbits(x, y) & (h->cap - 1);
    while (h->val[j] != UINT32_MAX) {
        const double *p = xy + 2 * (size_t)h->val[j];
        if (p[0] == x && p[1] == y)
            return h->val[j];
        j = (j + 1) & (h->cap - 1);
    }
    if (ins == UINT32_MAX)
        return UINT32_MAX;
    h->val[j] = ins;
    h->n++;
    return ins;
}

static void phash_free(phash *h)
{
    free(h->val);
    memset(h, 0, sizeof *h);
}

/* ---- geometry helpers ------------------------------------------------------ */

static const double *seg_a(const pm *s, uint32_t e) { return s->g->pts + 2 * (size_t)s->g->seg[2 * e]; }
static const double *seg_b(const pm *s, uint32_t e) { return s->g->pts + 2 * (size_t)s->g->seg[2 * e + 1]; }

/* Liang-Barsky: does segment ab meet the closed box [x0,x1]x[y0,y1]? Clipped params. */
static int clip(const double *a, const double *b, double x0, double y0, double x1, double y1, double *t0,
                double *t1)
{
    double u0 = 0, u1 = 1, d[2] = {b[0] - a[0], b[1] - a[1]};
    double lo[2] = {x0, y0}, hi[2] = {x1, y1};
    for (int k = 0; k < 2; k++) {
        if (d[k] == 0) {
            if (a[k] < lo[k] || a[k] > hi[k])
                return 0;
            continue;
        }
        double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
        if (ta > tb) {
            double t = ta;
            ta = tb;
            tb = t;
        }
        u0 = ta > u0 ? ta : u0;
        u1 = tb < u1 ? tb : u1;
        if (u0 > u1)
            return 0;
    }
    *t0 = u0;
    *t1 = u1;
    return 1;
}

/* qtm_root_box_side and qtm_root_coord, the same values from the table */
static double bside(const pm *s, int L) { return L >= 0 && L < 128 ? s->hs[L] : qtm_root_box_side(&s->root, L); }
static double gcoord(const pm *s, int axis, int L, uint64_t k) { return s->root.origin[axis] + (double)k * s->hs[L]; }

static void box_of(const pm *s, int L, qtm_key k, double *x0, double *y0, double *h)
{
    uint64_t x[2];
    qtm_key_decode(2, k, x);
    *x0 = gcoord(s, 0, L, x[0]);
    *y0 = gcoord(s, 1, L, x[1]);
    *h = bside(s, L);
}

static qtm_key anchor_of(const pm *s, int L, qtm_key k) { return k << (2 * (s->finest - L)); }

static void leaf_box(const pm *s, const leaf *f, double *x0, double *y0, double *h)
{
    *x0 = gcoord(s, 0, f->L, f->x);
    *y0 = gcoord(s, 1, f->L, f->y);
    *h = bside(s, f->L);
}

static qtm_key leaf_key(const leaf *f)
{
    uint64_t x[2] = {f->x, f->y};
    return qtm_key_encode(2, x);
}

/* ---- segment / leaf incidence ------------------------------------------------ */

typedef struct inclist {
    inc *a;
    size_t n, cap;
} inclist;

static int inc_push(inclist *l, qtm_key anchor, uint32_t sg)
{
    if (l->n == l->cap) {
        size_t c = l->cap ? 2 * l->cap : 4096;
        inc *p = realloc(l->a, c * sizeof *p);
        if (!p)
            return -1;
        l->a = p;
        l->cap = c;
    }
    l->a[l->n].anchor = anchor;
    l->a[l->n++].s = sg;
    return 0;
}

/* Leaves whose box, expanded by margin times its side, meets segment sg. Also records
 * the level in the anchor's low bits? No: anchors of leaves are unique. */
static int descend(pm *s, uint32_t sg, int L, qtm_key k, double margin, inclist *out, int *lvl_out, size_t *nlvl)
{
    if (qtm__tick(s->ctx, "warp", 0.4)) /* millions of leaves along the spikes of a star */
        return -2;
    double x0, y0, h, t0, t1;
    box_of(s, L, k, &x0, &y0, &h);
    double e = margin * h + 1e-9 * h;
    if (!clip(seg_a(s, sg), seg_b(s, sg), x0 - e, y0 - e, x0 + h + e, y0 + h + e, &t0, &t1))
        return 0;
    if (qtm_tree_is_split(&s->tree, L, k)) {
        int st;
        for (unsigned c = 0; c < 4; c++)
            if ((st = descend(s, sg, L + 1, qtm_key_child(2, k, c), margin, out, lvl_out, nlvl)) != 0)
                return st;
        return 0;
    }
    if (inc_push(out, anchor_of(s, L, k), sg))
        return -1;
    if (lvl_out) {
        lvl_out[*nlvl] = L;
    }
    if (nlvl)
        (*nlvl)++;
    return 0;
}

static int cmp_inc(const void *a, const void *b)
{
    const inc *x = a, *y = b;
    if (x->anchor != y->anchor)
        return x->anchor < y->anchor ? -1 : 1;
    return x->s < y->s ? -1 : x->s > y->s;
}

/* ---- refinement ------------------------------------------------------------ */

static int required_level(const pm *s, double nn2)
{
    int L = 0;
    while (L < s->finest - 1) {
        double l = bside(s, L);
        if (SEP2 * l * l * (1.0 + 1e-9) < nn2)
            break;
        L++;
    }
    return L;
}

/* Makes every box of the (2r+1)^2 block of box b (level L) inside the root a node. */
static int block_split(qtm_tree *t, int L, qtm_key b, int r)
{
    uint64_t x[2];
    qtm_key_decode(2, b, x);
    uint64_t side = 1ULL << L;
    for (int dy = -r; dy <= r; dy++)
        for (int dx = -r; dx <= r; dx++) {
            if ((dx < 0 && x[0] < (uint64_t)(-dx)) || (dy < 0 && x[1] < (uint64_t)(-dy)) ||
                (dx > 0 && x[0] + (uint64_t)dx >= side) || (dy > 0 && x[1] + (uint64_t)dy >= side))
                continue;
            uint64_t y[2] = {x[0] + (uint64_t)dx, x[1] + (uint64_t)dy};
            if (L >= 1 && qtm_tree_add_node(t, L, qtm_key_encode(2, y)))
                return -1;
        }
    return 0;
}

/* Is a box of the (2r+1)^2 block of box b (level L) split? On a closed tree, galloping from hints[L] (the points go in Morton order, so consecutive
 * blocks are near each other in the level arrays). */
static int block_check(const qtm_tree *t, int L, qtm_key b, int r, size_t *hints)
{
    uint64_t x[2];
    qtm_key_decode(2, b, x);
    uint64_t side = 1ULL << L;
    qtm_key col[5], row[5]; /* the key is its x bits | its y bits: 2(2r+1) encodings, not (2r+1)^2 */
    for (int d = -r; d <= r; d++) {
        uint64_t cx[2] = {x[0] + (uint64_t)(int64_t)d, 0}, cy[2] = {0, x[1] + (uint64_t)(int64_t)d};
        col[d + r] = qtm_key_encode(2, cx);
        row[d + r] = qtm_key_encode(2, cy);
    }
    for (int dy = -r; dy <= r; dy++)
        for (int dx = -r; dx <= r; dx++) {
            if ((dx < 0 && x[0] < (uint64_t)(-dx)) || (dy < 0 && x[1] < (uint64_t)(-dy)) ||
                (dx > 0 && x[0] + (uint64_t)dx >= side) || (dy > 0 && x[1] + (uint64_t)dy >= side))
                continue;
            if (qtm_tree_is_split_near(t, L, col[dx + r] | row[dy + r], &hints[L]))
                return 1;
        }
    return 0;
}

/* The piece of segment e inside the closed box, or 0 when they do not meet. */
static int piece(const pm *s, uint32_t e, double x0, double y0, double h, double p[2], double q[2])
{
    double t0, t1;
    const double *A = seg_a(s, e), *B = seg_b(s, e);
    if (!clip(A, B, x0, y0, x0 + h, y0 + h, &t0, &t1))
        return 0;
    p[0] = t0 == 0 ? A[0] : A[0] + t0 * (B[0] - A[0]);
    p[1] = t0 == 0 ? A[1] : A[1] + t0 * (B[1] - A[1]);
    q[0] = t1 == 1 ? B[0] : A[0] + t1 * (B[0] - A[0]);
    q[1] = t1 == 1 ? B[1] : A[1] + t1 * (B[1] - A[1]);
    return 1;
}

static qtm_status too_fine(pm *s, double x, double y)
{
    return qtm__fail(s->ctx, QTM_ERR_INPUT,
                     "features near (%.17g, %.17g) are too close for double precision at this coordinate "
                     "magnitude",
                     x, y);
}

/* A cancellation point in the long loops (qtm__tick: every 4096th call asks). */
static qtm_status cancelled(pm *s, const char *stage, double fraction)
{
    return qtm__tick(s->ctx, stage, fraction) ? qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled") : QTM_OK;
}

/* The same before a nearest-foreign-feature query (a tree search: worth 64 ticks). */
static qtm_status cancelled_query(pm *s)
{
    return qtm__tick_w(s->ctx, "refine", 0.1, 64) ? qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled") : QTM_OK;
}

/* C3: split every box met by segment e whose piece of e is within 2 sqrt(2) l of a
 * foreign feature; the condition is monotone (a child's piece is part of its parent's
 * and its side is half), so descending through violating boxes finds them all. */
static qtm_status c3_descend(pm *s, uint32_t e, int L, qtm_key k)
{
    double x0, y0, h, p[2], q[2];
    if (cancelled_query(s))
        return QTM_ERR_CANCELLED;
    box_of(s, L, k, &x0, &y0, &h);
    double tol = 1e-9 * h;
    if (!piece(s, e, x0 - tol, y0 - tol, h + 2 * tol, p, q))
        return QTM_OK;
    double d2 = qtm_pslg_foreign_dist2_piece(s->g, e, p, q);
    if (!(d2 <= SEP2 * h * h * (1.0 + 1e-9)))
        return QTM_OK;
    if (L + 1 >= s->finest - 1)
        return too_fine(s, x0, y0);
    if (!qtm_tree_is_split(&s->tree, L, k)) {
        if (qtm_tree_add_split(&s->tree, L, k))
            return nomem(s);
        /* A thin domain (say 1e-13 wide and 1e-5 long) needs ~1e8 boxes along its
         * walls: honour --max-vertices and cancellation here, before the tree is
         * complete (every split adds at least one mesh vertex). */
        if ((++s->c3_splits & 0xffff) == 0) {
            if (s->opt && s->opt->max_vertices && s->c3_splits > s->opt->max_vertices)
                return qtm__fail_vertex_limit(s->ctx,
                                 "the segments need more than %zu boxes near (%.17g, %.17g), more than "
                                 "the vertex limit %zu",
                                 s->c3_splits, x0, y0, s->opt->max_vertices);
            if (qtm__progress(s->ctx, "refine", 0.1))
                return qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled");
        }
    }
    for (unsigned c = 0; c < 4; c++) {
        qtm_status st = c3_descend(s, e, L + 1, qtm_key_child(2, k, c));
        if (st != QTM_OK)
            return st;
    }
    return QTM_OK;
}

/* Split every box of level < Lv meeting two of the segments incident to vertex cv. */
static qtm_status pair_descend(pm *s, uint32_t cv, int Lv, int L, qtm_key k, int *changed)
{
    if (L >= Lv)
        return QTM_OK;
    if (cancelled(s, "refine", 0.1))
        return QTM_ERR_CANCELLED;
    double x0, y0, h, p[2], q[2];
    box_of(s, L, k, &x0, &y0, &h);
    double tol = 1e-9 * h;
    const qtm_pslg *g = s->g;
    int met = 0;
    for (uint32_t i = g->out_start[cv]; i < g->out_start[cv + 1] && met < 2; i++)
        met += piece(s, g->out[i] >> 1, x0 - tol, y0 - tol, h + 2 * tol, p, q);
    if (met < 2)
        return QTM_OK;
    if (!qtm_tree_is_split(&s->tree, L, k)) {
        if (qtm_tree_add_split(&s->tree, L, k))
            return nomem(s);
        *changed = 1;
    }
    for (unsigned c = 0; c < 4; c++) {
        qtm_status st = pair_descend(s, cv, Lv, L + 1, qtm_key_child(2, k, c), changed);
        if (st != QTM_OK)
            return st;
    }
    return QTM_OK;
}

/* ---- size field: opt->max_size and region max_area (docs section 7) --------------
 * A leaf of side l whose grid vertices do not move has its triangles inside its box:
 * edges <= sqrt 2 l, areas <= l^2 / 2; so boxes are first refined to those limits.
 * Warping moves a grid vertex at most 2 FAR_MOVE l (a move is along an edge of a leaf
 * touching this one, <= 2l long by 2:1 balance, capped at FAR_MOVE of that length; an
 * input vertex's corner moves <= l / sqrt 2), so a warped leaf's triangles have edges
 * <= NEAR_FACTOR l. A leaf with a triangle over the bound is split and everything is
 * redone (size retry, mesh_plain); a miss in a leaf with l <= bound / NEAR_FACTOR
 * contradicts the argument: internal error. */
#define SQRT2 1.4142135623730951
#define NEAR_FACTOR (SQRT2 + 4 * FAR_MOVE)

/* Per face box-side limits; returns 1 if any face has one, 0 none, -1 OOM. */
static int size_limits(pm *s)
{
    const qtm_pslg *g = s->g;
    s->lim = malloc((g->nfaces ? g->nfaces : 1) * sizeof *s->lim);
    if (!s->lim)
        return -1;
    int any = 0;
    for (size_t f = 0; f < g->nfaces; f++) {
        double l = INFINITY, A = g->face_max_area[f];
        if (g->face_in_domain[f] && s->max_edge > 0)
            l = s->max_edge / SQRT2;
        if (g->face_in_domain[f] && A > 0)
            l = fmin(l, sqrt(2 * A));
        any |= l < INFINITY;
        s->lim[f] = l;
    }
    return any;
}

static int sbuf_push(pm *s, uint32_t item)
{
    if (s->nsbuf == s->sbcap) {
        size_t c = s->sbcap ? 2 * s->sbcap : 4096;
        uint32_t *p = realloc(s->sbuf, c * sizeof *p);
        if (!p)
            return -1;
        s->sbuf = p;
        s->sbcap = c;
    }
    s->sbuf[s->nsbuf++] = item;
    return 0;
}

/* Splits box (L, k) and all its descendants down to level Lt (a far box: its
 * descendants are far and in the same face). */
static qtm_status split_to(pm *s, int L, qtm_key k, int Lt)
{
    if (L >= Lt)
        return QTM_OK;
    if (!qtm_tree_is_split(&s->tree, L, k) && qtm_tree_add_split(&s->tree, L, k))
        return nomem(s);
    for (unsigned c = 0; c < 4; c++) {
        qtm_status st = split_to(s, L + 1, qtm_key_child(2, k, c), Lt);
        if (st != QTM_OK)
            return st;
    }
    return QTM_OK;
}

/* The face of a box that meets no segment (tries the centre, then quarter points,
 * in case one is an isolated vertex); -1 none. */
static int32_t box_face(const pm *s, double x0, double y0, double h)
{
    static const double fr[5][2] = {{0.5, 0.5}, {0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}};
    for (int i = 0; i < 5; i++) {
        double p[2] = {x0 + fr[i][0] * h, y0 + fr[i][1] * h};
        qtm_pslg_loc loc;
        qtm_pslg_locate(s->g, p, &loc);
        if (loc.face >= 0)
            return loc.face;
    }
    return -1;
}

/* Splits box (L, k) while it is larger than its limit: the smallest over the faces
 * its box, expanded by 2 l (the reach of the warping), may meet: the sides of the
 * segments meeting it, or the one face of a box that meets none. Items of the
 * parent's expanded box: sbuf[i0 .. i1-1] (segment e, or nseg + unique vertex u).
 * The child's expanded box lies in the parent's, so the lists only shrink; a box with
 * none is split uniformly. */
static qtm_status size_descend(pm *s, int L, qtm_key k, size_t i0, size_t i1)
{
    double x0, y0, h;
    box_of(s, L, k, &x0, &y0, &h);
    double e = 2 * h + 1e-9 * h, X0 = x0 - e, Y0 = y0 - e, X1 = x0 + h + e, Y1 = y0 + h + e;
    const qtm_pslg *g = s->g;
    size_t j0 = s->nsbuf;
    double lim = INFINITY;
    int nsegs = 0;
    for (size_t i = i0; i < i1; i++) {
        uint32_t it = s->sbuf[i];
        if (it < g->nseg) {
            double t0, t1;
            if (!clip(seg_a(s, it), seg_b(s, it), X0, Y0, X1, Y1, &t0, &t1))
                continue;
            for (int side = 0; side < 2; side++) {
                int32_t f = qtm_pslg_he_face(g, 2 * it + (uint32_t)side);
                if (f >= 0)
                    lim = fmin(lim, s->lim[f]);
            }
            nsegs++;
        } else {
            const double *p = s->upts + 2 * (size_t)(it - g->nseg);
            if (p[0] < X0 || p[0] > X1 || p[1] < Y0 || p[1] > Y1)
                continue;
        }
        if (sbuf_push(s, it))
            return nomem(s);
    }
    size_t j1 = s->nsbuf;
    int far = j1 == j0;
    int outside = 0; /* the expanded box is in one face, outside the domain */
    if (!nsegs) {
        int32_t f = box_face(s, x0, y0, h);
        if (f >= 0)
            lim = s->lim[f];
        else /* all five sample points are isolated vertices: the smallest limit */
            for (size_t ff = 0; ff < g->nfaces; ff++)
                lim = fmin(lim, s->lim[ff]);
        outside = f >= 0 && !g->face_in_domain[f];
    }
    if (qtm__size_on(&s->size) && !outside) {
        /* the user's field: an unwarped leaf's edges (<= sqrt 2 h) are <= its
         * minimum over the expanded box, which holds every edge's midpoint; graded,
         * so a far box is split one level at a time, not uniformly to its minimum */
        double w[2], hm = qtm__size_box_min(&s->size, X0, Y0, X1, Y1, w);
        if (!(hm > 0))
            return qtm__size_bad(s->ctx, hm, w);
        if (h * SQRT2 > hm) {
            lim = fmin(lim, hm / SQRT2);
            far = 0;
            if (s->opt && s->opt->max_vertices && ++s->size_splits > s->opt->max_vertices / 3)
                return qtm__fail_vertex_limit(s->ctx, "the size field needs more than %zu boxes: more than the "
                                              "vertex limit %zu allows", s->size_splits, s->opt->max_vertices);
        }
    }
    qtm_status st = QTM_OK;
    if (h > lim) {
        int Lt = L + 1;
        if (far)
            while (bside(s, Lt) > lim)
                Lt++;
        if (Lt >= s->finest - 1)
            st = too_fine(s, x0, y0);
        else if (far)
            st = split_to(s, L, k, Lt);
        else {
            if (!qtm_tree_is_split(&s->tree, L, k) && qtm_tree_add_split(&s->tree, L, k))
                st = nomem(s);
            for (unsigned c = 0; c < 4 && st == QTM_OK; c++)
                st = size_descend(s, L + 1, qtm_key_child(2, k, c), j0, j1);
        }
    }
    s->nsbuf = j0;
    return st;
}

/* Refines for the size field before the other rules (which only split further, so
 * the limits stay met). */
static qtm_status size_refine(pm *s)
{
    s->size.probe = bside(s, 8); /* a callback sampled at least every root side / 256 */
    int any = size_limits(s);
    if (any < 0)
        return nomem(s);
    if (!any && !s->nforced && !qtm__size_on(&s->size))
        return QTM_OK;
    /* guard: the far limit alone needs domain area / lim^2 boxes */
    double lmin = INFINITY;
    for (size_t f = 0; f < s->g->nfaces; f++)
        lmin = fmin(lmin, s->lim[f]);
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (size_t u = 0; u < s->nu; u++) {
        x0 = fmin(x0, s->upts[2 * u]);
        x1 = fmax(x1, s->upts[2 * u]);
        y0 = fmin(y0, s->upts[2 * u + 1]);
        y1 = fmax(y1, s->upts[2 * u + 1]);
    }
    double need = !any ? 0 : (s->g->domain_area > 0 ? s->g->domain_area : (x1 - x0) * (y1 - y0)) / (lmin * lmin);
    if (s->opt && s->opt->max_vertices && need > (double)s->opt->max_vertices)
        return qtm__fail_vertex_limit(s->ctx,
                         "the size field needs at least %.3g boxes of side <= %.3g, more than the vertex limit %zu", need,
                         lmin, s->opt->max_vertices);
    if (need > 1e8)
        return qtm__fail(s->ctx, QTM_ERR_LIMIT, "the size field needs at least %.3g boxes of side <= %.3g: too many",
                         need, lmin);
    for (uint32_t e = 0; e < s->g->nseg; e++)
        if (sbuf_push(s, e))
            return nomem(s);
    for (size_t u = 0; u < s->nu; u++)
        if (sbuf_push(s, (uint32_t)(s->g->nseg + u)))
            return nomem(s);
    size_t n = s->nsbuf;
    qtm_status st = size_descend(s, 0, 0, 0, n);
    s->nsbuf = 0;
    for (size_t i = 0; i < s->nforced && st == QTM_OK; i++)
        if (qtm_tree_add_split(&s->tree, s->forced[i].L, s->forced[i].k))
            st = nomem(s);
    return st;
}

/* The split boxes of the tree at a C1 check (snap) and those added since (delta), per
 * level: the tree only gains splits, so a point whose block had no split box at its
 * level then has one now iff one of delta is in it. delta is a qtm_tree view (split,
 * n, nlevels only) so that block_check runs on it unchanged. */
typedef struct c1_memo {
    qtm_key **snap;
    size_t *nsnap, *capsnap;
    qtm_tree delta;
    size_t *capdelta;
} c1_memo;

static void c1_memo_free(c1_memo *c)
{
    int nl = c->delta.nlevels;
    for (int L = 0; L < nl; L++) {
        if (c->snap)
            free(c->snap[L]);
        if (c->delta.split)
            free(c->delta.split[L]);
    }
    free(c->snap);
    free(c->nsnap);
    free(c->capsnap);
    free(c->delta.split);
    free(c->delta.n);
    free(c->capdelta);
}

static int c1_memo_init(c1_memo *c, const qtm_tree *t)
{
    memset(c, 0, sizeof *c);
    int nl = t->nlevels;
    c->delta.d = t->d;
    c->delta.nlevels = nl;
    c->snap = calloc((size_t)nl + 1, sizeof *c->snap);
    c->nsnap = calloc((size_t)nl + 1, sizeof *c->nsnap);
    c->capsnap = calloc((size_t)nl + 1, sizeof *c->capsnap);
    c->delta.split = calloc((size_t)nl + 1, sizeof *c->delta.split);
    c->delta.n = calloc((size_t)nl + 1, sizeof *c->delta.n);
    c->capdelta = calloc((size_t)nl + 1, sizeof *c->capdelta);
    if (!c->snap || !c->nsnap || !c->capsnap || !c->delta.split || !c->delta.n || !c->capdelta) {
        c1_memo_free(c);
        return -1;
    }
    return 0;
}

static int grow_keys(qtm_key **a, size_t *cap, size_t need)
{
    if (need <= *cap)
        return 0;
    size_t c = *cap ? *cap : 64;
    while (c < need)
        c *= 2;
    qtm_key *p = realloc(*a, c * sizeof *p);
    if (!p)
        return -1;
    *a = p;
    *cap = c;
    return 0;
}

/* delta = the closed tree's splits not in snap (both sorted and unique; snap is a
 * subset of the tree's). */
static int c1_memo_delta(c1_memo *c, const qtm_tree *t)
{
    for (int L = 0; L < t->nlevels; L++) {
        const qtm_key *a = t->split[L], *b = c->snap[L];
        size_t na = t->n[L], nb = c->nsnap[L], m = 0;
        if (grow_keys(&c->delta.split[L], &c->capdelta[L], na - nb + 1))
            return -1;
        qtm_key *d = c->delta.split[L];
        for (size_t i = 0, j = 0; i < na; i++) {
            if (j < nb && b[j] == a[i]) {
                j++;
                continue;
            }
            d[m++] = a[i];
        }
        c->delta.n[L] = m;
    }
    return 0;
}

static int c1_memo_snap(c1_memo *c, const qtm_tree *t)
{
    for (int L = 0; L < t->nlevels; L++) {
        if (grow_keys(&c->snap[L], &c->capsnap[L], t->n[L] + 1))
            return -1;
        if (t->n[L])
            memcpy(c->snap[L], t->split[L], t->n[L] * sizeof *t->split[L]);
        c->nsnap[L] = t->n[L];
    }
    return 0;
}

/* For the levels with fewer new splits than points (marked[L] = 1): dirty[k] = 1 for
 * every point order[k] at level L whose block holds a new split, i.e. whose box is in
 * the block of a new split (the relation is symmetric); smk: the points' finest keys
 * in that order, so a box's points are a contiguous run. Levels with more new splits
 * than points are left to block_check on delta. */
static void c1_mark(const pm *s, const c1_memo *c, const qtm_key *smk, const uint32_t *order, unsigned char *dirty,
                    unsigned char *marked)
{
    size_t nu = s->nu, cnt[128] = {0};
    for (size_t u = 0; u < nu; u++)
        if (s->level[u] < 128)
            cnt[s->level[u]]++;
    for (int L = 0; L < c->delta.nlevels && L < 128; L++) {
        size_t nd = c->delta.n[L];
        if (nd == 0 || cnt[L] == 0 || nd >= cnt[L])
            continue;
        marked[L] = 1;
        int sh = 2 * (s->finest - L);
        uint64_t side = 1ULL << L;
        for (size_t i = 0; i < nd; i++) {
            uint64_t x[2];
            qtm_key_decode(2, c->delta.split[L][i], x);
            for (int dy = -2; dy <= 2; dy++)
                for (int dx = -2; dx <= 2; dx++) {
                    if ((dx < 0 && x[0] < (uint64_t)(-dx)) || (dy < 0 && x[1] < (uint64_t)(-dy)) ||
                        (dx > 0 && x[0] + (uint64_t)dx >= side) || (dy > 0 && x[1] + (uint64_t)dy >= side))
                        continue;
                    uint64_t y[2] = {x[0] + (uint64_t)dx, x[1] + (uint64_t)dy};
                    qtm_key b = qtm_key_encode(2, y), lo = b << sh, hi = (b + 1) << sh;
                    for (size_t a = qtm_key_lower_bound(smk, nu, lo); a < nu && smk[a] < hi; a++)
                        if (s->level[order[a]] == L)
                            dirty[a] = 1;
                }
        }
    }
}

static qtm_status refine(pm *s)
{
    const size_t nu = s->nu;
    const qtm_pslg *g = s->g;
    s->level = malloc((nu ? nu : 1) * sizeof *s->level);
    s->pos = malloc(2 * (nu ? nu : 1) * sizeof *s->pos);
    if (!s->level || !s->pos || qtm_tree_init(&s->tree, 2, s->finest))
        return nomem(s);
    s->tree.ctx = s->ctx; /* balance is a cancellation point */
    for (size_t u = 0; u < nu; u++) {
        if (cancelled_query(s))
            return QTM_ERR_CANCELLED;
        double nn2 = qtm_pslg_foreign_dist2_vertex(g, s->u_canon[u]);
        s->level[u] = required_level(s, nn2);
        double l = bside(s, s->level[u]);
        if (!(SEP2 * l * l * (1.0 + 1e-9) < nn2))
            return too_fine(s, s->upts[2 * u], s->upts[2 * u + 1]);
        qtm_root_locate(&s->root, s->upts + 2 * u, s->finest, s->pos + 2 * u);
    }
    /* an early refusal of a huge mesh, before the tree holds it (refine_estimate.h) */
    qtm_status st = qtm_refine_estimate_check(s->ctx, g, bside(s, s->finest - 2), s->opt ? s->opt->max_vertices : 0);
    if (st == QTM_OK)
        st = size_refine(s);
    s->c3_splits = 0;
    for (uint32_t e = 0; e < g->nseg && st == QTM_OK; e++)
        st = c3_descend(s, e, 0, 0);
    /* the tree is the coarsest one holding every requested node (a set), so a block
     * is requested again only when its vertex's level rose (levels only rise) */
    int *seeded = malloc((nu ? nu : 1) * sizeof *seeded);
    uint32_t *order = malloc((nu ? nu : 1) * sizeof *order); /* the points in Morton order */
    qtm_key *mk = malloc((nu ? nu : 1) * sizeof *mk);
    if (!seeded || !order || !mk) {
        free(seeded);
        free(order);
        free(mk);
        return nomem(s);
    }
    for (size_t u = 0; u < nu; u++) {
        order[u] = (uint32_t)u;
        mk[u] = qtm_point_box(2, s->pos + 2 * u, s->finest, s->finest);
    }
    int srt = qtm_key_sort_index(mk, order, nu, 2 * s->finest);
    qtm_key *smk = srt ? NULL : malloc((nu ? nu : 1) * sizeof *smk); /* the finest keys in that order */
    unsigned char *dirty = srt ? NULL : calloc(nu ? nu : 1, 1);       /* by position in order */
    if (smk)
        for (size_t k = 0; k < nu; k++)
            smk[k] = mk[order[k]];
    free(mk);
    if (srt || !smk || !dirty) {
        free(smk);
        free(dirty);
        free(seeded);
        free(order);
        return nomem(s);
    }
    for (size_t u = 0; u < nu; u++)
        seeded[u] = -1;
    c1_memo memo;
    if (c1_memo_init(&memo, &s->tree)) {
        free(smk);
        free(dirty);
        free(seeded);
        free(order);
        return nomem(s);
    }
    int first = 1; /* no check made yet: every point is checked */
    while (st == QTM_OK) {
        for (size_t u = 0; u < nu; u++) {
            if (seeded[u] == s->level[u])
                continue;
            seeded[u] = s->level[u];
            if (block_split(&s->tree, s->level[u], qtm_point_box(2, s->pos + 2 * u, s->finest, s->level[u]), 2)) {
                st = nomem(s);
                break;
            }
        }
        if (st != QTM_OK)
            break;
        int rc = qtm_tree_close(&s->tree, 2);
        if (rc || (!first && c1_memo_delta(&memo, &s->tree))) {
            st = rc == -2 ? qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled") : nomem(s); /* freed after the loop */
            break;
        }
        /* the tree does not change here, so each point's test is independent of the
         * others': the order is free; a point that gets too fine is reported as
         * before, the first one in input order */
        int changed = 0;
        size_t hints[128] = {0}, dhints[128] = {0}, bad = SIZE_MAX;
        unsigned char marked[128] = {0};
        if (!first)
            c1_mark(s, &memo, smk, order, dirty, marked);
        for (size_t k = 0; k < nu; k++) {
            if ((st = cancelled(s, "refine", 0.1)) != QTM_OK)
                break;
            size_t u = order[k];
            /* after the last check every point's block had no split box at its level
             * (else its level rose, or the run stopped): only a split added since can
             * be in it now */
            if (!first) {
                int L = s->level[u];
                if (L >= memo.delta.nlevels || memo.delta.n[L] == 0)
                    continue;
                if (marked[L]) { /* the new splits of level L marked the points near them */
                    if (!dirty[k])
                        continue;
                    dirty[k] = 0;
                } else if (!block_check(&memo.delta, L, qtm_point_box(2, s->pos + 2 * u, s->finest, L), 2, dhints))
                    continue;
            }
            while (block_check(&s->tree, s->level[u], qtm_point_box(2, s->pos + 2 * u, s->finest, s->level[u]), 2,
                               hints)) {
                changed = 1;
                if (++s->level[u] >= s->finest - 1) {
                    bad = u < bad ? u : bad;
                    break;
                }
            }
        }
        if (bad != SIZE_MAX)
            st = too_fine(s, s->upts[2 * bad], s->upts[2 * bad + 1]);
        else if (c1_memo_snap(&memo, &s->tree)) {
            st = nomem(s);
            break;
        }
        first = 0;
        if (st != QTM_OK || changed)
            continue;
        for (size_t u = 0; u < nu && st == QTM_OK; u++) {
            uint32_t cv = s->u_canon[u];
            if (g->out_start[cv + 1] - g->out_start[cv] >= 2)
                st = pair_descend(s, cv, s->level[u], 0, 0, &changed);
        }
        if (!changed)
            break;
        if (st == QTM_OK && qtm__progress(s->ctx, "refine", 0.1))
            st = qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled");
    }
    c1_memo_free(&memo);
    free(smk);
    free(dirty);
    free(seeded);
    free(order);
    int rc = st == QTM_OK ? qtm_tree_close(&s->tree, 2) : 0;
    if (rc)
        st = rc == -2 ? qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled") : nomem(s);
    qtm_tree_trim(&s->tree); /* complete: only looked up from here on */
    return st;
}

/* ---- leaves ---------------------------------------------------------------- */


static int collect_leaf(void *user, qtm_walk *w, int L, qtm_key b)
{
    pm *s = user;
    if (s->nl == s->lcap) /* (sized by qtm_tree_num_leaves) */
        return 1;
    leaf *f = &s->lv[s->nl++];
    uint64_t x[2];
    qtm_key_decode(2, b, x);
    f->L = L;
    f->x = x[0];
    f->y = x[1];
    f->anchor = anchor_of(s, L, b);
    f->mask = qtm_walk_split_sides2(w, L, b);
    f->c0 = f->c1 = 0;
    return 0;
}

static size_t find_leaf(const pm *s, qtm_key anchor)
{
    size_t lo = 0, hi = s->nl;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (s->lv[mid].anchor < anchor)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

static qtm_status leaf_faces(pm *s);

static qtm_status build_leaves(pm *s)
{
    s->lcap = qtm_tree_num_leaves(&s->tree);
    s->lv = malloc((s->lcap ? s->lcap : 1) * sizeof *s->lv);
    if (!s->lv)
        return nomem(s);
    qtm__huge_hint(s->lv, s->lcap * sizeof *s->lv);
    if (qtm_tree_walk_leaves(&s->tree, collect_leaf, s))
        return nomem(s);
    inclist il = {0};
    for (uint32_t e = 0; e < s->g->nseg; e++) {
        int rc = descend(s, e, 0, 0, 1.0, &il, NULL, NULL);
        if (rc) {
            free(il.a);
            return rc == -2 ? qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled") : nomem(s);
        }
    }
    qsort(il.a, il.n, sizeof *il.a, cmp_inc);
    s->cand = malloc((il.n ? il.n : 1) * sizeof *s->cand);
    if (!s->cand) {
        free(il.a);
        return nomem(s);
    }
    size_t nc = 0;
    for (size_t i = 0; i < il.n;) {
        if (qtm__tick_w(s->ctx, "warp", 0.4, 4)) {
            free(il.a);
            return qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled");
        }
        size_t j = i;
        while (j < il.n && il.a[j].anchor == il.a[i].anchor)
            j++;
        size_t li = find_leaf(s, il.a[i].anchor);
        if (li >= s->nl || s->lv[li].anchor != il.a[i].anchor) {
            free(il.a);
            return qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: segment incidence names no leaf");
        }
        s->lv[li].c0 = (uint32_t)nc;
        for (size_t a = i; a < j; a++)
            s->cand[nc++] = il.a[a].s;
        s->lv[li].c1 = (uint32_t)nc;
        i = j;
    }
    s->ncand = nc;
    free(il.a);
    /* the leaves (and leaf_near over them) stand for the tree from here on: freed
     * before the largest arrays (grid vertices, slots, the mesh) are made */
    qtm_tree_free(&s->tree);
    memset(&s->tree, 0, sizeof s->tree);
    return leaf_faces(s);
}

/* ---- faces of the leaves far from segments ----------------------------------- */

static uint32_t uf_find(uint32_t *up, uint32_t x)
{
    while (up[x] != x) {
        up[x] = up[up[x]];
        x = up[x];
    }
    return x;
}

static size_t leaf_near(const pm *s, size_t i, qtm_key a);

/* A leaf without candidate segments has none within its side of its box, so that
 * expanded box lies in one face, and two such leaves sharing part of a side have
 * overlapping expanded boxes: the same face. Union-find over those side contacts
 * (each contact is seen from the smaller leaf, whose side lies in the other's), then
 * one point location per class instead of one per leaf and piece. */
static qtm_status leaf_faces(pm *s)
{
    uint32_t *up = malloc((s->nl ? s->nl : 1) * sizeof *up);
    s->lface = malloc((s->nl ? s->nl : 1) * sizeof *s->lface);
    if (!up || !s->lface) {
        free(up);
        return nomem(s);
    }
    for (size_t i = 0; i < s->nl; i++)
        up[i] = (uint32_t)i;
    static const int dir[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (size_t i = 0; i < s->nl; i++) {
        const leaf *f = &s->lv[i];
        if (qtm__tick_w(s->ctx, "warp", 0.4, 4)) { /* seconds on millions of leaves */
            free(up);
            return qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled");
        }
        if (f->c0 != f->c1)
            continue;
        uint64_t x[2] = {f->x, f->y}, side = 1ULL << f->L;
        for (int d = 0; d < 4; d++) {
            if ((dir[d][0] < 0 && x[0] == 0) || (dir[d][1] < 0 && x[1] == 0) ||
                (dir[d][0] > 0 && x[0] + 1 >= side) || (dir[d][1] > 0 && x[1] + 1 >= side))
                continue;
            /* the neighbour's lower-left finest cell: the anchor moved by one side in
             * Morton arithmetic (no encoding) */
            qtm_key u = qtm_key2_xunit(s->finest - f->L);
            qtm_key nk = d == 0   ? qtm_key2_add_x(f->anchor, u)
                         : d == 1 ? qtm_key2_sub_x(f->anchor, u)
                         : d == 2 ? qtm_key2_add_y(f->anchor, u << 1)
                                  : qtm_key2_sub_y(f->anchor, u << 1);
            size_t j = leaf_near(s, i, nk);
            if (s->lv[j].c0 != s->lv[j].c1)
                continue;
            uint32_t a = uf_find(up, (uint32_t)i), b = uf_find(up, (uint32_t)j);
            if (a != b)
                up[a < b ? b : a] = a < b ? a : b;
        }
    }
    for (size_t i = 0; i < s->nl; i++) {
        s->lface[i] = -1;
        const leaf *f = &s->lv[i];
        if (qtm__tick(s->ctx, "warp", 0.4)) {
            free(up);
            return qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled");
        }
        if (f->c0 != f->c1)
            continue;
        uint32_t r = uf_find(up, (uint32_t)i);
        if (r < i) {
            s->lface[i] = s->lface[r];
            continue;
        }
        double x0, y0, h; /* the first leaf of its class */
        leaf_box(s, f, &x0, &y0, &h);
        if ((s->lface[i] = box_face(s, x0, y0, h)) < 0) {
            free(up);
            return qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: no face for the box near (%.17g, %.17g)", x0,
                             y0);
        }
    }
    free(up);
    return QTM_OK;
}

/* The face of a piece of leaf f from a point c inside it: the leaf's candidates are
 * every segment within its side of the box, so a ray from c that hits one of them
 * inside that margin has its first hit among them; else the global location. -1 when
 * c is on a segment or vertex. */
static int32_t piece_face(const pm *s, const leaf *f, const double c[2], double x0, double y0, double h)
{
    double lo = -0.5 * h, hi = 1.5 * h; /* half the margin: far above rounding */
    if (c[0] >= x0 + lo && c[0] <= x0 + hi && c[1] >= y0 + lo && c[1] <= y0 + hi) {
        int32_t r = qtm_pslg_face_near(s->g, c, s->cand + f->c0, f->c1 - f->c0, x0 + hi);
        if (r != -2)
            return r;
    }
    qtm_pslg_loc loc;
    qtm_pslg_locate(s->g, c, &loc);
    return loc.face;
}

/* ---- grid vertices ----------------------------------------------------------- */

/* A new vstate at the original grid point (x, y); UINT32_MAX on OOM. */
static uint32_t new_vstate(pm *s, double x, double y)
{
    if (s->nvs == s->vcap) {
        /* first about one per leaf (1.09 per leaf on uniform points in their hull), then
         * 1.5x: the largest array of the construction */
        size_t c = s->vcap ? s->vcap + s->vcap / 2 : s->nl + s->nl / 8 + 1024;
        vstate *p = realloc(s->vs, c * sizeof *p);
        if (!p)
            return UINT32_MAX;
        s->vs = p;
        s->vcap = c;
        qtm__huge_hint(p, c * sizeof *p);
    }
    vstate *v = &s->vs[s->nvs];
    v->ox = v->x = x;
    v->oy = v->y = y;
    v->tag = TAG_FREE;
    v->inp = 0;
    v->forbid = 0;
    v->mid = UINT32_MAX;
    return (uint32_t)s->nvs++;
}

/* The leaf containing the finest cell of key a: the last leaf whose anchor is not
 * above a (Morton order), by galloping from leaf i (neighbours are near). */
static size_t leaf_near(const pm *s, size_t i, qtm_key a)
{
    size_t lo, hi, step = 1; /* lv[lo].anchor <= a < lv[hi].anchor (hi = nl: none) */
    if (s->lv[i].anchor <= a) {
        for (lo = i;; step *= 2) {
            if (lo + step >= s->nl || s->lv[lo + step].anchor > a) {
                hi = lo + step < s->nl ? lo + step : s->nl;
                break;
            }
            lo += step;
        }
    } else {
        for (hi = i;; step *= 2) {
            if (hi < step) {
                lo = 0; /* the first leaf's anchor is 0 */
                break;
            }
            if (s->lv[hi - step].anchor <= a) {
                lo = hi - step;
                break;
            }
            hi -= step;
        }
    }
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (s->lv[mid].anchor <= a)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* Where the vstate of grid point (px, py) (finest units) is kept: every grid point is
 * the lower-left corner or the midpoint of the lower or left side of the leaf holding
 * the finest cell above and right of it (by 2:1 balance a smaller neighbour's corner
 * on a side is its midpoint; on the root's right or top side the cell to the left or
 * below is taken, and the point is a corner or side midpoint of that leaf). NULL if
 * the point is none of the leaf's positions. Replaces a hash of positions: the
 * lookups follow the Morton order of the leaves. */
static uint32_t *owner_slot(pm *s, size_t hint, uint64_t px, uint64_t py, qtm_key pk)
{
    static const signed char pos_of[3][3] = {{0, 1, 2}, {7, -1, 3}, {6, 5, 4}}; /* [dy][dx] */
    uint64_t N = 1ULL << s->finest;
    if (px >= N) /* pk: the key of (px, py), one lane past the root (finest <= 62) */
        pk = qtm_key2_sub_x(pk, 1);
    if (py >= N)
        pk = qtm_key2_sub_y(pk, 2);
    size_t b = leaf_near(s, hint, pk);
    const leaf *B = &s->lv[b];
    int sh = s->finest - B->L - 1; /* half a side is 2^sh finest cells */
    uint64_t half = 1ULL << sh, dx = px - (B->x << (sh + 1)), dy = py - (B->y << (sh + 1));
    if ((dx & (half - 1)) || (dy & (half - 1)) || dx > 2 * half || dy > 2 * half)
        return NULL;
    int p = pos_of[dy >> sh][dx >> sh];
    if (p < 0 || ((p & 1) && !(B->mask & (1 << (p >> 1)))))
        return NULL;
    return s->lslot + 8 * b + p;
}

/* The vstate of a grid point (owner_slot), created when new: UINT32_MAX on OOM,
 * UINT32_MAX - 1 (message set) when the point is no leaf vertex. */
static uint32_t grid_vertex(pm *s, size_t hint, uint64_t px, uint64_t py, qtm_key pk, double x, double y)
{
    uint32_t *o = owner_slot(s, hint, px, py, pk);
    if (!o) {
        qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: the grid point (%.17g, %.17g) is no leaf vertex", x, y);
        return UINT32_MAX - 1;
    }
    if (*o == UINT32_MAX)
        *o = new_vstate(s, x, y);
    return *o;
}

/* The leaf's grid vertices, counterclockwise from the lower-left corner (midpoints of
 * split sides included). Returns their number, -1 (OOM) or -2 (message set). */
static int leaf_grid(pm *s, const leaf *f, uint32_t vid[8])
{
    size_t li = (size_t)(f - s->lv);
    uint32_t *sl = s->lslot + 8 * li;
    int n = 0;
    uint64_t x[2] = {f->x, f->y};
    int sh = s->finest - f->L - 1;
    for (int p = 0; p < 8; p++) {
        if ((p & 1) && !(f->mask & (1 << (p >> 1))))
            continue;
        if (sl[p] == UINT32_MAX) {
            uint64_t X = 2 * x[0] + (uint64_t)pos_xy[p][0], Y = 2 * x[1] + (uint64_t)pos_xy[p][1];
            double gx = gcoord(s, 0, f->L + 1, X), gy = gcoord(s, 1, f->L + 1, Y);
            /* the lower-left corner and the lower and left midpoints are the leaf's own */
            uint32_t v;
            if (p == 0 || p == 1 || p == 7) {
                v = sl[p] = new_vstate(s, gx, gy);
            } else { /* the point's key from the anchor: offsets of 0, 1 or 2 half sides */
                qtm_key k = f->anchor;
                if (pos_xy[p][0])
                    k = qtm_key2_add_x(k, qtm_key2_xunit(sh + pos_xy[p][0] - 1));
                if (pos_xy[p][1])
                    k = qtm_key2_add_y(k, qtm_key2_xunit(sh + pos_xy[p][1] - 1) << 1);
                v = grid_vertex(s, li, X << sh, Y << sh, k, gx, gy);
            }
            if (v >= UINT32_MAX - 1)
                return v == UINT32_MAX ? -1 : -2;
            sl[p] = v;
        }
        vid[n++] = sl[p];
    }
    s->lvn[li] = 1;
    return n;
}

static int is_endpoint(const pm *s, uint32_t e, uint32_t canon)
{
    return s->g->seg[2 * e] == canon || s->g->seg[2 * e + 1] == canon;
}

/* Does grid vertex v lie on segment e (symbolically or exactly)? */
static int on_seg(const pm *s, uint32_t v, uint32_t e)
{
    const vstate *w = &s->vs[v];
    if (w->tag == (int32_t)e)
        return 1;
    if (w->tag == TAG_INPUT)
        return is_endpoint(s, e, s->u_canon[w->inp]);
    double p[2] = {w->x, w->y};
    return qtm_pred_on_segment(seg_a(s, e), seg_b(s, e), p);
}

/* Crossing of segment e with the edge between grid vertices a and b (canonical order
 * by original position, so both leaves sharing the edge get the same bits): returns
 * 1 for a proper crossing with *t along (first -> second) and the point, 0 none,
 * -1 for a degenerate contact the construction does not expect. */
static int crossing(const pm *s, uint32_t a, uint32_t b, uint32_t e, uint32_t *first, double *t, double q[2])
{
    if (on_seg(s, a, e) || on_seg(s, b, e))
        return 0;
    const vstate *va = &s->vs[a], *vb = &s->vs[b];
    if (vb->ox < va->ox || (vb->ox == va->ox && vb->oy < va->oy)) {
        const vstate *tmp = va;
        va = vb;
        vb = tmp;
        uint32_t ti = a;
        a = b;
        b = ti;
    }
    double P[2] = {va->x, va->y}, Q[2] = {vb->x, vb->y};
    const double *A = seg_a(s, e), *B = seg_b(s, e);
    qtm_segx r = qtm_pred_segments(P, Q, A, B);
    if (r == QTM_SEGX_DISJOINT)
        return 0;
    if (r != QTM_SEGX_PROPER)
        return -1;
    double dx = Q[0] - P[0], dy = Q[1] - P[1], ex = B[0] - A[0], ey = B[1] - A[1];
    double den = dx * ey - dy * ex;
    double tt = ((A[0] - P[0]) * ey - (A[1] - P[1]) * ex) / den;
    if (!(tt > 0))
        tt = 1e-12;
    if (!(tt < 1))
        tt = 1 - 1e-12;
    *first = a;
    *t = tt;
    q[0] = dx == 0 ? P[0] : P[0] + tt * dx;
    q[1] = dy == 0 ? P[1] : P[1] + tt * dy;
    return 1;
}

static int cmp_mover(const void *a, const void *b)
{
    const mover *x = a, *y = b;
    if (x->t != y->t)
        return x->t < y->t ? -1 : 1;
    return x->v < y->v ? -1 : x->v > y->v;
}

/* Paper Sec. 5.1 warping rule 3(b): when a segment crosses one half of a split side
 * (an edge between the side's midpoint and a corner), both ends of that half move onto
 * it. Our step 2 moves only the nearer end, which leaves the other one between the
 * crossing and the rest of the side: a sliver of the large box (the midpoint just past
 * the crossing and the far corner) or of the small one. The other end moves onto the
 * segment like the paper's step 2: vertically for slopes in [-1, 1], horizontally
 * otherwise. We do it only when that move is along the half itself: the other end then
 * joins the moved one (same bits: one mesh vertex, and the small box's side collapses,
 * leaving a triangle). Moving across a box could fold a face (tried: a hull input got
 * a face with no valid triangulation). */
static void split_side_rule(pm *s, const edge_seg *es, size_t nes)
{
    for (size_t i = 0; i < nes; i++) {
        if (!es[i].half)
            continue;
        uint32_t e = es[i].s;
        vstate *va = &s->vs[es[i].a], *vb = &s->vs[es[i].b];
        int ona = va->tag == (int32_t)e, onb = vb->tag == (int32_t)e;
        if (ona == onb)
            continue;
        vstate *z = ona ? va : vb, *o = ona ? vb : va;
        if (o->tag != TAG_FREE || o->forbid == 1)
            continue;
        double P[2] = {va->ox, va->oy}, Q[2] = {vb->ox, vb->oy};
        const double *A = seg_a(s, e), *B = seg_b(s, e);
        if (qtm_pred_segments(P, Q, A, B) != QTM_SEGX_PROPER)
            continue; /* the unwarped half was not crossed by e */
        /* the paper moves o vertically for slopes in [-1, 1], else horizontally;
         * when that is along the half (z moved along it too) o joins z */
        int vert = fabs(B[0] - A[0]) >= fabs(B[1] - A[1]);
        if (vert ? !(z->ox == o->ox && z->x == o->ox) : !(z->oy == o->oy && z->y == o->oy))
            continue; /* a move across the boxes could fold a face: left to step 2 */
        o->tag = (int32_t)e;
        o->x = z->x;
        o->y = z->y;
    }
}

/* Paper Sec. 5.1 warping rule 3(a): when both corners of a split side moved onto one
 * segment, the midpoint moves onto it too, perpendicular to the side as in the paper's
 * step 2 (vertically for slopes in [-1, 1] on a horizontal side); so it does, by 3(b),
 * onto a corner's segment that properly crosses the half between that corner and the
 * midpoint (the move split_side_rule leaves out: across the box). Left where it is, the
 * midpoint makes a sliver with the two corners when the segment passes close to it.
 * Only a short move (into the leaf at most half its side, outward at most a quarter:
 * within the near half of the small boxes' common side) is made, so no face folds. */
static void midpoint_rule(pm *s, const sside *tr, size_t ntr)
{
    for (size_t i = 0; i < ntr; i++) {
        vstate *c1 = &s->vs[tr[i].c1], *m = &s->vs[tr[i].m], *c2 = &s->vs[tr[i].c2];
        if (m->tag != TAG_FREE || m->forbid == 1)
            continue;
        int32_t e = -1;
        if (c1->tag >= 0 && c1->tag == c2->tag)
            e = c1->tag; /* 3(a) */
        for (int k = 0; k < 2 && e < 0; k++) { /* 3(b) across the box: a crossed half */
            const vstate *c = k ? c2 : c1;
            if (c->tag < 0)
                continue;
            double P[2] = {c->ox, c->oy}, Q[2] = {m->ox, m->oy};
            if (qtm_pred_segments(P, Q, seg_a(s, (uint32_t)c->tag), seg_b(s, (uint32_t)c->tag)) == QTM_SEGX_PROPER)
                e = c->tag;
        }
        if (e < 0)
            continue;
        const double *A = seg_a(s, (uint32_t)e), *B = seg_b(s, (uint32_t)e);
        double dx = B[0] - A[0], dy = B[1] - A[1], x, y, t;
        int horiz_side = c1->oy == c2->oy;
        if (horiz_side != (fabs(dx) >= fabs(dy)))
            continue; /* the paper's move would be along the side */
        if (horiz_side) {
            t = (m->ox - A[0]) / dx;
            x = m->ox;
            y = A[1] + t * dy;
        } else {
            t = (m->oy - A[1]) / dy;
            x = A[0] + t * dx;
            y = m->oy;
        }
        /* inward (into the leaf, whose interior is left of c1 -> c2) the point stays
         * between the side and the segment's piece in the leaf; outward it moves along
         * the small boxes' common side (h/2) and stays in its near half */
        double in = -(c2->oy - c1->oy) * (x - m->ox) + (c2->ox - c1->ox) * (y - m->oy);
        double lim = (in > 0 ? 0.5 : 0.25) * tr[i].h;
        if (!(t > 0 && t < 1) || !(fabs(x - m->ox) + fabs(y - m->oy) <= lim))
            continue;
        m->tag = e;
        m->x = x;
        m->y = y;
    }
}

static qtm_status warp(pm *s)
{
    for (size_t i = 0; i < s->nvs; i++) {
        s->vs[i].x = s->vs[i].ox;
        s->vs[i].y = s->vs[i].oy;
        s->vs[i].tag = TAG_FREE;
    }
    /* step 1: the nearest corner of each input vertex's leaf moves to it */
    for (size_t u = 0; u < s->nu; u++) {
        int L = s->level[u];
        uint64_t bx = s->pos[2 * u] >> (s->finest - L), by = s->pos[2 * u + 1] >> (s->finest - L);
        double l = bside(s, L);
        double ux = (s->upts[2 * u] - gcoord(s, 0, L, bx)) / l;
        double uy = (s->upts[2 * u + 1] - gcoord(s, 1, L, by)) / l;
        uint64_t cx = bx + (ux >= 0.5 ? 1 : 0), cy = by + (uy >= 0.5 ? 1 : 0);
        uint64_t pc[2] = {cx << (s->finest - L), cy << (s->finest - L)};
        uint32_t v = grid_vertex(s, 0, pc[0], pc[1], qtm_key_encode(2, pc), gcoord(s, 0, L, cx),
                                 gcoord(s, 1, L, cy));
        if (v >= UINT32_MAX - 1)
            return v == UINT32_MAX ? nomem(s) : QTM_ERR_INTERNAL;
        if (s->vs[v].tag != TAG_FREE)
            return qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: two input vertices warp one corner");
        s->vs[v].tag = TAG_INPUT;
        s->vs[v].inp = (uint32_t)u;
        s->vs[v].x = s->upts[2 * u];
        s->vs[v].y = s->upts[2 * u + 1];
    }
    /* edges of the leaves near segments, with their candidate segments */
    edge_seg *es = NULL;
    size_t nes = 0, escap = 0;
    sside *tr = NULL;
    size_t ntr = 0, trcap = 0;
    for (size_t i = 0; i < s->nl; i++) {
        const leaf *f = &s->lv[i];
        if (f->c0 == f->c1)
            continue;
        uint32_t vid[8];
        int n = cancelled(s, "warp", 0.5) ? -3 : leaf_grid(s, f, vid);
        if (n < 0) {
            free(es);
            free(tr);
            return n == -1 ? nomem(s) : n == -3 ? QTM_ERR_CANCELLED : QTM_ERR_INTERNAL;
        }
        double side = bside(s, f->L);
        unsigned char mid[8]; /* vid[k] is the midpoint of a split side (leaf_grid's order) */
        for (int p = 0, k = 0; p < 8; p++)
            if (!(p & 1) || (f->mask & (1 << (p >> 1))))
                mid[k++] = (unsigned char)(p & 1);
        for (int k = 0; k < n; k++) {
            if (mid[k]) {
                if (ntr == trcap) {
                    size_t nc = trcap ? 2 * trcap : 1024;
                    sside *p = realloc(tr, nc * sizeof *p);
                    if (!p) {
                        free(es);
                        free(tr);
                        return nomem(s);
                    }
                    tr = p;
                    trcap = nc;
                }
                tr[ntr].c1 = vid[(k + n - 1) % n];
                tr[ntr].m = vid[k];
                tr[ntr].c2 = vid[(k + 1) % n];
                tr[ntr++].h = side;
            }
        }
        for (int k = 0; k < n; k++)
            for (uint32_t c = f->c0; c < f->c1; c++) {
                if (nes == escap) {
                    size_t nc = escap ? 2 * escap : 4096;
                    edge_seg *p = realloc(es, nc * sizeof *p);
                    if (!p) {
                        free(es);
                        free(tr);
                        return nomem(s);
                    }
                    es = p;
                    escap = nc;
                }
                es[nes].a = vid[k];
                es[nes].b = vid[(k + 1) % n];
                es[nes].half = mid[k] | mid[(k + 1) % n];
                es[nes++].s = s->cand[c];
            }
    }
    /* step 2: rounds of moving the nearer endpoint of each crossed edge onto the segment */
    mover *mv = malloc((nes ? nes : 1) * sizeof *mv);
    if (!mv) {
        free(es);
        free(tr);
        return nomem(s);
    }
    qtm_status st = QTM_OK;
    for (int round = 0; round < 8 && st == QTM_OK; round++) {
        size_t nm = 0;
        for (size_t i = 0; i < nes; i++) {
            uint32_t first;
            double t, q[2];
            if ((st = cancelled(s, "warp", 0.5)) != QTM_OK)
                break;
            int r = crossing(s, es[i].a, es[i].b, es[i].s, &first, &t, q);
            if (r < 0) {
                st = qtm__fail(s->ctx, QTM_ERR_INTERNAL,
                               "internal error: segment %u touches a box edge at a degenerate position near "
                               "(%.17g, %.17g)",
                               es[i].s + 1, s->vs[es[i].a].x, s->vs[es[i].a].y);
                break;
            }
            if (r == 0)
                continue;
            uint32_t other = first == es[i].a ? es[i].b : es[i].a;
            uint32_t z = t <= 0.5 ? first : other;
            double tz = t <= 0.5 ? t : 1 - t;
            uint32_t zf = z == first ? other : first;
            if (s->vs[zf].forbid == 3 && s->vs[zf].tag == TAG_FREE && 1 - tz <= FAR_MOVE) {
                z = zf; /* repair: this vertex is to move onto a segment, first */
                tz = 0;
            }
            if (s->vs[z].forbid == 1) { /* repair: the far endpoint moves instead */
                z = z == first ? other : first;
                tz = 1 - tz;
                if (s->vs[z].forbid == 1 || tz > FAR_MOVE)
                    continue;
            }
            if (s->vs[z].tag != TAG_FREE)
                continue;
            /* no move longer than FAR_MOVE of the edge's original length: bounds the
             * displacement of every grid vertex (size field, docs section 7) */
            uint32_t zo = z == es[i].a ? es[i].b : es[i].a;
            double lam = hypot(s->vs[z].ox - s->vs[zo].ox, s->vs[z].oy - s->vs[zo].oy);
            if (!(hypot(q[0] - s->vs[z].x, q[1] - s->vs[z].y) <= FAR_MOVE * lam))
                continue;
            mv[nm].t = tz;
            mv[nm].v = z;
            mv[nm].s = (int32_t)es[i].s;
            mv[nm].x = q[0];
            mv[nm++].y = q[1];
        }
        if (st != QTM_OK || nm == 0)
            break;
        qsort(mv, nm, sizeof *mv, cmp_mover);
        for (size_t i = 0; i < nm; i++) {
            vstate *w = &s->vs[mv[i].v];
            if (w->tag != TAG_FREE)
                continue;
            w->tag = mv[i].s;
            w->x = mv[i].x;
            w->y = mv[i].y;
        }
        split_side_rule(s, es, nes);
        midpoint_rule(s, tr, ntr);
    }
    free(mv);
    free(es);
    free(tr);
    return st;
}

/* ---- faces and triangles ------------------------------------------------------ */

typedef struct pvert {
    double x, y;
    uint64_t on;      /* bit c: on segment cs[c] of mesh_leaf's list (the leaf's candidates
                       * its polygon touches, in candidate order) */
    int32_t grid;     /* vstate index, or -1 for a crossing point */
    int32_t seg;      /* crossing: its segment */
    uint32_t ea, eb;  /* crossing: the grid vertices of its edge */
} pvert;

static uint32_t mesh_vertex(pm *s, double x, double y)
{
    qtm_mesh *m = s->m;
    uint32_t id = phash_get(&s->mv, m->coords, x, y, (uint32_t)m->nv);
    if (id >= UINT32_MAX - 1)
        return UINT32_MAX;
    if (id == m->nv) {
        if (qtm__mesh_reserve_vertices(m, m->nv + 1))
            return UINT32_MAX;
        m->coords[2 * m->nv] = x;
        m->coords[2 * m->nv + 1] = y;
        m->nv++;
    }
    return id;
}

/* A mesh vertex that no other point can coincide with (grid_alone): no hash entry.
 * The numbering is that of mesh_vertex, which would have found nothing. */
static uint32_t new_mesh_vertex(pm *s, double x, double y)
{
    qtm_mesh *m = s->m;
    if (m->nv >= UINT32_MAX - 2 || qtm__mesh_reserve_vertices(m, m->nv + 1))
        return UINT32_MAX;
    m->coords[2 * m->nv] = x;
    m->coords[2 * m->nv + 1] = y;
    return (uint32_t)m->nv++;
}

/* Grid vertex v, first met by a leaf with no candidate segment, is at a point no other
 * mesh vertex can have, so it needs no hash lookup (at 1e5 points the lookups, two
 * cache misses each, were 8% of the run). Other vertices are: input points (an input
 * point at a grid point warps that very vertex: tagged TAG_INPUT), vertices moved onto
 * segments and crossings (on a segment, which would pass through v, a corner of the
 * leaf, so be one of its candidates: a leaf's candidates are the segments meeting its
 * box expanded by its side), and fan centres (inside a leaf's polygon, which the
 * polygons' tiling keeps off every polygon vertex). So: unmoved and untagged. */
static int grid_alone(const pm *s, uint32_t v)
{
    const vstate *w = &s->vs[v];
    return w->tag == TAG_FREE && w->x == w->ox && w->y == w->oy;
}

static int push_edge(pm *s, uint32_t a, uint32_t b, uint32_t e)
{
    if (s->neg == s->egcap) {
        size_t c = s->egcap ? 2 * s->egcap : 4096;
        uint32_t *p = realloc(s->eg, 3 * c * sizeof *p);
        if (!p)
            return -1;
        s->eg = p;
        s->egcap = c;
    }
    s->eg[3 * s->neg] = a < b ? a : b;
    s->eg[3 * s->neg + 1] = a < b ? b : a;
    s->eg[3 * s->neg + 2] = e;
    s->neg++;
    return 0;
}

static int orient(const pvert *a, const pvert *b, const pvert *c)
{
    double p[2] = {a->x, a->y}, q[2] = {b->x, b->y}, r[2] = {c->x, c->y};
    return qtm_pred_orient2d(p, q, r);
}

/* Is (i, j) a diagonal of the counterclockwise polygon idx[0..n-1] (indices into pv)? */
static int is_diagonal(const pvert *pv, const int *idx, int n, int i, int j)
{
    const pvert *a = &pv[idx[i]], *b = &pv[idx[j]];
    for (int end = 0; end < 2; end++) {
        int c = end ? j : i;
        const pvert *o = end ? a : b, *cur = &pv[idx[c]];
        const pvert *a0 = &pv[idx[(c + n - 1) % n]], *a1 = &pv[idx[(c + 1) % n]];
        int incone;
        if (orient(cur, a1, a0) >= 0)
            incone = orient(cur, o, a0) > 0 && orient(o, cur, a1) > 0;
        else
            incone = !(orient(cur, o, a1) >= 0 && orient(o, cur, a0) >= 0);
        if (!incone)
            return 0;
    }
    double p[2] = {a->x, a->y}, q[2] = {b->x, b->y};
    for (int k = 0; k < n; k++) {
        int k1 = (k + 1) % n;
        if (k == i || k == j || k1 == i || k1 == j)
            continue;
        double c[2] = {pv[idx[k]].x, pv[idx[k]].y}, d[2] = {pv[idx[k1]].x, pv[idx[k1]].y};
        if (qtm_pred_segments(p, q, c, d) != QTM_SEGX_DISJOINT)
            return 0;
    }
    return 1;
}

static qtm_status bound_fail(pm *s, const double *a, const double *b, const double *c, double asp, double ang)
{
    double cx = (a[0] + b[0] + c[0]) / 3, cy = (a[1] + b[1] + c[1]) / 3;
    s->acute_miss = s->acute;
    if (s->acute)
        return qtm__fail(s->ctx, QTM_ERR_INPUT,
                         "not supported yet: the input has an angle of %.6g degrees at vertex %u (%.17g, %.17g); "
                         "without the corner cut a triangle near (%.6g, %.6g) has aspect ratio %.4g and smallest "
                         "angle %.4g degrees "
                         "(bound: aspect <= %.4g, angles >= %.4g)",
                         s->g->min_angle_domain, s->g->min_angle_vertex + 1,
                         s->g->pts[2 * (size_t)s->g->min_angle_vertex], s->g->pts[2 * (size_t)s->g->min_angle_vertex + 1],
                         cx, cy, asp, ang, s->amax, s->angmin);
    /* valid input whose warped boxes this construction cannot triangulate within the
     * bound (no proof covers its rules 3(a)/3(b): docs/theorem6-8.md section 8) */
    return qtm__fail(s->ctx, QTM_ERR_UNSUPPORTED,
                     "not supported yet: the warped quadtree leaves a triangle near (%.17g, %.17g) with aspect ratio "
                     "%.6g and smallest angle %.6g degrees (bound: aspect <= %.4g, angles >= %.4g) after %d repair "
                     "passes",
                     cx, cy, asp, ang, s->amax, s->angmin, s->pass);
}

/* Repair after a triangle (corners tri3, indices into idx) missed the bound: forbid
 * the snapped vertex of this triangle that moved farthest, or release one. */
static void repair_blame(pm *s, const pvert *pv, const int *idx, int n, const int tri3[3])
{
    /* repair: forbid the snapped vertex of this triangle that moved farthest */
    int32_t bestv = -1;
    double bd = -1;
    for (int e = 0; e < 3; e++) {
        int q = tri3[e];
        if (q >= n || pv[idx[q]].grid < 0)
            continue;
        vstate *w = &s->vs[pv[idx[q]].grid];
        if (w->tag < 0 || w->forbid)
            continue;
        /* (a vertex released below is never forbidden again) */
        double d = fabs(w->x - w->ox) + fabs(w->y - w->oy);
        if (d > bd) {
            bd = d;
            bestv = pv[idx[q]].grid;
        }
    }
    if (bestv >= 0) {
        s->vs[bestv].forbid = 1;
        s->nforbid++;
    } else {
        /* no snapped vertex to blame: release a forbidden one of this
         * triangle (an earlier repair kept it off a segment it should be on) */
        int released = 0;
        for (int e = 0; e < 3 && !released; e++) {
            int q = tri3[e];
            if (q < n && pv[idx[q]].grid >= 0 && s->vs[pv[idx[q]].grid].forbid == 1) {
                s->vs[pv[idx[q]].grid].forbid = 2;
                released = 1;
            }
        }
        for (int e = 0; e < 3 && !released; e++) {
            int q = tri3[e];
            if (q >= n || pv[idx[q]].grid >= 0)
                continue;
            uint32_t ends[2] = {pv[idx[q]].ea, pv[idx[q]].eb};
            for (int k = 0; k < 2 && !released; k++)
                if (s->vs[ends[k]].forbid == 1) {
                    s->vs[ends[k]].forbid = 2;
                    released = 1;
                }
        }
        for (int e = 0; e < 3 && !released; e++) {
            /* nothing to release: ask a free corner of it to move onto a segment */
            int q = tri3[e];
            if (q < n && pv[idx[q]].grid >= 0 && s->vs[pv[idx[q]].grid].tag == TAG_FREE &&
                s->vs[pv[idx[q]].grid].forbid == 0) {
                s->vs[pv[idx[q]].grid].forbid = 3;
                released = 1;
            }
        }
        s->nforbid += (size_t)released;
    }
}

/* Evaluation-only pass: the bound test of emit_piece on the piece's own coordinates
 * (equal to the mesh vertices' coordinates, which are looked up by them). */
static qtm_status check_piece(pm *s, const pvert *pv, const int *idx, int n, const int (*tri)[3], int nt,
                              const double cxy[2])
{
    for (int t = 0; t < nt; t++) {
        double P3[3][2];
        for (int e = 0; e < 3; e++) {
            int q = tri[t][e];
            P3[e][0] = q < n ? pv[idx[q]].x : cxy[0];
            P3[e][1] = q < n ? pv[idx[q]].y : cxy[1];
        }
        double asp = qtm_tri_aspect(P3[0], P3[1], P3[2]), ang[3];
        qtm_tri_angles(P3[0], P3[1], P3[2], ang);
        double mn = fmin(ang[0], fmin(ang[1], ang[2]));
        if (!(asp <= s->amax * (1 + 1e-9)) || !(mn >= s->angmin - 1e-9)) {
            if (!s->collect)
                return bound_fail(s, P3[0], P3[1], P3[2], asp, mn);
            s->nfail++;
            repair_blame(s, pv, idx, n, tri[t]);
            return QTM_OK;
        }
    }
    return QTM_OK;
}

/* The size field, checked per triangle: 1 if the triangle of leaf f meets it, 0 if
 * not (the leaf is recorded for the size retry), -1 out of memory, -2 a miss the
 * argument of section 7 excludes (message set). */
static int size_check(pm *s, const leaf *f, const double *a, const double *b, const double *c, double marea)
{
    if (!(s->max_edge > 0) && !(marea > 0) && !qtm__size_on(&s->size))
        return 1; /* no size field here */
    double e = fmax(hypot(b[0] - a[0], b[1] - a[1]), fmax(hypot(c[0] - b[0], c[1] - b[1]), hypot(a[0] - c[0], a[1] - c[1])));
    double A = 0.5 * fabs(qtm_tri_area2(a, b, c));
    int long_e = s->max_edge > 0 && !(e <= s->max_edge * (1 + 1e-12));
    int big_a = marea > 0 && !(A <= marea * (1 + 1e-12));
    double l = bside(s, f->L);
    int long_f = 0, f_excluded = 1; /* the user's field: an edge over h at its midpoint */
    if (qtm__size_on(&s->size)) {
        const double *q[3] = {a, b, c};
        for (int i = 0; i < 3; i++) {
            const double *u = q[i], *v = q[(i + 1) % 3];
            double hm = qtm__size_at(&s->size, 0.5 * (u[0] + v[0]), 0.5 * (u[1] + v[1]));
            if (!(hypot(v[0] - u[0], v[1] - u[1]) <= hm)) {
                long_f = 1;
                f_excluded &= l * NEAR_FACTOR <= hm;
            }
        }
    }
    if (!long_e && !big_a && !long_f)
        return 1;
    if ((!long_e || l * NEAR_FACTOR <= s->max_edge) &&
        (!big_a || sqrt(3.0) / 4 * (NEAR_FACTOR * l) * (NEAR_FACTOR * l) <= marea) && (!long_f || f_excluded)) {
        qtm__fail(s->ctx, QTM_ERR_INTERNAL,
                  "internal error: a triangle near (%.17g, %.17g) in a box of side %.17g has longest edge %.17g "
                  "(max size %.17g) and area %.17g (region max area %.17g)",
                  a[0], a[1], l, e, s->max_edge, A, marea);
        return -2;
    }
    qtm_key fk = leaf_key(f);
    if (s->nmiss && s->miss[s->nmiss - 1].L == f->L && s->miss[s->nmiss - 1].k == fk)
        return 0;
    if (s->nmiss == s->misscap) {
        size_t nc = s->misscap ? 2 * s->misscap : 64;
        sbox *p = realloc(s->miss, nc * sizeof *p);
        if (!p)
            return -1;
        s->miss = p;
        s->misscap = nc;
    }
    s->miss[s->nmiss].L = f->L;
    s->miss[s->nmiss++].k = fk;
    return 0;
}

/* The triangulation of a piece with corners v (in box units): returns the number of
 * triangles (0: none valid), with the fan point cpt when *centre. A function of v and
 * the bound only, so unwarped leaves share it (leaf_tpl). */
static int choose_tri(const pm *s, int n, const double (*v)[2], int (*tri)[3], int *centre, double cpt[2])
{
    int nt = 0;
    *centre = 0;
    /* Candidates for an interior fan point: the box centre, the vertex centroid and
     * the area centroid of the piece; the first triangulation meeting the bound wins,
     * else the one closest to it. */
    enum { NGRID = 9, NCAND = 3 + NGRID * NGRID };
    double cands[NCAND][2] = {{0.5, 0.5}, {0, 0}, {0, 0}}, A2 = 0;
    double bx0 = INFINITY, by0 = INFINITY, bx1 = -INFINITY, by1 = -INFINITY;
    for (int k = 0; k < n; k++) {
        bx0 = fmin(bx0, v[k][0]);
        bx1 = fmax(bx1, v[k][0]);
        by0 = fmin(by0, v[k][1]);
        by1 = fmax(by1, v[k][1]);
    }
    for (int gy = 0; gy < NGRID; gy++) /* then a grid over the bounding box */
        for (int gx = 0; gx < NGRID; gx++) {
            cands[3 + gy * NGRID + gx][0] = bx0 + (bx1 - bx0) * (gx + 1) / (NGRID + 1);
            cands[3 + gy * NGRID + gx][1] = by0 + (by1 - by0) * (gy + 1) / (NGRID + 1);
        }
    for (int k = 0; k < n; k++) {
        int k1 = (k + 1) % n;
        double cr = v[k][0] * v[k1][1] - v[k1][0] * v[k][1];
        cands[1][0] += v[k][0] / n;
        cands[1][1] += v[k][1] / n;
        cands[2][0] += (v[k][0] + v[k1][0]) * cr;
        cands[2][1] += (v[k][1] + v[k1][1]) * cr;
        A2 += cr;
    }
    cands[2][0] /= 3 * A2;
    cands[2][1] /= 3 * A2;
    double bestscore = -1;
    cpt[0] = cpt[1] = 0.5;
    for (int ci = -1; ci < NCAND && bestscore < 1; ci++) {
        int tt[QTM_POLY_MAX][3], cen_used = ci >= 0, ntt;
        if (ci < 0) /* diagonals only */
            ntt = isfinite(qtm_poly_triangulate(n, (const double(*)[2])v, tt)) ? n - 2 : 0;
        else
            ntt = isfinite(qtm_poly_fan(n, (const double(*)[2])v, cands[ci], tt)) ? n : 0;
        if (ntt == 0)
            continue;
        double score = INFINITY;
        for (int t = 0; t < ntt; t++) {
            const double *P3[3];
            for (int e = 0; e < 3; e++)
                P3[e] = tt[t][e] < n ? v[tt[t][e]] : cands[ci < 0 ? 0 : ci];
            double ang[3];
            qtm_tri_angles(P3[0], P3[1], P3[2], ang);
            double mn = fmin(ang[0], fmin(ang[1], ang[2]));
            score = fmin(score, fmin(mn / s->angmin, s->amax / qtm_tri_aspect(P3[0], P3[1], P3[2])));
        }
        if (score > bestscore) {
            bestscore = score;
            nt = ntt;
            *centre = cen_used;
            memcpy(tri, tt, sizeof tt);
            cpt[0] = cands[ci < 0 ? 0 : ci][0];
            cpt[1] = cands[ci < 0 ? 0 : ci][1];
        }
    }
    return nt;
}

/* Triangulates the sub-polygon idx[0..n-1] of leaf polygon pv; keeps it if inside
 * (face: the leaf's face when no segment is near, else -1: found here). tp: the
 * triangulation when known (an unwarped leaf's template), with tq its triangles'
 * aspect ratios and smallest angles when those are known too. */
/* Room for n region attributes (meshes of inputs with regions). */
static int reserve_attr(pm *s, size_t n)
{
    qtm_mesh *m = s->m;
    if (!s->in->nregion || s->attr_cap >= n)
        return 0;
    size_t ncap = s->attr_cap ? 2 * s->attr_cap : 4096;
    while (ncap < n)
        ncap *= 2;
    double *p = realloc(m->elem_attr, ncap * sizeof *p);
    if (!p)
        return -1;
    m->elem_attr = p;
    s->attr_cap = ncap;
    return 0;
}

static qtm_status emit_piece(pm *s, const leaf *f, int32_t face, const pvert *pv, const int *idx, int n, double x0,
                             double y0, double h, const leaf_tpl *tp, const double (*tq)[2], const uint32_t *cs)
{
    if (n > QTM_POLY_MAX)
        return qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: a face near (%.17g, %.17g) has %d vertices", x0,
                         y0, n);
    int tri_own[QTM_POLY_MAX][3], centre, nt;
    const int(*tri)[3] = (const int(*)[3])tri_own;
    double cpt[2];
    if (tp) {
        nt = tp->nt;
        centre = tp->centre;
        tri = (const int(*)[3])tp->tri;
        cpt[0] = tp->cpt[0];
        cpt[1] = tp->cpt[1];
    } else {
        double v[QTM_POLY_MAX][2];
        for (int k = 0; k < n; k++) {
            v[k][0] = (pv[idx[k]].x - x0) / h;
            v[k][1] = (pv[idx[k]].y - y0) / h;
        }
        nt = choose_tri(s, n, (const double(*)[2])v, tri_own, &centre, cpt);
    }
    if (nt == 0)
        return qtm__fail(s->ctx, QTM_ERR_INTERNAL,
                         "internal error: a face near (%.17g, %.17g) (level %d) has no valid triangulation", x0, y0,
                         f->L);
    double cxy[2] = {x0 + cpt[0] * h, y0 + cpt[1] * h};
    if (face < 0) {
        /* classify by the centroid of the largest triangle */
        int big = 0;
        double bigA = -1;
        for (int t = 0; t < nt; t++) {
            double P[3][2];
            for (int e = 0; e < 3; e++) {
                int q = tri[t][e];
                P[e][0] = q < n ? pv[idx[q]].x : cxy[0];
                P[e][1] = q < n ? pv[idx[q]].y : cxy[1];
            }
            double A = qtm_tri_area2(P[0], P[1], P[2]);
            if (A > bigA) {
                bigA = A;
                big = t;
            }
        }
        double P[3][2];
        for (int e = 0; e < 3; e++) {
            int q = tri[big][e];
            P[e][0] = q < n ? pv[idx[q]].x : cxy[0];
            P[e][1] = q < n ? pv[idx[q]].y : cxy[1];
        }
        double cen[2] = {(P[0][0] + P[1][0] + P[2][0]) / 3, (P[0][1] + P[1][1] + P[2][1]) / 3};
        face = piece_face(s, f, cen, x0, y0, h);
        if (face < 0)
            return qtm__fail(s->ctx, QTM_ERR_INTERNAL,
                             "internal error: a face near (%.17g, %.17g) straddles a segment", cen[0], cen[1]);
    }
    if (!s->g->face_in_domain[face])
        return QTM_OK;
    if (!s->build)
        return tq ? QTM_OK : check_piece(s, pv, idx, n, tri, nt, cxy); /* tq: all meet the bound */
    double attr = s->g->face_attr[face], marea = s->g->face_max_area[face];
    uint32_t id[QTM_POLY_MAX + 1];
    for (int k = 0; k < n; k++) {
        /* prefetch the hash slots of the points still to look up: each is a random
         * line of a table of tens of MB, and the lookups below then overlap (no
         * semantic effect; the table may grow before the lookup, then it just misses) */
        const pvert *q = &pv[idx[k]];
        if (s->mv.cap && (q->grid < 0 || s->vs[q->grid].mid == UINT32_MAX))
            PM_PREFETCH(s->mv.val + (hbits(q->x, q->y) & (s->mv.cap - 1)));
    }
    for (int k = 0; k < n; k++) {
        /* a grid vertex keeps its mesh vertex: one hash lookup per point, not per leaf
         * using it (the position is final while the mesh is made) */
        const pvert *q = &pv[idx[k]];
        uint32_t *mid = q->grid >= 0 ? &s->vs[q->grid].mid : NULL;
        if (mid && *mid != UINT32_MAX)
            id[k] = *mid;
        else if (mid && f->c0 == f->c1 && grid_alone(s, (uint32_t)q->grid)) {
            if ((id[k] = new_mesh_vertex(s, q->x, q->y)) == UINT32_MAX)
                return nomem(s);
            *mid = id[k];
        } else if ((id[k] = mesh_vertex(s, q->x, q->y)) == UINT32_MAX)
            return nomem(s);
        else if (mid)
            *mid = id[k];
    }
    if (centre && (id[n] = mesh_vertex(s, cxy[0], cxy[1])) == UINT32_MAX)
        return nomem(s);
    qtm_mesh *m = s->m;
    /* tq holds for these coordinates: a mesh vertex made earlier at an equal point
     * could differ in the sign of a zero */
    for (int k = 0; k <= n && tq; k++)
        if ((k < n || centre) &&
            memcmp(m->coords + 2 * (size_t)id[k], k < n ? (const double[2]){pv[idx[k]].x, pv[idx[k]].y} : cxy,
                   2 * sizeof(double)))
            tq = NULL;
    if (qtm__mesh_reserve_elements(m, m->ne + (size_t)nt))
        return nomem(s);
    if (reserve_attr(s, m->ne + (size_t)nt))
        return nomem(s);
    for (int t = 0; t < nt; t++) {
        const double *a = m->coords + 2 * (size_t)id[tri[t][0]], *b = m->coords + 2 * (size_t)id[tri[t][1]],
                     *c3 = m->coords + 2 * (size_t)id[tri[t][2]];
        double asp, mn;
        if (tq) {
            asp = tq[t][0];
            mn = tq[t][1];
        } else {
            double ang[3];
            asp = qtm_tri_aspect(a, b, c3);
            qtm_tri_angles(a, b, c3, ang);
            mn = fmin(ang[0], fmin(ang[1], ang[2]));
        }
        if (!(asp <= s->amax * (1 + 1e-9)) || !(mn >= s->angmin - 1e-9)) {
            if (!s->collect)
                return bound_fail(s, a, b, c3, asp, mn);
            s->nfail++;
            repair_blame(s, pv, idx, n, tri[t]);
            return QTM_OK;
        }
        int sz = size_check(s, f, a, b, c3, marea);
        if (sz == -1)
            return nomem(s);
        if (sz == -2)
            return QTM_ERR_INTERNAL;
        s->worst_aspect = fmax(s->worst_aspect, asp);
        s->worst_angle = fmin(s->worst_angle, mn);
        uint32_t *T = m->elems + 3 * m->ne;
        T[0] = id[tri[t][0]];
        T[1] = id[tri[t][1]];
        T[2] = id[tri[t][2]];
        if (m->elem_attr)
            m->elem_attr[m->ne] = attr;
        m->ne++;
    }
    /* segment edges on this piece's boundary */
    for (int k = 0; k < n; k++) {
        int k1 = (k + 1) % n;
        uint64_t com = pv[idx[k]].on & pv[idx[k1]].on;
        if (!com)
            continue;
        int bit = 0;
        while (!(com >> bit & 1))
            bit++;
        if (push_edge(s, id[k], id[k1], cs[bit]))
            return nomem(s);
    }
    return QTM_OK;
}

typedef struct projsort {
    double t;
    int i;
} projsort;

static int cmp_proj(const void *a, const void *b)
{
    const projsort *x = a, *y = b;
    return x->t < y->t ? -1 : x->t > y->t;
}

/* A leaf with no segment near whose grid vertices did not move: its polygon in pv
 * (as mesh_leaf makes it: no crossings, nothing to merge) and the template of its
 * mask (made on first use); NULL when a vertex moved. */
static const leaf_tpl *leaf_template(pm *s, const leaf *f, const uint32_t *vid, int n, double x0, double y0,
                                     double h, pvert *pv)
{
    leaf_tpl *tp = &s->tpl[f->mask & 15];
    if (!tp->made) {
        tp->n = 0;
        for (int p = 0; p < 8; p++)
            if (!(p & 1) || (f->mask & (1 << (p >> 1)))) {
                tp->v[tp->n][0] = 0.5 * pos_xy[p][0];
                tp->v[tp->n++][1] = 0.5 * pos_xy[p][1];
            }
        tp->nt = choose_tri(s, tp->n, (const double(*)[2])tp->v, tp->tri, &tp->centre, tp->cpt);
        tp->made = 1;
    }
    if (n != tp->n)
        return NULL;
    for (int k = 0; k < n; k++) {
        const vstate *w = &s->vs[vid[k]];
        /* bit equality: the template holds only for exactly these corners */
        double v[2] = {(w->x - x0) / h, (w->y - y0) / h};
        if (memcmp(&w->x, &w->ox, sizeof w->x) || memcmp(&w->y, &w->oy, sizeof w->y) ||
            memcmp(v, tp->v[k], sizeof v))
            return NULL;
        pv[k].x = w->x;
        pv[k].y = w->y;
        pv[k].grid = (int32_t)vid[k];
        pv[k].seg = -1;
        pv[k].on = 0;
    }
    return tp;
}

/* The aspect ratios and smallest angles of template tp's triangles in leaf f (pv from
 * leaf_template), computed once per mask and level; NULL when they may differ between
 * leaves (a fan point off the grid: its rounding depends on the position) or a
 * triangle misses the bound (emit_piece then does the repair bookkeeping). */
static const double (*template_quality(pm *s, const leaf *f, const leaf_tpl *tp, const pvert *pv, double x0,
                                       double y0, double h))[2]
{
    if (tp->nt == 0 || (tp->centre && !(tp->cpt[0] == 0.5 && tp->cpt[1] == 0.5)))
        return NULL;
    if (!s->tplq) {
        size_t nq = 16 * ((size_t)s->finest + 1);
        s->tplq = malloc(nq * sizeof *s->tplq);
        s->tplq_st = calloc(nq, 1);
        if (!s->tplq || !s->tplq_st) { /* computed per leaf instead */
            free(s->tplq);
            free(s->tplq_st);
            s->tplq = NULL;
            s->tplq_st = NULL;
            return NULL;
        }
    }
    size_t qi = (size_t)(f->mask & 15) * ((size_t)s->finest + 1) + (size_t)f->L;
    if (s->tplq_st[qi] == 0) {
        double cxy[2] = {x0 + tp->cpt[0] * h, y0 + tp->cpt[1] * h};
        s->tplq_st[qi] = 1;
        for (int t = 0; t < tp->nt; t++) {
            double P3[3][2];
            for (int e = 0; e < 3; e++) {
                int q = tp->tri[t][e];
                P3[e][0] = q < tp->n ? pv[q].x : cxy[0];
                P3[e][1] = q < tp->n ? pv[q].y : cxy[1];
            }
            double ang[3], asp = qtm_tri_aspect(P3[0], P3[1], P3[2]);
            qtm_tri_angles(P3[0], P3[1], P3[2], ang);
            double mn = fmin(ang[0], fmin(ang[1], ang[2]));
            s->tplq[qi][t][0] = asp;
            s->tplq[qi][t][1] = mn;
            if (!(asp <= s->amax * (1 + 1e-9)) || !(mn >= s->angmin - 1e-9))
                s->tplq_st[qi] = 2;
        }
    }
    return s->tplq_st[qi] == 1 ? (const double(*)[2])s->tplq[qi] : NULL;
}

static qtm_status mesh_leaf(pm *s, const leaf *f)
{
    static const int ident[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    uint32_t nc = f->c1 - f->c0;
    int32_t face = -1;
    if (nc == 0) {
        /* no segment near: one face of the PSLG (outside the domain: nothing to make,
         * so not even its grid vertices) */
        face = s->lface[f - s->lv];
        if (!s->g->face_in_domain[face])
            return QTM_OK;
    }
    uint32_t vid[8];
    int n = leaf_grid(s, f, vid);
    if (n < 0)
        return n == -1 ? nomem(s) : QTM_ERR_INTERNAL;
    double x0, y0, h;
    leaf_box(s, f, &x0, &y0, &h);
    pvert pv[MAX_PV];
    int np = 0;
    /* the segments this leaf's polygon may touch: all its candidates, or, when they
     * are more than the bits of pvert.on (a large box beside a long run of short
     * segments, say outside a lattice's hull: its box expanded by its side meets them
     * all, its polygon none or a few), those some grid vertex lies on or some polygon
     * edge meets, in candidate order (so the bits and the lowest common bit, the
     * segment an edge is recorded on, are as with the full list) */
    const uint32_t *cs = s->cand + f->c0;
    uint32_t csbuf[MAX_ON];
    if (nc > MAX_ON) {
        uint32_t na = 0;
        for (uint32_t c = 0; c < nc; c++) {
            uint32_t e = s->cand[f->c0 + c];
            int touch = 0;
            for (int k = 0; k < n && !touch; k++) {
                uint32_t first;
                double t, q[2];
                touch = on_seg(s, vid[k], e) || crossing(s, vid[k], vid[(k + 1) % n], e, &first, &t, q) != 0;
            }
            if (!touch)
                continue;
            if (na >= MAX_ON)
                return qtm__fail(s->ctx, QTM_ERR_LIMIT, "more than %d segments meet one box near (%.17g, %.17g)",
                                 MAX_ON, x0, y0);
            csbuf[na++] = e;
        }
        cs = csbuf;
        nc = na;
    }
    if (nc == 0) {
        const leaf_tpl *tp = leaf_template(s, f, vid, n, x0, y0, h, pv);
        if (tp)
            return emit_piece(s, f, face, pv, ident, n, x0, y0, h, tp, template_quality(s, f, tp, pv, x0, y0, h),
                              NULL);
    }
    for (int k = 0; k < n; k++) {
        uint32_t a = vid[k], b = vid[(k + 1) % n];
        pvert *p = &pv[np++];
        p->x = s->vs[a].x;
        p->y = s->vs[a].y;
        p->grid = (int32_t)a;
        p->seg = -1;
        p->on = 0;
        for (uint32_t c = 0; c < nc; c++)
            if (on_seg(s, a, cs[c]))
                p->on |= (uint64_t)1 << c;
        /* crossings on this edge, sorted along a -> b */
        int first_np = np;
        for (uint32_t c = 0; c < nc; c++) {
            uint32_t first;
            double t, q[2];
            int r = crossing(s, a, b, cs[c], &first, &t, q);
            if (r < 0)
                return qtm__fail(s->ctx, QTM_ERR_INTERNAL,
                                 "internal error: segment %u touches a box edge at a degenerate position near "
                                 "(%.17g, %.17g)",
                                 cs[c] + 1, p->x, p->y);
            if (r == 0)
                continue;
            if (np >= MAX_PV)
                return qtm__fail(s->ctx, QTM_ERR_LIMIT, "too many crossings in one box");
            pvert *qv = &pv[np++];
            qv->x = q[0];
            qv->y = q[1];
            qv->grid = -1;
            qv->seg = (int32_t)cs[c];
            qv->on = (uint64_t)1 << c;
            qv->ea = a;
            qv->eb = b;
            (void)first;
        }
        /* insertion sort by distance from a */
        for (int i = first_np + 1; i < np; i++)
            for (int j = i; j > first_np; j--) {
                double dj = fabs(pv[j].x - p->x) + fabs(pv[j].y - p->y);
                double dk = fabs(pv[j - 1].x - p->x) + fabs(pv[j - 1].y - p->y);
                if (dj < dk) {
                    pvert t = pv[j];
                    pv[j] = pv[j - 1];
                    pv[j - 1] = t;
                }
            }
    }
    /* rule 3(b) joins both ends of a crossed half side: one vertex (its segment bits) */
    int nd = 0;
    for (int k = 0; k < np; k++) {
        if (nd > 0 && pv[nd - 1].x == pv[k].x && pv[nd - 1].y == pv[k].y) {
            pv[nd - 1].on |= pv[k].on;
            continue;
        }
        pv[nd++] = pv[k];
    }
    while (nd > 1 && pv[nd - 1].x == pv[0].x && pv[nd - 1].y == pv[0].y) {
        pv[0].on |= pv[nd - 1].on;
        nd--;
    }
    np = nd;
    if (np < 3)
        return QTM_OK; /* the box collapsed onto a segment */
    /* chords: consecutive vertices along each segment that are not polygon neighbours */
    int chords[MAX_PV][2], nch = 0;
    int all[MAX_PV];
    for (int k = 0; k < np; k++)
        all[k] = k;
    for (uint32_t c = 0; c < nc; c++) {
        projsort ps[MAX_PV];
        int m = 0;
        const double *A = seg_a(s, cs[c]), *B = seg_b(s, cs[c]);
        for (int k = 0; k < np; k++)
            if (pv[k].on >> c & 1) {
                ps[m].t = (pv[k].x - A[0]) * (B[0] - A[0]) + (pv[k].y - A[1]) * (B[1] - A[1]);
                ps[m++].i = k;
            }
        if (m < 2)
            continue;
        qsort(ps, (size_t)m, sizeof *ps, cmp_proj);
        for (int k = 0; k + 1 < m; k++) {
            int i = ps[k].i, j = ps[k + 1].i;
            if ((i + 1) % np == j || (j + 1) % np == i)
                continue;
            if (!is_diagonal(pv, all, np, i, j))
                continue;
            int dup = 0;
            for (int q = 0; q < nch; q++)
                if ((chords[q][0] == i && chords[q][1] == j) || (chords[q][0] == j && chords[q][1] == i))
                    dup = 1;
            if (!dup && nch < MAX_PV) {
                chords[nch][0] = i;
                chords[nch++][1] = j;
            }
        }
    }
    /* split along the chords */
    int polys[MAX_PV][MAX_PV], plen[MAX_PV], npoly = 1;
    memcpy(polys[0], all, (size_t)np * sizeof(int));
    plen[0] = np;
    for (int q = 0; q < nch; q++) {
        int done = 0;
        for (int P = 0; P < npoly && !done; P++) {
            int ii = -1, jj = -1;
            for (int k = 0; k < plen[P]; k++) {
                if (polys[P][k] == chords[q][0])
                    ii = k;
                if (polys[P][k] == chords[q][1])
                    jj = k;
            }
            if (ii < 0 || jj < 0)
                continue;
            if (ii > jj) {
                int t = ii;
                ii = jj;
                jj = t;
            }
            if (jj - ii < 2 || (ii == 0 && jj == plen[P] - 1))
                continue;
            if (npoly >= MAX_PV)
                return qtm__fail(s->ctx, QTM_ERR_LIMIT, "too many pieces in one box");
            int a2[MAX_PV], na = 0, b2[MAX_PV], nb = 0;
            for (int k = ii; k <= jj; k++)
                a2[na++] = polys[P][k];
            for (int k = jj; k != ii; k = (k + 1) % plen[P])
                b2[nb++] = polys[P][k];
            b2[nb++] = polys[P][ii];
            memcpy(polys[P], a2, (size_t)na * sizeof(int));
            plen[P] = na;
            memcpy(polys[npoly], b2, (size_t)nb * sizeof(int));
            plen[npoly++] = nb;
            done = 1;
        }
    }
    for (int P = 0; P < npoly; P++) {
        qtm_status st = emit_piece(s, f, face, pv, polys[P], plen[P], x0, y0, h, NULL, NULL, cs);
        if (st != QTM_OK)
            return st;
    }
    return QTM_OK;
}

static int cmp_edge3(const void *a, const void *b)
{
    const uint32_t *x = a, *y = b;
    for (int k = 0; k < 3; k++)
        if (x[k] != y[k])
            return x[k] < y[k] ? -1 : 1;
    return 0;
}

static qtm_status finish_edges(pm *s)
{
    qsort(s->eg, s->neg, 3 * sizeof *s->eg, cmp_edge3);
    size_t k = 0;
    for (size_t i = 0; i < s->neg; i++) {
        if (k > 0 && s->eg[3 * (k - 1)] == s->eg[3 * i] && s->eg[3 * (k - 1) + 1] == s->eg[3 * i + 1])
            continue;
        memmove(s->eg + 3 * k, s->eg + 3 * i, 3 * sizeof *s->eg);
        k++;
    }
    qtm_mesh *m = s->m;
    m->edges = malloc((k ? 2 * k : 1) * sizeof *m->edges);
    m->edge_marker = malloc((k ? k : 1) * sizeof *m->edge_marker);
    if (!m->edges || !m->edge_marker)
        return nomem(s);
    for (size_t i = 0; i < k; i++) {
        m->edges[2 * i] = s->eg[3 * i];
        m->edges[2 * i + 1] = s->eg[3 * i + 1];
        uint32_t e = s->eg[3 * i + 2];
        m->edge_marker[i] = s->in->seg_marker ? s->in->seg_marker[e] : 1;
    }
    m->nedges = k;
    return QTM_OK;
}

/* A new empty mesh holding the input vertices (numbered first). */
static qtm_status begin_mesh(pm *s)
{
    qtm__cwp_drop(&s->cw); /* windows of a thrown-away build */
    qtm_mesh_free(s->m);
    s->m = NULL;
    phash_free(&s->mv);
    s->neg = 0;
    s->attr_cap = 0;
    s->worst_aspect = 0;
    s->worst_angle = 180;
    s->nmiss = 0; /* size misses are recorded while the mesh is made */
    for (size_t i = 0; i < s->nvs; i++)
        s->vs[i].mid = UINT32_MAX;
    /* room for about every vertex the leaves make (one per grid vertex, plus crossings
     * and centres): growing by realloc copied the coordinates ~20 times (3-4% of the
     * run); untouched room costs address space, not memory */
    s->m = qtm__mesh_new(2, 3, s->nu + s->nvs + s->nvs / 8 + 1024, 2 * s->nl);
    if (!s->m)
        return nomem(s);
    /* the input points and the points that are no lone grid vertex (grid_alone: those
     * take no slot): sized for an eighth of the grid vertices, which covers uniform
     * points (about 5 such points per input point, against 38 grid vertices) without a
     * rehash; it doubles when needed (slot order does not affect which index is found) */
    if (phash_grow(&s->mv, NULL, 2 * (s->nu + s->nvs / 8 + 1)))
        return nomem(s);
    for (size_t u = 0; u < s->nu; u++) {
        uint32_t id = mesh_vertex(s, s->upts[2 * u], s->upts[2 * u + 1]);
        if (id == UINT32_MAX)
            return nomem(s);
        if (id != u)
            return qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: input vertex numbering");
    }
    s->w_t0 = s->m->ne;
    s->w_nv0 = s->m->nv;
    s->w_neg0 = 0;
    return QTM_OK;
}


/* This mesh will be thrown away (a repair pass that missed the bound, or a size
 * retry): no window is reduced or put. */
static int window_idle(const pm *s)
{
    return !s->windows || !s->build || s->nfail || s->nmiss;
}

/* Windows in flight after a flush: the threads reduce them while the next ones are
 * made; the owner helps when the oldest is not done by the time it must be put. */
#define WINDOWS_OUT (QTM__CWP_SLOTS - 1)

/* Appends the survivors of the oldest windows to the mesh until at most keep are out. */
static qtm_status window_put(pm *s, size_t keep)
{
    qtm__cw *w;
    while ((w = qtm__cwp_oldest(&s->cw, keep)) != NULL) {
        qtm_status st = w->st;
        if (st == QTM_ERR_NOMEM)
            return nomem(s);
        if (st != QTM_OK)
            return qtm__fail(s->ctx, st, "internal error: reducing a window of the mesh failed");
        size_t n = s->m->ne + w->sub.ne;
        if (qtm__mesh_reserve_elements(s->m, n) || reserve_attr(s, n))
            return nomem(s);
        qtm__cw_put(w, s->m);
        qtm__cwp_pop(&s->cw);
    }
    return QTM_OK;
}

/* The triangles made since the last window become a window of their own, queued for
 * reduction; the oldest windows are put back while more than WINDOWS_OUT are out. */
static qtm_status window_flush(pm *s)
{
    if (window_idle(s))
        return QTM_OK;
    qtm_status st = qtm__cwp_take(&s->cw, s->m, s->w_t0, s->w_nv0, s->eg + 3 * s->w_neg0, s->neg - s->w_neg0);
    if (st == QTM_ERR_NOMEM)
        return nomem(s);
    if (st != QTM_OK)
        return qtm__fail(s->ctx, st, "internal error: too many windows of the mesh in flight");
    if ((st = window_put(s, s->threads > 1 ? WINDOWS_OUT : 0)) != QTM_OK)
        return st;
    s->w_t0 = s->m->ne;
    s->w_nv0 = s->m->nv;
    s->w_neg0 = s->neg;
    return QTM_OK;
}

/* After the last leaf: the last window, then every window is back in the mesh. */
static qtm_status window_end(pm *s)
{
    qtm_status st = window_flush(s);
    if (st == QTM_OK && !window_idle(s))
        st = window_put(s, 0);
    return st;
}

static qtm_status run(pm *s)
{
    const qtm_pslg *g = s->g;
    /* unique points in order of first occurrence */
    s->canon_u = malloc(g->nv * sizeof *s->canon_u);
    s->u_canon = malloc(g->nv * sizeof *s->u_canon);
    s->upts = malloc(2 * g->nv * sizeof *s->upts);
    if (!s->canon_u || !s->u_canon || !s->upts)
        return nomem(s);
    for (size_t i = 0; i < g->nv; i++) {
        if (g->canon[i] == i) {
            s->u_canon[s->nu] = (uint32_t)i;
            s->upts[2 * s->nu] = g->pts[2 * i];
            s->upts[2 * s->nu + 1] = g->pts[2 * i + 1];
            s->canon_u[i] = (uint32_t)s->nu++;
        } else {
            s->canon_u[i] = s->canon_u[g->canon[i]];
        }
    }
    if (qtm_root_init_2d(s->ctx, &s->root, s->nu, s->upts) != QTM_OK)
        return QTM_ERR_INPUT;
    s->finest = s->root.finest;
    for (int L = 0; L < 128; L++)
        s->hs[L] = qtm_root_box_side(&s->root, L);
    double beta = g->min_angle_domain;
    s->acute = beta < 90.0;
    const double pi = 3.14159265358979323846;
    s->angmin = fmin(atan(1.0 / 3.0) * 180.0 / pi, beta);
    s->amax = fmax(5.0, beta < 90.0 ? 1.0 / sin(beta * pi / 180.0) : 5.0);
    s->worst_aspect = 0;
    s->worst_angle = 180;
    PM_STAGE("start");
    qtm_status st = refine(s);
    if (st != QTM_OK)
        return st;
    PM_STAGE("refine");
    if (qtm__progress(s->ctx, "warp", 0.4))
        return qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled");
    st = build_leaves(s);
    if (st != QTM_OK)
        return st;
    PM_STAGE("leaves");
    /* Windows fix their boundary and segment vertices until the last pass, and that
     * cost 9-29% more triangles on small .poly inputs dense in segments (naca0012,
     * spiral, dangling): so windows only for meshes of several windows with few
     * segments per leaf (point sets in their hull: a few dozen hull edges); the rest
     * get the one reduction at the end, as before. */
    s->windows = s->reduce && s->nl >= 4 * (size_t)WINDOW_LEAVES && (uint64_t)g->nseg * 1024 <= s->nl;
    /* early guard (leaves outside the domain make no vertices, hence the factor) */
    if (s->opt && s->opt->max_vertices && s->nl / 8 > s->opt->max_vertices)
        return qtm__fail_vertex_limit(s->ctx, "the mesh needs more than %zu vertices, more than the vertex limit %zu",
                         s->nl / 8, s->opt->max_vertices);
    /* Repair passes: a triangle that misses the bound forbids the snapped vertex that
     * moved farthest (the crossing then moves the other endpoint of its edge), and the
     * warping and faces are redone; the last pass fails on the first miss. A leaf's
     * faces depend only on the positions and tags of its grid vertices, and the
     * forbid flags only on the misses in leaf order; so after the first pass only the
     * leaves with a changed vertex or a miss last time are redone, without making the
     * mesh, and one more pass makes it: the same result as redoing everything. */
    s->lslot = malloc(8 * (s->nl ? s->nl : 1) * sizeof *s->lslot);
    s->lvn = calloc(s->nl ? s->nl : 1, 1);
    s->lfail = calloc(s->nl ? s->nl : 1, 1);
    if (!s->lslot || !s->lvn || !s->lfail)
        return nomem(s);
    qtm__huge_hint(s->lslot, 8 * s->nl * sizeof *s->lslot);
    for (size_t i = 0; i < 8 * s->nl; i++)
        s->lslot[i] = UINT32_MAX;
    double *prev = NULL; /* x, y, tag of each vstate after the previous warp */
    int strict = 0;
    for (int pass = 0;; pass++) {
        s->collect = !strict;
        s->pass = pass;
        s->build = pass == 0;
        s->nfail = s->nforbid = 0;
        if (pass > 0) {
            free(prev);
            prev = malloc(3 * (s->nvs ? s->nvs : 1) * sizeof *prev);
            unsigned char *vd = realloc(s->vdirty, s->nvs ? s->nvs : 1);
            if (!prev || !vd) {
                free(prev);
                if (vd)
                    s->vdirty = vd;
                return nomem(s);
            }
            s->vdirty = vd;
            for (size_t i = 0; i < s->nvs; i++) {
                prev[3 * i] = s->vs[i].x;
                prev[3 * i + 1] = s->vs[i].y;
                prev[3 * i + 2] = s->vs[i].tag;
            }
        }
        st = warp(s);
        PM_STAGE("warp");
        if (st == QTM_OK && pass > 0)
            for (size_t i = 0; i < s->nvs; i++) {
                const vstate *w = &s->vs[i];
                s->vdirty[i] = memcmp(&w->x, prev + 3 * i, sizeof w->x) || memcmp(&w->y, prev + 3 * i + 1, sizeof w->y) ||
                               w->tag != (int32_t)prev[3 * i + 2];
            }
        if (st == QTM_OK)
            st = pass == 0 ? begin_mesh(s) : QTM_OK;
        if (st == QTM_OK && qtm__progress(s->ctx, "triangulate", 0.6))
            st = qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled");
        for (size_t i = 0; i < s->nl && st == QTM_OK; i++) {
            if ((st = cancelled(s, "triangulate", 0.6 + 0.3 * (double)i / (double)s->nl)) != QTM_OK)
                break;
            int redo = pass == 0 || s->lfail[i] || !s->lvn[i];
            for (int k = 0; k < 8 && !redo; k++)
                redo = s->lslot[8 * i + k] != UINT32_MAX && s->vdirty[s->lslot[8 * i + k]];
            if (!redo)
                continue;
            size_t nf = s->nfail;
            st = mesh_leaf(s, &s->lv[i]);
            s->lfail[i] = s->nfail > nf;
            if (st == QTM_OK && (i + 1) % WINDOW_LEAVES == 0)
                st = window_flush(s);
        }
        if (st == QTM_OK)
            st = window_end(s);
        PM_STAGE("emit");
        if (st != QTM_OK) {
            free(prev);
            return st;
        }
        if (s->nfail == 0)
            break;
        if (s->nforbid == 0 || pass >= 40)
            strict = 1; /* no progress: the next pass reports the miss */
    }
    free(prev);
    if (!s->build) {
        /* the faces of the last evaluation, now with the mesh */
        s->build = 1;
        st = begin_mesh(s);
        for (size_t i = 0; i < s->nl && st == QTM_OK; i++) {
            st = mesh_leaf(s, &s->lv[i]);
            if (st == QTM_OK && (i + 1) % WINDOW_LEAVES == 0)
                st = window_flush(s);
        }
        if (st == QTM_OK)
            st = window_end(s);
        if (st == QTM_OK && s->nfail)
            st = qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: the repair passes disagree on %zu triangles",
                           s->nfail);
    }
    if (st == QTM_OK && s->nmiss)
        return QTM_ERR_SIZE_RETRY;
    if (st == QTM_OK)
        st = finish_edges(s);
    if (st != QTM_OK)
        return st;
    if (s->opt && s->opt->max_vertices && s->m->nv > s->opt->max_vertices)
        return qtm__fail_vertex_limit(s->ctx, "the mesh needs %zu vertices, more than the vertex limit %zu", s->m->nv,
                         s->opt->max_vertices);
    qtm_mesh *m = s->m;
    m->n_input = s->nu;
    m->input_map = malloc((g->nv ? g->nv : 1) * sizeof *m->input_map);
    if (!m->input_map)
        return nomem(s);
    for (size_t i = 0; i < g->nv; i++)
        m->input_map[i] = s->canon_u[i];
    m->n_input_raw = g->nv;
    m->n_dup = g->nv - s->nu;
    return QTM_OK;
}

/* One construction on the PSLG g of in; the size retry's boxes to split: forced[0 ..
 * nforced-1]; on QTM_ERR_SIZE_RETRY *miss (malloc'ed) lists the leaves that missed the
 * size field. */
static qtm_status mesh_once(qtm_context *ctx, const qtm_input *in, const qtm_pslg *g, const qtm_options *opt,
                            double sep2, const sbox *forced, size_t nforced, int reduce, sbox **miss,
                            size_t *nmiss, qtm_mesh **out)
{
    pm s;
    memset(&s, 0, sizeof s);
    if (reduce) {
        int area_limits = 0;
        for (size_t r = 0; r < in->nregion; r++)
            area_limits |= in->regions[4 * r + 3] > 0.0;
        s.reduce = opt && opt->coarsen && qtm_coarsen_params_for_polygon(opt, area_limits, &s.cp) == 0;
        long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
        s.threads = opt && opt->threads > 0 ? opt->threads : ncpu >= 2 ? 2 : 1;
        /* one worker at most: qtm_options.threads documents "at most 2 are used" (more
         * workers would work the same way, with the same output) */
        if (s.reduce && qtm__cwp_init(&s.cw, &s.cp, s.threads > 1 ? 1 : 0) != QTM_OK)
            return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    }
    s.sep2 = sep2;
    s.forced = forced;
    s.nforced = nforced;
    s.ctx = ctx;
    s.in = in;
    s.opt = opt;
    s.g = g;
    *out = NULL;
    s.max_edge = opt && opt->max_size > 0 ? opt->max_size : 0;
#ifdef QTM_PSLG_TIMING
    struct timespec t0_;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0_);
#endif
    qtm__size_of(opt, &s.size);
    qtm_status st = run(&s);
    int retry = st == QTM_ERR_INPUT && s.acute_miss;
    if (st == QTM_OK && s.g->n_isolated_outside)
        qtm__warn(ctx, "%zu isolated vertices outside the domain are not in any triangle", s.g->n_isolated_outside);
    if (st == QTM_OK && s.m->n_dup)
        qtm__warn(ctx, "merged %zu duplicate point%s", s.m->n_dup, s.m->n_dup == 1 ? "" : "s");
    free(s.canon_u);
    free(s.u_canon);
    free(s.upts);
    free(s.pos);
    free(s.level);
    free(s.lv);
    free(s.cand);
    free(s.vs);
    free(s.eg);
    free(s.lslot);
    free(s.lvn);
    free(s.lfail);
    free(s.vdirty);
    free(s.lface);
    free(s.tplq);
    free(s.tplq_st);
    free(s.lim);
    free(s.sbuf);
    if (st == QTM_ERR_SIZE_RETRY) {
        *miss = s.miss;
        *nmiss = s.nmiss;
    } else {
        free(s.miss);
    }
    phash_free(&s.mv);
#ifdef QTM_PSLG_TIMING
    size_t nwin = 0, nrem = 0;
    for (int k = 0; k < QTM__CWP_SLOTS; k++) {
        nwin += s.cw.w[k].windows;
        nrem += s.cw.w[k].removed;
        s.t_win += s.cw.w[k].cpu;
    }
    size_t cw_owner_windows = s.cw.owner_windows;
    double cw_owner_cpu = s.cw.owner_cpu;
#endif
    qtm__cwp_free(&s.cw);
    if (s.tree.split)
        qtm_tree_free(&s.tree);
    if (st == QTM_OK && s.reduce) {
        /* the seams between windows (and the removed vertices squeezed out), once the
         * mesher's arrays are freed so that this pass does not add to their peak */
#ifdef QTM_PSLG_TIMING
        struct timespec a_, b_;
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a_);
        size_t ne0 = s.m->ne;
#endif
        st = qtm_coarsen(ctx, s.m, &s.cp, NULL);
        s.m->reduced = st == QTM_OK;
#ifdef QTM_PSLG_TIMING
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b_);
        fprintf(stderr,
                "windows %zu (%zu by the mesher's thread, %.3f s): %.3f s, removed %zu; seam pass %zu -> %zu "
                "triangles: %.3f s; mesher's thread before the seam pass %.3f s\n",
                nwin, cw_owner_windows, cw_owner_cpu, s.t_win, nrem, ne0, s.m->ne,
                (double)(b_.tv_sec - a_.tv_sec) + 1e-9 * (double)(b_.tv_nsec - a_.tv_nsec),
                (double)(a_.tv_sec - t0_.tv_sec) + 1e-9 * (double)(a_.tv_nsec - t0_.tv_nsec));
#endif
    }
    if (st != QTM_OK) {
        qtm_mesh_free(s.m);
        return retry ? QTM_ERR_UNSUPPORTED_ACUTE : st;
    }
    *out = s.m;
    return QTM_OK;
}

/* Size retry (section 7): the leaves with a triangle over the size field are split
 * and everything is redone; a leaf of side <= bound / NEAR_FACTOR never misses, so
 * this ends (in practice after one or two rounds). */
static qtm_status mesh_plain(qtm_context *ctx, const qtm_input *in, const qtm_pslg *g, const qtm_options *opt,
                             double sep2, int reduce, qtm_mesh **out)
{
    sbox *forced = NULL;
    size_t nforced = 0;
    qtm_status st;
    for (int round = 0;; round++) {
        sbox *miss = NULL;
        size_t nmiss = 0;
        st = mesh_once(ctx, in, g, opt, sep2, forced, nforced, reduce, &miss, &nmiss, out);
        if (st != QTM_ERR_SIZE_RETRY)
            break;
        sbox *p = round < 16 ? realloc(forced, (nforced + nmiss) * sizeof *p) : NULL;
        if (!p) {
            free(miss);
            st = round < 16 ? qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory")
                            : qtm__fail(ctx, QTM_ERR_INTERNAL, "internal error: the size field is still missed "
                                                               "after %d rounds of splitting",
                                        round);
            break;
        }
        forced = p;
        memcpy(forced + nforced, miss, nmiss * sizeof *miss);
        nforced += nmiss;
        free(miss);
    }
    free(forced);
    return st;
}

/* Separations of C1 and C3 tried in turn, as (separation / side)^2, while the bound
 * is missed (section 4b): sqrt 2 l, the least with which no box meets two foreign
 * features (a box's diameter is sqrt 2 l); the paper's 2 sqrt 2 l; twice that (one
 * more level near every feature: other configurations of segments in boxes). */
static const double SEPS[] = {2.0, 8.0, 32.0};

/* Triangle's rule, said out loud: segments with the domain on neither side (a hole
 * point's region reaches them) are in no triangle; their vertices stay in the vertex
 * list, unused (src/check/domain_required.h checks the same rule). */
static void warn_outside_segments(qtm_context *ctx, const qtm_input *in, const qtm_pslg *g)
{
    size_t n = 0, first = 0;
    for (size_t p = 0; p < g->nseg; p++)
        if (!qtm_pslg_segment_bounds_domain(g, (uint32_t)p) && n++ == 0)
            first = in->seg_orig ? in->seg_orig[p] : p;
    if (n)
        qtm__warn(ctx, "%zu segment%s (the first: segment %zu) %s the domain on neither side (a hole's region "
                  "reaches %s): in no triangle, %s vertices kept in the vertex list unused", n,
                  n == 1 ? "" : "s", first + 1, n == 1 ? "has" : "have", n == 1 ? "it" : "them",
                  n == 1 ? "its" : "their");
}

/* reduce: reduce while emitting and return the reduced mesh (opt->coarsen permitting) */
static qtm_status mesh_pslg_plain(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, int reduce,
                                  qtm_mesh **out)
{
    /* Theorem 6: segments that bound no face (disjoint segments, open polylines) and no
     * hole or region points are constraints in a point set: the mesh covers the root
     * box. Anything enclosing a face is a polygonal domain (Triangle -p). The PSLG does
     * not depend on the separation or the size retry: built once for all attempts. */
    *out = NULL;
    qtm_pslg *g = NULL;
    qtm_status st = qtm_pslg_build(ctx, in, 0, &g);
    int covers_root = 1;
    if (st == QTM_OK && (g->nfaces > 1 || in->nhole || in->nregion)) {
        covers_root = 0;
        qtm_pslg_free(g);
        g = NULL;
        st = qtm_pslg_build(ctx, in, QTM_PSLG_DOMAIN, &g);
    }
    if (st != QTM_OK)
        return st;
    /* a later attempt's own result only when it meshed or hit a resource limit; else
     * the first miss, status and message */
    char msg[QTM_MSG_LEN];
    qtm_status first = QTM_OK;
    size_t i = 0;
    for (; i < sizeof SEPS / sizeof SEPS[0]; i++) {
        st = mesh_plain(ctx, in, g, opt, SEPS[i], reduce, out);
        if (i == 0) {
            first = st;
            memcpy(msg, ctx ? ctx->msg : "", ctx ? sizeof msg : 1);
        }
        if (st != QTM_ERR_INTERNAL && st != QTM_ERR_UNSUPPORTED && st != QTM_ERR_UNSUPPORTED_ACUTE)
            break;
    }
    if (st == QTM_OK) {
        (*out)->input_angle = g->min_angle_domain; /* b of the bound (qtm_mesh_get_info) */
        (*out)->covers_root = covers_root;
        if (!covers_root)
            warn_outside_segments(ctx, in, g);
    }
    qtm_pslg_free(g);
    if (i == 0 || st == QTM_OK || st == QTM_ERR_NOMEM || st == QTM_ERR_LIMIT || st == QTM_ERR_CANCELLED)
        return st;
    if (ctx)
        memcpy(ctx->msg, msg, sizeof msg); /* report the first miss */
    return first;
}

qtm_status qtm__mesh_pslg_plain(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, qtm_mesh **out)
{
    return mesh_pslg_plain(ctx, in, opt, 0, out);
}

qtm_status qtm_mesh_pslg(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, qtm_mesh **out)
{
    int cut = qtm__pslg_cut_first(in);
    if (cut == 2) /* what the plain attempt and the cut would end with, hours earlier on a fan of 1000 */
        return qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                         "not supported yet: the segments enclose no part of the domain (Theorem 6, the root box) "
                         "and two of them meet at less than asin(1/5) = 11.54 degrees: the plain construction "
                         "cannot meet the bound there and the acute-corner cut needs a polygonal domain");
    if (cut) {
        /* the plain attempt would only spend its separations and repair passes */
        qtm_status sc = qtm__mesh_pslg_acute(ctx, in, opt, out);
        if (sc == QTM_OK || sc == QTM_ERR_NOMEM || sc == QTM_ERR_LIMIT || sc == QTM_ERR_INTERNAL ||
            sc == QTM_ERR_CANCELLED)
            return sc;
        char mc[QTM_MSG_LEN];
        memcpy(mc, ctx ? ctx->msg : "", ctx ? sizeof mc : 1);
        qtm_status sp = mesh_pslg_plain(ctx, in, opt, 1, out);
        if (sp == QTM_OK || sp == QTM_ERR_NOMEM || sp == QTM_ERR_LIMIT || sp == QTM_ERR_CANCELLED)
            return sp;
        if (ctx) {
            char m2[QTM_MSG_LEN];
            memcpy(m2, ctx->msg, sizeof m2);
            qtm__fail(ctx, QTM_ERR_UNSUPPORTED, "%s; with the acute-corner cut: %s", m2, mc);
        }
        return sp == QTM_ERR_INTERNAL ? sp : QTM_ERR_UNSUPPORTED;
    }
    qtm_status st = mesh_pslg_plain(ctx, in, opt, 1, out);
    if (st != QTM_ERR_UNSUPPORTED_ACUTE)
        return st;
    /* Theorem 8: cut the isosceles triangles at the acute corners and mesh them with
     * the Fig. 9 construction (pslg_acute.c); its failure keeps the first message */
    char msg[QTM_MSG_LEN];
    memcpy(msg, ctx ? ctx->msg : "", ctx ? sizeof msg : 1);
    st = qtm__mesh_pslg_acute(ctx, in, opt, out);
    if (st == QTM_OK)
        return st;
    /* a limit hit by the corner cut is reported as that limit alone (its message names
     * the vertex count); the plain attempt's "not supported" would mislead */
    int final = st == QTM_ERR_NOMEM || st == QTM_ERR_LIMIT || st == QTM_ERR_CANCELLED;
    if (ctx && !final) {
        char m2[QTM_MSG_LEN];
        memcpy(m2, ctx->msg, sizeof m2);
        qtm__fail(ctx, st == QTM_ERR_INTERNAL ? st : QTM_ERR_UNSUPPORTED, "%s; with the acute-corner cut: %s", msg,
                  m2);
    }
    /* running out of memory, into a limit or a cancel stays what it is, a bug is a bug;
     * otherwise the input is valid and this construction cannot mesh it yet */
    return final || st == QTM_ERR_INTERNAL ? st : QTM_ERR_UNSUPPORTED;
}
