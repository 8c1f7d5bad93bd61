/* MSH boundary elements through our own writer and reader: the segment edges come back
 * as the same edges with their markers (physical curves), the regions as before, the
 * generated names "boundary M" / "region A" are written, an input's names are written
 * again for the same groups, and a mesh with edges but no regions comes back with no
 * regions (its triangles are in the "domain" group). */
#include "io/mesh_reader.h"
#include "io/mesh_writer.h"
#include "test_check.h"
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const double XY[8] = {0, 0, 1, 0, 1, 1, 0, 1};
static const uint32_t TRI[6] = {0, 1, 2, 0, 2, 3};
static const uint32_t EDG[8] = {0, 1, 1, 2, 2, 3, 3, 0};

static qtm_mesh *square(const int32_t *marks, const double *regs)
{
    qtm_mesh *m = qtm__mesh_new(2, 3, 4, 2);
    m->nv = 4;
    m->ne = 2;
    memcpy(m->coords, XY, sizeof XY);
    memcpy(m->elems, TRI, sizeof TRI);
    m->nedges = 4;
    m->edges = malloc(sizeof EDG);
    memcpy(m->edges, EDG, sizeof EDG);
    m->edge_marker = malloc(4 * sizeof(int32_t));
    memcpy(m->edge_marker, marks, 4 * sizeof(int32_t));
    if (regs) {
        m->elem_attr = malloc(2 * sizeof(double));
        memcpy(m->elem_attr, regs, 2 * sizeof(double));
    }
    return m;
}

/* The marker read back for edge (a, b), or INT32_MIN when it is not there. */
static int32_t marker_of(const qtm_mesh *r, uint32_t a, uint32_t b)
{
    for (size_t i = 0; i < r->nedges; i++)
        if ((r->edges[2 * i] == a && r->edges[2 * i + 1] == b) ||
            (r->edges[2 * i] == b && r->edges[2 * i + 1] == a))
            return r->edge_marker[i];
    return INT32_MIN;
}

static int file_has(const char *path, const char *s)
{
    FILE *f = fopen(path, "rb");
    static char buf[1 << 16];
    size_t n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
    if (f)
        fclose(f);
    buf[n] = '\0';
    return strstr(buf, s) != NULL;
}

int main(void)
{
    char dir[] = "/tmp/qtm_mshb_XXXXXX", path[256];
    if (!mkdtemp(dir))
        return 3;
    snprintf(path, sizeof path, "%s/b.msh", dir);
    qtm_context *ctx = qtm_context_new();
    /* positive markers and regions: tags kept */
    const int32_t marks[4] = {3, 3, 8, 5};
    const double regs[2] = {2, 6};
    qtm_mesh *m = square(marks, regs), *r = NULL;
    CHECK(qtm_io_write_msh(ctx, m, path) == QTM_OK, "write: %s", qtm_context_message(ctx));
    CHECK(qtm_io_read_mesh(ctx, path, &r) == QTM_OK, "read: %s", qtm_context_message(ctx));
    CHECK(r && r->nv == 4 && r->ne == 2 && memcmp(r->coords, XY, sizeof XY) == 0, "mesh back");
    CHECK(r && r->elem_attr && r->elem_attr[0] == 2 && r->elem_attr[1] == 6, "regions back");
    CHECK(r && r->nedges == 4, "%zu edges back", r ? r->nedges : 0);
    for (int i = 0; r && i < 4; i++)
        CHECK(marker_of(r, EDG[2 * i], EDG[2 * i + 1]) == marks[i], "edge %d marker %d", i,
              (int)marker_of(r, EDG[2 * i], EDG[2 * i + 1]));
    CHECK(file_has(path, "1 3 \"boundary 3\"\n1 5 \"boundary 5\"\n1 8 \"boundary 8\"\n"
                         "2 2 \"region 2\"\n2 6 \"region 6\"\n"), "generated names");
    CHECK(file_has(path, "$Entities\n0 3 2 0\n"), "3 curves, 2 surfaces");
    CHECK(file_has(path, "$Elements\n5 6 1 6\n"), "5 blocks, 2 triangles + 4 lines");
    /* the names read back are written again, for the same groups */
    char *names = r ? malloc(r->nnames * 64 + 1) : NULL;
    size_t len = 0;
    for (size_t i = 0; r && i < r->nnames; i++)
        len += (size_t)sprintf(names + len, "%d %d %s;", r->names[i].dim, (int)r->names[i].tag,
                               r->names[i].name);
    CHECK(names && strcmp(names, "1 3 boundary 3;1 5 boundary 5;1 8 boundary 8;2 2 region 2;"
                                 "2 6 region 6;") == 0, "names read: %s", names ? names : "");
    free(names);
    if (r && r->nnames == 5) {
        free(r->names[2].name);
        r->names[2].name = strdup("outlet");
        free(r->names[4].name);
        r->names[4].name = strdup("solid part");
    }
    CHECK(r && qtm_io_write_msh(ctx, r, path) == QTM_OK, "write again");
    CHECK(file_has(path, "1 8 \"outlet\"\n") && file_has(path, "2 6 \"solid part\"\n") &&
          file_has(path, "1 3 \"boundary 3\"\n"), "input names written again");
    qtm_mesh_free(r);
    qtm_mesh_free(m);
    /* markers with 0 and no regions: tags renumbered, triangles in "domain", which reads
     * back as no regions */
    const int32_t marks0[4] = {0, 0, 4, -1};
    m = square(marks0, NULL);
    r = NULL;
    CHECK(qtm_io_write_msh(ctx, m, path) == QTM_OK, "write 2");
    CHECK(file_has(path, "1 1 \"boundary -1\"\n1 2 \"boundary 0\"\n1 3 \"boundary 4\"\n"
                         "2 1 \"domain\"\n"), "renumbered names");
    CHECK(qtm_io_read_mesh(ctx, path, &r) == QTM_OK, "read 2: %s", qtm_context_message(ctx));
    CHECK(r && !r->elem_attr, "no regions from the domain group");
    CHECK(r && r->nedges == 4 && marker_of(r, 0, 1) == 2 && marker_of(r, 2, 3) == 3 &&
          marker_of(r, 3, 0) == 1, "renumbered markers");
    qtm_mesh_free(r);
    qtm_mesh_free(m);
    qtm_context_free(ctx);
    unlink(path);
    rmdir(dir);
    if (failures)
        fprintf(stderr, "test_io_msh_boundary: %d failures\n", failures);
    else
        printf("test_io_msh_boundary: segment edges, markers, regions and names round trip "
               "through .msh\n");
    return failures != 0;
}
