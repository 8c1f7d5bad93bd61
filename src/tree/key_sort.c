/* LSD radix sort of 128-bit keys with 11-bit digits; only the digits that can be
 * non-zero are processed, so coarse levels sort in a few passes. */
#include "key_sort.h"
#include <stdlib.h>
#include <string.h>

#define DIGIT 11
#define NBUCKET (1u << DIGIT)

size_t qtm_key_sort_unique(qtm_key *a, size_t n, int bits, qtm_key *tmp)
{
    if (n < 2)
        return n;
    if (n < 64) { /* insertion sort for short arrays */
        for (size_t i = 1; i < n; i++) {
            qtm_key v = a[i];
            size_t j = i;
            while (j > 0 && a[j - 1] > v) {
                a[j] = a[j - 1];
                j--;
            }
            a[j] = v;
        }
    } else {
        size_t count[NBUCKET];
        qtm_key *src = a, *dst = tmp;
        for (int shift = 0; shift < bits; shift += DIGIT) {
            memset(count, 0, sizeof count);
            for (size_t i = 0; i < n; i++)
                count[(unsigned)(src[i] >> shift) & (NBUCKET - 1)]++;
            if (count[(unsigned)(src[0] >> shift) & (NBUCKET - 1)] == n)
                continue; /* all keys share this digit */
            size_t sum = 0;
            for (unsigned b = 0; b < NBUCKET; b++) {
                size_t c = count[b];
                count[b] = sum;
                sum += c;
            }
            for (size_t i = 0; i < n; i++)
                dst[count[(unsigned)(src[i] >> shift) & (NBUCKET - 1)]++] = src[i];
            qtm_key *t = src;
            src = dst;
            dst = t;
        }
        if (src != a)
            memcpy(a, src, n * sizeof *a);
    }
    size_t m = 1;
    for (size_t i = 1; i < n; i++)
        if (a[i] != a[m - 1])
            a[m++] = a[i];
    return m;
}

size_t qtm_key_lower_bound(const qtm_key *a, size_t n, qtm_key k)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (a[mid] < k)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

ptrdiff_t qtm_key_find(const qtm_key *a, size_t n, qtm_key k)
{
    size_t lo = qtm_key_lower_bound(a, n, k);
    return (lo < n && a[lo] == k) ? (ptrdiff_t)lo : -1;
}

int qtm_key_sort_index(const qtm_key *key, uint32_t *idx, size_t n, int bits)
{
    uint32_t *tmp = malloc((n ? n : 1) * sizeof *tmp);
    if (!tmp)
        return -1;
    size_t count[NBUCKET];
    uint32_t *src = idx, *dst = tmp;
    for (int shift = 0; shift < bits; shift += DIGIT) {
        memset(count, 0, sizeof count);
        for (size_t i = 0; i < n; i++)
            count[(unsigned)(key[src[i]] >> shift) & (NBUCKET - 1)]++;
        size_t sum = 0;
        for (unsigned b = 0; b < NBUCKET; b++) {
            size_t c = count[b];
            count[b] = sum;
            sum += c;
        }
        for (size_t i = 0; i < n; i++)
            dst[count[(unsigned)(key[src[i]] >> shift) & (NBUCKET - 1)]++] = src[i];
        uint32_t *t = src;
        src = dst;
        dst = t;
    }
    if (src != idx)
        memcpy(idx, src, n * sizeof *idx);
    free(tmp);
    return 0;
}
