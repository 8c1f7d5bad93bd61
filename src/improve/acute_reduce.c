/* Edge collapse to an optimised position, with the link relaxed, and smoothing, for
 * acute meshes (acute_reduce.h, docs/theorem4.md Sec. 6). (Improving flips were tried:
 * in these meshes none ever lowered the worse aspect ratio of a pair.)
 *
 * Data: the element array itself (counterclockwise corners), nb[3t+e] = triangle across
 * edge e (corner e -> corner e+1) or NONE on the boundary, vt[v] = one live triangle at
 * v (NONE once removed). Dead triangles get a first corner of NONE and are squeezed
 * out at the end. Sweeps visit vertices and triangles in index order, so the output
 * depends only on the input mesh. */
#include "acute_reduce.h"
#include "../geom/predicates.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef QTM_ACUTE_REDUCE_TRACE /* development only: one line per round on stderr */
#include <stdio.h>
#endif

#define NONE UINT32_MAX
#define MAXD 20 /* star size limit: a merged star has at most this many triangles */

/* vertex kinds: which sides of the box a vertex lies on, and whether it is pinned */
enum { K_X0 = 1, K_X1 = 2, K_Y0 = 4, K_Y1 = 8, K_SIDES = 15, K_PIN = 16 };

typedef struct ar {
    qtm_context *ctx;
    double bound;   /* accepted aspect ratio of a new triangle */
    double edge2;   /* squared edge limit (0: none) */
    const qtm__size *size; /* the user's size field */
    uint32_t *T, *nb, *vt;
    double *X;
    uint8_t *kind;
    size_t nt, nv, n_input;
    double lo[2], hi[2];
    qtm_acute_reduce_stats *st;
    double relax;       /* a merged star this bad may still pass once its link moves */
    int relax_sweeps, relax_budget;
    double hopeless[4]; /* a relaxation still above hopeless[i] after sweep i stops */
    struct ring *rgp;   /* scratch of relax() */
    uint8_t *clean;     /* 1: v's collapses failed and nothing within two edges changed */
    uint32_t *seen, epoch; /* scratch of dirty(): vertices stamped in its current call */
    int cancelled;      /* the progress callback asked to stop */
    double frac;        /* progress reported to it */
} ar;

/* One star, counterclockwise: tri[j] has the centre at corner cor[j]; its opposite
 * edge is link[j] -> link[j+1]. Interior: n triangles, link closed (link[n] = link[0]);
 * boundary: n triangles and n + 1 link vertices. */
typedef struct star {
    int n, bnd;
    uint32_t tri[MAXD];
    unsigned cor[MAXD];
    uint32_t link[MAXD + 1];
} star;

static unsigned corner_of(const uint32_t *T, uint32_t t, uint32_t v)
{
    return (unsigned)(T[3 * t + 1] == v) + 2u * (unsigned)(T[3 * t + 2] == v);
}

/* Gathers the star of v; returns 0, or -1 when it has more than MAXD triangles.
 * The star starts at the triangle after vt[v] counterclockwise when v is interior,
 * at the clockwise-most one on the boundary. */
static int get_star(const ar *a, uint32_t v, star *s)
{
    const uint32_t *T = a->T, *nb = a->nb;
    uint32_t t0 = a->vt[v], t = t0;
    /* interior vertices (almost all): one walk counterclockwise from t0, then the
     * arrays start one later */
    s->n = 0;
    s->bnd = 0;
    for (;;) {
        if (s->n >= MAXD)
            return -1;
        unsigned i = corner_of(T, t, v);
        s->tri[s->n] = t;
        s->cor[s->n] = i;
        s->link[s->n] = T[3 * t + (i + 1) % 3];
        s->n++;
        uint32_t o = nb[3 * t + (i + 2) % 3];
        if (o == NONE)
            break; /* on the boundary: walk again from its clockwise end */
        if (o == t0) {
            int n = s->n;
            uint32_t tr = s->tri[0], lk = s->link[0];
            unsigned co = s->cor[0];
            for (int j = 0; j + 1 < n; j++) {
                s->tri[j] = s->tri[j + 1];
                s->cor[j] = s->cor[j + 1];
                s->link[j] = s->link[j + 1];
            }
            s->tri[n - 1] = tr;
            s->cor[n - 1] = co;
            s->link[n - 1] = lk;
            s->link[n] = s->link[0];
            return 0;
        }
        t = o;
    }
    t = t0;
    /* clockwise (across v -> next corner) to the boundary */
    for (int k = 0;; k++) {
        if (k > MAXD)
            return -1;
        uint32_t p = nb[3 * t + corner_of(T, t, v)];
        if (p == NONE)
            break;
        t = p;
    }
    uint32_t start = t;
    s->n = 0;
    s->bnd = 1;
    for (t = start;;) {
        if (s->n >= MAXD)
            return -1;
        unsigned i = corner_of(T, t, v);
        s->tri[s->n] = t;
        s->cor[s->n] = i;
        s->link[s->n] = T[3 * t + (i + 1) % 3];
        s->n++;
        uint32_t o = nb[3 * t + (i + 2) % 3];
        if (o == NONE) {
            s->link[s->n] = T[3 * t + (i + 2) % 3];
            return 0;
        }
        t = o;
    }
}

/* The vertices vs[0..nvs-1] moved or their stars changed: the collapse decisions of
 * every vertex within two edges of one of them are stale (a decision reads that far,
 * up to the links' stars). Each star of the first ring is walked once, however many
 * of the moved vertices it neighbours (a->seen, a->epoch). */
static void dirty(ar *a, const uint32_t *vs, int nvs)
{
    star s;
    uint32_t ring1[(MAXD + 2) * (MAXD + 2)];
    int n1 = 0;
    if (++a->epoch == 0) { /* wrapped: forget the old stamps */
        memset(a->seen, 0, a->nv * sizeof *a->seen);
        a->epoch = 1;
    }
    for (int i = 0; i < nvs; i++) {
        a->clean[vs[i]] = 0;
        if (get_star(a, vs[i], &s))
            continue;
        int n = s.bnd ? s.n + 1 : s.n;
        for (int j = 0; j < n; j++) {
            uint32_t x = s.link[j];
            if (a->seen[x] != a->epoch && n1 < (int)(sizeof ring1 / sizeof *ring1)) {
                a->seen[x] = a->epoch;
                ring1[n1++] = x;
            }
        }
    }
    for (int i = 0; i < n1; i++) {
        uint32_t x = ring1[i];
        a->clean[x] = 0;
        if (get_star(a, x, &s))
            continue;
        int n = s.bnd ? s.n + 1 : s.n;
        for (int k = 0; k < n; k++)
            a->clean[s.link[k]] = 0;
    }
}

/* Aspect ratio (longest^2 / twice the area) of p, q, r, or INFINITY when not
 * counterclockwise in floating point: the search's objective, not the acceptance test. */
static inline double asp(const double *p, const double *q, const double *r)
{
    double ux = q[0] - p[0], uy = q[1] - p[1], vx = r[0] - p[0], vy = r[1] - p[1];
    double ar2 = ux * vy - uy * vx;
    if (!(ar2 > 0.0))
        return INFINITY;
    double wx = r[0] - q[0], wy = r[1] - q[1];
    double l = ux * ux + uy * uy, m = vx * vx + vy * vy, n = wx * wx + wy * wy;
    if (m > l)
        l = m;
    if (n > l)
        l = n;
    return l / ar2;
}

/* The acceptance test of a new triangle: exactly counterclockwise, aspect ratio <=
 * bound in floating point (the bound is 1e-4 below 5/3, the rounding ~1e-15), every
 * edge within the user's limit. */
static int tri_ok(const ar *a, const double *p, const double *q, const double *r)
{
    if (qtm_pred_orient2d_inline(p, q, r) <= 0 || !(asp(p, q, r) <= a->bound))
        return 0;
    if (a->edge2 > 0.0) {
        const double *v[3] = {p, q, r};
        for (int i = 0; i < 3; i++) {
            double dx = v[(i + 1) % 3][0] - v[i][0], dy = v[(i + 1) % 3][1] - v[i][1];
            if (!(dx * dx + dy * dy <= a->edge2))
                return 0;
        }
    }
    return qtm__size_tri_ok(a->size, p, q, r);
}

/* The edges a moving vertex sees: triangles (p, e[2k], e[2k+1]). */
typedef struct fan {
    int n;
    const double *e[2 * (2 * MAXD)];
} fan;

/* The worst aspect ratio of the fan's triangles with apex p (INFINITY when one is not
 * counterclockwise): the search's inner loop. (Comparing the ratios by cross
 * multiplication instead of dividing was slower: it chains the iterations.) */
static double fan_worst(const fan *f, const double *p)
{
    double w = 0.0;
    for (int k = 0; k < f->n; k++) {
        double x = asp(p, f->e[2 * k], f->e[2 * k + 1]);
        w = x > w ? x : w;
    }
    return w;
}

/* A fan copied for one search (its edges stay put while p moves): coordinates side by
 * side and each far edge's squared length computed once. fan_worst_flat gives
 * exactly fan_worst's value (the same operations on the same numbers). */
typedef struct flat {
    int n;
    double ax[2 * MAXD], ay[2 * MAXD], bx[2 * MAXD], by[2 * MAXD], n2[2 * MAXD];
} flat;

static void flatten(const fan *f, flat *g)
{
    g->n = f->n;
    for (int k = 0; k < f->n; k++) {
        const double *q = f->e[2 * k], *r = f->e[2 * k + 1];
        double wx = r[0] - q[0], wy = r[1] - q[1];
        g->ax[k] = q[0];
        g->ay[k] = q[1];
        g->bx[k] = r[0];
        g->by[k] = r[1];
        g->n2[k] = wx * wx + wy * wy;
    }
}

static double fan_worst_flat(const flat *g, const double *p)
{
    double w = 0.0, px = p[0], py = p[1];
    for (int k = 0; k < g->n; k++) {
        double ux = g->ax[k] - px, uy = g->ay[k] - py, vx = g->bx[k] - px, vy = g->by[k] - py;
        double ar2 = ux * vy - uy * vx;
        double l = ux * ux + uy * uy, m = vx * vx + vy * vy, n = g->n2[k];
        if (m > l)
            l = m;
        if (n > l)
            l = n;
        double x = ar2 > 0.0 ? l / ar2 : INFINITY;
        w = x > w ? x : w;
    }
    return w;
}

/* fan_worst_flat at the 8 points (qx[d], qy[d]) at once: 8 independent chains per
 * triangle (measured 5% faster than 8 calls); each value is the one fan_worst_flat
 * gives, so the search is the same. */
static void fan_worst8(const flat *g, const double qx[8], const double qy[8], double w[8])
{
    for (int d = 0; d < 8; d++)
        w[d] = 0.0;
    for (int k = 0; k < g->n; k++) {
        double ax = g->ax[k], ay = g->ay[k], bx = g->bx[k], by = g->by[k], n = g->n2[k];
        for (int d = 0; d < 8; d++) {
            double ux = ax - qx[d], uy = ay - qy[d], vx = bx - qx[d], vy = by - qy[d];
            double ar2 = ux * vy - uy * vx;
            double l = ux * ux + uy * uy, m = vx * vx + vy * vy;
            l = m > l ? m : l;
            l = n > l ? n : l;
            double x = ar2 > 0.0 ? l / ar2 : INFINITY;
            w[d] = x > w[d] ? x : w[d];
        }
    }
}

static int fan_ok(const ar *a, const fan *f, const double *p)
{
    for (int k = 0; k < f->n; k++)
        if (!tri_ok(a, p, f->e[2 * k], f->e[2 * k + 1]))
            return 0;
    return 1;
}

#ifdef QTM_ACUTE_REDUCE_TRACE
static size_t n_evals, n_tris, n_dry, n_smooth;
#endif
/* Pattern search for the position p minimising the worst aspect ratio of the fan.
 * Each triangle's sublevel sets in p are convex (a half-plane and two disks,
 * docs/acute-tiles.md), so the worst one is quasi-convex and a descent does not get
 * trapped in a false minimum. axis: -1 free, 0 moves x only (a vertex on a
 * horizontal side), 1 moves y only. Returns the worst aspect ratio at the final p. */
static double optimise(const fan *f, double p[2], int axis, double h, double hmin, int budget)
{
    static const double D[8][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1},
                                   {0.70710678, 0.70710678}, {-0.70710678, 0.70710678},
                                   {-0.70710678, -0.70710678}, {0.70710678, -0.70710678}};
    flat g;
    flatten(f, &g);
    double best = fan_worst_flat(&g, p);
    while (budget > 0 && h > hmin) {
        double bq[2] = {p[0], p[1]}, bf = best;
        int nd = axis < 0 ? 8 : 2;
        double qx[8], qy[8], val[8];
        for (int d = 0; d < nd; d++) {
            qx[d] = p[0];
            qy[d] = p[1];
            if (axis < 0) {
                qx[d] += h * D[d][0];
                qy[d] += h * D[d][1];
            } else if (axis == 0) {
                qx[d] += d ? -h : h;
            } else {
                qy[d] += d ? -h : h;
            }
        }
        if (nd == 8)
            fan_worst8(&g, qx, qy, val);
        else
            for (int d = 0; d < nd; d++)
                val[d] = fan_worst_flat(&g, (const double[2]){qx[d], qy[d]});
        for (int d = 0; d < nd; d++) {
            double x = val[d];
#ifdef QTM_ACUTE_REDUCE_TRACE
            n_evals++;
            n_tris += (size_t)f->n;
#endif
            budget--;
            if (x < bf) {
                bf = x;
                bq[0] = qx[d];
                bq[1] = qy[d];
            }
        }
        if (bf < best) {
            best = bf;
            p[0] = bq[0];
            p[1] = bq[1];
            h *= 1.25;
        } else {
            h *= 0.5;
        }
    }
    return best;
}

/* How a vertex may move: -1 anywhere, 0 along x (on a bottom or top side), 1 along
 * y, 2 not at all (an input point or a corner). */
static int freedom(const ar *a, uint32_t v)
{
    uint8_t k = a->kind[v];
    if (k & K_PIN)
        return 2;
    if (k & (K_X0 | K_X1))
        return 1;
    if (k & (K_Y0 | K_Y1))
        return 0;
    return -1;
}

static int rank_of(int fr)
{
    return fr == 2 ? 3 : fr == -1 ? 1 : 2;
}

/* t's neighbour pointer that pointed to old now points to new_ (t may be NONE) */
static void repoint(ar *a, uint32_t t, uint32_t old, uint32_t new_)
{
    if (t == NONE)
        return;
    for (unsigned k = 0; k < 3; k++)
        if (a->nb[3 * t + k] == old) {
            a->nb[3 * t + k] = new_;
            return;
        }
}

/* Removes triangle t, whose corners are u, w (the collapsing edge) and c: its
 * neighbours across (w, c) and (c, u) become each other's; c keeps a live triangle. */
static void unlink_tri(ar *a, uint32_t t, uint32_t u, uint32_t w)
{
    uint32_t A = NONE, B = NONE, c = NONE;
    for (unsigned e = 0; e < 3; e++) {
        uint32_t p = a->T[3 * t + e], q = a->T[3 * t + (e + 1) % 3];
        if ((p == u && q == w) || (p == w && q == u))
            continue;
        if (p == w || q == w)
            A = a->nb[3 * t + e];
        else
            B = a->nb[3 * t + e];
        if (p != u && p != w)
            c = p;
    }
    repoint(a, A, t, B);
    repoint(a, B, t, A);
    a->vt[c] = A != NONE ? A : B;
    a->T[3 * t] = NONE;
}

static void fan_add(fan *f, const ar *a, uint32_t p, uint32_t q)
{
    f->e[2 * f->n] = &a->X[2 * (size_t)p];
    f->e[2 * f->n + 1] = &a->X[2 * (size_t)q];
    f->n++;
}

static int has_vertex(const ar *a, uint32_t t, uint32_t v)
{
    return a->T[3 * t] == v || a->T[3 * t + 1] == v || a->T[3 * t + 2] == v;
}

/* The corner of t that is neither u nor w. */
static uint32_t third(const ar *a, uint32_t t, uint32_t u, uint32_t w)
{
    for (unsigned k = 0; k < 3; k++)
        if (a->T[3 * t + k] != u && a->T[3 * t + k] != w)
            return a->T[3 * t + k];
    return NONE;
}

/* t would be removed with an edge at c whose other two edges are both boundary: c
 * would lose its last triangle */
static int ear(const ar *a, uint32_t t, uint32_t u, uint32_t w)
{
    int nbnd = 0;
    for (unsigned e = 0; e < 3; e++) {
        uint32_t p = a->T[3 * t + e], q = a->T[3 * t + (e + 1) % 3];
        if ((p == u && q == w) || (p == w && q == u))
            continue;
        nbnd += a->nb[3 * t + e] == NONE;
    }
    return nbnd == 2;
}

static int in_list(const uint32_t *l, int n, uint32_t v)
{
    for (int i = 0; i < n; i++)
        if (l[i] == v)
            return 1;
    return 0;
}

/* The movable link vertices of a merged star, with local positions and their fans
 * as they will be after the collapse (pointers into pos, the new vertex's p, or X). */
typedef struct ring {
    int n;
    uint32_t id[MAXD + 1];
    int axis[MAXD + 1];
    double pos[MAXD + 1][2];
    fan f[MAXD + 1];
} ring;

static const double *ring_ptr(const ar *a, const ring *rg, uint32_t v, uint32_t u, uint32_t w, const double *p)
{
    if (v == u || v == w)
        return p;
    for (int k = 0; k < rg->n; k++)
        if (rg->id[k] == v)
            return rg->pos[k];
    return &a->X[2 * (size_t)v];
}

/* Collapse u-w with its link vertices free to move as well: alternate searches for
 * p and for each link vertex (a few sweeps). Returns the ring (in a's scratch) when
 * every triangle of the new stars passes tri_ok, else NULL. f is p's fan; it is
 * re-pointed at the local positions. */
static ring *relax(ar *a, uint32_t u, uint32_t w, const uint32_t tw[2], fan *f, double p[2], int fu, double len)
{
    ring *rg = a->rgp;
    rg->n = 0;
    uint32_t lk[2 * MAXD];
    int nl = 0;
    /* the link vertices, from p's fan (its edges are consecutive link pairs) */
    for (int k = 0; k < f->n; k++)
        for (int e = 0; e < 2; e++) {
            uint32_t v = (uint32_t)((f->e[2 * k + e] - a->X) / 2);
            if (!in_list(lk, nl, v))
                lk[nl++] = v;
        }
    for (int k = 0; k < nl; k++)
        if (freedom(a, lk[k]) != 2) {
            rg->id[rg->n] = lk[k];
            rg->axis[rg->n] = freedom(a, lk[k]);
            rg->pos[rg->n][0] = a->X[2 * (size_t)lk[k]];
            rg->pos[rg->n][1] = a->X[2 * (size_t)lk[k] + 1];
            rg->n++;
        }
    if (rg->n == 0)
        return NULL;
    for (int k = 0; k < f->n; k++)
        for (int e = 0; e < 2; e++) {
            uint32_t v = (uint32_t)((f->e[2 * k + e] - a->X) / 2);
            f->e[2 * k + e] = ring_ptr(a, rg, v, u, w, p);
        }
    for (int k = 0; k < rg->n; k++) {
        star s;
        if (get_star(a, rg->id[k], &s))
            return NULL;
        fan *g = &rg->f[k];
        g->n = 0;
        for (int j = 0; j < s.n; j++) {
            if (s.tri[j] == tw[0] || s.tri[j] == tw[1])
                continue;
            g->e[2 * g->n] = ring_ptr(a, rg, s.link[j], u, w, p);
            g->e[2 * g->n + 1] = ring_ptr(a, rg, s.link[j + 1], u, w, p);
            g->n++;
        }
    }
    for (int it = 0; it < a->relax_sweeps; it++) {
        double worst = 0.0;
        if (fu != 2)
            worst = optimise(f, p, fu, 0.05 * len, 1e-3 * len, a->relax_budget);
        else
            worst = fan_worst(f, p);
        for (int k = 0; k < rg->n; k++) {
            double x = optimise(&rg->f[k], rg->pos[k], rg->axis[k], 0.05 * len, 1e-3 * len, a->relax_budget);
            if (x > worst)
                worst = x;
        }
        if (worst <= a->bound)
            break;
        if (it < 4 && worst > a->hopeless[it])
            break;
    }
    if (!fan_ok(a, f, p))
        return NULL;
    for (int k = 0; k < rg->n; k++)
        if (!fan_ok(a, &rg->f[k], rg->pos[k]))
            return NULL;
    return rg;
}

/* Collapses the edge x-y into one vertex at the best position its constraints allow
 * (the more constrained end point stays, the other is removed). Returns 1 when done;
 * 0 (nothing changed) when the merged star is not a disk, would pinch or leave the
 * boundary, or has a triangle that fails tri_ok wherever the vertex goes. sx is x's
 * current star (the caller has it). */
static int try_collapse(ar *a, uint32_t x, const star *sx, uint32_t y, int budget, double *w0)
{
    if (w0)
        *w0 = INFINITY;
    uint32_t u = y, w = x; /* default: the visited vertex x goes */
    if (rank_of(freedom(a, x)) > rank_of(freedom(a, y))) {
        u = x;
        w = y;
    }
    int fu = freedom(a, u), fw = freedom(a, w);
    if (fw == 2)
        return 0;
    star su, sw;
    if (u == x)
        su = *sx;
    else if (get_star(a, u, &su))
        return 0;
    if (w == x)
        sw = *sx;
    else if (get_star(a, w, &sw))
        return 0;
    uint32_t tw[2] = {NONE, NONE};
    int ntw = 0;
    for (int j = 0; j < su.n; j++)
        if (has_vertex(a, su.tri[j], w) && ntw < 2)
            tw[ntw++] = su.tri[j];
    if (ntw == 0)
        return 0;
    int bedge = ntw == 1;
    if (sw.bnd && !bedge)
        return 0; /* a boundary vertex pulled inside, or the domain pinched */
    if (bedge && !(a->kind[u] & a->kind[w] & K_SIDES))
        return 0;
    uint32_t cs[2] = {NONE, NONE};
    for (int k = 0; k < ntw; k++) {
        if (ear(a, tw[k], u, w))
            return 0;
        cs[k] = third(a, tw[k], u, w);
    }
    /* link condition: u and w have no common neighbour but the third corners */
    int nlu = su.bnd ? su.n + 1 : su.n, nlw = sw.bnd ? sw.n + 1 : sw.n;
    for (int j = 0; j < nlu; j++) {
        uint32_t v = su.link[j];
        if (v != w && v != cs[0] && v != cs[1] && in_list(sw.link, nlw, v))
            return 0;
    }
    fan f;
    f.n = 0;
    for (int j = 0; j < su.n; j++)
        if (su.tri[j] != tw[0] && su.tri[j] != tw[1])
            fan_add(&f, a, su.link[j], su.link[j + 1]);
    for (int j = 0; j < sw.n; j++)
        if (sw.tri[j] != tw[0] && sw.tri[j] != tw[1])
            fan_add(&f, a, sw.link[j], sw.link[j + 1]);
    if (f.n > MAXD)
        return 0;
    const double *pu = &a->X[2 * (size_t)u], *pw = &a->X[2 * (size_t)w];
    double p[2] = {pu[0], pu[1]};
    double dx = pw[0] - pu[0], dy = pw[1] - pu[1], len = sqrt(dx * dx + dy * dy);
    double worst;
    if (fu == 2) {
        worst = fan_worst(&f, p);
    } else {
        if (fu == fw) { /* both free, or both on one side: start halfway */
            p[0] = 0.5 * (pu[0] + pw[0]);
            p[1] = 0.5 * (pu[1] + pw[1]);
            if (fu >= 0)
                p[1 - fu] = pu[1 - fu]; /* the side's coordinate, exactly */
        }
        worst = optimise(&f, p, fu, 0.25 * len, 1e-3 * len, budget);
    }
    if (w0) { /* a dry run: how bad the merged star is before its link moves */
        *w0 = worst;
        return 0;
    }
    a->st->attempts++;
    ring *rg = NULL;
    if (!(worst <= a->bound) || !fan_ok(a, &f, p)) {
        /* the merged star alone is too tight (always, in a regular mesh): let its
         * link vertices move too */
        if (!(worst <= a->relax) || !(rg = relax(a, u, w, tw, &f, p, fu, len)))
            return 0;
    }
    /* apply: w's triangles (but the removed ones) get u, the two go, u moves */
    for (int j = 0; j < sw.n; j++) {
        uint32_t t = sw.tri[j];
        if (t != tw[0] && t != tw[1])
            a->T[3 * t + sw.cor[j]] = u;
    }
    for (int k = 0; k < ntw; k++)
        unlink_tri(a, tw[k], u, w);
    a->X[2 * (size_t)u] = p[0];
    a->X[2 * (size_t)u + 1] = p[1];
    if (rg) {
        for (int k = 0; k < rg->n; k++) {
            a->X[2 * (size_t)rg->id[k]] = rg->pos[k][0];
            a->X[2 * (size_t)rg->id[k] + 1] = rg->pos[k][1];
        }
        a->st->moves += (size_t)rg->n;
    }
    a->vt[w] = NONE;
    a->vt[u] = NONE;
    for (int j = 0; j < su.n && a->vt[u] == NONE; j++)
        if (su.tri[j] != tw[0] && su.tri[j] != tw[1])
            a->vt[u] = su.tri[j];
    for (int j = 0; j < sw.n && a->vt[u] == NONE; j++)
        if (sw.tri[j] != tw[0] && sw.tri[j] != tw[1])
            a->vt[u] = sw.tri[j];
    a->st->collapses++;
    uint32_t moved[MAXD + 2];
    int nm = 0;
    moved[nm++] = u;
    if (rg)
        for (int k = 0; k < rg->n; k++)
            moved[nm++] = rg->id[k];
    dirty(a, moved, nm);
    return 1;
}

/* Moves v to where the worst triangle of its star is best, if that is a strict gain. */
static int try_move(ar *a, uint32_t v, int budget)
{
    int fr = freedom(a, v);
    if (fr == 2)
        return 0;
    star s;
    if (get_star(a, v, &s))
        return 0;
    fan f;
    f.n = 0;
    double *pv = &a->X[2 * (size_t)v], hmin2 = INFINITY;
    for (int j = 0; j < s.n; j++) {
        fan_add(&f, a, s.link[j], s.link[j + 1]);
        const double *q = &a->X[2 * (size_t)s.link[j]];
        double d2 = (q[0] - pv[0]) * (q[0] - pv[0]) + (q[1] - pv[1]) * (q[1] - pv[1]);
        if (d2 < hmin2)
            hmin2 = d2;
    }
    double old = fan_worst(&f, pv), h = 0.1 * sqrt(hmin2);
    double p[2] = {pv[0], pv[1]};
    double now = optimise(&f, p, fr, h, 1e-3 * h, budget);
    if (!(now < old - 1e-9) || !fan_ok(a, &f, p))
        return 0;
    pv[0] = p[0];
    pv[1] = p[1];
    a->st->moves++;
    dirty(a, &v, 1);
    return 1;
}

/* One pass of collapses: each live, movable vertex tries its edges shortest first. */
/* One pass of collapses: each live, movable vertex ranks its edges by how bad the
 * merged star is before its link moves (a cheap dry run) and tries the best few
 * that are not hopeless (measured: above 2.35, almost none succeeds). */
static size_t collapse_sweep(ar *a, int tries, int budget)
{
    size_t done = 0;
    for (size_t v = 0; v < a->nv && !a->cancelled; v++) {
        /* a cancellation point every 4096 vertices (a pass takes seconds) */
        if (qtm__tick(a->ctx, "reduce", a->frac)) {
            a->cancelled = 1;
            break;
        }
        if (a->vt[v] == NONE || freedom(a, (uint32_t)v) == 2 || a->clean[v])
            continue;
        star s;
        if (get_star(a, (uint32_t)v, &s))
            continue;
        int nl = s.bnd ? s.n + 1 : s.n;
        uint32_t cand[MAXD + 1];
        double key[MAXD + 1];
        for (int j = 0; j < nl; j++) {
            double x;
#ifdef QTM_ACUTE_REDUCE_TRACE
            size_t e0 = n_evals;
#endif
            try_collapse(a, (uint32_t)v, &s, s.link[j], budget, &x);
#ifdef QTM_ACUTE_REDUCE_TRACE
            n_dry += n_evals - e0;
#endif
            int i = j;
            while (i > 0 && key[i - 1] > x) {
                key[i] = key[i - 1];
                cand[i] = cand[i - 1];
                i--;
            }
            key[i] = x;
            cand[i] = s.link[j];
        }
        int ok = 0;
        for (int j = 0; j < nl && j < tries && !ok && key[j] <= a->relax; j++)
            ok = try_collapse(a, (uint32_t)v, &s, cand[j], budget, NULL); /* s: unchanged until one succeeds */
        done += (size_t)ok;
        if (!ok)
            a->clean[v] = 1;
    }
    return done;
}

static size_t smooth_sweep(ar *a, int budget)
{
    size_t done = 0;
    for (size_t v = 0; v < a->nv && !a->cancelled; v++) {
        if (qtm__tick(a->ctx, "reduce", a->frac)) {
            a->cancelled = 1;
            break;
        }
#ifdef QTM_ACUTE_REDUCE_TRACE
        size_t e0 = n_evals;
#endif
        if (a->vt[v] != NONE)
            done += (size_t)try_move(a, (uint32_t)v, budget);
#ifdef QTM_ACUTE_REDUCE_TRACE
        n_smooth += n_evals - e0;
#endif
    }
    return done;
}

/* nb and vt from the elements: triangles per vertex in one array (counting sort),
 * then each edge's twin among the triangles of its end point. Returns 0, -1 out of
 * memory, -2 not a manifold triangulation. */
static int build_adjacency(ar *a)
{
    size_t nv = a->nv, nt = a->nt;
    uint32_t *off = calloc(nv + 1, sizeof *off), *lst = malloc((3 * nt + 1) * sizeof *lst);
    if (!off || !lst) {
        free(off);
        free(lst);
        return -1;
    }
    for (size_t i = 0; i < 3 * nt; i++)
        off[a->T[i] + 1]++;
    for (size_t v = 0; v < nv; v++)
        off[v + 1] += off[v];
    for (size_t t = 0; t < nt; t++)
        for (unsigned k = 0; k < 3; k++)
            lst[off[a->T[3 * t + k]]++] = (uint32_t)t;
    for (size_t v = nv; v > 0; v--)
        off[v] = off[v - 1];
    off[0] = 0;
    int rc = 0;
    for (size_t v = 0; v < nv; v++)
        a->vt[v] = off[v + 1] > off[v] ? lst[off[v]] : NONE;
    for (size_t t = 0; t < nt && !rc; t++)
        for (unsigned k = 0; k < 3; k++) {
            uint32_t p = a->T[3 * t + k], q = a->T[3 * t + (k + 1) % 3], found = NONE;
            int count = 0;
            for (uint32_t i = off[q]; i < off[q + 1]; i++) {
                uint32_t s = lst[i];
                unsigned j = corner_of(a->T, s, q);
                if (a->T[3 * s + (j + 1) % 3] == p) {
                    found = s;
                    count++;
                }
            }
            if (count > 1) {
                rc = -2;
                break;
            }
            a->nb[3 * t + k] = found;
        }
    free(off);
    free(lst);
    return rc;
}

/* Side bits and pins; every vertex of a boundary edge must lie on a side. */
static int classify(ar *a)
{
    for (size_t v = 0; v < a->nv; v++) {
        const double *p = &a->X[2 * v];
        uint8_t k = (uint8_t)((p[0] == a->lo[0]) * K_X0 | (p[0] == a->hi[0]) * K_X1 |
                              (p[1] == a->lo[1]) * K_Y0 | (p[1] == a->hi[1]) * K_Y1);
        int sides = (k & K_X0) + ((k & K_X1) >> 1) + ((k & K_Y0) >> 2) + ((k & K_Y1) >> 3);
        if (v < a->n_input || sides >= 2)
            k |= K_PIN;
        a->kind[v] = k;
    }
    for (size_t t = 0; t < a->nt; t++)
        for (unsigned e = 0; e < 3; e++)
            if (a->nb[3 * t + e] == NONE) {
                uint32_t p = a->T[3 * t + e], q = a->T[3 * t + (e + 1) % 3];
                if (!(a->kind[p] & a->kind[q] & K_SIDES))
                    return -1;
            }
    return 0;
}

static void compact(ar *a, qtm_mesh *m, uint32_t *newidx)
{
    size_t nv = 0, ne = 0;
    for (size_t v = 0; v < a->nv; v++) {
        if (v < a->n_input || a->vt[v] != NONE) {
            newidx[v] = (uint32_t)nv;
            m->coords[2 * nv] = m->coords[2 * v];
            m->coords[2 * nv + 1] = m->coords[2 * v + 1];
            nv++;
        } else {
            newidx[v] = NONE;
        }
    }
    for (size_t t = 0; t < a->nt; t++) {
        if (a->T[3 * t] == NONE)
            continue;
        for (unsigned e = 0; e < 3; e++)
            a->T[3 * ne + e] = newidx[a->T[3 * t + e]];
        ne++;
    }
    m->nv = nv;
    m->ne = ne;
}

void qtm_acute_reduce_params_for(const qtm_options *opt, qtm_acute_reduce_params *p)
{
    memset(p, 0, sizeof *p);
    p->max_aspect = 1.6665; /* as the acute mesher checks its own triangles */
    p->max_edge = opt && opt->max_size > 0.0 ? opt->max_size : 0.0;
    qtm__size_of(opt, &p->size);
    p->max_rounds = 12;
}

qtm_status qtm_acute_reduce(qtm_context *ctx, qtm_mesh *m, const qtm_acute_reduce_params *p,
                            qtm_acute_reduce_stats *stats)
{
    qtm_acute_reduce_stats local;
    if (!stats)
        stats = &local;
    memset(stats, 0, sizeof *stats);
    if (!m || !p)
        return qtm__fail(ctx, QTM_ERR_USAGE, "acute reduce: no mesh or no parameters");
    if (m->dim != 2 || m->npe != 3 || m->edges || m->elem_attr || m->vert_marker || m->nedges)
        return qtm__fail(ctx, QTM_ERR_USAGE, "acute reduce: needs a bare 2D triangle mesh of a box");
    if (!(p->max_aspect > 1.1547 && p->max_aspect < 5.0 / 3.0) || !(p->max_edge >= 0.0) || p->max_rounds < 1)
        return qtm__fail(ctx, QTM_ERR_USAGE, "acute reduce: bad parameters");
    stats->nv_before = stats->nv_after = m->nv;
    stats->ne_before = stats->ne_after = m->ne;
    if (m->ne == 0 || m->nv >= NONE || m->ne >= NONE / 3)
        return QTM_OK;
    ar a;
    memset(&a, 0, sizeof a);
    a.ctx = ctx;
    a.bound = p->max_aspect;
    a.edge2 = p->max_edge * p->max_edge;
    a.size = &p->size;
    a.T = m->elems;
    a.X = m->coords;
    a.nt = m->ne;
    a.nv = m->nv;
    a.n_input = m->n_input;
    a.st = stats;
    /* Measured on 200 uniform points (docs/theorem4.md Sec. 6.8): of the relaxations
     * still above 2.2 after one sweep, 1.9 after two, 1.8 after three or 1.75 after
     * four, at most 2% of the successful ones and 28-45% of the failing ones; with
     * those cut, one try per vertex, dry runs of 8 evaluations and no relaxation from
     * above 2.2, the pass took 40% less time for a 5% larger mesh. */
    a.relax = 2.2;
    a.relax_sweeps = 5;
    a.relax_budget = 12;
    a.hopeless[0] = 2.2;
    a.hopeless[1] = 1.9;
    a.hopeless[2] = 1.8;
    a.hopeless[3] = 1.75;
    ring scratch;
    a.rgp = &scratch;
    int tries = 1, cbudget = 8, sbudget = 32, rounds = p->max_rounds;
    a.lo[0] = a.hi[0] = a.X[0];
    a.lo[1] = a.hi[1] = a.X[1];
    for (size_t v = 1; v < a.nv; v++)
        for (int d = 0; d < 2; d++) {
            a.lo[d] = fmin(a.lo[d], a.X[2 * v + (size_t)d]);
            a.hi[d] = fmax(a.hi[d], a.X[2 * v + (size_t)d]);
        }
    a.nb = malloc(3 * a.nt * sizeof *a.nb);
    a.vt = malloc(a.nv * sizeof *a.vt);
    a.kind = malloc(a.nv);
    a.clean = calloc(a.nv, 1);
    a.seen = calloc(a.nv, sizeof *a.seen);
    if (!a.nb || !a.vt || !a.kind || !a.clean || !a.seen) {
        free(a.seen);
        free(a.clean);
        free(a.nb);
        free(a.vt);
        free(a.kind);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory reducing %zu triangles", m->ne);
    }
    qtm_status st = QTM_OK;
    int rc = build_adjacency(&a);
    if (rc == -1)
        st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory reducing %zu triangles", m->ne);
    else if (rc || classify(&a))
        st = qtm__fail(ctx, QTM_ERR_USAGE, "acute reduce: the mesh is not a conforming triangulation of a box");
    if (st != QTM_OK) {
        free(a.nb);
        free(a.vt);
        free(a.kind);
        free(a.clean);
        free(a.seen);
        return st;
    }
    size_t live = a.nv;
    for (int r = 0; r < rounds; r++) {
        a.frac = (double)r / rounds;
        if (a.cancelled || qtm__progress(ctx, "reduce", a.frac)) {
            a.cancelled = 1;
            break;
        }
        size_t c = collapse_sweep(&a, tries, cbudget);
        size_t sm = smooth_sweep(&a, sbudget);
        stats->rounds = r + 1;
        live -= c;
#ifdef QTM_ACUTE_REDUCE_TRACE
        fprintf(stderr, "round %d: %zu collapses (%zu attempts so far), %zu vertices left, moves %zu smooth %zu evals %zu (dry %zu smooth %zu) tris %zu\n", r, c,
                stats->attempts, live, stats->moves, sm, n_evals, n_dry, n_smooth, n_tris);
#else
        (void)sm;
#endif
        /* the last rounds remove little: stop below 0.2% of the vertices */
        if (c < live / 500)
            break;
    }
    if (a.cancelled && st == QTM_OK)
        st = qtm__fail(ctx, QTM_ERR_CANCELLED, "cancelled");
    /* every triangle once more, with the acceptance test (the unchanged ones passed
     * the mesher's own check, the changed ones this pass's, the size field too: it
     * is not asked again, a construction's edge over a sampled callback is no bug) */
    qtm__size no_size = {0};
    a.size = &no_size;
    for (size_t t = 0; t < a.nt && st == QTM_OK; t++) {
        const uint32_t *c = &a.T[3 * t];
        if (c[0] != NONE && !tri_ok(&a, &a.X[2 * (size_t)c[0]], &a.X[2 * (size_t)c[1]], &a.X[2 * (size_t)c[2]]))
            st = qtm__fail(ctx, QTM_ERR_INTERNAL, "acute reduce: triangle %zu fails the bound after the pass", t);
    }
    compact(&a, m, a.nb); /* nb is free now; 3 nt >= nv entries */
    stats->nv_after = m->nv;
    stats->ne_after = m->ne;
    free(a.nb);
    free(a.vt);
    free(a.kind);
    free(a.clean);
    free(a.seen);
    return st;
}
