/* Triangle .edge lines (the mesh's segment edges with their boundary markers) and the
 * .poly writer (the output as a PSLG: every mesh vertex, the segment edges as
 * segments, the input's holes and regions). */
#include "mesh_writer.h"
#include "poly_domain.h"
#include "triangle_lines.h"
#include <stdlib.h>
#include <string.h>

/* The boundary edges of a mesh without segment edges (one read from a file), each as
 * in its triangle. Returns 0, or -1 out of memory. */
static int boundary_of(const qtm_mesh *m, uint32_t **out, size_t *n)
{
    *out = NULL;
    *n = 0;
    if (m->npe != 3)
        return 0;
    int64_t *nb = malloc((m->ne ? 3 * m->ne : 1) * sizeof *nb);
    if (!nb || qtm__mesh_neighbors(m, nb)) {
        free(nb);
        return -1;
    }
    size_t k = 0;
    for (size_t i = 0; i < 3 * m->ne; i++)
        k += nb[i] < 0;
    *out = malloc((k ? 2 * k : 1) * sizeof **out);
    if (!*out) {
        free(nb);
        return -1;
    }
    for (size_t t = 0; t < m->ne; t++)
        for (int i = 0; i < 3; i++)
            if (nb[3 * t + (size_t)i] < 0) {
                (*out)[2 * *n] = m->elems[3 * t + (size_t)(i + 1) % 3];
                (*out)[2 * *n + 1] = m->elems[3 * t + (size_t)(i + 2) % 3];
                (*n)++;
            }
    free(nb);
    return 0;
}

qtm_status qtm_io_put_edge_lines(qtm_context *ctx, qtm_outbuf *ob, const qtm_mesh *m)
{
    const uint32_t *E = m->edges;
    const int32_t *M = m->edge_marker;
    uint32_t *own = NULL;
    size_t n = m->nedges;
    if (n == 0) {
        if (boundary_of(m, &own, &n))
            return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory finding the boundary of the mesh");
        E = own;
        M = NULL;
    }
    char *p = qtm_io_out_reserve(ob, 64);
    p = qtm_io_fmt_u64(p, n);
    memcpy(p, " 1\n", 3);
    qtm_io_out_advance(ob, p + 3);
    for (size_t i = 0; i < n; i++) {
        p = qtm_io_out_reserve(ob, 80);
        p = qtm_io_fmt_u64(p, i + 1);
        *p++ = ' ';
        p = qtm_io_fmt_u64(p, (uint64_t)E[2 * i] + 1);
        *p++ = ' ';
        p = qtm_io_fmt_u64(p, (uint64_t)E[2 * i + 1] + 1);
        *p++ = ' ';
        p = qtm_io_fmt_i64(p, M ? M[i] : 1);
        *p++ = '\n';
        qtm_io_out_advance(ob, p);
    }
    free(own);
    return QTM_OK;
}

/* "<n>" then "<i> <values...>" lines of `per` doubles each. */
static void put_points(qtm_outbuf *ob, const double *v, size_t n, size_t per)
{
    char *p = qtm_io_out_reserve(ob, 32);
    p = qtm_io_fmt_u64(p, n);
    *p++ = '\n';
    qtm_io_out_advance(ob, p);
    for (size_t i = 0; i < n; i++) {
        p = qtm_io_out_reserve(ob, 32 + 34 * per);
        p = qtm_io_fmt_u64(p, i + 1);
        for (size_t c = 0; c < per; c++) {
            *p++ = ' ';
            p = qtm_io_fmt_double(p, v[per * i + c]);
        }
        *p++ = '\n';
        qtm_io_out_advance(ob, p);
    }
}

/* A mesh that carries no segments (read from a file): the boundary and the region
 * interfaces as segments, hole and region points derived from the triangles. */
static void put_derived(qtm_outbuf *ob, const qtm_mesh *m, const qtm_io_pslg *p)
{
    char *q = qtm_io_out_reserve(ob, 64);
    q = qtm_io_fmt_u64(q, p->nseg);
    memcpy(q, " 1\n", 3);
    qtm_io_out_advance(ob, q + 3);
    for (size_t i = 0; i < p->nseg; i++) {
        q = qtm_io_out_reserve(ob, 80);
        q = qtm_io_fmt_u64(q, i + 1);
        for (int e = 0; e < 2; e++) {
            *q++ = ' ';
            q = qtm_io_fmt_u64(q, (uint64_t)p->seg[2 * i + (size_t)e] + 1);
        }
        *q++ = ' ';
        q = qtm_io_fmt_i64(q, p->mark[i]);
        *q++ = '\n';
        qtm_io_out_advance(ob, q);
    }
    put_points(ob, p->holes, p->nhole, 2);
    if (m->elem_attr)
        put_points(ob, p->regs, p->nreg, 4);
}

qtm_status qtm_io_write_poly(qtm_context *ctx, const qtm_mesh *m, const char *path)
{
    if (m->dim != 2 || m->npe != 3)
        return qtm__fail(ctx, QTM_ERR_USAGE, "%s: .poly output is for 2D triangle meshes", path);
    qtm_io_pslg derived = {0};
    if (m->nedges == 0 && qtm_io_derive_pslg(m, &derived))
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory writing %s", path);
    qtm_outbuf ob;
    qtm_status st = qtm_io_out_open(ctx, path, &ob);
    if (st) {
        qtm_io_pslg_free(&derived);
        return st;
    }
    qtm_io_out_expect(&ob, (unsigned long long)m->nv * 45 + (unsigned long long)m->nedges * 30);
    qtm_io_put_node_header(&ob, m);
    for (size_t i = 0; i < m->nv; i++)
        qtm_io_put_node_line(&ob, m, i);
    if (m->nedges == 0) {
        put_derived(&ob, m, &derived);
        qtm_io_pslg_free(&derived);
        return qtm_io_out_commit(ctx, &ob);
    }
    st = qtm_io_put_edge_lines(ctx, &ob, m);
    if (st) {
        qtm_io_out_abort(&ob);
        return st;
    }
    /* the input's holes keep the holes empty when the .poly is meshed again; its
     * regions give the same attributes and area limits */
    put_points(&ob, m->holes, m->holes ? m->nhole : 0, 2);
    if (m->regions && m->nregion)
        put_points(&ob, m->regions, m->nregion, 4);
    return qtm_io_out_commit(ctx, &ob);
}
