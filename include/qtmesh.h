/* qtmesh: provably good quadtree mesh generation (Bern, Eppstein, Gilbert 1994).
 *
 * One public header. Conventions:
 *  - Every call that can fail returns a qtm_status; the human-readable message of the
 *    last failure is kept in the qtm_context passed to the call (never in a global).
 *  - Objects come in _new/_free pairs; every _free(NULL) does nothing.
 *  - Pointers returned by accessors are borrowed: they stay valid until the owning
 *    object is freed.
 *  - The library never prints, never exits and keeps no file-scope state, so two
 *    meshes can be generated in two threads at once with two contexts.
 * MIT licence, see LICENSE. */
#ifndef QTMESH_H
#define QTMESH_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The version, written only here: CMake reads these three numbers for project()
 * (cmake/qtmesh_version.cmake), and the string is built from them. qtm_version()
 * returns the string the library was built with. */
#define QTM_VERSION_MAJOR 0
#define QTM_VERSION_MINOR 2
#define QTM_VERSION_PATCH 0
#define QTM_VERSION_STR_(x) #x
#define QTM_VERSION_XSTR_(x) QTM_VERSION_STR_(x)
#define QTM_VERSION_STRING                                                              \
    QTM_VERSION_XSTR_(QTM_VERSION_MAJOR) "." QTM_VERSION_XSTR_(QTM_VERSION_MINOR) "."    \
    QTM_VERSION_XSTR_(QTM_VERSION_PATCH)
#define QTM_VERSION QTM_VERSION_STRING /* the older name */

#if defined(__GNUC__)
#define QTM_API __attribute__((visibility("default")))
#else
#define QTM_API
#endif

/* The library's version, "MAJOR.MINOR.PATCH": compare with QTM_VERSION_STRING to see
 * whether the library at run time is the one the header came from. */
QTM_API const char *qtm_version(void);

typedef enum qtm_status {
    QTM_OK = 0,
    QTM_ERR_INPUT = 1,       /* bad input: NaN, empty, collinear-only, too close, ... */
    QTM_ERR_USAGE = 2,       /* bad argument or option value */
    QTM_ERR_NOMEM = 3,       /* out of memory */
    QTM_ERR_LIMIT = 4,       /* a limit hit: max_vertices (or the machine's default),
                                a size the tree's depth or 32-bit indices cannot hold */
    QTM_ERR_INTERNAL = 5,    /* a self-check failed: a bug, please report */
    QTM_ERR_CANCELLED = 6,   /* the progress callback asked to stop */
    QTM_ERR_UNSUPPORTED = 7, /* valid input or options this version cannot mesh yet
                                (the message says what is missing) */
    QTM_ERR_IO = 8           /* a file could not be opened, read, written or renamed
                                (the message names it and the system's reason) */
} qtm_status;

/* A short lower-case name of a status ("ok", "input", "usage", "nomem", "limit",
 * "internal", "cancelled", "unsupported", "io"; "unknown" for other values), for
 * logs and machine-readable reports. */
QTM_API const char *qtm_status_name(qtm_status st);

/* What the mesh must guarantee (paper theorem in brackets). */
typedef enum qtm_guarantee {
    QTM_GUARANTEE_ASPECT = 0,   /* aspect ratio <= 4 [Thm 1] */
    QTM_GUARANTEE_NONOBTUSE = 1,/* max angle <= 90, aspect ratio <= 2 [Thm 2] */
    QTM_GUARANTEE_ACUTE = 2     /* angles in [36.87, 80], aspect <= 5/3 [Thm 4] */
} qtm_guarantee;

/* What a point set without segments is meshed in (qtm_options.domain). A box or hull
 * domain is meshed by the polygon mesher (Theorems 6-8, aspect guarantee only) as a
 * PSLG: the boundary as segments with marker 1 through every input point on it, the
 * other points as interior vertices (docs/pslg-input.md section 7). */
typedef enum qtm_domain {
    QTM_DOMAIN_ROOT = 0,        /* the whole root box of the quadtree (the paper's) */
    QTM_DOMAIN_BOX = 1,         /* the points' axis-aligned bounding box; its corners
                                   are added after the input points when needed */
    QTM_DOMAIN_HULL = 2,        /* the points' convex hull (as Triangle meshes them) */
    QTM_DOMAIN_AUTO = 3,        /* default: the hull for the aspect guarantee, the root
                                   box for nonobtuse and acute (no hull mesher yet),
                                   for collinear points, and (with a warning) when
                                   the hull mesher refuses the input */
    QTM_DOMAIN_POLYGON = 4      /* reported only (qtm_mesh_info): the domain the
                                   input's segments bound (Triangle -p) */
} qtm_domain;

/* Per-thread state: error message, allocation counters. */
typedef struct qtm_context qtm_context;
/* The input: points (and, later, segments and holes). */
typedef struct qtm_input qtm_input;
/* A generated (or read) mesh. */
typedef struct qtm_mesh qtm_mesh;

/* ---- context ---------------------------------------------------------------- */
/* Returns NULL only when out of memory. */
QTM_API qtm_context *qtm_context_new(void);
QTM_API void qtm_context_free(qtm_context *ctx);
/* Message of the last failed call on this context ("" if none). Borrowed. */
QTM_API const char *qtm_context_message(const qtm_context *ctx);
/* Warnings of the last successful generate (e.g. merged duplicates); "" if none. */
QTM_API const char *qtm_context_warnings(const qtm_context *ctx);
/* Optional progress callback, called from generate with a fraction in [0,1].
 * Returning non-zero cancels generate (status QTM_ERR_CANCELLED). */
typedef int (*qtm_progress_fn)(void *user, const char *stage, double fraction);
QTM_API void qtm_context_set_progress(qtm_context *ctx, qtm_progress_fn fn, void *user);

/* ---- input ------------------------------------------------------------------ */
/* dim 2, or 3 for a point set meshed with tetrahedra (Theorem 9: aspect ratio, longest
 * edge over smallest height, <= 14.1, dihedral angles in [8.9, 164.6] degrees, in the
 * root box; qtm_mesh_get_info reports these bounds, its angles being dihedral). */
QTM_API qtm_status qtm_input_new(qtm_context *ctx, int dim, qtm_input **out);
QTM_API void qtm_input_free(qtm_input *in);
/* Appends n points; coords holds n*dim doubles. Values are copied. */
QTM_API qtm_status qtm_input_add_points(qtm_context *ctx, qtm_input *in, size_t n,
                                const double *coords);
QTM_API size_t qtm_input_num_points(const qtm_input *in);
QTM_API int qtm_input_dim(const qtm_input *in);
QTM_API const double *qtm_input_points(const qtm_input *in);

/* ---- segments, holes, regions (PSLG input; Theorems 6-8) -------------------- */
/* A planar straight-line graph: the points above plus segments between them, hole
 * points and region points, with Triangle's -p meaning (docs/pslg-input.md). The
 * segments must not cross or overlap; a segment through an input point is split there
 * (with a warning, docs/pslg-input.md 3a). This is checked when the input is meshed,
 * with messages naming the segments by their 1-based index (and file line when read
 * from a .poly file). */
/* Appends nseg segments: endpoints holds 2*nseg 0-based point indices (the points may
 * be added before or after; indices are checked when meshing). markers holds nseg
 * boundary markers, or is NULL for all 0. Values are copied. */
QTM_API qtm_status qtm_input_add_segments(qtm_context *ctx, qtm_input *in, size_t nseg,
                                          const uint32_t *endpoints, const int32_t *markers);
/* Appends n hole points (xy: 2n doubles): the region containing each, up to the
 * enclosing segments, is not meshed. */
QTM_API qtm_status qtm_input_add_holes(qtm_context *ctx, qtm_input *in, size_t n,
                                       const double *xy);
/* Appends n region points (xy: 2n doubles) with a regional attribute each (attr: n
 * doubles, or NULL for 0) and a maximum triangle area each (max_area: n doubles,
 * or NULL; a value <= 0 means no constraint). */
QTM_API qtm_status qtm_input_add_regions(qtm_context *ctx, qtm_input *in, size_t n,
                                         const double *xy, const double *attr,
                                         const double *max_area);
/* Crossing segments made valid input, as Triangle -p does by default: each point
 * where two segments cross (interior to both) becomes a new vertex, rounded to the
 * nearest doubles (so it is NOT exactly on either segment), and both segments are
 * split there; the pieces keep the segment's marker, and messages still name the
 * user's segment. Repeats while the rounded pieces cross others (a bounded number of
 * rounds, then QTM_ERR_INPUT). *out is a new input (free with qtm_input_free): the
 * input's points, then the inserted ones; its segments, holes, regions, markers and
 * attributes; a copy when nothing crossed. *ninserted (may be NULL) counts the new
 * points; a context warning says so. Overlapping segments stay QTM_ERR_INPUT. */
QTM_API qtm_status qtm_input_split_crossings(qtm_context *ctx, const qtm_input *in, qtm_input **out,
                                             size_t *ninserted);
QTM_API size_t qtm_input_num_segments(const qtm_input *in);
QTM_API const uint32_t *qtm_input_segments(const qtm_input *in);   /* 2*nseg, borrowed */
QTM_API const int32_t *qtm_input_segment_markers(const qtm_input *in); /* nseg */
QTM_API size_t qtm_input_num_holes(const qtm_input *in);
QTM_API const double *qtm_input_holes(const qtm_input *in);        /* 2*nholes */
QTM_API size_t qtm_input_num_regions(const qtm_input *in);
/* 4 doubles per region: x, y, attribute, max_area (<= 0: none). Borrowed. */
QTM_API const double *qtm_input_regions(const qtm_input *in);
/* ---- end of segments, holes, regions ---------------------------------------- */

/* ---- point attributes and markers (Triangle .node columns) ------------------- */
/* Sets k attributes for each of the points added so far: attr holds num_points*k
 * doubles (copied; k = 0 removes them). They are carried to the mesh vertices
 * (qtm_mesh_vertex_attributes; docs/triangle-conventions.md); points added later
 * get interpolated values, as Steiner vertices do. NULL in, or NULL attr with k > 0:
 * QTM_ERR_USAGE. */
QTM_API qtm_status qtm_input_set_point_attributes(qtm_context *ctx, qtm_input *in, size_t k,
                                                  const double *attr);
/* Sets the boundary marker of each of the points added so far (num_points values,
 * copied; points added later have marker 0). NULL in or markers: QTM_ERR_USAGE. */
QTM_API qtm_status qtm_input_set_point_markers(qtm_context *ctx, qtm_input *in,
                                               const int32_t *markers);

/* ---- size field -------------------------------------------------------------- */
/* The wanted edge length at point x (dim coordinates; dim is 2 today, the signature
 * is the same for 3D), or +INFINITY for no constraint there. */
typedef double (*qtm_size_fn)(const double *x, int dim, void *user);

/* A size field given by a background triangle mesh: one wanted edge length h per
 * vertex, linearly interpolated inside each triangle, +INFINITY (no constraint)
 * outside the mesh. Use it as qtm_options.size_field = qtm_size_field_eval with
 * size_field_user = the field (the meshers then take the field's exact minimum
 * over a box instead of sampling it). */
typedef struct qtm_size_field qtm_size_field;
/* Builds the field from nv vertices (xy: 2 nv doubles), their lengths (h: nv
 * doubles, each finite and > 0) and nt triangles (tri: 3 nt 0-based vertex indices,
 * counterclockwise). Values are copied. The mesh must be valid: QTM_ERR_INPUT with a
 * message naming the 1-based vertex or triangle for a length that is not finite
 * and positive, a coordinate that is not finite, an index out of range, a
 * degenerate or clockwise (inverted) triangle, or overlapping triangles (an edge in
 * more than two triangles or twice in one direction, a vertex or a triangle's
 * centroid strictly inside another triangle); no triangles: QTM_ERR_INPUT. */
QTM_API qtm_status qtm_size_field_new(qtm_context *ctx, size_t nv, const double *xy, const double *h, size_t nt,
                                      const uint32_t *tri, qtm_size_field **out);
QTM_API void qtm_size_field_free(qtm_size_field *f);
/* The field at x (dim must be 2, else NaN): the interpolated length inside the mesh,
 * +INFINITY outside. user is a const qtm_size_field *. Thread-safe. */
QTM_API double qtm_size_field_eval(const double *x, int dim, void *user);

/* ---- options ---------------------------------------------------------------- */
typedef struct qtm_options {
    size_t struct_size;       /* sizeof(qtm_options) as the caller was compiled: set by
                                 qtm_options_init. A library newer than the caller
                                 uses its defaults for the fields appended after that
                                 size, so binaries built against an older header keep
                                 working; 0 (never initialised) is QTM_ERR_USAGE */
    qtm_guarantee guarantee;  /* default QTM_GUARANTEE_ASPECT */
    size_t max_vertices;      /* 0 (default): what this process's memory holds
                                 (physical memory or less under ulimit -v / -d),
                                 / 256 bytes for point sets (~100 M vertices at
                                 24 GiB), / 768 with segments, and segment input
                                 whose early size estimate would not fit in it is
                                 refused before refining (docs/size-estimate.md);
                                 SIZE_MAX: none. Generate fails with QTM_ERR_LIMIT
                                 and a message when exceeded or estimated beyond */
    int strict;               /* 1: duplicate points are an error; 0 (default): merge
                                 them and record a warning */
    double max_size;          /* user size field, constant part: no element edge longer
                                 than this (0 = off, default) */
    /* ---- size reduction (src/improve/coarsen.c, docs/coarsening.md) ---- */
    int coarsen;              /* 1 (default): remove Steiner vertices while keeping the
                                 guarantee (angle and aspect bounds, input points and
                                 segments, markers, regions, the domain, max_size);
                                 0: the paper's construction untouched ("raw"). The
                                 acute guarantee has its own pass (edge collapse to
                                 optimised positions, src/improve/acute_reduce.c) */
    int domain;               /* a qtm_domain, default QTM_DOMAIN_AUTO; box and hull
                                 need a point set (no segments), else QTM_ERR_USAGE,
                                 and the aspect guarantee, else QTM_ERR_UNSUPPORTED */
    int threads;              /* threads one call may use: 0 (default) 2 where the
                                 machine has 2 or more cores, else 1; n >= 1: at most
                                 n (today at most 2 are used); negative: QTM_ERR_USAGE.
                                 The output is the same for any value (the polygon
                                 mesher's blocks are reduced by a second thread and,
                                 when it falls behind, by the calling one between
                                 blocks, docs/pslg-speed.md) */
    int delaunay;             /* 3D point sets: 1 = Theorem 10, the Delaunay
                                 tetrahedralization of Steiner points Y (the input and
                                 the warped octree's corners), O(|Y|) tetrahedra, no
                                 shape bound; 0 (default): Theorem 9's mesh. 2D input
                                 with 1: QTM_ERR_UNSUPPORTED; other values: USAGE */
    /* ---- a size field (docs/size-field.md); appended in 0.2 ---- */
    qtm_size_fn size_field;   /* NULL (default): none. Else the wanted edge length at
                                 a point: every edge of the mesh is at most
                                 size_field(its midpoint) (docs/size-field.md says so
                                 per construction); +INFINITY: no constraint there;
                                 0, negative or NaN: generate fails with
                                 QTM_ERR_INPUT. Called from up to `threads` threads
                                 at once, so it must be thread-safe; with
                                 max_size the smaller length holds */
    void *size_field_user;    /* passed to size_field as `user` */
} qtm_options;
/* Fills in the documented defaults for the first `size` bytes of *opt (a caller's
 * sizeof(qtm_options); fields beyond it are not touched) and sets struct_size. Call
 * it through the macro, which passes the size this header has. */
QTM_API void qtm_options_init_size(qtm_options *opt, size_t size);
#define qtm_options_init(opt) qtm_options_init_size((opt), sizeof(qtm_options))

/* ---- generation ------------------------------------------------------------- */
/* Meshes the input. On success *out owns a new mesh; on failure *out is NULL and the
 * context holds the message. The input vertices are the first vertices of the mesh,
 * in input order (after merging duplicates), with bit-identical coordinates. */
QTM_API qtm_status qtm_generate(qtm_context *ctx, const qtm_input *in, const qtm_options *opt,
                        qtm_mesh **out);

/* ---- mesh access ------------------------------------------------------------ */
QTM_API void qtm_mesh_free(qtm_mesh *m);
QTM_API int qtm_mesh_dim(const qtm_mesh *m);
QTM_API size_t qtm_mesh_num_vertices(const qtm_mesh *m);
QTM_API const double *qtm_mesh_vertices(const qtm_mesh *m);        /* nv*dim doubles */
QTM_API size_t qtm_mesh_num_elements(const qtm_mesh *m);
QTM_API int qtm_mesh_nodes_per_element(const qtm_mesh *m);         /* 3 for triangles */
QTM_API const uint32_t *qtm_mesh_elements(const qtm_mesh *m);      /* 0-based, CCW in 2D */
/* Number of input points the mesh was made from (they are vertices 0..n-1). */
QTM_API size_t qtm_mesh_num_input_vertices(const qtm_mesh *m);
/* Which input point each of them came from, or NULL for identity. For merged
 * duplicates several input indices map to one vertex: input_to_vertex[i]. */
QTM_API const uint32_t *qtm_mesh_input_map(const qtm_mesh *m);
QTM_API size_t qtm_mesh_num_duplicates_merged(const qtm_mesh *m);

/* What the mesh carries, with Triangle's conventions (docs/triangle-conventions.md).
 * All borrowed; a NULL mesh gives 0 / NULL. */
/* Region attribute of each element, or NULL when the input had no regions. */
QTM_API const double *qtm_mesh_element_attributes(const qtm_mesh *m);
/* Vertex markers (Triangle's convention: vertices on the domain boundary get 1 when
 * their marker is 0, vertices on an interior segment its marker, interior Steiner
 * vertices 0); nv values, NULL only for meshes read without markers. */
QTM_API const int32_t *qtm_mesh_vertex_markers(const qtm_mesh *m);
/* Vertex attributes carried from the input (.node attributes): k per vertex, nv*k
 * values (Steiner vertices: interpolated). 0 / NULL when the input had none. */
QTM_API size_t qtm_mesh_num_vertex_attributes(const qtm_mesh *m);
QTM_API const double *qtm_mesh_vertex_attributes(const qtm_mesh *m);
/* Mesh edges on input segments and on the domain boundary, with markers (0 on the
 * boundary becomes 1). */
QTM_API size_t qtm_mesh_num_segment_edges(const qtm_mesh *m);
QTM_API const uint32_t *qtm_mesh_segment_edges(const qtm_mesh *m);       /* 2 per edge, 0-based */
QTM_API const int32_t *qtm_mesh_segment_edge_markers(const qtm_mesh *m);
/* Neighbour table: out[3*t+i] = the triangle across the edge opposite vertex i of t, or
 * -1 (boundary, or an edge in three or more triangles). out holds 3*ne values. NULL m
 * or out, or a mesh that is not of triangles: QTM_ERR_USAGE. */
QTM_API qtm_status qtm_mesh_neighbors(qtm_context *ctx, const qtm_mesh *m, int64_t *out);

/* What a generated mesh is and which bounds its construction guarantees (every
 * triangle meets them; qtm_mesh_quality measures them). */
typedef struct qtm_mesh_info {
    int domain;                 /* qtm_domain meshed: ROOT, BOX, HULL or POLYGON */
    int reduced;                /* 1: the size reduction ran; 0: the raw construction */
    qtm_guarantee guarantee;
    double max_aspect;          /* every triangle: aspect ratio <= this (tetrahedra:
                                   longest edge / smallest height <= this) */
    double min_angle_deg;       /* every triangle: smallest angle >= this (0: none;
                                   tetrahedra: smallest dihedral angle) */
    double max_angle_deg;       /* every triangle: largest angle <= this (180: none;
                                   tetrahedra: largest dihedral angle) */
    double input_angle_deg;     /* polygonal domains: the smallest input angle b the
                                   bounds depend on (360: none); else 0 */
} qtm_mesh_info;
/* Fills *info for a mesh made by qtm_generate (all zero for one read from a file). */
QTM_API void qtm_mesh_get_info(const qtm_mesh *m, qtm_mesh_info *info);

/* ---- quality report --------------------------------------------------------- */
typedef struct qtm_quality {
    size_t num_vertices, num_elements;
    double min_angle_deg, max_angle_deg;
    double max_aspect;          /* paper: longest side / altitude onto it */
    double mean_aspect;
    size_t num_obtuse, num_right; /* angles > 90 (+1e-9 deg) and within 1e-9 of 90 */
    size_t angle_hist[18];      /* 10-degree bins: [0,10) ... [170,180] */
    double area;                /* total signed area (positive for CCW) */
    size_t num_degenerate;      /* zero or negative area */
} qtm_quality;
QTM_API qtm_status qtm_mesh_quality(qtm_context *ctx, const qtm_mesh *m, qtm_quality *q);

#ifdef __cplusplus
}
#endif
#endif
