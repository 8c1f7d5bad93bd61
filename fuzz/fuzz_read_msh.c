/* Fuzz target: the bytes are a Gmsh .msh file (4.1 or 2.2 ASCII) read by
 * qtm_read_mesh: a mesh whose corners are vertices (the checker reports on 2D ones),
 * or a clean failure. */
#include "fuzz_read_common.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    qtmf_read_mesh_checked(qtmf_write("in.msh", data, size));
    return 0;
}
