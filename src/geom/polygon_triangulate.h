/* Best-aspect-ratio triangulations of the small polygons a warped or split quadtree box
 * becomes (at most QTM_POLY_MAX vertices). */
#ifndef QTM_POLYGON_TRIANGULATE_H
#define QTM_POLYGON_TRIANGULATE_H

#define QTM_POLY_MAX 12

/* Triangulates the simple polygon v[0..n-1] (counterclockwise) with diagonals only,
 * minimising the largest aspect ratio (paper definition); a diagonal is used only if it
 * is inside the polygon. Writes n-2 counterclockwise triangles (indices into v) and
 * returns their largest aspect ratio, or INFINITY if no valid triangulation exists. */
double qtm_poly_triangulate(int n, const double v[][2], int tri[][3]);

/* The triangles of a sub-chain dynamic programme: arg[i][j] is the apex k chosen for
 * the chain i..j (j - i >= 2). Writes the n-2 triangles (i, k, j) of the chain 0..n-1
 * and returns their number. Shared by the callers that run their own cost function. */
int qtm_poly_unwind(int n, const signed char arg[][QTM_POLY_MAX], int tri[][3]);

/* Fans the polygon from the interior point c: n triangles (c has index n). Returns the
 * largest aspect ratio, or INFINITY unless every triangle is counterclockwise. */
double qtm_poly_fan(int n, const double v[][2], const double c[2], int tri[][3]);

/* The better of the two above (the fan only when strictly better by a relative 1e-9).
 * Returns the number of triangles written (n-2 or n; 0 if neither is valid) and sets
 * *used_centre and *worst. */
int qtm_poly_best(int n, const double v[][2], const double c[2], int tri[][3], int *used_centre,
                  double *worst);

#endif
