/* DataArray contents of VTK XML files (see vtu_data.h): ASCII numbers, and the values
 * of binary blocks (vtu_binary.c) in their type and byte order. */
#include "lexer.h"
#include "vtu_data.h"
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct vtype {
    const char *name;
    unsigned size;
    int is_float, is_signed;
} vtype;

static const vtype types[] = {
    {"Int8", 1, 0, 1},  {"UInt8", 1, 0, 0},  {"Int16", 2, 0, 1},   {"UInt16", 2, 0, 0},
    {"Int32", 4, 0, 1}, {"UInt32", 4, 0, 0}, {"Int64", 8, 0, 1},   {"UInt64", 8, 0, 0},
    {"Float32", 4, 1, 1}, {"Float64", 8, 1, 1},
};
#define NTYPES (sizeof types / sizeof types[0])

int qtm_io_vtu_type(const char *name, size_t len)
{
    for (size_t i = 0; i < NTYPES; i++)
        if (strlen(types[i].name) == len && memcmp(types[i].name, name, len) == 0)
            return (int)i;
    return -1;
}

unsigned long long qtm_io_vtu_line(const qtm_vtu_file *f, const char *p)
{
    unsigned long long line = 1;
    for (const char *q = f->buf; q < p && q < f->buf + f->size; q++)
        line += *q == '\n';
    return line;
}

qtm_status qtm_io_vtu_fail(const qtm_vtu_file *f, const char *p, const char *fmt, ...)
{
    char what[QTM_MSG_LEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return qtm__fail(f->ctx, QTM_ERR_INPUT, "%s:%llu: %s", f->path, qtm_io_vtu_line(f, p), what);
}

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/* One binary value at b as a double (integers converted). */
static double bin_double(const vtype *t, const unsigned char *b, int big)
{
    uint64_t u = qtm_io_vtu_load(b, t->size, big);
    if (t->is_float) {
        if (t->size == 4) {
            uint32_t w = (uint32_t)u;
            float x;
            memcpy(&x, &w, 4);
            return x;
        }
        double x;
        memcpy(&x, &u, 8);
        return x;
    }
    if (t->is_signed && t->size < 8 && (u >> (8 * t->size - 1)))
        return (double)(int64_t)(u | ~(((uint64_t)1 << (8 * t->size)) - 1));
    return t->is_signed ? (double)(int64_t)u : (double)u;
}

/* One binary integer at b (*ok = 0 when a UInt64 does not fit an int64_t). */
static int64_t bin_int(const vtype *t, const unsigned char *b, int big, int *ok)
{
    uint64_t u = qtm_io_vtu_load(b, t->size, big);
    if (t->is_signed && t->size < 8 && (u >> (8 * t->size - 1)))
        return (int64_t)(u | ~(((uint64_t)1 << (8 * t->size)) - 1));
    if (!t->is_signed && u > (uint64_t)INT64_MAX) {
        *ok = 0;
        return 0;
    }
    return (int64_t)u;
}

static qtm_status ascii_values(const qtm_vtu_file *f, const qtm_vtu_array *a, const char *what,
                               size_t count, double *d, int64_t *iv)
{
    const char *p = a->text, *end = a->text_end;
    for (size_t k = 0; k < count; k++) {
        while (p < end && is_space(*p))
            p++;
        if (p == end)
            return qtm_io_vtu_fail(f, p, "%s: %zu values expected, found %zu", what, count, k);
        const char *tok = p;
        char *stop;
        if (d) {
            d[k] = qtm_io_parse_double(tok, &stop);
        } else {
            /* integers: optional sign and decimal digits only */
            const char *q = tok;
            int neg = *q == '-';
            if (*q == '-' || *q == '+')
                q++;
            uint64_t v = 0;
            int digits = 0, over = 0;
            for (; q < end && *q >= '0' && *q <= '9'; q++, digits++) {
                if (v > ((uint64_t)INT64_MAX - (uint64_t)(*q - '0')) / 10)
                    over = 1;
                v = v * 10 + (uint64_t)(*q - '0');
            }
            if (over)
                return qtm_io_vtu_fail(f, tok, "%s: integer out of range", what);
            stop = (char *)(digits ? q : tok);
            iv[k] = neg ? -(int64_t)v : (int64_t)v;
        }
        if (stop == tok || (stop < end && !is_space(*stop))) {
            const char *e = tok;
            while (e < end && !is_space(*e) && e - tok < 30)
                e++;
            return qtm_io_vtu_fail(f, tok, "%s: expected %s, found '%.*s'", what,
                                   d ? "a number" : "an integer", (int)(e - tok), tok);
        }
        p = stop;
    }
    while (p < end && is_space(*p))
        p++;
    if (p < end)
        return qtm_io_vtu_fail(f, p, "%s: more than the %zu values expected", what, count);
    return QTM_OK;
}

qtm_status qtm_io_vtu_values(const qtm_vtu_file *f, const qtm_vtu_array *a, const char *what,
                             size_t count, double *d, int64_t *iv)
{
    const vtype *t = &types[a->type];
    if (iv && t->is_float)
        return qtm_io_vtu_fail(f, a->tag, "%s: type %s, expected an integer type", what, t->name);
    if (a->format == QTM_VTU_ASCII)
        return ascii_values(f, a, what, count, d, iv);
    const unsigned char *data = NULL;
    unsigned char *owned = NULL;
    size_t nbytes = 0;
    qtm_status st = qtm_io_vtu_binary(f, a, what, &data, &nbytes, &owned);
    if (st)
        return st;
    if (nbytes / t->size != count || nbytes % t->size) {
        free(owned);
        return qtm_io_vtu_fail(f, a->tag, "%s: %zu values of %s expected (%zu bytes), the data "
                                          "has %zu bytes", what, count, t->name,
                               count * t->size, nbytes);
    }
    int ok = 1;
    for (size_t k = 0; k < count; k++) {
        if (d)
            d[k] = bin_double(t, data + k * t->size, f->big_endian);
        else
            iv[k] = bin_int(t, data + k * t->size, f->big_endian, &ok);
    }
    free(owned);
    if (!ok)
        return qtm_io_vtu_fail(f, a->tag, "%s: value out of range", what);
    return QTM_OK;
}
