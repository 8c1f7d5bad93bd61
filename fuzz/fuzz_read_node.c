/* Fuzz target: the bytes are a Triangle .node file read by qtm_read_input. It either
 * reads (finite points) or fails with FILE:LINE and no input. Build: fuzz/build.sh. */
#include "fuzz_read_common.h"
#include "fuzz_util.h"
#include "qtmesh_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = qtmf_write("in.node", data, size);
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
