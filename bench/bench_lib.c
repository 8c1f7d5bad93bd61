/* bench_lib: times qtm_generate in memory (no file I/O inside the timing).
 *
 *   bench_lib IN.node|IN.poly [--guarantee aspect|nonobtuse|acute] [--coarsen] [--repeat R]
 *             [--json]
 *
 * Reads a Triangle .node file (or the points, segments and holes of a .poly) with its
 * own small reader (the library's readers are internal), then runs qtm_generate R times (default 3) and reports the
 * median wall time and CPU time of the generation alone, triangles per second, the
 * process's peak RSS (getrusage) and the growth of the peak during generation, and
 * bytes of peak memory per output triangle. Quality (qtm_mesh_quality) is computed
 * once, outside the timing. MIT licence, see LICENSE. */
#include <qtmesh.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

static double wall_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double cpu_s(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
           (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
}

/* User and system CPU time apart: the system part is mostly the kernel giving the
 * process fresh pages, which on a virtual machine can cost far more per byte once the
 * host has to back them (docs/benchmarks-guarantees.md). */
static void cpu_parts(double *user, double *sys)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    *user = (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec;
    *sys = (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
}

static long maxrss_kib(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* A tiny Triangle .node/.poly reader: points, and for .poly segments and holes. The
 * numbering base (0 or 1) is that of the first point. A .poly with 0 points (points
 * in a separate .node) is not supported here. */
typedef struct {
    size_t n, nseg, nholes;
    double *xy, *holes;
    uint32_t *seg;
} bench_input;

/* Next non-empty line with comments removed, or NULL at end of file. */
static char *next_line(FILE *f, char *buf, int size)
{
    while (fgets(buf, size, f)) {
        char *h = strchr(buf, '#');
        if (h) *h = 0;
        char *s = buf;
        while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n') s++;
        if (*s) return s;
    }
    return NULL;
}

static int read_input(const char *path, bench_input *bi)
{
    memset(bi, 0, sizeof *bi);
    FILE *f = fopen(path, "r");
    if (!f) {
        perror(path);
        return 0;
    }
    size_t len = strlen(path);
    int poly = len > 5 && !strcmp(path + len - 5, ".poly");
    char line[4096], *s, *e;
    long n, base = 0;
    if (!(s = next_line(f, line, sizeof line)) || (n = strtol(s, NULL, 10)) <= 0 ||
        !(bi->xy = malloc((size_t)n * 2 * sizeof *bi->xy)))
        goto bad;
    for (long i = 0; i < n; i++) {
        if (!(s = next_line(f, line, sizeof line))) goto bad;
        long id = strtol(s, &e, 10);
        if (i == 0) base = id;
        bi->xy[2 * i] = strtod(e, &e);
        bi->xy[2 * i + 1] = strtod(e, &e);
    }
    bi->n = (size_t)n;
    if (poly) {
        long m;
        if (!(s = next_line(f, line, sizeof line)) || (m = strtol(s, NULL, 10)) < 0) goto bad;
        if (m > 0 && !(bi->seg = malloc((size_t)m * 2 * sizeof *bi->seg))) goto bad;
        for (long i = 0; i < m; i++) {
            if (!(s = next_line(f, line, sizeof line))) goto bad;
            strtol(s, &e, 10);
            long a = strtol(e, &e, 10) - base, b = strtol(e, &e, 10) - base;
            if (a < 0 || b < 0 || a >= n || b >= n) goto bad;
            bi->seg[2 * i] = (uint32_t)a;
            bi->seg[2 * i + 1] = (uint32_t)b;
        }
        bi->nseg = (size_t)m;
        long h = 0;
        if ((s = next_line(f, line, sizeof line))) h = strtol(s, NULL, 10);
        if (h > 0 && !(bi->holes = malloc((size_t)h * 2 * sizeof *bi->holes))) goto bad;
        for (long i = 0; i < h; i++) {
            if (!(s = next_line(f, line, sizeof line))) goto bad;
            strtol(s, &e, 10);
            bi->holes[2 * i] = strtod(e, &e);
            bi->holes[2 * i + 1] = strtod(e, &e);
        }
        bi->nholes = h > 0 ? (size_t)h : 0;
    }
    fclose(f);
    return 1;
bad:
    fprintf(stderr, "bench_lib: cannot read %s (short or malformed)\n", path);
    fclose(f);
    return 0;
}

int main(int argc, char **argv)
{
    const char *path = NULL, *guar = "aspect";
    int repeat = 3, json = 0, coarsen = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--guarantee") && i + 1 < argc) guar = argv[++i];
        else if (!strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--json")) json = 1;
        else if (!strcmp(argv[i], "--coarsen")) coarsen = 1;
        else if (argv[i][0] != '-' && !path) path = argv[i];
        else {
            fprintf(stderr, "usage: bench_lib IN.node [--guarantee aspect|nonobtuse|acute] "
                            "[--coarsen] [--repeat R] [--json]\n");
            return 2;
        }
    }
    if (!path || repeat < 1 || repeat > 100) {
        fprintf(stderr, "bench_lib: need an input file and 1 <= R <= 100\n");
        return 2;
    }
    bench_input bi;
    if (!read_input(path, &bi)) return 2;
    size_t n = bi.n, nseg = bi.nseg;

    qtm_options opt;
    qtm_options_init(&opt);
    if (!strcmp(guar, "aspect")) opt.guarantee = QTM_GUARANTEE_ASPECT;
    else if (!strcmp(guar, "nonobtuse")) opt.guarantee = QTM_GUARANTEE_NONOBTUSE;
    else if (!strcmp(guar, "acute")) opt.guarantee = QTM_GUARANTEE_ACUTE;
    else {
        fprintf(stderr, "bench_lib: unknown guarantee '%s'\n", guar);
        return 2;
    }
    opt.coarsen = coarsen;

    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL;
    if (!ctx || qtm_input_new(ctx, 2, &in) != QTM_OK ||
        qtm_input_add_points(ctx, in, n, bi.xy) != QTM_OK ||
        (bi.nseg && qtm_input_add_segments(ctx, in, bi.nseg, bi.seg, NULL) != QTM_OK) ||
        (bi.nholes && qtm_input_add_holes(ctx, in, bi.nholes, bi.holes) != QTM_OK)) {
        fprintf(stderr, "bench_lib: input: %s\n", ctx ? qtm_context_message(ctx) : "no memory");
        return 1;
    }
    free(bi.xy); /* the input holds copies */
    free(bi.seg);
    free(bi.holes);

    long rss_before = maxrss_kib();
    double wt[100], ct[100], ut[100], stt[100];
    size_t ntri = 0, nv = 0;
    qtm_mesh *keep = NULL;
    for (int r = 0; r < repeat; r++) {
        qtm_mesh *m = NULL;
        double u0, s0, u1, s1;
        cpu_parts(&u0, &s0);
        double c0 = cpu_s(), w0 = wall_s();
        qtm_status st = qtm_generate(ctx, in, &opt, &m);
        double w1 = wall_s(), c1 = cpu_s();
        cpu_parts(&u1, &s1);
        if (st != QTM_OK) {
            fprintf(stderr, "bench_lib: qtm_generate failed (status %d): %s\n", (int)st,
                    qtm_context_message(ctx));
            return 1;
        }
        wt[r] = w1 - w0;
        ct[r] = c1 - c0;
        ut[r] = u1 - u0;
        stt[r] = s1 - s0;
        ntri = qtm_mesh_num_elements(m);
        nv = qtm_mesh_num_vertices(m);
        if (r == repeat - 1) keep = m;
        else qtm_mesh_free(m);
    }
    long rss_after = maxrss_kib();
    double wmin = wt[0];
    for (int r = 1; r < repeat; r++) wmin = wt[r] < wmin ? wt[r] : wmin;
    qsort(wt, (size_t)repeat, sizeof *wt, cmp_double);
    qsort(ct, (size_t)repeat, sizeof *ct, cmp_double);
    qsort(ut, (size_t)repeat, sizeof *ut, cmp_double);
    qsort(stt, (size_t)repeat, sizeof *stt, cmp_double);
    double wmed = wt[repeat / 2], cmed = ct[repeat / 2], umed = ut[repeat / 2], smed = stt[repeat / 2];

    qtm_quality q;
    int have_q = qtm_mesh_quality(ctx, keep, &q) == QTM_OK;
    qtm_mesh_free(keep);
    qtm_input_free(in);
    qtm_context_free(ctx);

    double tps = wmed > 0 ? (double)ntri / wmed : 0.0;
    double bpt_peak = ntri ? (double)rss_after * 1024.0 / (double)ntri : 0.0;
    double bpt_gen = ntri ? (double)(rss_after - rss_before) * 1024.0 / (double)ntri : 0.0;
    if (json) {
        printf("{\"input_points\": %zu, \"input_segments\": %zu, \"guarantee\": \"%s\", "
               "\"coarsen\": %d, \"vertices\": %zu, "
               "\"triangles\": %zu, \"triangles_per_point\": %.4f, \"repeat\": %d, "
               "\"gen_wall_s_median\": %.6f, \"gen_wall_s_min\": %.6f, "
               "\"gen_cpu_s_median\": %.6f, \"gen_user_s_median\": %.6f, \"gen_sys_s_median\": %.6f, "
               "\"triangles_per_s\": %.1f, "
               "\"ns_per_triangle\": %.3f, \"maxrss_kib\": %ld, \"maxrss_growth_kib\": %ld, "
               "\"bytes_per_triangle_peak\": %.2f, \"bytes_per_triangle_gen\": %.2f",
               n, nseg, guar, coarsen, nv, ntri, (double)ntri / (double)n, repeat, wmed, wmin, cmed, umed, smed, tps,
               ntri ? 1e9 * wmed / (double)ntri : 0.0, rss_after, rss_after - rss_before,
               bpt_peak, bpt_gen);
        if (have_q)
            printf(", \"min_angle_deg\": %.6f, \"max_angle_deg\": %.6f, \"max_aspect\": %.6f, "
                   "\"num_obtuse\": %zu, \"num_degenerate\": %zu",
                   q.min_angle_deg, q.max_angle_deg, q.max_aspect, q.num_obtuse,
                   q.num_degenerate);
        printf("}\n");
    } else {
        printf("input points        %zu\n", n);
        printf("guarantee           %s%s\n", guar, coarsen ? " (coarsened)" : "");
        printf("vertices            %zu\n", nv);
        printf("triangles           %zu (%.2f per input point)\n", ntri,
               (double)ntri / (double)n);
        printf("generate wall       %.4f s median of %d (min %.4f s), cpu %.4f s (user %.4f, sys %.4f)\n",
               wmed, repeat, wmin, cmed, umed, smed);
        printf("triangles/second    %.3g\n", tps);
        printf("time per triangle   %.2f ns\n", ntri ? 1e9 * wmed / (double)ntri : 0.0);
        printf("peak RSS            %.1f MiB (growth during generate %.1f MiB)\n",
               (double)rss_after / 1024.0, (double)(rss_after - rss_before) / 1024.0);
        printf("bytes per triangle  %.1f (peak RSS), %.1f (growth)\n", bpt_peak, bpt_gen);
        if (have_q)
            printf("quality             min angle %.3f, max angle %.3f, max aspect %.4f, "
                   "%zu obtuse, %zu degenerate\n",
                   q.min_angle_deg, q.max_angle_deg, q.max_aspect, q.num_obtuse,
                   q.num_degenerate);
    }
    return 0;
}
