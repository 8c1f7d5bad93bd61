/* Nearest neighbours, required levels and max_size levels for the point constructions
 * (one copy: the aspect and acute meshers each had their own). */
#include "point_levels.h"
#include "../tree/size_split.h"
#include "../geom/nearest.h"
#include <math.h>
#include <stdlib.h>

qtm_status qtm_pm_nomem(const qtm_point_mesh *pm)
{
    return qtm__fail(pm->ctx, QTM_ERR_NOMEM, "out of memory while meshing %zu points", pm->n);
}

qtm_status qtm_pm_nearest(qtm_point_mesh *pm, qtm_nn_norm norm)
{
    const size_t n = pm->n;
    pm->scaled = malloc(2 * n * sizeof *pm->scaled);
    pm->nn2 = malloc(n * sizeof *pm->nn2);
    pm->nni = malloc(n * sizeof *pm->nni);
    pm->pos = malloc(2 * n * sizeof *pm->pos);
    pm->level = calloc(n, sizeof *pm->level);
    if (!pm->scaled || !pm->nn2 || !pm->nni || !pm->pos || !pm->level)
        return qtm_pm_nomem(pm);
    frexp(pm->root.side, &pm->scale_exp);
    for (size_t i = 0; i < 2 * n; i++)
        pm->scaled[i] = ldexp(pm->pts[i], -pm->scale_exp);
    if ((norm == QTM_NN_MAX_NORM ? qtm_nearest_neighbours_max : qtm_nearest_neighbours)(2, n, pm->scaled, pm->nn2,
                                                                                         pm->nni))
        return qtm_pm_nomem(pm);
    for (size_t i = 0; i < n; i++)
        qtm_root_locate(&pm->root, pm->pts + 2 * i, pm->root.finest, pm->pos + 2 * i);
    return QTM_OK;
}

int qtm_pm_separated(const qtm_point_mesh *pm, int L, double nn2, double sep2)
{
    double l = ldexp(qtm_root_box_side(&pm->root, L), -pm->scale_exp);
    return sep2 * l * l * (1.0 + 1e-9) < nn2;
}

int qtm_pm_required_level(const qtm_point_mesh *pm, double nn2, double sep2)
{
    int L = 0;
    while (L < pm->root.finest && !qtm_pm_separated(pm, L, nn2, sep2))
        L++;
    return L;
}

qtm_status qtm_pm_max_size_level(const qtm_point_mesh *pm, double edge_factor, int level_limit,
                                 int check_vertex_limit, int *out)
{
    const double max_size = pm->opt->max_size;
    *out = 0;
    if (!(max_size > 0.0))
        return QTM_OK;
    int L = 0;
    while (L < pm->root.finest && edge_factor * qtm_root_box_side(&pm->root, L) > max_size)
        L++;
    if (edge_factor * qtm_root_box_side(&pm->root, L) > max_size || L > level_limit ||
        (check_vertex_limit && pm->opt->max_vertices && ((size_t)1 << (2 * L)) > pm->opt->max_vertices))
        return qtm__fail(pm->ctx, QTM_ERR_LIMIT,
                         "max_size %g needs boxes of level %d (%.3g wide): too many for the limits", max_size, L,
                         qtm_root_box_side(&pm->root, L));
    *out = L;
    return QTM_OK;
}

/* The refinement fixpoint's failures in the words of the point constructions. */
qtm_status qtm_pm_refine_status(const qtm_point_mesh *pm, int rc, size_t bad)
{
    if (rc == -1)
        return qtm_pm_nomem(pm);
    if (rc == -4) /* the size field's rule: its message is set */
        return pm->size_rule->st;
    if (rc == -3)
        return qtm__fail(pm->ctx, QTM_ERR_INTERNAL, "internal error: two separated constructions overlap");
    if (rc == -2)
        return qtm__fail(pm->ctx, QTM_ERR_INPUT,
                         "point %zu (%.17g, %.17g) needs boxes finer than double precision allows at "
                         "this coordinate magnitude",
                         bad + 1, pm->pts[2 * bad], pm->pts[2 * bad + 1]);
    return QTM_OK;
}
