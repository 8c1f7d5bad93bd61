/* Fuzz target: the bytes are a Gmsh .msh file (4.1 or 2.2 ASCII) read by
 * qtm_read_mesh: a mesh whose corners are vertices (the checker reports on 2D ones),
 * or a clean failure. */
#include "fuzz_read_common.h"
#include "fuzz_util.h"
#include "qtmesh_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = qtmf_write("in.msh", data, size);
    qtm_context *ctx = qtm_context_new();
    if (!ctx)
        return 0;
    qtm_mesh *m = NULL;
    qtm_status st = qtm_read_mesh(ctx, path, &m);
    if (st == QTM_OK)
        qtmf_check_read_mesh(ctx, m);
    else
        qtmf_expect_clean_failure(ctx, st, m == NULL);
    qtm_mesh_free(m);
    qtm_context_free(ctx);
    return 0;
}
