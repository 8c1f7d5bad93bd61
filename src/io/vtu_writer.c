/* VTK XML UnstructuredGrid writer (ASCII): the triangles (or tetrahedra), then the
 * segment edges (m->edges) as VTK_LINE cells; cell data "region" (elem_attr) and
 * "marker" (edge markers), each with a value for every cell: 0 where it does not apply
 * (docs/output-formats.md). */
#include "mesh_writer.h"
#include "outbuf.h"
#include <stdio.h>
#include <string.h>

/* n zeros, 32 a line (the cells of a data array a value does not apply to). */
static void put_zeros(qtm_outbuf *ob, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        char *p = qtm_io_out_reserve(ob, 2);
        *p++ = '0';
        *p++ = (i % 32 == 31 || i + 1 == n) ? '\n' : ' ';
        qtm_io_out_advance(ob, p);
    }
}

qtm_status qtm_io_write_vtu(qtm_context *ctx, const qtm_mesh *m, const char *path)
{
    if (!((m->dim == 2 && m->npe == 3) || (m->dim == 3 && m->npe == 4)))
        return qtm__fail(ctx, QTM_ERR_USAGE, "%s: VTU writer needs 2D triangles or 3D "
                                             "tetrahedra", path);
    /* boundary lines only in 2D: m->edges are segment edges of a triangle mesh */
    const size_t nl = m->dim == 2 && m->edges ? m->nedges : 0, nc = m->ne + nl;
    qtm_outbuf ob;
    qtm_status st = qtm_io_out_open(ctx, path, &ob);
    if (st)
        return st;
    qtm_io_out_expect(&ob, (unsigned long long)m->nv * 50 + (unsigned long long)m->ne * 40);
    char head[256];
    snprintf(head, sizeof head,
             "<?xml version=\"1.0\"?>\n"
             "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
             "<UnstructuredGrid>\n<Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n",
             m->nv, nc);
    qtm_io_out_str(&ob, head);
    qtm_io_out_str(&ob, "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
                        "format=\"ascii\">\n");
    for (size_t i = 0; i < m->nv; i++) {
        char *p = qtm_io_out_reserve(&ob, 120);
        const double *c = m->coords + (size_t)m->dim * i;
        p = qtm_io_fmt_double(p, c[0]);
        *p++ = ' ';
        p = qtm_io_fmt_double(p, c[1]);
        *p++ = ' ';
        if (m->dim == 3)
            p = qtm_io_fmt_double(p, c[2]);
        else
            *p++ = '0';
        *p++ = '\n';
        qtm_io_out_advance(&ob, p);
    }
    qtm_io_out_str(&ob, "</DataArray>\n</Points>\n<Cells>\n"
                        "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    const int k = m->npe;
    for (size_t t = 0; t < m->ne; t++) {
        char *p = qtm_io_out_reserve(&ob, 16 * (size_t)k);
        const uint32_t *v = m->elems + (size_t)k * t;
        for (int c = 0; c < k; c++) {
            p = qtm_io_fmt_u64(p, v[c]);
            *p++ = c + 1 < k ? ' ' : '\n';
        }
        qtm_io_out_advance(&ob, p);
    }
    for (size_t i = 0; i < nl; i++) {
        char *p = qtm_io_out_reserve(&ob, 48);
        p = qtm_io_fmt_u64(p, m->edges[2 * i]);
        *p++ = ' ';
        p = qtm_io_fmt_u64(p, m->edges[2 * i + 1]);
        *p++ = '\n';
        qtm_io_out_advance(&ob, p);
    }
    qtm_io_out_str(&ob, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
                        "format=\"ascii\">\n");
    for (size_t t = 0; t < nc; t++) {
        uint64_t end = t < m->ne ? (uint64_t)(t + 1) * (uint64_t)k
                                 : (uint64_t)m->ne * (uint64_t)k + 2 * (uint64_t)(t - m->ne + 1);
        char *p = qtm_io_out_reserve(&ob, 24);
        p = qtm_io_fmt_u64(p, end);
        *p++ = (t % 16 == 15 || t + 1 == nc) ? '\n' : ' ';
        qtm_io_out_advance(&ob, p);
    }
    qtm_io_out_str(&ob, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
                        "format=\"ascii\">\n");
    for (size_t t = 0; t < nc; t++) {
        const char *ty = t >= m->ne ? "3" : k == 3 ? "5" : "10";
        char *p = qtm_io_out_reserve(&ob, 4);
        size_t n = strlen(ty);
        memcpy(p, ty, n);
        p += n;
        *p++ = (t % 32 == 31 || t + 1 == nc) ? '\n' : ' ';
        qtm_io_out_advance(&ob, p);
    }
    qtm_io_out_str(&ob, "</DataArray>\n</Cells>\n");
    if (m->elem_attr || nl)
        qtm_io_out_str(&ob, m->elem_attr ? "<CellData Scalars=\"region\">\n"
                                         : "<CellData Scalars=\"marker\">\n");
    if (m->elem_attr) {
        qtm_io_out_str(&ob, "<DataArray type=\"Float64\" "
                            "Name=\"region\" format=\"ascii\">\n");
        for (size_t t = 0; t < m->ne; t++) {
            char *p = qtm_io_out_reserve(&ob, 40);
            p = qtm_io_fmt_double(p, m->elem_attr[t]);
            *p++ = (t % 16 == 15 || t + 1 == m->ne) ? '\n' : ' ';
            qtm_io_out_advance(&ob, p);
        }
        put_zeros(&ob, nl); /* lines are in no region */
        qtm_io_out_str(&ob, "</DataArray>\n");
    }
    if (nl) {
        qtm_io_out_str(&ob, "<DataArray type=\"Int32\" Name=\"marker\" format=\"ascii\">\n");
        put_zeros(&ob, m->ne); /* Triangle's convention: 0 is no boundary */
        for (size_t i = 0; i < nl; i++) {
            char *p = qtm_io_out_reserve(&ob, 24);
            p = qtm_io_fmt_i64(p, m->edge_marker ? m->edge_marker[i] : 1);
            *p++ = (i % 16 == 15 || i + 1 == nl) ? '\n' : ' ';
            qtm_io_out_advance(&ob, p);
        }
        qtm_io_out_str(&ob, "</DataArray>\n");
    }
    if (m->elem_attr || nl)
        qtm_io_out_str(&ob, "</CellData>\n");
    /* point data: Triangle's vertex markers and attributes, so a .vtu carries what the
     * .node does (vtu_reader.c reads the markers back) */
    if (m->vert_marker || (m->vert_attr && m->nvattr)) {
        qtm_io_out_str(&ob, m->vert_marker ? "<PointData Scalars=\"marker\">\n" : "<PointData>\n");
        if (m->vert_marker) {
            qtm_io_out_str(&ob, "<DataArray type=\"Int32\" Name=\"marker\" format=\"ascii\">\n");
            for (size_t i = 0; i < m->nv; i++) {
                char *p = qtm_io_out_reserve(&ob, 24);
                p = qtm_io_fmt_i64(p, m->vert_marker[i]);
                *p++ = (i % 16 == 15 || i + 1 == m->nv) ? '\n' : ' ';
                qtm_io_out_advance(&ob, p);
            }
            qtm_io_out_str(&ob, "</DataArray>\n");
        }
        for (size_t a = 0; m->vert_attr && a < m->nvattr; a++) {
            char name[96];
            snprintf(name, sizeof name, "<DataArray type=\"Float64\" Name=\"attribute_%zu\" format=\"ascii\">\n",
                     a + 1);
            qtm_io_out_str(&ob, name);
            for (size_t i = 0; i < m->nv; i++) {
                char *p = qtm_io_out_reserve(&ob, 40);
                p = qtm_io_fmt_double(p, m->vert_attr[i * m->nvattr + a]);
                *p++ = (i % 16 == 15 || i + 1 == m->nv) ? '\n' : ' ';
                qtm_io_out_advance(&ob, p);
            }
            qtm_io_out_str(&ob, "</DataArray>\n");
        }
        qtm_io_out_str(&ob, "</PointData>\n");
    }
    qtm_io_out_str(&ob, "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
    return qtm_io_out_commit(ctx, &ob);
}
