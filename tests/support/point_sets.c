#include "point_sets.h"
#include <math.h>
#include <stdlib.h>

static uint64_t next(tps_rng *r)
{ /* splitmix64 */
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

double tps_uniform(tps_rng *r) { return (double)(next(r) >> 11) * 0x1.0p-53; }

double tps_gauss(tps_rng *r)
{
    double u = tps_uniform(r), v = tps_uniform(r);
    return sqrt(-2.0 * log(1.0 - u)) * cos(6.283185307179586 * v);
}

double *tps_make_uniform(size_t n, uint64_t seed)
{
    tps_rng r = {seed};
    double *p = malloc(2 * n * sizeof *p);
    for (size_t i = 0; p && i < 2 * n; i++)
        p[i] = tps_uniform(&r);
    return p;
}

double *tps_make_clusters(size_t n, int nclusters, uint64_t seed)
{
    tps_rng r = {seed};
    double *p = malloc(2 * n * sizeof *p);
    if (!p)
        return NULL;
    for (size_t i = 0; i < n; i++) {
        int c = (int)(i % (size_t)nclusters);
        tps_rng rc = {seed * 1000 + (uint64_t)c};
        double cx = tps_uniform(&rc), cy = tps_uniform(&rc);
        double w = pow(10.0, -1.0 - 5.0 * c / (nclusters > 1 ? nclusters - 1 : 1));
        p[2 * i] = cx + w * tps_gauss(&r);
        p[2 * i + 1] = cy + w * tps_gauss(&r);
    }
    return p;
}

double *tps_make_graded_pairs(size_t n, double alpha)
{
    double *p = malloc(2 * n * sizeof *p);
    for (size_t k = 0; p && k < n / 2; k++) {
        p[4 * k] = 0.0;
        p[4 * k + 1] = (double)(k + 1) * alpha;
        p[4 * k + 2] = 1.0;
        p[4 * k + 3] = (double)(k + 1) * alpha;
    }
    return p;
}

double *tps_make_circle(size_t n)
{
    double *p = malloc(2 * n * sizeof *p);
    for (size_t i = 0; p && i < n; i++) {
        double t = 6.283185307179586 * (double)i / (double)n;
        p[2 * i] = cos(t);
        p[2 * i + 1] = sin(t);
    }
    return p;
}

double *tps_make_grid(size_t side, size_t *n)
{
    *n = side * side;
    double *p = malloc(2 * *n * sizeof *p);
    for (size_t i = 0; p && i < *n; i++) {
        p[2 * i] = (double)(i % side);
        p[2 * i + 1] = (double)(i / side);
    }
    return p;
}

double *tps_make_near_duplicates(size_t n, double eps, uint64_t seed)
{
    tps_rng r = {seed};
    double *p = malloc(2 * n * sizeof *p);
    for (size_t i = 0; p && i + 1 < n; i += 2) {
        double x = tps_uniform(&r), y = tps_uniform(&r), a = 6.283185307179586 * tps_uniform(&r);
        p[2 * i] = x;
        p[2 * i + 1] = y;
        p[2 * i + 2] = x + eps * cos(a);
        p[2 * i + 3] = y + eps * sin(a);
    }
    if (p && (n & 1)) {
        p[2 * n - 2] = 0.5;
        p[2 * n - 1] = 0.25;
    }
    return p;
}
