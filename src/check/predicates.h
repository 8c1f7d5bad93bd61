/* Exact orientation test used by the mesh checker, written independently of the
 * mesher's predicates (src/geom) so the oracle does not share their bugs: a filter and
 * an expansion sum, exact while no product overflows or underflows (nonzero |x| in
 * [1e-140, 1e150]). Outside that range it defers to qtm_pred_orient2d, which is exact
 * for every finite double. Private to src/check (prefix qtm_check_). */
#ifndef QTM_CHECK_PREDICATES_H
#define QTM_CHECK_PREDICATES_H

/* Sign of the determinant | bx-ax  cx-ax ; by-ay  cy-ay |, i.e. +1 when a, b, c turn
 * counterclockwise, -1 clockwise, 0 exactly collinear. A fast floating-point filter
 * decides almost every call; an exact expansion sum decides the rest. */
int qtm_check_orient2d(const double a[2], const double b[2], const double c[2]);

/* Sign of the determinant | b-a ; c-a ; d-a |: +1 when the tetrahedron abcd is
 * positively oriented (VTK's and TetGen's convention), -1 mirrored, 0 coplanar. Exact:
 * a filter, then the 24 monomials summed as an expansion (coordinates in [1e-90,
 * 1e90]; outside, the library's big-integer qtm_pred_orient3d decides). */
int qtm_check_orient3d(const double a[3], const double b[3], const double c[3], const double d[3]);

/* 1 when c lies strictly inside the open segment (a,b) (exactly), else 0. */
int qtm_check_on_open_segment(const double a[2], const double b[2], const double c[2]);

#endif
