/* The Triangle .poly reader: good files (comments, 0-based, markers, attributes,
 * holes, regions, a separate .node), every generated input, and every malformed file
 * under poly/bad/, which must fail with QTM_ERR_INPUT and "FILE:LINE:" naming the
 * line given in the file's "# expect-line N" comment. */
#include "core.h"
#include "io/poly_reader.h"
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_check.h"

static void free_input(qtm_input *in)
{
    qtm__input_free_pslg(in);
    qtm_input_free(in);
}

static qtm_input *read_ok(qtm_context *ctx, const char *path)
{
    qtm_input *in = NULL;
    qtm_status st = qtm_io_read_poly(ctx, path, &in);
    CHECK(st == QTM_OK && in, "%s: status %d: %s", path, (int)st, qtm_context_message(ctx));
    return st == QTM_OK ? in : NULL;
}

static void test_good(qtm_context *ctx, const char *data)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/poly/good/comments_0based.poly", data);
    qtm_input *in = read_ok(ctx, path);
    if (in) {
        CHECK(qtm_input_num_points(in) == 4, "points");
        const double *p = qtm_input_points(in);
        CHECK(p[2] == 2 && p[3] == 0 && p[4] == 2 && p[5] == 2, "coordinates");
        CHECK(qtm_input_num_segments(in) == 4, "segments");
        const uint32_t *s = qtm_input_segments(in);
        const uint32_t want[8] = {0, 1, 1, 2, 2, 3, 3, 0};
        CHECK(memcmp(s, want, sizeof want) == 0, "0-based endpoints");
        const int32_t *m = qtm_input_segment_markers(in);
        CHECK(m[0] == 1 && m[1] == 1 && m[2] == 2 && m[3] == 2, "segment markers");
        CHECK(in->seg_line[0] == 10 && in->seg_line[2] == 13, "segment lines %u %u",
              in->seg_line[0], in->seg_line[2]);
        CHECK(in->npt_info == 4 && in->pt_marker[2] == 2, "point markers");
        CHECK(qtm_input_num_holes(in) == 0, "holes");
        CHECK(qtm_input_num_regions(in) == 2, "regions");
        const double *r = qtm_input_regions(in);
        CHECK(r[0] == 1 && r[1] == 1 && r[2] == 3.5 && r[3] == 0.25, "region 1");
        CHECK(r[4] == 1.5 && r[6] == 4 && r[7] <= 0, "region 2 without area");
        CHECK(in->source && strcmp(in->source, path) == 0, "source");
        free_input(in);
    }
    snprintf(path, sizeof path, "%s/poly/good/separate_node.poly", data);
    in = read_ok(ctx, path);
    if (in) {
        CHECK(qtm_input_num_points(in) == 4 && qtm_input_points(in)[5] == 1, "node file");
        CHECK(qtm_input_num_segments(in) == 4 && qtm_input_segments(in)[7] == 0, "segs");
        CHECK(qtm_input_num_holes(in) == 1 && qtm_input_holes(in)[0] == 0.5, "hole");
        CHECK(in->seg_line[0] == 4, "segment line in the .poly");
        free_input(in);
    }
    /* the repository's own inputs and every generated one */
    const char *named[] = {"square_holes.poly", "naca0012_box.poly", NULL};
    for (int i = 0; named[i]; i++) {
        snprintf(path, sizeof path, "%s/%s", data, named[i]);
        in = read_ok(ctx, path);
        if (in && i == 0)
            CHECK(qtm_input_num_points(in) == 16 && qtm_input_num_segments(in) == 16 &&
                      qtm_input_num_holes(in) == 3, "square_holes counts");
        if (in && i == 1)
            CHECK(qtm_input_num_points(in) == 204 && qtm_input_num_segments(in) == 204 &&
                      qtm_input_num_holes(in) == 1, "naca counts");
        free_input(in);
    }
    snprintf(path, sizeof path, "%s/poly", data);
    DIR *d = opendir(path);
    CHECK(d != NULL, "cannot list %s", path);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));) {
        size_t len = strlen(e->d_name);
        if (len < 5 || strcmp(e->d_name + len - 5, ".poly") != 0)
            continue;
        snprintf(path, sizeof path, "%s/poly/%s", data, e->d_name);
        in = read_ok(ctx, path);
        CHECK(!in || qtm_input_num_segments(in) >= 3, "%s: segments", path);
        free_input(in);
        n++;
    }
    if (d)
        closedir(d);
    CHECK(n >= 8, "only %d generated inputs found", n);
    printf("good files: ok (%d generated inputs)\n", n);
}

/* Reads "# expect-line N" and "# expect: TEXT" from the first two lines. */
static int read_expect(const char *path, unsigned *line, char *text, size_t len)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char buf[512];
    int ok = 0;
    if (fgets(buf, sizeof buf, f) && sscanf(buf, "# expect-line %u", line) == 1 &&
        fgets(buf, sizeof buf, f) && strncmp(buf, "# expect: ", 10) == 0) {
        snprintf(text, len, "%s", buf + 10);
        text[strcspn(text, "\r\n")] = '\0';
        ok = 1;
    }
    fclose(f);
    return ok ? 0 : -1;
}

static void test_bad(qtm_context *ctx, const char *data)
{
    char dir[4096], path[4096 + 256];
    snprintf(dir, sizeof dir, "%s/poly/bad", data);
    DIR *d = opendir(dir);
    CHECK(d != NULL, "cannot list %s", dir);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));) {
        size_t len = strlen(e->d_name);
        if (len < 5 || strcmp(e->d_name + len - 5, ".poly") != 0)
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        unsigned line;
        char text[512], where[4400];
        CHECK(read_expect(path, &line, text, sizeof text) == 0, "%s: no expectation", path);
        qtm_input *in = NULL;
        qtm_status st = qtm_io_read_poly(ctx, path, &in);
        const char *msg = qtm_context_message(ctx);
        CHECK(st == QTM_ERR_INPUT && in == NULL, "%s: status %d (%s)", path, (int)st, msg);
        snprintf(where, sizeof where, "%s:%u: ", path, line);
        CHECK(strncmp(msg, where, strlen(where)) == 0, "%s: message '%s' should start '%s'",
              e->d_name, msg, where);
        CHECK(strstr(msg, text) != NULL, "%s: message '%s' should contain '%s'", e->d_name,
              msg, text);
        free_input(in);
        n++;
    }
    if (d)
        closedir(d);
    CHECK(n >= 20, "only %d bad files", n);
    qtm_input *in = NULL;
    snprintf(path, sizeof path, "%s/poly/no_such_file.poly", data);
    CHECK(qtm_io_read_poly(ctx, path, &in) == QTM_ERR_IO && !in, "missing file");
    CHECK(strstr(qtm_context_message(ctx), "no_such_file") != NULL, "names the file");
    printf("bad files: %d rejected with FILE:LINE\n", n);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
        return 2;
    }
    qtm_context *ctx = qtm_context_new();
    test_good(ctx, argv[1]);
    test_bad(ctx, argv[1]);
    qtm_context_free(ctx);
    if (failures) {
        fprintf(stderr, "%d failures\n", failures);
        return 1;
    }
    return 0;
}
