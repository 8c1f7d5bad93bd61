/* Internal definitions shared by the library's modules. Not installed.
 * Internal symbols use the prefix qtm__ (double underscore) or a module prefix
 * (qtm_tree_, qtm_io_, qtm_check_, ...); they are hidden from the shared library. */
#ifndef QTM_CORE_H
#define QTM_CORE_H

#include "qtmesh.h"
#include <stdarg.h>

#define QTM_MSG_LEN 1024

struct qtm_context {
    char msg[QTM_MSG_LEN];      /* last error */
    char warn[QTM_MSG_LEN];     /* warnings of the last generate */
    qtm_progress_fn progress;
    void *progress_user;
    unsigned ticks;             /* qtm__tick's count (a context serves one call at a time) */
    int vertex_limit_hit;       /* the last generate failed on max_vertices (set by
                                   qtm__fail_vertex_limit), so it can say where a
                                   default limit came from */
    double size_estimate;       /* the last polygon mesher's early estimate of its leaf
                                   count (src/mesh2d/refine_estimate.h; 0: none), for
                                   bench/size_estimate.c's table */
    double mem_budget;          /* bytes the default vertex limit was derived from (0:
                                   the caller set max_vertices), for the estimate's
                                   memory check */
};

/* Records the message (printf-style) in ctx and returns st. ctx may be NULL. */
qtm_status qtm__fail(qtm_context *ctx, qtm_status st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* QTM_ERR_LIMIT for a mesh larger than max_vertices: records the message (which
 * should give the limit) and marks the context, so qtm_generate can explain a limit
 * it chose itself. */
qtm_status qtm__fail_vertex_limit(qtm_context *ctx, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Appends a warning line to ctx->warn (truncated silently when full). */
void qtm__warn(qtm_context *ctx, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Calls the progress callback if any; returns non-zero if the user cancelled. */
int qtm__progress(qtm_context *ctx, const char *stage, double fraction);
/* A cancellation point for long loops: every 4096th call asks the progress callback
 * (stage, fraction), so a signal stops a run within milliseconds while an inner loop
 * pays only a counter increment; returns non-zero when the callback asked to stop.
 * Changes nothing else, so meshes do not depend on where the ticks are. qtm__tick_w
 * counts an iteration worth `weight` plain ones (say a nearest-feature query). */
static inline int qtm__tick_w(qtm_context *ctx, const char *stage, double fraction, unsigned weight)
{
    if (!ctx || !ctx->progress)
        return 0;
    unsigned old = ctx->ticks;
    ctx->ticks += weight;
    return ((old ^ ctx->ticks) & ~4095u) ? qtm__progress(ctx, stage, fraction) : 0;
}
static inline int qtm__tick(qtm_context *ctx, const char *stage, double fraction)
{
    return qtm__tick_w(ctx, stage, fraction, 1);
}

struct qtm_input {
    int dim;
    size_t n, cap;
    double *pts;                /* n*dim */
    /* PSLG part, owned by src/pslg/input_segments.c (all NULL/0 for a point set).
     * The *_line arrays hold the source line of each item when the input was read
     * from a file (0 = unknown), so messages can say FILE:LINE; source is then the
     * file name. pt_marker covers the first npt_info points only. */
    size_t nseg, seg_cap;
    uint32_t *seg;              /* 2*nseg 0-based endpoint indices */
    int32_t *seg_marker;        /* nseg boundary markers */
    uint32_t *seg_line;         /* nseg source lines */
    uint32_t *seg_orig;         /* nseg: the user's segment each one is a piece of, for
                                   messages (src/pslg/split_segments.c); NULL: itself */
    size_t nhole, hole_cap;
    double *holes;              /* 2*nhole */
    uint32_t *hole_line;
    size_t nregion, region_cap;
    double *regions;            /* 4*nregion: x, y, attribute, max_area (<= 0 none) */
    uint32_t *region_line;
    size_t npt_info;
    int32_t *pt_marker;         /* point boundary markers (from .node/.poly) */
    size_t npt_attr, nattr;     /* the first npt_attr points have nattr attributes */
    double *pt_attr;            /* npt_attr*nattr point attributes, or NULL */
    char *source;               /* file the input came from, or NULL */
};
/* Frees the PSLG part of an input and resets it to empty (idempotent); called by
 * qtm_input_free. Defined in src/pslg/input_segments.c. */
void qtm__input_free_pslg(qtm_input *in);

/* The name of a physical group read from a .msh ($PhysicalNames), so that a converted
 * mesh keeps it (src/io/msh_writer.c). */
typedef struct qtm_phys_name {
    int dim;                    /* 1 curves (segment-edge markers), 2 surfaces (regions) */
    int32_t tag;
    char *name;
} qtm_phys_name;

/* A mesh: plain arrays, all owned by the struct (free with qtm_mesh_free).
 * Optional arrays are NULL when absent. */
struct qtm_mesh {
    int dim;                    /* 2 (3 for tetrahedral meshes read by check) */
    int npe;                    /* nodes per element: 3 triangles, 4 tetrahedra */
    size_t nv, nv_cap;
    double *coords;             /* nv*dim */
    size_t ne, ne_cap;
    uint32_t *elems;            /* ne*npe, 0-based; triangles counterclockwise */
    double *elem_attr;          /* ne region attributes (exact), or NULL */
    int32_t *vert_marker;       /* nv boundary markers, or NULL */
    size_t nvattr;              /* attributes per vertex (0: none) */
    double *vert_attr;          /* nv*nvattr vertex attributes, or NULL */
    size_t nedges;
    uint32_t *edges;            /* nedges*2 boundary/segment edges, or NULL */
    size_t nedges_added;        /* the last nedges_added of them: boundary edges with
                                   no segment under them (added by the conventions) */
    int32_t *edge_marker;       /* nedges markers, or NULL */
    size_t nhole, nregion;      /* the input's holes and regions (for .poly output) */
    double *holes;              /* 2*nhole, or NULL */
    double *regions;            /* 4*nregion (x, y, attribute, max_area), or NULL */
    size_t nnames;
    qtm_phys_name *names;       /* physical group names of an input .msh, or NULL */
    size_t n_input;             /* vertices 0..n_input-1 are the (merged) input points */
    uint32_t *input_map;        /* n_input_raw entries: input index -> vertex, or NULL */
    size_t n_input_raw;         /* number of points the user gave */
    size_t n_dup;               /* duplicates merged */
    /* what was made (qtm_mesh_get_info): set by qtm_generate and the meshers */
    int generated;              /* 1: made by qtm_generate (the fields below are set) */
    int guarantee;              /* the qtm_guarantee it was made for */
    int domain;                 /* a qtm_domain (QTM_DOMAIN_POLYGON for segment input) */
    int reduced;                /* 1 after the size reduction (src/improve/coarsen.c) */
    int covers_root;            /* polygon mesher: 1 when the segments bound no face
                                   (Theorem 6 in the root box), 0 for a domain */
    int delaunay;               /* Theorem 10's Delaunay tetrahedralization: no shape
                                   bound is claimed (qtm_mesh_get_info) */
    double input_angle;         /* polygon mesher: the smallest input angle b in
                                   degrees (360 when there is none); 0 for the point
                                   meshers (Theorems 1, 2, 4): qtm_mesh_get_info
                                   tells the two bounds apart by it */
};

/* Triangle's conventions on a generated mesh (src/mesh_conventions.c,
 * docs/triangle-conventions.md): the domain boundary's edges added to m->edges,
 * markers 0 on the boundary made 1, vertex markers, vertex attributes carried from
 * the input and interpolated for Steiner vertices, the input's holes and regions
 * copied. Changes no coordinate or triangle. QTM_ERR_NOMEM on failure (m is then
 * unchanged but for what was already set). */
qtm_status qtm__mesh_conventions(qtm_context *ctx, qtm_mesh *m, const qtm_input *in);
/* The vertex attributes of qtm__mesh_conventions (src/mesh_vertex_attr.c): input
 * vertices keep theirs, Steiner vertices on a subdivided segment get the linear
 * interpolation of its endpoints', the others the discrete harmonic interpolation. */
qtm_status qtm__mesh_vertex_attributes(qtm_context *ctx, qtm_mesh *m, const qtm_input *in);
/* Neighbour table (see qtm_mesh_neighbors) of a triangle mesh; -1 out of memory. */
int qtm__mesh_neighbors(const qtm_mesh *m, int64_t *out);

/* Allocates an empty mesh with room for nv vertices and ne elements (both may be 0).
 * Returns NULL when out of memory. */
qtm_mesh *qtm__mesh_new(int dim, int npe, size_t nv, size_t ne);
/* Grow helpers: return 0 on success, -1 out of memory. */
int qtm__mesh_reserve_vertices(qtm_mesh *m, size_t nv);
int qtm__mesh_reserve_elements(qtm_mesh *m, size_t ne);
/* Appends triangle (a, b, c) to a triangle mesh (npe == 3), growing the array when
 * full. Returns 0, or -1 out of memory. */
int qtm__mesh_add_triangle(qtm_mesh *m, uint32_t a, uint32_t b, uint32_t c);

#endif
