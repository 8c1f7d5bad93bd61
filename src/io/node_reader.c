/* Triangle .node reader (see node_reader.h). */
#include "node_reader.h"
#include <stdlib.h>
#include <string.h>

void qtm_io_nodes_free(qtm_io_nodes *nd)
{
    if (!nd)
        return;
    free(nd->xy);
    free(nd->marker);
    free(nd->attr);
    free(nd->line);
    nd->line = NULL;
    nd->xy = NULL;
    nd->marker = NULL;
    nd->attr = NULL;
}

static qtm_status read_section(qtm_lexer *lx, int allow_empty, int max_dim, int lines, qtm_io_nodes *out);

qtm_status qtm_io_read_node_section(qtm_lexer *lx, int allow_empty, qtm_io_nodes *out)
{
    return read_section(lx, allow_empty, 2, 0, out);
}

qtm_status qtm_io_read_node_section_dim(qtm_lexer *lx, int allow_empty, int max_dim, qtm_io_nodes *out)
{
    return read_section(lx, allow_empty, max_dim, 0, out);
}

qtm_status qtm_io_read_node_section_with_lines(qtm_lexer *lx, qtm_io_nodes *out)
{
    return read_section(lx, 0, 2, 1, out);
}

static qtm_status read_section(qtm_lexer *lx, int allow_empty, int max_dim, int lines, qtm_io_nodes *out)
{
    memset(out, 0, sizeof *out);
    int r = qtm_io_lex_next_data_line(lx);
    if (r < 0)
        return QTM_ERR_INPUT;
    if (r == 0) {
        lx->line_no++;
        return qtm_io_lex_error(lx, "file is empty (expected the header line "
                                    "'<#points> <dim> <#attributes> <#markers>')");
    }
    long long n, dim = 2, nattr = 0, nmark = 0;
    qtm_status st = qtm_io_lex_int(lx, "number of points", 0, 9223372036854775807LL, &n);
    if (st)
        return st;
    if (qtm_io_lex_has_token(lx) && (st = qtm_io_lex_int(lx, "dimension", -1000000, 1000000, &dim)))
        return st;
    if (dim != 2 && !(dim == 3 && max_dim >= 3))
        return qtm_io_lex_error(lx, "dimension is %lld, only 2%s is supported", dim,
                                max_dim >= 3 ? " or 3" : "");
    out->dim = (int)dim;
    out->header_line = lx->line_no;
    if (qtm_io_lex_has_token(lx) &&
        (st = qtm_io_lex_int(lx, "number of attributes", 0, 1000, &nattr)))
        return st;
    if (qtm_io_lex_has_token(lx) &&
        (st = qtm_io_lex_int(lx, "number of boundary markers", 0, 1, &nmark)))
        return st;
    if ((st = qtm_io_lex_end(lx)))
        return st;
    if (n == 0 && !allow_empty)
        return qtm_io_lex_error(lx, "the header says there are no points");
    /* Each point line takes at least 6 bytes ("1 0 0\n") and 2 per attribute (" 0"):
     * refuse absurd counts before allocating anything (attributes are kept). */
    if (lx->file_size && (unsigned long long)n > lx->file_size / (6 + 2 * (unsigned long long)nattr))
        return qtm_io_lex_error(lx, "header claims %lld points but the file has only %llu "
                                    "bytes (truncated file or bad count)", n, lx->file_size);
    if ((unsigned long long)n >= 0xffffffffULL)
        return qtm__fail(lx->ctx, QTM_ERR_LIMIT, "%s:%llu: %lld points is more than supported "
                         "(2^32-1)", lx->path, lx->line_no, n);
    out->n = (size_t)n;
    out->nattr = (int)nattr;
    out->has_marker = nmark != 0;
    out->xy = malloc(((size_t)n ? (size_t)n : 1) * (size_t)dim * sizeof *out->xy);
    unsigned char *seen = calloc((size_t)n ? (size_t)n : 1, 1);
    if (nmark)
        out->marker = malloc(((size_t)n ? (size_t)n : 1) * sizeof *out->marker);
    if (nattr && (size_t)n > 0) {
        if ((size_t)n > SIZE_MAX / sizeof(double) / (size_t)nattr) {
            free(seen);
            qtm_io_nodes_free(out);
            return qtm__fail(lx->ctx, QTM_ERR_LIMIT, "%s: too many point attributes", lx->path);
        }
        out->attr = malloc((size_t)n * (size_t)nattr * sizeof *out->attr);
    }
    if (lines)
        out->line = malloc(((size_t)n ? (size_t)n : 1) * sizeof *out->line);
    if (!out->xy || !seen || (nmark && !out->marker) || (nattr && n && !out->attr) || (lines && !out->line)) {
        free(seen);
        qtm_io_nodes_free(out);
        return qtm__fail(lx->ctx, QTM_ERR_NOMEM, "out of memory reading %lld points from %s", n,
                         lx->path);
    }
    unsigned long long header_line = lx->line_no;
    for (size_t i = 0; i < (size_t)n; i++) {
        if ((st = qtm_io_lex_counted_line(lx, header_line, n, i, "points")))
            goto fail;
        long long idx;
        if ((st = qtm_io_lex_int(lx, "point index", -9223372036854775807LL, 9223372036854775807LL,
                                 &idx)))
            goto fail;
        if (i == 0) {
            if (idx != 0 && idx != 1) {
                st = qtm_io_lex_error(lx, "the first point index must be 0 or 1, found %lld",
                                      idx);
                goto fail;
            }
            out->base = (int)idx;
        }
        if (idx < out->base || idx - out->base >= n) {
            st = qtm_io_lex_error(lx, "point index %lld out of range [%d, %lld]", idx, out->base,
                                  n - 1 + out->base);
            goto fail;
        }
        size_t k = (size_t)(idx - out->base);
        if (seen[k]) {
            st = qtm_io_lex_error(lx, "point index %lld appears twice", idx);
            goto fail;
        }
        seen[k] = 1;
        if (lines)
            out->line[k] = lx->line_no;
        if ((st = qtm_io_lex_double(lx, "x coordinate", &out->xy[(size_t)dim * k])) ||
            (st = qtm_io_lex_double(lx, "y coordinate", &out->xy[(size_t)dim * k + 1])) ||
            (dim == 3 && (st = qtm_io_lex_double(lx, "z coordinate", &out->xy[3 * k + 2]))))
            goto fail;
        for (long long a = 0; a < nattr; a++)
            if ((st = qtm_io_lex_double(lx, "attribute", &out->attr[k * (size_t)nattr + (size_t)a])))
                goto fail;
        if (nmark) {
            long long mk;
            if ((st = qtm_io_lex_int(lx, "boundary marker", INT32_MIN, INT32_MAX, &mk)))
                goto fail;
            out->marker[k] = (int32_t)mk;
        }
        if ((st = qtm_io_lex_end(lx)))
            goto fail;
    }
    free(seen);
    return QTM_OK;
fail:
    free(seen);
    qtm_io_nodes_free(out);
    return st;
}

qtm_status qtm_io_read_node(qtm_context *ctx, const char *path, qtm_input **out)
{
    *out = NULL;
    qtm_lexer lx;
    qtm_status st = qtm_io_lex_open(ctx, path, 1, &lx);
    if (st)
        return st;
    qtm_io_nodes nd;
    st = qtm_io_read_node_section_dim(&lx, 0, 3, &nd);
    /* a TetGen .node (3 coordinates) is a 3D point set (Theorem 9) */
    if (st == QTM_OK) {
        int r = qtm_io_lex_next_data_line(&lx);
        if (r < 0)
            st = QTM_ERR_INPUT;
        else if (r > 0)
            st = qtm_io_lex_error(&lx, "unexpected data after the last of the %zu points "
                                       "(wrong count in the header?)", nd.n);
    }
    if (st == QTM_OK) {
        qtm_input *in = NULL;
        st = qtm_input_new(ctx, nd.dim, &in);
        if (st == QTM_OK)
            st = qtm_input_add_points(ctx, in, nd.n, nd.xy);
        if (st == QTM_OK && nd.nattr)
            st = qtm_input_set_point_attributes(ctx, in, (size_t)nd.nattr, nd.attr);
        if (st == QTM_OK && nd.marker)
            st = qtm_input_set_point_markers(ctx, in, nd.marker);
        if (st == QTM_OK)
            *out = in;
        else
            qtm_input_free(in);
    }
    qtm_io_nodes_free(&nd);
    qtm_io_lex_close(&lx);
    return st;
}
