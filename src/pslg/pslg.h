/* A validated planar straight-line graph and its faces (Triangle -p semantics).
 *
 * qtm_pslg_build checks the input's segments (no zero-length, duplicate, crossing or
 * overlapping segments, none passing through a vertex), builds the faces of the
 * planar subdivision they make, and classifies them: the unbounded face and every
 * face containing a hole point are outside the domain, every other face is inside,
 * with the attribute / area bound of the region points that fall in it. All
 * combinatorial decisions use the exact predicates of geom/predicates.h, so point
 * location is exact with respect to the segments. See docs/pslg-input.md.
 *
 * Cost: O(n log n) for sorting plus the work of a bucketing quadtree over segments
 * and vertices (leaf pairs are tested exactly); point location shoots a horizontal
 * ray through the same quadtree. Prefix qtm_pslg_. */
#ifndef QTM_PSLG_H
#define QTM_PSLG_H

#include "../core.h"

/* Flags for qtm_pslg_build. */
#define QTM_PSLG_DOMAIN 1u /* the input is a polygonal domain (Triangle -p): fail when
                            * the segments enclose nothing inside the domain, when a hole
                            * or region point is outside (or on a segment). Without it,
                            * only the segments are validated and faces classified. */
#define QTM_PSLG_COLLECT_ON_SEGMENT 2u /* validate only: list the input vertices lying on
                            * segment interiors in on_segment instead of failing (the
                            * other checks still fail); no faces are built */
#define QTM_PSLG_COLLECT_CROSSINGS 4u /* validate only: list the pairs of segments that
                            * cross properly in crossings instead of failing (overlaps
                            * and the other checks still fail); no faces are built */

typedef struct qtm_pslg_node qtm_pslg_node; /* bucketing quadtree node (private) */

/* Everything is owned by the struct. Half-edge h belongs to segment h >> 1 and runs
 * from seg[h] to seg[h ^ 1] (so half-edge 2s runs from the segment's first endpoint).
 * The face of a half-edge is the face on its left. */
typedef struct qtm_pslg {
    size_t nv;                /* input points */
    const double *pts;        /* borrowed from the input: 2*nv */
    uint32_t *canon;          /* nv: smallest index of a point with equal coordinates */
    size_t nseg;
    uint32_t *seg;            /* 2*nseg canonical endpoints (input order) */
    /* rotation system: the outgoing half-edges of canonical vertex v are
     * out[out_start[v] .. out_start[v+1]-1], sorted counterclockwise by direction,
     * starting from the direction +x (angle 0, inclusive) */
    uint32_t *out_start;      /* nv + 1 */
    uint32_t *out;            /* 2*nseg half-edges */
    uint32_t *he_next;        /* 2*nseg: next half-edge around the same face */
    uint32_t *he_cycle;       /* 2*nseg: boundary cycle of the half-edge */
    size_t ncycles;
    int32_t *cycle_face;      /* ncycles: face of each boundary cycle */
    size_t nfaces;            /* face 0 is the unbounded face */
    unsigned char *face_in_domain; /* nfaces: 1 inside the domain */
    int32_t *face_region;     /* nfaces: region point index that set the attribute, -1 */
    double *face_attr;        /* nfaces: regional attribute (0 without region point) */
    double *face_max_area;    /* nfaces: area bound (<= 0: none) */
    int32_t *hole_face;       /* nholes: face of each hole point */
    size_t nholes;
    double domain_area;       /* area inside the domain (polygon minus holes) */
    double min_angle_domain;  /* smallest angle (degrees) between consecutive segments
                                 at a vertex, over the angles that open into the domain;
                                 360 when no vertex has two segments */
    uint32_t min_angle_vertex;/* its vertex (canonical index), UINT32_MAX if none */
    double min_angle_all;     /* the same over all angles, inside the domain or not */
    size_t n_isolated;        /* canonical points on no segment */
    size_t n_isolated_outside;/* ... of which outside the domain (or in a hole) */
    /* bucketing quadtree (translated coordinates: x - cx, y - cy) */
    double cx, cy, tol;
    qtm_pslg_node *nodes;
    size_t nnodes;
    uint32_t *items;          /* leaf item lists: s < nseg segment, nseg + v vertex */
    /* QTM_PSLG_COLLECT_ON_SEGMENT: (segment, canonical vertex) pairs, the vertex on
     * the segment's interior; unordered, possibly repeated */
    uint32_t *on_segment;
    size_t n_on_segment;
    /* QTM_PSLG_COLLECT_CROSSINGS: (segment, segment) pairs that cross at a point
     * interior to both; unordered, possibly repeated */
    uint32_t *crossings;
    size_t n_crossings;
} qtm_pslg;

/* Validates and classifies the input's PSLG. On failure *out is NULL and the message
 * names the offending segments by their 1-based input index, with FILE:LINE when the
 * input was read from a file (QTM_ERR_INPUT), or QTM_ERR_NOMEM. The input must outlive
 * the result (its points are borrowed). */
qtm_status qtm_pslg_build(qtm_context *ctx, const qtm_input *in, unsigned flags,
                          qtm_pslg **out);
void qtm_pslg_free(qtm_pslg *g);

/* Where a point lies. */
typedef struct qtm_pslg_loc {
    int32_t face;       /* face containing p, or -1 when p is on a segment or vertex */
    int64_t segment;    /* segment p lies on (interior or endpoint), or -1 */
    int64_t vertex;     /* canonical vertex at p, or -1 */
} qtm_pslg_loc;
void qtm_pslg_locate(const qtm_pslg *g, const double p[2], qtm_pslg_loc *loc);

/* The face containing canonical vertex v, which must be on no segment (an isolated
 * vertex: qtm_pslg_locate reports it as on a vertex, face -1). */
int32_t qtm_pslg_isolated_vertex_face(const qtm_pslg *g, uint32_t v);

/* 1 strictly inside the domain, 0 outside or in a hole, 2 on a segment or vertex. */
int qtm_pslg_in_domain(const qtm_pslg *g, const double p[2]);

/* Face of p if it is strictly inside the domain (else -1), with the face's attribute
 * and area bound (either pointer may be NULL). */
int32_t qtm_pslg_region(const qtm_pslg *g, const double p[2], double *attr,
                        double *max_area);

/* The face containing p found from the listed segments alone (the first of them hit
 * by the ray from p + (0, eps) towards +x, exactly as qtm_pslg_locate does), for a
 * caller who knows that every segment meeting the ray from p to x = xmax (plus a
 * rounding margin) is listed: -1 when p is on a listed segment, -2 when no listed
 * segment is hit by x = xmax (then use qtm_pslg_locate). Does not notice isolated
 * vertices at p (qtm_pslg_locate reports those as on a vertex). O(n). */
int32_t qtm_pslg_face_near(const qtm_pslg *g, const double p[2], const uint32_t *segs, size_t n, double xmax);

/* The face on the left of half-edge h. */
int32_t qtm_pslg_he_face(const qtm_pslg *g, uint32_t h);

/* 1 when segment s has the domain on at least one side (a hole point's region may
 * reach a segment from both sides: then it is in no triangle). */
int qtm_pslg_segment_bounds_domain(const qtm_pslg *g, uint32_t s);

/* ---- nearest foreign neighbours (paper Sec. 5, crowding rules C1 and C3) ------
 * Foreign to a vertex v: every other vertex and every point of a segment not
 * incident to v. Foreign to the interior points of segment s: every vertex other
 * than s's endpoints and every point of a segment sharing no endpoint with s (a walk
 * along the boundary to anything else passes through at most one vertex). Distances
 * are Euclidean, not the paper's geodesic ones (never larger, so refinement with them
 * can only over-refine), squared, in floating point; INFINITY when nothing is
 * foreign. src/pslg/foreign.c, branch and bound over the bucketing quadtree. */
/* From canonical vertex v. */
double qtm_pslg_foreign_dist2_vertex(const qtm_pslg *g, uint32_t v);
/* From the piece pq of segment s (e.g. s clipped to a quadtree box; pq must lie on
 * s). */
double qtm_pslg_foreign_dist2_piece(const qtm_pslg *g, uint32_t s, const double p[2],
                                    const double q[2]);
/* The same, also naming the nearest foreign item in *item (s < nseg a segment,
 * nseg + v a canonical vertex; UINT32_MAX when nothing is foreign). */
double qtm_pslg_foreign_nearest_piece(const qtm_pslg *g, uint32_t s, const double p[2],
                                      const double q[2], uint32_t *item);
/* Squared distance from point x to an item named as above (a vertex or a segment). */
double qtm_pslg_item_dist2_point(const qtm_pslg *g, uint32_t item, const double x[2]);

#endif
