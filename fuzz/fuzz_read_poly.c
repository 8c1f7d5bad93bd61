/* Fuzz target: the bytes up to the first NUL are a Triangle .poly file; the rest, when
 * there is a NUL, is the .node next to it (read when the .poly has 0 vertices).
 * qtm_read_input either reads (finite points, segments in range) or fails cleanly. */
#include "fuzz_read_common.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t k = qtmf_split(data, size);
    qtmf_write_companion("in.node", data, size, k);
    qtmf_read_input_checked(qtmf_write("in.poly", data, k));
    return 0;
}
