/* Seeded test point sets (deterministic: own PRNG, no libc rand). */
#ifndef QTM_TEST_POINT_SETS_H
#define QTM_TEST_POINT_SETS_H
#include <stddef.h>
#include <stdint.h>

typedef struct tps_rng { uint64_t s; } tps_rng;
double tps_uniform(tps_rng *r);           /* [0, 1) */
double tps_gauss(tps_rng *r);

/* Each returns a malloc'ed array of 2*n doubles (n is set), or NULL. */
double *tps_make_uniform(size_t n, uint64_t seed);
double *tps_make_clusters(size_t n, int nclusters, uint64_t seed); /* widths 1e-1 .. 1e-6 */
double *tps_make_graded_pairs(size_t n, double alpha);            /* (0,k a), (1,k a) */
double *tps_make_circle(size_t n);
double *tps_make_grid(size_t side, size_t *n);
double *tps_make_near_duplicates(size_t n, double eps, uint64_t seed);
#endif
