/* The qtm_mesh object: allocation, growth and read access. */
#include "core.h"
#include "util/huge_pages.h"
#include <stdlib.h>

/* Next capacity for an array of `cap` items of `item` bytes that must hold `need`:
 * 1.5x while small, 1.125x above 1 GiB.  Large blocks are mmapped, so glibc's realloc
 * moves their pages (mremap) instead of copying and a small step costs little; it
 * keeps the address space of the largest meshes (acute, 1e6 points: ~10 GB of
 * triangles) near what they use, which matters under an address-space limit. */
static size_t grown_capacity(size_t cap, size_t need, size_t item)
{
    if (!cap)
        cap = 16;
    while (cap < need)
        cap += (cap * item >= ((size_t)1 << 30) ? cap / 8 : cap / 2) + 16;
    return cap;
}

qtm_mesh *qtm__mesh_new(int dim, int npe, size_t nv, size_t ne)
{
    qtm_mesh *m = calloc(1, sizeof *m);
    if (!m)
        return NULL;
    m->dim = dim;
    m->npe = npe;
    if (qtm__mesh_reserve_vertices(m, nv) || qtm__mesh_reserve_elements(m, ne)) {
        qtm_mesh_free(m);
        return NULL;
    }
    return m;
}

int qtm__mesh_reserve_vertices(qtm_mesh *m, size_t nv)
{
    if (nv <= m->nv_cap)
        return 0;
    size_t cap = grown_capacity(m->nv_cap, nv, (size_t)m->dim * sizeof(double));
    double *c = realloc(m->coords, cap * (size_t)m->dim * sizeof *c);
    if (!c)
        return -1;
    m->coords = c;
    m->nv_cap = cap;
    qtm__huge_hint(c, cap * (size_t)m->dim * sizeof *c);
    return 0;
}

int qtm__mesh_reserve_elements(qtm_mesh *m, size_t ne)
{
    if (ne <= m->ne_cap)
        return 0;
    size_t cap = grown_capacity(m->ne_cap, ne, (size_t)m->npe * sizeof(uint32_t));
    uint32_t *e = realloc(m->elems, cap * (size_t)m->npe * sizeof *e);
    if (!e)
        return -1;
    m->elems = e;
    m->ne_cap = cap;
    qtm__huge_hint(e, cap * (size_t)m->npe * sizeof *e);
    return 0;
}

int qtm__mesh_add_triangle(qtm_mesh *m, uint32_t a, uint32_t b, uint32_t c)
{
    if (m->ne == m->ne_cap && qtm__mesh_reserve_elements(m, m->ne + 1))
        return -1;
    uint32_t *t = m->elems + 3 * m->ne++;
    t[0] = a;
    t[1] = b;
    t[2] = c;
    return 0;
}

void qtm_mesh_free(qtm_mesh *m)
{
    if (!m)
        return;
    free(m->coords);
    free(m->elems);
    free(m->elem_attr);
    free(m->vert_marker);
    free(m->edges);
    free(m->edge_marker);
    free(m->vert_attr);
    free(m->holes);
    free(m->regions);
    free(m->input_map);
    for (size_t i = 0; i < m->nnames; i++)
        free(m->names[i].name);
    free(m->names);
    free(m);
}

/* Getters: a NULL mesh gives 0 / NULL (bindings may pass one). */
int qtm_mesh_dim(const qtm_mesh *m) { return m ? m->dim : 0; }
size_t qtm_mesh_num_vertices(const qtm_mesh *m) { return m ? m->nv : 0; }
const double *qtm_mesh_vertices(const qtm_mesh *m) { return m ? m->coords : NULL; }
size_t qtm_mesh_num_elements(const qtm_mesh *m) { return m ? m->ne : 0; }
int qtm_mesh_nodes_per_element(const qtm_mesh *m) { return m ? m->npe : 0; }
const uint32_t *qtm_mesh_elements(const qtm_mesh *m) { return m ? m->elems : NULL; }
size_t qtm_mesh_num_input_vertices(const qtm_mesh *m) { return m ? m->n_input : 0; }
const uint32_t *qtm_mesh_input_map(const qtm_mesh *m) { return m ? m->input_map : NULL; }
size_t qtm_mesh_num_duplicates_merged(const qtm_mesh *m) { return m ? m->n_dup : 0; }

const double *qtm_mesh_element_attributes(const qtm_mesh *m) { return m ? m->elem_attr : NULL; }
const int32_t *qtm_mesh_vertex_markers(const qtm_mesh *m) { return m ? m->vert_marker : NULL; }
size_t qtm_mesh_num_vertex_attributes(const qtm_mesh *m) { return m && m->vert_attr ? m->nvattr : 0; }
const double *qtm_mesh_vertex_attributes(const qtm_mesh *m) { return m ? m->vert_attr : NULL; }
size_t qtm_mesh_num_segment_edges(const qtm_mesh *m) { return m ? m->nedges : 0; }
const uint32_t *qtm_mesh_segment_edges(const qtm_mesh *m) { return m && m->nedges ? m->edges : NULL; }
const int32_t *qtm_mesh_segment_edge_markers(const qtm_mesh *m) { return m && m->nedges ? m->edge_marker : NULL; }
