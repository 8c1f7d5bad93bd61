/* The 3D branch of qtm_generate (see generate3d.h). */
#include "generate3d.h"
#include "theorem10.h"
#include "theorem9_mesher.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct key3 {
    double x, y, z;
    uint32_t i;
} key3;

static int cmp3(const void *pa, const void *pb)
{
    const key3 *a = pa, *b = pb;
    if (a->x != b->x)
        return a->x < b->x ? -1 : 1;
    if (a->y != b->y)
        return a->y < b->y ? -1 : 1;
    if (a->z != b->z)
        return a->z < b->z ? -1 : 1;
    return a->i < b->i ? -1 : a->i > b->i;
}

qtm_status qtm__generate_3d(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, qtm_mesh **out)
{
    *out = NULL;
    if (in->nseg || in->nhole || in->nregion)
        return qtm__fail(ctx, QTM_ERR_UNSUPPORTED, "3D input with segments, holes or regions (polyhedral domains) is "
                                                   "not supported yet: only 3D point sets (Theorem 9)");
    if (opt->guarantee != QTM_GUARANTEE_ASPECT)
        return qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                         "in 3D only the aspect-ratio guarantee (Theorem 9) is implemented, not guarantee %d",
                         (int)opt->guarantee);
    if (opt->size_field)
        return qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                         "a size field is not supported for 3D point sets yet (max_size is: a uniform bound)");
    if (opt->domain != QTM_DOMAIN_ROOT && opt->domain != QTM_DOMAIN_AUTO)
        return qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                         "in 3D only the root box is meshed so far (domain root), not the bounding box or hull");
    const size_t n = in->n;
    for (size_t i = 0; i < 3 * n; i++)
        if (!isfinite(in->pts[i]))
            return qtm__fail(ctx, QTM_ERR_INPUT, "point %zu has a coordinate that is not finite (%g)", i / 3 + 1,
                             in->pts[i]);
    key3 *k = malloc(n * sizeof *k);
    uint32_t *map = malloc(n * sizeof *map);
    double *uniq = malloc(3 * n * sizeof *uniq);
    if (!k || !map || !uniq) {
        free(k), free(map), free(uniq);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    }
    for (size_t i = 0; i < n; i++)
        k[i] = (key3){in->pts[3 * i], in->pts[3 * i + 1], in->pts[3 * i + 2], (uint32_t)i};
    qsort(k, n, sizeof *k, cmp3);
    /* vertices keep the order of the first occurrence of each point: mark, then number */
    uint32_t *first = malloc(n * sizeof *first);
    qtm_status st = first ? QTM_OK : qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    size_t ndup = 0;
    for (size_t j = 0; j < n && st == QTM_OK; j++) {
        /* == treats -0.0 and 0.0 as one point, as the 2D path does */
        int same = j > 0 && k[j].x == k[j - 1].x && k[j].y == k[j - 1].y && k[j].z == k[j - 1].z;
        first[k[j].i] = same ? first[k[j - 1].i] : k[j].i;
        if (same) {
            ndup++;
            if (opt->strict)
                st = qtm__fail(ctx, QTM_ERR_INPUT, "points %u and %u are duplicates (%.17g, %.17g, %.17g)",
                               first[k[j].i] + 1, k[j].i + 1, k[j].x, k[j].y, k[j].z);
        }
    }
    free(k);
    size_t nu = 0;
    for (size_t i = 0; i < n && st == QTM_OK; i++) {
        if (first[i] == i) {
            memcpy(uniq + 3 * nu, in->pts + 3 * i, 3 * sizeof *uniq);
            map[i] = (uint32_t)nu++;
        } else {
            map[i] = map[first[i]]; /* first[i] < i: already numbered */
        }
    }
    free(first);
    if (st == QTM_OK && nu < 2)
        st = qtm__fail(ctx, QTM_ERR_INPUT, "at least two distinct points are needed (the input has %zu)", nu);
    qtm_mesh *m = NULL;
    if (st == QTM_OK)
        st = opt->delaunay ? qtm_mesh_theorem10(ctx, nu, uniq, opt, &m) : qtm_mesh_theorem9(ctx, nu, uniq, opt, &m);
    free(uniq);
    if (st != QTM_OK) {
        free(map);
        return st;
    }
    m->input_map = map;
    m->n_input_raw = n;
    m->n_dup = ndup;
    if (ndup)
        qtm__warn(ctx, "merged %zu duplicate point%s", ndup, ndup == 1 ? "" : "s");
    m->reduced = 0; /* no 3D reduction yet: the mesh info says "raw" */
    m->n_input = nu;
    m->generated = 1;
    m->guarantee = QTM_GUARANTEE_ASPECT;
    m->domain = QTM_DOMAIN_ROOT;
    m->delaunay = opt->delaunay;
    *out = m;
    return QTM_OK;
}
