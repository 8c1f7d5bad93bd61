/* Line tokenizer for the text readers (see lexer.h). */
#include "lexer.h"
#include <errno.h>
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
        return qtm__fail(ctx, QTM_ERR_INPUT, "%s: cannot open: %s", path, strerror(errno));
    struct stat sb;
    if (fstat(fileno(lx->f), &sb) == 0) {
        if (S_ISDIR(sb.st_mode)) {
            fclose(lx->f);
            lx->f = NULL;
            return qtm__fail(ctx, QTM_ERR_INPUT, "%s: cannot open: is a directory", path);
        }
        if (S_ISREG(sb.st_mode))
            lx->file_size = (unsigned long long)sb.st_size;
    }
    setvbuf(lx->f, NULL, _IOFBF, 1 << 20);
    lx->cap = 256;
    lx->line = malloc(lx->cap);
    if (!lx->line) {
        fclose(lx->f);
        lx->f = NULL;
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory reading %s", path);
    }
    lx->line[0] = '\0';
    lx->pos = lx->line;
    return QTM_OK;
}

void qtm_io_lex_close(qtm_lexer *lx)
{
    if (lx->f)
        fclose(lx->f);
    free(lx->line);
    lx->f = NULL;
    lx->line = NULL;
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
    errno = 0;
    ssize_t n = getline(&lx->line, &lx->cap, lx->f);
    if (n < 0) {
        if (ferror(lx->f)) {
            int e = errno;
            if (e == ENOMEM || e == EOVERFLOW) {
                qtm__fail(lx->ctx, QTM_ERR_NOMEM, "%s:%llu: out of memory reading a line",
                          lx->path, lx->line_no + 1);
                return -1;
            }
            qtm__fail(lx->ctx, QTM_ERR_INPUT, "%s:%llu: read error: %s", lx->path,
                      lx->line_no + 1, strerror(e));
            return -1;
        }
        lx->eof = 1;
        if (lx->line)
            lx->line[0] = '\0';
        lx->pos = lx->line;
        return 0;
    }
    lx->line_no++;
    size_t len = (size_t)n;
    if (memchr(lx->line, '\0', len)) {
        qtm_io_lex_error(lx, "NUL byte in a text file (binary data?)");
        return -1;
    }
    if (lx->hash_comments) {
        char *h = memchr(lx->line, '#', len);
        if (h)
            len = (size_t)(h - lx->line);
    }
    while (len > 0 && (lx->line[len - 1] == '\n' || lx->line[len - 1] == '\r'))
        len--;
    lx->line[len] = '\0';
    lx->pos = lx->line;
    return 1;
}

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

int qtm_io_lex_has_token(qtm_lexer *lx)
{
    while (is_space(*lx->pos))
        lx->pos++;
    return *lx->pos != '\0';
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
    int over = 0;
    for (; *s >= '0' && *s <= '9'; s++) {
        unsigned d = (unsigned)(*s - '0');
        if (v > (9223372036854775807ULL - d) / 10)
            over = 1;
        else
            v = v * 10 + d;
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

qtm_status qtm_io_lex_double(qtm_lexer *lx, const char *what, double *out)
{
    char *t = take_token(lx);
    if (!t)
        return qtm_io_lex_error(lx, "missing %s (line ends early)", what);
    char *end;
    errno = 0;
    double v = strtod(t, &end);
    char c[40];
    clip(t, c);
    if (end == t || *end)
        return qtm_io_lex_error(lx, "%s: expected a number, found '%s'", what, c);
    if (!isfinite(v)) {
        if (isnan(v) || !(errno == ERANGE))
            return qtm_io_lex_error(lx, "%s is not finite ('%s')", what, c);
        return qtm_io_lex_error(lx, "%s '%s' overflows a double", what, c);
    }
    *out = v;
    return QTM_OK;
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
