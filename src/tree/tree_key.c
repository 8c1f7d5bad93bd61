/* Morton keys: bit interleaving with shift-and-mask spreading (no per-bit loops on the
 * hot path). 2D works on 32-bit halves of each coordinate, 3D on 21-bit chunks. */
#include "tree_key.h"

static uint64_t spread2(uint64_t v) /* 32 bits -> even bits of 64 */
{
    v &= 0xffffffffULL;
    v = (v | (v << 16)) & 0x0000ffff0000ffffULL;
    v = (v | (v << 8)) & 0x00ff00ff00ff00ffULL;
    v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0fULL;
    v = (v | (v << 2)) & 0x3333333333333333ULL;
    v = (v | (v << 1)) & 0x5555555555555555ULL;
    return v;
}

static uint64_t compact2(uint64_t v) /* inverse of spread2 */
{
    v &= 0x5555555555555555ULL;
    v = (v | (v >> 1)) & 0x3333333333333333ULL;
    v = (v | (v >> 2)) & 0x0f0f0f0f0f0f0f0fULL;
    v = (v | (v >> 4)) & 0x00ff00ff00ff00ffULL;
    v = (v | (v >> 8)) & 0x0000ffff0000ffffULL;
    v = (v | (v >> 16)) & 0x00000000ffffffffULL;
    return v;
}

static uint64_t spread3(uint64_t v) /* 21 bits -> every third bit of 63 */
{
    v &= 0x1fffffULL;
    v = (v | (v << 32)) & 0x1f00000000ffffULL;
    v = (v | (v << 16)) & 0x1f0000ff0000ffULL;
    v = (v | (v << 8)) & 0x100f00f00f00f00fULL;
    v = (v | (v << 4)) & 0x10c30c30c30c30c3ULL;
    v = (v | (v << 2)) & 0x1249249249249249ULL;
    return v;
}

static uint64_t compact3(uint64_t v)
{
    v &= 0x1249249249249249ULL;
    v = (v | (v >> 2)) & 0x10c30c30c30c30c3ULL;
    v = (v | (v >> 4)) & 0x100f00f00f00f00fULL;
    v = (v | (v >> 8)) & 0x1f0000ff0000ffULL;
    v = (v | (v >> 16)) & 0x1f00000000ffffULL;
    v = (v | (v >> 32)) & 0x1fffffULL;
    return v;
}

int qtm_key_max_level(int d)
{
    return d == 1 ? 126 : d == 2 ? 63 : 42;
}

qtm_key qtm_key_encode(int d, const uint64_t x[])
{
    switch (d) {
    case 1:
        return (qtm_key)x[0];
    case 2: {
        uint64_t lo = spread2(x[0]) | (spread2(x[1]) << 1);
        uint64_t hi = spread2(x[0] >> 32) | (spread2(x[1] >> 32) << 1);
        return ((qtm_key)hi << 64) | lo;
    }
    default: {
        uint64_t lo = spread3(x[0]) | (spread3(x[1]) << 1) | (spread3(x[2]) << 2);
        uint64_t hi = spread3(x[0] >> 21) | (spread3(x[1] >> 21) << 1) | (spread3(x[2] >> 21) << 2);
        return ((qtm_key)hi << 63) | lo;
    }
    }
}

void qtm_key_decode(int d, qtm_key k, uint64_t x[])
{
    switch (d) {
    case 1:
        x[0] = (uint64_t)k;
        return;
    case 2: {
        uint64_t lo = (uint64_t)k, hi = (uint64_t)(k >> 64);
        x[0] = compact2(lo) | (compact2(hi) << 32);
        x[1] = compact2(lo >> 1) | (compact2(hi >> 1) << 32);
        return;
    }
    default: {
        uint64_t lo = (uint64_t)k & 0x7fffffffffffffffULL, hi = (uint64_t)(k >> 63);
        for (int a = 0; a < 3; a++)
            x[a] = compact3(lo >> a) | (compact3(hi >> a) << 21);
        return;
    }
    }
}

int qtm_key_offset(int d, int level, qtm_key k, const int off[], qtm_key *out)
{
    if (d == 2) { /* dilated arithmetic, no decoding */
        const qtm_key full = (level >= 64 ? ~(qtm_key)0 : (((qtm_key)1 << (2 * level)) - 1));
        const qtm_key xl = QTM_KEY2_XMASK & full, yl = QTM_KEY2_YMASK & full;
        const qtm_key one = 1;
        if (off[0] > 0) {
            if ((k & QTM_KEY2_XMASK) == xl)
                return 0;
            k = qtm_key2_add_x(k, one);
        } else if (off[0] < 0) {
            if ((k & QTM_KEY2_XMASK) == 0)
                return 0;
            k = qtm_key2_sub_x(k, one);
        }
        if (off[1] > 0) {
            if ((k & QTM_KEY2_YMASK) == yl)
                return 0;
            k = qtm_key2_add_y(k, one << 1);
        } else if (off[1] < 0) {
            if ((k & QTM_KEY2_YMASK) == 0)
                return 0;
            k = qtm_key2_sub_y(k, one << 1);
        }
        *out = k;
        return 1;
    }
    uint64_t x[QTM_MAX_DIM];
    qtm_key_decode(d, k, x);
    uint64_t n = level >= 64 ? ~0ULL : (1ULL << level);
    for (int a = 0; a < d; a++) {
        if (off[a] < 0 && x[a] == 0)
            return 0;
        x[a] += (uint64_t)(int64_t)off[a];
        if (level < 64 && x[a] >= n)
            return 0;
    }
    *out = qtm_key_encode(d, x);
    return 1;
}
