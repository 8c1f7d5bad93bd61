/* libFuzzer target: arbitrary bytes -> a point set (doubles, often NaN, huge, tiny or
 * duplicated) -> qtm_generate in a mode chosen by the first byte -> the checker.
 * Either generate fails with a status and a message, or the mesh must be valid, contain
 * every input point and meet the mode's bound: anything else aborts.
 *
 * Build and run (clang):
 *   fuzz/build.sh      (clang, libFuzzer + ASan + UBSan; writes build-fuzz/fuzz_generate)
 *   ./fuzz_generate -max_len=4096 -max_total_time=60 fuzz/corpus_generate
 * Also compiled as a plain program (QTM_FUZZ_MAIN) that replays files given on the
 * command line, so the corpus is replayed by the test suite without clang. */
#include "check/mesh_check.h"
#include "qtmesh.h"
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 + 16)
        return 0;
    int mode = data[0] % 2;
    size_t n = (size - 1) / 16;
    if (n > 300)
        n = 300; /* keep meshes small */
    double *p = malloc(2 * n * sizeof *p);
    if (!p)
        return 0;
    memcpy(p, data + 1, 2 * n * sizeof *p);
    /* Fold the raw doubles into a few scales so that the interesting cases (near
     * duplicates, clusters) are common, while keeping the raw values too. */
    if (data[0] & 2)
        for (size_t i = 0; i < 2 * n; i++)
            p[i] = (double)(int32_t)(((const uint32_t *)(void *)p)[i % (2 * n)] >> 12) * 1e-3;
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    qtm_mesh *m = NULL;
    qtm_options opt;
    qtm_options_init(&opt);
    opt.guarantee = mode ? QTM_GUARANTEE_NONOBTUSE : QTM_GUARANTEE_ASPECT;
    opt.max_vertices = 2000000;
    if (ctx && qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, n, p) == QTM_OK) {
        qtm_status st = qtm_generate(ctx, in, &opt, &m);
        if (st == QTM_OK) {
            qtm_check_report rep;
            if (qtm_check_mesh(ctx, m, NULL, 0, &rep) != QTM_OK)
                abort();
            double bound = mode ? 2.0 : 4.0;
            if (!rep.valid || rep.quality.max_aspect > bound * (1 + 1e-9) ||
                (mode && rep.quality.max_angle_deg > 90 + 1e-9))
                abort();
            /* every finite input point is a vertex, bit-exact */
            const double *v = qtm_mesh_vertices(m);
            const uint32_t *map = qtm_mesh_input_map(m);
            for (size_t i = 0; i < n; i++) {
                uint32_t k = map ? map[i] : (uint32_t)i;
                if (memcmp(&v[2 * k], &p[2 * i], 2 * sizeof(double)) != 0)
                    abort();
            }
        } else if (qtm_context_message(ctx)[0] == '\0' || m != NULL) {
            abort(); /* a failure must say why and return no mesh */
        }
    }
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
    free(p);
    return 0;
}

#ifdef QTM_FUZZ_MAIN
/* Replays each file given on the command line (and every file in a directory). */
#include <dirent.h>
static int replay(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return 1;
    static uint8_t buf[1 << 16];
    size_t len = fread(buf, 1, sizeof buf, f);
    fclose(f);
    LLVMFuzzerTestOneInput(buf, len);
    return 0;
}

int main(int argc, char **argv)
{
    int count = 0;
    for (int i = 1; i < argc; i++) {
        DIR *d = opendir(argv[i]);
        if (!d) {
            count += replay(argv[i]) == 0;
            continue;
        }
        struct dirent *e;
        while ((e = readdir(d))) {
            if (e->d_name[0] == '.')
                continue;
            char path[4096];
            snprintf(path, sizeof path, "%s/%s", argv[i], e->d_name);
            count += replay(path) == 0;
        }
        closedir(d);
    }
    printf("replayed %d inputs\n", count);
    return 0;
}
#endif
