/* Triangle .node/.ele writer and the writer dispatch. */
#include "mesh_reader.h"
#include "mesh_writer.h"
#include "outbuf.h"
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

qtm_status qtm_io_write_mesh(qtm_context *ctx, const qtm_mesh *m, const char *path)
{
    if (qtm_io_has_ext(path, ".node") || qtm_io_has_ext(path, ".ele")) {
        size_t n = strlen(path), k = qtm_io_has_ext(path, ".ele") ? 4 : 5;
        char *base = malloc(n + 1);
        if (!base)
            return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
        memcpy(base, path, n - k);
        base[n - k] = '\0';
        qtm_status st = qtm_io_write_triangle(ctx, m, base);
        free(base);
        return st;
    }
    if (qtm_io_has_ext(path, ".edge"))
        return qtm_io_write_edge(ctx, m, path);
    if (qtm_io_has_ext(path, ".poly"))
        return qtm_io_write_poly(ctx, m, path);
    if (qtm_io_has_ext(path, ".msh"))
        return qtm_io_write_msh(ctx, m, path);
    if (qtm_io_has_ext(path, ".vtu"))
        return qtm_io_write_vtu(ctx, m, path);
    if (qtm_io_has_ext(path, ".svg"))
        return qtm_io_write_svg(ctx, m, path);
    if (qtm_io_has_ext(path, ".vtk"))
        return qtm_io_write_vtk(ctx, m, path);
    if (qtm_io_has_ext(path, ".mesh"))
        return qtm_io_write_medit(ctx, m, path);
    if (qtm_io_has_ext(path, ".off"))
        return qtm_io_write_off(ctx, m, path);
    return qtm__fail(ctx, QTM_ERR_USAGE, "%s: unknown output format (use .node, .ele, .edge, .poly, "
                                         ".msh, .vtu, .vtk, .mesh, .off or .svg)", path);
}

static void write_nodes(qtm_outbuf *ob, const qtm_mesh *m)
{
    char *p = qtm_io_out_reserve(ob, 128);
    p = qtm_io_fmt_u64(p, m->nv);
    *p++ = ' ';
    p = qtm_io_fmt_u64(p, (uint64_t)m->dim);
    memcpy(p, m->vert_marker ? " 0 1\n" : " 0 0\n", 5);
    qtm_io_out_advance(ob, p + 5);
    for (size_t i = 0; i < m->nv; i++) {
        p = qtm_io_out_reserve(ob, 40 + 34 * (size_t)m->dim);
        p = qtm_io_fmt_u64(p, i + 1);
        for (int d = 0; d < m->dim; d++) {
            *p++ = ' ';
            p = qtm_io_fmt_double(p, m->coords[(size_t)m->dim * i + (size_t)d]);
        }
        if (m->vert_marker) {
            *p++ = ' ';
            p = qtm_io_fmt_i64(p, m->vert_marker[i]);
        }
        *p++ = '\n';
        qtm_io_out_advance(ob, p);
    }
}

static void write_elems(qtm_outbuf *ob, const qtm_mesh *m)
{
    char *p = qtm_io_out_reserve(ob, 128);
    p = qtm_io_fmt_u64(p, m->ne);
    *p++ = ' ';
    p = qtm_io_fmt_u64(p, (uint64_t)m->npe);
    memcpy(p, m->elem_attr ? " 1\n" : " 0\n", 3);
    qtm_io_out_advance(ob, p + 3);
    const uint32_t *e = m->elems;
    int k = m->npe;
    for (size_t i = 0; i < m->ne; i++, e += k) {
        p = qtm_io_out_reserve(ob, 24 + 12 * (size_t)k + 40);
        p = qtm_io_fmt_u64(p, i + 1);
        for (int c = 0; c < k; c++) {
            *p++ = ' ';
            p = qtm_io_fmt_u64(p, (uint64_t)e[c] + 1);
        }
        if (m->elem_attr) {
            *p++ = ' ';
            p = qtm_io_fmt_double(p, m->elem_attr[i]);
        }
        *p++ = '\n';
        qtm_io_out_advance(ob, p);
    }
}

qtm_status qtm_io_write_triangle(qtm_context *ctx, const qtm_mesh *m, const char *base)
{
    size_t n = strlen(base);
    char *path = malloc(n + 6);
    if (!path)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    qtm_outbuf nodes, eles;
    memcpy(path, base, n);
    memcpy(path + n, ".node", 6);
    qtm_status st = qtm_io_out_open(ctx, path, &nodes);
    if (st) {
        free(path);
        return st;
    }
    memcpy(path + n, ".ele", 5);
    st = qtm_io_out_open(ctx, path, &eles);
    if (st) {
        qtm_io_out_abort(&nodes);
        free(path);
        return st;
    }
    qtm_io_out_expect(&nodes, (unsigned long long)m->nv * 45);
    qtm_io_out_expect(&eles, (unsigned long long)m->ne * 35);
    write_nodes(&nodes, m);
    write_elems(&eles, m);
    /* Commit .ele first: if the .node commit then fails, remove the new .ele so no half
     * of a pair is left. */
    if (nodes.failed) { /* the .node half failed (or was cancelled): neither half */
        qtm_io_out_abort(&eles);
        st = qtm_io_out_commit(ctx, &nodes); /* reports the error, removes the temp */
        free(path);
        return st != QTM_OK ? st : qtm__fail(ctx, QTM_ERR_INTERNAL, "write failed");
    }
    st = qtm_io_out_commit(ctx, &eles);
    if (st) {
        qtm_io_out_abort(&nodes);
    } else {
        st = qtm_io_out_commit(ctx, &nodes);
        if (st)
            unlink(path);
    }
    if (st == QTM_OK && m->nedges > 0) { /* with segments: BASE.edge too, or nothing */
        char *epath = malloc(n + 6);
        if (!epath) {
            st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
        } else {
            memcpy(epath, base, n);
            memcpy(epath + n, ".edge", 6);
            st = qtm_io_write_edge(ctx, m, epath);
            free(epath);
        }
        if (st) {
            unlink(path); /* .ele */
            memcpy(path + n, ".node", 6);
            unlink(path);
        }
    }
    free(path);
    return st;
}
