/* qtm_generate: validate and normalise the input (finite values, duplicates), then run
 * the mesher of the requested guarantee: the point pipeline (src/mesh_pipeline.c) or
 * the polygon mesher (src/mesh2d/pslg_mesher.c). */
#include "core.h"
#include "mesh3d/generate3d.h"
#include "mesh3d/theorem9_bound.h"
#include "mesh_pipeline.h"
#include "mesh2d/pslg_mesher.h"
#include "pslg/segment_precision.h"
#include "pslg/split_segments.h"
#include "pslg/domain_from_points.h"
#include "improve/coarsen.h"
#include "geom/predicates.h"
#include "util/machine_memory.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

void qtm_options_init_size(qtm_options *opt, size_t size)
{
    if (!opt || size < sizeof opt->struct_size)
        return;
    qtm_options d;
    memset(&d, 0, sizeof d);
    d.struct_size = size < sizeof d ? size : sizeof d;
    d.guarantee = QTM_GUARANTEE_ASPECT;
    d.max_vertices = 0;
    d.strict = 0;
    d.max_size = 0.0;
    d.coarsen = 1;
    d.domain = QTM_DOMAIN_AUTO;
    /* a caller compiled against a newer header has fields this library does not
     * know: its bytes past ours are zeroed, and struct_size keeps the caller's size
     * so generate can refuse them */
    memcpy(opt, &d, d.struct_size);
    if (size > sizeof d)
        memset((char *)opt + sizeof d, 0, size - sizeof d);
    opt->struct_size = size;
}

const char *qtm_status_name(qtm_status st)
{
    switch (st) {
    case QTM_OK: return "ok";
    case QTM_ERR_INPUT: return "input";
    case QTM_ERR_USAGE: return "usage";
    case QTM_ERR_NOMEM: return "nomem";
    case QTM_ERR_LIMIT: return "limit";
    case QTM_ERR_INTERNAL: return "internal";
    case QTM_ERR_CANCELLED: return "cancelled";
    case QTM_ERR_UNSUPPORTED: return "unsupported";
    case QTM_ERR_IO: return "io";
    }
    return "unknown";
}

/* The caller's options as this library's struct: the fields within the caller's
 * struct_size are copied, the rest keep their defaults (a binary built against an
 * older header). A caller with fields this library does not know is refused, unless
 * they are all zero (what qtm_options_init_size gives them). */
static qtm_status import_options(qtm_context *ctx, const qtm_options *user, qtm_options *eff)
{
    qtm_options_init(eff);
    if (!user)
        return QTM_OK;
    size_t n = user->struct_size;
    /* 0 or a size no header ever had (garbage of an uninitialised struct): reading
     * that many bytes could run past the caller's object */
    if (n < sizeof user->struct_size || n > sizeof *eff + 4096)
        return qtm__fail(ctx, QTM_ERR_USAGE, "options were not initialised (struct_size is %zu): call "
                         "qtm_options_init first", n);
    if (n > sizeof *eff) {
        const unsigned char *extra = (const unsigned char *)user + sizeof *eff;
        for (size_t i = 0; i < n - sizeof *eff; i++)
            if (extra[i])
                return qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                                 "options of %zu bytes set fields this library (qtmesh %s, %zu bytes) does not "
                                 "know", n, QTM_VERSION_STRING, sizeof *eff);
        n = sizeof *eff;
    }
    memcpy(eff, user, n);
    eff->struct_size = sizeof *eff;
    return QTM_OK;
}

typedef struct order_ctx {
    const double *p;
    size_t d;
} order_ctx;

/* == on coordinates: -0.0 and 0.0 are one point */
static int same_point(const double *p, size_t d, size_t i, size_t j)
{
    for (size_t a = 0; a < d; a++)
        if (p[d * i + a] != p[d * j + a])
            return 0;
    return 1;
}

static int cmp_xy(const void *a, const void *b, void *arg)
{
    const order_ctx *oc = arg;
    const double *p = oc->p;
    size_t i = *(const size_t *)a, j = *(const size_t *)b;
    for (size_t k = 0; k < oc->d; k++)
        if (p[oc->d * i + k] != p[oc->d * j + k])
            return p[oc->d * i + k] < p[oc->d * j + k] ? -1 : 1;
    return i < j ? -1 : (i > j);
}

/* Sorts idx by (coordinates, index) with a bottom-up merge sort (qsort_r is not
 * portable C). */
static int sort_xy(size_t *idx, size_t n, const double *p, size_t d)
{
    size_t *tmp = malloc((n ? n : 1) * sizeof *tmp);
    if (!tmp)
        return -1;
    order_ctx oc = {p, d};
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
    size_t n = in->n, d = (size_t)in->dim;
    const double *p = in->pts;
    size_t *idx = malloc(n * sizeof *idx);
    uint32_t *first = malloc(n * sizeof *first);
    *map = malloc(n * sizeof **map);
    *uniq = malloc(d * n * sizeof **uniq);
    if (!idx || !first || !*map || !*uniq) {
        free(idx);
        free(first);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory reading %zu points", n);
    }
    for (size_t i = 0; i < n; i++)
        idx[i] = i;
    if (sort_xy(idx, n, p, d)) {
        free(idx);
        free(first);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory sorting %zu points", n);
    }
    /* first[i]: the lowest input index with the same coordinates as i. */
    *ndup = 0;
    for (size_t k = 0; k < n; k++) {
        size_t i = idx[k];
        if (k > 0 && same_point(p, d, i, idx[k - 1])) {
            first[i] = first[idx[k - 1]];
            (*ndup)++;
            if (opt->strict) {
                qtm_status st =
                    d == 3 ? qtm__fail(ctx, QTM_ERR_INPUT, "points %u and %zu are duplicates (%.17g, %.17g, %.17g)",
                                       first[i] + 1, i + 1, p[3 * i], p[3 * i + 1], p[3 * i + 2])
                           : qtm__fail(ctx, QTM_ERR_INPUT, "points %u and %zu are duplicates (%.17g, %.17g)",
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
            memcpy(*uniq + d * m, p + d * i, d * sizeof *p);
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
    if (st != QTM_OK || !opt->coarsen || (*out)->reduced)
        return st; /* the polygon mesher reduces as it emits (src/mesh2d/pslg_mesher.h) */
    int area_limits = 0;
    for (size_t r = 0; r < in->nregion; r++)
        area_limits |= in->regions[4 * r + 3] > 0.0;
    qtm_coarsen_params cp;
    if (qtm_coarsen_params_for_polygon(opt, area_limits, &cp) == 0) {
        st = qtm_coarsen(ctx, *out, &cp, NULL);
        if (st != QTM_OK) {
            qtm_mesh_free(*out);
            *out = NULL;
        } else {
            (*out)->reduced = 1;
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
    int domain = opt->domain == QTM_DOMAIN_BOX ? QTM_DOMAIN_BOX : QTM_DOMAIN_HULL;
    if (opt->guarantee != QTM_GUARANTEE_ASPECT)
        return qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                         "domain %s: only the aspect-ratio guarantee is implemented for polygonal domains "
                         "(Theorems 6-8); the nonobtuse and acute guarantees mesh the root box",
                         name);
    double *uniq = NULL;
    uint32_t *map = NULL;
    size_t nu = 0, ndup = 0, nadd = 0;
    qtm_input *pg = NULL;
    qtm_mesh *m = NULL;
    qtm_status st = dedupe(ctx, in, opt, &uniq, &nu, &map, &ndup);
    if (st == QTM_OK)
        st = qtm_domain_from_points(ctx, domain, nu, uniq, &pg, &nadd);
    if (st == QTM_OK)
        st = mesh_polygonal(ctx, pg, opt, &m);
    qtm_input_free(pg);
    if (st == QTM_OK && (m->n_input != nu + nadd || m->n_dup != 0)) {
        st = qtm__fail(ctx, QTM_ERR_INTERNAL, "internal error: %zu input vertices in the %s mesh, expected %zu",
                       m->n_input, name, nu + nadd);
        qtm_mesh_free(m);
    } else if (st == QTM_OK && memcmp(m->coords, uniq, 2 * nu * sizeof *uniq) != 0) {
        /* the input points must come back bit-exact as the first vertices (a fuzzed
         * hull with coordinates 1e-31 .. 1e155 did not); refuse rather than lie */
        size_t k = 0;
        while (k < 2 * nu && m->coords[k] == uniq[k])
            k++;
        st = qtm__fail(ctx, QTM_ERR_INTERNAL,
                       "internal error: the %s mesh moved input point (%.17g, %.17g) to (%.17g, %.17g)", name,
                       uniq[k & ~(size_t)1], uniq[k | 1], m->coords[k & ~(size_t)1], m->coords[k | 1]);
        qtm_mesh_free(m);
    } else if (st == QTM_OK) {
        /* and each is a corner of some triangle (a fuzzed hull spanning 1e-31 .. 1e155
         * left one out) */
        uint8_t *used = calloc(nu ? nu : 1, 1);
        size_t unused = nu;
        if (!used) {
            st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory checking the %s mesh", name);
        } else {
            for (size_t k = 0; k < 3 * m->ne; k++)
                if (m->elems[k] < nu && !used[m->elems[k]]) {
                    used[m->elems[k]] = 1;
                    unused--;
                }
            size_t k = 0;
            while (k < nu && used[k])
                k++;
            if (unused)
                st = qtm__fail(ctx, QTM_ERR_INTERNAL,
                               "internal error: input point (%.17g, %.17g) is in no triangle of the %s mesh",
                               uniq[2 * k], uniq[2 * k + 1], name);
        }
        free(used);
        if (st != QTM_OK)
            qtm_mesh_free(m);
    }
    free(uniq);
    if (st != QTM_OK) {
        free(map);
        return st;
    }
    attach_map(ctx, m, in, map, ndup);
    m->n_input = nu;
    m->domain = domain;
    *out = m;
    return QTM_OK;
}

/* Are all points on one line (or one point)? Exact orientation tests against the
 * first two distinct points. */
static int all_collinear(const qtm_input *in)
{
    const double *p = in->pts;
    size_t j = 1;
    while (j < in->n && p[2 * j] == p[0] && p[2 * j + 1] == p[1])
        j++;
    for (size_t k = j + 1; k < in->n; k++)
        if (qtm_pred_orient2d(p, p + 2 * j, p + 2 * k) != 0)
            return 0;
    return 1;
}

static qtm_status generate_root(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, qtm_mesh **out);

/* The mesh records what it is (qtm_mesh_get_info). */
static void stamp(qtm_mesh *m, const qtm_options *opt, int domain)
{
    m->generated = 1;
    m->guarantee = (int)opt->guarantee;
    m->domain = domain;
}

/* The default vertex limit (max_vertices = 0): what this process's memory (physical,
 * or less under ulimit -v / -d) holds at the construction's measured peak per raw
 * vertex (docs/size-estimate.md): ~160-250 bytes for point sets (1e6 uniform points in
 * their hull, 36 M raw vertices in 5.75 GB; 1e4: 365 572 in 76 MB), up to ~730 for
 * polygons (a 50-tip star, 732 671 raw vertices in 534 MB), so an input whose mesh
 * cannot fit is refused with exit 3 and the estimate instead of being killed. The
 * polygon mesher's early estimate has its own figure per estimated leaf
 * (refine_estimate.h). */
#define QTM_BYTES_PER_VERTEX 256.0
#define QTM_BYTES_PER_VERTEX_PSLG 768.0

static size_t default_vertex_limit(double mem, double per_vertex)
{
    double v = mem / per_vertex;
    return v >= (double)SIZE_MAX ? SIZE_MAX : (size_t)v;
}

static qtm_status generate_with_limit(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, qtm_mesh **out,
                                      double mem);

/* The mesh of the input's guarantee and domain, then Triangle's conventions
 * (src/mesh_conventions.c: markers, vertex attributes). */
qtm_status qtm_generate(qtm_context *ctx, const qtm_input *in, const qtm_options *opt_in, qtm_mesh **out)
{
    qtm_options eff;
    if (out)
        *out = NULL;
    qtm_status ist = import_options(ctx, opt_in, &eff);
    if (ist != QTM_OK)
        return ist;
    double mem = 0, per = in && in->nseg ? QTM_BYTES_PER_VERTEX_PSLG : QTM_BYTES_PER_VERTEX;
    int automatic = eff.max_vertices == 0;
    if (automatic)
        eff.max_vertices = default_vertex_limit(mem = qtm__machine_memory(), per);
    qtm_status st = generate_with_limit(ctx, in, &eff, out, mem);
    if (st == QTM_OK && (st = qtm__mesh_conventions(ctx, *out, in)) != QTM_OK) {
        qtm_mesh_free(*out);
        *out = NULL;
    }
    if (st == QTM_ERR_LIMIT && automatic && ctx && ctx->vertex_limit_hit) {
        size_t used = strlen(ctx->msg);
        snprintf(ctx->msg + used, sizeof ctx->msg - used,
                 " (the default limit for this machine's %.1f GiB of memory at ~%.0f bytes per vertex; "
                 "qtm_options.max_vertices sets another)",
                 mem / 0x1p30, per);
    }
    return st;
}

static qtm_status generate_with_limit(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, qtm_mesh **out,
                                      double mem)
{
    if (ctx) {
        ctx->msg[0] = '\0';
        ctx->warn[0] = '\0';
        ctx->vertex_limit_hit = 0;
        ctx->size_estimate = 0;
        ctx->mem_budget = mem;
    }
    if (!out)
        return qtm__fail(ctx, QTM_ERR_USAGE, "generate: out is NULL");
    *out = NULL;
    if (!in)
        return qtm__fail(ctx, QTM_ERR_USAGE, "generate: input is NULL");
    if (in->dim != 2 && in->dim != 3)
        return qtm__fail(ctx, QTM_ERR_UNSUPPORTED, "dimension %d is not supported", in->dim);
    /* options out of range are the caller's mistake, never silently clamped */
    if (!(opt->max_size >= 0) || isinf(opt->max_size))
        return qtm__fail(ctx, QTM_ERR_USAGE, "max_size must be 0 (off) or a finite positive length, not %g",
                         opt->max_size);
    if (opt->coarsen != 0 && opt->coarsen != 1)
        return qtm__fail(ctx, QTM_ERR_USAGE, "coarsen must be 0 (raw) or 1 (reduced), not %d", opt->coarsen);
    if (opt->strict != 0 && opt->strict != 1)
        return qtm__fail(ctx, QTM_ERR_USAGE, "strict must be 0 or 1, not %d", opt->strict);
    if (opt->delaunay != 0 && opt->delaunay != 1)
        return qtm__fail(ctx, QTM_ERR_USAGE, "delaunay must be 0 or 1, not %d", opt->delaunay);
    if (opt->delaunay && in && in->dim != 3)
        return qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                         "delaunay (Theorem 10) is implemented for 3D point sets only, not for dimension %d", in->dim);
    if (opt->threads < 0)
        return qtm__fail(ctx, QTM_ERR_USAGE, "threads must be 0 (automatic) or a positive count, not %d",
                         opt->threads);
    if (in->n == 0)
        return qtm__fail(ctx, QTM_ERR_INPUT, "the input has no points");
    if (in->n >= UINT32_MAX / 4)
        return qtm__fail(ctx, QTM_ERR_LIMIT, "too many points (%zu); the limit is %u", in->n, UINT32_MAX / 4);
    for (size_t i = 0; i < (size_t)in->dim * in->n; i++)
        if (!isfinite(in->pts[i]))
            return qtm__fail(ctx, QTM_ERR_INPUT, "point %zu has a coordinate that is not finite (%g)",
                             i / (size_t)in->dim + 1, in->pts[i]);
    if (in->dim == 3) { /* Theorems 9-10 (src/mesh3d), in the root box */
        qtm_status st = qtm__3d_supported(ctx, in, opt);
        return st == QTM_OK ? generate_root(ctx, in, opt, out) : st;
    }
    if (opt->domain != QTM_DOMAIN_ROOT && opt->domain != QTM_DOMAIN_BOX && opt->domain != QTM_DOMAIN_HULL &&
        opt->domain != QTM_DOMAIN_AUTO)
        return qtm__fail(ctx, QTM_ERR_USAGE, "domain %d is not root (0), box (1), hull (2) or auto (3)", opt->domain);
    if (in->nseg > 0 || in->nhole > 0 || in->nregion > 0) {
        /* Theorems 6-8: polygonal domains (src/mesh2d/pslg_mesher.c) */
        if (opt->domain != QTM_DOMAIN_ROOT && opt->domain != QTM_DOMAIN_AUTO)
            return qtm__fail(ctx, QTM_ERR_USAGE, "domain box/hull applies to point sets; a .poly defines its own domain");
        if (opt->guarantee != QTM_GUARANTEE_ASPECT)
            return qtm__fail(ctx, QTM_ERR_UNSUPPORTED,
                             "the input has segments: only the aspect-ratio guarantee is implemented for "
                             "polygonal domains (Theorems 6-8)");
        if (in->nseg == 0)
            return qtm__fail(ctx, QTM_ERR_INPUT, "the input has %zu holes and %zu regions but no segments",
                             in->nhole, in->nregion);
        /* segments through input vertices are split there (Triangle does the same) */
        qtm_split_input sp;
        qtm_status st = qtm_pslg_split_at_vertices(ctx, in, &sp);
        if (st == QTM_OK) /* new vertices on slanted segments must be recognisable on them */
            st = qtm_pslg_check_precision(ctx, &sp.view);
        if (st == QTM_OK)
            st = mesh_polygonal(ctx, &sp.view, opt, out);
        qtm_pslg_split_free(&sp);
        if (st == QTM_OK) {
            /* open polylines and loose segments (Theorem 6) are meshed in the root box */
            stamp(*out, opt, (*out)->covers_root ? QTM_DOMAIN_ROOT : QTM_DOMAIN_POLYGON);
        }
        return st;
    }
    if (opt->guarantee != QTM_GUARANTEE_ASPECT && opt->guarantee != QTM_GUARANTEE_NONOBTUSE &&
        opt->guarantee != QTM_GUARANTEE_ACUTE)
        return qtm__fail(ctx, QTM_ERR_USAGE, "guarantee %d is not aspect (0), nonobtuse (1) or acute (2)", (int)opt->guarantee);
    int domain = opt->domain;
    if (domain == QTM_DOMAIN_AUTO) {
        /* Triangle's convention for a point set is its convex hull; the nonobtuse and
         * acute constructions exist for the root box only, and collinear points have
         * no hull: those are meshed in the root box (reported by qtm_mesh_get_info) */
        domain = opt->guarantee == QTM_GUARANTEE_ASPECT && !all_collinear(in) ? QTM_DOMAIN_HULL : QTM_DOMAIN_ROOT;
    }
    if (domain != QTM_DOMAIN_ROOT) {
        qtm_options o2 = *opt;
        o2.domain = domain;
        qtm_status st = mesh_domain(ctx, in, &o2, out);
        if (st == QTM_OK) {
            stamp(*out, opt, domain);
            return st;
        }
        /* The default domain only: when the polygon mesher refuses the hull (points too
         * close for double precision next to the hull's segments, a box budget, an
         * internal error at extreme coordinates: a bug, but not the user's), the
         * point mesher may still mesh the root box; a warning and the mesh's info say
         * which domain it is. A user's explicit --domain hull, out of memory and a
         * cancel are final. */
        if (opt->domain != QTM_DOMAIN_AUTO ||
            (st != QTM_ERR_INPUT && st != QTM_ERR_LIMIT && st != QTM_ERR_INTERNAL && st != QTM_ERR_UNSUPPORTED))
            return st;
        char why[QTM_MSG_LEN];
        snprintf(why, sizeof why, "%s", ctx ? ctx->msg : "");
        if (ctx) {
            ctx->msg[0] = '\0';
            ctx->vertex_limit_hit = 0;
        }
        qtm_status st2 = generate_root(ctx, in, opt, out);
        if (st2 != QTM_OK)
            return st2;
        qtm__warn(ctx, "the convex hull could not be meshed (%s); meshed in the root box instead", why);
        return QTM_OK;
    }
    return generate_root(ctx, in, opt, out);
}

/* A point set in the root box (Theorems 1, 2 and 4), then the reduction. */
static qtm_status generate_root(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, qtm_mesh **out)
{
    double *uniq = NULL;
    uint32_t *map = NULL;
    size_t nu = 0, ndup = 0;
    qtm_status st = dedupe(ctx, in, opt, &uniq, &nu, &map, &ndup);
    if (st == QTM_OK && nu < 2)
        st = qtm__fail(ctx, QTM_ERR_INPUT, "at least two distinct points are needed (the input has %zu)", nu);
    qtm_mesh *m = NULL;
    if (st == QTM_OK && in->dim == 3) /* Theorems 9, 10: src/mesh3d (no reduction yet) */
        st = qtm__mesh_points_3d(ctx, nu, uniq, opt, &m);
    else if (st == QTM_OK) /* Theorems 1, 2, 4: src/mesh_pipeline.c */
        st = qtm_mesh_points(ctx, qtm_construction_for(opt->guarantee), nu, uniq, opt, &m);
    free(uniq);
    if (st != QTM_OK) {
        free(map);
        return st;
    }
    attach_map(ctx, m, in, map, ndup);
    stamp(m, opt, QTM_DOMAIN_ROOT);
    *out = m;
    return QTM_OK;
}

void qtm_mesh_get_info(const qtm_mesh *m, qtm_mesh_info *info)
{
    memset(info, 0, sizeof *info);
    if (!m || !m->generated)
        return;
    const double deg = 180.0 / 3.14159265358979323846;
    info->domain = m->domain;
    info->reduced = m->reduced;
    info->guarantee = (qtm_guarantee)m->guarantee;
    if (m->dim == 3 && m->delaunay) {
        /* Theorem 10 bounds the size, not the shape */
        info->max_aspect = INFINITY;
        info->min_angle_deg = 0;
        info->max_angle_deg = 180;
        return;
    }
    if (m->dim == 3) {
        /* Theorem 9: aspect = longest edge / smallest height; the angles are dihedral */
        info->max_aspect = QTM_T9_ASPECT_BOUND;
        info->min_angle_deg = QTM_T9_MIN_DIHEDRAL;
        info->max_angle_deg = QTM_T9_MAX_DIHEDRAL;
        return;
    }
    info->max_angle_deg = 180.0;
    switch (m->guarantee) {
    case QTM_GUARANTEE_NONOBTUSE:
        info->max_aspect = 2.0;
        info->max_angle_deg = 90.0;
        break;
    case QTM_GUARANTEE_ACUTE:
        info->max_aspect = 5.0 / 3.0;
        info->min_angle_deg = atan(0.75) * deg;
        info->max_angle_deg = 80.0;
        return;
    default:
        if (m->domain == QTM_DOMAIN_ROOT && m->input_angle == 0.0) { /* the point mesher */
            info->max_aspect = 4.0;
        } else {
            /* Theorems 6-8: aspect <= max(5, 1/sin b), angles >= min(atan(1/3), b) */
            double b = m->input_angle;
            info->input_angle_deg = b;
            info->max_aspect = b < 90.0 ? fmax(5.0, 1.0 / sin(b / deg)) : 5.0;
            info->min_angle_deg = fmin(atan(1.0 / 3.0) * deg, b);
            return;
        }
    }
    /* aspect <= A alone implies a smallest angle >= atan(1/A): the altitude onto the
     * longest side is longest / A, and its foot is on that side */
    info->min_angle_deg = atan(1.0 / info->max_aspect) * deg;
}
