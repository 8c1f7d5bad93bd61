/* qtm_check_mesh_points: validity checks of a 2D triangle mesh (see mesh_check.h).
 *
 * Topology: half-edges are grouped by origin vertex in a CSR array (counting sort,
 * O(n)) and each vertex's list is sorted by destination, so the multiplicity of every
 * directed and undirected edge is found by binary search. The boundary chain (edges
 * whose two directions do not cancel) drives the geometric checks, which use exact
 * orientation tests and bounding-box hierarchies (bvh.h) instead of O(n^2) scans. */
#include "mesh_check.h"
#include "../util/grow.h"
#include "domain_required.h"
#include "bvh.h"
#include "predicates.h"
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct chk {
    const qtm_mesh *m;
    const double *xy;
    size_t *off;          /* nv+1 offsets into he */
    uint32_t *he;         /* half-edge ids h = 3t+i, grouped by origin, sorted by dest */
    uint32_t *dst;        /* destination of he[k] */
    uint32_t *chain;      /* boundary-chain half-edges (repeated by multiplicity) */
    size_t nchain, chain_cap;
    uint32_t *seen, stamp; /* segment_chain_dfs: vertices reached for the current segment */
    uint32_t *stack;       /* its vertex stack (nv) */
} chk;

static uint32_t he_org(const chk *c, uint32_t h) { return c->m->elems[h]; }
static uint32_t he_dst(const chk *c, uint32_t h)
{
    return c->m->elems[3 * (h / 3) + (h % 3 + 1) % 3];
}
static const double *P(const chk *c, uint32_t v) { return c->xy + 2 * (size_t)v; }

/* Sorts the pairs (d[i], h[i]), i < n, by d (insertion sort for the usual short lists,
 * heap sort for high-degree vertices: O(n log n), no recursion). */
static void sift(uint32_t *d, uint32_t *h, size_t r, size_t n)
{
    for (;;) {
        size_t ch = 2 * r + 1;
        if (ch >= n)
            return;
        if (ch + 1 < n && d[ch + 1] > d[ch])
            ch++;
        if (d[ch] <= d[r])
            return;
        uint32_t t = d[r];
        d[r] = d[ch];
        d[ch] = t;
        t = h[r];
        h[r] = h[ch];
        h[ch] = t;
        r = ch;
    }
}

static void sort_by_dst(uint32_t *d, uint32_t *h, size_t n)
{
    if (n <= 48) {
        for (size_t i = 1; i < n; i++) {
            uint32_t x = d[i], y = h[i];
            size_t j = i;
            while (j > 0 && d[j - 1] > x) {
                d[j] = d[j - 1];
                h[j] = h[j - 1];
                j--;
            }
            d[j] = x;
            h[j] = y;
        }
        return;
    }
    for (size_t start = n / 2; start-- > 0;)
        sift(d, h, start, n);
    for (size_t end = n; end-- > 1;) {
        uint32_t t = d[0];
        d[0] = d[end];
        d[end] = t;
        t = h[0];
        h[0] = h[end];
        h[end] = t;
        sift(d, h, 0, end);
    }
}

/* Range [*lo, *hi) of half-edges v -> w in v's list. */
static void find_run(const chk *c, uint32_t v, uint32_t w, size_t *lo, size_t *hi)
{
    size_t a = c->off[v], b = c->off[v + 1];
    while (a < b) {
        size_t mid = a + (b - a) / 2;
        if (c->dst[mid] < w)
            a = mid + 1;
        else
            b = mid;
    }
    *lo = a;
    b = c->off[v + 1];
    while (a < b && c->dst[a] == w)
        a++;
    *hi = a;
}

static int push_chain(chk *c, uint32_t h)
{
    if (qtm__grow((void **)&c->chain, &c->chain_cap, c->nchain + 1, sizeof *c->chain, 1024))
        return -1;
    c->chain[c->nchain++] = h;
    return 0;
}

/* ---- geometric queries ---------------------------------------------------------- */

static void chain_box(const void *user, uint32_t i, double box[4])
{
    const chk *c = user;
    const double *a = P(c, he_org(c, c->chain[i])), *b = P(c, he_dst(c, c->chain[i]));
    box[0] = a[0] < b[0] ? a[0] : b[0];
    box[2] = a[0] < b[0] ? b[0] : a[0];
    box[1] = a[1] < b[1] ? a[1] : b[1];
    box[3] = a[1] < b[1] ? b[1] : a[1];
}

typedef struct seg_query {
    chk *c;
    const double *a, *b;  /* the query segment */
    uint32_t va, vb;      /* its endpoints (vertex ids) */
    size_t self;          /* chain index of the query edge */
    size_t count;         /* crossings found */
} seg_query;

/* Conservative: 0 only when the whole box is strictly on one side of line ab. */
static int line_hits_box(const void *user, const double box[4])
{
    const seg_query *q = user;
    const double *a = q->a, *b = q->b;
    double dx = b[0] - a[0], dy = b[1] - a[1];
    int pos = 0, neg = 0;
    for (int k = 0; k < 4; k++) {
        double px = box[(k & 1) ? 2 : 0] - a[0], py = box[(k & 2) ? 3 : 1] - a[1];
        double l = dx * py, r = dy * px;
        double d = l - r, err = 8.0 * DBL_EPSILON * (fabs(l) + fabs(r)) + DBL_MIN;
        if (d > err)
            pos++;
        else if (d < -err)
            neg++;
        else
            return 1;
    }
    return !(pos == 4 || neg == 4);
}

typedef struct pt_query {
    chk *c;
    uint32_t v;
    const double *p;
    long long edge[2]; /* first chain edge found with v strictly inside, or -1 */
} pt_query;

/* Chain edge i against the query vertex: stops at the first edge that v hangs on. */
static int point_on_edge_item(void *user, uint32_t i)
{
    pt_query *q = user;
    chk *c = q->c;
    uint32_t h = c->chain[i], a = he_org(c, h), b = he_dst(c, h);
    if (a == q->v || b == q->v)
        return 0;
    if (qtm_check_on_open_segment(P(c, a), P(c, b), q->p)) {
        q->edge[0] = a;
        q->edge[1] = b;
        return 1;
    }
    return 0;
}

static int crossing_item(void *user, uint32_t i)
{
    seg_query *q = user;
    if (i <= q->self)
        return 0; /* each pair once */
    chk *c = q->c;
    uint32_t h = c->chain[i];
    const double *p = P(c, he_org(c, h)), *r = P(c, he_dst(c, h));
    int o1 = qtm_check_orient2d(q->a, q->b, p), o2 = qtm_check_orient2d(q->a, q->b, r);
    if (o1 * o2 >= 0)
        return 0;
    int o3 = qtm_check_orient2d(p, r, q->a), o4 = qtm_check_orient2d(p, r, q->b);
    if (o3 * o4 < 0)
        q->count++;
    return 0;
}

typedef struct ray_query {
    chk *c;
    double p[2];
    long long wind;
} ray_query;

static int ray_item(void *user, uint32_t i)
{
    ray_query *q = user;
    chk *c = q->c;
    uint32_t h = c->chain[i];
    const double *a = P(c, he_org(c, h)), *b = P(c, he_dst(c, h));
    if (a[1] <= q->p[1]) {
        if (b[1] > q->p[1] && qtm_check_orient2d(a, b, q->p) > 0)
            q->wind++;
    } else if (b[1] <= q->p[1]) {
        if (qtm_check_orient2d(a, b, q->p) < 0)
            q->wind--;
    }
    return 0;
}

/* ---- vertex hash (duplicates, input points) ---------------------------------------- */

static uint64_t bits_of(double d)
{
    if (d == 0.0)
        d = 0.0; /* -0 and +0 are the same point */
    uint64_t u;
    memcpy(&u, &d, sizeof u);
    return u;
}

static size_t hash_xy(double x, double y, size_t mask)
{
    uint64_t h = bits_of(x) * 0x9e3779b97f4a7c15ULL ^ bits_of(y);
    h ^= h >> 29;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 32;
    return (size_t)h & mask;
}


/* ---- main ---------------------------------------------------------------------------- */

static void init_report(qtm_check_report *rep, const qtm_mesh *m)
{
    memset(rep, 0, sizeof *rep);
    rep->size = sizeof *rep;
    rep->num_vertices = m ? m->nv : 0;
    rep->num_elements = m ? m->ne : 0;
    rep->first_bad_element = rep->first_inverted = rep->first_zero_area = -1;
    rep->first_nonmanifold[0] = rep->first_nonmanifold[1] = -1;
    rep->first_folded[0] = rep->first_folded[1] = -1;
    rep->first_hanging = rep->first_hanging_edge[0] = rep->first_hanging_edge[1] = -1;
    rep->first_missing_input = rep->first_duplicate_vertex = -1;
    rep->first_missing_segment = rep->first_covered_hole = -1;
    for (int i = 0; i < 3; i++)
        rep->first_nonmanifold_face[i] = rep->first_folded_face[i] = -1;
}

/* ---- segments and holes ------------------------------------------------------------ */

/* The vertices in no element, sorted by their coordinates' bits, to find input points
 * outside the domain (kept in the vertex list as Triangle does). */
typedef struct xy_bits {
    uint64_t x, y;
} xy_bits;

static int cmp_xy_bits(const void *pa, const void *pb)
{
    const xy_bits *a = pa, *b = pb;
    if (a->x != b->x)
        return a->x < b->x ? -1 : 1;
    return (a->y > b->y) - (a->y < b->y);
}

/* 1 when an unused vertex sits bit-exact at (x, y); builds *unused on first use
 * (-1 when out of memory). */
static int unused_vertex_at(const chk *c, const unsigned char *used, xy_bits **unused, size_t *nu,
                            double x, double y)
{
    if (!*unused) {
        *unused = malloc((c->m->nv ? c->m->nv : 1) * sizeof **unused);
        if (!*unused)
            return -1;
        *nu = 0;
        for (size_t v = 0; v < c->m->nv; v++)
            if (!used[v]) {
                (*unused)[*nu].x = bits_of(c->xy[2 * v]);
                (*unused)[(*nu)++].y = bits_of(c->xy[2 * v + 1]);
            }
        qsort(*unused, *nu, sizeof **unused, cmp_xy_bits);
    }
    xy_bits key = {bits_of(x), bits_of(y)};
    return bsearch(&key, *unused, *nu, sizeof key, cmp_xy_bits) != NULL;
}

/* When the walk below stops: whether any path of mesh edges leads from u to w through
 * vertices within tol of the segment's line, with the parameter t strictly increasing
 * (depth first, each vertex once). Edges shorter than tol (a feature 1e-9 of the
 * diameter wide, near the apex of a thin wedge) advance t by less than the walk's
 * step, and near such an apex a vertex of the other leg is within tol too, so the
 * greedy walk can stop where a chain exists. Out of memory: 0 (counted as missing). */
static int segment_chain_dfs(chk *c, uint32_t u, uint32_t w, double tol)
{
    size_t nv = c->m->nv;
    if (!c->seen) {
        c->seen = calloc(nv ? nv : 1, sizeof *c->seen);
        c->stack = malloc((nv ? nv : 1) * sizeof *c->stack);
        if (!c->seen || !c->stack)
            return 0;
    }
    if (++c->stamp == 0) { /* wrapped: clear */
        memset(c->seen, 0, nv * sizeof *c->seen);
        c->stamp = 1;
    }
    const double *pu = P(c, u), *pw = P(c, w);
    double dx = pw[0] - pu[0], dy = pw[1] - pu[1], l2 = dx * dx + dy * dy, len = sqrt(l2);
    size_t top = 0;
    c->stack[top++] = u;
    c->seen[u] = c->stamp;
    while (top > 0) {
        uint32_t x = c->stack[--top];
        const double *px = P(c, x);
        double tx = x == u ? 0.0 : ((px[0] - pu[0]) * dx + (px[1] - pu[1]) * dy) / l2;
        for (size_t k = c->off[x]; k < c->off[x + 1]; k++) {
            uint32_t h = c->he[k], t3 = 3 * (h / 3);
            uint32_t cand[2] = {c->dst[k], c->m->elems[t3 + (h % 3 + 2) % 3]};
            for (int j = 0; j < 2; j++) {
                uint32_t y = cand[j];
                if (y == w)
                    return 1;
                if (c->seen[y] == c->stamp)
                    continue;
                const double *py = P(c, y);
                double wx = py[0] - pu[0], wy = py[1] - pu[1];
                double t = (wx * dx + wy * dy) / l2, dist = fabs(dx * wy - dy * wx) / len;
                if (dist <= tol && t > tx && t < 1.0) {
                    c->seen[y] = c->stamp;
                    c->stack[top++] = y;
                }
            }
        }
    }
    return 0;
}

/* Walks mesh edges from vertex u to vertex w along the segment uw: each step goes to
 * the neighbour with the smallest parameter t > t(current) among those within tol of
 * the segment's line (Steiner points that split a segment are rounded, so they are
 * rarely exactly collinear). 1 when the walk arrives at w. */
static int segment_is_chain(chk *c, uint32_t u, uint32_t w, double tol)
{
    const double *pu = P(c, u), *pw = P(c, w);
    double dx = pw[0] - pu[0], dy = pw[1] - pu[1], l2 = dx * dx + dy * dy;
    if (!(l2 > 0.0) || !isfinite(l2))
        return 0;
    double len = sqrt(l2), eps_t = tol / len;
    uint32_t x = u;
    double tx = 0.0;
    for (size_t steps = 0; x != w; steps++) {
        if (steps > c->m->nv)
            return 0;
        uint32_t best = UINT32_MAX;
        double bt = INFINITY;
        for (size_t k = c->off[x]; k < c->off[x + 1]; k++) {
            uint32_t h = c->he[k], t3 = 3 * (h / 3);
            uint32_t cand[2] = {c->dst[k], c->m->elems[t3 + (h % 3 + 2) % 3]}; /* next, prev */
            for (int j = 0; j < 2; j++) {
                uint32_t y = cand[j];
                double t, dist;
                if (y == w) {
                    t = 1.0;
                    dist = 0.0;
                } else {
                    const double *py = P(c, y);
                    double wx = py[0] - pu[0], wy = py[1] - pu[1];
                    t = (wx * dx + wy * dy) / l2;
                    dist = fabs(dx * wy - dy * wx) / len;
                }
                if (dist <= tol && t > tx + eps_t && t <= 1.0 + eps_t && t < bt) {
                    bt = t;
                    best = y;
                }
            }
        }
        if (best == UINT32_MAX)
            return segment_chain_dfs(c, u, w, tol);
        x = best;
        tx = bt;
    }
    return 1;
}

/* 1 when p lies strictly inside triangle t. */
static int strictly_inside(const chk *c, size_t t, const double *p)
{
    const uint32_t *e = c->m->elems + 3 * t;
    const double *a = P(c, e[0]), *b = P(c, e[1]), *d = P(c, e[2]);
    if ((p[0] < a[0] && p[0] < b[0] && p[0] < d[0]) || (p[0] > a[0] && p[0] > b[0] && p[0] > d[0]) ||
        (p[1] < a[1] && p[1] < b[1] && p[1] < d[1]) || (p[1] > a[1] && p[1] > b[1] && p[1] > d[1]))
        return 0;
    int o1 = qtm_check_orient2d(a, b, p), o2 = qtm_check_orient2d(b, d, p),
        o3 = qtm_check_orient2d(d, a, p);
    return o1 != 0 && o1 == o2 && o2 == o3;
}

static void tri_box(const void *user, uint32_t t, double box[4])
{
    const chk *c = user;
    const uint32_t *e = c->m->elems + 3 * (size_t)t;
    const double *a = P(c, e[0]), *b = P(c, e[1]), *d = P(c, e[2]);
    box[0] = fmin(a[0], fmin(b[0], d[0]));
    box[1] = fmin(a[1], fmin(b[1], d[1]));
    box[2] = fmax(a[0], fmax(b[0], d[0]));
    box[3] = fmax(a[1], fmax(b[1], d[1]));
}

typedef struct hole_query {
    const chk *c;
    const double *p;
    int covered;
} hole_query;

static int hole_item(void *user, uint32_t t)
{
    hole_query *q = user;
    q->covered = strictly_inside(q->c, t, q->p);
    return q->covered;
}

qtm_status qtm_check_mesh_points(qtm_context *ctx, const qtm_mesh *m, const double *input_pts,
                                 size_t n_input, qtm_check_report *rep)
{
    return qtm_check_mesh_pslg(ctx, m, input_pts, n_input, NULL, rep);
}

qtm_status qtm_check_mesh_pslg(qtm_context *ctx, const qtm_mesh *m, const double *input_pts,
                               size_t n_input, const qtm_check_pslg *pslg,
                               qtm_check_report *rep)
{
    init_report(rep, m);
    qtm_status st = qtm_mesh_quality(ctx, m, &rep->quality);
    if (st != QTM_OK)
        return st;
    const size_t nv = m->nv, ne = m->ne;
    if (ne > (size_t)UINT32_MAX / 3 || nv > (size_t)UINT32_MAX)
        return qtm__fail(ctx, QTM_ERR_LIMIT, "mesh too large to check (%zu elements)", ne);

    chk c;
    memset(&c, 0, sizeof c);
    c.m = m;
    c.xy = m->coords;
    unsigned char *used = calloc(nv ? nv : 1, 1);
    c.off = calloc(nv + 1, sizeof *c.off);
    uint32_t *table = NULL;
    uint32_t *in_vert = NULL; /* vertex of each input point (segments), or UINT32_MAX */
    qtm_check_required req;   /* which input points and segments the domain needs */
    memset(&req, 0, sizeof req);
    xy_bits *unused = NULL;   /* vertices in no element (built when needed) */
    size_t n_unused = 0;
    const int want_segs = pslg && pslg->nseg && input_pts;
    qtm_check_bvh ct = {0};
    uint32_t *ids = NULL;
    if (!used || !c.off)
        goto nomem;

    /* 1. elements: indices, orientation. */
    for (size_t t = 0; t < ne; t++) {
        const uint32_t *e = m->elems + 3 * t;
        if (e[0] >= nv || e[1] >= nv || e[2] >= nv || e[0] == e[1] || e[1] == e[2] ||
            e[0] == e[2]) {
            if (rep->num_bad_elements++ == 0)
                rep->first_bad_element = (long long)t;
            continue;
        }
        for (int i = 0; i < 3; i++) {
            used[e[i]] = 1;
            c.off[e[i] + 1]++;
        }
        int o = qtm_check_orient2d(P(&c, e[0]), P(&c, e[1]), P(&c, e[2]));
        if (o < 0 && rep->num_inverted++ == 0)
            rep->first_inverted = (long long)t;
        if (o == 0 && rep->num_zero_area++ == 0)
            rep->first_zero_area = (long long)t;
        rep->area_sum_abs += 0.5 * fabs((P(&c, e[1])[0] - P(&c, e[0])[0]) *
                                            (P(&c, e[2])[1] - P(&c, e[0])[1]) -
                                        (P(&c, e[1])[1] - P(&c, e[0])[1]) *
                                            (P(&c, e[2])[0] - P(&c, e[0])[0]));
    }
    size_t nused = 0;
    for (size_t v = 0; v < nv; v++) {
        if (!used[v]) {
            rep->num_unused_vertices++;
            continue;
        }
        nused++;
        if (!isfinite(c.xy[2 * v]) || !isfinite(c.xy[2 * v + 1]))
            rep->num_nonfinite++;
    }

    /* 2. half-edges grouped by origin. */
    for (size_t v = 0; v < nv; v++)
        c.off[v + 1] += c.off[v];
    size_t nhe = c.off[nv];
    c.he = malloc((nhe ? nhe : 1) * sizeof *c.he);
    c.dst = malloc((nhe ? nhe : 1) * sizeof *c.dst);
    if (!c.he || !c.dst)
        goto nomem;
    {
        size_t *fill = malloc((nv ? nv : 1) * sizeof *fill);
        if (!fill)
            goto nomem;
        memcpy(fill, c.off, nv * sizeof *fill);
        for (size_t t = 0; t < ne; t++) {
            const uint32_t *e = m->elems + 3 * t;
            if (e[0] >= nv || e[1] >= nv || e[2] >= nv || e[0] == e[1] || e[1] == e[2] ||
                e[0] == e[2])
                continue;
            for (int i = 0; i < 3; i++) {
                size_t k = fill[e[i]]++;
                c.he[k] = (uint32_t)(3 * t + (size_t)i);
                c.dst[k] = e[(i + 1) % 3];
            }
        }
        free(fill);
    }
    for (size_t v = 0; v < nv; v++)
        sort_by_dst(c.dst + c.off[v], c.he + c.off[v], c.off[v + 1] - c.off[v]);

    /* 3. edges. */
    for (uint32_t a = 0; a < nv; a++) {
        size_t i = c.off[a], end = c.off[a + 1];
        while (i < end) {
            uint32_t b = c.dst[i];
            size_t j = i;
            while (j < end && c.dst[j] == b)
                j++;
            size_t cab = j - i, blo, bhi;
            find_run(&c, b, a, &blo, &bhi);
            size_t cba = bhi - blo;
            if (cba > 0 && b < a) {
                i = j;
                continue; /* counted from b */
            }
            size_t total = cab + cba;
            rep->num_edges++;
            if (total == 1)
                rep->num_boundary_edges++;
            if (total > 2 && rep->num_nonmanifold_edges++ == 0) {
                rep->first_nonmanifold[0] = a;
                rep->first_nonmanifold[1] = b;
            }
            if ((cab >= 2 || cba >= 2) && rep->num_folded_edges++ == 0) {
                rep->first_folded[0] = a;
                rep->first_folded[1] = b;
            }
            for (size_t k = cab; k > cba; k--)
                if (push_chain(&c, c.he[i]))
                    goto nomem;
            for (size_t k = cba; k > cab; k--)
                if (push_chain(&c, c.he[blo]))
                    goto nomem;
            i = j;
        }
    }
    /* Boundary-chain area (shoelace, relative to a used vertex for accuracy). */
    {
        double ox = 0, oy = 0;
        if (c.nchain) {
            const double *o = P(&c, he_org(&c, c.chain[0]));
            ox = o[0];
            oy = o[1];
        }
        double s = 0.0;
        for (size_t k = 0; k < c.nchain; k++) {
            const double *a = P(&c, he_org(&c, c.chain[k])), *b = P(&c, he_dst(&c, c.chain[k]));
            s += (a[0] - ox) * (b[1] - oy) - (b[0] - ox) * (a[1] - oy);
        }
        rep->area_boundary = 0.5 * s;
    }

    /* 4. duplicate vertices and input points: open-addressing hash of the used
     * vertices by coordinates (O(n) expected). */
    if (nused > 1 || (input_pts && n_input)) {
        size_t cap = 16;
        while (cap < 2 * nused)
            cap *= 2;
        table = malloc(cap * sizeof *table);
        if (!table)
            goto nomem;
        memset(table, 0xff, cap * sizeof *table);
        const size_t mask = cap - 1;
        for (size_t v = 0; v < nv; v++) {
            const double *p = P(&c, (uint32_t)v);
            if (!used[v] || !isfinite(p[0]) || !isfinite(p[1]))
                continue;
            size_t h = hash_xy(p[0], p[1], mask);
            for (;; h = (h + 1) & mask) {
                if (table[h] == UINT32_MAX) {
                    table[h] = (uint32_t)v;
                    break;
                }
                const double *o = P(&c, table[h]);
                if (o[0] == p[0] && o[1] == p[1]) {
                    if (rep->num_duplicate_vertices++ == 0)
                        rep->first_duplicate_vertex = (long long)v;
                    break;
                }
            }
        }
        if (input_pts) {
            rep->num_input = n_input;
            if (pslg && qtm_check_required_init(input_pts, n_input, pslg, &req))
                goto nomem;
            if (want_segs) {
                in_vert = malloc((n_input ? n_input : 1) * sizeof *in_vert);
                if (!in_vert)
                    goto nomem;
            }
            for (size_t i = 0; i < n_input; i++) {
                double qx = input_pts[2 * i], qy = input_pts[2 * i + 1];
                int found = 0;
                uint32_t at = UINT32_MAX;
                if (isfinite(qx) && isfinite(qy))
                    for (size_t h = hash_xy(qx, qy, mask); table[h] != UINT32_MAX;
                         h = (h + 1) & mask) {
                        const double *o = P(&c, table[h]);
                        if (o[0] == qx && o[1] == qy) {
                            /* equal doubles have the same bits, but for -0 == +0: the
                             * same point, merged as a duplicate keeping the first */
                            found = 1;
                            at = table[h];
                            break;
                        }
                    }
                if (in_vert)
                    in_vert[i] = at;
                int outside = 0;
                if (!found && req.known && !req.pt[i] &&
                    (outside = unused_vertex_at(&c, used, &unused, &n_unused, qx, qy)) < 0)
                    goto nomem;
                if (outside)
                    rep->num_input_outside++; /* Triangle's rule: kept, in no triangle */
                else if (!found && rep->num_missing_input++ == 0)
                    rep->first_missing_input = (long long)i;
            }
        }
        free(table);
        table = NULL;
    }

    /* 5. geometry of the boundary chain: hanging vertices, crossings, windings. */
    if (rep->num_nonfinite == 0 && c.nchain > 0) {
        ids = malloc(c.nchain * sizeof *ids);
        if (!ids)
            goto nomem;
        for (size_t i = 0; i < c.nchain; i++)
            ids[i] = (uint32_t)i;
        if (qtm_check_bvh_build(&ct, ids, c.nchain, chain_box, &c))
            goto nomem;

        /* Hanging vertices: every used vertex against the boundary-chain edges whose
         * boxes contain it. */
        for (size_t v = 0; v < nv; v++) {
            if (!used[v])
                continue;
            pt_query pq = {&c, (uint32_t)v, P(&c, (uint32_t)v), {-1, -1}};
            double box[4] = {pq.p[0], pq.p[1], pq.p[0], pq.p[1]};
            int r = qtm_check_bvh_query(&ct, box, NULL, point_on_edge_item, &pq);
            if (r < 0)
                goto nomem;
            if (r == 1 && rep->num_hanging++ == 0) {
                rep->first_hanging = (long long)v;
                rep->first_hanging_edge[0] = pq.edge[0];
                rep->first_hanging_edge[1] = pq.edge[1];
            }
        }
        /* Crossings: each chain edge against the others near its line. */
        size_t crossings = 0;
        for (size_t i = 0; i < c.nchain; i++) {
            uint32_t h = c.chain[i];
            if (i > 0 && c.chain[i - 1] == h)
                continue; /* repeated by multiplicity */
            seg_query cq = {&c, NULL, NULL, 0, 0, i, 0};
            cq.va = he_org(&c, h);
            cq.vb = he_dst(&c, h);
            cq.a = P(&c, cq.va);
            cq.b = P(&c, cq.vb);
            double box[4];
            chain_box(&c, (uint32_t)i, box);
            if (qtm_check_bvh_query(&ct, box, line_hits_box, crossing_item, &cq) < 0)
                goto nomem;
            crossings += cq.count;
        }
        rep->num_boundary_crossings = crossings;

        /* A ray crosses about sqrt(#chain edges) of them: bound the total work. */
        double budget = 2e7 / (1.0 + sqrt((double)c.nchain));
        size_t nsamp = budget < 1000.0 ? 1000 : budget > QTM_CHECK_MAX_SAMPLES
                                                     ? QTM_CHECK_MAX_SAMPLES
                                                     : (size_t)budget;
        size_t stride = c.nchain / nsamp + 1;
        for (size_t i = 0; i < c.nchain; i += stride) {
            uint32_t h = c.chain[i], t = h / 3;
            const uint32_t *e = m->elems + 3 * (size_t)t;
            const double *a = P(&c, e[0]), *b = P(&c, e[1]), *d = P(&c, e[2]);
            ray_query rq = {&c, {a[0] / 3.0 + b[0] / 3.0 + d[0] / 3.0, a[1] / 3.0 + b[1] / 3.0 + d[1] / 3.0}, 0};
            int o = qtm_check_orient2d(a, b, d);
            if (o == 0)
                continue;
            /* the sample must lie strictly inside its triangle */
            if (qtm_check_orient2d(a, b, rq.p) != o || qtm_check_orient2d(b, d, rq.p) != o ||
                qtm_check_orient2d(d, a, rq.p) != o)
                continue;
            double box[4] = {rq.p[0], rq.p[1], INFINITY, rq.p[1]};
            if (qtm_check_bvh_query(&ct, box, NULL, ray_item, &rq) < 0)
                goto nomem;
            rep->num_winding_samples++;
            if (rq.wind != 1)
                rep->num_winding_bad++;
        }
    }
    rep->overlap = rep->num_boundary_crossings > 0 || rep->num_winding_bad > 0;

    /* 6. PSLG: every segment a chain of mesh edges; no hole point covered. */
    if (pslg && rep->num_nonfinite == 0) {
        rep->num_segments = want_segs ? pslg->nseg : 0;
        /* tolerance as in meshcheck.py: 1e-9 times the diameter of the input points */
        double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
        for (size_t i = 0; want_segs && i < n_input; i++)
            for (int d = 0; d < 2; d++) {
                double v = input_pts[2 * i + (size_t)d];
                if (isfinite(v)) {
                    lo[d] = fmin(lo[d], v);
                    hi[d] = fmax(hi[d], v);
                }
            }
        double seg_tol = want_segs ? QTM_CHECK_SEGMENT_TOL * hypot(hi[0] - lo[0], hi[1] - lo[1]) : 0;
        for (size_t i = 0; want_segs && i < pslg->nseg; i++) {
            uint32_t a = pslg->segments[2 * i], b = pslg->segments[2 * i + 1];
            int ok = a < n_input && b < n_input && in_vert[a] != UINT32_MAX &&
                     in_vert[b] != UINT32_MAX &&
                     (in_vert[a] == in_vert[b] ||
                      segment_is_chain(&c, in_vert[a], in_vert[b], seg_tol));
            if (!ok && req.known && !req.seg[i])
                rep->num_segments_outside++; /* the domain on neither side */
            else if (!ok && rep->num_missing_segments++ == 0)
                rep->first_missing_segment = (long long)i;
        }
        /* the meshed area is the domain's (a lost or extra region shows here) */
        if (req.known) {
            rep->domain_area = req.domain_area;
            rep->area_mismatch = !(fabs(rep->area_sum_abs - req.domain_area) <=
                                   QTM_CHECK_AREA_TOL * req.domain_area);
        }
        rep->num_holes = pslg->nholes;
        if (pslg->nholes > 4 && ne > 0) {
            /* many holes: a hierarchy over the triangles, one point query per hole */
            uint32_t *tids = malloc(ne * sizeof *tids);
            if (!tids)
                goto nomem;
            size_t k = 0;
            for (size_t t = 0; t < ne; t++) {
                const uint32_t *e = m->elems + 3 * t;
                if (e[0] < nv && e[1] < nv && e[2] < nv)
                    tids[k++] = (uint32_t)t;
            }
            qtm_check_bvh tt;
            int r = qtm_check_bvh_build(&tt, tids, k, tri_box, &c);
            free(tids);
            if (r)
                goto nomem;
            for (size_t i = 0; i < pslg->nholes; i++) {
                hole_query hq = {&c, pslg->holes + 2 * i, 0};
                double box[4] = {hq.p[0], hq.p[1], hq.p[0], hq.p[1]};
                if (qtm_check_bvh_query(&tt, box, NULL, hole_item, &hq) < 0) {
                    qtm_check_bvh_free(&tt);
                    goto nomem;
                }
                if (hq.covered && rep->num_covered_holes++ == 0)
                    rep->first_covered_hole = (long long)i;
            }
            qtm_check_bvh_free(&tt);
        } else {
            for (size_t i = 0; i < pslg->nholes; i++) {
                const double *p = pslg->holes + 2 * i;
                int covered = 0;
                for (size_t t = 0; t < ne && !covered; t++) {
                    const uint32_t *e = m->elems + 3 * t;
                    if (e[0] < nv && e[1] < nv && e[2] < nv)
                        covered = strictly_inside(&c, t, p);
                }
                if (covered && rep->num_covered_holes++ == 0)
                    rep->first_covered_hole = (long long)i;
            }
        }
    }

    rep->valid = m->ne > 0 && rep->num_bad_elements == 0 && rep->num_nonfinite == 0 &&
                 rep->num_duplicate_vertices == 0 && rep->num_inverted == 0 &&
                 rep->num_zero_area == 0 && rep->num_nonmanifold_edges == 0 &&
                 rep->num_folded_edges == 0 && rep->num_hanging == 0 && !rep->overlap &&
                 rep->num_missing_input == 0 && rep->num_missing_segments == 0 &&
                 rep->num_covered_holes == 0 && !rep->area_mismatch;
    qtm_check_requirements(rep);
    st = QTM_OK;
    goto done;
nomem:
    st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory checking a mesh of %zu elements", ne);
done:
    qtm_check_bvh_free(&ct);
    free(ids);
    free(table);
    free(in_vert);
    qtm_check_required_free(&req);
    free(unused);
    free(used);
    free(c.off);
    free(c.he);
    free(c.dst);
    free(c.chain);
    free(c.seen);
    free(c.stack);
    return st;
}
