/* A point set as a polygonal domain (qtm_options.domain, docs/pslg-input.md section 7):
 * the PSLG whose boundary is the points' bounding box or convex hull and whose other
 * points are isolated interior vertices, for the polygon mesher (Theorems 6-8).
 * Prefix qtm_domain_. */
#ifndef QTM_DOMAIN_FROM_POINTS_H
#define QTM_DOMAIN_FROM_POINTS_H

#include "../core.h"

/* Builds *out: the n points pts (2n doubles, pairwise distinct: deduplicate first) as
 * points 0..n-1, then the *nadded added vertices (box corners that are not input
 * points; none for the hull), and the boundary cycle as segments with marker 1. Every
 * input point exactly on the boundary is a vertex of the cycle (the validator refuses
 * a segment through a point). domain is QTM_DOMAIN_BOX or QTM_DOMAIN_HULL. Fails with
 * QTM_ERR_INPUT when the domain has no area (box of zero width or height; hull of
 * collinear points, or a single point), QTM_ERR_NOMEM out of memory. */
qtm_status qtm_domain_from_points(qtm_context *ctx, int domain, size_t n, const double *pts, qtm_input **out,
                                  size_t *nadded);

#endif
