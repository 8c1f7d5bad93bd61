/* The Lemma 3 construction of Bern, Eppstein and Gilbert (1994), Sec. 3.1, Fig. 3a:
 * a nonobtuse triangulation, with aspect ratio <= 2, of the four equal "surrounding"
 * boxes around a quadtree corner y, with the input point x as a vertex.
 * Used for Theorem 2 (QTM_GUARANTEE_NONOBTUSE). See docs/nonobtuse.md.
 *
 * Coordinates are relative to y, in units of l (the side of one surrounding box), so
 * the four boxes are [-1,0]x[-1,0], [0,1]x[-1,0], [0,1]x[0,1], [-1,0]x[0,1] and
 * their union is the square G = [-1,1]^2 (the "2l square").
 *
 * ACCEPTED REGION (the contract).  Quadrants are numbered counterclockwise:
 *     quadrant 0: box [0,1]x[0,1]     (x > 0, y > 0)
 *     quadrant 1: box [-1,0]x[0,1]    (x < 0, y > 0)
 *     quadrant 2: box [-1,0]x[-1,0]   (x < 0, y < 0)
 *     quadrant 3: box [0,1]x[-1,0]    (x > 0, y < 0)
 * x is accepted iff 1/4 <= |x[0]| <= 1/2 and 1/4 <= |x[1]| <= 1/2 (closed, no
 * tolerance) and the signs of x[0], x[1] are those of `quadrant`.  This is exactly
 * "x central to its own box and central to G" (paper, Fig. 3a, dashed square).
 * Inside that region every output triangle has aspect ratio <= 2 and no angle above
 * 90 degrees (proved exactly in tools/tilegen/nonobtuse_check.py: the set of x for
 * which a triangle with one moving vertex has aspect <= 2 is convex, and the four
 * corners of the region pass the exact rational test; aspect <= 2 implies max angle
 * <= 90).
 *
 * OUTPUT.  12 points and 14 counterclockwise triangles:
 *   index 0..7: the boundary of G, counterclockwise from the corner (-1,-1):
 *       0 (-1,-1)  1 (0,-1)  2 (1,-1)  3 (1,0)  4 (1,1)  5 (0,1)  6 (-1,1)  7 (-1,0)
 *     i.e. exactly the 4 corners of G and the 4 midpoints of its sides (which are the
 *     outer corners of the surrounding boxes).  NO other vertex lies on the boundary of
 *     G, so the region outside G must be triangulated without vertices at the quarter
 *     points (+-1, +-1/2), (+-1/2, +-1) (see docs/nonobtuse.md for the ring of
 *     isosceles right triangles that does this).  The boundary edges of the gadget are
 *     the 8 half-sides of G (each of length 1 = l).
 *   index 8: x itself (bit-exact copy of the input),
 *   index 9: the centre of the surrounding box that follows x's box counterclockwise,
 *   index 10: the point of the box diagonal from x's box, halfway between that box's
 *       centre and y, i.e. (-sx/4, -sy/4) where (sx,sy) are the signs of x,
 *   index 11: the centre of the surrounding box that precedes x's box
 *       counterclockwise (the other box orthogonally adjacent to x's box).
 *   For quadrant 0 these are x, (-1/2,1/2), (-1/4,-1/4), (1/2,-1/2).
 * Every coordinate other than x is a multiple of 1/4, so it is exact in binary.
 *
 * pts_out must hold QTM_NONOBTUSE_NPTS points, tris_out QTM_NONOBTUSE_NTRIS triples.
 * Returns 0 on success and sets *npts = 12, *ntris = 14.  Returns -1, writing
 * nothing, when x is outside the accepted region (or NaN) or quadrant is not 0..3 or
 * does not match the signs of x.  Pure function: no allocation, no state. */
#ifndef QTM_NONOBTUSE_GADGET_H
#define QTM_NONOBTUSE_GADGET_H

#define QTM_NONOBTUSE_NPTS 12
#define QTM_NONOBTUSE_NTRIS 14
#define QTM_NONOBTUSE_NBOUNDARY 8

int qtm_nonobtuse_gadget(const double x[2], int quadrant, double pts_out[][2], int *npts,
                         int tris_out[][3], int *ntris);

/* The same triangulation with the three interior points 9, 10, 11 at steiner[0..2]
 * (canonical quadrant-0 coordinates, rotated like the rest) instead of the Lemma 3
 * positions, and no test of x: the caller has checked that every triangle meets the
 * bound for its x (src/construct/theorem2_table.h). Returns 0, or -1 on bad arguments. */
int qtm_nonobtuse_gadget_with(const double x[2], int quadrant, const double steiner[3][2], double pts_out[][2],
                              int *npts, int tris_out[][3], int *ntris);

#endif
