#ifndef QTM_HUGE_PAGES_H
#define QTM_HUGE_PAGES_H
#include <stddef.h>

/* Asks the kernel to back the 2 MiB-aligned interior of [p, p + bytes) with
 * transparent huge pages (Linux madvise(MADV_HUGEPAGE); a no-op elsewhere and for
 * arrays under 4 MiB). Only a hint: contents and results are unchanged. Why: the
 * mesher and the reduction touch arrays of hundreds of MB at random, and on 4 KiB
 * pages the first-touch faults and TLB misses were ~15% of the run. */
void qtm__huge_hint(void *p, size_t bytes);

#endif
