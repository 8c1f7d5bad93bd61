/* Test of the acute tiles (src/construct/theorem4_tiles.c, Theorem 4): every canonical tile
 * under each of its 8 rotations/reflections (applied here independently of the
 * library), and qtm_theorem4_tile_get for every one of the 81 label strings, is checked in
 * floating point: counterclockwise triangles, aspect <= 5/3 + 1e-12, angles within
 * [36.87 - 1e-9, 80 + 1e-9] degrees, triangle areas summing to the polygon area,
 * conforming (edges paired, no vertex inside a triangle or on an edge), and boundary
 * vertices along each side exactly those the side's label prescribes (exact integer
 * comparison in units of 1/12).  The exact rational proof is
 * tools/tilegen/acute_tiles.py --check.  argv[1] (test data dir) is unused. */
#include "construct/theorem4_tiles.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include "test_check.h"

static double worst_aspect = 0.0, min_angle = 180.0, max_angle = 0.0;

static const double ANGLE_MIN = 36.869897645844021; /* atan(3/4) in degrees */

static double orient(const double *a, const double *b, const double *c)
{
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/* Expected boundary of a box with the given labels, counterclockwise from (0,0), in
 * units of 1/12, written from the definition (paper Sec. 4) independently of the
 * generator.  Returns the number of vertices. */
static int expected_boundary(const char lab[4], long out[][2])
{
    /* traversal: bottom (label 2), right (1), top (0), left (3) */
    static const int side[4] = {2, 1, 0, 3};
    static const long start[4][2] = {{0, 0}, {12, 0}, {12, 12}, {0, 12}};
    static const long dir[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    static const long nrm[4][2] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}}; /* outward */
    int n = 0;
    for (int s = 0; s < 4; s++) {
        out[n][0] = start[s][0];
        out[n][1] = start[s][1];
        n++;
        char c = lab[side[s]];
        if (c == 'b') {
            for (long k = 1; k <= 2; k++, n++) {
                out[n][0] = start[s][0] + dir[s][0] * 4 * k;
                out[n][1] = start[s][1] + dir[s][1] * 4 * k;
            }
        } else if (c == 'c') { /* midpoint out by 1/6 = 2/12 */
            out[n][0] = start[s][0] + dir[s][0] * 6 + nrm[s][0] * 2;
            out[n][1] = start[s][1] + dir[s][1] * 6 + nrm[s][1] * 2;
            n++;
        } else { /* 'a': 1/4 and 3/4 in by 1/12, midpoint stays */
            for (long k = 1; k <= 3; k++, n++) {
                long in = k == 2 ? 0 : 1;
                out[n][0] = start[s][0] + dir[s][0] * 3 * k - nrm[s][0] * in;
                out[n][1] = start[s][1] + dir[s][1] * 3 * k - nrm[s][1] * in;
            }
        }
    }
    return n;
}

/* Checks one placed tile.  num/den exact coordinates, v = num/den. */
static void check_tile(const char *what, const char lab[4], int nb, int nv, int nt, int den,
                       const int (*num)[2], const double (*v)[2], const int (*tri)[3])
{
    long exp[64][2];
    int ne = expected_boundary(lab, exp);
    CHECK(ne == nb, "%s %.4s: %d boundary vertices, expected %d", what, lab, nb, ne);
    for (int i = 0; i < nb && i < ne; i++)
        CHECK((long)num[i][0] * 12 == exp[i][0] * den && (long)num[i][1] * 12 == exp[i][1] * den,
              "%s %.4s: boundary vertex %d is (%d,%d)/%d, expected (%ld,%ld)/12", what, lab, i,
              num[i][0], num[i][1], den, exp[i][0], exp[i][1]);
    for (int i = 0; i < nv; i++)
        CHECK(v[i][0] == (double)num[i][0] / den && v[i][1] == (double)num[i][1] / den,
              "%s: double coordinates differ from num/den", what);
    double parea = 0.0, tarea = 0.0;
    for (int i = 0; i < nb; i++) {
        const double *a = v[i], *b = v[(i + 1) % nb];
        parea += a[0] * b[1] - a[1] * b[0];
    }
    static int use[QTM_THEOREM4_MAX_VERTS][QTM_THEOREM4_MAX_VERTS];
    memset(use, 0, sizeof use);
    int used[QTM_THEOREM4_MAX_VERTS] = {0};
    for (int k = 0; k < nt; k++) {
        const double *a = v[tri[k][0]], *b = v[tri[k][1]], *c = v[tri[k][2]];
        double ar = orient(a, b, c);
        CHECK(ar > 0, "%s %.4s: triangle %d not counterclockwise", what, lab, k);
        tarea += ar;
        double ab = (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]);
        double bc = (c[0] - b[0]) * (c[0] - b[0]) + (c[1] - b[1]) * (c[1] - b[1]);
        double ca = (a[0] - c[0]) * (a[0] - c[0]) + (a[1] - c[1]) * (a[1] - c[1]);
        double asp = fmax(ab, fmax(bc, ca)) / ar;
        if (asp > worst_aspect)
            worst_aspect = asp;
        CHECK(asp <= 5.0 / 3.0 + 1e-12, "%s %.4s: triangle %d aspect %.17g", what, lab, k, asp);
        const double *p[3] = {a, b, c};
        for (int i = 0; i < 3; i++) {
            const double *o = p[i], *u = p[(i + 1) % 3], *w = p[(i + 2) % 3];
            double ux = u[0] - o[0], uy = u[1] - o[1], wx = w[0] - o[0], wy = w[1] - o[1];
            double ang = atan2(fabs(ux * wy - uy * wx), ux * wx + uy * wy) *
                         (180.0 / 3.14159265358979323846);
            if (ang < min_angle)
                min_angle = ang;
            if (ang > max_angle)
                max_angle = ang;
            CHECK(ang >= ANGLE_MIN - 1e-9 && ang <= 80.0 + 1e-9, "%s %.4s: triangle %d angle %.12g",
                  what, lab, k, ang);
        }
        for (int i = 0; i < 3; i++) {
            use[tri[k][i]][tri[k][(i + 1) % 3]]++;
            used[tri[k][i]] = 1;
        }
    }
    CHECK(fabs(tarea - parea) <= 1e-13, "%s %.4s: area sum %.17g != polygon %.17g", what, lab,
          tarea / 2, parea / 2);
    CHECK(nt == nb + 2 * (nv - nb) - 2, "%s: Euler count", what);
    for (int i = 0; i < nv; i++)
        CHECK(used[i], "%s %.4s: vertex %d unused", what, lab, i);
    for (int a = 0; a < nv; a++)
        for (int b = 0; b < nv; b++) {
            CHECK(use[a][b] <= 1, "%s: edge %d-%d used twice", what, a, b);
            int bedge = a < nb && b == (a + 1) % nb;
            if (bedge)
                CHECK(use[a][b] == 1, "%s %.4s: boundary edge %d-%d not covered", what, lab, a, b);
            else if (use[a][b])
                CHECK(use[b][a] == 1, "%s %.4s: edge %d-%d has no twin", what, lab, a, b);
        }
    /* no vertex strictly inside a triangle or on an edge interior (a vertex is in the
     * closed triangle only if it is one of its corners) */
    for (int k = 0; k < nt; k++)
        for (int m = 0; m < nv; m++) {
            if (m == tri[k][0] || m == tri[k][1] || m == tri[k][2])
                continue;
            double o1 = orient(v[tri[k][0]], v[tri[k][1]], v[m]);
            double o2 = orient(v[tri[k][1]], v[tri[k][2]], v[m]);
            double o3 = orient(v[tri[k][2]], v[tri[k][0]], v[m]);
            CHECK(!(o1 >= -1e-15 && o2 >= -1e-15 && o3 >= -1e-15), "%s %.4s: vertex %d in triangle %d",
                  what, lab, m, k);
        }
}

/* the test's own symmetry: reflect x -> 1-x if t >= 4, then t%4 ccw quarter turns */
static void apply(int t, int den, const int in[2], int out[2])
{
    int x = in[0], y = in[1];
    if (t >= 4)
        x = den - x;
    for (int r = 0; r < t % 4; r++) {
        int tx = den - y;
        y = x;
        x = tx;
    }
    out[0] = x;
    out[1] = y;
}

static void labels_of(int t, const char *canon, char out[4])
{
    /* side normals in label order top, right, bottom, left */
    static const int nrm[4][2] = {{0, 1}, {1, 0}, {0, -1}, {-1, 0}};
    for (int s = 0; s < 4; s++) {
        int nx = nrm[s][0], ny = nrm[s][1];
        if (t >= 4)
            nx = -nx;
        for (int r = 0; r < t % 4; r++) {
            int tx = -ny;
            ny = nx;
            nx = tx;
        }
        for (int d = 0; d < 4; d++)
            if (nrm[d][0] == nx && nrm[d][1] == ny)
                out[d] = canon[s];
    }
}

int main(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    int ninst = 0;
    /* 1. each canonical tile under each of the 8 symmetries, transformed here */
    for (int p = 0; p < QTM_THEOREM4_NPATTERNS; p++) {
        const qtm_theorem4_tile *c = &qtm_theorem4_tiles[p];
        CHECK(c->nb + c->ni <= QTM_THEOREM4_MAX_VERTS && c->nt <= QTM_THEOREM4_MAX_TRIS, "sizes");
        CHECK(c->worst_aspect <= 5.0 / 3.0, "%s: recorded worst aspect %g", c->pattern,
              c->worst_aspect);
        for (int t = 0; t < 8; t++) {
            char lab[4];
            labels_of(t, c->pattern, lab);
            int nv = c->nb + c->ni;
            int num[QTM_THEOREM4_MAX_VERTS][2], onum[QTM_THEOREM4_MAX_VERTS][2];
            double v[QTM_THEOREM4_MAX_VERTS][2];
            int key[QTM_THEOREM4_MAX_VERTS], map[QTM_THEOREM4_MAX_VERTS];
            int tri[QTM_THEOREM4_MAX_TRIS][3];
            for (int i = 0; i < nv; i++)
                apply(t, c->den, c->num[i], num[i]);
            /* reorder the boundary counterclockwise from (0,0) by the angle of its
             * position around the centre (the test does not use the keys for this) */
            for (int i = 0; i < c->nb; i++) {
                double a = atan2((double)num[i][1] / c->den - 0.5, (double)num[i][0] / c->den - 0.5);
                double a0 = atan2(-0.5, -0.5);
                double d = a - a0;
                while (d < 0)
                    d += 2 * 3.14159265358979323846;
                key[i] = (int)lround(d * 1e6);
            }
            int pos = 0;
            for (int r = 0; r < c->nb; r++) {
                int best = -1;
                for (int i = 0; i < c->nb; i++) {
                    int rank = 0;
                    for (int j = 0; j < c->nb; j++)
                        rank += key[j] < key[i];
                    if (rank == r)
                        best = i;
                }
                map[best] = pos++;
            }
            for (int i = c->nb; i < nv; i++)
                map[i] = i;
            for (int i = 0; i < nv; i++) {
                onum[map[i]][0] = num[i][0];
                onum[map[i]][1] = num[i][1];
                v[map[i]][0] = (double)num[i][0] / c->den;
                v[map[i]][1] = (double)num[i][1] / c->den;
            }
            for (int k = 0; k < c->nt; k++) {
                tri[k][0] = map[c->tri[k][0]];
                tri[k][1] = map[c->tri[k][t >= 4 ? 2 : 1]];
                tri[k][2] = map[c->tri[k][t >= 4 ? 1 : 2]];
            }
            char what[64];
            snprintf(what, sizeof what, "canonical %s t=%d", c->pattern, t);
            check_tile(what, lab, c->nb, nv, c->nt, c->den, (const int(*)[2])onum,
                       (const double(*)[2])v, (const int(*)[3])tri);
            ninst++;
            /* canonical keys: increasing, corners at 0,12,24,36 */
            for (int i = 1; i < c->nb; i++)
                CHECK(c->key[i] > c->key[i - 1], "%s keys not increasing", c->pattern);
        }
        CHECK(c->point_vertex == -1, "%s: pattern tile with a point vertex", c->pattern);
    }
    /* 2. the accessor, for all 81 label strings */
    const char abc[3] = {'a', 'b', 'c'};
    int nvalid = 0;
    for (int code = 0; code < 81; code++) {
        char lab[4];
        int cc = code;
        for (int s = 0; s < 4; s++, cc /= 3)
            lab[s] = abc[cc % 3];
        /* expected validity (Lemma 4): no a next to c, no two opposite c's */
        int valid = 1;
        for (int s = 0; s < 4; s++) {
            char x = lab[s], y = lab[(s + 1) % 4];
            if ((x == 'a' && y == 'c') || (x == 'c' && y == 'a'))
                valid = 0;
        }
        if ((lab[0] == 'c' && lab[2] == 'c') || (lab[1] == 'c' && lab[3] == 'c'))
            valid = 0;
        qtm_theorem4_tile_inst in;
        memset(&in, 0x5a, sizeof in);
        int rc = qtm_theorem4_tile_get(lab, &in);
        CHECK((rc == 0) == valid, "labels %.4s: rc %d, expected valid=%d", lab, rc, valid);
        if (rc != 0)
            continue;
        nvalid++;
        char what[64];
        snprintf(what, sizeof what, "get(%.4s)", lab);
        check_tile(what, lab, in.nb, in.nv, in.nt, in.den, (const int(*)[2])in.num,
                   (const double(*)[2])in.v, (const int(*)[3])in.tri);
        ninst++;
        /* keys: strictly increasing boundary, -1 for interior, and consistent with the
         * expected positions: key = arclength position of the undeformed point */
        long exp[64][2];
        expected_boundary(lab, exp);
        for (int i = 0; i < in.nb; i++) {
            long x = exp[i][0], y = exp[i][1], k;
            /* undeform: project to the square's boundary by the side the key says */
            if (i > 0)
                CHECK(in.key[i] > in.key[i - 1], "%.4s: keys not increasing", lab);
            k = in.key[i];
            long ex, ey;
            if (k < 12) { ex = k; ey = 0; }
            else if (k < 24) { ex = 12; ey = k - 12; }
            else if (k < 36) { ex = 36 - k; ey = 12; }
            else { ex = 0; ey = 48 - k; }
            /* the deformed point differs from the undeformed one only normal to the side */
            int ok = (k % 12 == 0) ? (x == ex && y == ey)
                     : (k < 12 || (k > 24 && k < 36)) ? (x == ex) : (y == ey);
            CHECK(ok, "%.4s: key %ld does not match vertex (%ld,%ld)/12", lab, k, x, y);
        }
        for (int i = in.nb; i < in.nv; i++)
            CHECK(in.key[i] == -1, "%.4s: interior key", lab);
        int pat, tr;
        CHECK(qtm_theorem4_tile_find(lab, &pat, &tr) == 0 && pat == in.pattern && tr == in.transform,
              "find/get disagree");
        CHECK(in.point_vertex == -1, "point vertex outside the point tile");
    }
    CHECK(nvalid == 1 + 4 + 4 + 2 + 4 + 4 + 1 + 4 + 4, "valid label strings %d", nvalid);
    /* 3. the point tile: a valid aaaa tile, and its point vertex may move anywhere in the
     * square of half-side delta (sampled on a 41 x 41 grid including the corners) */
    {
        qtm_theorem4_tile_inst pt;
        CHECK(qtm_theorem4_point_tile_get(&pt) == 0, "point tile");
        CHECK(qtm_theorem4_point_tile_get(NULL) == -1, "point tile NULL");
        check_tile("point tile", qtm_theorem4_point_tile.pattern, pt.nb, pt.nv, pt.nt, pt.den, (const int(*)[2])pt.num,
                   (const double(*)[2])pt.v, (const int(*)[3])pt.tri);
        ninst++;
        int pv = pt.point_vertex;
        CHECK(pv >= pt.nb && pv < pt.nv, "point vertex %d", pv);
        CHECK(pv == qtm_theorem4_point_tile.point_vertex, "point vertex index moved");
        double d = pv >= 0 ? pt.delta[pv] : 0.0;
        CHECK(d >= 0.03, "point tile delta %g", d);
        CHECK(strncmp(qtm_theorem4_tiles[pt.pattern].pattern, qtm_theorem4_point_tile.pattern, 4) == 0,
              "point tile pattern");
        CHECK(d >= 0.05, "point tile delta %g", d);
        double worst_moved = 0.0;
        if (pv >= 0) {
            double c0 = pt.v[pv][0], c1 = pt.v[pv][1];
            for (int i = 0; i <= 40; i++)
                for (int j = 0; j <= 40; j++) {
                    double m[QTM_THEOREM4_MAX_VERTS][2];
                    memcpy(m, pt.v, sizeof m);
                    m[pv][0] = c0 - d + 2 * d * i / 40.0;
                    m[pv][1] = c1 - d + 2 * d * j / 40.0;
                    for (int k = 0; k < pt.nt; k++) {
                        const int *t = pt.tri[k];
                        if (t[0] != pv && t[1] != pv && t[2] != pv)
                            continue;
                        const double *a = m[t[0]], *b = m[t[1]], *c = m[t[2]];
                        double ar = orient(a, b, c);
                        double l2 = fmax((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]),
                                         fmax((c[0] - b[0]) * (c[0] - b[0]) + (c[1] - b[1]) * (c[1] - b[1]),
                                              (a[0] - c[0]) * (a[0] - c[0]) + (a[1] - c[1]) * (a[1] - c[1])));
                        CHECK(ar > 0, "moved point vertex: triangle %d flipped", k);
                        double asp = l2 / ar;
                        if (asp > worst_moved)
                            worst_moved = asp;
                        CHECK(asp <= 5.0 / 3.0 + 1e-12, "moved point vertex (%d,%d): aspect %.17g", i, j, asp);
                    }
                }
        }
        printf("test_acute_tiles: point tile delta %.3f, worst incident aspect over the square %.9f\n",
               d, worst_moved);
    }
    const char bad[4] = {'a', 'x', 'b', 'b'};
    qtm_theorem4_tile_inst in;
    CHECK(qtm_theorem4_tile_get(bad, &in) == -1, "bad label accepted");
    CHECK(qtm_theorem4_tile_get(NULL, &in) == -1, "NULL labels accepted");
    printf("test_acute_tiles: %d placed tiles, %d valid label strings; worst aspect %.9f, "
           "angles %.6f..%.6f deg; %d failures\n",
           ninst, nvalid, worst_aspect, min_angle, max_angle, failures);
    return failures ? 1 : 0;
}
