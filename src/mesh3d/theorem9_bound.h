/* The bound Theorem 9's construction guarantees on every tetrahedron: the worst values
 * over every configuration (docs/theorem9.md section 4), found by the exhaustive check
 * tests/test_theorem9_bound.c (aspect 14.0712, dihedral angles in [8.95, 164.55] degrees,
 * the same on the 25^3 and the 97^3 grids of point positions), rounded outwards. The
 * mesher checks each tetrahedron it makes against them. Aspect ratio: longest edge over
 * smallest height. */
#ifndef QTM_THEOREM9_BOUND_H
#define QTM_THEOREM9_BOUND_H

#define QTM_T9_ASPECT_BOUND 14.1
#define QTM_T9_MIN_DIHEDRAL 8.9
#define QTM_T9_MAX_DIHEDRAL 164.6

#endif
