/* size_points: writes the seeded point sets of the tests (tests/support/point_sets.c,
 * the generators hard_inputs.c uses) as Triangle .node files, so bench/size_tables.sh
 * measures mesh size on exactly the inputs the tests mesh.
 *
 *   size_points uniform  N SEED        OUT.node
 *   size_points clusters N K SEED      OUT.node   (widths 1e-1 .. 1e-6)
 *   size_points circle   N             OUT.node
 *   size_points grid     SIDE          OUT.node   (SIDE x SIDE integer grid)
 *   size_points neardup  N EPS SEED    OUT.node   (pairs EPS apart)
 *   size_points graded   N ALPHA       OUT.node   ((0, k alpha), (1, k alpha))
 *
 * Coordinates are printed with %.17g so they read back to the same doubles.
 * MIT licence, see LICENSE. */
#include "point_sets.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(void)
{
    fputs("usage: size_points uniform N SEED | clusters N K SEED | circle N | grid SIDE |\n"
          "                   neardup N EPS SEED | graded N ALPHA   OUT.node\n",
          stderr);
    exit(2);
}

static size_t num(const char *s)
{
    char *end;
    double v = strtod(s, &end); /* accepts 5e3 */
    if (*end || v < 1 || v > 1e9)
        usage();
    return (size_t)v;
}

static double real(const char *s)
{
    char *end;
    double v = strtod(s, &end);
    if (*end)
        usage();
    return v;
}

int main(int argc, char **argv)
{
    if (argc < 3)
        usage();
    const char *kind = argv[1], *out = argv[argc - 1];
    int na = argc - 3; /* arguments between KIND and OUT */
    size_t n = 0;
    double *p = NULL;
    if (!strcmp(kind, "uniform") && na == 2) {
        n = num(argv[2]);
        p = tps_make_uniform(n, (uint64_t)num(argv[3]));
    }
    else if (!strcmp(kind, "clusters") && na == 3) {
        n = num(argv[2]);
        p = tps_make_clusters(n, (int)num(argv[3]), (uint64_t)num(argv[4]));
    }
    else if (!strcmp(kind, "circle") && na == 1) {
        n = num(argv[2]);
        p = tps_make_circle(n);
    }
    else if (!strcmp(kind, "grid") && na == 1)
        p = tps_make_grid(num(argv[2]), &n);
    else if (!strcmp(kind, "neardup") && na == 3) {
        n = num(argv[2]);
        p = tps_make_near_duplicates(n, real(argv[3]), (uint64_t)num(argv[4]));
    }
    else if (!strcmp(kind, "graded") && na == 2) {
        n = num(argv[2]);
        p = tps_make_graded_pairs(n, real(argv[3]));
    }
    else
        usage();
    if (!p) {
        fputs("size_points: out of memory\n", stderr);
        return 1;
    }
    FILE *f = fopen(out, "w");
    if (!f) {
        perror(out);
        return 1;
    }
    fprintf(f, "# %s", kind);
    for (int i = 2; i < argc - 1; i++)
        fprintf(f, " %s", argv[i]);
    fprintf(f, " (qtmesh bench/size_points, tests/support/point_sets.c)\n%zu 2 0 0\n", n);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "%zu %.17g %.17g\n", i + 1, p[2 * i], p[2 * i + 1]);
    free(p);
    if (ferror(f) || fclose(f) != 0) {
        fprintf(stderr, "size_points: write error on %s\n", out);
        return 1;
    }
    return 0;
}
