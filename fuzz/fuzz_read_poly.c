/* Fuzz target: the bytes up to the first NUL are a Triangle .poly file; the rest, when
 * there is a NUL, is the .node next to it (read when the .poly has 0 vertices).
 * qtm_read_input either reads (finite points, segments in range) or fails cleanly. */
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
    const char *path = qtmf_write("in.poly", data, k);
    qtm_context *ctx = qtm_context_new();
    if (!ctx)
        return 0;
    qtm_input *in = NULL;
    qtm_status st = qtm_read_input(ctx, path, &in);
    if (st == QTM_OK)
        qtmf_check_read_input(in);
    else
        qtmf_expect_clean_failure(ctx, st, in == NULL);
    qtm_input_free(in);
    qtm_context_free(ctx);
    return 0;
}
