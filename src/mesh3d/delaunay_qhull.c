/* Delaunay tetrahedra through libqhull_r (see delaunay_qhull.h). */
#include "delaunay_qhull.h"
#include "../geom/predicates.h"
#include <libqhull_r/qhull_ra.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

qtm_status qtm__delaunay3(qtm_context *ctx, size_t n, const double *pts, const double *scale2, uint32_t **tets,
                          size_t *nt, size_t *nflat)
{
    *tets = NULL;
    *nt = 0;
    *nflat = 0;
    if (n < 4)
        return qtm__fail(ctx, QTM_ERR_INPUT, "a Delaunay tetrahedralization needs at least 4 points, not %zu", n);
    if (n > (size_t)INT32_MAX)
        return qtm__fail(ctx, QTM_ERR_LIMIT, "too many points for qhull (%zu)", n);
    /* qhull's messages go to a memory stream, never to the user's stderr */
    char *errbuf = NULL;
    size_t errlen = 0;
    FILE *err = open_memstream(&errbuf, &errlen);
    if (!err)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    /* The lower hull of the points lifted to (x, y, z, |p - c|^2 + eps_i): with eps = 0
     * the Delaunay tetrahedralization, whose cospherical cells qhull can only split with
     * flat tetrahedra that glue two different diagonals of a shared square. A tiny
     * pseudo-random eps_i (1e-2 of the squared distance to the point's nearest
     * neighbour given in scale[i], deterministic) makes the lifting generic, so the lower
     * hull is simplicial and its cells are never flat: a regular triangulation that is
     * a Delaunay triangulation of the points (every empty-sphere test that is not an
     * exact tie keeps its sign; the ties are broken consistently). */
    coordT *copy = malloc(4 * n * sizeof *copy);
    if (!copy) {
        fclose(err);
        free(errbuf);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    }
    double lo[3], hi[3];
    for (int a = 0; a < 3; a++)
        lo[a] = hi[a] = pts[a];
    for (size_t i = 0; i < n; i++)
        for (int a = 0; a < 3; a++) {
            double v = pts[3 * i + (size_t)a];
            lo[a] = v < lo[a] ? v : lo[a], hi[a] = v > hi[a] ? v : hi[a];
        }
    uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (size_t i = 0; i < n; i++) {
        double r2 = 0;
        for (int a = 0; a < 3; a++) {
            double v = pts[3 * i + (size_t)a] - 0.5 * (lo[a] + hi[a]);
            copy[4 * i + (size_t)a] = v;
            r2 += v * v;
        }
        h ^= h >> 33, h *= 0xff51afd7ed558ccdULL, h ^= h >> 33; /* splitmix-like, deterministic */
        double u = (double)(h >> 11) * 0x1p-53;
        copy[4 * i + 3] = r2 + 1e-2 * scale2[i] * u;
    }
    qhT qh_qh, *qh = &qh_qh;
    qh_zero(qh, err);
    char cmd[] = "qhull Qt";
    int code = qh_new_qhull(qh, 4, (int)n, copy, False, cmd, NULL, err);
    qtm_status st = QTM_OK;
    size_t cap = 0, count = 0, flat = 0;
    uint32_t *out = NULL;
    if (code) {
        fflush(err);
        st = qtm__fail(ctx, code == qh_ERRmem ? QTM_ERR_NOMEM : QTM_ERR_INPUT,
                       "qhull could not triangulate the points (code %d): %.300s", code, errbuf ? errbuf : "");
    } else {
        facetT *facet;
        FORALLfacets {
            if (facet->normal[3] >= 0)
                continue; /* the upper hull */
            if (count == cap) {
                size_t nc = cap ? 2 * cap : 7 * n + 64;
                uint32_t *g = realloc(out, 4 * nc * sizeof *g);
                if (!g) {
                    st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
                    break;
                }
                out = g, cap = nc;
            }
            uint32_t *t = out + 4 * count;
            int k = 0;
            vertexT *vertex, **vertexp;
            FOREACHvertex_(facet->vertices) {
                if (k < 4)
                    t[k] = (uint32_t)qh_pointid(qh, vertex->point);
                k++;
            }
            if (k != 4) {
                st = qtm__fail(ctx, QTM_ERR_INTERNAL, "internal error: qhull gave a Delaunay facet of %d vertices", k);
                break;
            }
            /* orientation decided exactly on the caller's coordinates */
            int o = qtm_pred_orient3d(pts + 3 * (size_t)t[0], pts + 3 * (size_t)t[1], pts + 3 * (size_t)t[2],
                                      pts + 3 * (size_t)t[3]);
            if (o == 0) {
                /* four coplanar points in one side of the bounding box: a cap on the hull
                 * (a nearly vertical lower facet); without it the hull side is covered by
                 * the faces below. Anywhere else a flat one would be needed: counted. */
                int cap_on_side = 0;
                for (int a = 0; a < 3 && !cap_on_side; a++)
                    for (int s = 0; s < 2 && !cap_on_side; s++) {
                        int on = 1;
                        for (int j = 0; j < 4; j++)
                            on &= pts[3 * (size_t)t[j] + (size_t)a] == (s ? hi[a] : lo[a]);
                        cap_on_side = on;
                    }
                flat += !cap_on_side;
                continue;
            }
            if (o < 0) {
                uint32_t x = t[2];
                t[2] = t[3];
                t[3] = x;
            }
            count++;
        }
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong, totlong;
    qh_memfreeshort(qh, &curlong, &totlong);
    fclose(err);
    free(errbuf);
    free(copy);
    if (st != QTM_OK) {
        free(out);
        return st;
    }
    *tets = out;
    *nt = count;
    *nflat = flat;
    return QTM_OK;
}
