/* Theorem 9 in 3D: root box -> required levels -> refinement fixpoint -> strong balance
 * -> warp -> tetrahedra of every leaf -> per-tetrahedron check (docs/theorem9.md). */
#include "theorem9_mesher.h"
#include "../geom/nearest.h"
#include "../geom/tet_quality.h"
#include "../tree/key_map.h"
#include "../tree/point_refine.h"
#include "../tree/root_box.h"
#include "../tree/tree.h"
#include "theorem9_bound.h"
#include "theorem9_leaf.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Vertex keys are grid points of level K = finest + 2: leaf corners, edge midpoints and
 * face centres (half steps) and the shifted apices (quarter steps) of every leaf. */
enum { KEY_EXTRA = 2 };

typedef struct t9 {
    qtm_context *ctx;
    const qtm_options *opt;
    size_t n;
    const double *pts;
    qtm_root root;
    int K;              /* level of the vertex keys */
    qtm_tree tree;
    uint64_t *pos;      /* n*3 integer coordinates at level root.finest */
    int *level;         /* final level of each point's box */
    int *safe;          /* the level the distance rule guarantees (stage 2) */
    qtm_kmap vmap;      /* vertex key -> vertex index (warped corners -> their point) */
    qtm_mesh *m;
    size_t leaves, done;
    int corners_only;   /* Theorem 10: the leaves' corners (after warping), no tetrahedra */
    qtm_status st;
} t9;

static qtm_status nomem(t9 *s) { return qtm__fail(s->ctx, QTM_ERR_NOMEM, "out of memory"); }

/* Stage 2, the guaranteed level: boxes within one step of each other per axis hold
 * points closer than 2 sqrt(3) l, so nn^2 > 12 l^2 (non-strict, with a relative margin
 * against rounding) keeps every point's 3^3 block free of others, and no box lies
 * around the warped corners of two points (each point is within l/2 of its corner per
 * axis). The required level is then the coarsest one whose block is empty (the paper's
 * condition, decided exactly on the boxes: coarser than the distance rule for most
 * points), and warp_conflicts() lowers points whose warps would meet. */
static qtm_status distance_levels(t9 *s, double *nninf)
{
    const size_t n = s->n;
    double *nn2 = malloc((n ? n : 1) * sizeof *nn2);
    size_t *nni = malloc((n ? n : 1) * sizeof *nni);
    double *scaled = malloc((n ? n : 1) * 3 * sizeof *scaled);
    int e;
    frexp(s->root.side, &e);
    for (size_t i = 0; scaled && i < 3 * n; i++)
        scaled[i] = ldexp(s->pts[i], -e); /* units of the root side: no overflow */
    if (!nn2 || !nni || !scaled || qtm_nearest_neighbours(3, n, scaled, nn2, nni) ||
        qtm_nearest_neighbours_max(3, n, scaled, nninf, NULL)) {
        free(nn2), free(nni), free(scaled);
        return nomem(s);
    }
    free(scaled);
    qtm_status st = QTM_OK;
    for (size_t i = 0; i < n && st == QTM_OK; i++) {
        int L = 0;
        for (;;) {
            double l = ldexp(qtm_root_box_side(&s->root, L), -e);
            if (12.0 * l * l * (1.0 + 1e-9) < nn2[i])
                break;
            if (L >= s->root.finest) {
                const double *p = s->pts + 3 * i, *q = s->pts + 3 * nni[i];
                st = qtm__fail(s->ctx, QTM_ERR_INPUT,
                               "points %zu (%.17g, %.17g, %.17g) and %zu (%.17g, %.17g, %.17g) are too close for "
                               "double precision at this coordinate magnitude (distance %.3g)",
                               i + 1, p[0], p[1], p[2], nni[i] + 1, q[0], q[1], q[2], ldexp(sqrt(nn2[i]), e));
                break;
            }
            L++;
        }
        s->safe[i] = L;
        /* a box of side l > nn (max norm) has the nearest point in its block for sure */
        int lo = 0;
        while (lo < L && ldexp(qtm_root_box_side(&s->root, lo), -e) > sqrt(nninf[i]))
            lo++;
        s->level[i] = lo; /* candidate: tested by empty_block_levels */
        qtm_root_locate(&s->root, s->pts + 3 * i, s->root.finest, s->pos + 3 * i);
    }
    free(nn2);
    free(nni);
    return st;
}

static qtm_key box_at(const t9 *s, size_t i, int L)
{
    uint64_t b[3];
    for (int a = 0; a < 3; a++)
        b[a] = s->pos[3 * i + a] >> (s->root.finest - L);
    return qtm_key_encode(3, b);
}

/* For each point, the coarsest level in [candidate, safe) at which no other point lies
 * in its 3^3 block (levels coarse to fine, one hash of every point's box per level). */
static qtm_status empty_block_levels(t9 *s)
{
    const size_t n = s->n;
    uint8_t *done = calloc(n ? n : 1, 1);
    if (!done)
        return nomem(s);
    int lmin = s->root.finest, lmax = 0;
    for (size_t i = 0; i < n; i++) {
        if (s->level[i] >= s->safe[i]) {
            s->level[i] = s->safe[i];
            done[i] = 1;
            continue;
        }
        lmin = s->level[i] < lmin ? s->level[i] : lmin;
        lmax = s->safe[i] > lmax ? s->safe[i] : lmax;
    }
    qtm_kmap boxes = {0};
    qtm_status st = QTM_OK;
    for (int L = lmin; L < lmax && st == QTM_OK; L++) {
        size_t todo = 0;
        for (size_t i = 0; i < n; i++)
            todo += !done[i] && s->level[i] <= L;
        if (!todo)
            continue;
        qtm_kmap_free(&boxes);
        for (size_t i = 0; i < n && st == QTM_OK; i++) {
            int found;
            qtm_kentry *e = qtm_kmap_slot(&boxes, box_at(s, i, L), &found);
            if (!e)
                st = nomem(s);
            else
                e->v = found ? UINT32_MAX : (uint32_t)i;
        }
        const int64_t lim = (int64_t)1 << L;
        for (size_t i = 0; i < n && st == QTM_OK; i++) {
            if (done[i] || s->level[i] > L)
                continue;
            uint64_t b[3];
            for (int a = 0; a < 3; a++)
                b[a] = s->pos[3 * i + a] >> (s->root.finest - L);
            int empty = 1;
            for (int k = 0; k < 27 && empty; k++) {
                int64_t c[3] = {(int64_t)b[0] + k % 3 - 1, (int64_t)b[1] + (k / 3) % 3 - 1, (int64_t)b[2] + k / 9 - 1};
                if (c[0] < 0 || c[1] < 0 || c[2] < 0 || c[0] >= lim || c[1] >= lim || c[2] >= lim) {
                    empty = 0; /* the block must lie in the root */
                    break;
                }
                uint64_t u[3] = {(uint64_t)c[0], (uint64_t)c[1], (uint64_t)c[2]};
                uint32_t v;
                if (qtm_kmap_get(&boxes, qtm_key_encode(3, u), &v) && v != (uint32_t)i)
                    empty = 0;
            }
            if (empty) {
                s->level[i] = L;
                done[i] = 1;
            }
        }
        if (qtm__tick_w(s->ctx, "refine", 0.1, (unsigned)todo)) 
            st = qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled");
    }
    for (size_t i = 0; i < n; i++)
        if (!done[i])
            s->level[i] = s->safe[i];
    qtm_kmap_free(&boxes);
    free(done);
    return st;
}

/* The corner each point's box warps (key at level K). */
static void warp_corner(const t9 *s, size_t i, uint64_t c[3])
{
    const int F = s->root.finest, L = s->level[i];
    const double l = qtm_root_box_side(&s->root, L);
    for (int a = 0; a < 3; a++) {
        uint64_t b = s->pos[3 * i + a] >> (F - L);
        double u = (s->pts[3 * i + a] - qtm_root_coord(&s->root, a, L, b)) / l;
        c[a] = (b + (u >= 0.5 ? 1 : 0)) << (s->K - L);
    }
}

/* Points whose warped corners share a box around them (possible below the guaranteed
 * level) move one level down; returns how many moved (0: the warps are separate), or
 * -1 out of memory, -2 when a point at its guaranteed level would have to (a bug). */
static long warp_conflicts(t9 *s)
{
    qtm_kmap around = {0};
    long moved = 0;
    uint8_t *lower = calloc(s->n ? s->n : 1, 1);
    if (!lower)
        return -1;
    for (size_t i = 0; i < s->n; i++) {
        uint64_t c[3];
        warp_corner(s, i, c);
        const int L = s->level[i], sh = s->K - L;
        for (int k = 0; k < 8; k++) {
            uint64_t b[3];
            for (int a = 0; a < 3; a++)
                b[a] = (c[a] >> sh) - ((k >> a) & 1);
            /* a leading one makes boxes of different levels distinct keys */
            qtm_key key = qtm_key_encode(3, b) | ((qtm_key)1 << (3 * L));
            int found;
            qtm_kentry *e = qtm_kmap_slot(&around, key, &found);
            if (!e) {
                qtm_kmap_free(&around);
                free(lower);
                return -1;
            }
            if (!found)
                e->v = (uint32_t)i;
            else if (e->v != (uint32_t)i)
                lower[i] = lower[e->v] = 1;
        }
    }
    for (size_t i = 0; i < s->n; i++)
        if (lower[i]) {
            if (s->level[i] >= s->safe[i])
                moved = -2;
            else if (moved >= 0) {
                s->level[i]++;
                moved++;
            }
        }
    qtm_kmap_free(&around);
    free(lower);
    return moved;
}

/* max_size: every tetrahedron's edge is shorter than 2.7 box sides (the longest joins
 * a warped point to the far corner of a leaf beside its box: < 1.5 sqrt(3)). */
static qtm_status size_level(t9 *s, int *uniform_level)
{
    *uniform_level = 0;
    if (!(s->opt->max_size > 0.0))
        return QTM_OK;
    int L = 0;
    while (L < s->root.finest && 2.7 * qtm_root_box_side(&s->root, L) > s->opt->max_size)
        L++;
    if (2.7 * qtm_root_box_side(&s->root, L) > s->opt->max_size || L > 13 ||
        (s->opt->max_vertices && ((size_t)1 << (3 * L)) > s->opt->max_vertices))
        return qtm__fail(s->ctx, QTM_ERR_LIMIT, "max_size %g needs boxes of level %d (%.3g wide): too many for the limits",
                         s->opt->max_size, L, qtm_root_box_side(&s->root, L));
    *uniform_level = L;
    return QTM_OK;
}

static qtm_key vkey(const uint64_t c[3]) { return qtm_key_encode(3, c); }

/* Stage 5: the corner of each point's box nearest the point (ties to the far corner,
 * as the half-open boxes have it) becomes that point. */
static qtm_status warp(t9 *s)
{
    for (size_t i = 0; i < s->n; i++) {
        uint64_t c[3];
        warp_corner(s, i, c);
        int found;
        qtm_kentry *e = qtm_kmap_slot(&s->vmap, vkey(c), &found);
        if (!e)
            return nomem(s);
        if (found)
            return qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: points %u and %zu warp one corner",
                             e->v + 1, i + 1);
        e->v = (uint32_t)i;
    }
    return QTM_OK;
}

static int box_split(const qtm_walk *w, int L, const int64_t c[3])
{
    const int64_t lim = (int64_t)1 << L;
    for (int a = 0; a < 3; a++)
        if (c[a] < 0 || c[a] >= lim)
            return 0; /* outside the root: nothing there */
    uint64_t u[3] = {(uint64_t)c[0], (uint64_t)c[1], (uint64_t)c[2]};
    return qtm_walk_is_split(w, L, qtm_key_encode(3, u));
}

/* The vertex at half-step position id of leaf (L, c): looked up or made. */
static int grid_vertex(t9 *s, int L, const uint64_t c[3], int id, uint32_t *out)
{
    const int h[3] = {id % 3, (id / 3) % 3, id / 9};
    uint64_t g[3];
    for (int a = 0; a < 3; a++)
        g[a] = (c[a] << (s->K - L)) + ((uint64_t)h[a] << (s->K - L - 1));
    int found;
    qtm_kentry *e = qtm_kmap_slot(&s->vmap, vkey(g), &found);
    if (!e)
        return -1;
    if (!found) {
        qtm_mesh *m = s->m;
        if (m->nv >= UINT32_MAX - 1 || (s->opt->max_vertices && m->nv >= s->opt->max_vertices))
            return -2;
        if (qtm__mesh_reserve_vertices(m, m->nv + 1))
            return -1;
        for (int a = 0; a < 3; a++)
            m->coords[3 * m->nv + (size_t)a] = qtm_root_coord(&s->root, a, s->K, g[a]);
        e->v = (uint32_t)m->nv++;
    }
    *out = e->v;
    return 0;
}

static int new_vertex(t9 *s, const double p[3], uint32_t *out)
{
    qtm_mesh *m = s->m;
    if (m->nv >= UINT32_MAX - 1 || (s->opt->max_vertices && m->nv >= s->opt->max_vertices))
        return -2;
    if (qtm__mesh_reserve_vertices(m, m->nv + 1))
        return -1;
    memcpy(m->coords + 3 * m->nv, p, 3 * sizeof *p);
    *out = (uint32_t)m->nv++;
    return 0;
}

/* Stage 6: one leaf as tetrahedra. */
static int mesh_leaf(void *user, qtm_walk *w, int L, qtm_key k)
{
    t9 *s = user;
    uint64_t c[3];
    qtm_key_decode(3, k, c);
    qtm_t9_leaf leaf = {0};
    leaf.warped = -1;
    uint32_t warped_point = 0;
    for (int a = 0; a < 3; a++) {
        leaf.parity |= (uint8_t)((c[a] & 1) << a);
        for (int sd = 0; sd < 2; sd++) {
            int64_t nb[3] = {(int64_t)c[0], (int64_t)c[1], (int64_t)c[2]};
            nb[a] += sd ? 1 : -1;
            if (box_split(w, L, nb))
                leaf.face_split |= (uint8_t)(1u << (2 * a + sd));
        }
    }
    /* an edge's midpoint is a vertex when one of the three other boxes at the edge is
     * split: the two across the adjacent faces (known above) or the diagonal one */
    for (int e = 0; e < 12; e++) {
        const int a = e / 4, u = (a + 1) % 3, v = (a + 2) % 3, su = e & 1, sv = (e >> 1) & 1;
        int mid = ((leaf.face_split >> (2 * u + su)) & 1) || ((leaf.face_split >> (2 * v + sv)) & 1);
        if (!mid) {
            int64_t nb[3] = {(int64_t)c[0], (int64_t)c[1], (int64_t)c[2]};
            nb[u] += su ? 1 : -1;
            nb[v] += sv ? 1 : -1;
            mid = box_split(w, L, nb);
        }
        if (mid)
            leaf.edge_mid |= (uint16_t)(1u << e);
    }
    for (int corner = 0; corner < 8; corner++) {
        uint64_t g[3];
        for (int a = 0; a < 3; a++)
            g[a] = (c[a] + ((corner >> a) & 1)) << (s->K - L);
        uint32_t p;
        if (qtm_kmap_get(&s->vmap, vkey(g), &p) && p < s->n) {
            if (leaf.warped >= 0) {
                s->st = qtm__fail(s->ctx, QTM_ERR_INTERNAL, "internal error: a leaf with two warped corners");
                return 1;
            }
            leaf.warped = (int8_t)qtm_t9_id(2 * (corner & 1), 2 * ((corner >> 1) & 1), 2 * ((corner >> 2) & 1));
            warped_point = p;
            int inside = 1;
            for (int a = 0; a < 3; a++)
                inside &= (s->pos[3 * p + a] >> (s->root.finest - L)) == c[a];
            leaf.apex_warped = (uint8_t)(inside && s->level[p] == L);
        }
    }
    if (s->corners_only) {
        for (int corner = 0; corner < 8; corner++) {
            const int id = qtm_t9_id(2 * (corner & 1), 2 * ((corner >> 1) & 1), 2 * ((corner >> 2) & 1));
            uint32_t v;
            int rc = id == leaf.warped ? 0 : grid_vertex(s, L, c, id, &v);
            if (rc) {
                s->st = rc == -2 ? qtm__fail_vertex_limit(s->ctx, "the point set needs more than %zu vertices "
                                                          "(max_vertices)", s->opt->max_vertices)
                                 : nomem(s);
                return 1;
            }
        }
        s->done++;
        return 0;
    }
    uint8_t tets[QTM_T9_MAX_TETS][4];
    const int nt = qtm_t9_leaf_tets(&leaf, tets, NULL);
    uint32_t vid[28];
    int have[28] = {0};
    qtm_mesh *m = s->m;
    if (qtm__mesh_reserve_elements(m, m->ne + (size_t)nt)) {
        s->st = nomem(s);
        return 1;
    }
    for (int t = 0; t < nt; t++) {
        uint32_t *out = m->elems + 4 * m->ne;
        for (int j = 0; j < 4; j++) {
            const int id = tets[t][j];
            if (!have[id]) {
                int rc = 0;
                if (id == leaf.warped)
                    vid[id] = warped_point;
                else if (id == QTM_T9_SHIFTED_APEX) {
                    double hp[3], p[3];
                    qtm_t9_shifted_apex(&leaf, hp);
                    const double l = qtm_root_box_side(&s->root, L);
                    for (int a = 0; a < 3; a++)
                        p[a] = qtm_root_coord(&s->root, a, L, c[a]) + 0.5 * hp[a] * l;
                    rc = new_vertex(s, p, &vid[id]);
                } else
                    rc = grid_vertex(s, L, c, id, &vid[id]);
                if (rc == -2) {
                    s->st = qtm__fail_vertex_limit(s->ctx, "the mesh needs more than %zu vertices (max_vertices)",
                                                   s->opt->max_vertices ? s->opt->max_vertices : (size_t)UINT32_MAX - 1);
                    return 1;
                }
                if (rc) {
                    s->st = nomem(s);
                    return 1;
                }
                have[id] = 1;
            }
            out[j] = vid[id];
        }
        /* every tetrahedron checked against the bound as it is made */
        const double *p0 = m->coords + 3 * (size_t)out[0], *p1 = m->coords + 3 * (size_t)out[1];
        const double *p2 = m->coords + 3 * (size_t)out[2], *p3 = m->coords + 3 * (size_t)out[3];
        qtm_tet_quality q;
        qtm_tet_quality_of(p0, p1, p2, p3, &q);
        if (!(q.vol6 > 0) || !(q.aspect <= QTM_T9_ASPECT_BOUND) || !(q.min_dih >= QTM_T9_MIN_DIHEDRAL) ||
            !(q.max_dih <= QTM_T9_MAX_DIHEDRAL)) {
            s->st = qtm__fail(s->ctx, QTM_ERR_INTERNAL,
                              "internal error: a tetrahedron of aspect ratio %g, dihedral angles [%g, %g] breaks "
                              "Theorem 9's bound (%g, [%g, %g])",
                              q.aspect, q.min_dih, q.max_dih, QTM_T9_ASPECT_BOUND, QTM_T9_MIN_DIHEDRAL,
                              QTM_T9_MAX_DIHEDRAL);
            return 1;
        }
        m->ne++;
    }
    s->done++;
    if (qtm__tick(s->ctx, "tetrahedra", s->leaves ? (double)s->done / (double)s->leaves : 0)) {
        s->st = qtm__fail(s->ctx, QTM_ERR_CANCELLED, "cancelled");
        return 1;
    }
    return 0;
}

static qtm_status run(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, int corners_only,
                      qtm_mesh **out)
{
    *out = NULL;
    t9 s;
    memset(&s, 0, sizeof s);
    s.ctx = ctx, s.opt = opt, s.n = n, s.pts = pts;
    s.corners_only = corners_only;
    /* stage 1: the root box, deep enough for the quarter steps of the vertex keys */
    int rc = qtm_root_init(&s.root, 3, n, pts, qtm_key_max_level(3) - KEY_EXTRA);
    if (rc == -1)
        return qtm__fail(ctx, QTM_ERR_INPUT, "the points have no extent or are not finite");
    if (rc)
        return qtm__fail(ctx, QTM_ERR_INPUT, "the points' root box would overflow double precision");
    /* every vertex is a box corner, a half or quarter step of one, or an input point:
     * boxes of 16 ulps keep them all exact (and the coordinate differences of the
     * per-tetrahedron check exact too), as Theorem 1 does in 2D */
    qtm_root_set_min_box(&s.root, 4, qtm_key_max_level(3) - KEY_EXTRA);
    s.K = s.root.finest + KEY_EXTRA;
    s.level = malloc((n ? n : 1) * sizeof *s.level);
    s.safe = malloc((n ? n : 1) * sizeof *s.safe);
    double *nninf = malloc((n ? n : 1) * sizeof *nninf);
    s.pos = malloc((n ? n : 1) * 3 * sizeof *s.pos);
    s.m = qtm__mesh_new(3, 4, n, 0);
    qtm_status st = !s.level || !s.safe || !nninf || !s.pos || !s.m ? nomem(&s) : QTM_OK;
    int uniform_level = 0;
    if (st == QTM_OK)
        st = size_level(&s, &uniform_level);
    if (st == QTM_OK)
        st = distance_levels(&s, nninf); /* stage 2 */
    free(nninf);
    if (st == QTM_OK)
        st = empty_block_levels(&s);
    if (st == QTM_OK && qtm__progress(ctx, "refine", 0.1))
        st = qtm__fail(ctx, QTM_ERR_CANCELLED, "cancelled");
    if (st == QTM_OK && qtm_tree_init(&s.tree, 3, s.root.finest))
        st = nomem(&s);
    if (st == QTM_OK) {
        /* stages 3-4: each point's box a leaf amid 26 of its size, strongly balanced
         * (faces, edges and corners), which the face rules of theorem9_leaf.c need */
        size_t bad = 0;
        for (;;) {
            rc = qtm_refine_points(&s.tree, n, s.pos, s.root.finest, s.level, 1, 2, uniform_level, &bad);
            if (rc)
                break;
            long moved = warp_conflicts(&s); /* then again with the moved points */
            if (moved == 0)
                break;
            if (moved < 0) {
                rc = moved == -1 ? -1 : -3;
                break;
            }
        }
        if (rc == -1)
            st = nomem(&s);
        else if (rc == -3)
            st = qtm__fail(ctx, QTM_ERR_INTERNAL, "internal error: two warps meet at their guaranteed levels");
        else if (rc == -2)
            st = qtm__fail(ctx, QTM_ERR_INPUT,
                           "point %zu (%.17g, %.17g, %.17g) needs boxes finer than double precision allows at this "
                           "coordinate magnitude",
                           bad + 1, pts[3 * bad], pts[3 * bad + 1], pts[3 * bad + 2]);
    }
    if (st == QTM_OK) {
        s.leaves = qtm_tree_num_leaves(&s.tree);
        /* a leaf has at least 12 tetrahedra and about one new vertex */
        if (opt->max_vertices && s.leaves > opt->max_vertices)
            st = qtm__fail_vertex_limit(ctx, "the mesh needs more than %zu vertices (max_vertices): %zu octree leaves",
                                        opt->max_vertices, s.leaves);
        else if (s.leaves > (size_t)UINT32_MAX / 64)
            st = qtm__fail(ctx, QTM_ERR_LIMIT, "the octree has %zu leaves: too many tetrahedra for 32-bit indices",
                           s.leaves);
    }
    if (st == QTM_OK) {
        memcpy(s.m->coords, pts, 3 * n * sizeof *pts); /* vertices 0..n-1: the input, bit-exact */
        s.m->nv = n;
        if (qtm_kmap_rehash(&s.vmap, 64) || (!corners_only && qtm__mesh_reserve_elements(s.m, 12 * s.leaves)))
            st = nomem(&s);
    }
    if (st == QTM_OK)
        st = warp(&s); /* stage 5 */
    if (st == QTM_OK && qtm__progress(ctx, "tetrahedra", 0.0))
        st = qtm__fail(ctx, QTM_ERR_CANCELLED, "cancelled");
    if (st == QTM_OK) {
        s.st = QTM_OK;
        qtm_tree_walk_leaves(&s.tree, mesh_leaf, &s); /* stage 6 */
        st = s.st;
    }
    qtm_kmap_free(&s.vmap);
    qtm_tree_free(&s.tree);
    free(s.level);
    free(s.safe);
    free(s.pos);
    if (st != QTM_OK) {
        qtm_mesh_free(s.m);
        return st;
    }
    s.m->n_input = n; /* qtm_generate stamps what was made (generated, guarantee, domain) */
    *out = s.m;
    return QTM_OK;
}

qtm_status qtm_mesh_theorem9(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, qtm_mesh **out)
{
    return run(ctx, n, pts, opt, 0, out);
}

qtm_status qtm_theorem10_points(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, qtm_mesh **out)
{
    return run(ctx, n, pts, opt, 1, out);
}
