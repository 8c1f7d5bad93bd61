/* qtm__grow (grow.h). */
#include "grow.h"
#include <stdint.h>
#include <stdlib.h>

int qtm__grow(void **arr, size_t *cap, size_t need, size_t esz, size_t min_cap)
{
    if (need <= *cap)
        return 0;
    if (esz == 0 || need > SIZE_MAX / esz)
        return -1;
    size_t c = *cap > min_cap ? *cap : (min_cap ? min_cap : 1);
    while (c < need)
        c = c > SIZE_MAX / 2 ? need : 2 * c;
    if (c > SIZE_MAX / esz)
        c = need; /* doubling would overflow: exactly what is needed */
    void *p = realloc(*arr, c * esz);
    if (!p)
        return -1;
    *arr = p;
    *cap = c;
    return 0;
}
