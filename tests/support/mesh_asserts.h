/* Shared assertions for mesher tests: run the checker oracle and the guarantees. */
#ifndef QTM_TEST_MESH_ASSERTS_H
#define QTM_TEST_MESH_ASSERTS_H
#include "qtmesh.h"
#include <stdio.h>

extern int tma_failures;
#define TMA_CHECK(cond, ...)                                                                   \
    do {                                                                                       \
        if (!(cond)) {                                                                         \
            tma_failures++;                                                                    \
            fprintf(stderr, "%s:%d: FAILED %s: ", __FILE__, __LINE__, #cond);                \
            fprintf(stderr, __VA_ARGS__);                                                      \
            fputc('\n', stderr);                                                               \
        }                                                                                      \
    } while (0)

typedef struct tma_result {
    size_t nv, nt, n_input;
    double max_aspect, min_angle, max_angle;
    int ok;
} tma_result;

/* Meshes pts with opt, checks validity, conformity, input points (bit-exact and as the
 * first vertices), area == bounding box area of the mesh (the root box) to 1e-12
 * relative, and aspect ratio <= aspect_bound. Prints one line. */
tma_result tma_mesh_and_check(const char *name, size_t n, const double *pts, const qtm_options *opt,
                              double aspect_bound);
/* A Neumaier-compensated sum (naive summation of ~1e6 terms of very different sizes
 * loses more than 1e-12). */
typedef struct tma_ksum {
    double s, c;
} tma_ksum;
void tma_kadd(tma_ksum *k, double x);
/* Adds ux * vy - uy * vx with error-free products (fma): twice the area of the
 * triangle spanned by u and v, with no rounding in the products. */
void tma_kadd_cross(tma_ksum *k, double ux, double uy, double vx, double vy);
static inline double tma_ksum_value(const tma_ksum *k) { return k->s + k->c; }
/* Sum of the signed triangle areas, each triangle translated to its first corner,
 * products error-free, compensated sum. */
double tma_area_sum(const qtm_mesh *m);
/* Area of the bounding box of the mesh's vertices (the root box for point meshes). */
double tma_bbox_area(const qtm_mesh *m);

/* Triangles per point tp[i] against la[i] = ln(alpha_i), i < k (graded pairs): fits
 * tp = a + b ln(alpha) by least squares, prints the fit, and checks that the slope is
 * positive and the residuals are under 0.15 of the growth (log growth, not faster). */
void tma_check_log_growth(const double *la, const double *tp, int k);

/* Largest angle allowed (degrees, checked with 1e-9 slack); 180 = no bound. Smallest
 * angle required. Set before tma_mesh_and_check; reset by the caller. */
extern double tma_max_angle, tma_min_angle;
#endif
