/* Shared checks for meshes of polygonal domains (tests/test_pslg_*.c). */
#ifndef QTM_TEST_PSLG_CHECKS_H
#define QTM_TEST_PSLG_CHECKS_H
#include "qtmesh.h"
#include <stddef.h>
#include <stdint.h>

typedef struct tpc_stats {
    size_t nv, nt, n_input;
    double beta;          /* smallest input angle into the domain */
    double min_angle, max_aspect;
    double max_edge;      /* longest triangle edge */
    double max_area_frac; /* largest (triangle area / its region's max_area); 0 none */
    size_t n_area_bounded;/* triangles in a region with a max_area */
} tpc_stats;

/* Checks mesh m of input in and returns the number of failed checks (each printed):
 *  - qtm_check_mesh_points: valid, conforming, every input vertex a vertex (bit-exact, the
 *    first m->n_input vertices);
 *  - every input segment is a chain of mesh edges whose vertices lie on it (to 1e-12
 *    of its length), each in the edge list with the segment's marker;
 *  - every triangle's centroid strictly inside the domain (exact point location);
 *  - meshed area == domain area to 1e-12 relative (covers_box: the vertices'
 *    bounding box, Theorem 6 inputs);
 *  - angles >= min(18.4, beta), aspect <= max(5, 1/sin beta);
 *  - region attributes: each triangle's equals its face's;
 *  - max_size > 0: every edge <= max_size; every triangle in a region with a
 *    max_area has area <= max_area (both to 1e-12 relative).
 * st (may be NULL) receives the measured figures. */
int tpc_check_pslg_mesh(const char *name, qtm_context *ctx, const qtm_input *in, const qtm_mesh *m,
                        int covers_box, double max_size, tpc_stats *st);

/* A seeded random star-shaped polygon (10 .. 10 + nspread - 1 vertices, at sorted
 * random angles and radii 0.5-1, so many acute angles) around a square hole: random
 * half-side 0.02-0.08 and centre within 0.05 of the origin when random_hole, else
 * half-side 0.05 at the origin. Draws from *rs; *nv gets the polygon's vertex count.
 * NULL when the input cannot be built (out of memory). */
qtm_input *tpc_random_star(qtm_context *ctx, uint64_t *rs, int nspread, int random_hole, int *nv);

/* n random angles in [0, 2 pi), drawn from *rs, sorted increasing (the vertices of a
 * random star-shaped polygon). */
void tpc_sorted_angles(uint64_t *rs, int n, double *ang);

/* Reads DIR/FILE (a .poly) into *in with ctx; the reader's status (its message in ctx). */
qtm_status tpc_read_poly(qtm_context *ctx, const char *dir, const char *file, qtm_input **in);
#endif
