/* The exhaustive check behind the one-layer rule of Theorem 1 (docs/theorem1.md).
 *
 * Box b = [0,1]^2 holds the point x; its nearest corner y = (1,1) moves to x, so x lies
 * in [1/2,1]^2. The four boxes around y are b, R = [1,2]x[0,1], U = [0,1]x[1,2] (the
 * mirror image of R) and D = [1,2]^2. All eight neighbours of b are leaves of b's size,
 * so b has no split side, R can only have its right side split and D its right and top
 * sides. For every configuration and every x on a 401 x 401 grid (plus the corners of the
 * region), the mesher's rule (best diagonal triangulation or centre fan, whichever has
 * the smaller worst aspect ratio) must stay below 10/3 + 1e-9 < 4. The function is
 * continuous in x, and a grid step of 1/800 moves any aspect ratio below 3.34 by far less
 * than the remaining margin to 4. Also checks the unwarped patterns (<= 2.5). */
#include "geom/polygon_triangulate.h"
#include <math.h>
#include <stdio.h>

typedef struct cfg {
    const char *name;
    int n;
    double v[8][2]; /* x is vertex 0 and is overwritten */
    double c[2];
} cfg;

int main(void)
{
    static const cfg cfgs[] = {
        {"b", 4, {{0, 0}, {0, 0}, {0, 1}, {0, 0}}, {0.5, 0.5}},
        {"R", 4, {{0, 0}, {1, 0}, {2, 0}, {2, 1}}, {1.5, 0.5}},
        {"R split right", 5, {{0, 0}, {1, 0}, {2, 0}, {2, 0.5}, {2, 1}}, {1.5, 0.5}},
        {"D", 4, {{0, 0}, {2, 1}, {2, 2}, {1, 2}}, {1.5, 1.5}},
        {"D split right", 5, {{0, 0}, {2, 1}, {2, 1.5}, {2, 2}, {1, 2}}, {1.5, 1.5}},
        {"D split top", 5, {{0, 0}, {2, 1}, {2, 2}, {1.5, 2}, {1, 2}}, {1.5, 1.5}},
        {"D split both", 6, {{0, 0}, {2, 1}, {2, 1.5}, {2, 2}, {1.5, 2}, {1, 2}}, {1.5, 1.5}},
    };
    int failures = 0;
    const int N = 400;
    for (size_t k = 0; k < sizeof cfgs / sizeof cfgs[0]; k++) {
        double worst = 0.0, wx = 0, wy = 0;
        for (int i = 0; i <= N; i++)
            for (int j = 0; j <= N; j++) {
                double px = 0.5 + 0.5 * i / N, py = 0.5 + 0.5 * j / N;
                double v[8][2];
                int n = cfgs[k].n;
                for (int a = 0; a < n; a++) {
                    v[a][0] = cfgs[k].v[a][0];
                    v[a][1] = cfgs[k].v[a][1];
                }
                if (k == 0) { /* b: (0,0), (1,0), x, (0,1) */
                    v[0][0] = 0; v[0][1] = 0; v[1][0] = 1; v[1][1] = 0;
                    v[2][0] = px; v[2][1] = py; v[3][0] = 0; v[3][1] = 1;
                } else if (k <= 2) { /* R: x is the last vertex (its upper-left corner) */
                    for (int a = 0; a + 1 < n; a++) {
                        v[a][0] = cfgs[k].v[a + 1][0];
                        v[a][1] = cfgs[k].v[a + 1][1];
                    }
                    v[n - 1][0] = px;
                    v[n - 1][1] = py;
                } else { /* D: x is the first vertex (lower-left corner) */
                    v[0][0] = px;
                    v[0][1] = py;
                }
                int tri[QTM_POLY_MAX][3], centre;
                double w;
                int nt = qtm_poly_best(n, (const double(*)[2])v, cfgs[k].c, tri, &centre, &w);
                if (nt == 0)
                    w = INFINITY;
                if (w > worst) {
                    worst = w;
                    wx = px;
                    wy = py;
                }
            }
        int ok = worst <= 10.0 / 3.0 + 1e-9;
        printf("%-14s worst aspect %.6f at x = (%.4f, %.4f)%s\n", cfgs[k].name, worst, wx, wy, ok ? "" : "  FAILED");
        failures += !ok;
    }
    /* Unwarped boxes: every pattern of split sides within 2.5. */
    static const int pos[8][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
    for (int mask = 0; mask < 16; mask++) {
        double v[8][2];
        int n = 0;
        for (int p = 0; p < 8; p++) {
            if ((p & 1) && !(mask & (1 << (p >> 1))))
                continue;
            v[n][0] = pos[p][0] / 2.0;
            v[n][1] = pos[p][1] / 2.0;
            n++;
        }
        int tri[QTM_POLY_MAX][3], centre;
        double w;
        const double c[2] = {0.5, 0.5};
        int nt = qtm_poly_best(n, (const double(*)[2])v, c, tri, &centre, &w);
        int ok = nt > 0 && w <= 2.5 + 1e-12;
        if (!ok)
            printf("unwarped mask %d: worst %.6f FAILED\n", mask, w);
        failures += !ok;
        if (mask == 0 && !(nt == 2 && w == 2.0)) {
            printf("unsplit box must be two isosceles right triangles\n");
            failures++;
        }
    }
    printf("unwarped patterns checked\n");
    return failures ? 1 : 0;
}
