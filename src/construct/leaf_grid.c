/* Leaf triangulation and vertex numbering on the box grid (Theorems 1 and 2).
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
#include "leaf_grid.h"
#include "point_levels.h"
#include "../tree/key_sort.h"
#include <stdlib.h>
#include <string.h>

const int qtm_grid_pos_xy[9][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}, {1, 1}};

qtm_status qtm_grid_init(qtm_leaf_grid *g, qtm_point_mesh *pm, qtm_grid_rule rule, double warped_bound)
{
    g->pm = pm;
    g->warped_bound = warped_bound;
    const int right = rule == QTM_GRID_RIGHT_PATTERNS;
    for (int mask = 0; mask < 16; mask++) {
        double v[QTM_POLY_MAX][2];
        int map[QTM_POLY_MAX], nv = 0;
        for (int p = 0; p < 8; p++) {
            if ((p & 1) && !(mask & (1 << (p >> 1))))
                continue;
            v[nv][0] = qtm_grid_pos_xy[p][0] / 2.0;
            v[nv][1] = qtm_grid_pos_xy[p][1] / 2.0;
            map[nv++] = p;
        }
        map[nv] = QTM_POS_CENTRE;
        const double c[2] = {0.5, 0.5};
        int tri[QTM_POLY_MAX][3], centre;
        double worst;
        int nt;
        if (right && mask != 0) { /* isosceles right triangles only */
            worst = qtm_poly_fan(nv, (const double(*)[2])v, c, tri);
            nt = nv;
            centre = 1;
        } else {
            nt = qtm_poly_best(nv, (const double(*)[2])v, c, tri, &centre, &worst);
        }
        if (nt == 0 || worst > (right ? 2.0 : 2.5) + 1e-12)
            return qtm__fail(pm->ctx, QTM_ERR_INTERNAL, "internal error: no box pattern for mask %d", mask);
        g->pat[mask].ntri = nt;
        g->pat[mask].centre = centre;
        for (int t = 0; t < nt; t++)
            for (int e = 0; e < 3; e++)
                g->pat[mask].tri[t][e] = map[tri[t][e]];
    }
    return QTM_OK;
}

qtm_status qtm_grid_set_levels(qtm_leaf_grid *g)
{
    qtm_point_mesh *pm = g->pm;
    g->F = pm->size_depth; /* leaves the user's size field made */
    for (size_t i = 0; i < pm->n; i++)
        g->F = pm->level[i] > g->F ? pm->level[i] : g->F;
    for (int L = g->F; L < pm->tree.nlevels; L++)
        if (pm->tree.n[L])
            return qtm__fail(pm->ctx, QTM_ERR_INTERNAL, "internal error: split below the finest point level");
    g->G = g->F + 1;
    return QTM_OK;
}

/* The anchor plus dilated offsets of 0, 1/2 or 1 box side per axis. */
qtm_key qtm_grid_position_key(const qtm_leaf_grid *g, int L, qtm_key b, int p)
{
    int e = g->G - L; /* the leaf's side is 2^e vertex-grid units */
    qtm_key k = b << (2 * e);
    int px = qtm_grid_pos_xy[p][0], py = qtm_grid_pos_xy[p][1];
    if (px)
        k = qtm_key2_add_x(k, qtm_key2_xunit(e - 2 + px));
    if (py)
        k = qtm_key2_add_y(k, qtm_key2_xunit(e - 2 + py) << 1);
    return k;
}

qtm_key qtm_grid_cell_key(const qtm_leaf_grid *g, int L, int64_t cx, int64_t cy)
{
    uint64_t X[2] = {(uint64_t)cx << (g->G - L), (uint64_t)cy << (g->G - L)};
    return qtm_key_encode(2, X);
}

int qtm_grid_vertex(qtm_leaf_grid *g, qtm_key k, uint32_t *out)
{
    size_t h = g->vcur;
    ptrdiff_t vi = qtm_keylist_find_fwd(&g->V, &h, k, 0);
    if (vi < 0)
        return -1;
    *out = (uint32_t)(g->pm->n + (size_t)vi);
    return 0;
}

/* Walk 1: split masks, exact triangle count, and the owned vertex keys in order. */
typedef struct counter {
    qtm_leaf_grid *g;
    size_t tris, centres;
    qtm_keylist bnd; /* vertices on the root's top and right sides */
    int fail;
} counter;

static int count_leaf(void *user, qtm_walk *w, int L, qtm_key b)
{
    counter *c = user;
    qtm_leaf_grid *g = c->g;
    int mask = qtm_walk_split_sides2(w, L, b);
    g->mask[g->nleaves++] = (uint8_t)mask;
    qtm_key anchor = qtm_grid_position_key(g, L, b, 0);
    size_t own_tris;
    int anchor_used;
    if (g->own_count && g->own_count(g->owner, L, anchor, &own_tris, &anchor_used)) {
        if (mask != 0)
            return c->fail = 2; /* the construction's cells have unsplit sides */
        c->tris += own_tris;
        if (anchor_used && qtm_keylist_push(&g->V, anchor))
            return c->fail = 1;
        return 0;
    }
    const qtm_grid_pattern *pt = &g->pat[mask];
    c->tris += (size_t)pt->ntri;
    c->centres += (size_t)pt->centre;
    if (qtm_keylist_find_fwd(&g->W, &g->wcur, anchor, 1) < 0 && qtm_keylist_push(&g->V, anchor))
        return c->fail = 1;
    if ((mask & 1) && qtm_keylist_push(&g->V, qtm_grid_position_key(g, L, b, 1)))
        return c->fail = 1;
    if ((mask & 8) && qtm_keylist_push(&g->V, qtm_grid_position_key(g, L, b, 7)))
        return c->fail = 1;
    uint64_t x[2], last = (1ULL << L) - 1;
    qtm_key_decode(2, b, x);
    if (x[0] == last && qtm_keylist_push(&c->bnd, qtm_grid_position_key(g, L, b, 2)))
        return c->fail = 1;
    if (x[1] == last && qtm_keylist_push(&c->bnd, qtm_grid_position_key(g, L, b, 6)))
        return c->fail = 1;
    if (x[0] == last && x[1] == last && qtm_keylist_push(&c->bnd, qtm_grid_position_key(g, L, b, 4)))
        return c->fail = 1;
    return 0;
}

/* Vertex id of box position p (a key >= the current leaf's anchor). */
static int vertex_id(qtm_leaf_grid *g, int L, qtm_key b, int p, uint32_t *out)
{
    qtm_key k = qtm_grid_position_key(g, L, b, p);
    if (!(p & 1) && g->wcur < g->W.n && g->W.k[g->wcur] <= k) { /* a warped corner can only be ahead */
        size_t h = g->wcur;
        ptrdiff_t wi = qtm_keylist_find_fwd(&g->W, &h, k, 0);
        if (wi >= 0) {
            *out = g->wpt[wi];
            return 0;
        }
    }
    return qtm_grid_vertex(g, k, out);
}

static int new_centre(qtm_leaf_grid *g, int L, qtm_key b, uint32_t *out)
{
    qtm_mesh *m = g->pm->m;
    if (qtm__mesh_reserve_vertices(m, m->nv + 1))
        return -1;
    uint64_t X[2];
    qtm_key_decode(2, qtm_grid_position_key(g, L, b, QTM_POS_CENTRE), X);
    m->coords[2 * m->nv] = qtm_root_coord(&g->pm->root, 0, g->G, X[0]);
    m->coords[2 * m->nv + 1] = qtm_root_coord(&g->pm->root, 1, g->G, X[1]);
    *out = (uint32_t)m->nv++;
    return 0;
}

static qtm_status triangulate_leaf(qtm_leaf_grid *g, int L, qtm_key b, int mask)
{
    qtm_point_mesh *pm = g->pm;
    /* move the cursors to this leaf's anchor */
    qtm_key anchor = qtm_grid_position_key(g, L, b, 0);
    qtm_keylist_find_fwd(&g->V, &g->vcur, anchor, 1);
    qtm_keylist_find_fwd(&g->W, &g->wcur, anchor, 1);
    if (g->own_emit) {
        int owned = 0;
        qtm_status st = g->own_emit(g->owner, L, b, anchor, &owned);
        if (st != QTM_OK || owned)
            return st;
    }
    uint32_t vid[9];
    int warped = 0;
    for (int p = 0; p < 8; p++) {
        if ((p & 1) && !(mask & (1 << (p >> 1))))
            continue;
        if (vertex_id(g, L, b, p, &vid[p]))
            return qtm__fail(pm->ctx, QTM_ERR_INTERNAL, "internal error: missing grid vertex at level %d", L);
        if (!(p & 1) && vid[p] < pm->n)
            warped = 1;
    }
    if (!warped) {
        const qtm_grid_pattern *pt = &g->pat[mask];
        if (pt->centre && new_centre(g, L, b, &vid[QTM_POS_CENTRE]))
            return qtm_pm_nomem(pm);
        for (int t = 0; t < pt->ntri; t++) {
            if (qtm__mesh_add_triangle(pm->m, vid[pt->tri[t][0]], vid[pt->tri[t][1]], vid[pt->tri[t][2]]))
                return qtm_pm_nomem(pm);
        }
        return QTM_OK;
    }
    /* A box with a warped corner: triangulate its actual polygon in box units. */
    uint64_t x[2];
    qtm_key_decode(2, b, x);
    double l = qtm_root_box_side(&pm->root, L);
    double x0 = qtm_root_coord(&pm->root, 0, L, x[0]), y0 = qtm_root_coord(&pm->root, 1, L, x[1]);
    double v[QTM_POLY_MAX][2];
    int map[QTM_POLY_MAX], nv = 0;
    for (int p = 0; p < 8; p++) {
        if ((p & 1) && !(mask & (1 << (p >> 1))))
            continue;
        if (!(p & 1) && vid[p] < pm->n) {
            v[nv][0] = (pm->pts[2 * vid[p]] - x0) / l;
            v[nv][1] = (pm->pts[2 * vid[p] + 1] - y0) / l;
        } else {
            v[nv][0] = qtm_grid_pos_xy[p][0] / 2.0;
            v[nv][1] = qtm_grid_pos_xy[p][1] / 2.0;
        }
        map[nv++] = p;
    }
    map[nv] = QTM_POS_CENTRE;
    const double c[2] = {0.5, 0.5};
    int tri[QTM_POLY_MAX][3], centre;
    double worst;
    int nt = qtm_poly_best(nv, (const double(*)[2])v, c, tri, &centre, &worst);
    if (nt == 0 || !(worst <= g->warped_bound))
        return qtm__fail(pm->ctx, QTM_ERR_INTERNAL,
                         "internal error: warped box at level %d has aspect ratio %.6g > %g", L, worst,
                         g->warped_bound);
    if (centre && new_centre(g, L, b, &vid[QTM_POS_CENTRE]))
        return qtm_pm_nomem(pm);
    for (int t = 0; t < nt; t++)
        if (qtm__mesh_add_triangle(pm->m, vid[map[tri[t][0]]], vid[map[tri[t][1]]], vid[map[tri[t][2]]]))
            return qtm_pm_nomem(pm);
    return QTM_OK;
}

typedef struct tri_walk {
    qtm_leaf_grid *g;
    qtm_status st;
    size_t done;
} tri_walk;

static int tri_leaf(void *user, qtm_walk *w, int L, qtm_key b)
{
    (void)w;
    tri_walk *tw = user;
    qtm_leaf_grid *g = tw->g;
    tw->st = triangulate_leaf(g, L, b, g->mask[tw->done]);
    if (tw->st != QTM_OK)
        return 1;
    tw->done++;
    if (qtm__tick(g->pm->ctx, "triangulate", 0.5 + 0.5 * (double)tw->done / (double)g->nleaves)) {
        tw->st = qtm__fail(g->pm->ctx, QTM_ERR_CANCELLED, "cancelled");
        return 1;
    }
    return 0;
}

qtm_status qtm_grid_emit(qtm_leaf_grid *g)
{
    qtm_point_mesh *pm = g->pm;
    counter cnt;
    memset(&cnt, 0, sizeof cnt);
    cnt.g = g;
    g->mask = malloc(qtm_tree_num_leaves(&pm->tree));
    if (!g->mask)
        return qtm_pm_nomem(pm);
    g->wcur = 0;
    if (g->own_rewind)
        g->own_rewind(g->owner);
    qtm_tree_walk_leaves(&pm->tree, count_leaf, &cnt);
    if (cnt.fail) {
        qtm_keylist_free(&cnt.bnd);
        return cnt.fail == 2 ? qtm__fail(pm->ctx, QTM_ERR_INTERNAL, "internal error: a construction cell has a split side")
                             : qtm_pm_nomem(pm);
    }
    /* the root's top and right sides: their keys are larger than all others */
    qtm_key *tmp = malloc((cnt.bnd.n ? cnt.bnd.n : 1) * sizeof *tmp);
    int bad = tmp == NULL;
    if (!bad) {
        cnt.bnd.n = qtm_key_sort_unique(cnt.bnd.k, cnt.bnd.n, 2 * g->G + 2, tmp);
        for (size_t i = 0; i < cnt.bnd.n && !bad; i++)
            bad = qtm_keylist_push(&g->V, cnt.bnd.k[i]);
    }
    free(tmp);
    qtm_keylist_free(&cnt.bnd);
    if (bad)
        return qtm_pm_nomem(pm);
    for (size_t i = 1; i < g->V.n; i++)
        if (!(g->V.k[i - 1] < g->V.k[i]))
            return qtm__fail(pm->ctx, QTM_ERR_INTERNAL, "internal error: grid vertices out of order");
    /* Each of the <= 4n warped boxes has at most 8 triangles (a centre fan of 8 sides)
     * instead of >= 2, and at most one centre. */
    const size_t n = pm->n;
    size_t tmax = cnt.tris + 6 * 4 * n;
    size_t vmax = n + g->V.n + cnt.centres + 4 * n; /* (Theorem 2: 3 per point) */
    if (pm->opt->max_vertices && vmax - 4 * n > pm->opt->max_vertices)
        return qtm__fail_vertex_limit(pm->ctx, "the mesh needs %zu vertices, more than the vertex limit %zu",
                                      vmax - 4 * n, pm->opt->max_vertices);
    if (vmax >= UINT32_MAX - 1)
        return qtm__fail(pm->ctx, QTM_ERR_LIMIT, "the mesh would have more than 2^32 vertices");
    if (qtm__mesh_reserve_vertices(pm->m, vmax) || qtm__mesh_reserve_elements(pm->m, tmax))
        return qtm_pm_nomem(pm);
    memcpy(pm->m->coords, pm->pts, 2 * n * sizeof(double));
    double *c = pm->m->coords + 2 * n;
    for (size_t i = 0; i < g->V.n; i++) {
        uint64_t X[2];
        qtm_key_decode(2, g->V.k[i], X);
        c[2 * i] = qtm_root_coord(&pm->root, 0, g->G, X[0]);
        c[2 * i + 1] = qtm_root_coord(&pm->root, 1, g->G, X[1]);
    }
    pm->m->nv = n + g->V.n;
    if (qtm__progress(pm->ctx, "triangulate", 0.5))
        return qtm__fail(pm->ctx, QTM_ERR_CANCELLED, "cancelled");
    g->vcur = g->wcur = 0;
    if (g->own_rewind)
        g->own_rewind(g->owner);
    tri_walk tw = {g, QTM_OK, 0};
    qtm_tree_walk_leaves(&pm->tree, tri_leaf, &tw);
    return tw.st;
}

void qtm_grid_free(qtm_leaf_grid *g)
{
    qtm_keylist_free(&g->V);
    qtm_keylist_free(&g->W);
    free(g->wpt);
    free(g->mask);
}
