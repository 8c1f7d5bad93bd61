/* Steiner vertex removal with min-max aspect star re-triangulation, plus improving
 * edge flips and smoothing moves (see coarsen.h and docs/coarsening.md).
 *
 * Data: the element array itself (3 corners per triangle, counterclockwise), a
 * neighbour array nb[3t+e] = triangle across edge e (corner e to corner e+1) or NONE on
 * the boundary, and vt[v] = one live triangle at v (NONE: removed or unused). Removed
 * triangles are marked by a first corner of NONE and squeezed out at the end. Work
 * queue of vertices (FIFO, each vertex at most once in it), so the run is
 * deterministic: the same mesh gives the same output. */
#include "coarsen.h"
#include "../geom/predicates.h"
#include "../geom/tri_quality.h"
#include "../mesh2d/polygon_triangulate.h" /* QTM_POLY_MAX, qtm_poly_unwind */
#include "../tree/key_sort.h"
#include "../util/huge_pages.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef QTM_COARSEN_TIMING /* development only: CPU time of the phases on stderr */
#include <stdio.h>
#include <time.h>
static double cz_cpu(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
#define CZ_TICK(name)                                                                        \
    do {                                                                                     \
        double now_ = cz_cpu();                                                              \
        fprintf(stderr, "coarsen %-10s %.3f s\n", name, now_ - tick_);                     \
        tick_ = now_;                                                                        \
    } while (0)
#define CZ_TICK0 double tick_ = cz_cpu()
#else
#define CZ_TICK(name) ((void)0)
#define CZ_TICK0 ((void)0)
#endif

#define NONE UINT32_MAX
#if defined(__GNUC__) || defined(__clang__)
#define QTM_PREFETCH(p) __builtin_prefetch(p)
#else
#define QTM_PREFETCH(p) ((void)0)
#endif
#define PF_AHEAD 8 /* queue entries between a prefetch and the pop that uses it */
/* Stars with more triangles than this are not removed (the link polygon of an
 * interior vertex has one vertex per triangle, a boundary one has one more). */
#define MAX_STAR (QTM_POLY_MAX)

typedef struct cz {
    qtm_context *ctx;
    const qtm_coarsen_params *p;
    double bound;       /* accepted aspect ratio (qtm_tri_aspect) */
    double edge2;       /* squared max_edge (0: none) */
    uint32_t *T;        /* m->elems */
    uint32_t *nb;
    uint32_t *vt;
    double *X;          /* m->coords (smoothing moves Steiner vertices) */
    size_t nt, nv, n_input;
    uint32_t *queue;    /* ring buffer of nv entries */
    uint8_t *inq;       /* 1: in the queue; 2: locked (never removed) */
    size_t qhead, qlen;
    /* constraints (a mesh with segment edges, m->edges): ce[3t+e] = index of the
     * segment edge under half-edge e of t, or NONE; E, em = m->edges, m->edge_marker
     * (a dropped record has E = NONE); attr = m->elem_attr or NULL */
    uint32_t *ce;
    uint32_t *E;
    int32_t *em;
    double *attr;
    int keep_area;      /* new triangles no larger than the largest they replace */
    double cos_min;     /* smallest angle >= acos(cos_min) (cos_min >= 1: no test) */
    qtm_coarsen_stats *st;
    /* Sweep memo (exact: a decision is a function of the state it reads). tclean[t] = 1:
     * the flip sweep tested every edge of t to a higher neighbour and flipped none, and
     * neither t nor a neighbour nor a corner's position changed since; vclean[v] = 1:
     * the smoothing sweep left v where it is and no triangle at v changed since. */
    uint8_t *tclean, *vclean;
} cz;

static unsigned corner_of(const uint32_t *T, uint32_t t, uint32_t v)
{
    /* branch-free: which corner holds v is unpredictable */
    return (unsigned)(T[3 * t + 1] == v) + 2u * (unsigned)(T[3 * t + 2] == v);
}

/* Triangle t was rewritten or one of its corners moved: the flip decisions of t and
 * of its neighbours, and the smoothing decisions of its corners, are stale. */
static void touch(cz *c, uint32_t t)
{
    c->tclean[t] = 0;
    for (unsigned k = 0; k < 3; k++) {
        uint32_t n = c->nb[3 * t + k];
        if (n != NONE)
            c->tclean[n] = 0;
        c->vclean[c->T[3 * t + k]] = 0;
    }
}

static void push(cz *c, uint32_t v)
{
    if (v < c->n_input || c->inq[v] || c->vt[v] == NONE)
        return;
    c->inq[v] = 1;
    c->queue[(c->qhead + c->qlen) % c->nv] = v;
    c->qlen++;
}

/* x = a - b; returns 1 when the subtraction was exact (Shewchuk's Two-Diff tail). */
static int diff_exact(double a, double b, double *x)
{
    double d = a - b, bv = a - d, av = d + bv;
    *x = d;
    return (a - av) + (bv - b) == 0.0;
}

/* 1 when the angle at o of the triangle o, p, q is at most 90 degrees, decided
 * exactly: the sign of (p - o).(q - o) >= 0. When a coordinate difference is not exact
 * or a product might leave the safe range, answers 0 (treated as obtuse: the change is
 * refused, never wrongly accepted). */
static int angle_not_obtuse(const double *o, const double *p, const double *q)
{
    double u[2], v[2];
    if (!diff_exact(p[0], o[0], &u[0]) || !diff_exact(p[1], o[1], &u[1]) || !diff_exact(q[0], o[0], &v[0]) ||
        !diff_exact(q[1], o[1], &v[1])) {
        /* fall back on a filtered floating-point answer */
        double dot = (p[0] - o[0]) * (q[0] - o[0]) + (p[1] - o[1]) * (q[1] - o[1]);
        double mag = fabs(p[0] - o[0]) * fabs(q[0] - o[0]) + fabs(p[1] - o[1]) * fabs(q[1] - o[1]);
        return isfinite(mag) && dot > 1e-12 * mag;
    }
    double e[4];
    int n = 0;
    for (int k = 0; k < 2; k++) {
        double a = u[k], b = v[k];
        if (a == 0.0 || b == 0.0)
            continue;
        if (!(fabs(a) >= 1e-140 && fabs(a) <= 1e140 && fabs(b) >= 1e-140 && fabs(b) <= 1e140))
            return 0;
        double pr = a * b, err = fma(a, b, -pr);
        double add[2] = {err, pr};
        for (int j = 0; j < 2; j++) { /* Grow-Expansion: e += add[j], exactly */
            double qv = add[j];
            for (int i = 0; i < n; i++) {
                double sum = qv + e[i], bvirt = sum - qv, avirt = sum - bvirt;
                e[i] = (qv - avirt) + (e[i] - bvirt);
                qv = sum;
            }
            e[n++] = qv;
        }
    }
    for (int i = n - 1; i >= 0; i--)
        if (e[i] != 0.0)
            return e[i] > 0.0;
    return 1; /* exactly a right angle */
}

/* Inline copies of qtm_tri_aspect and of the floating-point filter of
 * qtm_pred_orient2d: the same operations in the same order (ISO C mode, no
 * contraction), so the same results bit for bit; the filter's undecided cases go to
 * qtm_pred_orient2d itself. */
static inline double sq_dist(const double a[2], const double b[2])
{
    return (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]);
}

/* qtm_tri_aspect(a, b, c) given ab = |b - a|^2, bc = |c - b|^2, ca = |a - c|^2 */
static inline double aspect_l(double ab, double bc, double ca, const double a[2], const double b[2],
                              const double c[2])
{
    double l2 = ab > bc ? ab : bc;
    if (ca > l2)
        l2 = ca;
    double ar2 = fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    if (!(ar2 > 0.0))
        return INFINITY;
    return l2 / ar2;
}

static inline double aspect3(const double a[2], const double b[2], const double c[2])
{
    return aspect_l(sq_dist(a, b), sq_dist(b, c), sq_dist(c, a), a, b, c);
}

/* fmax for operands that are never NaN */
static inline double max_nn(double a, double b)
{
    return a > b ? a : b;
}

/* Does the triangle a, b, c meet every requirement of a new triangle? */
static int tri_ok_rest(const cz *c, const double *a, const double *b, const double *d);
static int tri_ok(const cz *c, const double *a, const double *b, const double *d)
{
    if (qtm_pred_orient2d_inline(a, b, d) <= 0)
        return 0;
    if (!(aspect3(a, b, d) <= c->bound))
        return 0;
    return tri_ok_rest(c, a, b, d);
}

/* The requirements after the orientation and the aspect ratio. */
static int tri_ok_rest(const cz *c, const double *a, const double *b, const double *d)
{
    if (c->edge2 > 0.0) {
        const double *q[3] = {a, b, d};
        for (int i = 0; i < 3; i++) {
            double dx = q[(i + 1) % 3][0] - q[i][0], dy = q[(i + 1) % 3][1] - q[i][1];
            if (!(dx * dx + dy * dy <= c->edge2))
                return 0;
        }
    }
    if (!qtm__size_tri_ok(&c->p->size, a, b, d))
        return 0;
    if (c->p->nonobtuse &&
        (!angle_not_obtuse(a, b, d) || !angle_not_obtuse(b, d, a) || !angle_not_obtuse(d, a, b)))
        return 0;
    if (c->cos_min < 1.0) {
        /* the smallest angle is opposite the shortest side c0: cos = (l1 + l2 - l0) /
         * (2 sqrt(l1 l2)) with squared lengths; it must not exceed cos_min */
        double l[3], e[3][2], big = 0.0;
        const double *q[3] = {a, b, d};
        for (int i = 0; i < 3; i++) {
            e[i][0] = q[(i + 1) % 3][0] - q[i][0];
            e[i][1] = q[(i + 1) % 3][1] - q[i][1];
            /* max_nn, not fmax (a libm call here): no operand is NaN */
            big = max_nn(big, max_nn(fabs(e[i][0]), fabs(e[i][1])));
        }
        if (!(big > 0.0) || !isfinite(big))
            return 0;
        /* scaled to the largest component first: squares of coordinates near 1e160
         * overflow, and of those near 1e-160 underflow */
        for (int i = 0; i < 3; i++) {
            double dx = e[i][0] / big, dy = e[i][1] / big;
            l[i] = dx * dx + dy * dy;
        }
        int k = l[0] <= l[1] ? (l[0] <= l[2] ? 0 : 2) : (l[1] <= l[2] ? 1 : 2);
        double l1 = l[(k + 1) % 3], l2 = l[(k + 2) % 3];
        double cs = (l1 + l2 - l[k]) / (2.0 * sqrt(l1 * l2));
        if (!(cs <= c->cos_min))
            return 0;
    }
    return 1;
}

static double tri_aspect_idx(const cz *c, uint32_t a, uint32_t b, uint32_t d)
{
    return aspect3(&c->X[2 * a], &c->X[2 * b], &c->X[2 * d]);
}

/* The star of u, counterclockwise: tris[j] with u at corner cor[j], link vertex
 * link[j] -> link[j+1] opposite u. Returns the number of triangles, or -1 when more
 * than MAX_STAR. *bnd = 1 for a vertex on the boundary (then link has d+1 entries,
 * link[0] and link[d] on the boundary), 0 for an interior one (link has d entries). */
static int star(const cz *c, uint32_t u, uint32_t tris[MAX_STAR + 1], unsigned cor[MAX_STAR + 1],
                uint32_t link[MAX_STAR + 2], int *bnd)
{
    const uint32_t *T = c->T, *nb = c->nb;
    uint32_t t0 = c->vt[u], t = t0, last = NONE;
    int d = 0;
    *bnd = 0;
    /* counterclockwise from t0 (across b -> u) until back at t0 or the boundary */
    for (;;) {
        if (d >= MAX_STAR)
            return -1;
        /* the neighbour line is fetched while the corners are (no semantic effect) */
        QTM_PREFETCH(&nb[3 * t]);
        if (c->ce)
            QTM_PREFETCH(&c->ce[3 * t]);
        unsigned i = corner_of(T, t, u);
        tris[d] = t;
        cor[d] = i;
        link[d] = T[3 * t + (i + 1) % 3];
        QTM_PREFETCH(&c->X[2 * (size_t)link[d]]);
        d++;
        uint32_t o = nb[3 * t + (i + 2) % 3];
        if (o == t0)
            return d;
        if (o == NONE) {
            last = T[3 * t + (i + 2) % 3];
            break;
        }
        t = o;
    }
    /* on the boundary: the rest of the star, clockwise from t0 (across u -> a) */
    *bnd = 1;
    /* collected clockwise in bt/bc/bl, then put in front of the counterclockwise part */
    uint32_t bt[MAX_STAR], bl[MAX_STAR];
    unsigned bc[MAX_STAR];
    int d0 = d, m = 0;
    for (t = nb[3 * t0 + cor[0]]; t != NONE;) {
        if (d0 + m >= MAX_STAR)
            return -1;
        unsigned i = corner_of(T, t, u);
        bt[m] = t;
        bc[m] = i;
        bl[m] = T[3 * t + (i + 1) % 3];
        m++;
        t = nb[3 * t + i];
    }
    if (m > 0) {
        memmove(tris + m, tris, (size_t)d0 * sizeof *tris);
        memmove(cor + m, cor, (size_t)d0 * sizeof *cor);
        memmove(link + m, link, (size_t)d0 * sizeof *link);
        for (int j = 0; j < m; j++) {
            tris[m - 1 - j] = bt[j];
            cor[m - 1 - j] = bc[j];
            link[m - 1 - j] = bl[j];
        }
    }
    d = d0 + m;
    link[d] = last;
    return d;
}

/* Min-max aspect triangulation of the link polygon v[0..n-1] (counterclockwise,
 * simple) by dynamic programming over sub-chains, using only triangles that are
 * counterclockwise by the exact test and have aspect ratio <= bound (both tested
 * first, so most candidates cost one aspect ratio). No containment test is needed: a
 * triangulation of a simple polygon by diagonals whose triangles are all
 * counterclockwise is a valid one (docs/coarsening.md, "Why the star stays valid").
 * Writes n-2 triangles and returns their largest aspect ratio, or INFINITY. */
static double star_triangulate(int n, const double v[][2], double bound, int tri[][3])
{
    double best[QTM_POLY_MAX][QTM_POLY_MAX];
    signed char arg[QTM_POLY_MAX][QTM_POLY_MAX];
    /* squared side lengths of every pair, as qtm_tri_aspect computes them (the
     * difference of two doubles is the exact negative of the reversed one, so the
     * square does not depend on the order): L[p][q] = L[q][p] */
    double L[QTM_POLY_MAX][QTM_POLY_MAX];
    for (int p = 0; p < n; p++)
        for (int q = p + 1; q < n; q++)
            L[p][q] = L[q][p] = sq_dist(v[p], v[q]);
    for (int gap = 1; gap < n; gap++)
        for (int i = 0; i + gap < n; i++) {
            int j = i + gap;
            arg[i][j] = -1;
            double bij = gap == 1 ? 0.0 : INFINITY;
            for (int k = i + 1; k < j; k++) {
                double w = max_nn(best[i][k], best[k][j]);
                if (!(w < bij))
                    continue;
                double a = aspect_l(L[i][k], L[k][j], L[j][i], v[i], v[k], v[j]);
                if (!(a <= bound) || !(a < bij) || qtm_pred_orient2d_inline(v[i], v[k], v[j]) <= 0)
                    continue;
                w = max_nn(w, a);
                if (w < bij) {
                    bij = w;
                    arg[i][j] = (signed char)k;
                }
            }
            best[i][j] = bij;
        }
    if (!(best[0][n - 1] <= bound))
        return INFINITY;
    qtm_poly_unwind(n, (const signed char(*)[QTM_POLY_MAX])arg, tri);
    return best[0][n - 1];
}

/* Writes nnew triangles over a polygon's local corners into slots[0..nnew-1] and
 * rewires them: polygon edge x -> x+1 gets outer neighbour outer[x] (whose edge
 * back[x] points back) and constraint oce[x]; diagonals pair up among the new
 * triangles. An open polygon's closing edge np-1 -> 0 gets no neighbour and
 * constraint closing_ce, and its slot and edge are returned in *cl_slot, *cl_e (the
 * caller links it to the other side). Corners have a polygon index < np, or np for an
 * extra vertex pl[np] (a fan centre). */
static void write_polygon(cz *c, const uint32_t *slots, int np, int closed, const uint32_t *pl, const uint32_t *outer,
                          const unsigned *back, const uint32_t *oce, int (*tri)[3], int nnew, uint32_t closing_ce,
                          uint32_t *cl_slot, unsigned *cl_e)
{
    uint32_t *T = c->T, *nb = c->nb;
    for (int t = 0; t < nnew; t++)
        for (unsigned e = 0; e < 3; e++)
            T[3 * slots[t] + e] = pl[tri[t][e]];
    for (int t = 0; t < nnew; t++)
        for (unsigned e = 0; e < 3; e++) {
            int x = tri[t][e], y = tri[t][(e + 1) % 3];
            uint32_t he = 3 * slots[t] + e;
            if (x < np && y == (x + 1) % np && (closed || x != np - 1)) {
                nb[he] = outer[x];
                if (c->ce)
                    c->ce[he] = oce[x];
                if (outer[x] != NONE)
                    nb[3 * outer[x] + back[x]] = slots[t];
            } else if (!closed && x == np - 1 && y == 0) {
                nb[he] = NONE;
                if (c->ce)
                    c->ce[he] = closing_ce;
                *cl_slot = slots[t];
                *cl_e = e;
            } else {
                uint32_t other = NONE;
                for (int t2 = 0; t2 < nnew && other == NONE; t2++)
                    for (int e2 = 0; e2 < 3; e2++)
                        if (tri[t2][e2] == y && tri[t2][(e2 + 1) % 3] == x) {
                            other = slots[t2];
                            break;
                        }
                nb[he] = other;
                if (c->ce)
                    c->ce[he] = NONE;
            }
            c->vt[pl[x]] = slots[t];
        }
}

/* The star of u cut at its constraint spokes (segment edges, and the domain boundary)
 * into sectors, each re-triangulated on its own: spokes s..s+k of the star, triangles
 * s..s+k-1; a closed sector (an unconstrained interior vertex) is the whole link
 * polygon, an open one the chain link[s..s+k] closed by the new edge link[s+k] ->
 * link[s], which replaces the two collinear spokes. */
typedef struct sector {
    int s, k, closed;
    int np;                     /* polygon vertices */
    double maxarea;             /* largest old triangle (keep_area) */
    double attr;
    int tri[QTM_POLY_MAX][3];   /* np - 2 new triangles, polygon-local corners */
} sector;

/* Constraint id of the spoke u -> link[j] (j in 0..d, d only on the boundary):
 * NONE free, BOUNDARY an unrecorded domain boundary edge, else a segment edge index. */
#define BOUNDARY (UINT32_MAX - 1)
static uint32_t spoke_ce(const cz *c, int d, int bnd, int j, const uint32_t *tris, const unsigned *cor)
{
    if (bnd && j == d) {
        uint32_t h = c->ce ? c->ce[3 * tris[d - 1] + (cor[d - 1] + 2) % 3] : NONE;
        return h == NONE ? BOUNDARY : h;
    }
    uint32_t h = c->ce ? c->ce[3 * tris[j] + cor[j]] : NONE;
    if (bnd && j == 0)
        return h == NONE ? BOUNDARY : h;
    return h;
}

static double tri_area_idx(const cz *c, uint32_t a, uint32_t b, uint32_t d)
{
    return 0.5 * fabs(qtm_tri_area2(&c->X[2 * a], &c->X[2 * b], &c->X[2 * d]));
}

/* Tries to remove vertex u. Returns 1 when removed. */
static int try_remove(cz *c, uint32_t u)
{
    uint32_t tris[MAX_STAR + 1], link[MAX_STAR + 2];
    unsigned cor[MAX_STAR + 1];
    int bnd;
    if (u < c->n_input || c->vt[u] == NONE)
        return 0;
    c->st->attempts++;
    int d = star(c, u, tris, cor, link, &bnd);
    if (d < 2)
        return 0;
    const double *X = c->X;
    /* the constraint spokes: none (interior), or exactly two, collinear through u */
    int sp[2], nsp = 0;
    uint32_t spid[2];
    for (int j = 0; j <= (bnd ? d : d - 1); j++) {
        uint32_t h = spoke_ce(c, d, bnd, j, tris, cor);
        if (h == NONE)
            continue;
        if (nsp == 2)
            return 0;
        spid[nsp] = h;
        sp[nsp++] = j;
    }
    if (nsp == 1 || (bnd && (nsp != 2 || sp[0] != 0 || sp[1] != d)))
        return 0;
    uint32_t merged = NONE; /* the segment edge record the new edge keeps */
    if (nsp == 2) {
        if ((spid[0] == BOUNDARY) != (spid[1] == BOUNDARY))
            return 0;
        /* An unrecorded boundary (the root box) must stay straight: exactly collinear.
         * Two segment records at a Steiner vertex are two pieces of one input segment
         * (segments do not cross, and their ends are input vertices), so the new edge
         * is a piece of it too; the vertex, placed on it in floating point, is off the
         * line by a rounding error, and the new edge is closer to the segment. */
        if (spid[0] == BOUNDARY &&
            qtm_pred_orient2d(&X[2 * link[sp[0]]], &X[2 * u], &X[2 * link[sp[1]]]) != 0)
            return 0; /* a corner of the domain */
        if (spid[0] != BOUNDARY) {
            if (c->em && c->em[spid[0]] != c->em[spid[1]])
                return 0; /* the markers differ: keep the vertex between them */
            merged = spid[0];
        }
    }
    sector sec[2];
    int nsec = 0;
    if (nsp == 0) {
        sec[0].s = 0, sec[0].k = d, sec[0].closed = 1, sec[0].np = d;
        nsec = 1;
    } else if (bnd) {
        sec[0].s = 0, sec[0].k = d, sec[0].closed = 0, sec[0].np = d + 1;
        nsec = 1;
    } else {
        sec[0].s = sp[0], sec[0].k = sp[1] - sp[0];
        sec[1].s = sp[1], sec[1].k = d - sec[0].k;
        for (int i = 0; i < 2; i++)
            sec[i].closed = 0, sec[i].np = sec[i].k + 1;
        nsec = 2;
    }
    /* triangulate each sector (polygon vertex j is link[(s + j) mod d], or link[j] on
     * the boundary) and test every new triangle */
    double v[QTM_POLY_MAX][2];
    for (int i = 0; i < nsec; i++) {
        sector *S = &sec[i];
        if (S->np < 3 || S->np > QTM_POLY_MAX)
            return 0;
        S->maxarea = 0.0;
        S->attr = c->attr ? c->attr[tris[S->s % d]] : 0;
        for (int j = 0; j < S->k; j++) {
            uint32_t t = tris[(S->s + j) % d];
            if (c->attr && c->attr[t] != S->attr)
                return 0; /* a region change without a segment: leave it alone */
            if (c->keep_area)
                S->maxarea = fmax(S->maxarea, tri_area_idx(c, c->T[3 * t], c->T[3 * t + 1], c->T[3 * t + 2]));
        }
        for (int j = 0; j < S->np; j++) {
            uint32_t w = bnd ? link[j] : link[(S->s + j) % d];
            v[j][0] = X[2 * w];
            v[j][1] = X[2 * w + 1];
        }
        /* An open sector's chain strictly on the inner side of its closing edge: then
         * the closing edge meets the (simple) chain only at its ends, and the sector
         * is a simple polygon, as the tiling argument needs (docs/coarsening.md). */
        for (int j = 1; j + 1 < S->np && !S->closed; j++)
            if (qtm_pred_orient2d_inline(v[S->np - 1], v[0], v[j]) <= 0)
                return 0;
        double worst = star_triangulate(S->np, (const double(*)[2])v, c->bound, S->tri);
        if (!(worst <= c->bound))
            return 0;
        for (int t = 0; t < S->np - 2; t++) {
            const double *a = v[S->tri[t][0]], *b = v[S->tri[t][1]], *e = v[S->tri[t][2]];
            /* tri[t] = (i, k, j) of the dynamic program, which accepted exactly these
             * orientation and aspect tests on the same arguments: the rest of tri_ok */
            if (!tri_ok_rest(c, a, b, e))
                return 0;
            if (c->keep_area && !(0.5 * fabs(qtm_tri_area2(a, b, e)) <= S->maxarea))
                return 0;
        }
    }
    /* Outer neighbours of every spoke-to-spoke link edge (old triangle j's edge
     * opposite u), the edge of each that points back into the star, and its
     * constraint id. */
    uint32_t outer[MAX_STAR + 1], oce[MAX_STAR + 1];
    unsigned back[MAX_STAR + 1];
    for (int j = 0; j < d; j++) {
        unsigned he = 3 * tris[j] + (cor[j] + 1) % 3;
        uint32_t o = c->nb[he];
        outer[j] = o;
        oce[j] = c->ce ? c->ce[he] : NONE;
        back[j] = 0;
        if (o != NONE) {
            unsigned k = 0;
            while (k < 3 && c->nb[3 * o + k] != tris[j])
                k++;
            if (k == 3)
                return 0; /* inconsistent adjacency: cannot happen */
            back[j] = k;
        }
    }
    /* write the new triangles into the old slots, sector by sector (polygon-local
     * copies of the outer edges: the slots of one sector may be another's old ones) */
    uint32_t *T = c->T, *nb = c->nb;
    uint32_t cl_slot[2] = {NONE, NONE};
    unsigned cl_e[2] = {0, 0};
    int used = 0;
    for (int i = 0; i < nsec; i++) {
        sector *S = &sec[i];
        int np = S->np, nnew = np - 2;
        uint32_t pl[QTM_POLY_MAX], po[QTM_POLY_MAX], pc[QTM_POLY_MAX];
        unsigned pb[QTM_POLY_MAX];
        for (int x = 0; x < np; x++) {
            int j = bnd ? x : (S->s + x) % d; /* link vertex x; old triangle of edge x -> x+1 */
            pl[x] = link[j];
            if (x < S->k) {
                po[x] = outer[j];
                pb[x] = back[j];
                pc[x] = oce[j];
            }
        }
        for (int t = 0; t < nnew && c->attr; t++)
            c->attr[tris[used + t]] = S->attr;
        write_polygon(c, &tris[used], np, S->closed, pl, po, pb, pc, S->tri, nnew, merged, &cl_slot[i], &cl_e[i]);
        used += nnew;
    }
    if (nsec == 2) {
        nb[3 * cl_slot[0] + cl_e[0]] = cl_slot[1];
        nb[3 * cl_slot[1] + cl_e[1]] = cl_slot[0];
    }
    if (merged != NONE) {
        /* the segment edge record of spoke 0 becomes the new edge; spoke 1's is dropped */
        uint32_t a = link[sp[0]], b = link[sp[1]];
        c->E[2 * merged] = a;
        c->E[2 * merged + 1] = b;
        c->E[2 * spid[1]] = NONE;
        c->E[2 * spid[1] + 1] = NONE;
    }
    for (int s = used; s < d; s++) {
        T[3 * tris[s]] = NONE;
        nb[3 * tris[s]] = nb[3 * tris[s] + 1] = nb[3 * tris[s] + 2] = NONE;
    }
    for (int s = 0; s < used; s++)
        touch(c, tris[s]);
    c->vt[u] = NONE;
    c->st->removed++;
    for (int j = 0; j <= (bnd ? d : d - 1); j++)
        push(c, link[j]);
    return 1;
}

/* Replaces the old triangles slots[0..nold-1] (together a closed polygon region) by
 * nnew triangles over polygon-local corners (pl maps them to mesh vertices); the
 * polygon edge j -> j+1 (mod np) has outer neighbour outer[j] (edge back[j] of it
 * points back) and constraint oce[j]. nnew <= nold. */
static void replace_region(cz *c, const uint32_t *slots, int nold, int np, const uint32_t *pl, const uint32_t *outer,
                           const unsigned *back, const uint32_t *oce, int (*tri)[3], int nnew)
{
    write_polygon(c, slots, np, 1, pl, outer, back, oce, tri, nnew, NONE, NULL, NULL);
    for (int s = nnew; s < nold; s++) {
        c->T[3 * slots[s]] = NONE;
        c->nb[3 * slots[s]] = c->nb[3 * slots[s] + 1] = c->nb[3 * slots[s] + 2] = NONE;
    }
    for (int t = 0; t < nnew; t++)
        touch(c, slots[t]);
}

static int spoke_free(const cz *c, int d, const uint32_t *tris, const unsigned *cor)
{
    for (int j = 0; j < d && c->ce; j++)
        if (c->ce[3 * tris[j] + cor[j]] != NONE)
            return 0;
    return 1;
}

/* Edge collapse: for an interior Steiner vertex w and an interior Steiner neighbour u,
 * the two stars together are the link polygon of edge uw; triangulate it without
 * either (both removed), or fan it from the midpoint of uw (u moved there, w removed),
 * when every new triangle passes tri_ok. Returns 1 when w was removed. */
static int try_collapse(cz *c, uint32_t w)
{
    uint32_t tw[MAX_STAR + 1], lw[MAX_STAR + 2], tu[MAX_STAR + 1], lu[MAX_STAR + 2];
    unsigned cw[MAX_STAR + 1], cu[MAX_STAR + 1];
    int bw, bu;
    if (w < c->n_input || c->vt[w] == NONE || c->inq[w] == 2)
        return 0;
    int dw = star(c, w, tw, cw, lw, &bw);
    if (dw < 3 || bw || !spoke_free(c, dw, tw, cw))
        return 0;
    for (int i = 0; i < dw; i++) {
        uint32_t u = lw[i];
        if (u < c->n_input || c->inq[u] == 2 || c->vt[u] == NONE)
            continue;
        int du = star(c, u, tu, cu, lu, &bu);
        if (du < 3 || bu || !spoke_free(c, du, tu, cu))
            continue;
        int np = du + dw - 4;
        if (np < 3 || np > QTM_POLY_MAX)
            continue;
        int a = 0;
        while (a < du && lu[a] != w)
            a++;
        if (a == du)
            continue;
        uint32_t pl[QTM_POLY_MAX + 1], outer[QTM_POLY_MAX], oce[QTM_POLY_MAX], slots[2 * MAX_STAR];
        unsigned back[QTM_POLY_MAX];
        uint32_t otri[QTM_POLY_MAX];
        int k = 0, ok = 1;
        for (int j = 0; j < du - 2; j++) {
            int jj = (a + 1 + j) % du;
            pl[k] = lu[jj];
            otri[k] = tu[jj];
            unsigned he = 3 * tu[jj] + (cu[jj] + 1) % 3;
            outer[k] = c->nb[he];
            oce[k] = c->ce ? c->ce[he] : NONE;
            k++;
        }
        for (int j = 0; j < dw - 2; j++) {
            int jj = (i + 1 + j) % dw;
            pl[k] = lw[jj];
            otri[k] = tw[jj];
            unsigned he = 3 * tw[jj] + (cw[jj] + 1) % 3;
            outer[k] = c->nb[he];
            oce[k] = c->ce ? c->ce[he] : NONE;
            k++;
        }
        /* consistency: the u part ends where the w part starts */
        if (lu[(a + du - 1) % du] != lw[(i + 1) % dw] || lw[(i + dw - 1) % dw] != lu[(a + 1) % du])
            continue;
        for (int j = 0; j < np && ok; j++) {
            back[j] = 0;
            if (outer[j] != NONE) {
                unsigned q = 0;
                while (q < 3 && c->nb[3 * outer[j] + q] != otri[j])
                    q++;
                if (q == 3)
                    ok = 0;
                back[j] = q;
            }
            for (int j2 = 0; j2 < j; j2++)
                if (pl[j2] == pl[j])
                    ok = 0; /* the polygon touches itself */
        }
        if (!ok)
            continue;
        int nold = 0;
        for (int j = 0; j < du; j++)
            slots[nold++] = tu[j];
        for (int j = 0; j < dw; j++)
            if (tw[j] != tw[(i + dw - 1) % dw] && tw[j] != tw[i])
                slots[nold++] = tw[j];
        if (nold != du + dw - 2)
            continue;
        /* one region (no segment inside: always so), and the area limit of keep_area */
        double maxarea = 0.0;
        for (int j = 0; j < nold && ok; j++) {
            uint32_t t = slots[j];
            ok = !c->attr || c->attr[t] == c->attr[slots[0]];
            if (c->keep_area)
                maxarea = fmax(maxarea, tri_area_idx(c, c->T[3 * t], c->T[3 * t + 1], c->T[3 * t + 2]));
        }
        if (!ok)
            continue;
        double v[QTM_POLY_MAX][2];
        for (int j = 0; j < np; j++) {
            v[j][0] = c->X[2 * pl[j]];
            v[j][1] = c->X[2 * pl[j] + 1];
        }
        int tri[QTM_POLY_MAX][3];
        double worst = star_triangulate(np, (const double(*)[2])v, c->bound, tri);
        int good = worst <= c->bound;
        for (int t = 0; t < np - 2 && good; t++) /* (i, k, j): the DP's tests passed */
            good = tri_ok_rest(c, v[tri[t][0]], v[tri[t][1]], v[tri[t][2]]) &&
                   (!c->keep_area || 0.5 * fabs(qtm_tri_area2(v[tri[t][0]], v[tri[t][1]], v[tri[t][2]])) <= maxarea);
        if (good) {
            replace_region(c, slots, nold, np, pl, outer, back, oce, tri, np - 2);
            c->vt[u] = NONE;
            c->vt[w] = NONE;
            c->st->removed += 2;
            for (int j = 0; j < np; j++)
                push(c, pl[j]);
            return 1;
        }
        /* fan from the midpoint */
        double q[2] = {0.5 * (c->X[2 * u] + c->X[2 * w]), 0.5 * (c->X[2 * u + 1] + c->X[2 * w + 1])};
        good = 1;
        for (int j = 0; j < np && good; j++)
            good = tri_ok(c, q, v[j], v[(j + 1) % np]) &&
                   (!c->keep_area || 0.5 * fabs(qtm_tri_area2(q, v[j], v[(j + 1) % np])) <= maxarea);
        if (!good || np > nold)
            continue;
        int ft[QTM_POLY_MAX][3];
        for (int j = 0; j < np; j++) {
            ft[j][0] = np;
            ft[j][1] = j;
            ft[j][2] = (j + 1) % np;
        }
        pl[np] = u;
        c->X[2 * u] = q[0];
        c->X[2 * u + 1] = q[1];
        replace_region(c, slots, nold, np, pl, outer, back, oce, ft, np);
        c->vt[w] = NONE;
        c->st->removed++;
        push(c, u);
        for (int j = 0; j < np; j++)
            push(c, pl[j]);
        return 1;
    }
    return 0;
}

/* One sweep of improving flips over all live triangles. Returns the number of flips. */
static size_t flip_sweep(cz *c)
{
    uint32_t *T = c->T, *nb = c->nb;
    const double *X = c->X;
    size_t flips = 0;
    for (uint32_t t1 = 0; t1 < c->nt; t1++) {
        if (T[3 * t1] == NONE || c->tclean[t1])
            continue;
        int flipped = 0;
        for (unsigned e = 0; e < 3; e++) {
            uint32_t t2 = nb[3 * t1 + e];
            if (t2 == NONE || t2 < t1 || (c->ce && c->ce[3 * t1 + e] != NONE))
                continue; /* the boundary, a segment edge, or seen from t2 */
            if (c->attr && c->attr[t1] != c->attr[t2])
                continue;
            uint32_t a = T[3 * t1 + e], b = T[3 * t1 + (e + 1) % 3], d1 = T[3 * t1 + (e + 2) % 3];
            unsigned f = corner_of(T, t2, b);
            if (T[3 * t2 + (f + 1) % 3] != a)
                continue; /* cannot happen */
            uint32_t d2 = T[3 * t2 + (f + 2) % 3];
            double old = fmax(tri_aspect_idx(c, a, b, d1), tri_aspect_idx(c, b, a, d2));
            double nw = fmax(tri_aspect_idx(c, a, d2, d1), tri_aspect_idx(c, b, d1, d2));
            if (!(nw < old * (1.0 - 1e-9)))
                continue;
            if (!tri_ok(c, &X[2 * a], &X[2 * d2], &X[2 * d1]) || !tri_ok(c, &X[2 * b], &X[2 * d1], &X[2 * d2]))
                continue;
            if (c->keep_area) {
                double big = fmax(tri_area_idx(c, a, b, d1), tri_area_idx(c, b, a, d2));
                if (!(tri_area_idx(c, a, d2, d1) <= big) || !(tri_area_idx(c, b, d1, d2) <= big))
                    continue;
            }
            if (c->ce) {
                /* the four outer edges keep their constraint ids (the diagonal is free) */
                uint32_t c1 = c->ce[3 * t1 + (e + 1) % 3], c2 = c->ce[3 * t1 + (e + 2) % 3];
                uint32_t c3 = c->ce[3 * t2 + (f + 1) % 3], c4 = c->ce[3 * t2 + (f + 2) % 3];
                c->ce[3 * t1] = c3, c->ce[3 * t1 + 1] = NONE, c->ce[3 * t1 + 2] = c2;
                c->ce[3 * t2] = c1, c->ce[3 * t2 + 1] = NONE, c->ce[3 * t2 + 2] = c4;
            }
            uint32_t n1 = nb[3 * t1 + (e + 1) % 3], n2 = nb[3 * t1 + (e + 2) % 3];
            uint32_t n3 = nb[3 * t2 + (f + 1) % 3], n4 = nb[3 * t2 + (f + 2) % 3];
            /* t1 = (a, d2, d1), t2 = (b, d1, d2) */
            T[3 * t1] = a, T[3 * t1 + 1] = d2, T[3 * t1 + 2] = d1;
            nb[3 * t1] = n3, nb[3 * t1 + 1] = t2, nb[3 * t1 + 2] = n2;
            T[3 * t2] = b, T[3 * t2 + 1] = d1, T[3 * t2 + 2] = d2;
            nb[3 * t2] = n1, nb[3 * t2 + 1] = t1, nb[3 * t2 + 2] = n4;
            if (n3 != NONE)
                for (unsigned k = 0; k < 3; k++)
                    if (nb[3 * n3 + k] == t2)
                        nb[3 * n3 + k] = t1;
            if (n1 != NONE)
                for (unsigned k = 0; k < 3; k++)
                    if (nb[3 * n1 + k] == t1)
                        nb[3 * n1 + k] = t2;
            c->vt[a] = t1;
            c->vt[b] = t2;
            c->vt[d1] = t1;
            c->vt[d2] = t1;
            push(c, a);
            push(c, b);
            push(c, d1);
            push(c, d2);
            touch(c, t1);
            touch(c, t2);
            flips++;
            flipped = 1;
            break; /* t1 changed: go on with the next triangle */
        }
        if (!flipped)
            c->tclean[t1] = 1;
    }
    return flips;
}

/* One sweep of smoothing: each interior Steiner vertex (in index order) moves to the
 * centroid of its link when that keeps every triangle of its star exactly
 * counterclockwise and within the requirements, and lowers the star's largest aspect
 * ratio by a relative 1e-9 or more. Returns the number of moves. */
static size_t smooth_sweep(cz *c)
{
    uint32_t tris[MAX_STAR + 1], link[MAX_STAR + 2];
    unsigned cor[MAX_STAR + 1];
    int bnd;
    double *X = c->X;
    size_t moved = 0;
    for (uint32_t u = (uint32_t)c->n_input; u < c->nv; u++) {
        if (c->vt[u] == NONE || c->inq[u] == 2 || c->vclean[u])
            continue;
        c->vclean[u] = 1; /* cleared below (touch) when u moves */
        int d = star(c, u, tris, cor, link, &bnd);
        if (d < 3 || bnd)
            continue;
        if (!spoke_free(c, d, tris, cor))
            continue; /* on a segment: stays put */
        double old = 0.0, q[2] = {0.0, 0.0}, bigarea = 0.0;
        for (int j = 0; j < d; j++) {
            const double *a = &X[2 * link[j]], *b = &X[2 * link[(j + 1) % d]];
            old = fmax(old, aspect3(&X[2 * u], a, b));
            bigarea = fmax(bigarea, 0.5 * fabs(qtm_tri_area2(&X[2 * u], a, b)));
            q[0] += a[0];
            q[1] += a[1];
        }
        q[0] /= d;
        q[1] /= d;
        double nw = 0.0;
        int ok = 1;
        for (int j = 0; j < d && ok; j++) {
            const double *a = &X[2 * link[j]], *b = &X[2 * link[(j + 1) % d]];
            ok = tri_ok(c, q, a, b) && (!c->keep_area || 0.5 * fabs(qtm_tri_area2(q, a, b)) <= bigarea);
            nw = fmax(nw, aspect3(q, a, b));
        }
        if (!ok || !(nw < old * (1.0 - 1e-9)) || !isfinite(q[0]) || !isfinite(q[1]))
            continue;
        X[2 * u] = q[0];
        X[2 * u + 1] = q[1];
        for (int j = 0; j < d; j++)
            touch(c, tris[j]);
        moved++;
        push(c, u);
        for (int j = 0; j < d; j++)
            push(c, link[j]);
    }
    return moved;
}

/* Neighbours from the vertex -> corner incidence (CSR): the twin of edge v -> a of a
 * triangle at v is the edge a -> v of another triangle at v, so each vertex matches the
 * edges leaving it within its own (short, contiguous) list. Also locks every vertex
 * whose triangles are not one fan (more than one boundary edge leaves it: a pinch point
 * of the domain, where two parts touch), since walking its star from vt[v] would not
 * see them all; removals elsewhere keep the domain, so checking once is enough. With
 * p->fix_boundary every vertex on the boundary is locked too (a window of a larger
 * mesh, src/improve/coarsen_window.h: its boundary is shared with other triangles).
 * Returns -1 out of memory, -2 for a mesh that is not an oriented manifold (a repeated
 * corner, an edge used twice the same way or by three triangles), -3 cancelled. */
static int build_adjacency(cz *c)
{
    size_t nv = c->nv, nt = c->nt;
    const uint32_t *T = c->T;
    /* corner counts and offsets fit 32 bits: 3 nt < 2^32 (qtm_coarsen checks nt) */
    uint32_t *start = calloc(nv + 1, sizeof *start);
    uint32_t *inc = malloc((nt > 0 ? 3 * nt : 1) * sizeof *inc); /* 3 t + corner */
    if (!start || !inc) {
        free(start);
        free(inc);
        return -1;
    }
    qtm__huge_hint(inc, 3 * nt * sizeof *inc);
    for (size_t k = 0; k < 3 * nt; k++)
        start[T[k] + 1]++;
    size_t maxdeg = 0;
    for (size_t v = 0; v < nv; v++) {
        if (start[v + 1] > maxdeg)
            maxdeg = start[v + 1];
        start[v + 1] += start[v];
    }
    for (size_t k = 0; k < 3 * nt; k++)
        inc[start[T[k]]++] = (uint32_t)k;
    for (size_t v = nv; v > 0; v--)
        start[v] = start[v - 1];
    start[0] = 0;
    uint32_t *nx = malloc((maxdeg ? 2 * maxdeg : 1) * sizeof *nx), *pv = nx + maxdeg;
    if (!nx) {
        free(start);
        free(inc);
        return -1;
    }
    int rc = 0;
    for (size_t v = 0; v < nv && !rc; v++) {
        if (qtm__tick(c->ctx, "coarsen", 0.0)) { /* a pass over millions of vertices */
            rc = -3;
            break;
        }
        size_t k0 = start[v], deg = start[v + 1] - k0, open = 0;
        c->vt[v] = deg ? inc[k0] / 3 : NONE;
        for (size_t j = 0; j < deg; j++) {
            uint32_t h = inc[k0 + j], t = h / 3, i = h % 3;
            nx[j] = T[3 * t + (i + 1) % 3];
            pv[j] = T[3 * t + (i + 2) % 3];
            if (nx[j] == v || pv[j] == v || nx[j] == pv[j])
                rc = -2; /* repeated corner */
        }
        for (size_t j = 0; j < deg && !rc; j++) {
            uint32_t twin = NONE;
            for (size_t l = 0; l < deg; l++) {
                if (pv[l] == nx[j]) {
                    if (twin != NONE)
                        rc = -2; /* three triangles on one edge */
                    twin = inc[k0 + l] / 3;
                }
                if (l != j && nx[l] == nx[j])
                    rc = -2; /* edge v -> a twice the same way: a fold */
            }
            c->nb[inc[k0 + j]] = twin; /* edge index = corner of v */
            open += twin == NONE;
        }
        if (open > 1 || (open && c->p->fix_boundary))
            c->inq[v] = 2;
    }
    free(nx);
    free(start);
    free(inc);
    return rc;
}

static qtm_key edge_key(uint32_t a, uint32_t b)
{
    return a < b ? (qtm_key)a << 32 | b : (qtm_key)b << 32 | a;
}

/* ce[] from the segment edges m->edges: each half-edge of a triangle looks its
 * undirected edge up in the sorted edge keys. The ends of a record that is repeated or
 * is no edge of any triangle are locked (removing them would leave a stale record).
 * Returns -1 out of memory. */
static int build_constraints(cz *c, const qtm_mesh *m)
{
    size_t ne = m->nedges;
    qtm_key *key = malloc((ne ? ne : 1) * sizeof *key), *sorted = malloc((ne ? ne : 1) * sizeof *sorted);
    uint32_t *id = malloc((ne ? ne : 1) * sizeof *id);
    uint8_t *seen = calloc(ne ? ne : 1, 1);
    int rc = key && sorted && id && seen ? 0 : -1;
    for (size_t k = 0; k < ne && !rc; k++) {
        key[k] = edge_key(c->E[2 * k], c->E[2 * k + 1]);
        id[k] = (uint32_t)k;
    }
    if (!rc)
        rc = qtm_key_sort_index(key, id, ne, 64); /* stable: equal keys by record */
    for (size_t k = 0; k < ne && !rc; k++)
        sorted[k] = key[id[k]];
    for (size_t k = 0; !rc && k + 1 < ne; k++)
        if (sorted[k] == sorted[k + 1]) {
            c->inq[c->E[2 * id[k]]] = 2;
            c->inq[c->E[2 * id[k] + 1]] = 2;
        }
    for (size_t t = 0; t < c->nt && !rc; t++)
        for (unsigned e = 0; e < 3; e++) {
            ptrdiff_t at = qtm_key_find(sorted, ne, edge_key(c->T[3 * t + e], c->T[3 * t + (e + 1) % 3]));
            c->ce[3 * t + e] = at < 0 ? NONE : id[at];
            if (at >= 0)
                seen[id[at]] = 1;
        }
    for (size_t k = 0; k < ne && !rc; k++)
        if (!seen[k] && c->E[2 * k] < c->nv && c->E[2 * k + 1] < c->nv) {
            c->inq[c->E[2 * k]] = 2;
            c->inq[c->E[2 * k + 1]] = 2;
        }
    free(key);
    free(sorted);
    free(id);
    free(seen);
    return rc;
}

/* Squeezes out removed triangles and vertices. */
static void compact(cz *c, qtm_mesh *m, uint32_t *newidx)
{
    size_t nv = 0;
    for (size_t v = 0; v < c->nv; v++) {
        if (v < c->n_input || c->vt[v] != NONE) {
            newidx[v] = (uint32_t)nv;
            if (nv != v) {
                m->coords[2 * nv] = m->coords[2 * v];
                m->coords[2 * nv + 1] = m->coords[2 * v + 1];
                if (m->vert_marker)
                    m->vert_marker[nv] = m->vert_marker[v];
            }
            nv++;
        } else {
            newidx[v] = NONE;
        }
    }
    size_t ne = 0;
    for (size_t t = 0; t < c->nt; t++) {
        if (c->T[3 * t] == NONE)
            continue;
        for (unsigned e = 0; e < 3; e++)
            c->T[3 * ne + e] = newidx[c->T[3 * t + e]];
        if (m->elem_attr)
            m->elem_attr[ne] = m->elem_attr[t];
        ne++;
    }
    m->nv = nv;
    m->ne = ne;
    if (c->ce) {
        /* segment edges: drop merged-away records, renumber the rest */
        size_t k2 = 0;
        for (size_t k = 0; k < m->nedges; k++) {
            if (m->edges[2 * k] == NONE)
                continue;
            m->edges[2 * k2] = newidx[m->edges[2 * k]];
            m->edges[2 * k2 + 1] = newidx[m->edges[2 * k + 1]];
            if (m->edge_marker)
                m->edge_marker[k2] = m->edge_marker[k];
            k2++;
        }
        m->nedges = k2;
    }
}

/* What every mode's reduction shares: smoothing, edge collapse, the user's edge limit. */
static void common_params(const qtm_options *opt, int rounds, qtm_coarsen_params *p)
{
    memset(p, 0, sizeof *p);
    p->max_rounds = rounds;
    p->smooth = 1;
    p->collapse = 1;
    p->max_edge = opt->max_size > 0.0 ? opt->max_size : 0.0;
    qtm__size_of(opt, &p->size);
}

int qtm_coarsen_params_for(const qtm_options *opt, qtm_coarsen_params *p)
{
    common_params(opt, 4, p);
    switch (opt->guarantee) {
    case QTM_GUARANTEE_ASPECT:
        /* a hair below 4, so that any checker's rounding still sees <= 4 */
        p->max_aspect = 4.0 * (1.0 - 1e-12);
        return 0;
    case QTM_GUARANTEE_NONOBTUSE:
        /* exactly 2: the isosceles right triangles of these meshes have aspect ratio
         * 2 exactly (power-of-two coordinates), and rounding of other triangles is
         * far inside the 1e-12 the checker allows */
        p->max_aspect = 2.0;
        p->nonobtuse = 1;
        return 0;
    default:
        return -1;
    }
}

int qtm_coarsen_params_for_polygon(const qtm_options *opt, int keep_area, qtm_coarsen_params *p)
{
    common_params(opt, 12, p);
    if (opt->guarantee != QTM_GUARANTEE_ASPECT)
        return -1;
    /* Theorems 6-8's bound for triangles away from small input angles, a hair inside */
    p->max_aspect = 5.0 * (1.0 - 1e-12);
    p->min_angle_deg = atan(1.0 / 3.0) * (180.0 / 3.14159265358979323846) + 1e-10;
    p->keep_area = keep_area;
    return 0;
}

qtm_status qtm_coarsen(qtm_context *ctx, qtm_mesh *m, const qtm_coarsen_params *p, qtm_coarsen_stats *stats)
{
    qtm_coarsen_stats local;
    if (!stats)
        stats = &local;
    memset(stats, 0, sizeof *stats);
    if (!m || !p)
        return qtm__fail(ctx, QTM_ERR_USAGE, "coarsen: no mesh or no parameters");
    stats->nv_before = stats->nv_after = m->nv;
    stats->ne_before = stats->ne_after = m->ne;
    if (m->dim != 2 || m->npe != 3)
        return qtm__fail(ctx, QTM_ERR_USAGE, "coarsen: only 2D triangle meshes can be coarsened");
    if (!(p->max_aspect >= 1.0) || !(p->max_edge >= 0.0) || p->max_rounds < 1)
        return qtm__fail(ctx, QTM_ERR_USAGE, "coarsen: bad parameters (aspect %g, edge %g, rounds %d)", p->max_aspect,
                         p->max_edge, p->max_rounds);
    if (m->ne == 0 || m->ne >= NONE / 3 || m->nv >= BOUNDARY || m->n_input > m->nv || m->nedges >= BOUNDARY ||
        (m->nedges && !m->edges))
        return QTM_OK;
    for (size_t k = 0; k < 2 * m->nedges; k++)
        if (m->edges[k] >= m->nv)
            return qtm__fail(ctx, QTM_ERR_USAGE, "coarsen: segment edge corner %u out of range", m->edges[k]);
    for (size_t k = 0; k < 3 * m->ne; k++)
        if (m->elems[k] >= m->nv)
            return qtm__fail(ctx, QTM_ERR_USAGE, "coarsen: element corner %u out of range", m->elems[k]);
    CZ_TICK0;
    cz c;
    memset(&c, 0, sizeof c);
    c.ctx = ctx;
    c.p = p;
    c.st = stats;
    c.bound = p->max_aspect;
    c.edge2 = p->max_edge > 0.0 ? p->max_edge * p->max_edge * (1.0 - 1e-12) : 0.0;
    c.T = m->elems;
    c.X = m->coords;
    c.nt = m->ne;
    c.nv = m->nv;
    c.n_input = m->n_input;
    c.E = m->edges;
    c.em = m->edge_marker;
    c.attr = m->elem_attr;
    c.keep_area = p->keep_area;
    c.cos_min = p->min_angle_deg > 0.0 ? cos(p->min_angle_deg * (3.14159265358979323846 / 180.0)) : 2.0;
    if (m->nedges)
        c.ce = malloc(3 * c.nt * sizeof *c.ce);
    c.nb = malloc(3 * c.nt * sizeof *c.nb);
    c.vt = malloc(c.nv * sizeof *c.vt);
    c.queue = malloc(c.nv * sizeof *c.queue);
    c.inq = calloc(c.nv, 1);
    qtm_status st = QTM_OK;
    if (!c.nb || !c.vt || !c.queue || !c.inq || (m->nedges && !c.ce)) {
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "coarsen: out of memory for %zu triangles", c.nt);
        goto done;
    }
    qtm__huge_hint(c.nb, 3 * c.nt * sizeof *c.nb);
    qtm__huge_hint(c.ce, c.ce ? 3 * c.nt * sizeof *c.ce : 0);
    qtm__huge_hint(c.vt, c.nv * sizeof *c.vt);
    int rc = build_adjacency(&c);
    if (rc == -1) {
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "coarsen: out of memory for %zu triangles", c.nt);
        goto done;
    }
    if (rc == -2)
        goto done; /* not a manifold mesh: leave it alone */
    if (rc == -3) {
        st = qtm__fail(ctx, QTM_ERR_CANCELLED, "cancelled");
        goto done;
    }
    CZ_TICK("adjacency");
    if (c.ce && build_constraints(&c, m)) {
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "coarsen: out of memory for %zu segment edges", m->nedges);
        goto done;
    }
    /* allocated once the temporaries of the two tables above are freed, so that they
     * do not add to the peak */
    c.tclean = calloc(c.nt, 1);
    c.vclean = calloc(c.nv, 1);
    if (!c.tclean || !c.vclean) {
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "coarsen: out of memory for %zu triangles", c.nt);
        goto done;
    }
    CZ_TICK("segments");
    for (uint32_t v = (uint32_t)c.n_input; v < c.nv; v++)
        push(&c, v);
    for (int r = 0; r < p->max_rounds; r++) {
        size_t removed0 = stats->removed;
        while (c.qlen > 0) {
            uint32_t u = c.queue[c.qhead];
            if (c.qlen > PF_AHEAD) {
                /* prefetch the first triangle of a vertex a few pops ahead (no
                 * semantic effect: the order of work is unchanged) */
                uint32_t ua = c.queue[(c.qhead + PF_AHEAD) % c.nv], ta = c.vt[ua];
                if (ta != NONE) {
                    QTM_PREFETCH(&c.T[3 * (size_t)ta]);
                    QTM_PREFETCH(&c.nb[3 * (size_t)ta]);
                    if (c.ce)
                        QTM_PREFETCH(&c.ce[3 * (size_t)ta]);
                }
                QTM_PREFETCH(&c.X[2 * (size_t)ua]);
            }
            c.qhead = (c.qhead + 1) % c.nv;
            c.qlen--;
            c.inq[u] = 0; /* (locked vertices are never pushed) */
            /* from the second round on, a vertex that cannot go alone may go with a
             * neighbour (edge collapse); the first round's plain removals are the
             * cheap bulk of the work, and collapsing earlier gave larger meshes */
            if (!try_remove(&c, u) && p->collapse && r >= 1)
                try_collapse(&c, u);
            if (qtm__tick(ctx, "coarsen", (r + 0.5) / p->max_rounds)) {
                st = qtm__fail(ctx, QTM_ERR_CANCELLED, "cancelled");
                break;
            }
        }
        stats->rounds = r + 1;
        CZ_TICK("removal");
        if (st != QTM_OK)
            break;
        if (qtm__progress(ctx, "coarsen", (r + 1.0) / p->max_rounds)) {
            st = qtm__fail(ctx, QTM_ERR_CANCELLED, "cancelled");
            break;
        }
        if (r + 1 == p->max_rounds || (r > 0 && stats->removed == removed0))
            break;
        size_t f = flip_sweep(&c);
        stats->flips += f;
        size_t mv = p->smooth ? smooth_sweep(&c) : 0;
        stats->moved += mv;
        CZ_TICK("flip+smooth");
        if (f == 0 && mv == 0 && stats->removed == removed0)
            break;
    }
    if (st == QTM_OK && p->smooth) {
        /* quality only (no removal follows): improving flips, then smoothing */
        stats->flips += flip_sweep(&c);
        stats->moved += smooth_sweep(&c);
    }
    CZ_TICK("last sweep");
    compact(&c, m, c.queue);
    CZ_TICK("compact");
    stats->nv_after = m->nv;
    stats->ne_after = m->ne;
done:
    free(c.nb);
    free(c.vt);
    free(c.queue);
    free(c.inq);
    free(c.tclean);
    free(c.vclean);
    free(c.ce);
    return st;
}
