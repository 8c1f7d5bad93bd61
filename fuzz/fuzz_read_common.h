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

#endif
