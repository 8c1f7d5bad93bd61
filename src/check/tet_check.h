/* The mesh checker for tetrahedral meshes (dim 3, 4 nodes per element), under the
 * public qtm_check_mesh. What "valid" means (all must hold):
 *  - every corner is a vertex index < nv, the four corners distinct;
 *  - every used vertex is finite, no two used vertices coincide;
 *  - every tetrahedron is positively oriented, det[b-a; c-a; d-a] > 0 (VTK's and
 *    TetGen's convention), decided exactly;
 *  - no face is in three or more tetrahedra, and a face in two is used with opposite
 *    orientations (the two lie on its two sides);
 *  - no used vertex lies in a boundary face or strictly inside a boundary edge (a
 *    hanging vertex: the neighbours do not conform), decided exactly;
 *  - the volumes add up to the volume the boundary faces enclose (divergence theorem;
 *    1e-9 relative): a mesh wrapped twice around its boundary fails it;
 *  - the boundary's Euler characteristic is twice the mesh's (V - E + F over the
 *    boundary faces against V - E + F - T): an interface triangulated differently on
 *    its two sides leaves faces of one tetrahedron inside, which the volume test cannot
 *    see (they cancel), but which break this count when they do not close up; so does
 *    a domain pinched at a vertex or an edge (not a manifold);
 *  - with input points (x, y, z triples): each is a vertex, bit-exact.
 * Not checked yet: boundary faces that cross or overlap each other (a self-intersecting
 * boundary; two tetrahedra meeting in a square with crossing diagonals, which looks
 * like a flat cavity and passes every test above).
 * Quality: dihedral angles, aspect ratio (longest edge / smallest height), radius-edge
 * ratio (circumradius / shortest edge). Prefix qtm_check_tets. */
#ifndef QTM_CHECK_TET_CHECK_H
#define QTM_CHECK_TET_CHECK_H

#include "../core.h"
#include "qtmesh_check.h"

/* Fills the whole *rep for a tetrahedral mesh. QTM_OK when the report was computed
 * (valid or not), QTM_ERR_USAGE for a mesh that is not 3D tetrahedra, QTM_ERR_LIMIT
 * beyond 2^32-1 faces, QTM_ERR_NOMEM. */
qtm_status qtm_check_tets(qtm_context *ctx, const qtm_mesh *m, const double *input_xyz, size_t n_input,
                          qtm_check_report *rep);

#endif
