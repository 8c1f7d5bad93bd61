/* Nearest-neighbour distances of a point set (k-d tree), any dimension 1..3. */
#ifndef QTM_NEAREST_H
#define QTM_NEAREST_H
#include <stddef.h>

/* For each of the n points (pts: n*d doubles), writes the squared distance to its
 * nearest other point into nn2[i] (INFINITY if n == 1) and, if nn_idx is not NULL, that
 * point's index. Exact duplicates give 0. Returns 0, or -1 when out of memory.
 * O(n log n) expected. */
int qtm_nearest_neighbours(int d, size_t n, const double *pts, double *nn2, size_t *nn_idx);
/* The same in the max norm: nn2[i] = (max_a |p_a - q_a|)^2 for the nearest q. */
int qtm_nearest_neighbours_max(int d, size_t n, const double *pts, double *nn2, size_t *nn_idx);

#endif
