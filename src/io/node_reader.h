/* Reader for Triangle's .node format (2D):
 *     # comments anywhere, blank lines ignored
 *     <#points> <dim=2> <#attributes> <#boundary markers (0 or 1)>
 *     <index> <x> <y> [attributes...] [marker]      (one line per point)
 * The first index (0 or 1) fixes the numbering; indices may come in any order but must
 * be in range and not repeat. Coordinates are parsed with strtod and kept exactly.
 * Errors: QTM_ERR_INPUT "FILE:LINE: what is wrong", QTM_ERR_NOMEM. */
#ifndef QTM_IO_NODE_READER_H
#define QTM_IO_NODE_READER_H

#include "../core.h"
#include "lexer.h"

/* A node section as read (also the first part of .poly files). */
typedef struct qtm_io_nodes {
    size_t n;           /* number of points */
    int base;           /* 0 or 1: number of the first point */
    int nattr;          /* attributes per point */
    int has_marker;     /* markers were present */
    int dim;            /* 2, or 3 (TetGen) when the caller allows it */
    unsigned long long header_line; /* the line of the header (for messages) */
    double *xy;         /* n*dim, in index order */
    double *attr;       /* n*nattr attributes (exact) or NULL */
    int32_t *marker;    /* n markers or NULL */
    unsigned long long *line; /* n file lines, in index order (only _with_lines) */
} qtm_io_nodes;

/* Reads the header line and the n point lines from lx. allow_empty: a count of 0 is
 * accepted (as .poly files do when points are in a separate .node). On failure the
 * arrays are freed. Free with qtm_io_nodes_free. */
qtm_status qtm_io_read_node_section(qtm_lexer *lx, int allow_empty, qtm_io_nodes *out);
/* The same, accepting dimension 2 or, when max_dim >= 3, 3 (a TetGen .node of a
 * tetrahedral mesh). */
qtm_status qtm_io_read_node_section_dim(qtm_lexer *lx, int allow_empty, int max_dim, qtm_io_nodes *out);
/* The same (dimension 2), also recording each point's line (for messages about it). */
qtm_status qtm_io_read_node_section_with_lines(qtm_lexer *lx, qtm_io_nodes *out);
void qtm_io_nodes_free(qtm_io_nodes *nd);

/* Reads a .node file into a new input (the points in index order, with their
 * attributes and markers when the file has them). */
qtm_status qtm_io_read_node(qtm_context *ctx, const char *path, qtm_input **out);

#endif
