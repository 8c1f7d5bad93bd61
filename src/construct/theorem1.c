/* Theorem 1 (paper Sec. 2): aspect ratio <= 4. Required level from C1/C2, the 3x3
 * block of equal leaves around each point's box (C3) by the refinement fixpoint, the
 * corner of each point's box nearest the point warped to the point, every leaf
 * triangulated on the box grid (leaf_grid.c). */
#include "construction.h"
#include "leaf_grid.h"
#include "point_levels.h"
#include "../tree/point_refine.h"
#include "../tree/size_split.h"
#include <math.h>
#include <stdlib.h>

#define THEOREM1_ASPECT_BOUND 4.0
/* C1/C2: the leaf of a point must have side l with nn > 2 sqrt(2) l (strictly, with a
 * relative margin against rounding), so no two points can ever share a box around
 * their warped corners. */
#define THEOREM1_SEPARATION2 8.0
/* max_size: every edge of a box's triangles is shorter than 2.2 box sides (the longest
 * is from a warped point to a far corner of a neighbouring box: < 1.5 sqrt(2)) */
#define THEOREM1_EDGE_FACTOR 2.2
#define THEOREM1_MAX_SIZE_LEVEL 21
/* Theorem 1's vertices are box corners, corners of the level below (hanging vertices,
 * pattern centres) and the input points themselves: all exact while the half box is at
 * least an ulp, so its boxes may go down to 4 ulps (docs/theorem1.md, "precision"). */
#define THEOREM1_MIN_BOX_ULPS_LOG2 2

static qtm_status t1_init(void *self, qtm_point_mesh *pm)
{
    return qtm_grid_init(self, pm, QTM_GRID_BEST_PATTERNS, THEOREM1_ASPECT_BOUND);
}

static qtm_status t1_required_levels(void *self, qtm_point_mesh *pm)
{
    (void)self;
    qtm_status st = qtm_pm_max_size_level(pm, THEOREM1_EDGE_FACTOR, THEOREM1_MAX_SIZE_LEVEL, 1, &pm->uniform_level);
    for (size_t i = 0; i < pm->n && st == QTM_OK; i++) {
        pm->level[i] = qtm_pm_required_level(pm, pm->nn2[i], THEOREM1_SEPARATION2);
        if (!qtm_pm_separated(pm, pm->level[i], pm->nn2[i], THEOREM1_SEPARATION2)) {
            size_t j = pm->nni[i];
            st = qtm__fail(pm->ctx, QTM_ERR_INPUT,
                           "points %zu (%.17g, %.17g) and %zu (%.17g, %.17g) are too close for double "
                           "precision at this coordinate magnitude (distance %.3g)",
                           i + 1, pm->pts[2 * i], pm->pts[2 * i + 1], j + 1, pm->pts[2 * j], pm->pts[2 * j + 1],
                           ldexp(sqrt(pm->nn2[i]), pm->scale_exp));
        }
    }
    return st;
}

static qtm_status t1_refine(void *self, qtm_point_mesh *pm)
{
    if (qtm_tree_init(&pm->tree, 2, pm->root.finest))
        return qtm_pm_nomem(pm);
    size_t bad = 0;
    /* the user's size field: edges are shorter than 2.2 box sides (as for max_size) and
     * within one side of their box */
    qtm_size_split rule;
    qtm_size_split_init(&rule, pm->ctx, pm->opt, &pm->root, THEOREM1_EDGE_FACTOR, 1.0, pm->root.finest - 1);
    pm->size_rule = qtm__size_on(&rule.size) ? &rule : NULL;
    int rc = qtm_refine_points_radius_sized(&pm->tree, pm->n, pm->pos, pm->root.finest, pm->level, 1, 1,
                                            pm->uniform_level, pm->size_rule ? qtm_size_split_rule : NULL, &rule,
                                            &bad);
    qtm_status st = qtm_pm_refine_status(pm, rc, bad);
    pm->size_depth = rule.depth;
    pm->size_rule = NULL;
    return st == QTM_OK ? qtm_grid_set_levels(self) : st;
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
static qtm_status t1_warp(void *self, qtm_point_mesh *pm)
{
    qtm_leaf_grid *g = self;
    wentry *w = malloc(pm->n * sizeof *w);
    g->wpt = malloc(pm->n * sizeof *g->wpt);
    if (!w || !g->wpt) {
        free(w);
        return qtm_pm_nomem(pm);
    }
    const int fin = pm->root.finest;
    for (size_t i = 0; i < pm->n; i++) {
        int L = pm->level[i];
        uint64_t bx = pm->pos[2 * i] >> (fin - L), by = pm->pos[2 * i + 1] >> (fin - L);
        double l = qtm_root_box_side(&pm->root, L);
        double ux = (pm->pts[2 * i] - qtm_root_coord(&pm->root, 0, L, bx)) / l;
        double uy = (pm->pts[2 * i + 1] - qtm_root_coord(&pm->root, 1, L, by)) / l;
        uint64_t c[2] = {(bx + (ux >= 0.5 ? 1 : 0)) << (g->G - L), (by + (uy >= 0.5 ? 1 : 0)) << (g->G - L)};
        w[i].k = qtm_key_encode(2, c);
        w[i].i = (uint32_t)i;
    }
    qsort(w, pm->n, sizeof *w, cmp_wentry);
    qtm_status st = QTM_OK;
    for (size_t i = 0; i < pm->n && st == QTM_OK; i++) {
        if (i > 0 && w[i].k == w[i - 1].k)
            st = qtm__fail(pm->ctx, QTM_ERR_INTERNAL, "internal error: two points warp one corner");
        else if (qtm_keylist_push(&g->W, w[i].k))
            st = qtm_pm_nomem(pm);
        g->wpt[i] = w[i].i;
    }
    free(w);
    return st;
}

static qtm_status t1_emit(void *self, qtm_point_mesh *pm)
{
    (void)pm;
    return qtm_grid_emit(self);
}

static void t1_release(void *self) { qtm_grid_free(self); }

const qtm_construction qtm_theorem1 = {
    .name = "theorem1",
    .min_box_ulps_log2 = THEOREM1_MIN_BOX_ULPS_LOG2,
    .norm = QTM_NN_EUCLIDEAN,
    .balance = 1,
    .reducer = QTM_REDUCE_COARSEN,
    .self_size = sizeof(qtm_leaf_grid),
    .init = t1_init,
    .required_levels = t1_required_levels,
    .refine = t1_refine,
    .warp = t1_warp,
    .emit = t1_emit,
    .release = t1_release,
};
