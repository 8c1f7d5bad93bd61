/* Integer box keys of the 2^d-tree, for any dimension d in [1, 3].
 *
 * A box is (level L, integer coordinates x[0..d-1] with 0 <= x[k] < 2^L) inside the
 * root box. Its key is the Morton (z-order) index: bit i of x[k] goes to bit d*i + k.
 * Keys of boxes of one level sort in z-order; the parent's key is key >> d and the
 * children's keys are (key << d) | c. Keys are 128-bit, so d*L <= 126:
 * L <= 63 in 2D and L <= 42 in 3D (qtm_key_max_level). */
#ifndef QTM_TREE_KEY_H
#define QTM_TREE_KEY_H

#include <stdint.h>

typedef unsigned __int128 qtm_key;

#define QTM_MAX_DIM 3

/* Deepest level the keys can represent in dimension d. */
int qtm_key_max_level(int d);
qtm_key qtm_key_encode(int d, const uint64_t x[]);
void qtm_key_decode(int d, qtm_key k, uint64_t x[]);

static inline qtm_key qtm_key_parent(int d, qtm_key k) { return k >> d; }
static inline qtm_key qtm_key_child(int d, qtm_key k, unsigned c) { return (k << d) | c; }

/* Key of the box at the same level offset by off[k] in {-1,0,1} per axis. Returns 0 if
 * that box lies outside the root (level L), 1 otherwise with *out set. */
int qtm_key_offset(int d, int level, qtm_key k, const int off[], qtm_key *out);

/* 2D Morton arithmetic without decoding: x lives in the even bits, y in the odd bits.
 * qtm_key2_add adds a dilated offset (as made by qtm_key2_dilate) to one lane. */
#define QTM_KEY2_XMASK ((((qtm_key)0x5555555555555555ULL) << 64) | (qtm_key)0x5555555555555555ULL)
#define QTM_KEY2_YMASK (QTM_KEY2_XMASK << 1)
static inline qtm_key qtm_key2_add_x(qtm_key k, qtm_key dx)
{
    return ((((k | QTM_KEY2_YMASK) + dx) & QTM_KEY2_XMASK) | (k & QTM_KEY2_YMASK));
}
static inline qtm_key qtm_key2_add_y(qtm_key k, qtm_key dy)
{
    return ((((k | QTM_KEY2_XMASK) + dy) & QTM_KEY2_YMASK) | (k & QTM_KEY2_XMASK));
}
static inline qtm_key qtm_key2_sub_x(qtm_key k, qtm_key dx)
{
    return ((((k & QTM_KEY2_XMASK) - dx) & QTM_KEY2_XMASK) | (k & QTM_KEY2_YMASK));
}
static inline qtm_key qtm_key2_sub_y(qtm_key k, qtm_key dy)
{
    return ((((k & QTM_KEY2_YMASK) - dy) & QTM_KEY2_YMASK) | (k & QTM_KEY2_XMASK));
}
/* Dilated x offset 2^e (y offset: shift left by one more). */
static inline qtm_key qtm_key2_xunit(int e) { return (qtm_key)1 << (2 * e); }

#endif
