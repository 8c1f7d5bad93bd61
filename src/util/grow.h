/* One growth rule for the library's dynamic arrays (issue 10: it was written out by
 * hand ~25 times). Prefix qtm__grow. */
#ifndef QTM_UTIL_GROW_H
#define QTM_UTIL_GROW_H

#include <stddef.h>

/* Makes *arr (elements of esz bytes) hold at least need elements: the capacity *cap
 * doubles, starting from min_cap, and the byte count never overflows size_t. Returns 0;
 * -1 when out of memory or too large, with *arr and *cap unchanged (the old contents
 * stay valid). */
int qtm__grow(void **arr, size_t *cap, size_t need, size_t esz, size_t min_cap);

#endif
