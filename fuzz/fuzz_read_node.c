/* Fuzz target: the bytes are a Triangle .node file read by qtm_read_input. It either
 * reads (finite points) or fails with FILE:LINE and no input. Build: fuzz/build.sh. */
#include "fuzz_read_common.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    qtmf_read_input_checked(qtmf_write("in.node", data, size));
    return 0;
}
