/* Theorem 10: the Delaunay tetrahedralization of the warped octree's corners. */
#include "theorem10.h"
#include "../geom/nearest.h"
#include "delaunay_qhull.h"
#include "theorem9_mesher.h"
#include <math.h>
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
    if (st == QTM_OK) {
        double lo[3], hi[3], vol6 = 0;
        for (int a = 0; a < 3; a++)
            lo[a] = hi[a] = m->coords[a];
        for (size_t i = 0; i < m->nv; i++)
            for (int a = 0; a < 3; a++) {
                double v = m->coords[3 * i + (size_t)a];
                lo[a] = v < lo[a] ? v : lo[a], hi[a] = v > hi[a] ? v : hi[a];
            }
        for (size_t t = 0; t < nt; t++) {
            const double *p0 = m->coords + 3 * (size_t)tets[4 * t], *p1 = m->coords + 3 * (size_t)tets[4 * t + 1];
            const double *p2 = m->coords + 3 * (size_t)tets[4 * t + 2], *p3 = m->coords + 3 * (size_t)tets[4 * t + 3];
            double u[3], v[3], w[3];
            for (int a = 0; a < 3; a++)
                u[a] = p1[a] - p0[a], v[a] = p2[a] - p0[a], w[a] = p3[a] - p0[a];
            vol6 += u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                    u[2] * (v[0] * w[1] - v[1] * w[0]);
        }
        double box6 = 6 * (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
        if (!(fabs(vol6 - box6) <= 1e-9 * box6))
            st = qtm__fail(ctx, QTM_ERR_INTERNAL,
                           "internal error: the Delaunay tetrahedra of the %zu octree corners fill %.17g of the "
                           "root box's %.17g (%zu flat ones dropped)",
                           m->nv, vol6 / 6, box6 / 6, nflat);
    }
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
