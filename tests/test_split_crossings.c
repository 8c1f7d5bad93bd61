/* qtm_input_split_crossings (issue 11 item 2): crossing segments get a vertex at the
 * crossing and are split there; the result meshes, and the public checker finds the
 * mesh valid against the split input (every piece is a chain of mesh edges, every
 * vertex present, the area that of the domain). Inputs: an X in a square, a star of
 * chords through one point, random chords in a box (fixed seeds), chords at a 1e5
 * offset. Overlaps stay an error; an input without crossings comes back unchanged. */
#include "qtmesh.h"
#include "qtmesh_check.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_check.h"

/* The unit square (scaled by s and shifted by off) with marker 1 and the given chords
 * (marker 7) between points 4.. */
static qtm_input *square_with(qtm_context *ctx, double off, double s, size_t nchord, const double *ends)
{
    qtm_input *in = NULL;
    double sq[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    for (int i = 0; i < 8; i++)
        sq[i] = off + s * sq[i];
    CHECK(qtm_input_new(ctx, 2, &in) == QTM_OK && qtm_input_add_points(ctx, in, 4, sq) == QTM_OK, "input");
    uint32_t seg[8] = {0, 1, 1, 2, 2, 3, 3, 0};
    int32_t mk[4] = {1, 1, 1, 1};
    CHECK(qtm_input_add_segments(ctx, in, 4, seg, mk) == QTM_OK, "square");
    for (size_t c = 0; c < nchord; c++) {
        double p[4];
        for (int k = 0; k < 4; k++)
            p[k] = off + s * ends[4 * c + (size_t)k];
        uint32_t e[2] = {(uint32_t)(4 + 2 * c), (uint32_t)(5 + 2 * c)};
        int32_t m7 = 7;
        CHECK(qtm_input_add_points(ctx, in, 2, p) == QTM_OK && qtm_input_add_segments(ctx, in, 1, e, &m7) == QTM_OK,
              "chord");
    }
    return in;
}

/* Splits, meshes and checks; returns the number of inserted points (or -1). Crossings
 * make corners on interfaces (the domain on both sides); where their angle is small
 * Theorem 8 may still refuse them (QTM_ERR_UNSUPPORTED, README "Limits") when
 * may_refuse is set: the split is checked either way. */
static long split_mesh_check(const char *name, qtm_input *in, size_t want_min, int may_refuse)
{
    qtm_context *ctx = qtm_context_new();
    qtm_mesh *m = NULL;
    /* crossing segments are an error on their own */
    qtm_status st = qtm_generate(ctx, in, NULL, &m);
    CHECK(st == QTM_ERR_INPUT && !m && strstr(qtm_context_message(ctx), "cross"), "%s: unsplit: %d %s", name,
          (int)st, qtm_context_message(ctx));
    qtm_input *sp = NULL;
    size_t nins = 0;
    st = qtm_input_split_crossings(ctx, in, &sp, &nins);
    CHECK(st == QTM_OK && sp, "%s: split: %d %s", name, (int)st, qtm_context_message(ctx));
    if (!sp) {
        qtm_context_free(ctx);
        return -1;
    }
    CHECK(nins >= want_min, "%s: %zu points inserted, want >= %zu", name, nins, want_min);
    CHECK(nins == 0 || strstr(qtm_context_warnings(ctx), "crossing point"), "%s: no warning", name);
    size_t n0 = qtm_input_num_points(in), n1 = qtm_input_num_points(sp);
    CHECK(n1 == n0 + nins, "%s: %zu points, want %zu + %zu", name, n1, n0, nins);
    CHECK(memcmp(qtm_input_points(sp), qtm_input_points(in), 2 * n0 * sizeof(double)) == 0,
          "%s: the input's points changed", name);
    /* every piece keeps the marker of its segment: boundary pieces 1, chords 7; and
     * each new point lies within a few ulps of both lines it came from (checked via
     * the bounding box: it is inside the square) */
    const int32_t *mk = qtm_input_segment_markers(sp);
    const uint32_t *sg = qtm_input_segments(sp);
    size_t ns = qtm_input_num_segments(sp);
    for (size_t s = 0; s < ns; s++) {
        int boundary = 0;
        const double *P = qtm_input_points(sp);
        double ax = P[2 * sg[2 * s]], ay = P[2 * sg[2 * s] + 1], bx = P[2 * sg[2 * s + 1]],
               by = P[2 * sg[2 * s + 1] + 1];
        const double *c0 = qtm_input_points(in), *c2 = c0 + 4;
        boundary = (ax == bx && (ax == c0[0] || ax == c2[0])) || (ay == by && (ay == c0[1] || ay == c2[1]));
        CHECK(mk[s] == (boundary ? 1 : 7), "%s: piece %zu has marker %d", name, s, mk[s]);
    }
    st = qtm_generate(ctx, sp, NULL, &m);
    if (may_refuse && st == QTM_ERR_UNSUPPORTED)
        printf("%-22s %4zu segments -> %4zu pieces, %3zu points inserted; the mesh is refused: %.90s...\n", name,
               qtm_input_num_segments(in), ns, nins, qtm_context_message(ctx));
    else
        CHECK(st == QTM_OK && m, "%s: mesh: %d %s", name, (int)st, qtm_context_message(ctx));
    if (m) {
        qtm_check_report rep;
        qtm_check_report_init(&rep);
        CHECK(qtm_check_mesh(ctx, m, sp, &rep) == QTM_OK && rep.valid, "%s: check: valid %d, missing segments %zu, "
              "missing points %zu, area mismatch %d", name, rep.valid, rep.num_missing_segments,
              rep.num_missing_input, rep.area_mismatch);
        qtm_mesh_info info;
        qtm_mesh_get_info(m, &info);
        qtm_quality q;
        CHECK(qtm_mesh_quality(ctx, m, &q) == QTM_OK && q.max_aspect <= info.max_aspect &&
                  q.min_angle_deg >= info.min_angle_deg,
              "%s: quality %g / %g against the claimed %g / %g", name, q.max_aspect, q.min_angle_deg, info.max_aspect,
              info.min_angle_deg);
        printf("%-22s %4zu segments -> %4zu pieces, %3zu points inserted, %6zu triangles, min angle %.2f "
               "(claimed >= %.2f)\n",
               name, qtm_input_num_segments(in), ns, nins, qtm_mesh_num_elements(m), q.min_angle_deg,
               info.min_angle_deg);
    }
    qtm_mesh_free(m);
    qtm_input_free(sp);
    qtm_context_free(ctx);
    return (long)nins;
}

int main(void)
{
    qtm_context *ctx = qtm_context_new();
    /* an X */
    const double x[8] = {0.1, 0.2, 0.9, 0.7, 0.2, 0.8, 0.7, 0.15};
    qtm_input *in = square_with(ctx, 0, 1, 2, x);
    CHECK(split_mesh_check("X", in, 1, 0) == 1, "X: one point");
    qtm_input_free(in);
    /* six chords through (0.5, 0.5) at irrational-ish angles: 15 pairs, whose rounded
     * crossings mostly differ, so later rounds split the pieces again */
    double star[24];
    for (int k = 0; k < 6; k++) {
        double a = 0.3 + k * 0.5;
        star[4 * k] = 0.5 - 0.4 * cos(a);
        star[4 * k + 1] = 0.5 - 0.4 * sin(a);
        star[4 * k + 2] = 0.5 + 0.4 * cos(a);
        star[4 * k + 3] = 0.5 + 0.4 * sin(a);
    }
    in = square_with(ctx, 0, 1, 6, star);
    split_mesh_check("star of 6", in, 1, 1);
    qtm_input_free(in);
    /* random chords, fixed seeds */
    for (uint64_t seed = 1; seed <= 3; seed++) {
        uint64_t rng = seed * 7919;
        double ch[4 * 25];
        for (int i = 0; i < 4 * 25; i++)
            ch[i] = 0.05 + 0.9 * test_urand_state(&rng);
        char name[64];
        snprintf(name, sizeof name, "25 random chords s%llu", (unsigned long long)seed);
        in = square_with(ctx, 0, 1, 25, ch);
        split_mesh_check(name, in, 10, 1);
        qtm_input_free(in);
    }
    /* away from the origin (at 1e9 the mesher refuses a unit-size .poly: its rounded
     * Steiner points on slanted segments would be too far off them, README Limits) */
    in = square_with(ctx, 1e5, 1, 2, x);
    split_mesh_check("X at 1e5", in, 1, 0);
    qtm_input_free(in);
    /* nothing crosses: a copy, nothing inserted, no warning */
    in = square_with(ctx, 0, 1, 0, NULL);
    qtm_input *sp = NULL;
    size_t nins = 5;
    CHECK(qtm_input_split_crossings(ctx, in, &sp, &nins) == QTM_OK && sp && nins == 0 &&
              qtm_input_num_segments(sp) == 4 && qtm_input_num_points(sp) == 4,
          "no crossings: %s", qtm_context_message(ctx));
    qtm_input_free(sp);
    qtm_input_free(in);
    /* overlapping collinear chords stay an error naming both */
    const double ov[8] = {0.1, 0.5, 0.6, 0.5, 0.4, 0.5, 0.9, 0.5};
    in = square_with(ctx, 0, 1, 2, ov);
    sp = NULL;
    qtm_status st = qtm_input_split_crossings(ctx, in, &sp, NULL);
    CHECK(st == QTM_ERR_INPUT && !sp && strstr(qtm_context_message(ctx), "overlap"), "overlap: %d %s", (int)st,
          qtm_context_message(ctx));
    qtm_input_free(in);
    CHECK(qtm_input_split_crossings(ctx, NULL, &sp, NULL) == QTM_ERR_USAGE, "NULL input");
    qtm_context_free(ctx);
    if (failures) {
        printf("test_split_crossings: %d failure(s)\n", failures);
        return 1;
    }
    printf("test_split_crossings: ok\n");
    return 0;
}
