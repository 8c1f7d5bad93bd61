/* The one rule that turns distances into tree levels for the point constructions: the
 * nearest-neighbour distances (stage "required levels"), the coarsest level whose boxes
 * are separated by a construction's constant, and max_size as a level. Each
 * construction passes its own constants (the ones its proof needs). */
#ifndef QTM_POINT_LEVELS_H
#define QTM_POINT_LEVELS_H

#include "construction.h"

/* Allocates and fills pm->scaled, nn2, nni (in `norm`), pos and level (zeroed).
 * Returns QTM_OK or QTM_ERR_NOMEM (with the message). */
qtm_status qtm_pm_nearest(qtm_point_mesh *pm, qtm_nn_norm norm);
/* Is a box of level L separated: sep2 * l^2 < nn2 (l the box side in scaled units,
 * strictly, with a relative margin of 1e-9 against rounding)? */
int qtm_pm_separated(const qtm_point_mesh *pm, int L, double nn2, double sep2);
/* The coarsest level <= root.finest that is separated (root.finest if none is). */
int qtm_pm_required_level(const qtm_point_mesh *pm, double nn2, double sep2);
/* max_size as the level all of whose boxes must be nodes: the first level whose boxes'
 * elements have edges below max_size, when every edge is shorter than `edge_factor`
 * box sides. Refused with QTM_ERR_LIMIT beyond level_limit, or (check_vertex_limit)
 * when that level alone has more boxes than opt->max_vertices. *L = 0 when max_size is
 * off. */
qtm_status qtm_pm_max_size_level(const qtm_point_mesh *pm, double edge_factor, int level_limit,
                                 int check_vertex_limit, int *L);
/* The refinement fixpoint's return code (point_refine.h; -3: two constructions that
 * are provably separated overlap) as a status with its message. */
qtm_status qtm_pm_refine_status(const qtm_point_mesh *pm, int rc, size_t bad);
/* The out-of-memory failure of the point constructions. */
qtm_status qtm_pm_nomem(const qtm_point_mesh *pm);

#endif
