/* Sorted key lists with forward galloping search. */
#include "grid_vertices.h"
#include "../util/grow.h"
#include <stdlib.h>

int qtm_keylist_push(qtm_keylist *l, qtm_key k)
{
    void *arr = l->k;
    if (l->n == l->cap && qtm__grow(&arr, &l->cap, l->n + 1, sizeof *l->k, 1024))
        return -1;
    l->k = arr;
    l->k[l->n++] = k;
    return 0;
}

void qtm_keylist_free(qtm_keylist *l)
{
    free(l->k);
    l->k = NULL;
    l->n = l->cap = 0;
}

ptrdiff_t qtm_keylist_find_fwd(const qtm_keylist *l, size_t *hint, qtm_key key, int move)
{
    const qtm_key *a = l->k;
    size_t n = l->n, lo = *hint;
    if (lo >= n)
        return -1;
    if (a[lo] < key) {
        size_t step = 1;
        while (lo + step < n && a[lo + step] < key) {
            lo += step;
            step *= 2;
        }
        size_t hi = lo + step < n ? lo + step : n;
        lo++; /* first index >= key is in [lo, hi] (hi == n: none) */
        while (lo < hi) {
            size_t mid = lo + (hi - lo) / 2;
            if (a[mid] < key)
                lo = mid + 1;
            else
                hi = mid;
        }
    }
    if (move)
        *hint = lo;
    return (lo < n && a[lo] == key) ? (ptrdiff_t)lo : -1;
}
