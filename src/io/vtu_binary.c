/* The binary blocks of VTK XML DataArrays (see vtu_data.h): inline or appended base64,
 * or appended raw bytes; uncompressed (a header with the byte count, then the bytes) or
 * zlib-compressed (vtkZLibDataCompressor: a header with the number of blocks, their
 * uncompressed size, the size of the last one and each compressed size, then the
 * compressed blocks). Base64 may encode the header and the data as one stream or as two
 * streams joined (VTK and meshio do both), so the decoder restarts a group at every
 * '=' padding. */
#include "inflate.h"
#include "vtu_data.h"
#include <stdlib.h>
#include <string.h>

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

static int b64_value(char c)
{
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

/* Decodes base64 from [p, end) into out until at least stop bytes are made or the input
 * ends (out has room for stop + 2). Returns the bytes made, or SIZE_MAX with *bad at a
 * character that is not base64. */
static size_t b64_decode(const char *p, const char *end, unsigned char *out, size_t stop,
                         const char **bad)
{
    size_t n = 0;
    unsigned long acc = 0;
    int k = 0;
    for (; p < end && (n < stop || k > 0); p++) {
        if (is_space(*p))
            continue;
        if (*p == '=') { /* a group ends early: 2 symbols give 1 byte, 3 give 2 */
            if (k < 2) {
                *bad = p;
                return SIZE_MAX;
            }
            out[n++] = (unsigned char)(acc >> (k == 2 ? 4 : 10));
            if (k == 3)
                out[n++] = (unsigned char)(acc >> 2);
            while (p + 1 < end && p[1] == '=')
                p++;
            k = 0;
            acc = 0;
            continue;
        }
        int v = b64_value(*p);
        if (v < 0) {
            *bad = p;
            return SIZE_MAX;
        }
        acc = (acc << 6) | (unsigned long)v;
        if (++k == 4) {
            out[n++] = (unsigned char)(acc >> 16);
            out[n++] = (unsigned char)(acc >> 8);
            out[n++] = (unsigned char)acc;
            k = 0;
            acc = 0;
        }
    }
    if (k == 1) {
        *bad = p;
        return SIZE_MAX;
    }
    if (k >= 2) { /* unpadded tail */
        out[n++] = (unsigned char)(acc >> (k == 2 ? 4 : 10));
        if (k == 3)
            out[n++] = (unsigned char)(acc >> 2);
    }
    return n;
}

uint64_t qtm_io_vtu_load(const unsigned char *b, unsigned size, int big)
{
    uint64_t u = 0;
    for (unsigned i = 0; i < size; i++)
        u |= (uint64_t)b[big ? i : size - 1 - i] << (8 * (size - 1 - i));
    return u;
}

/* Bytes [0, k) of the binary stream of array a, in *bytes: a pointer into the file (raw
 * appended data) or a decoded copy, then also in *owned (to free). */
static qtm_status fetch(const qtm_vtu_file *f, const qtm_vtu_array *a, const char *what, size_t k,
                        const unsigned char **bytes, unsigned char **owned)
{
    const char *p, *end, *bad = NULL;
    *owned = NULL;
    if (a->format == QTM_VTU_APPENDED) {
        if (!f->appended)
            return qtm_io_vtu_fail(f, a->tag, "%s: format=\"appended\" but the file has no "
                                              "<AppendedData>", what);
        if (a->offset > (unsigned long long)(f->appended_end - f->appended))
            return qtm_io_vtu_fail(f, a->tag, "%s: offset %llu is past the end of the "
                                              "appended data", what, a->offset);
        p = f->appended + a->offset;
        end = f->appended_end;
    } else {
        p = a->text;
        end = a->text_end;
    }
    /* k bytes take at least k characters even in base64: this also bounds the memory */
    if (k > (size_t)(end - p))
        return qtm_io_vtu_fail(f, a->tag, "%s: the data ends before its %zu bytes (truncated "
                                          "file or bad header)", what, k);
    if (a->format == QTM_VTU_APPENDED && f->appended_raw) {
        *bytes = (const unsigned char *)p;
        return QTM_OK;
    }
    unsigned char *buf = malloc(k + 3);
    if (!buf)
        return qtm__fail(f->ctx, QTM_ERR_NOMEM, "out of memory reading %s", f->path);
    size_t got = b64_decode(p, end, buf, k, &bad);
    if (got == SIZE_MAX || got < k) {
        free(buf);
        if (got == SIZE_MAX)
            return qtm_io_vtu_fail(f, bad, "%s: '%c' is not base64", what, *bad);
        return qtm_io_vtu_fail(f, a->tag, "%s: the data ends before its %zu bytes (truncated "
                                          "file or bad header)", what, k);
    }
    *bytes = buf;
    *owned = buf;
    return QTM_OK;
}

/* Header word i of the stream at b. */
static uint64_t word(const qtm_vtu_file *f, const unsigned char *b, size_t i)
{
    unsigned hb = f->header64 ? 8 : 4;
    return qtm_io_vtu_load(b + i * hb, hb, f->big_endian);
}

static qtm_status compressed(const qtm_vtu_file *f, const qtm_vtu_array *a, const char *what,
                             const unsigned char **data, size_t *nbytes, unsigned char **owned)
{
    const size_t hb = f->header64 ? 8 : 4;
    const unsigned char *b;
    unsigned char *own;
    qtm_status st = fetch(f, a, what, 3 * hb, &b, &own);
    if (st)
        return st;
    uint64_t nb = word(f, b, 0), bs = word(f, b, 1), last = word(f, b, 2);
    free(own);
    /* deflate makes at most about 1032 bytes of one: a larger claim is a bad header */
    uint64_t limit = (uint64_t)f->size * 1100 + 65536;
    uint64_t lastsz = last ? last : bs;
    if (nb > f->size || (nb && (bs == 0 || bs > limit || last > bs ||
                                nb - 1 > (limit - lastsz) / bs)))
        return qtm_io_vtu_fail(f, a->tag, "%s: bad compression header (%llu blocks of %llu "
                                          "bytes, last %llu)", what, (unsigned long long)nb,
                               (unsigned long long)bs, (unsigned long long)last);
    size_t head = (size_t)(3 + nb) * hb;
    if ((st = fetch(f, a, what, head, &b, &own)))
        return st;
    uint64_t sum = 0;
    for (size_t i = 0; i < nb; i++)
        sum += word(f, b, 3 + i) <= f->size ? word(f, b, 3 + i) : f->size + 1; /* no overflow:
                                                       nb and each term are at most the size */
    free(own);
    if (sum > f->size)
        return qtm_io_vtu_fail(f, a->tag, "%s: compressed sizes larger than the file", what);
    if ((st = fetch(f, a, what, head + (size_t)sum, &b, &own)))
        return st;
    size_t total = nb ? (size_t)((nb - 1) * bs + (last ? last : bs)) : 0;
    unsigned char *out = malloc(total ? total : 1);
    if (!out) {
        free(own);
        return qtm__fail(f->ctx, QTM_ERR_NOMEM, "out of memory reading %s", f->path);
    }
    size_t at = head;
    for (size_t i = 0; i < nb; i++) {
        size_t cs = (size_t)word(f, b, 3 + i), us = i + 1 < nb || !last ? (size_t)bs : (size_t)last;
        const char *err = qtm_io_inflate(b + at, cs, out + i * (size_t)bs, us);
        if (err) {
            free(own);
            free(out);
            return qtm_io_vtu_fail(f, a->tag, "%s: compressed block %zu: %s", what, i, err);
        }
        at += cs;
    }
    free(own);
    *data = out;
    *owned = out;
    *nbytes = total;
    return QTM_OK;
}

qtm_status qtm_io_vtu_binary(const qtm_vtu_file *f, const qtm_vtu_array *a, const char *what,
                             const unsigned char **data, size_t *nbytes, unsigned char **owned)
{
    *owned = NULL;
    if (f->compressor[0]) {
        if (strcmp(f->compressor, "vtkZLibDataCompressor") != 0)
            return qtm_io_vtu_fail(f, a->tag, "%s: compressed data (%s) is not supported (only "
                                   "vtkZLibDataCompressor): write the file uncompressed, with "
                                   "zlib or as ASCII", what, f->compressor);
        return compressed(f, a, what, data, nbytes, owned);
    }
    const size_t hb = f->header64 ? 8 : 4;
    const unsigned char *b;
    unsigned char *own;
    qtm_status st = fetch(f, a, what, hb, &b, &own);
    if (st)
        return st;
    uint64_t n = word(f, b, 0);
    free(own);
    if (n > f->size)
        return qtm_io_vtu_fail(f, a->tag, "%s: header claims %llu bytes, more than the file "
                                          "holds (truncated file?)", what, (unsigned long long)n);
    if ((st = fetch(f, a, what, hb + (size_t)n, &b, owned)))
        return st;
    *data = b + hb;
    *nbytes = (size_t)n;
    return QTM_OK;
}
