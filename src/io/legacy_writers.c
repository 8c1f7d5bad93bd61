/* Writers for three more formats solvers and viewers read: legacy VTK (.vtk, ASCII),
 * MEDIT (.mesh, version 2 = double precision, 1-based, with region references and the
 * segment edges as Edges with their markers as references) and OFF
 * (.off, 0-based, z = 0). Same atomic temp-file + rename discipline as the others. */
#include "mesh_writer.h"
#include "outbuf.h"
#include "region_tags.h"
#include <stdio.h>
#include <string.h>

static int supported(const qtm_mesh *m)
{
    return (m->dim == 2 && m->npe == 3) || (m->dim == 3 && m->npe == 4);
}

static void put_point(qtm_outbuf *ob, const qtm_mesh *m, size_t i, int with_z, const char *tail)
{
    char *p = qtm_io_out_reserve(ob, 140);
    const double *c = m->coords + (size_t)m->dim * i;
    p = qtm_io_fmt_double(p, c[0]);
    *p++ = ' ';
    p = qtm_io_fmt_double(p, c[1]);
    if (m->dim == 3) {
        *p++ = ' ';
        p = qtm_io_fmt_double(p, c[2]);
    } else if (with_z) {
        *p++ = ' ';
        *p++ = '0';
    }
    size_t n = strlen(tail);
    memcpy(p, tail, n);
    qtm_io_out_advance(ob, p + n);
}

/* One element line: [prefix] v+base ... [ref] newline; refs NULL: no reference,
 * refs without values: reference 0. */
static void put_elem(qtm_outbuf *ob, const qtm_mesh *m, size_t t, const char *prefix,
                     unsigned base, const qtm_io_regions *refs)
{
    char *p = qtm_io_out_reserve(ob, 96);
    size_t n = strlen(prefix);
    memcpy(p, prefix, n);
    p += n;
    const uint32_t *v = m->elems + (size_t)m->npe * t;
    for (int c = 0; c < m->npe; c++) {
        if (c)
            *p++ = ' ';
        p = qtm_io_fmt_u64(p, (uint64_t)v[c] + base);
    }
    if (refs) {
        *p++ = ' ';
        p = qtm_io_fmt_i64(p, refs->n ? qtm_io_region_tag(refs, refs->idx[t]) : 0);
    }
    *p++ = '\n';
    qtm_io_out_advance(ob, p);
}

qtm_status qtm_io_write_vtk(qtm_context *ctx, const qtm_mesh *m, const char *path)
{
    if (!supported(m))
        return qtm__fail(ctx, QTM_ERR_USAGE, "%s: VTK writer needs 2D triangles or 3D tetrahedra",
                         path);
    qtm_outbuf ob;
    qtm_status st = qtm_io_out_open(ctx, path, &ob);
    if (st)
        return st;
    char line[160];
    snprintf(line, sizeof line, "# vtk DataFile Version 3.0\nqtmesh %s\nASCII\n"
                                "DATASET UNSTRUCTURED_GRID\nPOINTS %zu double\n", QTM_VERSION, m->nv);
    qtm_io_out_str(&ob, line);
    for (size_t i = 0; i < m->nv; i++)
        put_point(&ob, m, i, 1, "\n");
    snprintf(line, sizeof line, "CELLS %zu %zu\n", m->ne, m->ne * (size_t)(m->npe + 1));
    qtm_io_out_str(&ob, line);
    const char *pre = m->npe == 3 ? "3 " : "4 ";
    for (size_t t = 0; t < m->ne; t++)
        put_elem(&ob, m, t, pre, 0, NULL);
    snprintf(line, sizeof line, "CELL_TYPES %zu\n", m->ne);
    qtm_io_out_str(&ob, line);
    const char *ty = m->npe == 3 ? "5\n" : "10\n";
    for (size_t t = 0; t < m->ne; t++)
        qtm_io_out_str(&ob, ty);
    if (m->elem_attr) {
        snprintf(line, sizeof line, "CELL_DATA %zu\nSCALARS region double 1\nLOOKUP_TABLE default\n",
                 m->ne);
        qtm_io_out_str(&ob, line);
        for (size_t t = 0; t < m->ne; t++) {
            char *p = qtm_io_out_reserve(&ob, 40);
            p = qtm_io_fmt_double(p, m->elem_attr[t]);
            *p++ = '\n';
            qtm_io_out_advance(&ob, p);
        }
    }
    return qtm_io_out_commit(ctx, &ob);
}

qtm_status qtm_io_write_medit(qtm_context *ctx, const qtm_mesh *m, const char *path)
{
    if (!supported(m))
        return qtm__fail(ctx, QTM_ERR_USAGE,
                         "%s: MEDIT writer needs 2D triangles or 3D tetrahedra", path);
    /* MEDIT references are integers: the attribute itself when all are int32
     * integers (as before attributes were doubles), else the rank of the value */
    qtm_io_regions refs;
    if (qtm_io_regions_build(m, 0, &refs))
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory writing %s", path);
    qtm_outbuf ob;
    qtm_status st = qtm_io_out_open(ctx, path, &ob);
    if (st) {
        qtm_io_regions_free(&refs);
        return st;
    }
    char line[160];
    /* "Dimension" and its value on two lines: Gmsh 4.8 reads the line after "Dimension"
     * as the value (a one-line "Dimension 2" makes it skip "Vertices"); meshio reads both */
    snprintf(line, sizeof line, "MeshVersionFormatted 2\nDimension\n%d\nVertices\n%zu\n", m->dim,
             m->nv);
    qtm_io_out_str(&ob, line);
    for (size_t i = 0; i < m->nv; i++) {
        char tail[24];
        snprintf(tail, sizeof tail, " %d\n", m->vert_marker ? (int)m->vert_marker[i] : 0);
        put_point(&ob, m, i, 0, tail);
    }
    snprintf(line, sizeof line, "%s\n%zu\n", m->npe == 3 ? "Triangles" : "Tetrahedra", m->ne);
    qtm_io_out_str(&ob, line);
    for (size_t t = 0; t < m->ne; t++)
        put_elem(&ob, m, t, "", 1, &refs);
    if (m->dim == 2 && m->edges && m->nedges) { /* segment edges, ref = marker */
        snprintf(line, sizeof line, "Edges\n%zu\n", m->nedges);
        qtm_io_out_str(&ob, line);
        for (size_t i = 0; i < m->nedges; i++) {
            char *p = qtm_io_out_reserve(&ob, 72);
            p = qtm_io_fmt_u64(p, (uint64_t)m->edges[2 * i] + 1);
            *p++ = ' ';
            p = qtm_io_fmt_u64(p, (uint64_t)m->edges[2 * i + 1] + 1);
            *p++ = ' ';
            p = qtm_io_fmt_i64(p, m->edge_marker ? m->edge_marker[i] : 1);
            *p++ = '\n';
            qtm_io_out_advance(&ob, p);
        }
    }
    qtm_io_out_str(&ob, "End\n");
    qtm_io_regions_free(&refs);
    return qtm_io_out_commit(ctx, &ob);
}

qtm_status qtm_io_write_off(qtm_context *ctx, const qtm_mesh *m, const char *path)
{
    if (m->npe != 3 || (m->dim != 2 && m->dim != 3))
        return qtm__fail(ctx, QTM_ERR_USAGE, "%s: OFF writer needs a triangle mesh", path);
    qtm_outbuf ob;
    qtm_status st = qtm_io_out_open(ctx, path, &ob);
    if (st)
        return st;
    char line[96];
    snprintf(line, sizeof line, "OFF\n%zu %zu 0\n", m->nv, m->ne);
    qtm_io_out_str(&ob, line);
    for (size_t i = 0; i < m->nv; i++)
        put_point(&ob, m, i, 1, "\n");
    for (size_t t = 0; t < m->ne; t++)
        put_elem(&ob, m, t, "3 ", 0, NULL);
    return qtm_io_out_commit(ctx, &ob);
}
