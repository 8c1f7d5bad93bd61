/* Triangulation of the isosceles triangle cut off at an acute input angle (paper
 * Sec. 5.2, Fig. 9; Theorem 8).
 *
 * Input: the apex v (the input vertex with angle beta < 90 degrees) and the base of
 * the isosceles triangle I, subdivided by the vertices the quadtree warped onto it:
 * b_0 .. b_{m-1}, b_0 and b_{m-1} on the two legs, all edges of length l except the
 * first two and the last two, which are in [l/2, 3l/2].
 *
 * Construction (Fig. 9, with the ends made concrete). Level by level: the segment e
 * parallel to the base at distance l towards the apex, its ends on the legs; the
 * strip between the base and e is triangulated by a "ladder" (every triangle has an
 * edge on the base or on e), and e's vertices are chosen with it, by one dynamic
 * programme over candidate positions on e (across from every base vertex and base
 * edge midpoint, and e's halves, thirds and quarters; the paper's vertices, across
 * from the middle members of the groups {b0,b1,b2}, {b2,b3,b4}, ..., are among
 * them) that maximises the worst triangle quality (angle / target, target aspect /
 * aspect). Gaps on e are kept in [l, 3l] (the next level's [l'/2, 3l'/2], l' = 2l)
 * when that meets the targets; otherwise a lookahead finishes the construction with
 * strips at distance l/2, l, 3l/2 and gap ranges [l, 3l], [l/2, 4l], any, and keeps
 * the best. Then the triangle over e (spacing 2l) is done the same way, until the
 * base is a single edge or the triangle is too short for another strip (height <
 * 1.5 spacings): a fan from the apex, or one more strip halfway up if the fan misses
 * the target and the strip does better.
 *
 * Quality (tests/test_pslg_acute.c, about 14000 cases: beta 1..89 degrees, end
 * lengths l/2, l, 3l/2 on 1..13 base edges, random long bases): every angle >=
 * min(18.4, beta) and aspect ratio <= max(5, 1/sin beta), Theorem 8's bound. This
 * is measured on those cases, not proven for all.
 *
 * The only vertices added are on e-lines inside I and on the legs (the endpoints of
 * each e), so the result conforms to the base subdivision and can be glued to the
 * quadtree mesh along the base. Prefix qtm_acute_. */
#ifndef QTM_ACUTE_CORNER_H
#define QTM_ACUTE_CORNER_H

#include "../core.h"
#include "pslg.h"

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

/* Several cut wedges at one apex, consecutive counterclockwise, sharing their legs
 * (interface segments: a leg point is one vertex of both wedges): wedge j's base
 * b_j has nb[j] points from leg j's point to leg j+1's point (leg nw = leg 0 when
 * cyclic, i.e. the wedges go all the way round), the apex on its left; base holds
 * them concatenated. All legs have about the same length. Chords at common radii
 * (parallel to each base) split every wedge into strips triangulated as in
 * qtm_acute_corner, then a fan from the apex; the strip heights are searched for the
 * bound aspect <= amax, angles >= amin (docs/theorem6-8.md section 6c). out: 0 the
 * apex, 1.. the base points as given (a shared leg point twice), then new points;
 * triangles counterclockwise; *worst the worst min(amax / aspect, angle / amin)
 * (>= 1: the bound holds). QTM_ERR_USAGE for a base of < 2 points, QTM_ERR_NOMEM. */
qtm_status qtm_acute_fan(qtm_context *ctx, const double apex[2], size_t nw, int cyclic, const size_t *nb,
                         const double *base, double amax, double amin, qtm_acute_out *out, double *worst);

/* ---- finding and sizing the cuts (paper Sec. 5.2, before Theorem 8) -------------- */

/* A wedge between consecutive segments at a vertex that opens into the domain. */
typedef struct qtm_pslg_wedge {
    uint32_t v;       /* canonical vertex (the apex) */
    uint32_t h1, h2;  /* outgoing half-edges; h2 follows h1 counterclockwise and the
                         wedge from h1 to h2 (counterclockwise) is inside the domain */
    double angle;     /* degrees */
} qtm_pslg_wedge;

/* All wedges opening into the domain with angle < max_deg (90 for the cuts of
 * Theorem 8), by vertex, counterclockwise. *out is malloc'ed (NULL when none). */
qtm_status qtm_pslg_acute_wedges(qtm_context *ctx, const qtm_pslg *g, double max_deg,
                                 qtm_pslg_wedge **out, size_t *n);

/* Leg length of the largest isosceles triangle with apex v and legs along the unit
 * directions d1, d2 that fits in the box [lo, hi] (which contains v): the smaller
 * of the two distances from v to the box boundary along d1 and d2 (a triangle is
 * inside a box iff its corners are), shortened by a relative 1e-9, and at most cap
 * (e.g. the shorter leg segment). 0 when v is on the boundary facing a leg. */
double qtm_acute_leg_length(const double v[2], const double d1[2], const double d2[2],
                            const double lo[2], const double hi[2], double cap);

#endif
