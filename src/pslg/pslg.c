/* PSLG validation, faces and domain classification (see pslg.h). */
#include "pslg.h"
#include "../util/grow.h"
#include "pslg_node.h"
#include "input_pslg.h"
#include "../geom/predicates.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


#define LEAF_ITEMS 8
#define MAX_DEPTH 48
#define NONE UINT32_MAX

/* ---- messages ------------------------------------------------------------------- */

static uint32_t seg_line(const qtm_input *in, size_t s)
{
    return in->seg_line ? in->seg_line[s] : 0;
}

/* 1-based index of segment s in the user's input (pieces of a segment split at a
 * vertex, split_segments.c, are named after the segment they came from). */
static unsigned seg_no(const qtm_input *in, size_t s)
{
    return (unsigned)(in->seg_orig ? in->seg_orig[s] : s) + 1;
}

/* "FILE:LINE: " of segment s followed by the formatted text. */
static qtm_status seg_fail(qtm_context *ctx, const qtm_input *in, size_t s, const char *fmt,
                           ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static qtm_status seg_fail(qtm_context *ctx, const qtm_input *in, size_t s, const char *fmt,
                           ...)
{
    char where[512], msg[QTM_MSG_LEN];
    qtm_pslg_input_where(in, s == NONE ? 0 : seg_line(in, s), where, sizeof where);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return qtm__fail(ctx, QTM_ERR_INPUT, "%s%s", where, msg);
}

/* " (segment 3 is on line 9)" or "" */
static const char *other_line(const qtm_input *in, size_t s, char *buf, size_t len)
{
    buf[0] = '\0';
    if (seg_line(in, s))
        snprintf(buf, len, " (segment %u is on line %u)", seg_no(in, s), (unsigned)seg_line(in, s));
    return buf;
}

/* ---- small helpers -------------------------------------------------------------- */

static const double *P(const qtm_pslg *g, uint32_t v) { return g->pts + 2 * (size_t)v; }

typedef struct pt_key {
    double x, y;
    uint32_t i;
} pt_key;

static int cmp_pt_key(const void *pa, const void *pb)
{
    const pt_key *a = pa, *b = pb;
    if (a->x != b->x)
        return a->x < b->x ? -1 : 1;
    if (a->y != b->y)
        return a->y < b->y ? -1 : 1;
    return a->i < b->i ? -1 : (a->i > b->i);
}

typedef struct seg_key {
    uint32_t lo, hi, s;
} seg_key;

static int cmp_seg_key(const void *pa, const void *pb)
{
    const seg_key *a = pa, *b = pb;
    if (a->lo != b->lo)
        return a->lo < b->lo ? -1 : 1;
    if (a->hi != b->hi)
        return a->hi < b->hi ? -1 : 1;
    return a->s < b->s ? -1 : (a->s > b->s);
}

/* Outgoing half-edge for the angular sort: direction from o to d. */
typedef struct dir_key {
    const double *o, *d;
    uint32_t h;
} dir_key;

/* 0 for directions with angle in [0, pi), 1 for [pi, 2 pi). Exact. */
static int dir_half(const double *o, const double *d)
{
    return (d[1] > o[1] || (d[1] == o[1] && d[0] > o[0])) ? 0 : 1;
}

static int cmp_dir_key(const void *pa, const void *pb)
{
    const dir_key *a = pa, *b = pb;
    int ha = dir_half(a->o, a->d), hb = dir_half(b->o, b->d);
    if (ha != hb)
        return ha - hb;
    int o = qtm_pred_orient2d(a->o, a->d, b->d);
    if (o)
        return -o; /* b counterclockwise of a: a first */
    return a->h < b->h ? -1 : (a->h > b->h);
}

/* ---- bucketing quadtree ------------------------------------------------------------ */

typedef struct qbuild {
    qtm_pslg *g;
    const double *tp;   /* translated points */
    size_t ncap, icap, nitems;
    int nomem;
} qbuild;

static int seg_meets_box(const qbuild *b, uint32_t s, double x0, double y0, double x1,
                         double y1)
{
    const qtm_pslg *g = b->g;
    double t = g->tol;
    x0 -= t;
    y0 -= t;
    x1 += t;
    y1 += t;
    const double *p = b->tp + 2 * (size_t)g->seg[2 * s], *q = b->tp + 2 * (size_t)g->seg[2 * s + 1];
    if (fmax(p[0], q[0]) < x0 || fmin(p[0], q[0]) > x1 || fmax(p[1], q[1]) < y0 ||
        fmin(p[1], q[1]) > y1)
        return 0;
    /* the expanded box is on one side of the supporting line? The rounding error of
     * these signs is far below the tolerance, so the test is conservative. */
    double ux = q[0] - p[0], uy = q[1] - p[1];
    double cx[4] = {x0, x1, x1, x0}, cy[4] = {y0, y0, y1, y1};
    int pos = 0, neg = 0;
    for (int k = 0; k < 4; k++) {
        double f = ux * (cy[k] - p[1]) - uy * (cx[k] - p[0]);
        pos += f >= 0;
        neg += f <= 0;
    }
    return pos && neg;
}

static int item_meets_box(const qbuild *b, uint32_t it, double x0, double y0, double x1,
                          double y1)
{
    const qtm_pslg *g = b->g;
    if (it < g->nseg)
        return seg_meets_box(b, it, x0, y0, x1, y1);
    const double *p = b->tp + 2 * (size_t)(it - g->nseg);
    double t = g->tol;
    return p[0] >= x0 - t && p[0] <= x1 + t && p[1] >= y0 - t && p[1] <= y1 + t;
}

static int32_t new_nodes(qbuild *b, int k)
{
    qtm_pslg *g = b->g;
    if (g->nnodes + (size_t)k > b->ncap) {
        size_t cap = b->ncap;
        if (qtm__grow((void **)&g->nodes, &cap, g->nnodes + (size_t)k, sizeof *g->nodes, 64)) {
            b->nomem = 1;
            return -1;
        }
        b->ncap = cap;
    }
    int32_t first = (int32_t)g->nnodes;
    g->nnodes += (size_t)k;
    return first;
}

static void make_leaf(qbuild *b, int32_t ni, const uint32_t *items, size_t n)
{
    qtm_pslg *g = b->g;
    if (b->nitems + n > b->icap) {
        size_t cap = b->icap;
        if (qtm__grow((void **)&g->items, &cap, b->nitems + n, sizeof *g->items, 256)) {
            b->nomem = 1;
            return;
        }
        b->icap = cap;
    }
    if (n)
        memcpy(g->items + b->nitems, items, n * sizeof *items);
    g->nodes[ni].child = -1;
    g->nodes[ni].first = (uint32_t)b->nitems;
    g->nodes[ni].count = (uint32_t)n;
    uint32_t ns = 0;
    for (size_t i = 0; i < n; i++)
        ns += items[i] < g->nseg;
    g->nodes[ni].nseg = ns;
    b->nitems += n;
}

static void build_node(qbuild *b, int32_t ni, const uint32_t *items, size_t n, int depth)
{
    qtm_pslg *g = b->g;
    qtm_pslg_node nd = g->nodes[ni];
    if (n <= LEAF_ITEMS || depth >= MAX_DEPTH || nd.x1 - nd.x0 < 8 * g->tol) {
        make_leaf(b, ni, items, n);
        return;
    }
    double mx = 0.5 * (nd.x0 + nd.x1), my = 0.5 * (nd.y0 + nd.y1);
    double bx0[4] = {nd.x0, mx, nd.x0, mx}, bx1[4] = {mx, nd.x1, mx, nd.x1};
    double by0[4] = {nd.y0, nd.y0, my, my}, by1[4] = {my, my, nd.y1, nd.y1};
    uint32_t *lists = malloc(4 * n * sizeof *lists);
    if (!lists) {
        b->nomem = 1;
        return;
    }
    size_t cnt[4] = {0, 0, 0, 0};
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < 4; k++)
            if (item_meets_box(b, items[i], bx0[k], by0[k], bx1[k], by1[k]))
                lists[k * n + cnt[k]++] = items[i];
    if (cnt[0] + cnt[1] + cnt[2] + cnt[3] > 3 * n) { /* splitting does not separate */
        free(lists);
        make_leaf(b, ni, items, n);
        return;
    }
    int32_t c = new_nodes(b, 4);
    if (c < 0) {
        free(lists);
        return;
    }
    g->nodes[ni].child = c;
    g->nodes[ni].count = 0;
    for (int k = 0; k < 4; k++) {
        qtm_pslg_node *ch = &g->nodes[c + k];
        ch->x0 = bx0[k];
        ch->x1 = bx1[k];
        ch->y0 = by0[k];
        ch->y1 = by1[k];
        ch->child = -1;
        ch->first = ch->count = ch->nseg = 0;
    }
    for (int k = 0; k < 4 && !b->nomem; k++)
        build_node(b, c + k, lists + k * n, cnt[k], depth + 1);
    free(lists);
    if (!b->nomem) /* (g->nodes may have moved) */
        g->nodes[ni].nseg = g->nodes[c].nseg + g->nodes[c + 1].nseg + g->nodes[c + 2].nseg + g->nodes[c + 3].nseg;
}

/* ---- validation of leaf pairs ---------------------------------------------------- */

typedef struct violation {
    int rank;          /* 0 none, 1 crossing, 2 overlap, 3 segment through a vertex */
    uint32_t a, b;     /* segments (a < b), or segment a and vertex b */
    /* collect mode (qtm_pslg_vertices_on_segments): every (segment, vertex) pair of
     * rank 3 is listed here instead of being a violation */
    int collect, nomem;
    int collect_cross;  /* QTM_PSLG_COLLECT_CROSSINGS: proper crossings go to xpairs */
    uint32_t *xpairs;
    size_t nx, xcap;
    int cancelled;     /* the progress callback asked to stop (checked per segment) */
    qtm_context *ctx;
    uint32_t *pairs;
    size_t npairs, cap;
} violation;

/* Appends (a, b) to a growing pair list; sets *nomem on failure. */
static void push_pair(uint32_t **pairs, size_t *n, size_t *cap, int *nomem, uint32_t a, uint32_t b)
{
    if (qtm__grow((void **)pairs, cap, *n + 1, 2 * sizeof **pairs, 64)) {
        *nomem = 1;
        return;
    }
    (*pairs)[2 * *n] = a;
    (*pairs)[2 * *n + 1] = b;
    (*n)++;
}

static void collect_pair(violation *v, uint32_t s, uint32_t w)
{
    push_pair(&v->pairs, &v->npairs, &v->cap, &v->nomem, s, w);
}

static void note(violation *v, int rank, uint32_t a, uint32_t b)
{
    if (v->rank == 0 || rank < v->rank || (rank == v->rank && (a < v->a || (a == v->a && b < v->b)))) {
        v->rank = rank;
        v->a = a;
        v->b = b;
    }
}

static void check_leaf(const qtm_pslg *g, const qtm_pslg_node *nd, violation *v)
{
    const uint32_t *it = g->items + nd->first;
    for (uint32_t i = 0; i < nd->count; i++) {
        if (it[i] >= g->nseg)
            continue;
        uint32_t s = it[i], s0 = g->seg[2 * s], s1 = g->seg[2 * s + 1];
        /* a leaf of 1000 segments at one vertex is ~10^6 exact tests: a cancellation
         * point per segment, weighted by its tests */
        if (v->cancelled || (v->cancelled = qtm__tick_w(v->ctx, "check", 0.0, nd->count / 8 + 1)) != 0)
            return;
        for (uint32_t j = 0; j < nd->count; j++) {
            uint32_t t = it[j];
            if (t < g->nseg) {
                if (t <= s)
                    continue;
                uint32_t t0 = g->seg[2 * t], t1 = g->seg[2 * t + 1];
                qtm_segx r = qtm_pred_segments(P(g, s0), P(g, s1), P(g, t0), P(g, t1));
                if (r == QTM_SEGX_OVERLAP)
                    note(v, 2, s, t);
                else if (r == QTM_SEGX_PROPER && v->collect_cross)
                    push_pair(&v->xpairs, &v->nx, &v->xcap, &v->nomem, s, t);
                else if (r == QTM_SEGX_PROPER)
                    note(v, 1, s, t);
                /* a touch away from a shared endpoint puts an endpoint on the other
                 * segment's interior: the vertex test below reports it */
            } else {
                uint32_t w = t - (uint32_t)g->nseg;
                if (w == s0 || w == s1)
                    continue;
                if (qtm_pred_on_segment_interior(P(g, s0), P(g, s1), P(g, w))) {
                    if (v->collect)
                        collect_pair(v, s, w);
                    else
                        note(v, 3, s, w);
                }
            }
        }
    }
}

/* ---- ray shooting ---------------------------------------------------------------- */

typedef struct ray {
    const qtm_pslg *g;
    const double *p;
    double tx, ty;     /* translated p */
    int dir;           /* +1 towards +x, -1 towards -x */
    uint32_t best;     /* segment hit first, or NONE */
    const double *blo, *bhi;
    double bx;         /* approximate translated x of the best hit */
} ray;

/* Segment s against the best hit so far. */
static void ray_seg(ray *r, uint32_t s)
{
    const qtm_pslg *g = r->g;
    if (s == r->best)
        return;
    const double *a = P(g, g->seg[2 * s]), *b = P(g, g->seg[2 * s + 1]);
    if (a[1] == b[1])
        return; /* horizontal: never crosses the line at height y + eps */
    const double *lo = a[1] < b[1] ? a : b, *hi = a[1] < b[1] ? b : a;
    if (!(lo[1] <= r->p[1] && r->p[1] < hi[1]))
        return;
    int o = qtm_pred_orient2d(lo, hi, r->p);
    if (r->dir > 0 ? o <= 0 : o >= 0)
        return; /* crosses on the other side of p */
    if (r->best != NONE) {
        int c = qtm_pred_cmp_xcross(lo, hi, r->blo, r->bhi, r->p[1]);
        if (r->dir > 0 ? c >= 0 : c <= 0)
            return;
    }
    r->best = s;
    r->blo = lo;
    r->bhi = hi;
    double t = (r->p[1] - lo[1]) / (hi[1] - lo[1]);
    double x = lo[0] + t * (hi[0] - lo[0]);
    x = fmin(fmax(x, fmin(lo[0], hi[0])), fmax(lo[0], hi[0]));
    r->bx = x - g->cx;
}

static void ray_leaf(ray *r, const qtm_pslg_node *nd)
{
    const qtm_pslg *g = r->g;
    const uint32_t *it = g->items + nd->first;
    for (uint32_t i = 0; i < nd->count; i++)
        if (it[i] < g->nseg)
            ray_seg(r, it[i]);
}

static void ray_node(ray *r, int32_t ni)
{
    const qtm_pslg *g = r->g;
    const qtm_pslg_node *nd = &g->nodes[ni];
    double t = g->tol;
    if (nd->nseg == 0 || r->ty < nd->y0 - t || r->ty > nd->y1 + t)
        return;
    if (r->dir > 0) {
        if (nd->x1 + t < r->tx || (r->best != NONE && nd->x0 - 2 * t > r->bx))
            return;
    } else {
        if (nd->x0 - t > r->tx || (r->best != NONE && nd->x1 + 2 * t < r->bx))
            return;
    }
    if (nd->child < 0) {
        ray_leaf(r, nd);
        return;
    }
    /* west children first for rays to the east, and the reverse */
    static const int east[4] = {0, 2, 1, 3}, west[4] = {1, 3, 0, 2};
    const int *ord = r->dir > 0 ? east : west;
    for (int k = 0; k < 4; k++)
        ray_node(r, nd->child + ord[k]);
}

/* The half-edge of the ray's best hit with p on its left. */
static uint32_t hit_half_edge(const ray *r)
{
    const qtm_pslg *g = r->g;
    uint32_t s = r->best;
    int first_is_lo = P(g, g->seg[2 * s]) == r->blo;
    /* dir > 0: p is left of lo->hi; dir < 0: p is left of hi->lo */
    return r->dir > 0 ? (first_is_lo ? 2 * s : 2 * s + 1) : (first_is_lo ? 2 * s + 1 : 2 * s);
}

/* The half-edge first hit by the ray from p + (0, eps) in direction dir (p must not
 * lie on a segment hit that way), oriented so p is on its left; NONE if no hit. */
static uint32_t shoot(const qtm_pslg *g, const double p[2], int dir)
{
    if (g->nnodes == 0)
        return NONE;
    ray r = {g, p, p[0] - g->cx, p[1] - g->cy, dir, NONE, NULL, NULL, 0};
    ray_node(&r, 0);
    if (r.best == NONE)
        return NONE;
    return hit_half_edge(&r);
}

int32_t qtm_pslg_face_near(const qtm_pslg *g, const double p[2], const uint32_t *segs, size_t n, double xmax)
{
    ray r = {g, p, p[0] - g->cx, p[1] - g->cy, +1, NONE, NULL, NULL, 0};
    for (size_t i = 0; i < n; i++) {
        const double *a = P(g, g->seg[2 * segs[i]]), *b = P(g, g->seg[2 * segs[i] + 1]);
        if (qtm_pred_on_segment(a, b, p))
            return -1;
        ray_seg(&r, segs[i]);
    }
    if (r.best == NONE || !(r.bx + g->cx <= xmax))
        return -2;
    return qtm_pslg_he_face(g, hit_half_edge(&r));
}

int32_t qtm_pslg_he_face(const qtm_pslg *g, uint32_t h)
{
    return g->cycle_face[g->he_cycle[h]];
}

void qtm_pslg_locate(const qtm_pslg *g, const double p[2], qtm_pslg_loc *loc)
{
    loc->face = 0;
    loc->segment = -1;
    loc->vertex = -1;
    if (g->nnodes == 0)
        return;
    double tx = p[0] - g->cx, ty = p[1] - g->cy, t = g->tol;
    const qtm_pslg_node *nd = &g->nodes[0];
    if (tx < nd->x0 - t || tx > nd->x1 + t || ty < nd->y0 - t || ty > nd->y1 + t)
        return; /* far outside every segment: the unbounded face */
    while (nd->child >= 0) {
        double mx = 0.5 * (nd->x0 + nd->x1), my = 0.5 * (nd->y0 + nd->y1);
        nd = &g->nodes[nd->child + (tx >= mx) + 2 * (ty >= my)];
    }
    const uint32_t *it = g->items + nd->first;
    for (uint32_t i = 0; i < nd->count; i++) {
        if (it[i] < g->nseg) {
            const double *a = P(g, g->seg[2 * it[i]]), *b = P(g, g->seg[2 * it[i] + 1]);
            if (qtm_pred_on_segment(a, b, p)) {
                loc->face = -1;
                loc->segment = it[i];
                if (a[0] == p[0] && a[1] == p[1])
                    loc->vertex = g->seg[2 * it[i]];
                else if (b[0] == p[0] && b[1] == p[1])
                    loc->vertex = g->seg[2 * it[i] + 1];
                return;
            }
        } else {
            uint32_t v = it[i] - (uint32_t)g->nseg;
            if (P(g, v)[0] == p[0] && P(g, v)[1] == p[1]) {
                loc->face = -1;
                loc->vertex = v;
            }
        }
    }
    if (loc->face < 0)
        return;
    uint32_t h = shoot(g, p, +1);
    loc->face = h == NONE ? 0 : qtm_pslg_he_face(g, h);
}

int qtm_pslg_segment_bounds_domain(const qtm_pslg *g, uint32_t s)
{
    return g->face_in_domain[qtm_pslg_he_face(g, 2 * s)] || g->face_in_domain[qtm_pslg_he_face(g, 2 * s + 1)];
}

int32_t qtm_pslg_isolated_vertex_face(const qtm_pslg *g, uint32_t v)
{
    uint32_t h = shoot(g, P(g, v), +1);
    return h == NONE ? 0 : qtm_pslg_he_face(g, h);
}

int qtm_pslg_in_domain(const qtm_pslg *g, const double p[2])
{
    qtm_pslg_loc loc;
    qtm_pslg_locate(g, p, &loc);
    if (loc.face < 0)
        return 2;
    return g->face_in_domain[loc.face] ? 1 : 0;
}

int32_t qtm_pslg_region(const qtm_pslg *g, const double p[2], double *attr, double *max_area)
{
    qtm_pslg_loc loc;
    qtm_pslg_locate(g, p, &loc);
    if (loc.face < 0 || !g->face_in_domain[loc.face])
        return -1;
    if (attr)
        *attr = g->face_attr[loc.face];
    if (max_area)
        *max_area = g->face_max_area[loc.face];
    return loc.face;
}

/* ---- construction -------------------------------------------------------------- */

void qtm_pslg_free(qtm_pslg *g)
{
    if (!g)
        return;
    free(g->canon);
    free(g->seg);
    free(g->out_start);
    free(g->out);
    free(g->he_next);
    free(g->he_cycle);
    free(g->cycle_face);
    free(g->face_in_domain);
    free(g->face_region);
    free(g->face_attr);
    free(g->face_max_area);
    free(g->hole_face);
    free(g->nodes);
    free(g->items);
    free(g->on_segment);
    free(g->crossings);
    free(g);
}

static uint32_t uf_find(uint32_t *parent, uint32_t x)
{
    while (parent[x] != x) {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    return x;
}

/* Neumaier-compensated sum. */
typedef struct csum {
    double s, c;
} csum;
static void csum_add(csum *a, double x)
{
    double t = a->s + x;
    if (fabs(a->s) >= fabs(x))
        a->c += (a->s - t) + x;
    else
        a->c += (x - t) + a->s;
    a->s = t;
}

static qtm_status validate_and_index(qtm_context *ctx, const qtm_input *in, qtm_pslg *g)
{
    size_t nv = g->nv, ns = g->nseg;
    /* endpoints exist */
    for (size_t s = 0; s < ns; s++)
        for (int k = 0; k < 2; k++)
            if (in->seg[2 * s + (size_t)k] >= nv)
                return seg_fail(ctx, in, s, "segment %u: endpoint index %u does not exist "
                                "(there are %zu points)", seg_no(in, s),
                                (unsigned)in->seg[2 * s + (size_t)k], nv);
    /* coincident points share the smallest index */
    pt_key *keys = malloc((nv ? nv : 1) * sizeof *keys);
    if (!keys)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory validating segments");
    for (size_t i = 0; i < nv; i++) {
        keys[i].x = g->pts[2 * i];
        keys[i].y = g->pts[2 * i + 1];
        keys[i].i = (uint32_t)i;
        if (!isfinite(keys[i].x) || !isfinite(keys[i].y)) {
            free(keys);
            return qtm__fail(ctx, QTM_ERR_INPUT, "point %zu is not finite", i + 1);
        }
    }
    qsort(keys, nv, sizeof *keys, cmp_pt_key);
    for (size_t i = 0; i < nv; i++) {
        size_t j = i;
        if (i > 0 && keys[i].x == keys[i - 1].x && keys[i].y == keys[i - 1].y)
            j = g->canon[keys[i - 1].i]; /* same coordinates as the previous point */
        else
            j = keys[i].i;
        g->canon[keys[i].i] = (uint32_t)j;
    }
    free(keys);
    for (size_t s = 0; s < ns; s++) {
        g->seg[2 * s] = g->canon[in->seg[2 * s]];
        g->seg[2 * s + 1] = g->canon[in->seg[2 * s + 1]];
        if (g->seg[2 * s] == g->seg[2 * s + 1]) {
            const double *p = P(g, g->seg[2 * s]);
            return seg_fail(ctx, in, s, "segment %u has zero length (both endpoints at "
                            "(%.17g, %.17g))", seg_no(in, s), p[0], p[1]);
        }
    }
    /* duplicates */
    seg_key *sk = malloc((ns ? ns : 1) * sizeof *sk);
    if (!sk)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory validating segments");
    for (size_t s = 0; s < ns; s++) {
        uint32_t a = g->seg[2 * s], b = g->seg[2 * s + 1];
        sk[s].lo = a < b ? a : b;
        sk[s].hi = a < b ? b : a;
        sk[s].s = (uint32_t)s;
    }
    qsort(sk, ns, sizeof *sk, cmp_seg_key);
    size_t dup_a = NONE, dup_b = NONE;
    for (size_t i = 1; i < ns; i++)
        if (sk[i].lo == sk[i - 1].lo && sk[i].hi == sk[i - 1].hi) {
            /* report the smallest later index duplicating an earlier one */
            size_t b = sk[i].s, a = sk[i - 1].s;
            if (dup_b == NONE || b < dup_b) {
                dup_a = a;
                dup_b = b;
            }
        }
    free(sk);
    if (dup_b != NONE) {
        char buf[128];
        return seg_fail(ctx, in, dup_b, "segment %u duplicates segment %u%s", seg_no(in, dup_b),
                        seg_no(in, dup_a), other_line(in, dup_a, buf, sizeof buf));
    }
    return QTM_OK;
}

static qtm_status build_tree(qtm_context *ctx, const qtm_input *in, qtm_pslg *g, violation *v)
{
    size_t nv = g->nv, ns = g->nseg;
    if (nv == 0)
        return QTM_OK;
    double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    for (size_t i = 0; i < nv; i++) {
        xmin = fmin(xmin, g->pts[2 * i]);
        xmax = fmax(xmax, g->pts[2 * i]);
        ymin = fmin(ymin, g->pts[2 * i + 1]);
        ymax = fmax(ymax, g->pts[2 * i + 1]);
    }
    g->cx = 0.5 * xmin + 0.5 * xmax;
    g->cy = 0.5 * ymin + 0.5 * ymax;
    /* the root must contain every translated point as computed (the centre is
     * rounded: at offsets like 1e9 it can be off by far more than the tolerance) */
    double half = 0;
    for (size_t i = 0; i < nv; i++)
        half = fmax(half, fmax(fabs(g->pts[2 * i] - g->cx), fabs(g->pts[2 * i + 1] - g->cy)));
    if (!(half > 0))
        half = fmax(1.0, fmax(fabs(g->cx), fabs(g->cy)));
    half *= 1.0 + 1e-9;
    /* far above the rounding of translated coordinates (2^-53 relative) */
    g->tol = half * 0x1p-40;
    if (!isfinite(half) || !isfinite(g->tol * 16))
        return qtm__fail(ctx, QTM_ERR_INPUT, "point coordinates span too wide a range "
                         "(about %g)", half);

    qbuild b = {g, NULL, 0, 0, 0, 0};
    double *tp = malloc(2 * nv * sizeof *tp);
    size_t nitems = 0;
    uint32_t *items = malloc((ns + nv) * sizeof *items);
    if (!tp || !items) {
        free(tp);
        free(items);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory indexing segments");
    }
    for (size_t i = 0; i < nv; i++) {
        tp[2 * i] = g->pts[2 * i] - g->cx;
        tp[2 * i + 1] = g->pts[2 * i + 1] - g->cy;
    }
    b.tp = tp;
    for (size_t s = 0; s < ns; s++)
        items[nitems++] = (uint32_t)s;
    for (size_t w = 0; w < nv; w++)
        if (g->canon[w] == w)
            items[nitems++] = (uint32_t)(ns + w);
    int32_t root = new_nodes(&b, 1);
    if (root >= 0) {
        qtm_pslg_node *r = &g->nodes[root];
        r->x0 = -half;
        r->x1 = half;
        r->y0 = -half;
        r->y1 = half;
        r->child = -1;
        r->first = r->count = r->nseg = 0;
        build_node(&b, root, items, nitems, 0);
    }
    free(tp);
    free(items);
    if (b.nomem)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory indexing segments");

    for (size_t i = 0; i < g->nnodes; i++)
        if (g->nodes[i].child < 0)
            check_leaf(g, &g->nodes[i], v);
    if (v->cancelled)
        return qtm__fail(ctx, QTM_ERR_CANCELLED, "cancelled");
    if (v->nomem)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory validating segments");
    char buf[160];
    if (v->rank == 1 || v->rank == 2) {
        const double *a = P(g, g->seg[2 * v->a]), *c = P(g, g->seg[2 * v->b]);
        const double *bb = P(g, g->seg[2 * v->a + 1]), *d = P(g, g->seg[2 * v->b + 1]);
        if (v->rank == 2)
            return seg_fail(ctx, in, v->a, "segments %u and %u overlap (collinear, sharing a "
                            "piece of positive length)%s", seg_no(in, v->a), seg_no(in, v->b),
                            other_line(in, v->b, buf, sizeof buf));
        /* approximate crossing point, for the message only */
        double den = (bb[0] - a[0]) * (d[1] - c[1]) - (bb[1] - a[1]) * (d[0] - c[0]);
        double t = ((c[0] - a[0]) * (d[1] - c[1]) - (c[1] - a[1]) * (d[0] - c[0])) / den;
        return seg_fail(ctx, in, v->a, "segments %u and %u cross near (%.17g, %.17g)%s",
                        seg_no(in, v->a), seg_no(in, v->b), a[0] + t * (bb[0] - a[0]),
                        a[1] + t * (bb[1] - a[1]), other_line(in, v->b, buf, sizeof buf));
    }
    if (v->rank == 3) {
        const double *p = P(g, v->b);
        return seg_fail(ctx, in, v->a, "segment %u passes through vertex %u at (%.17g, %.17g)",
                        seg_no(in, v->a), v->b + 1, p[0], p[1]);
    }
    return QTM_OK;
}

static qtm_status build_faces(qtm_context *ctx, qtm_pslg *g)
{
    size_t nv = g->nv, nh = 2 * g->nseg;
    qtm_status st = QTM_OK;
    uint32_t *pos = NULL, *parent = NULL, *lexmin = NULL, *order = NULL;
    unsigned char *is_outer = NULL;
    dir_key *dk = NULL;
    /* rotation system */
    for (size_t h = 0; h < nh; h++)
        g->out_start[g->seg[h] + 1]++;
    for (size_t v = 0; v < nv; v++)
        g->out_start[v + 1] += g->out_start[v];
    pos = malloc((nh ? nh : 1) * sizeof *pos);
    dk = malloc((nh ? nh : 1) * sizeof *dk);
    parent = malloc((nv ? nv : 1) * sizeof *parent);
    lexmin = malloc((nv ? nv : 1) * sizeof *lexmin);
    if (!pos || !dk || !parent || !lexmin) {
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory building faces");
        goto done;
    }
    for (size_t h = 0; h < nh; h++) {
        dk[h].o = P(g, g->seg[h]);
        dk[h].d = P(g, g->seg[h ^ 1]);
        dk[h].h = (uint32_t)h;
    }
    {
        /* place half-edges by origin, then sort each vertex's list */
        uint32_t *cur = parent; /* temporary fill pointers */
        for (size_t v = 0; v < nv; v++)
            cur[v] = g->out_start[v];
        dir_key *tmp = malloc((nh ? nh : 1) * sizeof *tmp);
        if (!tmp) {
            st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory building faces");
            goto done;
        }
        for (size_t h = 0; h < nh; h++)
            tmp[cur[g->seg[h]]++] = dk[h];
        for (size_t v = 0; v < nv; v++) {
            uint32_t a = g->out_start[v], b = g->out_start[v + 1];
            if (b - a > 1)
                qsort(tmp + a, b - a, sizeof *tmp, cmp_dir_key);
            for (uint32_t i = a; i < b; i++) {
                g->out[i] = tmp[i].h;
                pos[tmp[i].h] = i - a;
            }
        }
        free(tmp);
    }
    /* next around faces: at the head v of e, the outgoing half-edge just clockwise
     * of e's twin */
    for (size_t e = 0; e < nh; e++) {
        uint32_t v = g->seg[e ^ 1], a = g->out_start[v], deg = g->out_start[v + 1] - a;
        uint32_t p = pos[e ^ 1];
        g->he_next[e] = g->out[a + (p + deg - 1) % deg];
    }
    for (size_t e = 0; e < nh; e++)
        g->he_cycle[e] = NONE;
    g->ncycles = 0;
    for (size_t e = 0; e < nh; e++) {
        if (g->he_cycle[e] != NONE)
            continue;
        uint32_t c = (uint32_t)g->ncycles++;
        for (uint32_t h = (uint32_t)e; g->he_cycle[h] == NONE; h = g->he_next[h])
            g->he_cycle[h] = c;
    }
    /* components and the lexicographically smallest vertex of each */
    for (size_t v = 0; v < nv; v++)
        parent[v] = (uint32_t)v;
    for (size_t s = 0; s < g->nseg; s++) {
        uint32_t a = uf_find(parent, g->seg[2 * s]), b = uf_find(parent, g->seg[2 * s + 1]);
        if (a != b)
            parent[a < b ? b : a] = a < b ? a : b;
    }
    for (size_t v = 0; v < nv; v++)
        lexmin[v] = NONE;
    for (size_t v = 0; v < nv; v++) {
        if (g->canon[v] != v || g->out_start[v + 1] == g->out_start[v])
            continue;
        uint32_t r = uf_find(parent, (uint32_t)v), m = lexmin[r];
        if (m == NONE || P(g, (uint32_t)v)[0] < P(g, m)[0] ||
            (P(g, (uint32_t)v)[0] == P(g, m)[0] && P(g, (uint32_t)v)[1] < P(g, m)[1]))
            lexmin[r] = (uint32_t)v;
    }
    /* outer cycle of each component: the face west of its smallest vertex */
    is_outer = calloc(g->ncycles ? g->ncycles : 1, 1);
    order = malloc((nv ? nv : 1) * sizeof *order);
    g->cycle_face = malloc((g->ncycles ? g->ncycles : 1) * sizeof *g->cycle_face);
    if (!is_outer || !order || !g->cycle_face) {
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory building faces");
        goto done;
    }
    size_t ncomp = 0;
    for (size_t v = 0; v < nv; v++) {
        if (lexmin[v] == NONE)
            continue;
        uint32_t m = lexmin[v], a = g->out_start[m], b = g->out_start[m + 1], h = g->out[b - 1];
        for (uint32_t i = a; i < b; i++)
            if (dir_half(P(g, m), P(g, g->seg[g->out[i] ^ 1])) == 0)
                h = g->out[i];
        is_outer[g->he_cycle[h]] = 1;
        order[ncomp++] = m;
    }
    g->nfaces = 1;
    for (size_t c = 0; c < g->ncycles; c++)
        g->cycle_face[c] = is_outer[c] ? -1 : (int32_t)g->nfaces++;
    /* components by smallest vertex, so a component west of another is placed first */
    {
        pt_key *ck = malloc((ncomp ? ncomp : 1) * sizeof *ck);
        if (!ck) {
            st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory building faces");
            goto done;
        }
        for (size_t i = 0; i < ncomp; i++) {
            ck[i].x = P(g, order[i])[0];
            ck[i].y = P(g, order[i])[1];
            ck[i].i = order[i];
        }
        qsort(ck, ncomp, sizeof *ck, cmp_pt_key);
        for (size_t i = 0; i < ncomp; i++) {
            uint32_t m = ck[i].i, a = g->out_start[m], b = g->out_start[m + 1];
            uint32_t h = g->out[b - 1];
            for (uint32_t k = a; k < b; k++)
                if (dir_half(P(g, m), P(g, g->seg[g->out[k] ^ 1])) == 0)
                    h = g->out[k];
            uint32_t hit = shoot(g, P(g, m), -1);
            int32_t f = hit == NONE ? 0 : g->cycle_face[g->he_cycle[hit]];
            if (f < 0) {
                free(ck);
                st = qtm__fail(ctx, QTM_ERR_INTERNAL, "pslg: enclosing face of a component "
                               "not yet known");
                goto done;
            }
            g->cycle_face[g->he_cycle[h]] = f;
        }
        free(ck);
    }
done:
    free(pos);
    free(dk);
    free(parent);
    free(lexmin);
    free(order);
    free(is_outer);
    return st;
}

static qtm_status classify(qtm_context *ctx, const qtm_input *in, unsigned flags, qtm_pslg *g)
{
    size_t nf = g->nfaces;
    g->face_in_domain = malloc(nf);
    g->face_region = malloc(nf * sizeof *g->face_region);
    g->face_attr = calloc(nf, sizeof *g->face_attr);
    g->face_max_area = calloc(nf, sizeof *g->face_max_area);
    g->nholes = in->nhole;
    g->hole_face = malloc((in->nhole ? in->nhole : 1) * sizeof *g->hole_face);
    if (!g->face_in_domain || !g->face_region || !g->face_attr || !g->face_max_area ||
        !g->hole_face)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory classifying faces");
    int domain = (flags & QTM_PSLG_DOMAIN) != 0;
    for (size_t f = 0; f < nf; f++) {
        g->face_in_domain[f] = 1;
        g->face_region[f] = -1;
    }
    if (domain)
        g->face_in_domain[0] = 0;
    char where[512];
    for (size_t i = 0; i < in->nhole; i++) {
        const double *p = in->holes + 2 * i;
        qtm_pslg_loc loc;
        qtm_pslg_locate(g, p, &loc);
        qtm_pslg_input_where(in, in->hole_line ? in->hole_line[i] : 0, where, sizeof where);
        if (loc.face < 0)
            return qtm__fail(ctx, QTM_ERR_INPUT, "%shole %zu at (%.17g, %.17g) lies on %s %lld",
                             where, i + 1, p[0], p[1], loc.segment >= 0 ? "segment" : "vertex",
                             (long long)(loc.segment >= 0 ? loc.segment : loc.vertex) + 1);
        if (loc.face == 0 && domain)
            return qtm__fail(ctx, QTM_ERR_INPUT, "%shole %zu at (%.17g, %.17g) lies outside "
                             "the domain (no segments enclose it)", where, i + 1, p[0], p[1]);
        g->hole_face[i] = loc.face;
        g->face_in_domain[loc.face] = 0;
    }
    for (size_t i = 0; i < in->nregion; i++) {
        const double *r = in->regions + 4 * i;
        qtm_pslg_loc loc;
        qtm_pslg_locate(g, r, &loc);
        qtm_pslg_input_where(in, in->region_line ? in->region_line[i] : 0, where,
                             sizeof where);
        if (loc.face < 0)
            return qtm__fail(ctx, QTM_ERR_INPUT, "%sregion %zu at (%.17g, %.17g) lies on a "
                             "segment or vertex", where, i + 1, r[0], r[1]);
        if (!g->face_in_domain[loc.face])
            return qtm__fail(ctx, QTM_ERR_INPUT, "%sregion %zu at (%.17g, %.17g) lies %s",
                             where, i + 1, r[0], r[1],
                             loc.face == 0 ? "outside the domain" : "in a hole");
        g->face_region[loc.face] = (int32_t)i;
        g->face_attr[loc.face] = r[2];
        g->face_max_area[loc.face] = r[3];
    }
    int any = 0;
    for (size_t f = 1; f < nf; f++)
        any |= g->face_in_domain[f];
    if (domain && !any)
        return qtm__fail(ctx, QTM_ERR_INPUT, "%sthe segments enclose no part of the domain: "
                         "the boundary is open, or every enclosed face is a hole",
                         qtm_pslg_input_where(in, in->nseg ? seg_line(in, 0) : 0, where,
                                              sizeof where));
    return QTM_OK;
}

static void measure(qtm_pslg *g)
{
    /* area of the bounded faces inside the domain: shoelace over their cycles in
     * coordinates translated to the centre, error-free products, compensated sum */
    csum area = {0, 0};
    for (size_t h = 0; h < 2 * g->nseg; h++) {
        int32_t f = qtm_pslg_he_face(g, (uint32_t)h);
        if (f <= 0 || !g->face_in_domain[f])
            continue;
        const double *a = P(g, g->seg[h]), *b = P(g, g->seg[h ^ 1]);
        double ax = a[0] - g->cx, ay = a[1] - g->cy, bx = b[0] - g->cx, by = b[1] - g->cy;
        double p1 = ax * by, p2 = ay * bx;
        csum_add(&area, p1);
        csum_add(&area, fma(ax, by, -p1));
        csum_add(&area, -p2);
        csum_add(&area, -fma(ay, bx, -p2));
    }
    g->domain_area = 0.5 * (area.s + area.c);
    /* angles between consecutive segments around each vertex */
    g->min_angle_domain = g->min_angle_all = 360.0;
    g->min_angle_vertex = NONE;
    g->n_isolated = g->n_isolated_outside = 0;
    for (size_t v = 0; v < g->nv; v++) {
        if (g->canon[v] != v)
            continue;
        uint32_t a = g->out_start[v], deg = g->out_start[v + 1] - a;
        const double *o = P(g, (uint32_t)v);
        if (deg == 0) {
            /* locate without finding the point itself (no segment passes through it) */
            uint32_t h = shoot(g, o, +1);
            g->n_isolated++;
            if (!g->face_in_domain[h == NONE ? 0 : qtm_pslg_he_face(g, h)])
                g->n_isolated_outside++;
            continue;
        }
        if (deg < 2)
            continue;
        for (uint32_t i = 0; i < deg; i++) {
            uint32_t h1 = g->out[a + i], h2 = g->out[a + (i + 1) % deg];
            const double *d1 = P(g, g->seg[h1 ^ 1]), *d2 = P(g, g->seg[h2 ^ 1]);
            double ux = d1[0] - o[0], uy = d1[1] - o[1], wx = d2[0] - o[0], wy = d2[1] - o[1];
            double ang = atan2(ux * wy - uy * wx, ux * wx + uy * wy) * (180.0 / 3.14159265358979323846);
            if (ang < 0)
                ang += 360.0;
            /* the wedge from h1 counterclockwise to h2 lies in the face left of h1 */
            if (ang < g->min_angle_all)
                g->min_angle_all = ang;
            int32_t f = qtm_pslg_he_face(g, h1);
            if (g->face_in_domain[f] && ang < g->min_angle_domain) {
                g->min_angle_domain = ang;
                g->min_angle_vertex = (uint32_t)v;
            }
        }
    }
}

qtm_status qtm_pslg_build(qtm_context *ctx, const qtm_input *in, unsigned flags,
                          qtm_pslg **out)
{
    *out = NULL;
    if (in->dim != 2)
        return qtm__fail(ctx, QTM_ERR_USAGE, "segments need a 2-dimensional input");
    if (in->n > UINT32_MAX / 4 || in->nseg > UINT32_MAX / 4)
        return qtm__fail(ctx, QTM_ERR_LIMIT, "too many points or segments");
    qtm_pslg *g = calloc(1, sizeof *g);
    if (!g)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    g->nv = in->n;
    g->pts = in->pts;
    g->nseg = in->nseg;
    size_t nv1 = g->nv ? g->nv : 1, nh1 = g->nseg ? 2 * g->nseg : 1;
    g->canon = malloc(nv1 * sizeof *g->canon);
    g->seg = malloc(nh1 * sizeof *g->seg);
    g->out_start = calloc(g->nv + 1, sizeof *g->out_start);
    g->out = malloc(nh1 * sizeof *g->out);
    g->he_next = malloc(nh1 * sizeof *g->he_next);
    g->he_cycle = malloc(nh1 * sizeof *g->he_cycle);
    qtm_status st;
    if (!g->canon || !g->seg || !g->out_start || !g->out || !g->he_next || !g->he_cycle)
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    else {
        violation v = {0};
        v.ctx = ctx;
        v.collect = (flags & QTM_PSLG_COLLECT_ON_SEGMENT) != 0;
        v.collect_cross = (flags & QTM_PSLG_COLLECT_CROSSINGS) != 0;
        if (!(st = validate_and_index(ctx, in, g)) && !(st = build_tree(ctx, in, g, &v)) &&
            !v.collect && !v.collect_cross && !(st = build_faces(ctx, g)) && !(st = classify(ctx, in, flags, g)))
            measure(g);
        g->on_segment = v.pairs;
        g->n_on_segment = v.npairs;
        g->crossings = v.xpairs;
        g->n_crossings = v.nx;
    }
    if (st) {
        qtm_pslg_free(g);
        return st;
    }
    *out = g;
    return QTM_OK;
}
