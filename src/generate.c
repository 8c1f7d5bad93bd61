/* qtm_generate: validate and normalise the input (finite values, duplicates), then run
 * the mesher of the requested guarantee. */
#include "core.h"
#include "mesh2d/acute_mesher.h"
#include "mesh2d/aspect_mesher.h"
#include "mesh2d/pslg_mesher.h"
#include "pslg/domain_from_points.h"
#include "improve/coarsen.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

void qtm_options_init(qtm_options *opt)
{
    memset(opt, 0, sizeof *opt);
    opt->guarantee = QTM_GUARANTEE_ASPECT;
    opt->max_vertices = 0;
    opt->strict = 0;
    opt->max_size = 0.0;
    opt->coarsen = 0;
    opt->domain = QTM_DOMAIN_ROOT;
}

typedef struct order_ctx {
    const double *p;
} order_ctx;

static int cmp_xy(const void *a, const void *b, void *arg)
{
    const double *p = ((const order_ctx *)arg)->p;
    size_t i = *(const size_t *)a, j = *(const size_t *)b;
    if (p[2 * i] != p[2 * j])
        return p[2 * i] < p[2 * j] ? -1 : 1;
    if (p[2 * i + 1] != p[2 * j + 1])
        return p[2 * i + 1] < p[2 * j + 1] ? -1 : 1;
    return i < j ? -1 : (i > j);
}

/* Sorts idx by (x, y, index) with a bottom-up merge sort (qsort_r is not portable C). */
static int sort_xy(size_t *idx, size_t n, const double *p)
{
    size_t *tmp = malloc((n ? n : 1) * sizeof *tmp);
    if (!tmp)
        return -1;
    order_ctx oc = {p};
    for (size_t w = 1; w < n; w *= 2) {
        for (size_t lo = 0; lo < n; lo += 2 * w) {
            size_t mid = lo + w < n ? lo + w : n, hi = lo + 2 * w < n ? lo + 2 * w : n;
            size_t i = lo, j = mid, k = lo;
            while (i < mid && j < hi)
                tmp[k++] = cmp_xy(&idx[i], &idx[j], &oc) <= 0 ? idx[i++] : idx[j++];
            while (i < mid)
                tmp[k++] = idx[i++];
            while (j < hi)
                tmp[k++] = idx[j++];
        }
        memcpy(idx, tmp, n * sizeof *idx);
    }
    free(tmp);
    return 0;
}

/* Unique points in order of first occurrence; map[i] = vertex of input point i. */
static qtm_status dedupe(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, double **uniq,
                         size_t *nu, uint32_t **map, size_t *ndup)
{
    size_t n = in->n;
    const double *p = in->pts;
    size_t *idx = malloc(n * sizeof *idx);
    uint32_t *first = malloc(n * sizeof *first);
    *map = malloc(n * sizeof **map);
    *uniq = malloc(2 * n * sizeof **uniq);
    if (!idx || !first || !*map || !*uniq) {
        free(idx);
        free(first);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory reading %zu points", n);
    }
    for (size_t i = 0; i < n; i++)
        idx[i] = i;
    if (sort_xy(idx, n, p)) {
        free(idx);
        free(first);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory sorting %zu points", n);
    }
    /* first[i]: the lowest input index with the same coordinates as i. */
    *ndup = 0;
    for (size_t k = 0; k < n; k++) {
        size_t i = idx[k];
        if (k > 0 && p[2 * i] == p[2 * idx[k - 1]] && p[2 * i + 1] == p[2 * idx[k - 1] + 1]) {
            first[i] = first[idx[k - 1]];
            (*ndup)++;
            if (opt->strict) {
                qtm_status st = qtm__fail(ctx, QTM_ERR_INPUT, "points %u and %zu are duplicates (%.17g, %.17g)",
                                          first[i] + 1, i + 1, p[2 * i], p[2 * i + 1]);
                free(idx);
                free(first);
                return st;
            }
        } else {
            first[i] = (uint32_t)i;
        }
    }
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        if (first[i] == i) {
            (*uniq)[2 * m] = p[2 * i];
            (*uniq)[2 * m + 1] = p[2 * i + 1];
            (*map)[i] = (uint32_t)m++;
        } else {
            (*map)[i] = (*map)[first[i]];
        }
    }
    *nu = m;
    free(idx);
    free(first);
    return QTM_OK;
}

/* Gives mesh m (of the deduplicated points) dedupe's map from the in->n input points
 * to its vertices, and reports the merged duplicates. */
static void attach_map(qtm_context *ctx, qtm_mesh *m, const qtm_input *in, uint32_t *map, size_t ndup)
{
    free(m->input_map);
    m->input_map = map;
    m->n_input_raw = in->n;
    m->n_dup = ndup;
    if (ndup)
        qtm__warn(ctx, "merged %zu duplicate point%s", ndup, ndup == 1 ? "" : "s");
}

/* The polygon mesher (Theorems 6-8) for .poly input and --domain box|hull alike, then
 * the reduction with the segment edges, markers and region attributes kept and, when
 * a region has an area limit, no triangle made larger than those it replaces. */
static qtm_status mesh_polygonal(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, qtm_mesh **out)
{
    qtm_status st = qtm_mesh_pslg(ctx, in, opt, out);
    if (st != QTM_OK || !opt->coarsen)
        return st;
    int area_limits = 0;
    for (size_t r = 0; r < in->nregion; r++)
        area_limits |= in->regions[4 * r + 3] > 0.0;
    qtm_coarsen_params cp;
    if (qtm_coarsen_params_for_polygon(opt, area_limits, &cp) == 0) {
        st = qtm_coarsen(ctx, *out, &cp, NULL);
        if (st != QTM_OK) {
            qtm_mesh_free(*out);
            *out = NULL;
        }
    }
    return st;
}

/* A point set in its bounding box or convex hull: the deduplicated points with the
 * boundary as a PSLG (src/pslg/domain_from_points.c), meshed by the polygon mesher.
 * The mesh then reports the user's points (added box corners come after them). */
static qtm_status mesh_domain(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, qtm_mesh **out)
{
    const char *name = opt->domain == QTM_DOMAIN_BOX ? "box" : "hull";
    if (opt->guarantee != QTM_GUARANTEE_ASPECT)
        return qtm__fail(ctx, QTM_ERR_USAGE,
                         "--domain %s: only the aspect-ratio guarantee is implemented for polygonal domains "
                         "(Theorems 6-8); use --domain root for the nonobtuse and acute guarantees",
                         name);
    double *uniq = NULL;
    uint32_t *map = NULL;
    size_t nu = 0, ndup = 0, nadd = 0;
    qtm_input *pg = NULL;
    qtm_mesh *m = NULL;
    qtm_status st = dedupe(ctx, in, opt, &uniq, &nu, &map, &ndup);
    if (st == QTM_OK)
        st = qtm_domain_from_points(ctx, opt->domain, nu, uniq, &pg, &nadd);
    if (st == QTM_OK)
        st = mesh_polygonal(ctx, pg, opt, &m);
    qtm_input_free(pg);
    free(uniq);
    if (st == QTM_OK && (m->n_input != nu + nadd || m->n_dup != 0)) {
        st = qtm__fail(ctx, QTM_ERR_INTERNAL, "internal error: %zu input vertices in the %s mesh, expected %zu",
                       m->n_input, name, nu + nadd);
        qtm_mesh_free(m);
    }
    if (st != QTM_OK) {
        free(map);
        return st;
    }
    attach_map(ctx, m, in, map, ndup);
    m->n_input = nu;
    *out = m;
    return QTM_OK;
}

qtm_status qtm_generate(qtm_context *ctx, const qtm_input *in, const qtm_options *opt_in, qtm_mesh **out)
{
    qtm_options defaults;
    const qtm_options *opt = opt_in;
    if (!opt) {
        qtm_options_init(&defaults);
        opt = &defaults;
    }
    *out = NULL;
    if (ctx) {
        ctx->msg[0] = '\0';
        ctx->warn[0] = '\0';
    }
    if (!in || in->dim != 2)
        return qtm__fail(ctx, QTM_ERR_USAGE, "only 2D input is supported");
    if (in->n == 0)
        return qtm__fail(ctx, QTM_ERR_INPUT, "the input has no points");
    if (in->n >= UINT32_MAX / 4)
        return qtm__fail(ctx, QTM_ERR_LIMIT, "too many points (%zu); the limit is %u", in->n, UINT32_MAX / 4);
    for (size_t i = 0; i < 2 * in->n; i++)
        if (!isfinite(in->pts[i]))
            return qtm__fail(ctx, QTM_ERR_INPUT, "point %zu has a coordinate that is not finite (%g)", i / 2 + 1,
                             in->pts[i]);
    if (opt->domain != QTM_DOMAIN_ROOT && opt->domain != QTM_DOMAIN_BOX && opt->domain != QTM_DOMAIN_HULL)
        return qtm__fail(ctx, QTM_ERR_USAGE, "domain %d is not root (0), box (1) or hull (2)", opt->domain);
    if (in->nseg > 0 || in->nhole > 0 || in->nregion > 0) {
        /* Theorems 6-8: polygonal domains (src/mesh2d/pslg_mesher.c) */
        if (opt->domain != QTM_DOMAIN_ROOT)
            return qtm__fail(ctx, QTM_ERR_USAGE, "--domain applies to point sets; a .poly defines its own domain");
        if (opt->guarantee != QTM_GUARANTEE_ASPECT)
            return qtm__fail(ctx, QTM_ERR_USAGE,
                             "the input has segments: only the aspect-ratio guarantee is implemented for "
                             "polygonal domains (Theorems 6-8)");
        if (in->nseg == 0)
            return qtm__fail(ctx, QTM_ERR_INPUT, "the input has %zu holes and %zu regions but no segments",
                             in->nhole, in->nregion);
        return mesh_polygonal(ctx, in, opt, out);
    }
    if (opt->guarantee != QTM_GUARANTEE_ASPECT && opt->guarantee != QTM_GUARANTEE_NONOBTUSE &&
        opt->guarantee != QTM_GUARANTEE_ACUTE)
        return qtm__fail(ctx, QTM_ERR_USAGE, "guarantee %d is not implemented yet", (int)opt->guarantee);
    if (opt->domain != QTM_DOMAIN_ROOT)
        return mesh_domain(ctx, in, opt, out);
    double *uniq = NULL;
    uint32_t *map = NULL;
    size_t nu = 0, ndup = 0;
    qtm_status st = dedupe(ctx, in, opt, &uniq, &nu, &map, &ndup);
    if (st == QTM_OK && nu < 2)
        st = qtm__fail(ctx, QTM_ERR_INPUT, "at least two distinct points are needed (the input has %zu)", nu);
    qtm_mesh *m = NULL;
    if (st == QTM_OK)
        st = opt->guarantee == QTM_GUARANTEE_ACUTE ? qtm_mesh_acute(ctx, nu, uniq, opt, &m) /* Theorem 4 */
                                                   : qtm_mesh_aspect(ctx, nu, uniq, opt, &m);
    qtm_coarsen_params cp;
    if (st == QTM_OK && opt->coarsen && qtm_coarsen_params_for(opt, &cp) == 0) {
        st = qtm_coarsen(ctx, m, &cp, NULL);
        if (st != QTM_OK) {
            qtm_mesh_free(m);
            m = NULL;
        }
    }
    free(uniq);
    if (st != QTM_OK) {
        free(map);
        return st;
    }
    attach_map(ctx, m, in, map, ndup);
    *out = m;
    return QTM_OK;
}
