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
