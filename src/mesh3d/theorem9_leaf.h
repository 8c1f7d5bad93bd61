/* Theorem 9 (paper Sec. 6), one leaf box of the balanced octree as tetrahedra.
 *
 * Positions inside a leaf are named on its 3x3x3 grid of half-box steps: id
 * ix + 3 iy + 9 iz, ix, iy, iz in {0, 1, 2} (0..26; corners have every coordinate in
 * {0, 2}, 13 is the centre). The leaf's boundary is triangulated face by face with
 * rules that depend only on the face itself, so two leaves sharing a face (or a part of
 * one) triangulate it the same way; the tetrahedra are the cone from one apex over
 * those triangles. docs/theorem9.md gives the rules, why they conform under strong
 * 2:1 balance, and the bound tests/test_theorem9_bound.c checks over every
 * configuration. This file is pure combinatorics: the mesher substitutes coordinates
 * (a warped corner gets its input point). Prefix qtm_t9_. */
#ifndef QTM_THEOREM9_LEAF_H
#define QTM_THEOREM9_LEAF_H

#include <stdint.h>

enum { QTM_T9_CENTRE = 13, QTM_T9_SHIFTED_APEX = 27, QTM_T9_MAX_TETS = 48 };

/* A leaf beside a warped corner (but not holding its point) cones from the centre moved
 * this fraction of the way from the corner's original place through the centre towards
 * the opposite corner: the faces through the warped corner bend towards the centre,
 * and for some positions of the point the unmoved centre lies in their planes
 * (docs/theorem9.md section 3). Local id QTM_T9_SHIFTED_APEX. */
#ifndef QTM_T9_APEX_SHIFT
#define QTM_T9_APEX_SHIFT 0.5
#endif

/* What a leaf sees of its neighbours. Faces are numbered 2a + s (axis a, side s: the
 * face at local coordinate 2s); edges 4a + s1 + 2 s2 (the edge along axis a whose
 * coordinates on axes (a+1)%3 and (a+2)%3 are 2 s1 and 2 s2). */
typedef struct qtm_t9_leaf {
    uint8_t face_split;   /* bit f: the same-size box across face f is split (its four
                             children meet the face: the face centre and the face's four
                             edge midpoints are vertices) */
    uint16_t edge_mid;    /* bit e: the midpoint of edge e is a vertex */
    uint8_t parity;       /* bit a: the leaf's integer coordinate on axis a (at its level)
                             is odd; decides the diagonal of a plain face */
    int8_t warped;        /* local id of the leaf's corner that was moved to an input
                             point, or -1 (a leaf has at most one: docs/theorem9.md) */
    uint8_t apex_warped;  /* 1: the input point lies in this leaf; the cone's apex is the
                             warped corner instead of the centre */
} qtm_t9_leaf;

static inline int qtm_t9_id(int x, int y, int z) { return x + 3 * y + 9 * z; }

/* Writes the leaf's tetrahedra as 4 local ids each, positively oriented (det[b-a;
 * c-a; d-a] > 0 for the unwarped positions; for a warped leaf, positive as long as the
 * substituted point keeps them so, which the mesher checks) and returns their number
 * (<= QTM_T9_MAX_TETS). *face_centres gets a bit per face whose centre is used (a plain
 * face with edge midpoints, or a split one). The apex is the centre (13), the warped
 * corner (apex_warped) or QTM_T9_SHIFTED_APEX (a warped corner, not apex_warped). */
int qtm_t9_leaf_tets(const qtm_t9_leaf *leaf, uint8_t tets[][4], unsigned *face_centres);

/* The position, in half-box units, of the shifted apex of a leaf with a warped corner. */
void qtm_t9_shifted_apex(const qtm_t9_leaf *leaf, double p[3]);

/* The local id of face f's centre. */
int qtm_t9_face_centre(int f);

#endif
