/* The point-set pipeline, read top to bottom as the paper builds a mesh:
 *   root box -> required levels -> refine to a fixpoint -> balance -> warp -> emit
 *   -> check -> reduce -> check.
 * The stages that are the same for every theorem are here; what differs (separation
 * constants, block shape, warp, elements) is the construction's (construction.h). */
#include "mesh_pipeline.h"
#include "construct/point_levels.h"
#include "improve/acute_reduce.h"
#include "improve/coarsen.h"
#include "improve/nonobtuse_reduce.h"
#include <stdlib.h>
#include <string.h>

const qtm_construction *qtm_construction_for(qtm_guarantee g)
{
    switch (g) {
    case QTM_GUARANTEE_ASPECT: return &qtm_theorem1;
    case QTM_GUARANTEE_NONOBTUSE: return &qtm_theorem2;
    case QTM_GUARANTEE_ACUTE: return &qtm_theorem4;
    }
    return NULL;
}

/* Root box (paper Sec. 2): a power-of-two square well away from the points, with the
 * smallest box the construction's vertices can still place exactly. */
static qtm_status root_box(qtm_point_mesh *pm, const qtm_construction *c)
{
    if (qtm_root_init_2d(pm->ctx, &pm->root, pm->n, pm->pts) != QTM_OK)
        return QTM_ERR_INPUT;
    if (c->min_box_ulps_log2 > 0)
        qtm_root_set_min_box(&pm->root, c->min_box_ulps_log2, qtm_key_max_level(2));
    return QTM_OK;
}

/* Balance: the fixpoint closes the tree every round; closing once more under the
 * construction's rule costs nothing when it is closed and makes the stage explicit. */
static qtm_status balance(qtm_point_mesh *pm, const qtm_construction *c)
{
    return qtm_tree_close(&pm->tree, c->balance) ? qtm_pm_nomem(pm) : QTM_OK;
}

/* Check: the guarantee of every element was checked as it was made (emit) and as it
 * was changed (reduce); here what the callers rely on: the first n vertices are the
 * points, bit-exact, and every element names existing vertices. */
static qtm_status check(const qtm_point_mesh *pm, const qtm_mesh *m)
{
    if (m->nv < pm->n || memcmp(m->coords, pm->pts, 2 * pm->n * sizeof *pm->pts) != 0)
        return qtm__fail(pm->ctx, QTM_ERR_INTERNAL, "internal error: the mesh does not start with the input points");
    for (size_t k = 0; k < 3 * m->ne; k++)
        if (m->elems[k] >= m->nv)
            return qtm__fail(pm->ctx, QTM_ERR_INTERNAL, "internal error: triangle %zu names vertex %u of %zu",
                             k / 3 + 1, m->elems[k], m->nv);
    return QTM_OK;
}

static qtm_status cancelled(const qtm_point_mesh *pm, const char *stage, double fraction)
{
    return qtm__progress(pm->ctx, stage, fraction) ? qtm__fail(pm->ctx, QTM_ERR_CANCELLED, "cancelled") : QTM_OK;
}

static void release(qtm_point_mesh *pm, const qtm_construction *c, void *self)
{
    if (self && c->release)
        c->release(self);
    free(self);
    if (pm->tree.d)
        qtm_tree_free(&pm->tree);
    free(pm->scaled);
    free(pm->nn2);
    free(pm->nni);
    free(pm->pos);
    free(pm->level);
}

qtm_status qtm_construct_points(qtm_context *ctx, const qtm_construction *c, size_t n, const double *pts,
                                const qtm_options *opt, qtm_mesh **out)
{
    *out = NULL;
    if (n < 2)
        return qtm__fail(ctx, QTM_ERR_INPUT, "at least two distinct points are needed (got %zu)", n);
    if (n >= UINT32_MAX / 4)
        return qtm__fail(ctx, QTM_ERR_LIMIT, "too many points (%zu)", n);
    qtm_point_mesh pm;
    memset(&pm, 0, sizeof pm);
    pm.c = c;
    pm.ctx = ctx;
    pm.opt = opt;
    pm.n = n;
    pm.pts = pts;
    void *self = calloc(1, c->self_size);
    if (!self)
        return qtm_pm_nomem(&pm);
    qtm_status st = root_box(&pm, c);
    if (st == QTM_OK)
        st = c->init(self, &pm);
    if (st == QTM_OK)
        st = qtm_pm_nearest(&pm, c->norm);
    if (st == QTM_OK)
        st = c->required_levels(self, &pm);
    if (st == QTM_OK)
        st = cancelled(&pm, "refine", 0.2);
    if (st == QTM_OK)
        st = c->refine(self, &pm);
    if (st == QTM_OK)
        st = balance(&pm, c);
    if (st == QTM_OK)
        st = cancelled(&pm, "triangulate", 0.4);
    if (st == QTM_OK && !(pm.m = qtm__mesh_new(2, 3, 0, 0)))
        st = qtm_pm_nomem(&pm);
    if (st == QTM_OK)
        st = c->warp(self, &pm);
    if (st == QTM_OK)
        st = c->emit(self, &pm);
    if (st == QTM_OK)
        st = check(&pm, pm.m);
    release(&pm, c, self);
    if (st != QTM_OK) {
        qtm_mesh_free(pm.m);
        return st;
    }
    pm.m->n_input = n;
    *out = pm.m;
    return QTM_OK;
}

/* Reduce (src/improve): fewer triangles under the construction's own bound. */
static qtm_status reduce(qtm_context *ctx, const qtm_construction *c, const qtm_options *opt, qtm_mesh *m)
{
    qtm_status st = QTM_OK;
    if (c->reducer == QTM_REDUCE_ACUTE) { /* its own moves: removal alone cannot */
        qtm_acute_reduce_params ap;
        qtm_acute_reduce_params_for(opt, &ap);
        st = qtm_acute_reduce(ctx, m, &ap, NULL);
    } else {
        qtm_coarsen_params cp;
        if (qtm_coarsen_params_for(opt, &cp) != 0)
            return QTM_OK; /* nothing to reduce under these options */
        st = qtm_coarsen(ctx, m, &cp, NULL);
        if (st == QTM_OK && cp.nonobtuse) /* Theorem 2: moves with free points (docs/nonobtuse.md) */
            st = qtm_nonobtuse_reduce(ctx, m, &cp, NULL);
    }
    if (st == QTM_OK)
        m->reduced = 1;
    return st;
}

qtm_status qtm_mesh_points(qtm_context *ctx, const qtm_construction *c, size_t n, const double *pts,
                           const qtm_options *opt, qtm_mesh **out)
{
    qtm_mesh *m = NULL;
    qtm_status st = qtm_construct_points(ctx, c, n, pts, opt, &m);
    if (st == QTM_OK && opt->coarsen)
        st = reduce(ctx, c, opt, m);
    if (st == QTM_OK && opt->coarsen) {
        qtm_point_mesh pm = {.ctx = ctx, .n = n, .pts = pts};
        st = check(&pm, m);
    }
    if (st != QTM_OK) {
        qtm_mesh_free(m);
        m = NULL;
    }
    *out = m;
    return st;
}
