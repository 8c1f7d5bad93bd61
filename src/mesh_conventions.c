/* Triangle's conventions on a generated mesh (docs/triangle-conventions.md): the
 * domain boundary's edges, markers on the boundary, vertex markers, the input's holes
 * and regions; vertex attributes in src/mesh_vertex_attr.c. */
#include "core.h"
#include "util/grow.h"
#include <stdlib.h>
#include <string.h>

typedef struct ekey {
    uint64_t key;
    size_t idx;
} ekey;

static uint64_t edge_key(uint32_t a, uint32_t b)
{
    return a < b ? (uint64_t)a << 32 | b : (uint64_t)b << 32 | a;
}

static int cmp_ekey(const void *x, const void *y)
{
    uint64_t a = ((const ekey *)x)->key, b = ((const ekey *)y)->key;
    return (a > b) - (a < b);
}

/* Adds to m->edges (marker 1) the mesh edges on the sides of the bounding box of the
 * triangles' corners that are not segment edges already, and sets *bnd to nedges flags:
 * 1 for an edge of the domain boundary (a segment edge in exactly one triangle, or an
 * added edge). An edge on a side of the bounding box has triangles on one side only,
 * so it is on the boundary; every other boundary edge of a generated mesh is a segment
 * edge (a polygonal domain is bounded by its segments; a root box by its sides). This
 * needs no neighbour table, so it costs little memory on the largest meshes. */
static int boundary_edges(qtm_mesh *m, uint8_t **bnd)
{
    size_t n0 = m->nedges, nnew = 0, cap = 0;
    ekey *k = malloc((n0 ? n0 : 1) * sizeof *k);
    uint32_t *cnt = calloc(n0 ? n0 : 1, sizeof *cnt), *add = NULL;
    uint8_t *onseg = calloc(m->nv ? m->nv : 1, 1); /* a cheap filter before the search */
    if (!k || !cnt || !onseg)
        goto nomem;
    for (size_t i = 0; i < n0; i++) {
        k[i].key = edge_key(m->edges[2 * i], m->edges[2 * i + 1]);
        k[i].idx = i;
        onseg[m->edges[2 * i]] = onseg[m->edges[2 * i + 1]] = 1;
    }
    qsort(k, n0, sizeof *k, cmp_ekey);
    double lo[2] = {0, 0}, hi[2] = {0, 0};
    for (size_t j = 0; j < 3 * m->ne; j++)
        for (int d = 0; d < 2; d++) {
            double v = m->coords[2 * (size_t)m->elems[j] + (size_t)d];
            if (j == 0 || v < lo[d])
                lo[d] = v;
            if (j == 0 || v > hi[d])
                hi[d] = v;
        }
    for (size_t t = 0; t < m->ne; t++)
        for (int i = 0; i < 3; i++) {
            uint32_t a = m->elems[3 * t + (size_t)i], b = m->elems[3 * t + (size_t)(i + 1) % 3];
            ekey q = {edge_key(a, b), 0};
            const ekey *f = onseg[a] && onseg[b] ? bsearch(&q, k, n0, sizeof *k, cmp_ekey) : NULL;
            if (f) {
                cnt[f->idx]++;
                continue;
            }
            const double *A = m->coords + 2 * (size_t)a, *B = m->coords + 2 * (size_t)b;
            int side = 0;
            for (int d = 0; d < 2; d++)
                side |= (A[d] == lo[d] && B[d] == lo[d]) || (A[d] == hi[d] && B[d] == hi[d]);
            if (!side)
                continue;
            if (qtm__grow((void **)&add, &cap, nnew + 1, 2 * sizeof *add, 64))
                goto nomem;
            add[2 * nnew] = a; /* as in its triangle: the domain on its left */
            add[2 * nnew + 1] = b;
            nnew++;
        }
    size_t n = n0 + nnew;
    uint32_t *E = realloc(m->edges, (n ? 2 * n : 1) * sizeof *E);
    if (!E)
        goto nomem;
    m->edges = E;
    int32_t *M = realloc(m->edge_marker, (n ? n : 1) * sizeof *M);
    if (!M)
        goto nomem;
    if (!m->edge_marker) /* no markers recorded: the writers' default, 1 */
        for (size_t i = 0; i < n0; i++)
            M[i] = 1;
    m->edge_marker = M;
    *bnd = malloc(n ? n : 1);
    if (!*bnd)
        goto nomem;
    if (nnew)
        memcpy(E + 2 * n0, add, 2 * nnew * sizeof *E);
    for (size_t i = 0; i < n; i++) {
        (*bnd)[i] = i >= n0 || cnt[i] == 1;
        if (i >= n0)
            M[i] = 1;
    }
    m->nedges = n;
    m->nedges_added = nnew;
    free(k);
    free(cnt);
    free(add);
    free(onseg);
    return 0;
nomem:
    free(k);
    free(cnt);
    free(add);
    free(onseg);
    return -1;
}

/* Vertex markers: the input point's marker, else the marker of a boundary edge at the
 * vertex, else of an interior segment edge at it, else 0. */
static int vertex_markers(qtm_mesh *m, const qtm_input *in, const uint8_t *bnd)
{
    int32_t *vm = calloc(m->nv ? m->nv : 1, sizeof *vm);
    if (!vm)
        return -1;
    size_t nin = m->input_map ? m->n_input_raw : m->n_input;
    if (nin > in->npt_info)
        nin = in->npt_info;
    for (size_t i = nin; i-- > 0;) { /* merged duplicates: the first point's marker */
        uint32_t v = m->input_map ? m->input_map[i] : (uint32_t)i;
        if (v < m->nv && in->pt_marker)
            vm[v] = in->pt_marker[i];
    }
    for (int pass = 1; pass >= 0; pass--)
        for (size_t i = 0; i < m->nedges; i++)
            if (bnd[i] == pass)
                for (int e = 0; e < 2; e++)
                    if (vm[m->edges[2 * i + (size_t)e]] == 0)
                        vm[m->edges[2 * i + (size_t)e]] = m->edge_marker[i];
    free(m->vert_marker);
    m->vert_marker = vm;
    return 0;
}

static int copy_doubles(double **dst, const double *src, size_t n)
{
    *dst = NULL;
    if (!n)
        return 0;
    *dst = malloc(n * sizeof **dst);
    if (!*dst)
        return -1;
    memcpy(*dst, src, n * sizeof **dst);
    return 0;
}

qtm_status qtm__mesh_conventions(qtm_context *ctx, qtm_mesh *m, const qtm_input *in)
{
    if (m->dim != 2 || m->npe != 3)
        return QTM_OK;
    uint8_t *bnd = NULL;
    if (boundary_edges(m, &bnd))
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory finding the boundary edges");
    for (size_t i = 0; i < m->nedges; i++)
        if (bnd[i] && m->edge_marker[i] == 0) /* Triangle: boundary marker 0 becomes 1 */
            m->edge_marker[i] = 1;
    int fail = vertex_markers(m, in, bnd);
    free(bnd);
    free(m->holes);
    free(m->regions);
    m->holes = m->regions = NULL;
    m->nhole = m->nregion = 0;
    if (!fail && !(fail = copy_doubles(&m->holes, in->holes, 2 * in->nhole)))
        m->nhole = in->nhole;
    if (!fail && !(fail = copy_doubles(&m->regions, in->regions, 4 * in->nregion)))
        m->nregion = in->nregion;
    if (fail)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory marking the mesh");
    return qtm__mesh_vertex_attributes(ctx, m, in);
}
