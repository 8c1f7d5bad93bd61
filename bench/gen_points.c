/* gen_points: deterministic benchmark inputs for qtmesh, written as Triangle .node
 * (and .poly) files with coordinates printed as %.17g so they round-trip exactly.
 *
 *   gen_points uniform  N SEED          OUT.node   N uniform points in [0,1]^2
 *   gen_points clusters N K SEED        OUT.node   K Gaussian clusters, widths
 *                                                  log-spaced from 1e-1 to 1e-6
 *   gen_points graded   N ALPHA         OUT.node   (0,k*alpha), (1,k*alpha), k=1..N/2
 *   gen_points circle   N               OUT.node   N points on the unit circle
 *   gen_points grid     NX NY           OUT.node   integer grid 0..NX-1 x 0..NY-1
 *   gen_points holes    M               OUT.poly   unit square with a circular hole
 *                                                  (M segments) as a PSLG
 *   gen_points toqhull  IN.node         OUT.txt    qhull input ("2\nN\nx y\n...")
 *
 * The random generator is splitmix64 (fixed, platform independent), so the same
 * arguments give the same bytes on every machine. MIT licence, see LICENSE. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static uint64_t rng_state;

static uint64_t splitmix64(void)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* Uniform in [0,1) with 53 random bits. */
static double urand(void) { return (double)(splitmix64() >> 11) * 0x1.0p-53; }

/* Standard normal (Box-Muller; uses two uniforms per call, keeps no cache so the
 * sequence depends only on the call count). */
static double nrand(void)
{
    double u1 = urand(), u2 = urand();
    if (u1 < 1e-300) u1 = 1e-300;
    return sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
}

static FILE *open_out(const char *path)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        exit(1);
    }
    return f;
}

static void close_out(FILE *f, const char *path)
{
    if (ferror(f) || fclose(f) != 0) {
        fprintf(stderr, "gen_points: write error on %s\n", path);
        exit(1);
    }
}

static void header(FILE *f, long n, const char *what)
{
    fprintf(f, "# %s (qtmesh bench/gen_points)\n", what);
    fprintf(f, "%ld 2 0 0\n", n);
}

static void pt(FILE *f, long i, double x, double y)
{
    fprintf(f, "%ld %.17g %.17g\n", i, x, y);
}

static long parse_long(const char *s)
{
    char *end;
    double v = strtod(s, &end); /* accepts 1e6 */
    if (*end || v < 1 || v > 1e9) {
        fprintf(stderr, "gen_points: bad count '%s'\n", s);
        exit(2);
    }
    return (long)v;
}

static int gen_toqhull(const char *in, const char *out)
{
    FILE *f = fopen(in, "r");
    if (!f) {
        perror(in);
        return 1;
    }
    char line[4096];
    long n = -1, got = 0;
    double *xy = NULL;
    while (fgets(line, sizeof line, f)) {
        char *h = strchr(line, '#');
        if (h) *h = 0;
        char *p = line;
        while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n') p++;
        if (!*p) continue;
        if (n < 0) {
            n = strtol(p, NULL, 10);
            if (n <= 0) {
                fprintf(stderr, "toqhull: bad header in %s\n", in);
                return 1;
            }
            xy = malloc((size_t)n * 2 * sizeof *xy);
            if (!xy) return 1;
            continue;
        }
        if (got >= n) break; /* .poly: segments follow */
        char *e;
        strtol(p, &e, 10);
        double x = strtod(e, &e);
        double y = strtod(e, &e);
        xy[2 * got] = x;
        xy[2 * got + 1] = y;
        got++;
    }
    fclose(f);
    if (got != n) {
        fprintf(stderr, "toqhull: %s has %ld of %ld points\n", in, got, n);
        return 1;
    }
    FILE *o = open_out(out);
    fprintf(o, "2\n%ld\n", n);
    for (long i = 0; i < n; i++) fprintf(o, "%.17g %.17g\n", xy[2 * i], xy[2 * i + 1]);
    close_out(o, out);
    free(xy);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: see the comment at the top of bench/gen_points.c\n");
        return 2;
    }
    const char *kind = argv[1];
    const char *out = argv[argc - 1];
    if (!strcmp(kind, "uniform") && argc == 5) {
        long n = parse_long(argv[2]);
        rng_state = strtoull(argv[3], NULL, 10);
        FILE *f = open_out(out);
        header(f, n, "uniform random points in the unit square");
        for (long i = 1; i <= n; i++) {
            double x = urand(), y = urand();
            pt(f, i, x, y);
        }
        close_out(f, out);
    } else if (!strcmp(kind, "clusters") && argc == 6) {
        long n = parse_long(argv[2]);
        long k = parse_long(argv[3]);
        rng_state = strtoull(argv[4], NULL, 10);
        double *cx = malloc((size_t)k * sizeof *cx), *cy = malloc((size_t)k * sizeof *cy);
        double *w = malloc((size_t)k * sizeof *w);
        if (!cx || !cy || !w) return 1;
        for (long c = 0; c < k; c++) {
            cx[c] = 0.1 + 0.8 * urand();
            cy[c] = 0.1 + 0.8 * urand();
            /* widths 1e-1 ... 1e-6, log-spaced */
            w[c] = k > 1 ? pow(10.0, -1.0 - 5.0 * (double)c / (double)(k - 1)) : 1e-1;
        }
        FILE *f = open_out(out);
        header(f, n, "Gaussian clusters, widths 1e-1 .. 1e-6");
        for (long i = 0; i < n; i++) {
            long c = i % k;
            double x = cx[c] + w[c] * nrand();
            double y = cy[c] + w[c] * nrand();
            pt(f, i + 1, x, y);
        }
        close_out(f, out);
        free(cx);
        free(cy);
        free(w);
    } else if (!strcmp(kind, "graded") && argc == 5) {
        long n = parse_long(argv[2]);
        double alpha = strtod(argv[3], NULL);
        FILE *f = open_out(out);
        header(f, n / 2 * 2, "Corollary 2 graded pairs (0,k*alpha), (1,k*alpha)");
        long i = 1;
        for (long k = 1; k <= n / 2; k++) pt(f, i++, 0.0, (double)k * alpha);
        for (long k = 1; k <= n / 2; k++) pt(f, i++, 1.0, (double)k * alpha);
        close_out(f, out);
    } else if (!strcmp(kind, "circle") && argc == 4) {
        long n = parse_long(argv[2]);
        FILE *f = open_out(out);
        header(f, n, "points on the unit circle");
        for (long i = 0; i < n; i++) {
            double t = 2.0 * M_PI * (double)i / (double)n;
            pt(f, i + 1, cos(t), sin(t));
        }
        close_out(f, out);
    } else if (!strcmp(kind, "grid") && argc == 5) {
        long nx = parse_long(argv[2]), ny = parse_long(argv[3]);
        FILE *f = open_out(out);
        header(f, nx * ny, "integer grid");
        long i = 1;
        for (long y = 0; y < ny; y++)
            for (long x = 0; x < nx; x++) pt(f, i++, (double)x, (double)y);
        close_out(f, out);
    } else if (!strcmp(kind, "holes") && argc == 4) {
        long m = parse_long(argv[2]);
        FILE *f = open_out(out);
        fprintf(f, "# unit square with a circular hole of %ld segments (qtmesh bench)\n", m);
        fprintf(f, "%ld 2 0 1\n", 4 + m);
        fprintf(f, "1 0 0 1\n2 1 0 1\n3 1 1 1\n4 0 1 1\n");
        for (long i = 0; i < m; i++) {
            double t = 2.0 * M_PI * (double)i / (double)m;
            fprintf(f, "%ld %.17g %.17g 2\n", 5 + i, 0.5 + 0.25 * cos(t), 0.5 + 0.25 * sin(t));
        }
        fprintf(f, "%ld 1\n", 4 + m);
        fprintf(f, "1 1 2 1\n2 2 3 1\n3 3 4 1\n4 4 1 1\n");
        for (long i = 0; i < m; i++)
            fprintf(f, "%ld %ld %ld 2\n", 5 + i, 5 + i, 5 + (i + 1) % m);
        fprintf(f, "1\n1 0.5 0.5\n");
        close_out(f, out);
    } else if (!strcmp(kind, "toqhull") && argc == 4) {
        return gen_toqhull(argv[2], out);
    } else {
        fprintf(stderr, "gen_points: bad arguments (see bench/gen_points.c)\n");
        return 2;
    }
    return 0;
}
