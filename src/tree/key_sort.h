/* Sorting arrays of 128-bit keys (LSD radix sort on the bytes that can differ). */
#ifndef QTM_KEY_SORT_H
#define QTM_KEY_SORT_H
#include "tree_key.h"
#include <stddef.h>
#include <stdint.h>

/* Sorts a[0..n-1] ascending and removes duplicates; keys use only the low `bits`
 * bits. tmp must hold n keys. Returns the new length. */
size_t qtm_key_sort_unique(qtm_key *a, size_t n, int bits, qtm_key *tmp);
/* Sorts idx[0..n-1] (a permutation) by key[idx[i]] ascending, stable, keys using the
 * low `bits` bits. tmp must hold n entries. Returns 0, or -1 out of memory. */
int qtm_key_sort_index(const qtm_key *key, uint32_t *idx, size_t n, int bits);
/* The first index of sorted a[0..n-1] whose key is >= k (n if none). */
size_t qtm_key_lower_bound(const qtm_key *a, size_t n, qtm_key k);
/* Index of k in sorted a[0..n-1], or -1. */
ptrdiff_t qtm_key_find(const qtm_key *a, size_t n, qtm_key k);

#endif
