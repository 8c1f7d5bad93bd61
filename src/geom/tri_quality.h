/* Quality measures of one triangle, as the paper defines them. */
#ifndef QTM_TRI_QUALITY_H
#define QTM_TRI_QUALITY_H

/* Aspect ratio A(a,b,c): longest side divided by the altitude onto it, i.e.
 * longest^2 / (2 * area). An equilateral triangle gives 2/sqrt(3), the isosceles right
 * triangle 2. Returns +inf for a degenerate (zero-area) triangle. Orientation-free. */
double qtm_tri_aspect(const double a[2], const double b[2], const double c[2]);

/* Twice the signed area (positive when a, b, c are counterclockwise). Not exact. */
double qtm_tri_area2(const double a[2], const double b[2], const double c[2]);

/* The three interior angles in degrees (angle at a, b, c). */
void qtm_tri_angles(const double a[2], const double b[2], const double c[2], double deg[3]);

#endif
