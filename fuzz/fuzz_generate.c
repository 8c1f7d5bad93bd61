/* libFuzzer target: arbitrary bytes -> a point set (doubles, often NaN, huge, tiny or
 * duplicated) -> qtm_generate in a mode chosen by the first byte -> the checker.
 * Either generate fails with a status and a message, or the mesh must be valid, contain
 * every input point and meet the mode's bound: anything else aborts.
 * First byte: bit 0 nonobtuse (else aspect), bit 1 fold the doubles into small
 * integers * 1e-3; with bit 7 set also bits 2-3 the domain (1 box, 2 hull, else root),
 * bit 4 a max size (spread / 2^(1 + last byte % 8)), bit 5 segments: a closed polygon
 * through the first 3 + (last byte / 8) % 16 points, in input order or (bit 6) sorted
 * by angle around their centroid (a star, usually simple). Those runs are capped at
 * 200000 vertices; a polygonal domain is checked for validity, input points, segments
 * and max size, not for the root-box bound 4 / 2 (the polygon mesher's bound depends
 * on the domain's angles).
 *
 * Build and run (clang):
 *   fuzz/build.sh      (clang, libFuzzer + ASan + UBSan; writes build-fuzz/fuzz_generate)
 *   ./fuzz_generate -max_len=4096 -max_total_time=60 fuzz/corpus_generate
 * Also compiled as a plain program (QTM_FUZZ_MAIN) that replays files given on the
 * command line, so the corpus is replayed by the test suite without clang. */
#include "check/mesh_check.h"
#include "qtmesh.h"
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A generated mesh that fails the checker or its bounds: the marker line lets
 * fuzz/run_ci.sh tell these from memory errors. */
static void mesh_wrong(const char *what)
{
    fprintf(stderr, "qtm-fuzz: mesh check failed: %s\n", what);
    abort();
}

static const double *star_c; /* centroid for cmp_angle (single-threaded fuzzing) */
static int cmp_angle(const void *a, const void *b)
{
    const double *p = a, *q = b;
    double u = atan2(p[1] - star_c[1], p[0] - star_c[0]), v = atan2(q[1] - star_c[1], q[0] - star_c[0]);
    u = u == u ? u : -10; /* NaN first: a consistent order for qsort */
    v = v == v ? v : -10;
    return u < v ? -1 : u > v;
}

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
    int ext = (data[0] & 0x80) != 0, polygonal = 0;
    /* the corpus was grown for the root box as the default domain: keep it so (the
     * hull is fuzzed through the extended flags below); the reduction stays on */
    opt.domain = QTM_DOMAIN_ROOT;
    uint32_t *seg = NULL;
    size_t nseg = 0;
    if (ext) {
        uint8_t last = data[size - 1];
        int d = (data[0] >> 2) & 3;
        opt.domain = d == 1 ? QTM_DOMAIN_BOX : d == 2 ? QTM_DOMAIN_HULL : QTM_DOMAIN_ROOT;
        opt.max_vertices = 200000;
        if (data[0] & 16) {
            double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
            for (size_t i = 0; i < 2 * n; i++)
                if (isfinite(p[i])) {
                    lo[i % 2] = fmin(lo[i % 2], p[i]);
                    hi[i % 2] = fmax(hi[i % 2], p[i]);
                }
            double spread = fmax(hi[0] - lo[0], hi[1] - lo[1]);
            if (isfinite(spread) && spread > 0)
                opt.max_size = ldexp(spread, -(1 + last % 8));
        }
        if ((data[0] & 32) && n >= 3) {
            nseg = 3 + (size_t)(last / 8) % 16;
            if (nseg > n)
                nseg = n;
            if (data[0] & 64) {
                double c[2] = {0, 0};
                for (size_t i = 0; i < nseg; i++) {
                    c[0] += p[2 * i] / (double)nseg;
                    c[1] += p[2 * i + 1] / (double)nseg;
                }
                star_c = c;
                qsort(p, nseg, 2 * sizeof *p, cmp_angle);
            }
            seg = malloc(2 * nseg * sizeof *seg);
            if (!seg)
                nseg = 0;
            for (size_t i = 0; i < nseg; i++) {
                seg[2 * i] = (uint32_t)i;
                seg[2 * i + 1] = (uint32_t)((i + 1) % nseg);
            }
        }
        polygonal = nseg > 0 || opt.domain != QTM_DOMAIN_ROOT;
    }
    if (ctx && qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, n, p) == QTM_OK &&
        (nseg == 0 || qtm_input_add_segments(ctx, in, nseg, seg, NULL) == QTM_OK)) {
        qtm_status st = qtm_generate(ctx, in, &opt, &m);
#ifdef QTM_FUZZ_MAIN
        if (getenv("QTM_FUZZ_VERBOSE")) /* what each replayed input did */
            fprintf(stderr, "n %zu, nonobtuse %d, domain %d, max size %g, %zu segments: status %d, %zu triangles %s\n", n,
                    mode, opt.domain, opt.max_size, nseg, (int)st, m ? m->ne : 0, qtm_context_message(ctx));
#endif
        if (st == QTM_OK) {
            qtm_check_report rep;
            qtm_check_pslg pslg = {seg, nseg, NULL, 0};
            /* with segments the domain is the polygon: free points outside it are not
             * meshed, so only the polygon's corners must be vertices */
            size_t nin = nseg ? nseg : n;
            if (qtm_check_mesh_pslg(ctx, m, p, nin, nseg ? &pslg : NULL, &rep) != QTM_OK)
                abort();
            double bound = mode ? 2.0 : 4.0;
            qtm_mesh_info info; /* the bounds the construction claims: every triangle meets them */
            qtm_mesh_get_info(m, &info);
            polygonal = info.domain != QTM_DOMAIN_ROOT;
            if (!rep.valid || rep.num_missing_input || rep.num_missing_segments) {
#ifdef QTM_FUZZ_MAIN
                fprintf(stderr, "valid %d, missing input %zu, missing segments %zu\n", rep.valid,
                        rep.num_missing_input, rep.num_missing_segments);
#endif
                mesh_wrong("valid, input points and segments");
            }
            if (!polygonal && (rep.quality.max_aspect > bound * (1 + 1e-9) ||
                               (mode && rep.quality.max_angle_deg > 90 + 1e-9)))
                mesh_wrong("the root-box bound");
            if (rep.quality.max_aspect > info.max_aspect * (1 + 1e-9) ||
                rep.quality.min_angle_deg < info.min_angle_deg - 1e-9 ||
                rep.quality.max_angle_deg > info.max_angle_deg + 1e-9) {
#ifdef QTM_FUZZ_MAIN
                fprintf(stderr, "bounds: aspect %.17g (<= %g), angles %.17g .. %.17g (%g .. %g)\n",
                        rep.quality.max_aspect, info.max_aspect, rep.quality.min_angle_deg,
                        rep.quality.max_angle_deg, info.min_angle_deg, info.max_angle_deg);
#endif
                mesh_wrong("the claimed bounds");
            }
            if (opt.max_size > 0) {
                const double *c = qtm_mesh_vertices(m);
                for (size_t t = 0; t < m->ne; t++)
                    for (int e = 0; e < 3; e++) {
                        const double *a = c + 2 * (size_t)m->elems[3 * t + e],
                                     *b = c + 2 * (size_t)m->elems[3 * t + (e + 1) % 3];
                        if (hypot(b[0] - a[0], b[1] - a[1]) > opt.max_size * (1 + 1e-9))
                            mesh_wrong("the max size");
                    }
            }
            /* every finite input point is a vertex, bit-exact */
            const double *v = qtm_mesh_vertices(m);
            const uint32_t *map = qtm_mesh_input_map(m);
            for (size_t i = 0; i < nin; i++) {
                uint32_t k = map ? map[i] : (uint32_t)i;
                if (memcmp(&v[2 * k], &p[2 * i], 2 * sizeof(double)) != 0)
                    mesh_wrong("input points bit-exact");
            }
        } else if (qtm_context_message(ctx)[0] == '\0' || m != NULL) {
            abort(); /* a failure must say why and return no mesh */
        }
    }
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_context_free(ctx);
    free(seg);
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
