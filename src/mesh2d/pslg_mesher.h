/* Quadtree mesher for polygonal domains (paper Sec. 5, Theorems 6-7): triangles inside
 * the domain of a PSLG (Triangle -p semantics: holes, outside of the outer boundary
 * removed), every input vertex a mesh vertex (bit-exact, the first vertices), every
 * input segment a chain of mesh edges (listed in m->edges with the segment's marker),
 * region attributes in m->elem_attr when the input has regions.
 *
 * Every triangle is checked as it is made against aspect ratio <= max(5, 1/sin beta)
 * and angles >= min(18.4 degrees, beta) (beta: the smallest input angle opening into
 * the domain). A miss is never output: QTM_ERR_UNSUPPORTED "not supported yet" when
 * neither the plain construction nor the corner cuts (pslg_acute.c, Theorem 8: Fig. 9,
 * fans of wedges sharing interface legs, the ladder) reach it. Size fields: with opt->max_size no edge
 * is longer than it, and every triangle of a region with a max_area has no larger
 * area (checked per triangle; docs section 7).
 * How the paper's constructions were realised: docs/theorem6-8.md. */
#ifndef QTM_PSLG_MESHER_H
#define QTM_PSLG_MESHER_H

#include "../core.h"

/* With opt->coarsen (and the aspect guarantee) the mesh comes back reduced
 * (m->reduced = 1): each block of leaves is reduced as it is emitted, then the whole
 * (src/improve/coarsen_window.h, docs/pslg-speed.md); else it is the raw construction. */
qtm_status qtm_mesh_pslg(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, qtm_mesh **out);

/* Internal (pslg_acute.c): the mesher without the acute-corner retry; returns
 * QTM_ERR_UNSUPPORTED_ACUTE (message set) when an acute input misses the bound. */
#define QTM_ERR_UNSUPPORTED_ACUTE ((qtm_status)100)
qtm_status qtm__mesh_pslg_plain(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, qtm_mesh **out);
/* Theorem 8 by cutting the isosceles corner triangles (Fig. 9). */
qtm_status qtm__mesh_pslg_acute(qtm_context *ctx, const qtm_input *in, const qtm_options *opt, qtm_mesh **out);
/* 1 when the input is a polygonal domain with an angle below asin(1/5) = 11.54
 * degrees, where the plain construction cannot meet the bound: cut first; 2 when
 * the segments bound no face (Theorem 6, the root box) and meet at such an angle:
 * neither construction can, refuse before meshing. */
int qtm__pslg_cut_first(const qtm_input *in);

#endif
