/* Line tokenizer for the text readers (see lexer.h). */
#include "lexer.h"
#include <errno.h>
#include <stdint.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

qtm_status qtm_io_lex_open(qtm_context *ctx, const char *path, int hash_comments, qtm_lexer *lx)
{
    memset(lx, 0, sizeof *lx);
    lx->ctx = ctx;
    lx->path = path;
    lx->hash_comments = hash_comments;
    lx->f = fopen(path, "rb");
    if (!lx->f)
        return qtm__fail(ctx, errno == ENOMEM ? QTM_ERR_NOMEM : QTM_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
    struct stat sb;
    if (fstat(fileno(lx->f), &sb) == 0) {
        if (S_ISDIR(sb.st_mode)) {
            fclose(lx->f);
            lx->f = NULL;
            return qtm__fail(ctx, QTM_ERR_IO, "%s: cannot open: is a directory", path);
        }
        if (S_ISREG(sb.st_mode))
            lx->file_size = (unsigned long long)sb.st_size;
    }
    lx->cap = (size_t)1 << 20;
    lx->buf = malloc(lx->cap + 1);
    if (!lx->buf) {
        fclose(lx->f);
        lx->f = NULL;
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory reading %s", path);
    }
    lx->buf[0] = '\0';
    lx->line = lx->pos = lx->buf;
    return QTM_OK;
}

void qtm_io_lex_close(qtm_lexer *lx)
{
    if (lx->f)
        fclose(lx->f);
    free(lx->buf);
    lx->f = NULL;
    lx->buf = lx->line = lx->pos = NULL;
}

qtm_status qtm_io_lex_error(qtm_lexer *lx, const char *fmt, ...)
{
    char what[QTM_MSG_LEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return qtm__fail(lx->ctx, QTM_ERR_INPUT, "%s:%llu: %s", lx->path, lx->line_no, what);
}

int qtm_io_lex_next_line(qtm_lexer *lx)
{
    if (lx->eof)
        return 0;
    char *nl;
    for (;;) {
        nl = memchr(lx->buf + lx->beg, '\n', lx->end - lx->beg);
        if (nl || lx->src_eof)
            break;
        /* need more data: move the partial line to the front, grow if it fills all */
        if (lx->beg > 0) {
            memmove(lx->buf, lx->buf + lx->beg, lx->end - lx->beg);
            lx->end -= lx->beg;
            lx->beg = 0;
        }
        if (lx->end == lx->cap) {
            if (lx->cap >= ((size_t)1 << 31)) {
                lx->line_no++;
                qtm_io_lex_error(lx, "line longer than 2 GiB");
                return -1;
            }
            char *p = realloc(lx->buf, 2 * lx->cap + 1);
            if (!p) {
                qtm__fail(lx->ctx, QTM_ERR_NOMEM, "%s:%llu: out of memory reading a line",
                          lx->path, lx->line_no + 1);
                return -1;
            }
            lx->buf = p;
            lx->cap *= 2;
        }
        size_t got = fread(lx->buf + lx->end, 1, lx->cap - lx->end, lx->f);
        lx->end += got;
        if (got == 0) {
            if (ferror(lx->f)) {
                qtm__fail(lx->ctx, QTM_ERR_INPUT, "%s:%llu: read error: %s", lx->path,
                          lx->line_no + 1, strerror(errno));
                return -1;
            }
            lx->src_eof = 1;
        }
    }
    char *start = lx->buf + lx->beg;
    size_t len;
    if (nl) {
        len = (size_t)(nl - start);
        lx->beg += len + 1;
    } else {
        len = lx->end - lx->beg; /* last line without a newline */
        if (len == 0) {
            lx->eof = 1;
            lx->buf[0] = '\0';
            lx->line = lx->pos = lx->buf;
            return 0;
        }
        lx->beg = lx->end;
    }
    lx->line_no++;
    if (memchr(start, '\0', len)) {
        qtm_io_lex_error(lx, "NUL byte in a text file (binary data?)");
        return -1;
    }
    if (lx->hash_comments) {
        char *h = memchr(start, '#', len);
        if (h)
            len = (size_t)(h - start);
    }
    while (len > 0 && start[len - 1] == '\r')
        len--;
    start[len] = '\0'; /* overwrites the newline (or the spare byte after the data) */
    lx->line = lx->pos = start;
    return 1;
}

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

int qtm_io_lex_has_token(qtm_lexer *lx)
{
    while (is_space(*lx->pos))
        lx->pos++;
    return *lx->pos != '\0';
}

qtm_status qtm_io_lex_counted_line(qtm_lexer *lx, unsigned long long header_line, long long count,
                                   size_t found, const char *what)
{
    int r = qtm_io_lex_next_data_line(lx);
    if (r < 0)
        return QTM_ERR_INPUT;
    if (r == 0) {
        lx->line_no++;
        return qtm_io_lex_error(lx, "unexpected end of file: the header (line %llu) promised %lld %s, found %zu",
                                header_line, count, what, found);
    }
    return QTM_OK;
}

int qtm_io_lex_next_data_line(qtm_lexer *lx)
{
    for (;;) {
        int r = qtm_io_lex_next_line(lx);
        if (r <= 0)
            return r;
        if (qtm_io_lex_has_token(lx))
            return 1;
    }
}

/* The current token: [start, end), NUL-terminated in place (the separator is
 * overwritten; the position moves past it). */
static char *take_token(qtm_lexer *lx)
{
    if (!qtm_io_lex_has_token(lx))
        return NULL;
    char *s = lx->pos, *e = s;
    while (*e && !is_space(*e))
        e++;
    if (*e) {
        *e = '\0';
        lx->pos = e + 1;
    } else {
        lx->pos = e;
    }
    return s;
}

static void clip(const char *tok, char out[40])
{
    size_t n = strlen(tok);
    if (n < 36) {
        memcpy(out, tok, n + 1);
    } else {
        memcpy(out, tok, 32);
        memcpy(out + 32, "...", 4);
    }
}

qtm_status qtm_io_lex_int(qtm_lexer *lx, const char *what, long long lo, long long hi,
                          long long *out)
{
    char *t = take_token(lx);
    if (!t)
        return qtm_io_lex_error(lx, "missing %s (line ends early)", what);
    const char *s = t;
    int neg = 0;
    if (*s == '+' || *s == '-')
        neg = *s++ == '-';
    if (*s < '0' || *s > '9') {
        char c[40];
        clip(t, c);
        return qtm_io_lex_error(lx, "%s: expected an integer, found '%s'", what, c);
    }
    unsigned long long v = 0;
    int over = 0, nd = 0;
    for (; *s >= '0' && *s <= '9'; s++, nd++) {
        unsigned d = (unsigned)(*s - '0');
        if (nd < 18) { /* 18 digits cannot overflow */
            v = v * 10 + d;
        } else if (over || v > (9223372036854775807ULL - d) / 10) {
            over = 1;
        } else {
            v = v * 10 + d;
        }
    }
    if (*s) {
        char c[40];
        clip(t, c);
        return qtm_io_lex_error(lx, "%s: expected an integer, found '%s'", what, c);
    }
    long long x = neg ? -(long long)v : (long long)v;
    if (over || x < lo || x > hi) {
        char c[40];
        clip(t, c);
        return qtm_io_lex_error(lx, "%s %s is out of range [%lld, %lld]", what, c, lo, hi);
    }
    *out = x;
    return QTM_OK;
}

static const double exact_pow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

double qtm_io_parse_double(const char *s, char **end)
{
    const char *p = s;
    int neg = 0;
    if (*p == '+' || *p == '-')
        neg = *p++ == '-';
    uint64_t m = 0;
    int nd = 0, frac = 0, any = 0;
    while (*p == '0') { /* leading zeros do not count */
        p++;
        any = 1;
    }
    for (; *p >= '0' && *p <= '9'; p++, any = 1)
        if (nd++ < 19)
            m = m * 10 + (uint64_t)(*p - '0');
        else
            goto slow;
    if (*p == '.') {
        p++;
        if (nd == 0)
            while (*p == '0') {
                p++;
                frac++;
                any = 1;
            }
        for (; *p >= '0' && *p <= '9'; p++, any = 1) {
            if (nd++ >= 19)
                goto slow;
            m = m * 10 + (uint64_t)(*p - '0');
            frac++;
        }
    }
    if (!any)
        goto slow;
    int ex = 0;
    if (*p == 'e' || *p == 'E') {
        const char *q = p + 1;
        int eneg = 0;
        if (*q == '+' || *q == '-')
            eneg = *q++ == '-';
        if (*q < '0' || *q > '9')
            goto slow;
        for (; *q >= '0' && *q <= '9'; q++) {
            if (ex > 10000)
                goto slow;
            ex = ex * 10 + (*q - '0');
        }
        ex = eneg ? -ex : ex;
        p = q;
    }
    ex -= frac;
    if (m > (1ULL << 53) || ex < -22 || ex > 22)
        goto slow;
    double v = (double)m;
    v = ex >= 0 ? v * exact_pow10[ex] : v / exact_pow10[-ex];
    if (end)
        *end = (char *)p;
    return neg ? -v : v;
slow:
    return strtod(s, end);
}

qtm_status qtm_io_lex_double(qtm_lexer *lx, const char *what, double *out)
{
    char *t = take_token(lx);
    if (!t)
        return qtm_io_lex_error(lx, "missing %s (line ends early)", what);
    char *end;
    double v = qtm_io_parse_double(t, &end);
    if (end != t && !*end && isfinite(v)) {
        *out = v;
        return QTM_OK;
    }
    errno = 0; /* the messages need strtod's view (errno for overflow) */
    v = strtod(t, &end);
    if (end != t && !*end && isfinite(v)) { /* hexadecimal, long mantissas, ... */
        *out = v;
        return QTM_OK;
    }
    char c[40];
    clip(t, c);
    if (end == t || *end)
        return qtm_io_lex_error(lx, "%s: expected a number, found '%s'", what, c);
    if (isnan(v) || errno != ERANGE)
        return qtm_io_lex_error(lx, "%s is not finite ('%s')", what, c);
    return qtm_io_lex_error(lx, "%s '%s' overflows a double", what, c);
}

const char *qtm_io_lex_word(qtm_lexer *lx, const char *what)
{
    char *t = take_token(lx);
    if (!t)
        qtm_io_lex_error(lx, "missing %s (line ends early)", what);
    return t;
}

qtm_status qtm_io_lex_end(qtm_lexer *lx)
{
    if (qtm_io_lex_has_token(lx)) {
        char c[40];
        clip(lx->pos, c);
        return qtm_io_lex_error(lx, "unexpected trailing data '%s'", c);
    }
    return QTM_OK;
}
