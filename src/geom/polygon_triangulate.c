/* Min-max aspect ratio triangulation of a small polygon by dynamic programming over
 * sub-chains: best(i, j) = min over k of max(best(i,k), best(k,j), A(i,k,j)), where the
 * triangle (i,k,j) must be counterclockwise and contain no other polygon vertex, so
 * that every chosen diagonal is interior even when warping made the polygon
 * non-convex. O(n^3) with n <= 12. */
#include "polygon_triangulate.h"
#include "tri_quality.h"
#include <math.h>

static double orient(const double a[2], const double b[2], const double c[2])
{
    return qtm_tri_area2(a, b, c);
}

/* Counterclockwise, and no other vertex of the polygon in the closed triangle. */
static int triangle_ok(int n, const double v[][2], int i, int k, int j)
{
    if (!(orient(v[i], v[k], v[j]) > 0.0))
        return 0;
    for (int m = 0; m < n; m++) {
        if (m == i || m == k || m == j)
            continue;
        if (orient(v[i], v[k], v[m]) >= 0.0 && orient(v[k], v[j], v[m]) >= 0.0 &&
            orient(v[j], v[i], v[m]) >= 0.0)
            return 0;
    }
    return 1;
}

double qtm_poly_triangulate(int n, const double v[][2], int tri[][3])
{
    double best[QTM_POLY_MAX][QTM_POLY_MAX];
    signed char arg[QTM_POLY_MAX][QTM_POLY_MAX];
    if (n < 3 || n > QTM_POLY_MAX)
        return INFINITY;
    for (int gap = 1; gap < n; gap++)
        for (int i = 0; i + gap < n; i++) {
            int j = i + gap;
            arg[i][j] = -1;
            if (gap == 1) {
                best[i][j] = 0.0;
                continue;
            }
            best[i][j] = INFINITY;
            for (int k = i + 1; k < j; k++) {
                double w = fmax(best[i][k], best[k][j]);
                if (!(w < best[i][j]) || !triangle_ok(n, v, i, k, j))
                    continue;
                w = fmax(w, qtm_tri_aspect(v[i], v[k], v[j]));
                if (w < best[i][j]) {
                    best[i][j] = w;
                    arg[i][j] = (signed char)k;
                }
            }
        }
    if (!isfinite(best[0][n - 1]))
        return INFINITY;
    qtm_poly_unwind(n, (const signed char(*)[QTM_POLY_MAX])arg, tri);
    return best[0][n - 1];
}

int qtm_poly_unwind(int n, const signed char arg[][QTM_POLY_MAX], int tri[][3])
{
    /* an explicit stack of chains (i, j), each cut at its chosen k */
    int stack[QTM_POLY_MAX][2], sp = 0, nt = 0;
    stack[sp][0] = 0;
    stack[sp][1] = n - 1;
    sp++;
    while (sp > 0) {
        sp--;
        int i = stack[sp][0], j = stack[sp][1];
        if (j - i < 2)
            continue;
        int k = arg[i][j];
        tri[nt][0] = i;
        tri[nt][1] = k;
        tri[nt][2] = j;
        nt++;
        stack[sp][0] = i;
        stack[sp][1] = k;
        sp++;
        stack[sp][0] = k;
        stack[sp][1] = j;
        sp++;
    }
    return nt;
}

double qtm_poly_fan(int n, const double v[][2], const double c[2], int tri[][3])
{
    double worst = 0.0;
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        if (!(orient(c, v[i], v[j]) > 0.0))
            return INFINITY;
        worst = fmax(worst, qtm_tri_aspect(c, v[i], v[j]));
        tri[i][0] = n;
        tri[i][1] = i;
        tri[i][2] = j;
    }
    return worst;
}

int qtm_poly_best(int n, const double v[][2], const double c[2], int tri[][3], int *used_centre,
                  double *worst)
{
    int fan[QTM_POLY_MAX][3];
    double a = qtm_poly_triangulate(n, v, tri);
    double b = qtm_poly_fan(n, v, c, fan);
    *used_centre = 0;
    *worst = a;
    if (b < a * (1.0 - 1e-9)) {
        for (int i = 0; i < n; i++)
            for (int e = 0; e < 3; e++)
                tri[i][e] = fan[i][e];
        *used_centre = 1;
        *worst = b;
        return n;
    }
    return isfinite(a) ? n - 2 : 0;
}
