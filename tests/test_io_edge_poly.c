/* .edge and .poly output: mesh a .poly domain, write the Triangle pair (which brings
 * BASE.edge along when the mesh has segment edges) and the output .poly, read the
 * .poly back with our reader: same vertices bit-exact, one segment per segment edge,
 * markers kept. */
#include "io/mesh_writer.h"
#include "io/poly_reader.h"
#include "qtmesh.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int main(int argc, char **argv)
{
    if (argc < 2)
        return 2;
    char in_path[4096], dir[] = "/tmp/qtm_edge_poly_XXXXXX";
    snprintf(in_path, sizeof in_path, "%s/square_holes.poly", argv[1]);
    if (!mkdtemp(dir))
        return 2;
    int fail = 0;
    qtm_context *ctx = qtm_context_new();
    qtm_input *in = NULL, *back = NULL;
    qtm_mesh *m = NULL;
    if (qtm_io_read_poly(ctx, in_path, &in) || qtm_generate(ctx, in, NULL, &m)) {
        fprintf(stderr, "FAILED: meshing %s: %s\n", in_path, qtm_context_message(ctx));
        return 1;
    }
    const struct qtm_mesh *mm = m;
    if (mm->nedges == 0) {
        fprintf(stderr, "FAILED: the mesh of a .poly has no segment edges\n");
        fail = 1;
    }
    char base[4200], path[4300];
    snprintf(base, sizeof base, "%s/out", dir);
    if (qtm_io_write_triangle(ctx, m, base)) {
        fprintf(stderr, "FAILED: pair: %s\n", qtm_context_message(ctx));
        fail = 1;
    }
    snprintf(path, sizeof path, "%s.edge", base);
    FILE *f = fopen(path, "r");
    size_t ne = 0;
    int attrs = 0;
    if (!f || fscanf(f, "%zu %d", &ne, &attrs) != 2 || ne != mm->nedges || attrs != 1) {
        fprintf(stderr, "FAILED: %s header (%zu edges, want %zu)\n", path, ne, mm->nedges);
        fail = 1;
    }
    if (f)
        fclose(f);
    snprintf(path, sizeof path, "%s/out.poly", dir);
    if (qtm_io_write_poly(ctx, m, path) || qtm_io_read_poly(ctx, path, &back)) {
        fprintf(stderr, "FAILED: .poly round trip: %s\n", qtm_context_message(ctx));
        fail = 1;
    } else {
        const struct qtm_input *b = back;
        if (b->n != mm->nv || memcmp(b->pts, mm->coords, 2 * mm->nv * sizeof(double)) != 0 || b->nseg != mm->nedges) {
            fprintf(stderr, "FAILED: .poly read back: %zu points %zu segments (want %zu, %zu)\n", b->n, b->nseg, mm->nv,
                    mm->nedges);
            fail = 1;
        }
        for (size_t i = 0; !fail && i < b->nseg; i++)
            if (b->seg[2 * i] != mm->edges[2 * i] || b->seg[2 * i + 1] != mm->edges[2 * i + 1] ||
                (mm->edge_marker && b->seg_marker && b->seg_marker[i] != mm->edge_marker[i])) {
                fprintf(stderr, "FAILED: segment %zu differs\n", i + 1);
                fail = 1;
            }
    }
    printf("%zu segment edges written to .edge and .poly and read back: %s\n", mm->nedges, fail ? "FAILED" : "ok");
    const char *names[] = {"out.node", "out.ele", "out.edge", "out.poly"};
    for (int i = 0; i < 4; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        unlink(path);
    }
    rmdir(dir);
    qtm_mesh_free(m);
    qtm_input_free(in);
    qtm_input_free(back);
    qtm_context_free(ctx);
    return fail;
}
