/* Exact predicates: floating-point filters with proven error bounds, and an exact
 * fallback in fixed-capacity signed big integers.
 *
 * The exact path. A finite double x is m * 2^e with an odd (or zero) integer m of at
 * most 53 bits. Given the k doubles a predicate reads, let E be the smallest such e
 * among the non-zero ones; then every input is the integer m * 2^(e - E) times the
 * common factor 2^E. A polynomial predicate of degree g is 2^(gE) times the same
 * polynomial in those integers, so its sign is the sign of an integer expression that
 * we evaluate exactly. The integers are at most 53 + (1024 + 1074) bits long, so degree
 * 4 (incircle) needs at most ~8.6e3 bits: BIG_LIMBS 32-bit limbs. The cost grows with
 * the spread of exponents among the inputs, not with their magnitude: inputs near 1e12
 * with fine structure at 1e-3 need about 100-bit integers.
 *
 * The filters follow the forward error analysis of Shewchuk (1997, "Adaptive precision
 * floating-point arithmetic and fast robust geometric predicates", error bounds
 * ccwerrboundA and iccerrboundA), with explicit guards for underflow and overflow,
 * which that analysis excludes; when a guard trips, the exact path decides. */
#include "predicates.h"
#include <math.h>
#include <stdint.h>
#include <string.h>

/* ---- fixed-capacity signed big integers ---------------------------------------- */

#define BIG_LIMBS 280 /* 8960 bits */

typedef struct big {
    int n;          /* limbs in use; 0 means the value 0 */
    int neg;        /* 1 when negative (never set for 0) */
    uint32_t d[BIG_LIMBS];
} big;

static void big_trim(big *x)
{
    while (x->n > 0 && x->d[x->n - 1] == 0)
        x->n--;
    if (x->n == 0)
        x->neg = 0;
}

/* |x| <=> |y| */
static int mag_cmp(const big *x, const big *y)
{
    if (x->n != y->n)
        return x->n < y->n ? -1 : 1;
    for (int i = x->n - 1; i >= 0; i--)
        if (x->d[i] != y->d[i])
            return x->d[i] < y->d[i] ? -1 : 1;
    return 0;
}

/* r = |x| + |y| (r may alias neither). */
static void mag_add(big *r, const big *x, const big *y)
{
    int n = x->n > y->n ? x->n : y->n;
    uint64_t carry = 0;
    for (int i = 0; i < n; i++) {
        uint64_t s = carry;
        if (i < x->n)
            s += x->d[i];
        if (i < y->n)
            s += y->d[i];
        r->d[i] = (uint32_t)s;
        carry = s >> 32;
    }
    r->n = n;
    if (carry)
        r->d[r->n++] = (uint32_t)carry;
}

/* r = |x| - |y|, requires |x| >= |y|. */
static void mag_sub(big *r, const big *x, const big *y)
{
    int64_t borrow = 0;
    for (int i = 0; i < x->n; i++) {
        int64_t s = (int64_t)x->d[i] - borrow - (i < y->n ? (int64_t)y->d[i] : 0);
        borrow = s < 0;
        r->d[i] = (uint32_t)(s + (borrow ? ((int64_t)1 << 32) : 0));
    }
    r->n = x->n;
}

/* r = x + (negate_y ? -y : y). r must not alias x or y. */
static void big_addsub(big *r, const big *x, const big *y, int negate_y)
{
    int yneg = y->n ? (y->neg ^ negate_y) : 0;
    if (x->neg == yneg) {
        mag_add(r, x, y);
        r->neg = x->neg;
    } else if (mag_cmp(x, y) >= 0) {
        mag_sub(r, x, y);
        r->neg = x->neg;
    } else {
        mag_sub(r, y, x);
        r->neg = yneg;
    }
    big_trim(r);
}

/* r = x * y. r must not alias x or y. */
static void big_mul(big *r, const big *x, const big *y)
{
    if (x->n == 0 || y->n == 0) {
        r->n = 0;
        r->neg = 0;
        return;
    }
    int n = x->n + y->n;
    memset(r->d, 0, (size_t)n * sizeof r->d[0]);
    for (int i = 0; i < x->n; i++) {
        uint64_t carry = 0, xi = x->d[i];
        for (int j = 0; j < y->n; j++) {
            uint64_t t = xi * y->d[j] + r->d[i + j] + carry;
            r->d[i + j] = (uint32_t)t;
            carry = t >> 32;
        }
        r->d[i + y->n] = (uint32_t)carry;
    }
    r->n = n;
    r->neg = x->neg ^ y->neg;
    big_trim(r);
}

static int big_sign(const big *x)
{
    return x->n == 0 ? 0 : (x->neg ? -1 : 1);
}

/* Converts k finite doubles to big integers sharing one power-of-two scale. */
static void big_from_doubles(int k, const double *v, big *out)
{
    int64_t m[16];
    int e[16], emin = 0, any = 0;
    for (int i = 0; i < k; i++) {
        int ex;
        double f = frexp(v[i], &ex); /* v = f * 2^ex, 0.5 <= |f| < 1 */
        m[i] = (int64_t)ldexp(f, 53);
        e[i] = ex - 53;
        if (m[i] == 0)
            continue;
        while ((m[i] & 1) == 0) {
            m[i] /= 2;
            e[i]++;
        }
        if (!any || e[i] < emin)
            emin = e[i];
        any = 1;
    }
    for (int i = 0; i < k; i++) {
        big *b = &out[i];
        b->n = 0;
        b->neg = 0;
        if (m[i] == 0)
            continue;
        uint64_t mag = (uint64_t)(m[i] < 0 ? -m[i] : m[i]);
        int sh = e[i] - emin;
        int limb = sh / 32, bit = sh % 32;
        memset(b->d, 0, (size_t)(limb + 3) * sizeof b->d[0]);
        /* mag < 2^53, shifted by bit < 32: fits in 85 bits = 3 limbs */
        uint64_t lo = (mag << bit);
        uint64_t hi = bit ? (mag >> (64 - bit)) : 0;
        b->d[limb] = (uint32_t)lo;
        b->d[limb + 1] = (uint32_t)(lo >> 32);
        b->d[limb + 2] = (uint32_t)hi;
        b->n = limb + 3;
        b->neg = m[i] < 0;
        big_trim(b);
    }
}

/* ---- orient2d ------------------------------------------------------------------ */

static const double EPS = 0x1p-53; /* half an ulp of 1: the unit roundoff */

static int orient2d_exact(const double a[2], const double b[2], const double c[2])
{
    double v[6] = {a[0], a[1], b[0], b[1], c[0], c[1]};
    big in[6], acx, bcy, acy, bcx, l, r, det;
    big_from_doubles(6, v, in);
    big_addsub(&acx, &in[0], &in[4], 1);
    big_addsub(&bcy, &in[3], &in[5], 1);
    big_addsub(&acy, &in[1], &in[5], 1);
    big_addsub(&bcx, &in[2], &in[4], 1);
    big_mul(&l, &acx, &bcy);
    big_mul(&r, &acy, &bcx);
    big_addsub(&det, &l, &r, 1);
    return big_sign(&det);
}

int qtm_pred_orient2d(const double a[2], const double b[2], const double c[2])
{
    double detleft = (a[0] - c[0]) * (b[1] - c[1]);
    double detright = (a[1] - c[1]) * (b[0] - c[0]);
    double det = detleft - detright;
    double detsum = fabs(detleft) + fabs(detright);
    /* Shewchuk's bound holds when no product underflows or overflows. Below 2^-900 a
     * product may have lost bits to underflow (absolute error up to 2^-1075, which the
     * relative bound does not cover); we send that range to the exact path. The
     * absolute term 2^-1060 covers the subnormal rounding of a product that is small
     * next to the other one. NaN or Inf (overflow) fail the comparisons below. */
    if (detsum >= 0x1p-900 && detsum <= 0x1p1020) {
        double errbound = (3.0 + 16.0 * EPS) * EPS * detsum + 0x1p-1060;
        if (det > errbound)
            return 1;
        if (-det > errbound)
            return -1;
    }
    return orient2d_exact(a, b, c);
}

/* ---- incircle ------------------------------------------------------------------ */

static int incircle_exact(const double a[2], const double b[2], const double c[2],
                          const double d[2])
{
    double v[8] = {a[0], a[1], b[0], b[1], c[0], c[1], d[0], d[1]};
    big in[8], dx[3], dy[3], lift[3], t1, t2, minor, term, acc, acc2;
    big_from_doubles(8, v, in);
    for (int i = 0; i < 3; i++) {
        big_addsub(&dx[i], &in[2 * i], &in[6], 1);
        big_addsub(&dy[i], &in[2 * i + 1], &in[7], 1);
        big_mul(&t1, &dx[i], &dx[i]);
        big_mul(&t2, &dy[i], &dy[i]);
        big_addsub(&lift[i], &t1, &t2, 0);
    }
    acc.n = 0;
    acc.neg = 0;
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        big_mul(&t1, &dx[j], &dy[k]);
        big_mul(&t2, &dx[k], &dy[j]);
        big_addsub(&minor, &t1, &t2, 1);
        big_mul(&term, &lift[i], &minor);
        big_addsub(&acc2, &acc, &term, 0);
        acc = acc2;
    }
    return big_sign(&acc);
}

static int in_filter_range(double x)
{
    double m = fabs(x);
    return m == 0.0 || (m >= 0x1p-240 && m <= 0x1p240);
}

int qtm_pred_incircle(const double a[2], const double b[2], const double c[2],
                      const double d[2])
{
    double adx = a[0] - d[0], ady = a[1] - d[1];
    double bdx = b[0] - d[0], bdy = b[1] - d[1];
    double cdx = c[0] - d[0], cdy = c[1] - d[1];
    /* With every difference 0 or in [2^-240, 2^240] no product below underflows
     * (products of two are >= 2^-480; a non-zero difference of two such products is a
     * multiple of their ulp, >= 2^-532, and times a lift >= 2^-480 stays normal) and
     * nothing overflows (< 2^967), so Shewchuk's relative bound applies as is. */
    if (in_filter_range(adx) && in_filter_range(ady) && in_filter_range(bdx) &&
        in_filter_range(bdy) && in_filter_range(cdx) && in_filter_range(cdy)) {
        double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
        double cdxady = cdx * ady, adxcdy = adx * cdy;
        double adxbdy = adx * bdy, bdxady = bdx * ady;
        double alift = adx * adx + ady * ady;
        double blift = bdx * bdx + bdy * bdy;
        double clift = cdx * cdx + cdy * cdy;
        double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) +
                     clift * (adxbdy - bdxady);
        double permanent = (fabs(bdxcdy) + fabs(cdxbdy)) * alift +
                           (fabs(cdxady) + fabs(adxcdy)) * blift +
                           (fabs(adxbdy) + fabs(bdxady)) * clift;
        double errbound = (10.0 + 96.0 * EPS) * EPS * permanent;
        if (det > errbound)
            return 1;
        if (-det > errbound)
            return -1;
    }
    return incircle_exact(a, b, c, d);
}

/* ---- orient3d ------------------------------------------------------------------ */

/* Shewchuk's determinant | a-d ; b-d ; c-d |, whose sign is the opposite of ours. */
static int orient3d_exact(const double a[3], const double b[3], const double c[3], const double d[3])
{
    double v[12] = {a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2], d[0], d[1], d[2]};
    big in[12], df[3][3], t1, t2, minor, term, acc, acc2;
    big_from_doubles(12, v, in);
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++)
            big_addsub(&df[i][k], &in[3 * i + k], &in[9 + k], 1);
    acc.n = 0;
    acc.neg = 0;
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        /* z_i * (x_j y_k - x_k y_j) */
        big_mul(&t1, &df[j][0], &df[k][1]);
        big_mul(&t2, &df[k][0], &df[j][1]);
        big_addsub(&minor, &t1, &t2, 1);
        big_mul(&term, &df[i][2], &minor);
        big_addsub(&acc2, &acc, &term, 0);
        acc = acc2;
    }
    return -big_sign(&acc);
}

static int in_filter_range3(double x)
{
    double m = fabs(x);
    return m == 0.0 || (m >= 0x1p-160 && m <= 0x1p160);
}

int qtm_pred_orient3d(const double a[3], const double b[3], const double c[3], const double d[3])
{
    double adx = a[0] - d[0], ady = a[1] - d[1], adz = a[2] - d[2];
    double bdx = b[0] - d[0], bdy = b[1] - d[1], bdz = b[2] - d[2];
    double cdx = c[0] - d[0], cdy = c[1] - d[1], cdz = c[2] - d[2];
    /* every difference 0 or in [2^-160, 2^160]: products of three stay normal and
     * finite, so Shewchuk's relative bound o3derrboundA holds as is */
    if (in_filter_range3(adx) && in_filter_range3(ady) && in_filter_range3(adz) && in_filter_range3(bdx) &&
        in_filter_range3(bdy) && in_filter_range3(bdz) && in_filter_range3(cdx) && in_filter_range3(cdy) &&
        in_filter_range3(cdz)) {
        double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
        double cdxady = cdx * ady, adxcdy = adx * cdy;
        double adxbdy = adx * bdy, bdxady = bdx * ady;
        double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
        double permanent = (fabs(bdxcdy) + fabs(cdxbdy)) * fabs(adz) + (fabs(cdxady) + fabs(adxcdy)) * fabs(bdz) +
                           (fabs(adxbdy) + fabs(bdxady)) * fabs(cdz);
        double errbound = (7.0 + 56.0 * EPS) * EPS * permanent;
        if (det > errbound)
            return -1;
        if (-det > errbound)
            return 1;
    }
    return orient3d_exact(a, b, c, d);
}

/* ---- segments ------------------------------------------------------------------ */

static int same_point(const double a[2], const double b[2])
{
    return a[0] == b[0] && a[1] == b[1];
}

/* For p known to be collinear with a != b: the coordinate axis along which the line
 * through a and b is injective. */
static int line_axis(const double a[2], const double b[2])
{
    return a[0] != b[0] ? 0 : 1;
}

int qtm_pred_on_segment(const double a[2], const double b[2], const double p[2])
{
    if (same_point(a, b))
        return same_point(a, p);
    if (qtm_pred_orient2d(a, b, p) != 0)
        return 0;
    int k = line_axis(a, b);
    double lo = fmin(a[k], b[k]), hi = fmax(a[k], b[k]);
    return lo <= p[k] && p[k] <= hi;
}

int qtm_pred_on_segment_interior(const double a[2], const double b[2], const double p[2])
{
    if (same_point(a, b))
        return 0;
    if (qtm_pred_orient2d(a, b, p) != 0)
        return 0;
    int k = line_axis(a, b);
    double lo = fmin(a[k], b[k]), hi = fmax(a[k], b[k]);
    return lo < p[k] && p[k] < hi;
}

qtm_segx qtm_pred_segments(const double a[2], const double b[2], const double c[2],
                           const double d[2])
{
    int pab = same_point(a, b), pcd = same_point(c, d);
    if (pab && pcd)
        return same_point(a, c) ? QTM_SEGX_TOUCH : QTM_SEGX_DISJOINT;
    if (pab)
        return qtm_pred_on_segment(c, d, a) ? QTM_SEGX_TOUCH : QTM_SEGX_DISJOINT;
    if (pcd)
        return qtm_pred_on_segment(a, b, c) ? QTM_SEGX_TOUCH : QTM_SEGX_DISJOINT;
    int o1 = qtm_pred_orient2d(a, b, c), o2 = qtm_pred_orient2d(a, b, d);
    if (o1 == 0 && o2 == 0) {
        /* all four collinear: compare the intervals along an injective axis */
        int k = line_axis(a, b);
        double lo = fmax(fmin(a[k], b[k]), fmin(c[k], d[k]));
        double hi = fmin(fmax(a[k], b[k]), fmax(c[k], d[k]));
        if (lo < hi)
            return QTM_SEGX_OVERLAP;
        return lo == hi ? QTM_SEGX_TOUCH : QTM_SEGX_DISJOINT;
    }
    if (o1 * o2 > 0)
        return QTM_SEGX_DISJOINT;
    int o3 = qtm_pred_orient2d(c, d, a), o4 = qtm_pred_orient2d(c, d, b);
    if (o3 * o4 > 0)
        return QTM_SEGX_DISJOINT;
    if (o1 && o2 && o3 && o4)
        return QTM_SEGX_PROPER;
    /* one endpoint lies on the other segment's line, and the other segment separates
     * (weakly) the first's endpoints: that endpoint is the single common point */
    return QTM_SEGX_TOUCH;
}

/* ---- horizontal ray crossings --------------------------------------------------- */

static int xcross_exact(const double a1[2], const double b1[2], const double a2[2],
                        const double b2[2], double y)
{
    double v[9] = {a1[0], a1[1], b1[0], b1[1], a2[0], a2[1], b2[0], b2[1], y};
    big in[9], t1, t2, n1, n2, d1, d2, p, q, r;
    big_from_doubles(9, v, in);
    /* N_i = a.x (b.y - y) + b.x (y - a.y), D_i = b.y - a.y > 0, x_i = N_i / D_i */
    big *ax[2] = {&in[0], &in[4]}, *ay[2] = {&in[1], &in[5]};
    big *bx[2] = {&in[2], &in[6]}, *by[2] = {&in[3], &in[7]};
    big *nn[2] = {&n1, &n2}, *dd[2] = {&d1, &d2};
    for (int i = 0; i < 2; i++) {
        big_addsub(&r, by[i], &in[8], 1);
        big_mul(&t1, ax[i], &r);
        big_addsub(&r, &in[8], ay[i], 1);
        big_mul(&t2, bx[i], &r);
        big_addsub(nn[i], &t1, &t2, 0);
        big_addsub(dd[i], by[i], ay[i], 1);
    }
    big_mul(&p, &n1, &d2);
    big_mul(&q, &n2, &d1);
    big_addsub(&r, &p, &q, 1);
    int s = big_sign(&r);
    if (s)
        return s;
    /* same crossing at y: compare dx/dy = (b.x - a.x) / D */
    big_addsub(&t1, bx[0], ax[0], 1);
    big_addsub(&t2, bx[1], ax[1], 1);
    big_mul(&p, &t1, &d2);
    big_mul(&q, &t2, &d1);
    big_addsub(&r, &p, &q, 1);
    return big_sign(&r);
}

static int in_xcross_range(double x)
{
    double m = fabs(x);
    return m == 0.0 || (m >= 0x1p-500 && m <= 0x1p500);
}

/* x where the segment crosses height y, and a bound on its rounding error. */
static double xcross_approx(const double a[2], const double b[2], double y, double *err)
{
    double t = (y - a[1]) / (b[1] - a[1]);
    double x = a[0] + t * (b[0] - a[0]);
    /* t carries <= 3 roundings, the product and differences 2 more, the sum 1: the
     * error is below 8 eps (|a.x| + |b.x - a.x|) <= 16 eps (|a.x| + |b.x|), plus an
     * absolute 2^-560 for a subnormal t (coordinates are within [2^-500, 2^500]). */
    *err = 2.0e-15 * (fabs(a[0]) + fabs(b[0])) + 0x1p-560;
    return x;
}

int qtm_pred_cmp_xcross(const double a1[2], const double b1[2], const double a2[2],
                        const double b2[2], double y)
{
    const double *all[4] = {a1, b1, a2, b2};
    int ok = in_xcross_range(y);
    for (int i = 0; i < 4 && ok; i++)
        ok = in_xcross_range(all[i][0]) && in_xcross_range(all[i][1]);
    if (ok) {
        double e1, e2;
        double x1 = xcross_approx(a1, b1, y, &e1);
        double x2 = xcross_approx(a2, b2, y, &e2);
        double diff = x1 - x2, bound = (e1 + e2) * (1.0 + 8.0 * EPS);
        if (diff > bound)
            return 1;
        if (-diff > bound)
            return -1;
    }
    return xcross_exact(a1, b1, a2, b2, y);
}
