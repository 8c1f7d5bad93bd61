/* Fuzz target: the bytes up to the first NUL are a Triangle .ele file, the rest its
 * .node (no NUL: no .node file). qtm_read_mesh either reads a mesh whose corners are
 * vertices (and the checker reports on it) or fails cleanly. */
#include "fuzz_read_common.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t k = qtmf_split(data, size);
    qtmf_write_companion("in.node", data, size, k);
    qtmf_read_mesh_checked(qtmf_write("in.ele", data, k));
    return 0;
}
