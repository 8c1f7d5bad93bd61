/* Theorem 10: the Delaunay tetrahedralization of the warped octree's corners. */
#include "theorem10.h"
#include "../geom/nearest.h"
#include "../geom/tet_quality.h"
#include "delaunay_qhull.h"
#include "theorem9_mesher.h"
#include <stdlib.h>

qtm_status qtm_mesh_theorem10(qtm_context *ctx, size_t n, const double *pts, const qtm_options *opt, qtm_mesh **out)
{
    *out = NULL;
    qtm_mesh *m = NULL;
    qtm_status st = qtm_theorem10_points(ctx, n, pts, opt, &m);
    if (st != QTM_OK)
        return st;
    uint32_t *tets = NULL;
    size_t nt = 0, nflat = 0;
    double *nn2 = malloc(m->nv * sizeof *nn2);
    if (!nn2 || qtm_nearest_neighbours(3, m->nv, m->coords, nn2, NULL))
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    if (st == QTM_OK)
        st = qtm__delaunay3(ctx, m->nv, m->coords, nn2, &tets, &nt, &nflat);
    free(nn2);
    if (st == QTM_OK && nflat)
        st = qtm__fail(ctx, QTM_ERR_INTERNAL,
                       "internal error: qhull's Delaunay tetrahedralization of the %zu octree corners has %zu flat "
                       "tetrahedra", m->nv, nflat);
    /* the tetrahedra must fill the root box (the tests check conformity and the empty
     * spheres) */
    double lo[3], hi[3], vol, box;
    if (st == QTM_OK && !qtm_tets_fill_bbox(m->coords, m->nv, tets, nt, lo, hi, &vol, &box))
        st = qtm__fail(ctx, QTM_ERR_INTERNAL,
                       "internal error: the Delaunay tetrahedra of the %zu octree corners fill %.17g of the root "
                       "box's %.17g",
                       m->nv, vol, box);
    if (st != QTM_OK) {
        free(tets);
        qtm_mesh_free(m);
        return st;
    }
    free(m->elems);
    m->elems = tets;
    m->ne = m->ne_cap = nt;
    *out = m;
    return QTM_OK;
}
