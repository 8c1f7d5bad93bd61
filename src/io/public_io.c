/* The public file I/O of include/qtmesh_io.h over the readers and writers of src/io. */
#include "qtmesh_io.h"
#include "mesh_reader.h"
#include "mesh_writer.h"
#include "node_reader.h"
#include "poly_reader.h"

qtm_status qtm_read_input(qtm_context *ctx, const char *path, qtm_input **out)
{
    if (!out)
        return qtm__fail(ctx, QTM_ERR_USAGE, "qtm_read_input: out is NULL");
    *out = NULL;
    if (!path)
        return qtm__fail(ctx, QTM_ERR_USAGE, "qtm_read_input: path is NULL");
    if (qtm_io_has_ext(path, ".node"))
        return qtm_io_read_node(ctx, path, out);
    if (qtm_io_has_ext(path, ".poly")) {
        qtm_status st = qtm_io_read_poly(ctx, path, out);
        /* the poly reader reports a file it cannot open as a usage error; for a
         * caller an unreadable input file is bad input */
        return st == QTM_ERR_USAGE ? QTM_ERR_INPUT : st;
    }
    return qtm__fail(ctx, QTM_ERR_USAGE, "%s: unknown input format (expected .node or .poly)", path);
}

qtm_status qtm_read_mesh(qtm_context *ctx, const char *path, qtm_mesh **out)
{
    if (!out)
        return qtm__fail(ctx, QTM_ERR_USAGE, "qtm_read_mesh: out is NULL");
    *out = NULL;
    if (!path)
        return qtm__fail(ctx, QTM_ERR_USAGE, "qtm_read_mesh: path is NULL");
    return qtm_io_read_mesh(ctx, path, out);
}

qtm_status qtm_write_mesh(qtm_context *ctx, const qtm_mesh *m, const char *path)
{
    if (!m || !path)
        return qtm__fail(ctx, QTM_ERR_USAGE, "qtm_write_mesh: %s is NULL", !m ? "the mesh" : "path");
    return qtm_io_write_mesh(ctx, m, path);
}

qtm_status qtm_write_svg(qtm_context *ctx, const qtm_mesh *m, const char *path, qtm_svg_view view)
{
    if (!m || !path)
        return qtm__fail(ctx, QTM_ERR_USAGE, "qtm_write_svg: %s is NULL", !m ? "the mesh" : "path");
    if (view != QTM_SVG_VIEW_MESH && view != QTM_SVG_VIEW_INPUT)
        return qtm__fail(ctx, QTM_ERR_USAGE, "qtm_write_svg: view %d is not mesh (0) or input (1)", (int)view);
    return qtm_io_write_svg_view(ctx, m, path, (int)view);
}

int qtm_path_has_extension(const char *path, const char *ext)
{
    return path && ext && qtm_io_has_ext(path, ext);
}
