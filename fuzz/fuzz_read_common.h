/* What a mesh or input that a reader accepted must satisfy, for the reader targets. */
#ifndef QTM_FUZZ_READ_COMMON_H
#define QTM_FUZZ_READ_COMMON_H

#include "qtmesh.h"

/* Every corner index is a vertex, every coordinate finite; in 2D the checker runs on
 * it (the mesh may be invalid: the checker must still report, not crash). Aborts on
 * a violation. */
void qtmf_check_read_mesh(qtm_context *ctx, const qtm_mesh *m);
/* Finite points; segment endpoints in range. */
void qtmf_check_read_input(const qtm_input *in);

/* One reader run: qtm_read_mesh / qtm_read_input on path, then either the checks above
 * on what it accepted or qtmf_expect_clean_failure. */
void qtmf_read_mesh_checked(const char *path);
void qtmf_read_input_checked(const char *path);
/* The bytes after the first NUL (at k, from qtmf_split) become the companion file
 * `name` (a .node next to an .ele or a .poly); no NUL: no such file. */
void qtmf_write_companion(const char *name, const uint8_t *data, size_t size, size_t k);

#endif
