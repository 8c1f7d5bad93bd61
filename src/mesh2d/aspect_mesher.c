/* Theorem 1 (paper Sec. 2): refine, warp the nearest corner of each point's box to the
 * point, triangulate every leaf box.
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
#include "vertex_table.h"
#include "../geom/nearest.h"
#include "../geom/tri_quality.h"
#include "../tree/point_refine.h"
#include "../tree/root_box.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Box positions, counterclockwise from the lower-left corner, in half-box units. */
enum { POS_CENTRE = 8 };
static const int pos_xy[9][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2},
                                 {1, 2}, {0, 2}, {0, 1}, {1, 1}};
/* Side s (0 bottom, 1 right, 2 top, 3 left) has its midpoint at position 2s+1. */
static const int side_off[4][2] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};

#define ASPECT_BOUND 4.0

typedef struct pattern {
    int ntri;
    int tri[QTM_POLY_MAX][3]; /* box positions */
} pattern;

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
    qtm_vtable vt;
    qtm_mesh *m;
    pattern pat[16];
} mesher;

static qtm_status nomem(mesher *s)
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
            v[nv][0] = pos_xy[p][0] / 2.0;
            v[nv][1] = pos_xy[p][1] / 2.0;
            map[nv++] = p;
        }
        map[nv] = POS_CENTRE;
        const double c[2] = {0.5, 0.5};
        int tri[QTM_POLY_MAX][3], centre;
        double worst;
        int nt = qtm_poly_best(nv, (const double(*)[2])v, c, tri, &centre, &worst);
        if (nt == 0 || worst > 2.5 + 1e-12)
            return qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: no box pattern for mask %d", mask);
        s->pat[mask].ntri = nt;
        for (int t = 0; t < nt; t++)
            for (int e = 0; e < 3; e++)
                s->pat[mask].tri[t][e] = map[tri[t][e]];
    }
    return QTM_OK;
}

/* Required level from C1/C2: the leaf of point i must have side l with
 * nn > 2*sqrt(2)*l (strictly, with a relative margin against rounding, so no two points
 * can ever share a box around their warped corners). */
static int required_level(const mesher *s, double nn2)
{
    int L = 0;
    while (L < s->root.finest) {
        double l = qtm_root_box_side(&s->root, L);
        if (8.0 * l * l * (1.0 + 1e-9) < nn2)
            break;
        L++;
    }
    return L;
}

static qtm_status refine(mesher *s)
{
    const size_t n = s->n;
    double *nn2 = malloc(n * sizeof *nn2);
    size_t *nni = malloc(n * sizeof *nni);
    s->level = malloc(n * sizeof *s->level);
    s->pos = malloc(2 * n * sizeof *s->pos);
    if (!nn2 || !nni || !s->level || !s->pos || qtm_nearest_neighbours(2, n, s->pts, nn2, nni)) {
        free(nn2);
        free(nni);
        return nomem(s);
    }
    const int finest = s->root.finest;
    qtm_status st = QTM_OK;
    for (size_t i = 0; i < n && st == QTM_OK; i++) {
        s->level[i] = required_level(s, nn2[i]);
        double l = qtm_root_box_side(&s->root, s->level[i]);
        if (!(8.0 * l * l * (1.0 + 1e-9) < nn2[i]))
            st = qtm__fail(s->ctx, QTM_ERR_INPUT,
                           "points %zu (%.17g, %.17g) and %zu (%.17g, %.17g) are too close for double "
                           "precision at this coordinate magnitude (distance %.3g)",
                           i + 1, s->pts[2 * i], s->pts[2 * i + 1], nni[i] + 1, s->pts[2 * nni[i]],
                           s->pts[2 * nni[i] + 1], sqrt(nn2[i]));
        qtm_root_locate(&s->root, s->pts + 2 * i, finest, s->pos + 2 * i);
    }
    if (st == QTM_OK && qtm__progress(s->ctx, "refine", 0.2))
        st = qtm__fail(s->ctx, QTM_ERR_LIMIT, "cancelled");
    if (st == QTM_OK) {
        if (qtm_tree_init(&s->tree, 2, finest))
            st = nomem(s);
    }
    if (st == QTM_OK) {
        size_t bad = 0;
        int rc = qtm_refine_points(&s->tree, n, s->pos, finest, s->level, &bad);
        if (rc == -1)
            st = nomem(s);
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
    s->F = 0;
    for (size_t i = 0; i < n; i++)
        s->F = s->level[i] > s->F ? s->level[i] : s->F;
    for (int L = s->F; L < s->tree.nlevels; L++)
        if (s->tree.n[L])
            return qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: split below the finest point level");
    s->G = s->F + 1;
    return QTM_OK;
}

/* Vertex index of box position p of leaf (L, bx, by), created on first use. */
static int vertex_at(mesher *s, int L, uint64_t bx, uint64_t by, int p, uint32_t *out)
{
    int sh = s->G - L - 1;
    uint64_t X = ((2 * bx + (uint64_t)pos_xy[p][0]) << sh);
    uint64_t Y = ((2 * by + (uint64_t)pos_xy[p][1]) << sh);
    uint32_t v = (uint32_t)s->m->nv;
    int rc = qtm_vtable_get_or_put(&s->vt, qtm_vkey(X, Y), &v);
    if (rc < 0)
        return -1;
    if (rc == 1) {
        if (s->m->nv >= UINT32_MAX - 1 || qtm__mesh_reserve_vertices(s->m, s->m->nv + 1))
            return -1;
        s->m->coords[2 * s->m->nv] = qtm_root_coord(&s->root, 0, s->G, X);
        s->m->coords[2 * s->m->nv + 1] = qtm_root_coord(&s->root, 1, s->G, Y);
        s->m->nv++;
    }
    *out = v;
    return 0;
}

static int emit(mesher *s, uint32_t a, uint32_t b, uint32_t c)
{
    qtm_mesh *m = s->m;
    if (m->ne == m->ne_cap && qtm__mesh_reserve_elements(m, m->ne + 1))
        return -1;
    uint32_t *t = m->elems + 3 * m->ne++;
    t[0] = a;
    t[1] = b;
    t[2] = c;
    return 0;
}

/* The four boxes around each warped corner: the corner's grid key maps to the input
 * point. */
static qtm_status warp(mesher *s)
{
    for (size_t i = 0; i < s->n; i++) {
        int L = s->level[i];
        uint64_t bx = s->pos[2 * i] >> (s->root.finest - L), by = s->pos[2 * i + 1] >> (s->root.finest - L);
        double l = qtm_root_box_side(&s->root, L);
        double ux = (s->pts[2 * i] - qtm_root_coord(&s->root, 0, L, bx)) / l;
        double uy = (s->pts[2 * i + 1] - qtm_root_coord(&s->root, 1, L, by)) / l;
        uint64_t cx = bx + (ux >= 0.5 ? 1 : 0), cy = by + (uy >= 0.5 ? 1 : 0);
        int sh = s->G - L;
        uint32_t v = (uint32_t)i;
        int rc = qtm_vtable_get_or_put(&s->vt, qtm_vkey(cx << sh, cy << sh), &v);
        if (rc < 0)
            return nomem(s);
        if (rc == 0)
            return qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: two points warp one corner");
    }
    return QTM_OK;
}

static qtm_status triangulate_leaf(mesher *s, int L, qtm_key b)
{
    uint64_t x[2];
    qtm_key_decode(2, b, x);
    int mask = 0;
    for (int side = 0; side < 4; side++) {
        qtm_key q;
        if (qtm_key_offset(2, L, b, side_off[side], &q) && qtm_tree_is_split(&s->tree, L, q))
            mask |= 1 << side;
    }
    uint32_t vid[9];
    int warped = 0;
    for (int p = 0; p < 8; p++) {
        if ((p & 1) && !(mask & (1 << (p >> 1))))
            continue;
        if (vertex_at(s, L, x[0], x[1], p, &vid[p]))
            return nomem(s);
        if (!(p & 1) && vid[p] < s->n)
            warped = 1;
    }
    if (!warped) {
        const pattern *pt = &s->pat[mask];
        for (int t = 0; t < pt->ntri; t++) {
            for (int e = 0; e < 3; e++)
                if (pt->tri[t][e] == POS_CENTRE && vertex_at(s, L, x[0], x[1], POS_CENTRE, &vid[POS_CENTRE]))
                    return nomem(s);
            if (emit(s, vid[pt->tri[t][0]], vid[pt->tri[t][1]], vid[pt->tri[t][2]]))
                return nomem(s);
        }
        return QTM_OK;
    }
    /* A box with a warped corner: triangulate its actual polygon in box units. */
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
            v[nv][0] = pos_xy[p][0] / 2.0;
            v[nv][1] = pos_xy[p][1] / 2.0;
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
    if (centre && vertex_at(s, L, x[0], x[1], POS_CENTRE, &vid[POS_CENTRE]))
        return nomem(s);
    for (int t = 0; t < nt; t++)
        if (emit(s, vid[map[tri[t][0]]], vid[map[tri[t][1]]], vid[map[tri[t][2]]]))
            return nomem(s);
    return QTM_OK;
}

static qtm_status triangulate(mesher *s)
{
    const qtm_tree *t = &s->tree;
    size_t leaves = qtm_tree_num_leaves(t);
    if (s->opt->max_vertices && leaves > s->opt->max_vertices)
        return qtm__fail(s->ctx, QTM_ERR_LIMIT,
                         "the mesh needs more than %zu vertices (--max-vertices); it has %zu boxes",
                         s->opt->max_vertices, leaves);
    if (qtm_vtable_init(&s->vt, leaves + s->n) || qtm__mesh_reserve_vertices(s->m, leaves + s->n + 16) ||
        qtm__mesh_reserve_elements(s->m, 2 * leaves + 8 * s->n + 16))
        return nomem(s);
    memcpy(s->m->coords, s->pts, 2 * s->n * sizeof(double));
    s->m->nv = s->n;
    qtm_status st = warp(s);
    if (st != QTM_OK)
        return st;
    size_t done = 0;
    for (int L = 1; L <= s->F; L++) {
        const qtm_key *par = t->split[L - 1], *sp = t->split[L];
        size_t np = t->n[L - 1], ns = L < t->nlevels ? t->n[L] : 0, j = 0;
        for (size_t i = 0; i < np; i++)
            for (unsigned c = 0; c < 4; c++) {
                qtm_key b = qtm_key_child(2, par[i], c);
                while (j < ns && sp[j] < b)
                    j++;
                if (j < ns && sp[j] == b)
                    continue; /* split: not a leaf */
                st = triangulate_leaf(s, L, b);
                if (st != QTM_OK)
                    return st;
                if (s->opt->max_vertices && s->m->nv > s->opt->max_vertices)
                    return qtm__fail(s->ctx, QTM_ERR_LIMIT, "the mesh needs more than %zu vertices (--max-vertices)",
                                     s->opt->max_vertices);
                if ((++done & 0xfffff) == 0 && qtm__progress(s->ctx, "triangulate", 0.4 + 0.6 * (double)done / (double)leaves))
                    return qtm__fail(s->ctx, QTM_ERR_LIMIT, "cancelled");
            }
    }
    return QTM_OK;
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
    *out = NULL;
    if (n < 2)
        return qtm__fail(ctx, QTM_ERR_INPUT, "at least two distinct points are needed (got %zu)", n);
    if (qtm_root_init(&s.root, 2, n, pts, qtm_key_max_level(2)))
        return qtm__fail(ctx, QTM_ERR_INPUT, "the points have no extent or are not finite");
    qtm_status st = build_patterns(&s);
    if (st == QTM_OK)
        st = refine(&s);
    if (st == QTM_OK && qtm__progress(ctx, "triangulate", 0.4))
        st = qtm__fail(ctx, QTM_ERR_LIMIT, "cancelled");
    if (st == QTM_OK) {
        s.m = qtm__mesh_new(2, 3, 0, 0);
        if (!s.m)
            st = nomem(&s);
    }
    if (st == QTM_OK)
        st = triangulate(&s);
    qtm_vtable_free(&s.vt);
    qtm_tree_free(&s.tree);
    free(s.pos);
    free(s.level);
    if (st != QTM_OK) {
        qtm_mesh_free(s.m);
        return st;
    }
    s.m->n_input = n;
    *out = s.m;
    return QTM_OK;
}
