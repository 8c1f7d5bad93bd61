/* DEFLATE decoder (see inflate.h): stored, fixed-Huffman and dynamic-Huffman blocks;
 * canonical Huffman codes decoded one bit at a time (simple, and fast enough for mesh
 * files). Every read is bounds-checked: corrupt input gives an error, never a read or
 * write outside the buffers. */
#include "inflate.h"
#include <stdint.h>
#include <string.h>

#define MAXBITS 15

typedef struct bits {
    const unsigned char *in;
    size_t n, pos;       /* next byte */
    unsigned long buf;   /* bits not yet used, LSB first */
    int cnt;
    int overrun;         /* read past the end */
    unsigned char *out;
    size_t out_n, len;
} bits;

/* A canonical Huffman code: count[l] codes of length l, symbols by (length, value). */
typedef struct huff {
    short count[MAXBITS + 1];
    short sym[320];
} huff;

static unsigned need(bits *s, int k)
{
    while (s->cnt < k) {
        if (s->pos == s->n) {
            s->overrun = 1;
            return 0;
        }
        s->buf |= (unsigned long)s->in[s->pos++] << s->cnt;
        s->cnt += 8;
    }
    unsigned v = (unsigned)(s->buf & ((1UL << k) - 1));
    s->buf >>= k;
    s->cnt -= k;
    return v;
}

/* Builds the code from the lengths of n symbols; -1 if over-subscribed. */
static int build(huff *h, const unsigned char *len, int n)
{
    memset(h->count, 0, sizeof h->count);
    for (int i = 0; i < n; i++)
        h->count[len[i]]++;
    h->count[0] = 0;
    int left = 1;
    for (int l = 1; l <= MAXBITS; l++) {
        left = 2 * left - h->count[l];
        if (left < 0)
            return -1;
    }
    short offs[MAXBITS + 2];
    offs[1] = 0;
    for (int l = 1; l <= MAXBITS; l++)
        offs[l + 1] = (short)(offs[l] + h->count[l]);
    for (int i = 0; i < n; i++)
        if (len[i])
            h->sym[offs[len[i]]++] = (short)i;
    return 0;
}

/* The next symbol, or -1 (no such code, or input overrun). */
static int decode(bits *s, const huff *h)
{
    int code = 0, first = 0, index = 0;
    for (int l = 1; l <= MAXBITS; l++) {
        code |= (int)need(s, 1);
        if (s->overrun)
            return -1;
        int c = h->count[l];
        if (code - first < c)
            return h->sym[index + code - first];
        index += c;
        first = (first + c) << 1;
        code <<= 1;
    }
    return -1;
}

static const short len_base[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                   31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
static const unsigned char len_extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                            2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
static const unsigned short dist_base[30] = {
    1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
    193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
static const unsigned char dist_extra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                             6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

/* The symbols of one Huffman block up to end-of-block. */
static const char *codes(bits *s, const huff *lit, const huff *dist)
{
    for (;;) {
        int sym = decode(s, lit);
        if (sym < 0)
            return "corrupt data";
        if (sym < 256) {
            if (s->len == s->out_n)
                return "more data than the header says";
            s->out[s->len++] = (unsigned char)sym;
        } else if (sym == 256) {
            return NULL;
        } else {
            sym -= 257;
            if (sym >= 29)
                return "corrupt data (length code)";
            size_t n = (size_t)len_base[sym] + need(s, len_extra[sym]);
            int d = decode(s, dist);
            if (d < 0 || d >= 30)
                return "corrupt data (distance code)";
            size_t back = (size_t)dist_base[d] + need(s, dist_extra[d]);
            if (s->overrun)
                return "truncated data";
            if (back > s->len)
                return "corrupt data (distance too far back)";
            if (n > s->out_n - s->len)
                return "more data than the header says";
            for (size_t k = 0; k < n; k++, s->len++) /* may overlap itself: byte by byte */
                s->out[s->len] = s->out[s->len - back];
        }
    }
}

static const char *stored(bits *s)
{
    s->buf = 0; /* to a byte boundary: the rest of the current byte is unused */
    s->cnt = 0;
    if (s->n - s->pos < 4)
        return "truncated data";
    unsigned len = s->in[s->pos] | (unsigned)s->in[s->pos + 1] << 8;
    unsigned nlen = s->in[s->pos + 2] | (unsigned)s->in[s->pos + 3] << 8;
    s->pos += 4;
    if (len != (~nlen & 0xffffu))
        return "corrupt data (stored block length)";
    if (s->n - s->pos < len)
        return "truncated data";
    if (len > s->out_n - s->len)
        return "more data than the header says";
    memcpy(s->out + s->len, s->in + s->pos, len);
    s->pos += len;
    s->len += len;
    return NULL;
}

static const char *fixed(bits *s)
{
    unsigned char l[288];
    huff lit, dist;
    for (int i = 0; i < 288; i++)
        l[i] = i < 144 ? 8 : i < 256 ? 9 : i < 280 ? 7 : 8;
    build(&lit, l, 288);
    memset(l, 5, 30);
    build(&dist, l, 30);
    return codes(s, &lit, &dist);
}

static const char *dynamic(bits *s)
{
    static const unsigned char order[19] = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                            11, 4,  12, 3, 13, 2, 14, 1, 15};
    int nlit = (int)need(s, 5) + 257, ndist = (int)need(s, 5) + 1, ncode = (int)need(s, 4) + 4;
    if (s->overrun)
        return "truncated data";
    if (nlit > 286 || ndist > 30)
        return "corrupt data (code counts)";
    unsigned char l[320];
    memset(l, 0, 19);
    for (int i = 0; i < ncode; i++)
        l[order[i]] = (unsigned char)need(s, 3);
    huff lencode, lit, dist;
    if (s->overrun)
        return "truncated data";
    if (build(&lencode, l, 19))
        return "corrupt data (code lengths)";
    for (int i = 0; i < nlit + ndist;) {
        int sym = decode(s, &lencode);
        if (sym < 0)
            return "corrupt data (code lengths)";
        if (sym < 16) {
            l[i++] = (unsigned char)sym;
            continue;
        }
        unsigned char v = 0;
        int rep;
        if (sym == 16) {
            if (i == 0)
                return "corrupt data (repeat with no length)";
            v = l[i - 1];
            rep = 3 + (int)need(s, 2);
        } else if (sym == 17) {
            rep = 3 + (int)need(s, 3);
        } else {
            rep = 11 + (int)need(s, 7);
        }
        if (s->overrun)
            return "truncated data";
        if (i + rep > nlit + ndist)
            return "corrupt data (too many code lengths)";
        while (rep--)
            l[i++] = v;
    }
    if (l[256] == 0)
        return "corrupt data (no end-of-block code)";
    if (build(&lit, l, nlit) || build(&dist, l + nlit, ndist))
        return "corrupt data (over-subscribed code)";
    return codes(s, &lit, &dist);
}

const char *qtm_io_inflate(const unsigned char *in, size_t n, unsigned char *out, size_t out_n)
{
    if (n < 6 || (in[0] & 15) != 8 || (in[0] >> 4) > 7 || ((unsigned)in[0] << 8 | in[1]) % 31 ||
        (in[1] & 32))
        return "bad zlib header";
    bits s = {in, n, 2, 0, 0, 0, out, out_n, 0};
    int last;
    do {
        last = (int)need(&s, 1);
        int type = (int)need(&s, 2);
        if (s.overrun)
            return "truncated data";
        const char *err = type == 0   ? stored(&s)
                          : type == 1 ? fixed(&s)
                          : type == 2 ? dynamic(&s)
                                      : "corrupt data (block type 3)";
        if (err)
            return err;
    } while (!last);
    if (s.len != out_n)
        return "less data than the header says";
    /* Adler-32 of the output, big-endian, at the next byte boundary */
    uint32_t a = 1, b = 0;
    for (size_t i = 0; i < out_n; i++) {
        a = (a + out[i]) % 65521;
        b = (b + a) % 65521;
    }
    if (n - s.pos < 4)
        return "truncated data (no checksum)";
    const unsigned char *c = in + s.pos;
    uint32_t want = (uint32_t)c[0] << 24 | (uint32_t)c[1] << 16 | (uint32_t)c[2] << 8 | c[3];
    return want == (b << 16 | a) ? NULL : "checksum mismatch";
}
