/* The public checker (qtmesh_check.h) through the public headers only, as a user calls
 * it: meshes made by qtm_generate are valid and meet their bounds; hand-written files
 * (read with qtm_read_mesh) with an inverted triangle, a missing input point or a
 * missing segment are reported with the right counts and first offenders; NULL
 * arguments and an uninitialised report give QTM_ERR_USAGE. Built without the private
 * include directory and linked to the shared library (tests/CMakeLists.txt), so a
 * private header or an unexported function fails the build. */
#include "qtmesh.h"
#include "qtmesh_check.h"
#include "qtmesh_io.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* its own EXPECT: this test sees only include/ (tests/support/test_check.h has the shared one) */
static int failures;
#define EXPECT(cond)                                                                     \
    do {                                                                                 \
        if (!(cond)) {                                                                   \
            fprintf(stderr, "%s:%d: expected %s\n", __FILE__, __LINE__, #cond);          \
            failures++;                                                                  \
        }                                                                                \
    } while (0)

static char dir[64];
static char made[16][128]; /* files written, removed at the end */
static int nmade;

/* Writes text to dir/name; returns its path. */
static const char *put(const char *name, const char *text)
{
    if (nmade == 16)
        exit(3);
    char *path = made[nmade++];
    snprintf(path, sizeof made[0], "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    if (!f || fputs(text, f) < 0 || fclose(f) != 0) {
        fprintf(stderr, "cannot write %s\n", path);
        exit(3);
    }
    return path;
}

/* The unit square's corners as a 1-based BASE.node and BASE.ele with the triangles
 * given, read back with qtm_read_mesh (the public API has no mesh from arrays). */
static qtm_mesh *square_mesh(qtm_context *ctx, const char *base, const char *ele)
{
    char name[64];
    snprintf(name, sizeof name, "%s.node", base);
    put(name, "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n");
    snprintf(name, sizeof name, "%s.ele", base);
    const char *path = put(name, ele);
    qtm_mesh *m = NULL;
    if (qtm_read_mesh(ctx, path, &m) != QTM_OK) {
        fprintf(stderr, "read %s: %s\n", path, qtm_context_message(ctx));
        exit(3);
    }
    return m;
}

static qtm_input *points(qtm_context *ctx, size_t n, const double *xy)
{
    qtm_input *in = NULL;
    if (qtm_input_new(ctx, 2, &in) != QTM_OK || qtm_input_add_points(ctx, in, n, xy) != QTM_OK)
        exit(3);
    return in;
}

/* No defect counted, every first offender -1. */
static int clean(const qtm_check_report *r)
{
    return r->num_bad_elements == 0 && r->num_nonfinite == 0 && r->num_duplicate_vertices == 0 &&
           r->num_inverted == 0 && r->num_zero_area == 0 && r->num_nonmanifold_edges == 0 &&
           r->num_folded_edges == 0 && r->num_hanging == 0 && r->num_boundary_crossings == 0 &&
           r->num_winding_bad == 0 && r->num_missing_input == 0 && r->num_missing_segments == 0 &&
           r->num_covered_holes == 0 && !r->overlap && !r->area_mismatch &&
           r->first_bad_element == -1 && r->first_inverted == -1 && r->first_zero_area == -1 &&
           r->first_nonmanifold[0] == -1 && r->first_folded[0] == -1 && r->first_hanging == -1 &&
           r->first_duplicate_vertex == -1 && r->first_missing_input == -1 &&
           r->first_missing_segment == -1 && r->first_covered_hole == -1;
}

/* Generated meshes: a point set (hull, aspect), a PSLG with a hole, an acute mesh. */
static void test_generated(qtm_context *ctx)
{
    const double xy[] = {0, 0, 1, 0, 1, 1, 0, 1, 0.3, 0.6};
    qtm_input *in = points(ctx, 5, xy);
    qtm_options opt;
    qtm_options_init(&opt);
    qtm_mesh *m = NULL;
    EXPECT(qtm_generate(ctx, in, &opt, &m) == QTM_OK);
    qtm_check_report r;
    qtm_check_report_init(&r);
    EXPECT(r.size == sizeof r && r.valid == 0 && r.num_input == 0);
    EXPECT(qtm_check_mesh(ctx, m, in, &r) == QTM_OK);
    EXPECT(r.size == sizeof r);
    EXPECT(r.valid && clean(&r));
    EXPECT(r.num_input == 5 && r.num_segments == 0 && r.num_holes == 0);
    EXPECT(r.num_vertices == qtm_mesh_num_vertices(m) && r.num_elements == qtm_mesh_num_elements(m));
    EXPECT(r.quality.num_elements == r.num_elements && r.num_boundary_edges > 0);
    EXPECT(fabs(r.quality.area - 1.0) < 1e-12 && fabs(r.area_sum_abs - 1.0) < 1e-12);
    EXPECT(r.meets_polygon && qtm_check_meets(&r, QTM_REQUIRE_POLYGON));
    EXPECT(qtm_check_meets(&r, QTM_REQUIRE_NONE));
    EXPECT(qtm_check_meets(&r, QTM_REQUIRE_ACUTE) == r.meets_acute);
    EXPECT(qtm_check_meets(&r, QTM_REQUIRE_ASPECT4) == r.meets_aspect4);
    EXPECT(qtm_check_meets(&r, QTM_REQUIRE_NONOBTUSE) == r.meets_nonobtuse);
    EXPECT(qtm_check_meets(&r, (qtm_requirement)99) == 0);
    /* without the input: no input points looked at, still valid */
    qtm_check_report_init(&r);
    EXPECT(qtm_check_mesh(ctx, m, NULL, &r) == QTM_OK && r.valid && r.num_input == 0);
    qtm_mesh_free(m);
    m = NULL;

    /* the same square as a PSLG with a square hole in the middle (area 1 - 0.25) */
    const double hxy[] = {0.25, 0.25, 0.75, 0.25, 0.75, 0.75, 0.25, 0.75};
    const uint32_t seg[] = {0, 1, 1, 2, 2, 3, 3, 0, 5, 6, 6, 7, 7, 8, 8, 5};
    const double hole[] = {0.5, 0.5};
    EXPECT(qtm_input_add_points(ctx, in, 4, hxy) == QTM_OK);
    EXPECT(qtm_input_add_segments(ctx, in, 8, seg, NULL) == QTM_OK);
    EXPECT(qtm_input_add_holes(ctx, in, 1, hole) == QTM_OK);
    EXPECT(qtm_generate(ctx, in, &opt, &m) == QTM_OK);
    qtm_check_report_init(&r);
    EXPECT(qtm_check_mesh(ctx, m, in, &r) == QTM_OK);
    EXPECT(r.valid && clean(&r));
    EXPECT(r.num_input == 9 && r.num_segments == 8 && r.num_holes == 1);
    EXPECT(fabs(r.domain_area - 0.75) < 1e-12 && fabs(r.area_sum_abs - 0.75) < 1e-12);
    qtm_mesh_free(m);
    m = NULL;
    qtm_input_free(in);

    in = points(ctx, 5, xy);
    opt.guarantee = QTM_GUARANTEE_ACUTE;
    EXPECT(qtm_generate(ctx, in, &opt, &m) == QTM_OK);
    qtm_check_report_init(&r);
    EXPECT(qtm_check_mesh(ctx, m, in, &r) == QTM_OK);
    EXPECT(r.valid && r.meets_acute && qtm_check_meets(&r, QTM_REQUIRE_ACUTE));
    EXPECT(r.quality.min_angle_deg >= 36.86 && r.quality.max_angle_deg <= 80.0 + 1e-9);
    qtm_mesh_free(m);
    qtm_input_free(in);
}

/* Triangle 2 of the square is clockwise: it is counted, named, and makes the mesh
 * invalid even though the angles would meet every bound. */
static void test_inverted(qtm_context *ctx)
{
    qtm_mesh *m = square_mesh(ctx, "inv", "2 3 0\n1 1 2 3\n2 1 4 3\n");
    qtm_check_report r;
    qtm_check_report_init(&r);
    EXPECT(qtm_check_mesh(ctx, m, NULL, &r) == QTM_OK);
    EXPECT(!r.valid && r.num_inverted == 1 && r.first_inverted == 1);
    EXPECT(r.num_zero_area == 0 && r.first_zero_area == -1 && r.num_bad_elements == 0);
    EXPECT(r.num_elements == 2 && r.num_vertices == 4);
    EXPECT(!qtm_check_meets(&r, QTM_REQUIRE_NONE) && !qtm_check_meets(&r, QTM_REQUIRE_ASPECT4));
    qtm_mesh_free(m);

    /* the same square correctly oriented is valid: the inversion was the only defect */
    m = square_mesh(ctx, "ok", "2 3 0\n1 1 2 3\n2 1 3 4\n");
    qtm_check_report_init(&r);
    EXPECT(qtm_check_mesh(ctx, m, NULL, &r) == QTM_OK && r.valid && clean(&r));
    EXPECT(r.num_edges == 5 && r.num_boundary_edges == 4 && r.num_winding_samples > 0);
    EXPECT(r.meets_aspect4 && r.meets_nonobtuse && !r.meets_acute);
    qtm_mesh_free(m);
}

/* Input points 2 and 5 are not vertices of the square's mesh: two missing, the first 2. */
static void test_missing_point(qtm_context *ctx)
{
    qtm_mesh *m = square_mesh(ctx, "mp", "2 3 0\n1 1 2 3\n2 1 3 4\n");
    const double xy[] = {0, 0, 1, 0, 0.3, 0.4, 1, 1, 0, 1, 0.6, 0.2};
    qtm_input *in = points(ctx, 6, xy);
    qtm_check_report r;
    qtm_check_report_init(&r);
    EXPECT(qtm_check_mesh(ctx, m, in, &r) == QTM_OK);
    EXPECT(!r.valid && r.num_input == 6 && r.num_missing_input == 2 && r.first_missing_input == 2);
    EXPECT(r.num_input_outside == 0 && r.num_inverted == 0 && r.num_hanging == 0);
    qtm_input_free(in);
    /* -0 is the vertex +0, bit-exact otherwise */
    const double signed_zero[] = {-0.0, 1, 1, 1};
    in = points(ctx, 2, signed_zero);
    qtm_check_report_init(&r);
    EXPECT(qtm_check_mesh(ctx, m, in, &r) == QTM_OK && r.valid && r.num_missing_input == 0);
    qtm_input_free(in);
    const double off_by_ulp[] = {0, 0, 1, nextafter(1.0, 2.0)};
    in = points(ctx, 2, off_by_ulp);
    qtm_check_report_init(&r);
    EXPECT(qtm_check_mesh(ctx, m, in, &r) == QTM_OK && !r.valid && r.num_missing_input == 1 &&
           r.first_missing_input == 1);
    qtm_input_free(in);
    qtm_mesh_free(m);
}

/* The square's boundary and its diagonal 1-3 as segments, meshed along the other
 * diagonal: segment 4 is not a chain of mesh edges; the boundary ones are. */
static void test_missing_segment(qtm_context *ctx)
{
    qtm_mesh *m = square_mesh(ctx, "ms", "2 3 0\n1 1 2 3\n2 1 3 4\n");
    const double xy[] = {0, 0, 1, 0, 1, 1, 0, 1};
    const uint32_t seg[] = {0, 1, 1, 2, 2, 3, 3, 0, 1, 3};
    qtm_input *in = points(ctx, 4, xy);
    EXPECT(qtm_input_add_segments(ctx, in, 5, seg, NULL) == QTM_OK);
    qtm_check_report r;
    qtm_check_report_init(&r);
    EXPECT(qtm_check_mesh(ctx, m, in, &r) == QTM_OK);
    EXPECT(!r.valid && r.num_segments == 5 && r.num_missing_segments == 1 &&
           r.first_missing_segment == 4);
    EXPECT(r.num_segments_outside == 0 && r.num_missing_input == 0 && r.num_input == 4);
    EXPECT(fabs(r.domain_area - 1.0) < 1e-12 && !r.area_mismatch);
    qtm_input_free(in);
    qtm_mesh_free(m);
}

static void test_usage(qtm_context *ctx)
{
    qtm_mesh *m = square_mesh(ctx, "us", "2 3 0\n1 1 2 3\n2 1 3 4\n");
    qtm_check_report r;
    qtm_check_report_init(&r);
    EXPECT(qtm_check_mesh(ctx, NULL, NULL, &r) == QTM_ERR_USAGE);
    EXPECT(strstr(qtm_context_message(ctx), "mesh") != NULL);
    EXPECT(qtm_check_mesh(ctx, m, NULL, NULL) == QTM_ERR_USAGE);
    EXPECT(qtm_check_mesh(NULL, NULL, NULL, &r) == QTM_ERR_USAGE); /* no context: no message */
    /* a report whose size was not set is refused and left alone */
    memset(&r, 0, sizeof r);
    r.num_inverted = 12345;
    EXPECT(qtm_check_mesh(ctx, m, NULL, &r) == QTM_ERR_USAGE);
    EXPECT(r.num_inverted == 12345 && r.valid == 0);
    EXPECT(strstr(qtm_context_message(ctx), "qtm_check_report_init") != NULL);
    r.size = sizeof r + 8;
    EXPECT(qtm_check_mesh(ctx, m, NULL, &r) == QTM_ERR_USAGE && r.num_inverted == 12345);

    qtm_requirement req = QTM_REQUIRE_NONE;
    EXPECT(qtm_requirement_from_name(ctx, NULL, &req) == QTM_ERR_USAGE);
    EXPECT(qtm_requirement_from_name(ctx, "acute", NULL) == QTM_ERR_USAGE);
    EXPECT(qtm_requirement_from_name(ctx, "acut", &req) == QTM_ERR_USAGE && req == QTM_REQUIRE_NONE);
    EXPECT(strstr(qtm_context_message(ctx), "'acut'") != NULL);
    EXPECT(qtm_requirement_from_name(NULL, "valid", &req) == QTM_ERR_USAGE);
    const qtm_requirement all[] = {QTM_REQUIRE_ASPECT4, QTM_REQUIRE_POLYGON, QTM_REQUIRE_NONOBTUSE,
                                   QTM_REQUIRE_ACUTE};
    const char *names[] = {"aspect4", "polygon", "nonobtuse", "acute"};
    for (int i = 0; i < 4; i++) {
        EXPECT(qtm_requirement_name(all[i]) && strcmp(qtm_requirement_name(all[i]), names[i]) == 0);
        EXPECT(qtm_requirement_from_name(NULL, names[i], &req) == QTM_OK && req == all[i]);
    }
    EXPECT(qtm_requirement_name(QTM_REQUIRE_NONE) == NULL);
    EXPECT(qtm_requirement_name((qtm_requirement)5) == NULL);
    EXPECT(qtm_check_meets(NULL, QTM_REQUIRE_NONE) == 0);
    qtm_mesh_free(m);
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/qtm_check_api.XXXXXX");
    if (!mkdtemp(dir))
        return 3;
    qtm_context *ctx = qtm_context_new();
    if (!ctx)
        return 3;
    test_generated(ctx);
    test_inverted(ctx);
    test_missing_point(ctx);
    test_missing_segment(ctx);
    test_usage(ctx);
    qtm_context_free(ctx);
    for (int i = 0; i < nmade; i++)
        unlink(made[i]);
    if (rmdir(dir) != 0)
        failures++;
    if (failures)
        fprintf(stderr, "test_check_api: %d failure(s)\n", failures);
    else
        printf("test_check_api: all ok\n");
    return failures ? 1 : 0;
}
