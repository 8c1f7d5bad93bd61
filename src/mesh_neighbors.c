/* The neighbour table of a triangle mesh: the triangle across each edge. */
#include "core.h"
#include <stdlib.h>

typedef struct half_edge {
    uint64_t key;   /* (min vertex) << 32 | (max vertex) */
    uint64_t slot;  /* 3 * triangle + local index of the opposite corner */
} half_edge;

static int cmp_half_edge(const void *a, const void *b)
{
    const half_edge *x = a, *y = b;
    if (x->key != y->key)
        return x->key < y->key ? -1 : 1;
    return (x->slot > y->slot) - (x->slot < y->slot);
}

int qtm__mesh_neighbors(const qtm_mesh *m, int64_t *out)
{
    size_t n = 3 * m->ne;
    half_edge *h = malloc((n ? n : 1) * sizeof *h);
    if (!h)
        return -1;
    for (size_t t = 0; t < m->ne; t++)
        for (int i = 0; i < 3; i++) {
            uint64_t a = m->elems[3 * t + (size_t)(i + 1) % 3], b = m->elems[3 * t + (size_t)(i + 2) % 3];
            h[3 * t + (size_t)i].key = a < b ? a << 32 | b : b << 32 | a;
            h[3 * t + (size_t)i].slot = 3 * t + (size_t)i;
            out[3 * t + (size_t)i] = -1;
        }
    /* sorting brings the two sides of each edge together; an edge in one triangle
     * (boundary) or in three or more (not a manifold) has no neighbour */
    qsort(h, n, sizeof *h, cmp_half_edge);
    for (size_t i = 0; i < n;) {
        size_t j = i + 1;
        while (j < n && h[j].key == h[i].key)
            j++;
        if (j - i == 2) {
            out[h[i].slot] = (int64_t)(h[i + 1].slot / 3);
            out[h[i + 1].slot] = (int64_t)(h[i].slot / 3);
        }
        i = j;
    }
    free(h);
    return 0;
}

qtm_status qtm_mesh_neighbors(qtm_context *ctx, const qtm_mesh *m, int64_t *out)
{
    if (!m || !out)
        return qtm__fail(ctx, QTM_ERR_USAGE, "qtm_mesh_neighbors: %s is NULL", !m ? "the mesh" : "out");
    if (m->npe != 3)
        return qtm__fail(ctx, QTM_ERR_USAGE, "qtm_mesh_neighbors: the mesh is not made of triangles");
    if (qtm__mesh_neighbors(m, out))
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory building the neighbours of %zu triangles", m->ne);
    return QTM_OK;
}
