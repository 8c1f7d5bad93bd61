/* Exact 2D orientation: a floating-point filter (Shewchuk's error bound for the
 * straightforward formula) and an exact fallback that expands the determinant into
 * six exact products of input coordinates and sums them without rounding. */
#include "predicates.h"
#include "../geom/predicates.h"
#include <float.h>
#include <math.h>

/* a*b = hi + lo exactly (fma gives the rounding error of the product). */
static void two_prod(double a, double b, double *hi, double *lo)
{
    *hi = a * b;
    *lo = fma(a, b, -*hi);
}

/* Adds x to the nonoverlapping expansion e[0..n-1] (increasing magnitude);
 * returns the new length (zero components removed). Shewchuk's Grow-Expansion. */
static int grow(double *e, int n, double x)
{
    int k = 0;
    double q = x;
    for (int i = 0; i < n; i++) {
        double s = q + e[i];
        double bv = s - q;
        double av = s - bv;
        double err = (q - av) + (e[i] - bv);
        q = s;
        if (err != 0.0)
            e[k++] = err;
    }
    if (q != 0.0)
        e[k++] = q;
    return k;
}

/* The expansion below is exact when no product overflows or underflows: every nonzero
 * coordinate within [1e-140, 1e150]. */
static int in_safe_range(double x)
{
    double ax = fabs(x);
    return ax == 0.0 || (ax >= 1e-140 && ax <= 1e150);
}

static int orient_exact(const double a[2], const double b[2], const double c[2])
{
    if (!(in_safe_range(a[0]) && in_safe_range(a[1]) && in_safe_range(b[0]) &&
          in_safe_range(b[1]) && in_safe_range(c[0]) && in_safe_range(c[1])))
        return qtm_pred_orient2d(a, b, c); /* the library's all-range exact predicate */
    /* det = ax*by - ax*cy - bx*ay + bx*cy + cx*ay - cx*by */
    double t[12];
    two_prod(a[0], b[1], &t[0], &t[1]);
    two_prod(-a[0], c[1], &t[2], &t[3]);
    two_prod(-b[0], a[1], &t[4], &t[5]);
    two_prod(b[0], c[1], &t[6], &t[7]);
    two_prod(c[0], a[1], &t[8], &t[9]);
    two_prod(-c[0], b[1], &t[10], &t[11]);
    double e[16];
    int n = 0;
    for (int i = 0; i < 12; i++)
        n = grow(e, n, t[i]);
    if (n == 0)
        return 0;
    return e[n - 1] > 0 ? 1 : -1; /* the largest component decides the sign */
}

int qtm_check_orient2d(const double a[2], const double b[2], const double c[2])
{
    double l = (b[0] - a[0]) * (c[1] - a[1]);
    double r = (b[1] - a[1]) * (c[0] - a[0]);
    double det = l - r;
    double bound = (3.0 * DBL_EPSILON + 16.0 * DBL_EPSILON * DBL_EPSILON) * (fabs(l) + fabs(r));
    if (det > bound)
        return 1;
    if (-det > bound)
        return -1;
    return orient_exact(a, b, c);
}

/* -sign of the 4x4 determinant | a 1 ; b 1 ; c 1 ; d 1 | (which is -det[b-a; c-a; d-a])
 * from its 24 monomials x_p y_q z_r, each product of three coordinates split exactly
 * into four doubles: exact while no product under- or overflows (coordinates 0 or in
 * [1e-90, 1e90]). */
static int in_safe_range3(double x)
{
    double ax = fabs(x);
    return ax == 0.0 || (ax >= 1e-90 && ax <= 1e90);
}

static int orient3d_exact(const double *P[4])
{
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++)
            if (!in_safe_range3(P[i][k]))
                return qtm_pred_orient3d(P[0], P[1], P[2], P[3]);
    double e[100];
    int n = 0;
    for (int p = 0; p < 4; p++)
        for (int q = 0; q < 4; q++)
            for (int r = 0; r < 4; r++) {
                if (p == q || p == r || q == r)
                    continue;
                int s = 6 - p - q - r;
                int perm[4] = {p, q, r, s}, inv = 0;
                for (int i = 0; i < 4; i++)
                    for (int j = i + 1; j < 4; j++)
                        inv += perm[i] > perm[j];
                double sg = (inv & 1) ? -1.0 : 1.0;
                double h1, l1, a, b, c, d;
                two_prod(sg * P[p][0], P[q][1], &h1, &l1);
                two_prod(h1, P[r][2], &a, &b);
                two_prod(l1, P[r][2], &c, &d);
                n = grow(e, n, a);
                n = grow(e, n, b);
                n = grow(e, n, c);
                n = grow(e, n, d);
            }
    if (n == 0)
        return 0;
    return e[n - 1] > 0 ? -1 : 1; /* det4 > 0 means det[b-a; c-a; d-a] < 0 */
}

int qtm_check_orient3d(const double a[3], const double b[3], const double c[3], const double d[3])
{
    double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];
    double m1 = vy * wz - vz * wy, m2 = vz * wx - vx * wz, m3 = vx * wy - vy * wx;
    double det = ux * m1 + uy * m2 + uz * m3;
    double perm = fabs(ux) * (fabs(vy * wz) + fabs(vz * wy)) + fabs(uy) * (fabs(vz * wx) + fabs(vx * wz)) +
                  fabs(uz) * (fabs(vx * wy) + fabs(vy * wx));
    /* the differences are rounded too: a bound of 16 units of roundoff on the
     * permanent covers them and the 8 further roundings (a loose, safe filter) */
    double bound = 16.0 * DBL_EPSILON * perm;
    if (isfinite(perm) && perm > 1e-250 && perm < 1e250) {
        if (det > bound)
            return 1;
        if (-det > bound)
            return -1;
    }
    const double *P[4] = {a, b, c, d};
    return orient3d_exact(P);
}

int qtm_check_on_open_segment(const double a[2], const double b[2], const double c[2])
{
    if (qtm_check_orient2d(a, b, c) != 0)
        return 0;
    int ax = a[0] != b[0] ? 0 : 1; /* compare along an axis where a and b differ */
    if (a[ax] == b[ax])
        return 0; /* a == b: no open segment */
    double lo = a[ax] < b[ax] ? a[ax] : b[ax];
    double hi = a[ax] < b[ax] ? b[ax] : a[ax];
    return c[ax] > lo && c[ax] < hi;
}
