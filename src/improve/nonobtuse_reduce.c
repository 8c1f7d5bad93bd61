/* Collapse to a free point and optimal moves for nonobtuse meshes; see
 * nonobtuse_reduce.h and docs/nonobtuse.md sec. 4. */
#include "nonobtuse_reduce.h"
#include "../geom/predicates.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAXDEG 16  /* larger stars are left alone */
#define MAXPOLY 12 /* a fan of aspect <= 2 triangles has angles >= 30 degrees at q */
/* strictly below 2 by far more than rounding: the new triangles are exactly < 2, so
 * they have no angle of 90 degrees or more */
#define ACCEPT (2.0 * (1.0 - 1e-9))
/* Rounds of (collapses and moves, then qtm_coarsen with INNER_ROUNDS rounds of its
 * own, smoothing on): measured on 1000 uniform points (48 251 triangles after the
 * first qtm_coarsen), 16 rounds with 4 inner ones give 21.7 triangles per point, 20
 * with 2 give 21.1 in the same time, 24 with 2 give 20.3 (+10% time), 30 with 4 give
 * 19.5 (+45%); two move sweeps per round or the link's centroid as a fourth collapse
 * start made it worse. Moves are kept when they lower the star's worst aspect ratio
 * by a relative 1e-6, with MOVE_ITERS search steps: 6 steps instead of 20 gave a
 * smaller mesh in 60% of the time (uniform 1e3 seed 5: 21 800 triangles against
 * 22 404; a move need not reach the optimum, the next round goes on). */
#define MAX_ROUNDS 24
#define INNER_ROUNDS 2
#define MOVE_ITERS 6
#define MOVE_GAIN 1e-6
/* A collapse whose best start (the edge's midpoint or ends) has a worst aspect ratio
 * above START_MAX is not searched (on uniform points none from above 3 and 0.1% from
 * [2.5, 3) succeeded). A search is abandoned when it is still above GIVE_UP_1 after
 * GIVE_UP_AFTER_1 steps or above GIVE_UP_2 after GIVE_UP_AFTER_2: measured on 1000
 * uniform points, of the 9 233 successful searches 2 were above 2.3 after one step
 * and none above 2.2 after four, while 70% of the 320 000 failing ones were above 2.3
 * after one step, and failing searches ran up to 60 steps. */
#define START_MAX 2.75
#define GIVE_UP_1 2.3
#define GIVE_UP_AFTER_1 1
#define GIVE_UP_2 2.05
#define GIVE_UP_AFTER_2 6

typedef struct red {
    qtm_mesh *m;
    double max_edge2;       /* 0: no limit */
    const qtm__size *size;  /* the user's size field */
    uint32_t *off, *list;   /* vertex -> triangles (CSR), valid for unlocked vertices */
    uint8_t *tdead, *vdead; /* removed triangles and vertices */
    uint8_t *lock;          /* vertices whose star changed in this pass */
    size_t collapses, moves;
} red;

static double sq(const double *a, const double *b)
{
    double dx = a[0] - b[0], dy = a[1] - b[1];
    return dx * dx + dy * dy;
}

/* longest^2 / (2 area), infinite when not counterclockwise or an edge is too long */
static double aspect(const red *r, const double *a, const double *b, const double *c)
{
    double o = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if (!(o > 0))
        return INFINITY;
    double l = sq(a, b), t = sq(b, c), u = sq(c, a);
    l = t > l ? t : l;
    l = u > l ? u : l;
    if ((r->max_edge2 > 0 && l > r->max_edge2) || !qtm__size_tri_ok(r->size, a, b, c))
        return INFINITY; /* (the size field only here, in the final test: in fan's search it cost 6x the time) */
    return l / o;
}

/* A link polygon's coordinates and squared side lengths, gathered once per search. */
typedef struct poly {
    int k;
    double x[MAXDEG], y[MAXDEG], e2[MAXDEG];
} poly;

static void poly_of(const red *r, const uint32_t *Q, int k, poly *g)
{
    const double *C = r->m->coords;
    g->k = k;
    for (int j = 0; j < k; j++) {
        g->x[j] = C[2 * Q[j]];
        g->y[j] = C[2 * Q[j] + 1];
    }
    for (int j = 0; j < k; j++) {
        int i = (j + 1) % k;
        double dx = g->x[i] - g->x[j], dy = g->y[i] - g->y[j];
        g->e2[j] = dx * dx + dy * dy;
    }
}

/* Worst aspect ratio (longest^2 / (2 area)) of the fan from q over g, or any value
 * >= bound as soon as it is known to reach bound; infinite for a triangle that is
 * not counterclockwise or has an edge over the limit. */
static double fan(const red *r, const double q[2], const poly *g, double bound)
{
    double w = 0, dx0 = g->x[0] - q[0], dy0 = g->y[0] - q[1], d0 = dx0 * dx0 + dy0 * dy0;
    double px = dx0, py = dy0, pd = d0;
    for (int j = 0; j < g->k; j++) {
        double nx, ny, nd;
        if (j + 1 < g->k) {
            nx = g->x[j + 1] - q[0];
            ny = g->y[j + 1] - q[1];
            nd = nx * nx + ny * ny;
        } else {
            nx = dx0;
            ny = dy0;
            nd = d0;
        }
        double o = px * ny - py * nx;
        if (!(o > 0))
            return INFINITY;
        double l = g->e2[j] > pd ? g->e2[j] : pd;
        l = nd > l ? nd : l;
        if (r->max_edge2 > 0 && l > r->max_edge2)
            return INFINITY;
        double a = l / o;
        w = a > w ? a : w;
        if (w >= bound)
            return w;
        px = nx;
        py = ny;
        pd = nd;
    }
    return w;
}

/* The fan is acceptable: exactly counterclockwise, aspect <= ACCEPT. */
static int fan_ok(const red *r, const double q[2], const uint32_t *Q, int k)
{
    const double *C = r->m->coords;
    for (int j = 0; j < k; j++) {
        const double *a = C + 2 * Q[j], *b = C + 2 * Q[(j + 1) % k];
        if (qtm_pred_orient2d(q, a, b) <= 0 || !(aspect(r, q, a, b) <= ACCEPT))
            return 0;
    }
    return 1;
}

/* A collapse search this far above the bound after `it` steps will not reach it. */
static int hopeless(int it, double f)
{
    return (it >= GIVE_UP_AFTER_1 && f > GIVE_UP_1) || (it >= GIVE_UP_AFTER_2 && f > GIVE_UP_2);
}

/* Pattern search for the point minimising fan(): the worst aspect ratio of a fan is
 * quasi-convex in q (each triangle's sublevel sets are intersections of half-planes
 * and disks), so a local search finds its minimum. Starts at q (updated); a collapse
 * search stops when hopeless(). */
static double optimise(const red *r, double q[2], const poly *g, double step, int collapse, int iters)
{
    static const double dir[8][2] = {{1, 0}, {0.70710678, 0.70710678}, {0, 1}, {-0.70710678, 0.70710678},
                                      {-1, 0}, {-0.70710678, -0.70710678}, {0, -1}, {0.70710678, -0.70710678}};
    double f = fan(r, q, g, INFINITY), s = step;
    for (int it = 0; it < iters && s > step * 1e-5 && !(collapse && hopeless(it, f)); it++) {
        double bq[2] = {q[0], q[1]}, bf = f;
        for (int d = 0; d < 8; d++) {
            double c[2] = {q[0] + s * dir[d][0], q[1] + s * dir[d][1]};
            double v = fan(r, c, g, bf);
            if (v < bf) {
                bf = v;
                bq[0] = c[0];
                bq[1] = c[1];
            }
        }
        if (bf < f) {
            f = bf;
            q[0] = bq[0];
            q[1] = bq[1];
        } else {
            s *= 0.5;
        }
    }
    return f;
}

/* The link of v, counterclockwise (P), with T[j] = the triangle (v, P[j], P[j+1]);
 * returns its size, or -1 when v is not an interior vertex with a closed star of at
 * most MAXDEG triangles. */
static int ring(const red *r, uint32_t v, uint32_t *P, uint32_t *T)
{
    const uint32_t *E = r->m->elems;
    int deg = (int)(r->off[v + 1] - r->off[v]);
    if (deg < 3 || deg > MAXDEG)
        return -1;
    uint32_t a[MAXDEG], b[MAXDEG], t[MAXDEG];
    for (int i = 0; i < deg; i++) {
        uint32_t tri = r->list[r->off[v] + (uint32_t)i];
        int e = E[3 * tri] == v ? 0 : E[3 * tri + 1] == v ? 1 : 2;
        a[i] = E[3 * tri + (e + 1) % 3];
        b[i] = E[3 * tri + (e + 2) % 3];
        t[i] = tri;
    }
    P[0] = a[0];
    T[0] = t[0];
    uint32_t cur = b[0];
    for (int j = 1; j < deg; j++) {
        int f = -1;
        for (int i = 1; i < deg && f < 0; i++)
            if (a[i] == cur)
                f = i;
        if (f < 0)
            return -1;
        P[j] = cur;
        T[j] = t[f];
        cur = b[f];
    }
    return cur == P[0] ? deg : -1;
}

static int steiner_free(const red *r, uint32_t v)
{
    return v >= r->m->n_input && !r->vdead[v] && !r->lock[v];
}

/* Collapse of the edge uw to a free point (u keeps its index). 1 when done. */
static int try_collapse(red *r, uint32_t u, const uint32_t *Pu, const uint32_t *Tu, int k, int iw)
{
    uint32_t w = Pu[iw], Pw[MAXDEG], Tw[MAXDEG];
    int m = ring(r, w, Pw, Tw);
    if (m < 0 || k + m - 4 > MAXPOLY || k + m - 4 < 3)
        return 0;
    int iu = -1;
    for (int j = 0; j < m; j++)
        if (Pw[j] == u)
            iu = j;
    if (iu < 0)
        return 0;
    /* polygon: u's link after w up to the vertex before w, then w's link from two
     * after u up to two before u (the two shared triangles' apexes appear once) */
    uint32_t Q[MAXPOLY], slot[2 * MAXDEG];
    int nq = 0, ns = 0;
    for (int j = 1; j < k; j++)
        Q[nq++] = Pu[(iw + j) % k];
    for (int j = 2; j < m - 1; j++)
        Q[nq++] = Pw[(iu + j) % m];
    for (int a = 0; a < nq; a++)
        for (int b = a + 1; b < nq; b++)
            if (Q[a] == Q[b])
                return 0; /* the two stars touch: not a simple polygon */
    if (Pw[(iu + 1) % m] != Pu[(iw + k - 1) % k] || Pw[(iu + m - 1) % m] != Pu[(iw + 1) % k])
        return 0;
    for (int j = 0; j < k; j++)
        slot[ns++] = Tu[j];
    for (int j = 1; j < m - 1; j++)
        slot[ns++] = Tw[(iu + j) % m];
    const double *C = r->m->coords;
    double scale = sqrt(sq(C + 2 * u, C + 2 * w));
    double starts[3][2] = {{0.5 * (C[2 * u] + C[2 * w]), 0.5 * (C[2 * u + 1] + C[2 * w + 1])},
                           {C[2 * u], C[2 * u + 1]},
                           {C[2 * w], C[2 * w + 1]}};
    /* one search from the best start: the objective is quasi-convex */
    poly g;
    poly_of(r, Q, nq, &g);
    int b = 0;
    double f[3];
    for (int s = 0; s < 3; s++) {
        f[s] = fan(r, starts[s], &g, INFINITY);
        b = f[s] < f[b] ? s : b;
    }
    if (!(f[b] <= START_MAX))
        return 0;
    double best[2] = {starts[b][0], starts[b][1]};
    double bf = optimise(r, best, &g, 0.25 * scale, 1, 60);
    if (!(bf <= ACCEPT) || !fan_ok(r, best, Q, nq))
        return 0;
    uint32_t *E = r->m->elems;
    for (int j = 0; j < nq; j++) {
        uint32_t t = slot[j];
        E[3 * t] = u;
        E[3 * t + 1] = Q[j];
        E[3 * t + 2] = Q[(j + 1) % nq];
    }
    r->tdead[slot[nq]] = r->tdead[slot[nq + 1]] = 1;
    r->m->coords[2 * u] = best[0];
    r->m->coords[2 * u + 1] = best[1];
    r->vdead[w] = 1;
    r->lock[u] = r->lock[w] = 1;
    for (int j = 0; j < nq; j++)
        r->lock[Q[j]] = 1;
    r->collapses++;
    return 1;
}

/* Moves v to the point that minimises its star's worst aspect ratio, when that is
 * clearly better. */
static void try_move(red *r, uint32_t v, const uint32_t *P, int k)
{
    double *C = r->m->coords;
    poly g;
    poly_of(r, P, k, &g);
    double f0 = fan(r, C + 2 * v, &g, INFINITY), q[2] = {C[2 * v], C[2 * v + 1]}, scale = 0;
    for (int j = 0; j < k; j++)
        scale += sqrt(sq(C + 2 * v, C + 2 * P[j]));
    double f = optimise(r, q, &g, 0.1 * scale / k, 0, MOVE_ITERS);
    if (f < f0 * (1 - MOVE_GAIN) && f <= ACCEPT && fan_ok(r, q, P, k)) {
        C[2 * v] = q[0];
        C[2 * v + 1] = q[1];
        r->moves++;
    }
}

/* vertex -> triangle incidence of the live mesh */
static int build(red *r)
{
    qtm_mesh *m = r->m;
    r->off = calloc(m->nv + 1, sizeof *r->off);
    r->list = malloc((3 * m->ne + 1) * sizeof *r->list);
    if (!r->off || !r->list)
        return -1;
    for (size_t i = 0; i < 3 * m->ne; i++)
        r->off[m->elems[i] + 1]++;
    for (size_t v = 0; v < m->nv; v++)
        r->off[v + 1] += r->off[v];
    for (size_t t = 0; t < m->ne; t++)
        for (int e = 0; e < 3; e++)
            r->list[r->off[m->elems[3 * t + e]]++] = (uint32_t)t;
    for (size_t v = m->nv; v > 0; v--)
        r->off[v] = r->off[v - 1];
    r->off[0] = 0;
    return 0;
}

/* Squeezes out dead triangles and vertices (input vertices keep their indices). */
static void compact(red *r)
{
    qtm_mesh *m = r->m;
    uint32_t *map = r->off; /* reused: nv + 1 entries */
    size_t nv = 0;
    for (size_t v = 0; v < m->nv; v++) {
        map[v] = (uint32_t)nv;
        if (r->vdead[v])
            continue;
        m->coords[2 * nv] = m->coords[2 * v];
        m->coords[2 * nv + 1] = m->coords[2 * v + 1];
        if (m->vert_marker)
            m->vert_marker[nv] = m->vert_marker[v];
        nv++;
    }
    size_t ne = 0;
    for (size_t t = 0; t < m->ne; t++) {
        if (r->tdead[t])
            continue;
        for (int e = 0; e < 3; e++)
            m->elems[3 * ne + e] = map[m->elems[3 * t + e]];
        if (m->elem_attr)
            m->elem_attr[ne] = m->elem_attr[t];
        ne++;
    }
    m->nv = nv;
    m->ne = ne;
}

/* One pass: collapses, then moves, over all free Steiner vertices in index order. */
static qtm_status pass(qtm_context *ctx, red *r)
{
    qtm_mesh *m = r->m;
    r->tdead = calloc(m->ne + 1, 1);
    r->vdead = calloc(m->nv + 1, 1);
    r->lock = calloc(m->nv + 1, 1);
    qtm_status st = QTM_OK;
    if (!r->tdead || !r->vdead || !r->lock || build(r))
        st = QTM_ERR_NOMEM;
    uint32_t P[MAXDEG], T[MAXDEG];
    for (size_t v = m->n_input; v < m->nv && st == QTM_OK; v++) {
        if (qtm__tick(ctx, "reduce", 0.5)) {
            st = QTM_ERR_CANCELLED;
            break;
        }
        if (!steiner_free(r, (uint32_t)v))
            continue;
        int k = ring(r, (uint32_t)v, P, T);
        if (k < 0)
            continue;
        for (int j = 0; j < k; j++)
            if (steiner_free(r, P[j]) && try_collapse(r, (uint32_t)v, P, T, k, j))
                break;
    }
    for (size_t v = m->n_input; v < m->nv && st == QTM_OK; v++) {
        if (!steiner_free(r, (uint32_t)v))
            continue;
        int k = ring(r, (uint32_t)v, P, T);
        if (k >= 0)
            try_move(r, (uint32_t)v, P, k);
    }
    if (r->off && r->tdead && r->vdead)
        compact(r);
    free(r->off);
    free(r->list);
    free(r->tdead);
    free(r->vdead);
    free(r->lock);
    r->off = r->list = NULL;
    r->tdead = r->vdead = r->lock = NULL;
    return st;
}

qtm_status qtm_nonobtuse_reduce(qtm_context *ctx, qtm_mesh *m, const qtm_coarsen_params *p,
                                qtm_nonobtuse_reduce_stats *stats)
{
    if (stats)
        memset(stats, 0, sizeof *stats);
    if (!m || !p || !p->nonobtuse || m->dim != 2 || m->npe != 3 || m->nedges || m->vert_attr ||
        m->ne > UINT32_MAX / 4 || m->nv >= UINT32_MAX)
        return qtm__fail(ctx, QTM_ERR_USAGE, "nonobtuse reduction: not a point mesh of 2D triangles");
    red r;
    memset(&r, 0, sizeof r);
    r.m = m;
    r.max_edge2 = p->max_edge > 0 ? p->max_edge * p->max_edge * (1 - 1e-12) : 0;
    r.size = &p->size;
    qtm_status st = QTM_OK;
    int rounds = 0;
    qtm_coarsen_params cp = *p;
    cp.smooth = 1;
    cp.max_rounds = INNER_ROUNDS;
    for (; rounds < MAX_ROUNDS && st == QTM_OK; rounds++) {
        size_t before = r.collapses + r.moves, ne = m->ne;
        st = pass(ctx, &r);
        if (st == QTM_OK)
            st = qtm_coarsen(ctx, m, &cp, NULL);
        if (r.collapses + r.moves - before < 1 + m->nv / 1000 && m->ne == ne)
            break;
    }
    if (stats) {
        stats->collapses = r.collapses;
        stats->moves = r.moves;
        stats->rounds = rounds;
    }
    if (st == QTM_ERR_NOMEM)
        return qtm__fail(ctx, st, "out of memory in the nonobtuse reduction");
    if (st == QTM_ERR_CANCELLED)
        return qtm__fail(ctx, st, "cancelled");
    return st;
}
