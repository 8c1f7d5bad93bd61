/* k-d tree over an index permutation; nodes are implicit (median split of a range),
 * so the only allocation is the permutation and an explicit stack-free recursion. */
#include "nearest.h"
#include <math.h>
#include <stdlib.h>

typedef struct kd {
    int d;
    const double *p;
    size_t *idx;
    unsigned char *axis; /* split axis per range midpoint */
    int maxnorm;         /* distance max_a |u_a| instead of the Euclidean one */
} kd;

static double coord(const kd *t, size_t i, int a) { return t->p[i * (size_t)t->d + (size_t)a]; }

/* Quickselect with a three-way partition: places the element of rank k (by axis a)
 * at idx[k] within [lo, hi), smaller ones before it and larger ones after. */
static void select_rank(kd *t, size_t lo, size_t hi, size_t k, int a)
{
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        double x0 = coord(t, t->idx[lo], a), x1 = coord(t, t->idx[mid], a), x2 = coord(t, t->idx[hi - 1], a);
        double piv = x0 < x1 ? (x1 < x2 ? x1 : (x0 < x2 ? x2 : x0)) : (x0 < x2 ? x0 : (x1 < x2 ? x2 : x1));
        size_t lt = lo, i = lo, gt = hi; /* [lo,lt) < piv, [lt,i) == piv, [gt,hi) > piv */
        while (i < gt) {
            double v = coord(t, t->idx[i], a);
            size_t s = t->idx[i];
            if (v < piv) {
                t->idx[i++] = t->idx[lt];
                t->idx[lt++] = s;
            } else if (v > piv) {
                t->idx[i] = t->idx[--gt];
                t->idx[gt] = s;
            } else {
                i++;
            }
        }
        if (k < lt)
            hi = lt;
        else if (k >= gt)
            lo = gt;
        else
            return;
    }
}

static void build(kd *t, size_t lo, size_t hi)
{
    while (hi - lo > 1) {
        int best = 0;
        double spread = -1.0;
        for (int a = 0; a < t->d; a++) {
            double mn = INFINITY, mx = -INFINITY;
            for (size_t i = lo; i < hi; i++) {
                double v = coord(t, t->idx[i], a);
                mn = v < mn ? v : mn;
                mx = v > mx ? v : mx;
            }
            if (mx - mn > spread) {
                spread = mx - mn;
                best = a;
            }
        }
        size_t mid = lo + (hi - lo) / 2;
        select_rank(t, lo, hi, mid, best);
        t->axis[mid] = (unsigned char)best;
        build(t, lo, mid);
        lo = mid + 1; /* tail loop on the right half */
    }
}

typedef struct query {
    const double *q;
    size_t self;
    double best2;
    size_t best;
} query;

static void search(const kd *t, size_t lo, size_t hi, query *qu)
{
    while (hi > lo) {
        size_t mid = lo + (hi - lo) / 2;
        size_t i = t->idx[mid];
        if (i != qu->self) {
            double d2 = 0.0;
            for (int a = 0; a < t->d; a++) {
                double u = coord(t, i, a) - qu->q[a];
                d2 = t->maxnorm ? (u * u > d2 ? u * u : d2) : d2 + u * u;
            }
            if (d2 < qu->best2 || (d2 == qu->best2 && i < qu->best)) {
                qu->best2 = d2;
                qu->best = i;
            }
        }
        if (hi - lo == 1)
            return;
        int a = t->axis[mid];
        double diff = qu->q[a] - coord(t, i, a);
        size_t nlo, nhi, flo, fhi; /* near and far halves */
        if (diff < 0) {
            nlo = lo; nhi = mid; flo = mid + 1; fhi = hi;
        } else {
            nlo = mid + 1; nhi = hi; flo = lo; fhi = mid;
        }
        search(t, nlo, nhi, qu);
        if (diff * diff > qu->best2) /* a lower bound on both distances */
            return;
        lo = flo;
        hi = fhi;
    }
}

static int nearest(int d, size_t n, const double *pts, double *nn2, size_t *nn_idx, int maxnorm)
{
    kd t = {d, pts, malloc((n ? n : 1) * sizeof(size_t)), malloc(n ? n : 1), maxnorm};
    if (!t.idx || !t.axis) {
        free(t.idx);
        free(t.axis);
        return -1;
    }
    for (size_t i = 0; i < n; i++)
        t.idx[i] = i;
    build(&t, 0, n);
    for (size_t k = 0; k < n; k++) { /* in tree order, for locality */
        size_t i = t.idx[k];
        query qu = {pts + i * (size_t)d, i, INFINITY, (size_t)-1};
        search(&t, 0, n, &qu);
        nn2[i] = qu.best2;
        if (nn_idx)
            nn_idx[i] = qu.best;
    }
    free(t.idx);
    free(t.axis);
    return 0;
}

int qtm_nearest_neighbours(int d, size_t n, const double *pts, double *nn2, size_t *nn_idx)
{
    return nearest(d, n, pts, nn2, nn_idx, 0);
}

int qtm_nearest_neighbours_max(int d, size_t n, const double *pts, double *nn2, size_t *nn_idx)
{
    return nearest(d, n, pts, nn2, nn_idx, 1);
}
