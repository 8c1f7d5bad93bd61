/* libFuzzer target: arbitrary bytes as a .vtu file (qtm_io_vtu_parse). Either the
 * reader fails with QTM_ERR_INPUT / QTM_ERR_LIMIT / QTM_ERR_NOMEM and a "f.vtu:LINE: "
 * message and no mesh, or it returns a mesh that the checker can take (2D) without
 * crashing: anything else aborts. Seeds: fuzz/corpus_vtu (ours, meshio's binary and
 * zlib files, a file with lines and markers).
 *
 * Build and run (clang):
 *   fuzz/build.sh
 *   ./build-fuzz/fuzz_vtu -max_len=8192 -max_total_time=60 fuzz/corpus_vtu
 * With QTM_FUZZ_MAIN it is a plain program replaying the files given to it. */
#include "check/mesh_check.h"
#include "io/vtu_data.h"
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *buf = malloc(size + 1);
    qtm_context *ctx = qtm_context_new();
    if (!buf || !ctx)
        abort();
    memcpy(buf, data, size);
    buf[size] = '\0';
    qtm_mesh *m = NULL;
    qtm_status st = qtm_io_vtu_parse(ctx, "f.vtu", buf, size, &m);
    if (st == QTM_OK) {
        qtm_check_report rep;
        if (!m || (m->dim == 2 && qtm_check_mesh_points(ctx, m, NULL, 0, &rep) == QTM_ERR_NOMEM))
            abort();
    } else {
        const char *msg = qtm_context_message(ctx);
        int line_msg = strncmp(msg, "f.vtu:", 6) == 0 && msg[6] >= '0' && msg[6] <= '9';
        if (m || (st != QTM_ERR_INPUT && st != QTM_ERR_LIMIT && st != QTM_ERR_NOMEM) ||
            (st == QTM_ERR_INPUT && !line_msg)) {
            fprintf(stderr, "bad outcome: status %d, message '%s'\n", (int)st, msg);
            abort();
        }
    }
    qtm_mesh_free(m);
    qtm_context_free(ctx);
    free(buf);
    return 0;
}

#ifdef QTM_FUZZ_MAIN
int main(int argc, char **argv)
{
    static uint8_t buf[1 << 20];
    for (int i = 1; i < argc; i++) {
        FILE *f = fopen(argv[i], "rb");
        if (!f)
            return 1;
        size_t n = fread(buf, 1, sizeof buf, f);
        fclose(f);
        LLVMFuzzerTestOneInput(buf, n);
    }
    printf("fuzz_vtu: %d inputs replayed\n", argc - 1);
    return 0;
}
#endif
