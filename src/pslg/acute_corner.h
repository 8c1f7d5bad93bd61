/* Triangulation of the isosceles triangle cut off at an acute input angle (paper
 * Sec. 5.2, Fig. 9; Theorem 8).
 *
 * Input: the apex v (the input vertex with angle beta < 90 degrees) and the base of
 * the isosceles triangle I, subdivided by the vertices the quadtree warped onto it:
 * b_0 .. b_{m-1}, b_0 and b_{m-1} on the two legs, all edges of length l except the
 * first two and the last two, which are in [l/2, 3l/2].
 *
 * Construction (Fig. 9, with the ends made concrete): the segment e parallel to the
 * base at distance l towards the apex, its ends on the legs; groups of base vertices
 * {b0,b1,b2}, {b2,b3,b4}, ...; one vertex on e across from the middle member of each
 * group except the first and last (dropped when closer than l to an end of e); an
 * extra vertex 2l from the first (last) one when the gap to e's end exceeds 3l; when
 * none fits, e is divided evenly into pieces of at most 2l. The strip between the base
 * and e is triangulated by a "ladder" (every triangle has an edge on the base or on e)
 * chosen by dynamic programming for the largest smallest angle. Where the base is
 * irregular (the first and last groups) the vertices on e are moved along e by a small
 * coordinate search for a better smallest angle; the middle keeps the paper's regular
 * pattern (triangles of angles 45-90 and 53-63 degrees). Then the triangle over e
 * (spacing 2l) is done the same way, until the base is a single edge or the triangle
 * is too short for another strip (height < 1.5 spacings): a fan from the apex. Before
 * that last fan, e may keep only its ends, or its ends and one vertex, if the strip
 * and the fan are better that way.
 *
 * Quality (tests/test_pslg_acute.c): Theorem 8's target (angles >= min(18.4, beta),
 * aspect ratio <= max(5, 1/sin beta)) holds for beta <= 5 degrees and for about 98%
 * of the other cases; the worst measured is 9.7 degrees (see the test). Not yet
 * proven; docs/pslg-plan.md section 6.
 *
 * The only vertices added are on e-lines inside I and on the legs (the endpoints of
 * each e), so the result conforms to the base subdivision and can be glued to the
 * quadtree mesh along the base. Prefix qtm_acute_. */
#ifndef QTM_ACUTE_CORNER_H
#define QTM_ACUTE_CORNER_H

#include "../core.h"

typedef struct qtm_acute_out {
    size_t npts, pcap;
    double *xy;         /* 2*npts: 0 = apex, 1..m = base b_0..b_{m-1}, then new points */
    size_t ntri, tcap;
    uint32_t *tri;      /* 3*ntri indices into xy, counterclockwise */
} qtm_acute_out;

/* Triangulates I (see above). base: 2m doubles, m >= 2; l: the nominal spacing, or
 * <= 0 to take it from the base (a middle edge when m >= 6, else the mean). The base
 * may be given in either direction. out must be zeroed (or reused after
 * qtm_acute_out_free); it is reset first. QTM_ERR_USAGE for a degenerate triangle,
 * QTM_ERR_NOMEM. */
qtm_status qtm_acute_corner(qtm_context *ctx, const double apex[2], size_t m,
                            const double *base, double l, qtm_acute_out *out);
void qtm_acute_out_free(qtm_acute_out *out);

#endif
