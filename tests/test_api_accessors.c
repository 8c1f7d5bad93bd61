/* The public accessors and file I/O (qtmesh.h, qtmesh_io.h only): a square with a
 * square hole and two regions split by an interior segment, region attributes 1.5 and
 * 3e9, two vertex attributes per point and one point marker. Measures: attributes exact
 * per triangle, markers by Triangle's rules, vertex attributes carried and
 * interpolated, the neighbour table symmetric and consistent with the boundary, NULL
 * arguments refused, and round trips through .ele, .neigh, .edge and .poly files. */
#include "qtmesh.h"
#include "qtmesh_io.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_check.h"

#define NPTS 10
/* outer 4 x 2 box, interior segment x = 2 (marker 5), hole [2.5, 3.5] x [0.5, 1.5] */
static const double PTS[2 * NPTS] = {0, 0, 2, 0, 4, 0, 4, 2, 2, 2, 0, 2, 2.5, 0.5, 3.5, 0.5, 3.5, 1.5, 2.5, 1.5};
static const uint32_t SEG[] = {0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 0, 1, 4, 6, 7, 7, 8, 8, 9, 9, 6};
static const int32_t SEGM[] = {0, 0, 0, 0, 0, 0, 5, 0, 0, 0, 0};
#define NSEG 11
#define AREA 7.0

static double f0(const double *p) { return p[0]; }
static double f1(const double *p) { return 10 * p[1] + 1; }

static qtm_input *make_input(qtm_context *ctx)
{
    qtm_input *in = NULL;
    EXPECT(qtm_input_new(ctx, 2, &in) == QTM_OK);
    EXPECT(qtm_input_add_points(ctx, in, NPTS, PTS) == QTM_OK);
    EXPECT(qtm_input_add_segments(ctx, in, NSEG, SEG, SEGM) == QTM_OK);
    double hole[2] = {3, 1}, reg[4] = {1, 1, 3, 0.25}, attr[2] = {1.5, 3e9};
    EXPECT(qtm_input_add_holes(ctx, in, 1, hole) == QTM_OK);
    EXPECT(qtm_input_add_regions(ctx, in, 2, reg, attr, NULL) == QTM_OK);
    double va[2 * NPTS];
    int32_t mk[NPTS] = {9};
    for (int i = 0; i < NPTS; i++) {
        va[2 * i] = f0(PTS + 2 * i);
        va[2 * i + 1] = f1(PTS + 2 * i);
    }
    EXPECT(qtm_input_set_point_attributes(ctx, in, 2, va) == QTM_OK);
    EXPECT(qtm_input_set_point_markers(ctx, in, mk) == QTM_OK);
    return in;
}

static int on_segment(const double *p, const double *a, const double *b)
{
    double cr = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    double t = ((p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1])) /
               ((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]));
    return fabs(cr) <= 1e-12 && t >= 0 && t <= 1;
}

static void test_null(qtm_context *ctx)
{
    int64_t buf[3];
    double d = 0;
    int32_t k = 0;
    EXPECT(qtm_mesh_element_attributes(NULL) == NULL && qtm_mesh_vertex_markers(NULL) == NULL);
    EXPECT(qtm_mesh_num_vertex_attributes(NULL) == 0 && qtm_mesh_vertex_attributes(NULL) == NULL);
    EXPECT(qtm_mesh_num_segment_edges(NULL) == 0 && qtm_mesh_segment_edges(NULL) == NULL &&
           qtm_mesh_segment_edge_markers(NULL) == NULL);
    EXPECT(qtm_mesh_num_vertices(NULL) == 0 && qtm_mesh_vertices(NULL) == NULL && qtm_mesh_elements(NULL) == NULL &&
           qtm_mesh_num_elements(NULL) == 0 && qtm_mesh_input_map(NULL) == NULL);
    EXPECT(qtm_mesh_neighbors(ctx, NULL, buf) == QTM_ERR_USAGE);
    EXPECT(qtm_mesh_neighbors(NULL, NULL, NULL) == QTM_ERR_USAGE);
    EXPECT(qtm_input_set_point_attributes(ctx, NULL, 1, &d) == QTM_ERR_USAGE);
    EXPECT(qtm_input_set_point_markers(ctx, NULL, &k) == QTM_ERR_USAGE);
    qtm_input *in = NULL;
    EXPECT(qtm_input_new(ctx, 2, &in) == QTM_OK);
    EXPECT(qtm_input_add_points(ctx, in, 1, PTS) == QTM_OK);
    EXPECT(qtm_input_set_point_attributes(ctx, in, 2, NULL) == QTM_ERR_USAGE);
    EXPECT(qtm_input_set_point_markers(ctx, in, NULL) == QTM_ERR_USAGE);
    EXPECT(qtm_input_set_point_attributes(ctx, in, 0, NULL) == QTM_OK); /* k = 0: none */
    qtm_input_free(in);
    in = (qtm_input *)&d; /* must be reset to NULL */
    EXPECT(qtm_read_input(ctx, NULL, &in) == QTM_ERR_USAGE && in == NULL);
    EXPECT(qtm_read_input(ctx, "x.node", NULL) == QTM_ERR_USAGE);
    EXPECT(qtm_read_input(ctx, "x.unknown", &in) == QTM_ERR_USAGE && in == NULL);
    qtm_mesh *m = NULL;
    EXPECT(qtm_read_mesh(ctx, NULL, &m) == QTM_ERR_USAGE && m == NULL);
    EXPECT(qtm_read_mesh(ctx, "x.ele", NULL) == QTM_ERR_USAGE);
    EXPECT(qtm_read_mesh(ctx, "/nonexistent/x.ele", &m) == QTM_ERR_IO && m == NULL);
    EXPECT(qtm_write_mesh(ctx, NULL, "x.ele") == QTM_ERR_USAGE);
    EXPECT(qtm_path_has_extension(NULL, ".ele") == 0 && qtm_path_has_extension("A.ELE", ".ele") == 1);
}

/* Neighbour table: symmetric, across a shared edge, -1 exactly on the segment edges
 * of the boundary. Returns the number of boundary edges. */
static size_t check_neighbors(qtm_context *ctx, const qtm_mesh *m, int64_t *nb)
{
    size_t ne = qtm_mesh_num_elements(m), nbnd = 0;
    const uint32_t *T = qtm_mesh_elements(m), *E = qtm_mesh_segment_edges(m);
    size_t nE = qtm_mesh_num_segment_edges(m), bad = 0, notseg = 0;
    EXPECT(qtm_mesh_neighbors(ctx, m, nb) == QTM_OK);
    for (size_t t = 0; t < ne; t++)
        for (int i = 0; i < 3; i++) {
            uint32_t a = T[3 * t + (size_t)(i + 1) % 3], b = T[3 * t + (size_t)(i + 2) % 3];
            int64_t u = nb[3 * t + (size_t)i];
            if (u < 0) {
                nbnd++;
                int found = 0;
                for (size_t e = 0; e < nE && !found; e++)
                    found = (E[2 * e] == a && E[2 * e + 1] == b) || (E[2 * e] == b && E[2 * e + 1] == a);
                notseg += !found;
                continue;
            }
            /* u holds a and b, and its slot opposite its third corner names t */
            int ok = 0;
            for (int j = 0; j < 3; j++) {
                uint32_t c = T[3 * (size_t)u + (size_t)(j + 1) % 3], d = T[3 * (size_t)u + (size_t)(j + 2) % 3];
                if (c == b && d == a && nb[3 * (size_t)u + (size_t)j] == (int64_t)t)
                    ok = 1;
            }
            bad += !ok;
        }
    EXPECT(bad == 0);
    EXPECT(notseg == 0);
    return nbnd;
}

static void check_mesh(qtm_context *ctx, const qtm_mesh *m, size_t n_input)
{
    size_t nv = qtm_mesh_num_vertices(m), ne = qtm_mesh_num_elements(m);
    const double *X = qtm_mesh_vertices(m), *ea = qtm_mesh_element_attributes(m);
    const uint32_t *T = qtm_mesh_elements(m);
    /* region attributes exact: 1.5 left of x = 2, 3e9 right of it */
    EXPECT(ea != NULL);
    size_t badattr = 0;
    double area = 0;
    for (size_t t = 0; ea && t < ne; t++) {
        const double *a = X + 2 * T[3 * t], *b = X + 2 * T[3 * t + 1], *c = X + 2 * T[3 * t + 2];
        double cx = (a[0] + b[0] + c[0]) / 3;
        badattr += ea[t] != (cx < 2 ? 1.5 : 3e9);
        area += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    }
    EXPECT(badattr == 0);
    EXPECT(fabs(area - AREA) < 1e-12);
    /* segment edges: on an input segment each; markers 1 on the boundary, 5 inside */
    size_t nE = qtm_mesh_num_segment_edges(m), badseg = 0, n5 = 0;
    const uint32_t *E = qtm_mesh_segment_edges(m);
    const int32_t *em = qtm_mesh_segment_edge_markers(m), *vm = qtm_mesh_vertex_markers(m);
    EXPECT(nE > NSEG && E && em && vm);
    if (!E || !em || !vm)
        return;
    for (size_t e = 0; e < nE; e++) {
        const double *a = X + 2 * E[2 * e], *b = X + 2 * E[2 * e + 1];
        int s = -1;
        for (int k = 0; k < NSEG && s < 0; k++)
            if (on_segment(a, PTS + 2 * SEG[2 * k], PTS + 2 * SEG[2 * k + 1]) &&
                on_segment(b, PTS + 2 * SEG[2 * k], PTS + 2 * SEG[2 * k + 1]))
                s = k;
        badseg += s < 0 || em[e] != (SEGM[s] ? SEGM[s] : 1);
        n5 += em[e] == 5;
    }
    EXPECT(badseg == 0);
    int64_t *nb = malloc(3 * ne * sizeof *nb);
    size_t nbnd = check_neighbors(ctx, m, nb);
    EXPECT(nbnd == nE - n5); /* the boundary is every segment edge but the interior ones */
    /* vertex markers: the input's 9 kept; boundary 1 (0 became 1); on the interior
     * segment (not its ends) 5; elsewhere 0 */
    size_t badmk = 0;
    for (size_t v = 0; v < nv; v++) {
        const double *p = X + 2 * v;
        int bnd = p[0] == 0 || p[0] == 4 || p[1] == 0 || p[1] == 2 ||
                  (p[0] >= 2.5 && p[0] <= 3.5 && p[1] >= 0.5 && p[1] <= 1.5);
        int32_t want = v == 0 ? 9 : bnd ? 1 : p[0] == 2 ? 5 : 0;
        badmk += vm[v] != want;
    }
    EXPECT(badmk == 0);
    EXPECT(qtm_mesh_num_input_vertices(m) == n_input);
    /* vertex attributes: input ones exact, on segments the linear interpolation (f0, f1
     * are linear), all within the input's range (the harmonic rule inside) */
    {
        EXPECT(qtm_mesh_num_vertex_attributes(m) == 2);
        const double *va = qtm_mesh_vertex_attributes(m);
        EXPECT(va != NULL);
        size_t badin = 0, badseg2 = 0, badrange = 0;
        int *onseg = calloc(nv, sizeof *onseg);
        for (size_t e = 0; e < nE; e++)
            onseg[E[2 * e]] = onseg[E[2 * e + 1]] = 1;
        for (size_t v = 0; va && v < nv; v++) {
            double g0 = f0(X + 2 * v), g1 = f1(X + 2 * v);
            if (v < NPTS)
                badin += va[2 * v] != g0 || va[2 * v + 1] != g1;
            else if (onseg[v])
                badseg2 += fabs(va[2 * v] - g0) > 1e-12 || fabs(va[2 * v + 1] - g1) > 1e-11;
            badrange += !(va[2 * v] >= 0 && va[2 * v] <= 4 && va[2 * v + 1] >= 1 && va[2 * v + 1] <= 21);
        }
        /* the rest: the mean of their neighbours, one count per triangle at the edge */
        size_t ne2 = qtm_mesh_num_elements(m), badmean = 0, ninner = 0;
        double *sum = calloc(2 * nv, sizeof *sum), *cnt = calloc(nv, sizeof *cnt);
        for (size_t t = 0; va && t < ne2; t++)
            for (int i = 0; i < 3; i++) {
                uint32_t v = T[3 * t + (size_t)i];
                for (int j = 1; j <= 2; j++) {
                    uint32_t w = T[3 * t + (size_t)(i + j) % 3];
                    sum[2 * v] += va[2 * w];
                    sum[2 * v + 1] += va[2 * w + 1];
                    cnt[v] += 1;
                }
            }
        for (size_t v = n_input; va && v < nv; v++)
            if (!onseg[v]) {
                ninner++;
                badmean += fabs(sum[2 * v] / cnt[v] - va[2 * v]) > 1e-9 * 4 ||
                           fabs(sum[2 * v + 1] / cnt[v] - va[2 * v + 1]) > 1e-9 * 20;
            }
        free(sum);
        free(cnt);
        free(onseg);
        EXPECT(n_input > NPTS || ninner > 0); /* the first mesh has inner Steiner vertices */
        EXPECT(badmean == 0);
        EXPECT(badin == 0);
        EXPECT(badseg2 == 0);
        EXPECT(badrange == 0);
    }
    free(nb);
}

/* .ele/.node, .neigh and .edge files through the public I/O. */
static void test_files(qtm_context *ctx, const qtm_mesh *m, const char *dir)
{
    char path[600];
    size_t nv = qtm_mesh_num_vertices(m), ne = qtm_mesh_num_elements(m);
    snprintf(path, sizeof path, "%s/m.neigh", dir);
    EXPECT(qtm_write_mesh(ctx, m, path) == QTM_OK);
    /* the .neigh file is the table, 1-based */
    int64_t *nb = malloc(3 * ne * sizeof *nb);
    EXPECT(qtm_mesh_neighbors(ctx, m, nb) == QTM_OK);
    FILE *f = fopen(path, "r");
    size_t n = 0, k = 0, bad = 0;
    EXPECT(f && fscanf(f, "%zu %zu", &n, &k) == 2 && n == ne && k == 3);
    for (size_t t = 0; f && t < ne; t++) {
        long long id, a[3];
        if (fscanf(f, "%lld %lld %lld %lld", &id, &a[0], &a[1], &a[2]) != 4 || id != (long long)t + 1) {
            bad++;
            break;
        }
        for (int i = 0; i < 3; i++)
            bad += a[i] != (nb[3 * t + (size_t)i] < 0 ? -1 : nb[3 * t + (size_t)i] + 1);
    }
    EXPECT(bad == 0);
    if (f)
        fclose(f);
    free(nb);
    /* the pair it came with reads back: attributes and markers bit-exact */
    snprintf(path, sizeof path, "%s/m.ele", dir);
    qtm_mesh *r = NULL;
    EXPECT(qtm_read_mesh(ctx, path, &r) == QTM_OK);
    if (r) {
        EXPECT(qtm_mesh_num_vertices(r) == nv && qtm_mesh_num_elements(r) == ne);
        EXPECT(memcmp(qtm_mesh_vertices(r), qtm_mesh_vertices(m), 2 * nv * sizeof(double)) == 0);
        EXPECT(qtm_mesh_element_attributes(r) &&
               memcmp(qtm_mesh_element_attributes(r), qtm_mesh_element_attributes(m), ne * sizeof(double)) == 0);
        EXPECT(qtm_mesh_vertex_markers(r) &&
               memcmp(qtm_mesh_vertex_markers(r), qtm_mesh_vertex_markers(m), nv * sizeof(int32_t)) == 0);
        EXPECT(qtm_mesh_num_vertex_attributes(r) == 2 && qtm_mesh_vertex_attributes(r) &&
               memcmp(qtm_mesh_vertex_attributes(r), qtm_mesh_vertex_attributes(m), 2 * nv * sizeof(double)) == 0);
    }
    qtm_mesh_free(r);
    /* .msh: the physical tags are ranks (1.5 is no tag), the names carry the values */
    snprintf(path, sizeof path, "%s/m.msh", dir);
    r = NULL;
    EXPECT(qtm_write_mesh(ctx, m, path) == QTM_OK && qtm_read_mesh(ctx, path, &r) == QTM_OK);
    if (r) {
        const double *a = qtm_mesh_element_attributes(r);
        size_t n15 = 0, n3e9 = 0, nm15 = 0;
        for (size_t t = 0; a && t < ne; t++) {
            n15 += a[t] == 1.5;
            n3e9 += a[t] == 3e9;
            nm15 += qtm_mesh_element_attributes(m)[t] == 1.5;
        }
        EXPECT(a && n15 == nm15 && n15 + n3e9 == ne);
    }
    qtm_mesh_free(r);
    unlink(path);
    /* -o X.edge: X.edge and the X.node it names, no X.ele */
    snprintf(path, sizeof path, "%s/e.edge", dir);
    EXPECT(qtm_write_mesh(ctx, m, path) == QTM_OK && access(path, F_OK) == 0);
    snprintf(path, sizeof path, "%s/e.node", dir);
    EXPECT(access(path, F_OK) == 0);
    snprintf(path, sizeof path, "%s/e.ele", dir);
    EXPECT(access(path, F_OK) != 0);
    const char *names[] = {"m.node", "m.ele", "m.edge", "m.neigh", "e.edge", "e.node"};
    for (int i = 0; i < 6; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        unlink(path);
    }
}

/* mesh -> .poly -> mesh again: the same domain (area), regions and hole kept. */
static void test_poly_roundtrip(qtm_context *ctx, const qtm_mesh *m, const char *dir)
{
    char path[600];
    snprintf(path, sizeof path, "%s/m.poly", dir);
    EXPECT(qtm_write_mesh(ctx, m, path) == QTM_OK);
    qtm_input *in = NULL;
    qtm_mesh *m2 = NULL;
    EXPECT(qtm_read_input(ctx, path, &in) == QTM_OK);
    if (in) {
        EXPECT(qtm_input_num_holes(in) == 1 && qtm_input_num_regions(in) == 2);
        EXPECT(qtm_generate(ctx, in, NULL, &m2) == QTM_OK);
    }
    if (m2) {
        qtm_quality q;
        EXPECT(qtm_mesh_quality(ctx, m2, &q) == QTM_OK && fabs(q.area - AREA) < 1e-12);
        check_mesh(ctx, m2, qtm_mesh_num_vertices(m)); /* every vertex is an input now */
    } else {
        fprintf(stderr, "re-meshing the .poly: %s\n", qtm_context_message(ctx));
    }
    qtm_mesh_free(m2);
    qtm_input_free(in);
    unlink(path);
}

/* A point set (Triangle's "4 2 2 1"): attributes carried, the hull's boundary edges
 * with marker 1, and the root box's when meshed there. */
static void test_points(qtm_context *ctx)
{
    const double p[8] = {0, 0, 1, 0, 1, 1, 0.25, 0.75};
    const double a[8] = {1.5, -2, 3e9, 4, 0.1, 0.2, 7, 8};
    const int32_t mk[4] = {0, 0, 3, 0};
    /* hull; root box with the aspect, nonobtuse and acute guarantees */
    for (int dom = 0; dom < 4; dom++) {
        qtm_input *in = NULL;
        qtm_mesh *m = NULL;
        EXPECT(qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, 4, p) == QTM_OK);
        EXPECT(qtm_input_set_point_attributes(ctx, in, 2, a) == QTM_OK);
        EXPECT(qtm_input_set_point_markers(ctx, in, mk) == QTM_OK);
        qtm_options opt;
        qtm_options_init(&opt);
        opt.domain = dom ? QTM_DOMAIN_ROOT : QTM_DOMAIN_HULL;
        opt.guarantee = dom == 2 ? QTM_GUARANTEE_NONOBTUSE : dom == 3 ? QTM_GUARANTEE_ACUTE : QTM_GUARANTEE_ASPECT;
        EXPECT(qtm_generate(ctx, in, &opt, &m) == QTM_OK);
        if (!m) {
            qtm_input_free(in);
            continue;
        }
        EXPECT(qtm_mesh_num_vertex_attributes(m) == 2);
        const double *va = qtm_mesh_vertex_attributes(m);
        EXPECT(va && memcmp(va, a, sizeof a) == 0);
        const int32_t *vm = qtm_mesh_vertex_markers(m), *em = qtm_mesh_segment_edge_markers(m);
        size_t nE = qtm_mesh_num_segment_edges(m), ne = qtm_mesh_num_elements(m);
        /* all four are on the hull (boundary: 0 becomes 1); in the root box none is,
         * and its Steiner vertices on the box's sides have 1, the others 0 */
        int32_t b = dom ? 0 : 1;
        EXPECT(vm && vm[0] == b && vm[1] == b && vm[2] == 3 && vm[3] == b);
        if (dom && vm) {
            const double *X = qtm_mesh_vertices(m);
            size_t nv = qtm_mesh_num_vertices(m), bad = 0;
            double lo[2] = {X[0], X[1]}, hi[2] = {X[0], X[1]};
            for (size_t v = 0; v < nv; v++)
                for (int d = 0; d < 2; d++) {
                    lo[d] = fmin(lo[d], X[2 * v + (size_t)d]);
                    hi[d] = fmax(hi[d], X[2 * v + (size_t)d]);
                }
            for (size_t v = 4; v < nv; v++) {
                const double *q = X + 2 * v;
                int side = q[0] == lo[0] || q[0] == hi[0] || q[1] == lo[1] || q[1] == hi[1];
                bad += vm[v] != side;
            }
            EXPECT(bad == 0);
        }
        size_t not1 = 0;
        for (size_t e = 0; em && e < nE; e++)
            not1 += em[e] != 1;
        EXPECT(nE > 0 && not1 == 0);
        int64_t *nb = malloc(3 * ne * sizeof *nb);
        EXPECT(check_neighbors(ctx, m, nb) == nE); /* every boundary edge listed, no other */
        free(nb);
        qtm_mesh_free(m);
        qtm_input_free(in);
    }
}

int main(void)
{
    char dir[] = "/tmp/qtm_api_XXXXXX";
    if (!mkdtemp(dir))
        return 2;
    qtm_context *ctx = qtm_context_new();
    test_null(ctx);
    qtm_input *in = make_input(ctx);
    qtm_mesh *m = NULL;
    EXPECT(qtm_generate(ctx, in, NULL, &m) == QTM_OK);
    if (m) {
        check_mesh(ctx, m, NPTS);
        test_files(ctx, m, dir);
        test_poly_roundtrip(ctx, m, dir);
    } else {
        fprintf(stderr, "generate: %s\n", qtm_context_message(ctx));
    }
    qtm_mesh_free(m);
    qtm_input_free(in);
    test_points(ctx);
    qtm_context_free(ctx);
    rmdir(dir);
    printf("api accessors: %s\n", failures ? "FAILED" : "ok");
    return failures != 0;
}
