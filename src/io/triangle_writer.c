/* Triangle's files (.node, .ele, .edge, .neigh; TetGen's .face for tetrahedra) written as one set, and the writer
 * dispatch. A set is all or nothing: every file goes to a temporary first and the
 * temporaries are renamed only once all are written. */
#include "mesh_reader.h"
#include "mesh_writer.h"
#include "outbuf.h"
#include "triangle_lines.h"
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Path without its extension (k characters), or NULL out of memory. */
static char *strip_ext(const char *path, size_t k)
{
    size_t n = strlen(path);
    char *base = malloc(n + 1);
    if (base) {
        memcpy(base, path, n - k);
        base[n - k] = '\0';
    }
    return base;
}

static qtm_status write_set(qtm_context *ctx, const qtm_mesh *m, const char *path, size_t k, unsigned parts)
{
    char *base = strip_ext(path, k);
    if (!base)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    qtm_status st = qtm_io_write_triangle_set(ctx, m, base, parts);
    free(base);
    return st;
}

qtm_status qtm_io_write_mesh(qtm_context *ctx, const qtm_mesh *m, const char *path)
{
    const unsigned ele = QTM_IO_NODE | QTM_IO_ELE | QTM_IO_EDGE_IF_ANY;
    if (qtm_io_has_ext(path, ".node"))
        return write_set(ctx, m, path, 5, ele);
    if (qtm_io_has_ext(path, ".ele"))
        return write_set(ctx, m, path, 4, ele);
    if (qtm_io_has_ext(path, ".neigh")) /* the neighbours name triangles of BASE.ele */
        return write_set(ctx, m, path, 6, ele | QTM_IO_NEIGH);
    if (qtm_io_has_ext(path, ".edge")) /* the edges name vertices of BASE.node */
        return write_set(ctx, m, path, 5, QTM_IO_NODE | QTM_IO_EDGE);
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
    return qtm__fail(ctx, QTM_ERR_USAGE, "%s: unknown output format (use .node, .ele, .edge, .neigh, .poly, "
                                         ".msh, .vtu, .vtk, .mesh, .off or .svg)", path);
}

void qtm_io_put_node_header(qtm_outbuf *ob, const qtm_mesh *m)
{
    char *p = qtm_io_out_reserve(ob, 128);
    p = qtm_io_fmt_u64(p, m->nv);
    *p++ = ' ';
    p = qtm_io_fmt_u64(p, (uint64_t)m->dim);
    *p++ = ' ';
    p = qtm_io_fmt_u64(p, m->vert_attr ? m->nvattr : 0);
    memcpy(p, " 1\n", 3); /* always a marker column (0 when the mesh has none) */
    qtm_io_out_advance(ob, p + 3);
}

void qtm_io_put_node_line(qtm_outbuf *ob, const qtm_mesh *m, size_t i)
{
    size_t na = m->vert_attr ? m->nvattr : 0;
    char *p = qtm_io_out_reserve(ob, 40 + 34 * ((size_t)m->dim + na));
    p = qtm_io_fmt_u64(p, i + 1);
    for (int d = 0; d < m->dim; d++) {
        *p++ = ' ';
        p = qtm_io_fmt_double(p, m->coords[(size_t)m->dim * i + (size_t)d]);
    }
    for (size_t a = 0; a < na; a++) {
        *p++ = ' ';
        p = qtm_io_fmt_double(p, m->vert_attr[na * i + a]);
    }
    *p++ = ' ';
    p = qtm_io_fmt_i64(p, m->vert_marker ? m->vert_marker[i] : 0);
    *p++ = '\n';
    qtm_io_out_advance(ob, p);
}

static qtm_status write_nodes(qtm_context *ctx, qtm_outbuf *ob, const qtm_mesh *m)
{
    (void)ctx;
    qtm_io_put_node_header(ob, m);
    for (size_t i = 0; i < m->nv; i++)
        qtm_io_put_node_line(ob, m, i);
    return QTM_OK;
}

static qtm_status write_elems(qtm_context *ctx, qtm_outbuf *ob, const qtm_mesh *m)
{
    (void)ctx;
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
    return QTM_OK;
}

static qtm_status write_edges(qtm_context *ctx, qtm_outbuf *ob, const qtm_mesh *m)
{
    return qtm_io_put_edge_lines(ctx, ob, m);
}

/* Triangle .neigh: the neighbour opposite each corner, 1-based, -1 for none. */
static qtm_status write_faces(qtm_context *ctx, qtm_outbuf *ob, const qtm_mesh *m)
{
    return qtm_io_put_face_lines(ctx, ob, m);
}

static qtm_status write_neigh(qtm_context *ctx, qtm_outbuf *ob, const qtm_mesh *m)
{
    if (m->npe != 3)
        return qtm__fail(ctx, QTM_ERR_USAGE, "%s: .neigh output is for triangle meshes", ob->path);
    int64_t *nb = malloc((m->ne ? 3 * m->ne : 1) * sizeof *nb);
    if (!nb || qtm__mesh_neighbors(m, nb)) {
        free(nb);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory writing %s", ob->path);
    }
    char *p = qtm_io_out_reserve(ob, 64);
    p = qtm_io_fmt_u64(p, m->ne);
    memcpy(p, " 3\n", 3);
    qtm_io_out_advance(ob, p + 3);
    for (size_t t = 0; t < m->ne; t++) {
        p = qtm_io_out_reserve(ob, 100);
        p = qtm_io_fmt_u64(p, t + 1);
        for (int i = 0; i < 3; i++) {
            *p++ = ' ';
            p = qtm_io_fmt_i64(p, nb[3 * t + (size_t)i] < 0 ? -1 : nb[3 * t + (size_t)i] + 1);
        }
        *p++ = '\n';
        qtm_io_out_advance(ob, p);
    }
    free(nb);
    return QTM_OK;
}

qtm_status qtm_io_write_triangle_set(qtm_context *ctx, const qtm_mesh *m, const char *base, unsigned parts)
{
    enum { NPARTS = 5 };
    static const char *const ext[NPARTS] = {".node", ".ele", ".edge", ".neigh", ".face"};
    qtm_status (*const fn[NPARTS])(qtm_context *, qtm_outbuf *, const qtm_mesh *) = {
        write_nodes, write_elems, write_edges, write_neigh, write_faces};
    /* a tetrahedral mesh's .ele comes with its boundary as TetGen's .face */
    unsigned want[NPARTS] = {parts & QTM_IO_NODE, parts & QTM_IO_ELE,
                             (parts & QTM_IO_EDGE) || ((parts & QTM_IO_EDGE_IF_ANY) && m->nedges > m->nedges_added),
                             parts & QTM_IO_NEIGH, (parts & QTM_IO_ELE) && m->dim == 3 && m->npe == 4};
    size_t n = strlen(base);
    qtm_outbuf ob[NPARTS];
    char *path[NPARTS] = {NULL, NULL, NULL, NULL, NULL};
    int open[NPARTS] = {0, 0, 0, 0, 0};
    qtm_status st = QTM_OK;
    for (int i = 0; i < NPARTS && st == QTM_OK; i++) {
        if (!want[i])
            continue;
        if (!(path[i] = malloc(n + 8))) {
            st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
            break;
        }
        memcpy(path[i], base, n);
        memcpy(path[i] + n, ext[i], strlen(ext[i]) + 1);
        if ((st = qtm_io_out_open(ctx, path[i], &ob[i])) == QTM_OK)
            open[i] = 1;
    }
    if (open[0])
        qtm_io_out_expect(&ob[0], (unsigned long long)m->nv * 45);
    for (int i = 0; i < NPARTS && st == QTM_OK; i++)
        if (open[i]) {
            if (i == 1)
                qtm_io_out_expect(&ob[1], (unsigned long long)m->ne * 35);
            st = fn[i](ctx, &ob[i], m);
        }
    /* All or nothing, and an existing file of the set is never lost: every file is
     * finished (flushed and closed: write errors show here) before any is renamed;
     * a target that cannot be replaced (a directory) was refused at open. */
    for (int i = 0; i < NPARTS; i++) {
        if (!open[i])
            continue;
        if (st == QTM_OK)
            st = qtm_io_out_finish(ctx, &ob[i]); /* aborts ob[i] on failure */
        else
            qtm_io_out_abort(&ob[i]);
        if (st != QTM_OK)
            open[i] = 0;
    }
    for (int i = 0; i < NPARTS; i++) {
        if (!open[i])
            continue;
        if (st == QTM_OK)
            st = qtm_io_out_publish(ctx, &ob[i]);
        else
            qtm_io_out_abort(&ob[i]);
    }
    for (int i = 0; i < NPARTS; i++)
        free(path[i]);
    return st;
}

qtm_status qtm_io_write_triangle(qtm_context *ctx, const qtm_mesh *m, const char *base)
{
    return qtm_io_write_triangle_set(ctx, m, base, QTM_IO_NODE | QTM_IO_ELE | QTM_IO_EDGE_IF_ANY);
}
