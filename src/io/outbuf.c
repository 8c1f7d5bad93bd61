/* Buffered, atomic (temp + rename) output files and fast number formatting. */
#include "outbuf.h"
#include <errno.h>
#include <float.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* Where writing path ends up: a symlink is followed to its target (up to 40 links,
 * relative ones against the link's directory), so the file the link names is
 * replaced and the link stays a link. Returns a malloc'd path, or NULL out of
 * memory or on a loop (errno ELOOP). */
static char *resolve_target(const char *path)
{
    char *cur = strdup(path);
    for (int hop = 0; cur && hop < 40; hop++) {
        struct stat st;
        if (lstat(cur, &st) != 0 || !S_ISLNK(st.st_mode))
            return cur;
        size_t cap = st.st_size > 0 ? (size_t)st.st_size + 1 : 4096;
        char *to = malloc(cap);
        ssize_t k = to ? readlink(cur, to, cap) : -1;
        if (k < 0 || (size_t)k >= cap) { /* changed under us: stop following */
            free(to);
            return cur;
        }
        to[k] = '\0';
        const char *slash = strrchr(cur, '/');
        if (to[0] == '/' || !slash) {
            free(cur);
            cur = to;
            continue;
        }
        size_t dn = (size_t)(slash - cur) + 1;
        char *next = malloc(dn + (size_t)k + 1);
        if (next) {
            memcpy(next, cur, dn);
            memcpy(next + dn, to, (size_t)k + 1);
        }
        free(to);
        free(cur);
        cur = next;
    }
    if (cur)
        errno = ELOOP;
    free(cur);
    return NULL;
}

static void release(qtm_outbuf *ob)
{
    free(ob->path);
    free(ob->tmp);
    free(ob->buf);
    memset(ob, 0, sizeof *ob);
    ob->fd = -1;
}

static qtm_status open_fail(qtm_context *ctx, qtm_outbuf *ob, const char *path, int e)
{
    release(ob);
    if (e == ENOMEM)
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory opening %s", path);
    return qtm__fail(ctx, QTM_ERR_IO, "%s: cannot create output file: %s", path, strerror(e));
}

qtm_status qtm_io_out_open(qtm_context *ctx, const char *path, qtm_outbuf *ob)
{
    memset(ob, 0, sizeof *ob);
    ob->fd = -1;
    ob->ctx = ctx;
    ob->buf = malloc(QTM_OUTBUF_SIZE);
    errno = ENOMEM;
    if (!ob->buf || !(ob->path = resolve_target(path)))
        return open_fail(ctx, ob, path, errno);
    struct stat st;
    if (stat(ob->path, &st) == 0 && S_ISDIR(st.st_mode)) /* refused before any file is touched */
        return open_fail(ctx, ob, path, EISDIR);
    if (stat(ob->path, &st) == 0 && !S_ISREG(st.st_mode)) {
        /* a device or pipe (a link to /dev/null, a FIFO): written in place, since
         * renaming over it would replace the device; such a write cannot be atomic */
        ob->fd = open(ob->path, O_WRONLY | O_CLOEXEC);
        return ob->fd >= 0 ? QTM_OK : open_fail(ctx, ob, path, errno);
    }
    /* The temporary is a short name in the target's directory (so the rename stays
     * on one file system): the target's name cut to 200 bytes, then .tmpPID.SALT,
     * which fits NAME_MAX (255) whatever the target's length. */
    const char *slash = strrchr(ob->path, '/');
    size_t dn = slash ? (size_t)(slash - ob->path) + 1 : 0, bn = strlen(ob->path + dn);
    if (bn > 200)
        bn = 200;
    if (!(ob->tmp = malloc(dn + bn + 64)))
        return open_fail(ctx, ob, path, ENOMEM);
    int e = 0;
    for (int attempt = 0; attempt < 100; attempt++) {
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        unsigned long salt = (unsigned long)ts.tv_nsec ^ ((unsigned long)(uintptr_t)ob >> 4) ^
                             ((unsigned long)attempt * 2654435761u);
        snprintf(ob->tmp, dn + bn + 64, "%.*s.tmp%ld.%lx", (int)(dn + bn), ob->path, (long)getpid(),
                 salt & 0xffffffUL);
        ob->fd = open(ob->tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (ob->fd >= 0)
            return QTM_OK;
        e = errno;
        if (e != EEXIST)
            break;
    }
    return open_fail(ctx, ob, path, e);
}

void qtm_io_out_expect(qtm_outbuf *ob, unsigned long long bytes) { ob->expected = bytes; }

void qtm_io_out_flush(qtm_outbuf *ob)
{
    if (!ob->failed && ob->ctx && ob->ctx->progress) {
        double f = ob->expected ? (double)ob->written / (double)ob->expected : 0.0;
        if (qtm__progress(ob->ctx, "write", f > 1.0 ? 1.0 : f)) {
            ob->failed = 1;
            ob->cancelled = 1;
        }
    }
    size_t off = 0;
    while (!ob->failed && off < ob->len) {
        ssize_t w = write(ob->fd, ob->buf + off, ob->len - off);
        if (w < 0) {
            if (errno == EINTR)
                continue;
            ob->failed = 1;
            ob->err = errno;
            break;
        }
        off += (size_t)w;
    }
    ob->written += off;
    ob->len = 0;
}

void qtm_io_out_mem(qtm_outbuf *ob, const char *s, size_t n)
{
    while (n > 0) {
        if (ob->len == QTM_OUTBUF_SIZE)
            qtm_io_out_flush(ob);
        size_t k = QTM_OUTBUF_SIZE - ob->len;
        if (k > n)
            k = n;
        memcpy(ob->buf + ob->len, s, k);
        ob->len += k;
        s += k;
        n -= k;
    }
}

void qtm_io_out_str(qtm_outbuf *ob, const char *s) { qtm_io_out_mem(ob, s, strlen(s)); }

void qtm_io_out_abort(qtm_outbuf *ob)
{
    if (!ob->buf)
        return;
    if (ob->fd >= 0)
        close(ob->fd);
    if (ob->tmp)
        unlink(ob->tmp);
    release(ob);
}

qtm_status qtm_io_out_finish(qtm_context *ctx, qtm_outbuf *ob)
{
    qtm_io_out_flush(ob);
    int e = ob->failed ? ob->err : 0;
    if (close(ob->fd) != 0 && !e)
        e = errno;
    ob->fd = -1;
    if (ob->cancelled) {
        qtm_status cst = qtm__fail(ctx, QTM_ERR_CANCELLED, "%s: writing cancelled", ob->path);
        qtm_io_out_abort(ob);
        return cst;
    }
    if (!e)
        return QTM_OK;
    qtm_status st = qtm__fail(ctx, e == ENOMEM ? QTM_ERR_NOMEM : QTM_ERR_IO, "%s: cannot write output file: %s",
                              ob->path, strerror(e));
    qtm_io_out_abort(ob);
    return st;
}

qtm_status qtm_io_out_publish(qtm_context *ctx, qtm_outbuf *ob)
{
    qtm_status st = QTM_OK;
    if (ob->tmp && rename(ob->tmp, ob->path) != 0)
        st = qtm__fail(ctx, QTM_ERR_IO, "%s: cannot write output file: %s", ob->path, strerror(errno));
    else if (ob->tmp) {
        free(ob->tmp); /* renamed: nothing to remove any more */
        ob->tmp = NULL;
    }
    qtm_io_out_abort(ob);
    return st;
}

qtm_status qtm_io_out_commit(qtm_context *ctx, qtm_outbuf *ob)
{
    qtm_status st = qtm_io_out_finish(ctx, ob);
    return st != QTM_OK ? st : qtm_io_out_publish(ctx, ob);
}

/* ---- number formatting ------------------------------------------------------------ */

static const char digits2[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

char *qtm_io_fmt_u64(char *p, uint64_t v)
{
    char tmp[24];
    char *e = tmp + sizeof tmp, *s = e;
    while (v >= 100) {
        unsigned r = (unsigned)(v % 100);
        v /= 100;
        s -= 2;
        memcpy(s, digits2 + 2 * r, 2);
    }
    if (v >= 10) {
        s -= 2;
        memcpy(s, digits2 + 2 * v, 2);
    } else {
        *--s = (char)('0' + v);
    }
    size_t n = (size_t)(e - s);
    memcpy(p, s, n);
    return p + n;
}

char *qtm_io_fmt_i64(char *p, int64_t v)
{
    if (v < 0) {
        *p++ = '-';
        return qtm_io_fmt_u64(p, (uint64_t)0 - (uint64_t)v);
    }
    return qtm_io_fmt_u64(p, (uint64_t)v);
}

static const double pow10tab[18] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,
                                    1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17};

#if defined(__SIZEOF_INT128__) && LDBL_MANT_DIG >= 64
__extension__ typedef unsigned __int128 u128;

/* 1 when strtod reads the decimal N * 10^-k back as a = M * 2^E (M in [2^52, 2^53)):
 * N * 10^-k must lie within the rounding interval of a (ties go to even M). Exact:
 * everything is scaled by 10^k * 2^(2-E) into 128-bit integers (needs 2-E <= 64 and
 * N < 10^17, i.e. a >= 1e-3, and k <= 19). */
static int reads_back(uint64_t n, int k, uint64_t m, int e)
{
    int s = 2 - e;
    u128 p10 = 1;
    for (int i = 0; i < k; i++)
        p10 *= 10;
    u128 x = (u128)n << s;
    u128 am = ((u128)m * p10) << 2;
    u128 up = am + 2 * p10;
    u128 lo = am - (m == (1ULL << 52) ? p10 : 2 * p10);
    if (x > lo && x < up)
        return 1;
    return (x == lo || x == up) && (m % 2 == 0);
}

/* Writes n (p digits) scaled by 10^-k, for 0 < a < 2^53. */
static char *put_fixed(char *p, int neg, uint64_t n, int k)
{
    if (neg)
        *p++ = '-';
    while (k > 0 && n % 10 == 0) {
        n /= 10;
        k--;
    }
    char dig[24];
    char *de = qtm_io_fmt_u64(dig, n);
    int nd = (int)(de - dig);
    if (k == 0) {
        memcpy(p, dig, (size_t)nd);
        return p + nd;
    }
    if (nd > k) {
        memcpy(p, dig, (size_t)(nd - k));
        p += nd - k;
        *p++ = '.';
        memcpy(p, dig + nd - k, (size_t)k);
        return p + k;
    }
    *p++ = '0';
    *p++ = '.';
    for (int z = nd; z < k; z++)
        *p++ = '0';
    memcpy(p, dig, (size_t)nd);
    return p + nd;
}

/* Shortest of 16 or 17 significant digits that reads back exactly, for
 * 1e-3 <= |d| < 2^53; NULL if it cannot decide (caller falls back to printf). */
static char *fmt_digits16_17(char *p, double d)
{
    double a = fabs(d);
    int e2;
    double fr = frexp(a, &e2); /* a = fr * 2^e2, fr in [0.5, 1) */
    uint64_t m = (uint64_t)ldexp(fr, 53);
    int e = e2 - 53;
    if (2 - e > 64 || e > 0)
        return NULL;
    int e10 = (int)floor(log10(a));
    for (int pd = 16; pd <= 17; pd++) {
        int k = pd - 1 - e10;
        if (k < 0 || k > 19)
            return NULL;
        long double pk = 1.0L;
        for (int i = 0; i < k; i++)
            pk *= 10.0L;
        long double sv = (long double)a * pk; /* relative error <= 2^-64 */
        long double fl = floorl(sv);
        uint64_t c = (uint64_t)fl;
        uint64_t first = (sv - fl) < 0.5L ? c : c + 1, second = first == c ? c + 1 : c;
        uint64_t cand[3] = {first, second, first == c ? c - 1 : c + 2};
        for (int i = 0; i < 3; i++)
            if (cand[i] > 0 && reads_back(cand[i], k, m, e))
                return put_fixed(p, d < 0, cand[i], k);
    }
    return NULL;
}
#endif

char *qtm_io_fmt_double(char *p, double d)
{
    if (d == 0.0) {
        if (signbit(d))
            *p++ = '-';
        *p++ = '0';
        return p;
    }
    double a = fabs(d);
    if (a >= 1e-5 && a < 9007199254740992.0) {
        /* Smallest k with d == N / 10^k for an integer |N| < 2^53: both N and 10^k are
         * exact doubles and IEEE division rounds correctly, as does strtod, so the
         * decimal N * 10^-k reads back as exactly d. */
        for (int k = 0; k < 18; k++) {
            double s = a * pow10tab[k];
            if (s >= 9007199254740992.0)
                break;
            double r = nearbyint(s);
            if (r / pow10tab[k] == a) {
                uint64_t nn = (uint64_t)r;
                if (d < 0)
                    *p++ = '-';
                char dig[24];
                char *de = qtm_io_fmt_u64(dig, nn);
                int nd = (int)(de - dig);
                if (k == 0) {
                    memcpy(p, dig, (size_t)nd);
                    return p + nd;
                }
                if (nd > k) {
                    memcpy(p, dig, (size_t)(nd - k));
                    p += nd - k;
                    *p++ = '.';
                    memcpy(p, dig + nd - k, (size_t)k);
                    return p + k;
                }
                *p++ = '0';
                *p++ = '.';
                for (int z = nd; z < k; z++)
                    *p++ = '0';
                memcpy(p, dig, (size_t)nd);
                return p + nd;
            }
        }
    }
#if defined(__SIZEOF_INT128__) && LDBL_MANT_DIG >= 64
    if (a >= 1e-3 && a < 9007199254740992.0) {
        char *q = fmt_digits16_17(p, d);
        if (q)
            return q;
    }
#endif
    int n = snprintf(p, 32, "%.17g", d);
    return p + (n > 0 ? n : 0);
}
