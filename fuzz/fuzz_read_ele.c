/* Fuzz target: the bytes up to the first NUL are a Triangle .ele file, the rest its
 * .node (no NUL: no .node file). qtm_read_mesh either reads a mesh whose corners are
 * vertices (and the checker reports on it) or fails cleanly. */
#include "fuzz_read_common.h"
#include "fuzz_util.h"
#include "qtmesh_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t k = qtmf_split(data, size);
    if (k < size)
        qtmf_write("in.node", data + k + 1, size - k - 1);
    else
        qtmf_remove("in.node");
    const char *path = qtmf_write("in.ele", data, k);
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
