/* Theorem 2 (paper Sec. 3.1): no obtuse angles. Each point gets the Lemma 3
 * construction, coarse or grid-shifted (theorem2_cells.c), at a level where it meets no
 * other point's; the leaves it does not take are triangulated on the box grid with
 * isosceles right triangles only (leaf_grid.c). docs/theorem2.md. */
#include "theorem2.h"
#include "point_levels.h"
#include "theorem2_gadget.h"
#include "../tree/point_refine.h"
#include "../tree/size_split.h"
#include <math.h>
#include <stdlib.h>

/* The shifted construction with cell side h lies within 4h of its point in each axis,
 * the coarse one with cell side h within 1.5h, and a region within nn/2 of its point
 * keeps the regions of two points disjoint (max-norm nn; docs/theorem2.md). */
#define THEOREM2_SEPARATION2 64.0 /* nn_max > 8h: the shifted construction */
#define THEOREM2_COARSE_SEPARATION2 9.0 /* nn_max > 3h: the coarse construction */
/* The levels tried first, where two constructions may meet (then the points move down,
 * t2_refine): two coarse ones of points closer than 1.25h, or shifted ones closer than
 * 4h, always do. */
#define THEOREM2_COARSE_START2 1.5625
#define THEOREM2_SHIFT_START2 16.0
/* max_size: as Theorem 1 (the gadget's and the ring's edges are shorter) */
#define THEOREM2_EDGE_FACTOR 2.2
#define THEOREM2_MAX_SIZE_LEVEL 21

static void t2_rewind(void *owner) { ((theorem2 *)owner)->ccur = 0; }

static int t2_count(void *owner, int L, qtm_key anchor, size_t *tris, int *anchor_used)
{
    const claim *cl = qtm__t2_claim_of(owner, L, anchor);
    if (!cl)
        return 0;
    *tris = cl->role == CLAIM_GADGET ? QTM_NONOBTUSE_NTRIS : cl->role == CLAIM_RECT ? 3 : 0;
    *anchor_used = cl->anchor_used;
    return 1;
}

static qtm_status t2_emit_cell(void *owner, int L, qtm_key b, qtm_key anchor, int *owned)
{
    theorem2 *s = owner;
    const claim *cl = qtm__t2_claim_of(s, L, anchor);
    *owned = cl != NULL;
    if (!cl)
        return QTM_OK;
    return cl->role == CLAIM_GADGET ? qtm__t2_emit_gadget(s, cl) : cl->role == CLAIM_RECT ? qtm__t2_emit_rect(s, L, b, cl) : QTM_OK;
}

static qtm_status t2_init(void *self, qtm_point_mesh *pm)
{
    theorem2 *s = self;
    s->pm = pm;
    s->lean = pm->opt->coarsen; /* --raw: the construction of docs/theorem2.md */
    s->g.owner = s;
    s->g.own_rewind = t2_rewind;
    s->g.own_count = t2_count;
    s->g.own_emit = t2_emit_cell;
    return qtm_grid_init(&s->g, pm, QTM_GRID_RIGHT_PATTERNS, 4.0);
}

static qtm_status t2_required_levels(void *self, qtm_point_mesh *pm)
{
    theorem2 *s = self;
    const size_t n = pm->n;
    s->from = malloc(2 * n);
    s->safe = malloc(2 * n);
    if (!s->from || !s->safe)
        return qtm_pm_nomem(pm);
    qtm_status st = qtm_pm_max_size_level(pm, THEOREM2_EDGE_FACTOR, THEOREM2_MAX_SIZE_LEVEL, 1, &pm->uniform_level);
    for (size_t i = 0; i < n && st == QTM_OK; i++) {
        double nn2 = pm->nn2[i];
        pm->level[i] = qtm_pm_required_level(pm, nn2, THEOREM2_SEPARATION2);
        if (!qtm_pm_separated(pm, pm->level[i], nn2, THEOREM2_SEPARATION2)) {
            size_t j = pm->nni[i];
            st = qtm__fail(pm->ctx, QTM_ERR_INPUT,
                           "points %zu (%.17g, %.17g) and %zu (%.17g, %.17g) are too close for double "
                           "precision at this coordinate magnitude (distance %.3g)",
                           i + 1, pm->pts[2 * i], pm->pts[2 * i + 1], j + 1, pm->pts[2 * j], pm->pts[2 * j + 1],
                           ldexp(sqrt(nn2), pm->scale_exp));
            break;
        }
        /* the coarsest level with a construction (qtm__t2_place) */
        int64_t y[2], c[2];
        s->safe[2 * i] = (uint8_t)qtm_pm_required_level(pm, nn2, THEOREM2_COARSE_SEPARATION2);
        s->safe[2 * i + 1] = (uint8_t)pm->level[i]; /* levels <= 63 */
        s->from[2 * i] = s->lean ? (uint8_t)qtm_pm_required_level(pm, nn2, THEOREM2_COARSE_START2) : s->safe[2 * i];
        s->from[2 * i + 1] = s->lean ? (uint8_t)qtm_pm_required_level(pm, nn2, THEOREM2_SHIFT_START2) : s->safe[2 * i + 1];
        for (int L = s->from[2 * i]; L < s->from[2 * i + 1]; L++)
            if (qtm__t2_place(s, i, L, y, c) >= 0) {
                pm->level[i] = L;
                break;
            }
        if (pm->level[i] > s->from[2 * i + 1] && qtm__t2_place(s, i, s->from[2 * i + 1], y, c) >= 0)
            pm->level[i] = s->from[2 * i + 1];
    }
    return st;
}

/* The refinement fixpoint, then every point whose construction shares a cell with
 * another one of the same level (constructions of different levels cannot: the finer
 * one splits the coarser one's cells, which raises it) and is not yet at a level where
 * its kind is provably separated moves one level down, and the fixpoint is run again.
 * Levels only grow and stop at the separated levels, where no two constructions meet
 * (docs/theorem2.md), so this ends. Returns as qtm_refine_points_shaped; -3 when two
 * separated constructions meet (a bug). */
static int refine_separated(theorem2 *s, size_t *bad)
{
    qtm_point_mesh *pm = s->pm;
    uint8_t *hit = malloc(pm->n ? pm->n : 1);
    if (!hit)
        return -1;
    int rc;
    for (;;) {
        if (pm->size_rule)
            pm->size_rule->nsplits = 0;
        rc = qtm_refine_points_sized(&pm->tree, pm->n, pm->pos, pm->root.finest, pm->level, qtm__t2_block_shape, s,
                                     1, pm->uniform_level, pm->size_rule ? qtm_size_split_rule : NULL, pm->size_rule,
                                     bad);
        if (rc)
            break;
        long nhit = qtm__t2_find_overlaps(s, hit);
        if (nhit <= 0) {
            rc = (int)nhit;
            break;
        }
        size_t moved = 0;
        for (size_t i = 0; i < pm->n; i++) {
            if (!hit[i])
                continue;
            int64_t y[2], c[2];
            int L = pm->level[i], coarse = qtm__t2_place(s, i, L, y, c);
            if (L >= s->safe[2 * i + (coarse ? 0 : 1)])
                continue;
            do
                L++;
            while (L < s->safe[2 * i + 1] && qtm__t2_place(s, i, L, y, c) < 0);
            pm->level[i] = L;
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

static qtm_status t2_refine(void *self, qtm_point_mesh *pm)
{
    theorem2 *s = self;
    if (qtm_tree_init(&pm->tree, 2, pm->root.finest))
        return qtm_pm_nomem(pm);
    size_t bad = 0;
    /* the user's size field, as in Theorem 1 (the same edge factor) */
    qtm_size_split rule;
    qtm_size_split_init(&rule, pm->ctx, pm->opt, &pm->root, THEOREM2_EDGE_FACTOR, 1.0, pm->root.finest - 1);
    pm->size_rule = qtm__size_on(&rule.size) ? &rule : NULL;
    qtm_status st = qtm_pm_refine_status(pm, refine_separated(s, &bad), bad);
    pm->size_depth = rule.depth;
    pm->size_rule = NULL;
    return st == QTM_OK ? qtm_grid_set_levels(&s->g) : st;
}

static qtm_status t2_warp(void *self, qtm_point_mesh *pm)
{
    (void)pm;
    return qtm__t2_build_claims(self);
}

static qtm_status t2_emit(void *self, qtm_point_mesh *pm)
{
    (void)pm;
    return qtm_grid_emit(&((theorem2 *)self)->g);
}

static void t2_release(void *self)
{
    theorem2 *s = self;
    qtm_grid_free(&s->g);
    free(s->claims);
    free(s->from);
    free(s->safe);
}

const qtm_construction qtm_theorem2 = {
    .name = "theorem2",
    .min_box_ulps_log2 = 0,
    .norm = QTM_NN_MAX_NORM,
    .balance = 1,
    .reducer = QTM_REDUCE_COARSEN,
    .self_size = sizeof(theorem2),
    .init = t2_init,
    .required_levels = t2_required_levels,
    .refine = t2_refine,
    .warp = t2_warp,
    .emit = t2_emit,
    .release = t2_release,
};
