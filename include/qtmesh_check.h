/* qtmesh mesh checker: is a 2D triangle mesh valid, does it conform to its input, and
 * which quality bounds does it meet? Computed from the mesh's arrays alone (nothing is
 * trusted from the generator), so it also checks meshes read from files or made by other
 * programs. What `qtmesh check`, `qtmesh stats` and `qtmesh mesh --stats` print.
 * Companion of qtmesh.h, same conventions: a status per call, the message in the
 * context, no global state. MIT licence, see LICENSE.
 *
 *     qtm_check_report rep;
 *     qtm_check_report_init(&rep);
 *     if (qtm_check_mesh(ctx, mesh, input, &rep) != QTM_OK) ... qtm_context_message(ctx)
 *     if (!qtm_check_meets(&rep, QTM_REQUIRE_ASPECT4)) ... rep.first_inverted, ...
 *
 * What "valid" means (all must hold):
 *  - every element corner is a vertex index < nv and the three corners are distinct;
 *  - every used vertex has finite coordinates, and no two used vertices coincide;
 *  - every triangle is counterclockwise with nonzero area (exact orientation test);
 *  - no edge is in more than two triangles, and an edge in two triangles is used in
 *    opposite directions (no folds);
 *  - no used vertex lies strictly inside a boundary edge (hanging vertex, T-junction);
 *  - no overlap: boundary edges do not cross each other, and sample points next to the
 *    boundary (up to 200000 of them) are covered exactly once;
 *  - with an input: every input point is a vertex, bit-exact (-0 and +0 are one point);
 *    with segments: every segment is a chain of mesh edges through vertices within 1e-9
 *    times the input's diameter of it; no hole point is strictly inside a triangle; and
 *    the meshed area equals the domain's (1e-9 relative). Input points and segments
 *    with the domain on neither side need not be meshed (Triangle's rule): they are
 *    counted apart, not as missing.
 * Unused vertices are counted but do not make a mesh invalid.
 * Cost: O(n log n) time, about 40 bytes per triangle of extra memory. */
#ifndef QTMESH_CHECK_H
#define QTMESH_CHECK_H

#include "qtmesh.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The report. Extensible: it starts with its size, which the caller sets (with
 * qtm_check_report_init) to the sizeof it was compiled with, and the library fills
 * exactly that many bytes. Later versions only append fields at the end, so a program
 * built against this header keeps working with a later library. Never reorder or remove
 * a field here (qtm_quality changes only with qtmesh.h's major version). "First"
 * offenders are 0-based indices, -1 when there is none. */
typedef struct qtm_check_report {
    size_t size;                    /* in: sizeof(qtm_check_report) (report_init) */
    int valid;                      /* all validity conditions above hold */
    int meets_aspect4;              /* aspect <= 4 (1 + 1e-12) */
    int meets_polygon;              /* aspect <= 5 (1 + 1e-12), angles >= atan(1/3) =
                                       18.43 (Theorems 6-8 when no input angle is less) */
    int meets_nonobtuse;            /* max angle <= 90 + 1e-9 */
    int meets_acute;                /* angles in [36.87-1e-9, 80+1e-9], aspect <= 5/3+1e-12 */
    qtm_quality quality;            /* angles, aspect ratios, area (qtm_mesh_quality); its
                                       angle histogram uses Triangle's bins: [0,10) ...
                                       [70,80), [80,90] (right angles there), (90,100] ...
                                       (170,180] */
    size_t num_vertices, num_elements;
    /* defects (each nonzero count makes the mesh invalid) */
    size_t num_bad_elements;        /* a corner out of range, or repeated corners */
    size_t num_nonfinite;           /* used vertices with NaN or infinite coordinates */
    size_t num_duplicate_vertices;  /* used vertices at the same point as an earlier one */
    size_t num_inverted;            /* clockwise triangles */
    size_t num_zero_area;           /* triangles with exactly collinear corners */
    size_t num_nonmanifold_edges;   /* edges in three or more triangles */
    size_t num_folded_edges;        /* edges used twice in the same direction */
    size_t num_hanging;             /* vertices strictly inside a boundary edge */
    size_t num_boundary_crossings;  /* pairs of boundary edges whose interiors cross */
    size_t num_winding_bad;         /* samples covered by != 1 layer */
    size_t num_missing_input;       /* input points not found bit-exact */
    size_t num_missing_segments;    /* segments that are not a chain of mesh edges */
    size_t num_covered_holes;       /* hole points strictly inside some triangle */
    int overlap;                    /* boundary crossings or bad windings found */
    int area_mismatch;              /* the meshed area (area_sum_abs) differs from
                                       domain_area by more than 1e-9 relative */
    /* what was looked at */
    size_t num_edges;               /* distinct edges */
    size_t num_boundary_edges;      /* edges in exactly one triangle */
    size_t num_winding_samples;     /* sample points tested for coverage */
    size_t num_unused_vertices;     /* vertices in no element (not an error) */
    size_t num_input;               /* input points checked (0 without an input) */
    size_t num_segments;            /* input segments checked */
    size_t num_holes;               /* hole points checked */
    size_t num_input_outside;       /* input points in the vertex list, in no triangle,
                                       with the domain not around them (not an error) */
    size_t num_segments_outside;    /* segments with the domain on neither side, not
                                       meshed (not an error) */
    double area_sum_abs;            /* sum of |triangle area| */
    double area_boundary;           /* signed area enclosed by the boundary chain */
    double domain_area;             /* the input's domain area (0: not known) */
    /* first offenders */
    long long first_bad_element, first_inverted, first_zero_area; /* elements */
    long long first_nonmanifold[2], first_folded[2];              /* edges (vertices) */
    long long first_hanging, first_hanging_edge[2];   /* a vertex, the edge it is on */
    long long first_duplicate_vertex;                 /* a vertex */
    long long first_missing_input;                    /* an input point */
    long long first_missing_segment;                  /* an input segment */
    long long first_covered_hole;                     /* an input hole point */
    /* ---- since 0.2: tetrahedral meshes (dim 3, 4 nodes per element). For them
     * num_bad_elements, num_nonfinite, num_duplicate_vertices, num_inverted (negative
     * volume), num_zero_area (zero volume), num_hanging (vertices in a boundary face or
     * edge), num_unused_vertices and num_missing_input mean the same as above; the
     * 2D-only fields stay 0 and quality is not filled in. */
    size_t num_faces;               /* distinct triangular faces */
    size_t num_boundary_faces;      /* faces of exactly one tetrahedron */
    size_t num_nonmanifold_faces;   /* faces of three or more tetrahedra */
    size_t num_folded_faces;        /* faces whose two tetrahedra are on the same side */
    int volume_mismatch;            /* the volumes do not add up (1e-9 relative) to the
                                       volume the boundary faces enclose */
    double volume_sum;              /* sum of the tetrahedra's volumes */
    double volume_boundary;         /* volume enclosed by the boundary faces */
    double min_dihedral_deg, max_dihedral_deg;
    double max_aspect3;             /* longest edge / smallest height, over all */
    double max_radius_edge;         /* circumradius / shortest edge, over all */
    long long first_nonmanifold_face[3], first_folded_face[3]; /* faces (vertices) */
    /* Euler characteristics: of the mesh, V - E + F - T, and of its boundary surface,
     * V - E + F over the boundary faces. A conforming mesh of a 3-manifold with
     * boundary has the second twice the first; euler_mismatch (invalid) otherwise,
     * e.g. for interfaces triangulated differently on their two sides in ways that do
     * not close up, or a domain pinched at a vertex or edge. Not caught by it (nor by
     * anything else yet): two tetrahedra meeting in a square with crossing diagonals,
     * which looks like a flat cavity (docs/tet-check.md). */
    long long euler_char, euler_char_boundary;
    int euler_mismatch;
    /* new fields go here, at the end */
} qtm_check_report;

/* Zeroes *rep and sets rep->size: call it before qtm_check_mesh. Inline on purpose, so
 * the size is the one this program was compiled with. */
static inline void qtm_check_report_init(qtm_check_report *rep)
{
    unsigned char *p = (unsigned char *)rep; /* no <string.h> needed, C and C++ */
    for (size_t i = 0; i < sizeof *rep; i++)
        p[i] = 0;
    rep->size = sizeof *rep;
}

/* Checks m (2D triangles, or 3D tetrahedra: tetrahedral meshes take no input yet)
 * and fills *rep. input may be NULL (the mesh alone); else its
 * points must all be vertices of m, and its segments and holes are checked as above.
 * Returns QTM_OK when the report was computed, whether or not the mesh is valid (see
 * rep->valid); then and for the errors on m the report is fully written, with the
 * counts found so far. QTM_ERR_USAGE for a NULL m or rep, a rep->size this library
 * does not know (rep is left alone), a mesh that is not 2D triangles or an input that
 * is not 2D; QTM_ERR_LIMIT for more than 2^32-1 half-edges; QTM_ERR_NOMEM. */
QTM_API qtm_status qtm_check_mesh(qtm_context *ctx, const qtm_mesh *m, const qtm_input *input,
                                  qtm_check_report *rep);

/* The quality bounds a mesh can be required to meet (qtmesh check --require KIND). */
typedef enum qtm_requirement {
    QTM_REQUIRE_NONE = 0,       /* no bound: qtm_check_meets is rep->valid */
    QTM_REQUIRE_ASPECT4 = 1,    /* "aspect4": aspect ratio <= 4 (the root box) */
    QTM_REQUIRE_POLYGON = 2,    /* "polygon": aspect <= 5, angles >= 18.43 (a hull, box
                                   or .poly domain whose input angles are >= 18.43) */
    QTM_REQUIRE_NONOBTUSE = 3,  /* "nonobtuse": angles <= 90 */
    QTM_REQUIRE_ACUTE = 4       /* "acute": angles in [36.87, 80], aspect <= 5/3 */
} qtm_requirement;

/* 1 when rep says the mesh is valid and meets req, else 0 (also for a NULL rep or an
 * unknown req). */
QTM_API int qtm_check_meets(const qtm_check_report *rep, qtm_requirement req);
/* The requirement called name ("aspect4", "polygon", "nonobtuse" or "acute"): QTM_OK
 * and *out, or QTM_ERR_USAGE (also for NULL arguments) with a message naming them; ctx
 * may be NULL (no message kept), e.g. while parsing options. */
QTM_API qtm_status qtm_requirement_from_name(qtm_context *ctx, const char *name,
                                             qtm_requirement *out);
/* The name of req (as above); NULL for QTM_REQUIRE_NONE or an unknown value. */
QTM_API const char *qtm_requirement_name(qtm_requirement req);

#ifdef __cplusplus
}
#endif
#endif
