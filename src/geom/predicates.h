/* Exact geometric predicates for double-precision input.
 *
 * Every function here returns the sign of the exact real-number expression evaluated on
 * the given doubles: no tolerance, no "nearly zero". A floating-point filter with a
 * proven error bound answers the common case; when it cannot decide, the expression is
 * evaluated exactly with integer arithmetic (every double is an integer times a power
 * of two, so a common power-of-two scale makes all inputs integers). The exact path
 * works for every finite double, including subnormals and values near DBL_MAX.
 * Inputs must be finite (NaN/Inf give an unspecified sign). No state, thread-safe.
 * Module prefix qtm_pred_. */
#ifndef QTM_PREDICATES_H
#define QTM_PREDICATES_H

#include <math.h>

/* Sign of det [b-a, c-a]: +1 when a, b, c turn counterclockwise, -1 clockwise,
 * 0 when exactly collinear. */
int qtm_pred_orient2d(const double a[2], const double b[2], const double c[2]);

/* The same sign, with the floating-point filter inlined for the hot loops of the
 * reductions (qtm_pred_orient2d decides only when the filter cannot). */
static inline int qtm_pred_orient2d_inline(const double a[2], const double b[2], const double c[2])
{
    double detleft = (a[0] - c[0]) * (b[1] - c[1]);
    double detright = (a[1] - c[1]) * (b[0] - c[0]);
    double det = detleft - detright;
    double detsum = fabs(detleft) + fabs(detright);
    if (detsum >= 0x1p-900 && detsum <= 0x1p1020) {
        double errbound = (3.0 + 16.0 * 0x1p-53) * 0x1p-53 * detsum + 0x1p-1060;
        if (det > errbound)
            return 1;
        if (-det > errbound)
            return -1;
    }
    return qtm_pred_orient2d(a, b, c);
}

/* +1 when d lies strictly inside the circle through a, b, c (given counterclockwise),
 * -1 outside, 0 on it. For clockwise a, b, c the sign is reversed. */
/* Sign of the determinant | b-a ; c-a ; d-a |: +1 when (b-a, c-a, d-a) is a
 * right-handed frame, i.e. the tetrahedron abcd is positively oriented (VTK's and
 * TetGen's convention: d on the side of plane abc that (b-a) x (c-a) points to), -1
 * for the mirror image, 0 exactly coplanar. Exact for every finite double. */
int qtm_pred_orient3d(const double a[3], const double b[3], const double c[3], const double d[3]);

int qtm_pred_incircle(const double a[2], const double b[2], const double c[2],
                      const double d[2]);

/* How two closed segments ab and cd meet. Degenerate segments (a == b) are allowed and
 * treated as points. */
typedef enum qtm_segx {
    QTM_SEGX_DISJOINT = 0, /* no common point */
    QTM_SEGX_PROPER = 1,   /* they cross at one point interior to both */
    QTM_SEGX_TOUCH = 2,    /* exactly one common point, an endpoint of at least one */
    QTM_SEGX_OVERLAP = 3   /* collinear, sharing a piece of positive length */
} qtm_segx;
qtm_segx qtm_pred_segments(const double a[2], const double b[2], const double c[2],
                           const double d[2]);

/* 1 when p lies on the open segment ab (collinear and strictly between a and b),
 * else 0. Returns 0 when a == b. */
int qtm_pred_on_segment_interior(const double a[2], const double b[2], const double p[2]);

/* 1 when p lies on the closed segment ab, else 0. */
int qtm_pred_on_segment(const double a[2], const double b[2], const double p[2]);

/* Horizontal ray support. For segments s1 = a1b1 and s2 = a2b2 with a_i.y <= y < b_i.y
 * (both cross the horizontal line at height y, oriented upwards; a_i.y == b_i.y not
 * allowed), compares where they cross the line at height y + eps for an infinitesimal
 * eps > 0: returns the sign of x1(y + eps) - x2(y + eps), i.e. first the sign of
 * x1(y) - x2(y), and on a tie the sign of the difference of dx/dy. 0 only when the
 * two supporting lines coincide. */
int qtm_pred_cmp_xcross(const double a1[2], const double b1[2], const double a2[2],
                        const double b2[2], double y);

#endif
