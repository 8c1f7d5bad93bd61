/* The point mesher, Theorems 1 and 2 (paper Secs. 2 and 3.1): refinement, vertex
 * numbering, leaf walks; Theorem 2's construction is in nonobtuse_construction.c.
 * Theorem 1: refine, warp the nearest corner of each point's box to the point,
 * triangulate every leaf box.
 *
 * Leaves without a warped corner use a table, per pattern of split sides, of the best
 * triangulation of the box with its side midpoints (worst aspect ratio 2.5; two
 * isosceles right triangles when no side is split). The four boxes around a warped
 * corner are triangulated by the better of the min-max-aspect diagonal triangulation
 * and a fan from the box centre. Those boxes have no split side except, for the three
 * boxes other than the point's own, sides facing away from the point (the DESIGN trap);
 * docs/theorem1.md and tests/test_warp_bound.c check exhaustively that the worst aspect
 * ratio over all positions and split patterns is 10/3 < 4. Every triangle is checked
 * against the bound as it is made: a violation is reported as an internal error, never
 * written out. */
#include "aspect_mesher.h"
#include "polygon_triangulate.h"
#include "grid_vertices.h"
#include "../tree/key_sort.h"
#include "../geom/nearest.h"
#include "../geom/tri_quality.h"
#include "../tree/point_refine.h"
#include "../tree/root_box.h"
#include "../tree/size_split.h"
#include "nonobtuse_gadget.h"
#include "point_mesher.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

const int qtm__pm_pos_xy[9][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}, {1, 1}};

qtm_status qtm__pm_nomem(mesher *s)
{
    return qtm__fail(s->ctx, QTM_ERR_NOMEM, "out of memory while meshing %zu points", s->n);
}

/* The best triangulation of an unwarped box for each set of split sides. */
static qtm_status build_patterns(mesher *s)
{
    for (int mask = 0; mask < 16; mask++) {
        double v[QTM_POLY_MAX][2];
        int map[QTM_POLY_MAX], nv = 0;
        for (int p = 0; p < 8; p++) {
            if ((p & 1) && !(mask & (1 << (p >> 1))))
                continue;
            v[nv][0] = qtm__pm_pos_xy[p][0] / 2.0;
            v[nv][1] = qtm__pm_pos_xy[p][1] / 2.0;
            map[nv++] = p;
        }
        map[nv] = POS_CENTRE;
        const double c[2] = {0.5, 0.5};
        int tri[QTM_POLY_MAX][3], centre;
        double worst;
        int nt;
        if (s->nonobtuse && mask != 0) { /* Theorem 2: isosceles right triangles only */
            worst = qtm_poly_fan(nv, (const double(*)[2])v, c, tri);
            nt = nv;
            centre = 1;
        } else {
            nt = qtm_poly_best(nv, (const double(*)[2])v, c, tri, &centre, &worst);
        }
        if (nt == 0 || worst > (s->nonobtuse ? 2.0 : 2.5) + 1e-12)
            return qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: no box pattern for mask %d", mask);
        s->pat[mask].ntri = nt;
        s->pat[mask].centre = centre;
        for (int t = 0; t < nt; t++)
            for (int e = 0; e < 3; e++)
                s->pat[mask].tri[t][e] = map[tri[t][e]];
    }
    return QTM_OK;
}

/* Required level from C1/C2: the leaf of point i must have side l with
 * nn > 2*sqrt(2)*l (strictly, with a relative margin against rounding, so no two points
 * can ever share a box around their warped corners). Theorem 2 uses the max-norm nn
 * instead: the shifted construction with cell side h lies within 4h of its point in
 * each axis, the coarse one with cell side h within 1.5h, and a region within nn/2 of
 * its point keeps the regions of two points disjoint (docs/theorem2.md). */
#define ASPECT_MIN_BOX_ULPS_LOG2 2 /* boxes of 4 ulps: half boxes of 2 */

static double separation2(const mesher *s)
{
    return s->nonobtuse ? 64.0 : 8.0; /* Theorem 2: nn_max > 8h */
}

#define COARSE_SEPARATION2 9.0 /* Theorem 2, coarse construction: nn_max > 3h */
/* Theorem 2: the levels tried first, where two constructions may meet (then the
 * points move down, refine_nonobtuse): two coarse ones of points closer than 1.25h,
 * or shifted ones closer than 4h, always do. */
#ifndef COARSE_START2
#define COARSE_START2 1.5625
#endif
#ifndef SHIFT_START2
#define SHIFT_START2 16.0
#endif

static int required_level(const mesher *s, double nn2, double sep2)
{
    int L = 0, e;
    frexp(s->root.side, &e);
    while (L < s->root.finest) {
        double l = ldexp(qtm_root_box_side(&s->root, L), -e); /* in the units of nn2 */
        if (sep2 * l * l * (1.0 + 1e-9) < nn2)
            break;
        L++;
    }
    return L;
}

/* Theorem 2: the refinement fixpoint, then every point whose construction shares a
 * cell with another one of the same level (constructions of different levels cannot:
 * the finer one splits the coarser one's cells, which raises it) and is not yet at a
 * level where its kind is provably separated moves one level down, and the fixpoint
 * is run again. Levels only grow and stop at the separated levels, where no two
 * constructions meet (docs/theorem2.md), so this ends. Returns as
 * qtm_refine_points_shaped; -3 when two separated constructions meet (a bug). */
static int refine_nonobtuse(mesher *s, size_t *bad)
{
    uint8_t *hit = malloc(s->n ? s->n : 1);
    if (!hit)
        return -1;
    int rc;
    for (;;) {
        rc = qtm_refine_points_sized(&s->tree, s->n, s->pos, s->root.finest, s->level, qtm__pm_block_shape, s, 1,
                                     s->uniform_level, s->size_rule ? qtm_size_split_rule : NULL, s->size_rule,
                                     bad);
        if (rc)
            break;
        long nhit = qtm__pm_find_overlaps(s, hit);
        if (nhit <= 0) {
            rc = (int)nhit;
            break;
        }
        size_t moved = 0;
        for (size_t i = 0; i < s->n; i++) {
            if (!hit[i])
                continue;
            int64_t y[2], c[2];
            int L = s->level[i], coarse = qtm__pm_place(s, i, L, y, c);
            if (L >= s->safe[2 * i + (coarse ? 0 : 1)])
                continue;
            do
                L++;
            while (L < s->safe[2 * i + 1] && qtm__pm_place(s, i, L, y, c) < 0);
            s->level[i] = L;
            moved++;
        }
        if (!moved) {
            rc = -3;
            break;
        }
    }
    free(hit);
    return rc;
}

static qtm_status refine(mesher *s)
{
    const size_t n = s->n;
    double *nn2 = malloc(n * sizeof *nn2);
    size_t *nni = malloc(n * sizeof *nni);
    s->level = malloc(n * sizeof *s->level);
    if (s->nonobtuse) {
        s->from = malloc(2 * n);
        s->safe = malloc(2 * n);
    }
    s->pos = malloc(2 * n * sizeof *s->pos);
    /* Distances in units of the root side (scaling by a power of two is exact), so
     * squares neither overflow for coordinates near 1e300 nor underflow near 1e-300. */
    double *scaled = malloc(2 * n * sizeof *scaled);
    int scale_exp;
    frexp(s->root.side, &scale_exp);
    for (size_t i = 0; scaled && i < 2 * n; i++)
        scaled[i] = ldexp(s->pts[i], -scale_exp);
    if (!nn2 || !nni || !s->level || !s->pos || !scaled || (s->nonobtuse && (!s->from || !s->safe)) ||
        (s->nonobtuse ? qtm_nearest_neighbours_max : qtm_nearest_neighbours)(2, n, scaled, nn2, nni)) {
        free(nn2);
        free(nni);
        free(scaled);
        return qtm__pm_nomem(s);
    }
    free(scaled);
    const int finest = s->root.finest;
    qtm_status st = QTM_OK;
    if (s->opt->max_size > 0.0) {
        /* Every edge of a box's triangles is shorter than 2.2 box sides (the longest is
         * from a warped point to a far corner of a neighbouring box: < 1.5 sqrt(2)). */
        int L = 0;
        while (L < finest && 2.2 * qtm_root_box_side(&s->root, L) > s->opt->max_size)
            L++;
        if (2.2 * qtm_root_box_side(&s->root, L) > s->opt->max_size || (L >= 1 && 2 * (L - 1) > 40) ||
            (s->opt->max_vertices && ((size_t)1 << (2 * L)) > s->opt->max_vertices))
            st = qtm__fail(s->ctx, QTM_ERR_LIMIT,
                           "max_size %g needs boxes of level %d (%.3g wide): too many for the limits", s->opt->max_size,
                           L, qtm_root_box_side(&s->root, L));
        s->uniform_level = L;
    }
    for (size_t i = 0; i < n && st == QTM_OK; i++) {
        s->level[i] = required_level(s, nn2[i], separation2(s));
        double l = ldexp(qtm_root_box_side(&s->root, s->level[i]), -scale_exp);
        if (!(separation2(s) * l * l * (1.0 + 1e-9) < nn2[i]))
            st = qtm__fail(s->ctx, QTM_ERR_INPUT,
                           "points %zu (%.17g, %.17g) and %zu (%.17g, %.17g) are too close for double "
                           "precision at this coordinate magnitude (distance %.3g)",
                           i + 1, s->pts[2 * i], s->pts[2 * i + 1], nni[i] + 1, s->pts[2 * nni[i]],
                           s->pts[2 * nni[i] + 1], ldexp(sqrt(nn2[i]), scale_exp));
        qtm_root_locate(&s->root, s->pts + 2 * i, finest, s->pos + 2 * i);
        if (st == QTM_OK && s->nonobtuse) {
            /* Theorem 2: the coarsest level with a construction (qtm__pm_place) */
            int64_t y[2], c[2];
            s->safe[2 * i] = (uint8_t)required_level(s, nn2[i], COARSE_SEPARATION2);
            s->safe[2 * i + 1] = (uint8_t)s->level[i]; /* levels <= 63 */
            s->from[2 * i] = s->lean ? (uint8_t)required_level(s, nn2[i], COARSE_START2) : s->safe[2 * i];
            s->from[2 * i + 1] = s->lean ? (uint8_t)required_level(s, nn2[i], SHIFT_START2) : s->safe[2 * i + 1];
            for (int L = s->from[2 * i]; L < s->from[2 * i + 1]; L++)
                if (qtm__pm_place(s, i, L, y, c) >= 0) {
                    s->level[i] = L;
                    break;
                }
            if (s->level[i] > s->from[2 * i + 1] && qtm__pm_place(s, i, s->from[2 * i + 1], y, c) >= 0)
                s->level[i] = s->from[2 * i + 1];
        }
    }
    if (st == QTM_OK && qtm__progress(s->ctx, "refine", 0.2))
        st = qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled");
    if (st == QTM_OK) {
        if (qtm_tree_init(&s->tree, 2, finest))
            st = qtm__pm_nomem(s);
    }
    /* the user's size field: every edge of a box's triangles is shorter than 2.2 box
     * sides (as for max_size above) and within one side of the box */
    qtm_size_split rule;
    qtm_size_split_init(&rule, s->ctx, s->opt, &s->root, 2.2, 1.0, finest - 1);
    s->size_rule = qtm__size_on(&rule.size) ? &rule : NULL;
    if (st == QTM_OK) {
        size_t bad = 0;
        int rc = s->nonobtuse ? refine_nonobtuse(s, &bad)
                              : qtm_refine_points_radius_sized(&s->tree, n, s->pos, finest, s->level, 1, 1,
                                                               s->uniform_level, s->size_rule ? qtm_size_split_rule : NULL,
                                                               s->size_rule, &bad);
        if (rc == -4)
            st = rule.st;
        else if (rc == -1)
            st = qtm__pm_nomem(s);
        else if (rc == -3)
            st = qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: two separated constructions overlap");
        else if (rc == -2)
            st = qtm__fail(s->ctx, QTM_ERR_INPUT,
                           "point %zu (%.17g, %.17g) needs boxes finer than double precision allows at "
                           "this coordinate magnitude",
                           bad + 1, s->pts[2 * bad], s->pts[2 * bad + 1]);
    }
    free(nn2);
    free(nni);
    if (st != QTM_OK)
        return st;
    s->F = s->size_rule ? qtm_size_split_depth(&rule) : 0; /* leaves the field made */
    s->size_rule = NULL;
    for (size_t i = 0; i < n; i++)
        s->F = s->level[i] > s->F ? s->level[i] : s->F;
    for (int L = s->F; L < s->tree.nlevels; L++)
        if (s->tree.n[L])
            return qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: split below the finest point level");
    s->G = s->F + 1;
    return QTM_OK;
}

/* Morton key (level G) of box position p of leaf (L, b): the anchor plus dilated
 * offsets of 0, 1/2 or 1 box side per axis. */
qtm_key qtm__pm_position_key(const mesher *s, int L, qtm_key b, int p)
{
    int e = s->G - L; /* the leaf's side is 2^e vertex-grid units */
    qtm_key k = b << (2 * e);
    int px = qtm__pm_pos_xy[p][0], py = qtm__pm_pos_xy[p][1];
    if (px)
        k = qtm_key2_add_x(k, qtm_key2_xunit(e - 2 + px));
    if (py)
        k = qtm_key2_add_y(k, qtm_key2_xunit(e - 2 + py) << 1);
    return k;
}

int qtm__pm_emit(mesher *s, uint32_t a, uint32_t b, uint32_t c)
{
    return qtm__mesh_add_triangle(s->m, a, b, c);
}

typedef struct wentry {
    qtm_key k;
    uint32_t i;
} wentry;

static int cmp_wentry(const void *a, const void *b)
{
    const wentry *x = a, *y = b;
    return x->k < y->k ? -1 : x->k > y->k;
}

/* The corner of each point's box nearest the point moves to the point: the sorted list
 * of those corners' keys, with the point each one goes to. */
static qtm_status warp(mesher *s)
{
    if (s->nonobtuse)
        return qtm__pm_build_claims(s);
    wentry *w = malloc(s->n * sizeof *w);
    s->wpt = malloc(s->n * sizeof *s->wpt);
    if (!w || !s->wpt) {
        free(w);
        return qtm__pm_nomem(s);
    }
    for (size_t i = 0; i < s->n; i++) {
        int L = s->level[i];
        uint64_t bx = s->pos[2 * i] >> (s->root.finest - L), by = s->pos[2 * i + 1] >> (s->root.finest - L);
        double l = qtm_root_box_side(&s->root, L);
        double ux = (s->pts[2 * i] - qtm_root_coord(&s->root, 0, L, bx)) / l;
        double uy = (s->pts[2 * i + 1] - qtm_root_coord(&s->root, 1, L, by)) / l;
        uint64_t c[2] = {(bx + (ux >= 0.5 ? 1 : 0)) << (s->G - L), (by + (uy >= 0.5 ? 1 : 0)) << (s->G - L)};
        w[i].k = qtm_key_encode(2, c);
        w[i].i = (uint32_t)i;
    }
    qsort(w, s->n, sizeof *w, cmp_wentry);
    qtm_status st = QTM_OK;
    for (size_t i = 0; i < s->n && st == QTM_OK; i++) {
        if (i > 0 && w[i].k == w[i - 1].k)
            st = qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: two points warp one corner");
        else if (qtm_keylist_push(&s->W, w[i].k))
            st = qtm__pm_nomem(s);
        s->wpt[i] = w[i].i;
    }
    free(w);
    return st;
}


/* Walk 1: split masks, exact triangle count, and the owned vertex keys in order. */
typedef struct counter {
    mesher *s;
    size_t tris, centres;
    qtm_keylist bnd; /* vertices on the root's top and right sides */
    int fail;
} counter;

static int count_leaf(void *user, qtm_walk *w, int L, qtm_key b)
{
    counter *c = user;
    mesher *s = c->s;
    int mask = qtm_walk_split_sides2(w, L, b);
    s->mask[s->nleaves++] = (uint8_t)mask;
    qtm_key anchor = qtm__pm_position_key(s, L, b, 0);
    if (s->nonobtuse) {
        const claim *cl = qtm__pm_claim_of(s, L, anchor);
        if (cl) {
            if (mask != 0)
                return c->fail = 2; /* the construction's cells have unsplit sides */
            c->tris += cl->role == CLAIM_GADGET ? QTM_NONOBTUSE_NTRIS : cl->role == CLAIM_RECT ? 3 : 0;
            if (cl->anchor_used && qtm_keylist_push(&s->V, anchor))
                return c->fail = 1;
            return 0;
        }
    }
    const pattern *pt = &s->pat[mask];
    c->tris += (size_t)pt->ntri;
    c->centres += (size_t)pt->centre;
    if (qtm_keylist_find_fwd(&s->W, &s->wcur, anchor, 1) < 0 && qtm_keylist_push(&s->V, anchor))
        return c->fail = 1;
    if ((mask & 1) && qtm_keylist_push(&s->V, qtm__pm_position_key(s, L, b, 1)))
        return c->fail = 1;
    if ((mask & 8) && qtm_keylist_push(&s->V, qtm__pm_position_key(s, L, b, 7)))
        return c->fail = 1;
    uint64_t x[2], last = (1ULL << L) - 1;
    qtm_key_decode(2, b, x);
    if (x[0] == last && qtm_keylist_push(&c->bnd, qtm__pm_position_key(s, L, b, 2)))
        return c->fail = 1;
    if (x[1] == last && qtm_keylist_push(&c->bnd, qtm__pm_position_key(s, L, b, 6)))
        return c->fail = 1;
    if (x[0] == last && x[1] == last && qtm_keylist_push(&c->bnd, qtm__pm_position_key(s, L, b, 4)))
        return c->fail = 1;
    return 0;
}

/* Vertex id of box position p (a key >= the current leaf's anchor). */
static int vertex_id(mesher *s, int L, qtm_key b, int p, uint32_t *out)
{
    qtm_key k = qtm__pm_position_key(s, L, b, p);
    if (!(p & 1) && s->wcur < s->W.n && s->W.k[s->wcur] <= k) { /* a warped corner can only be ahead */
        size_t h = s->wcur;
        ptrdiff_t wi = qtm_keylist_find_fwd(&s->W, &h, k, 0);
        if (wi >= 0) {
            *out = s->wpt[wi];
            return 0;
        }
    }
    size_t h = s->vcur;
    ptrdiff_t vi = qtm_keylist_find_fwd(&s->V, &h, k, 0);
    if (vi < 0)
        return -1;
    *out = (uint32_t)(s->n + (size_t)vi);
    return 0;
}

static int new_centre(mesher *s, int L, qtm_key b, uint32_t *out)
{
    qtm_mesh *m = s->m;
    if (qtm__mesh_reserve_vertices(m, m->nv + 1))
        return -1;
    uint64_t X[2];
    qtm_key_decode(2, qtm__pm_position_key(s, L, b, POS_CENTRE), X);
    m->coords[2 * m->nv] = qtm_root_coord(&s->root, 0, s->G, X[0]);
    m->coords[2 * m->nv + 1] = qtm_root_coord(&s->root, 1, s->G, X[1]);
    *out = (uint32_t)m->nv++;
    return 0;
}

static qtm_status triangulate_leaf(mesher *s, int L, qtm_key b, int mask)
{
    /* move the cursors to this leaf's anchor */
    qtm_key anchor = qtm__pm_position_key(s, L, b, 0);
    qtm_keylist_find_fwd(&s->V, &s->vcur, anchor, 1);
    qtm_keylist_find_fwd(&s->W, &s->wcur, anchor, 1);
    if (s->nonobtuse) {
        const claim *cl = qtm__pm_claim_of(s, L, anchor);
        if (cl)
            return cl->role == CLAIM_GADGET ? qtm__pm_emit_gadget(s, cl) : cl->role == CLAIM_RECT ? qtm__pm_emit_rect(s, L, b, cl) : QTM_OK;
    }
    uint32_t vid[9];
    int warped = 0;
    for (int p = 0; p < 8; p++) {
        if ((p & 1) && !(mask & (1 << (p >> 1))))
            continue;
        if (vertex_id(s, L, b, p, &vid[p]))
            return qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: missing grid vertex at level %d", L);
        if (!(p & 1) && vid[p] < s->n)
            warped = 1;
    }
    if (!warped) {
        const pattern *pt = &s->pat[mask];
        if (pt->centre && new_centre(s, L, b, &vid[POS_CENTRE]))
            return qtm__pm_nomem(s);
        for (int t = 0; t < pt->ntri; t++) {
            if (qtm__pm_emit(s, vid[pt->tri[t][0]], vid[pt->tri[t][1]], vid[pt->tri[t][2]]))
                return qtm__pm_nomem(s);
        }
        return QTM_OK;
    }
    /* A box with a warped corner: triangulate its actual polygon in box units. */
    uint64_t x[2];
    qtm_key_decode(2, b, x);
    double l = qtm_root_box_side(&s->root, L);
    double x0 = qtm_root_coord(&s->root, 0, L, x[0]), y0 = qtm_root_coord(&s->root, 1, L, x[1]);
    double v[QTM_POLY_MAX][2];
    int map[QTM_POLY_MAX], nv = 0;
    for (int p = 0; p < 8; p++) {
        if ((p & 1) && !(mask & (1 << (p >> 1))))
            continue;
        if (!(p & 1) && vid[p] < s->n) {
            v[nv][0] = (s->pts[2 * vid[p]] - x0) / l;
            v[nv][1] = (s->pts[2 * vid[p] + 1] - y0) / l;
        } else {
            v[nv][0] = qtm__pm_pos_xy[p][0] / 2.0;
            v[nv][1] = qtm__pm_pos_xy[p][1] / 2.0;
        }
        map[nv++] = p;
    }
    map[nv] = POS_CENTRE;
    const double c[2] = {0.5, 0.5};
    int tri[QTM_POLY_MAX][3], centre;
    double worst;
    int nt = qtm_poly_best(nv, (const double(*)[2])v, c, tri, &centre, &worst);
    if (nt == 0 || !(worst <= ASPECT_BOUND))
        return qtm__fail(s->ctx, QTM_ERR_INTERNAL,
                         "internal error: warped box at level %d has aspect ratio %.6g > 4", L, worst);
    if (centre && new_centre(s, L, b, &vid[POS_CENTRE]))
        return qtm__pm_nomem(s);
    for (int t = 0; t < nt; t++)
        if (qtm__pm_emit(s, vid[map[tri[t][0]]], vid[map[tri[t][1]]], vid[map[tri[t][2]]]))
            return qtm__pm_nomem(s);
    return QTM_OK;
}

typedef struct tri_walk {
    mesher *s;
    qtm_status st;
    size_t done;
} tri_walk;

static int tri_leaf(void *user, qtm_walk *w, int L, qtm_key b)
{
    (void)w;
    tri_walk *tw = user;
    mesher *s = tw->s;
    tw->st = triangulate_leaf(s, L, b, s->mask[tw->done]);
    if (tw->st != QTM_OK)
        return 1;
    tw->done++;
    if (qtm__tick(s->ctx, "triangulate", 0.5 + 0.5 * (double)tw->done / (double)s->nleaves)) {
        tw->st = qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled");
        return 1;
    }
    return 0;
}

static qtm_status triangulate(mesher *s)
{
    qtm_status st = warp(s);
    if (st != QTM_OK)
        return st;
    counter cnt;
    memset(&cnt, 0, sizeof cnt);
    cnt.s = s;
    s->mask = malloc(qtm_tree_num_leaves(&s->tree));
    if (!s->mask)
        return qtm__pm_nomem(s);
    s->wcur = 0;
    s->ccur = 0;
    qtm_tree_walk_leaves(&s->tree, count_leaf, &cnt);
    if (cnt.fail) {
        qtm_keylist_free(&cnt.bnd);
        return cnt.fail == 2 ? qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: a construction cell has a split side")
                             : qtm__pm_nomem(s);
    }
    /* the root's top and right sides: their keys are larger than all others */
    qtm_key *tmp = malloc((cnt.bnd.n ? cnt.bnd.n : 1) * sizeof *tmp);
    int bad = tmp == NULL;
    if (!bad) {
        cnt.bnd.n = qtm_key_sort_unique(cnt.bnd.k, cnt.bnd.n, 2 * s->G + 2, tmp);
        for (size_t i = 0; i < cnt.bnd.n && !bad; i++)
            bad = qtm_keylist_push(&s->V, cnt.bnd.k[i]);
    }
    free(tmp);
    qtm_keylist_free(&cnt.bnd);
    if (bad)
        return qtm__pm_nomem(s);
    for (size_t i = 1; i < s->V.n; i++)
        if (!(s->V.k[i - 1] < s->V.k[i]))
            return qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: grid vertices out of order");
    /* Each of the <= 4n warped boxes has at most 8 triangles (a centre fan of 8 sides)
     * instead of >= 2, and at most one centre. */
    size_t tmax = cnt.tris + 6 * 4 * s->n;
    size_t vmax = s->n + s->V.n + cnt.centres + 4 * s->n; /* (nonobtuse: 3 per point) */
    if (s->opt->max_vertices && vmax - 4 * s->n > s->opt->max_vertices)
        return qtm__fail_vertex_limit(s->ctx, "the mesh needs %zu vertices, more than the vertex limit %zu",
                         vmax - 4 * s->n, s->opt->max_vertices);
    if (vmax >= UINT32_MAX - 1)
        return qtm__fail(s->ctx, QTM_ERR_LIMIT, "the mesh would have more than 2^32 vertices");
    if (qtm__mesh_reserve_vertices(s->m, vmax) || qtm__mesh_reserve_elements(s->m, tmax))
        return qtm__pm_nomem(s);
    memcpy(s->m->coords, s->pts, 2 * s->n * sizeof(double));
    double *c = s->m->coords + 2 * s->n;
    for (size_t i = 0; i < s->V.n; i++) {
        uint64_t X[2];
        qtm_key_decode(2, s->V.k[i], X);
        c[2 * i] = qtm_root_coord(&s->root, 0, s->G, X[0]);
        c[2 * i + 1] = qtm_root_coord(&s->root, 1, s->G, X[1]);
    }
    s->m->nv = s->n + s->V.n;
    if (qtm__progress(s->ctx, "triangulate", 0.5))
        return qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled");
    s->vcur = s->wcur = s->ccur = 0;
    tri_walk tw = {s, QTM_OK, 0};
    qtm_tree_walk_leaves(&s->tree, tri_leaf, &tw);
    return tw.st;
}

qtm_status qtm_mesh_aspect(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt,
                           qtm_mesh **out)
{
    mesher s;
    memset(&s, 0, sizeof s);
    s.ctx = ctx;
    s.opt = opt;
    s.n = n;
    s.pts = pts;
    s.nonobtuse = opt->guarantee == QTM_GUARANTEE_NONOBTUSE;
    s.lean = s.nonobtuse && opt->coarsen; /* --raw: the construction of docs/theorem2.md */
    *out = NULL;
    if (n < 2)
        return qtm__fail(ctx, QTM_ERR_INPUT, "at least two distinct points are needed (got %zu)", n);
    if (qtm_root_init_2d(ctx, &s.root, n, pts) != QTM_OK)
        return QTM_ERR_INPUT;
    /* Theorem 1's vertices are box corners, corners of the level below (hanging
     * vertices, pattern centres) and the input points themselves: all exact while the
     * half box is at least an ulp, so its boxes may go down to 2^ASPECT_MIN_BOX_ULPS_LOG2
     * ulps (docs/theorem1.md, "precision"). Theorem 2 keeps the default margin. */
    if (!s.nonobtuse)
        qtm_root_set_min_box(&s.root, ASPECT_MIN_BOX_ULPS_LOG2, qtm_key_max_level(2));
    qtm_status st = build_patterns(&s);
    if (st == QTM_OK)
        st = refine(&s);
    if (st == QTM_OK && qtm__progress(ctx, "triangulate", 0.4))
        st = qtm__fail(ctx, QTM_ERR_CANCELLED, "cancelled");
    if (st == QTM_OK) {
        s.m = qtm__mesh_new(2, 3, 0, 0);
        if (!s.m)
            st = qtm__pm_nomem(&s);
    }
    if (st == QTM_OK)
        st = triangulate(&s);
    free(s.claims);
    qtm_keylist_free(&s.V);
    qtm_keylist_free(&s.W);
    free(s.wpt);
    free(s.mask);
    qtm_tree_free(&s.tree);
    free(s.pos);
    free(s.level);
    free(s.from);
    free(s.safe);
    if (st != QTM_OK) {
        qtm_mesh_free(s.m);
        return st;
    }
    s.m->n_input = n;
    *out = s.m;
    return QTM_OK;
}
