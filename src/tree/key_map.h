/* Hash map from a 128-bit key to a uint32: open addressing, linear probing, load at
 * most 1/2, no deletion (the acute mesher drops entries by rebuilding, see
 * theorem4.c).  Key and value sit side by side (24 bytes a slot), so a look-up
 * touches one cache line, not one in a key array and one in a value array. */
#ifndef QTM_KEY_MAP_H
#define QTM_KEY_MAP_H

#include "tree_key.h"
#include <stddef.h>
#include <stdint.h>

typedef struct qtm_kentry {
    uint64_t lo, hi; /* the key; both all ones: empty (keys must never be all ones) */
    uint32_t v;
} qtm_kentry;

typedef struct qtm_kmap {
    qtm_kentry *e;
    size_t cap, n; /* cap: power of two or 0; n entries */
} qtm_kmap;

static inline int qtm_kentry_empty(const qtm_kentry *e) { return e->lo == UINT64_MAX && e->hi == UINT64_MAX; }

void qtm_kmap_free(qtm_kmap *m);
/* Rebuilds m with cap slots (a power of two, more than twice m->n). 0, or -1 out of
 * memory (m unchanged). */
int qtm_kmap_rehash(qtm_kmap *m, size_t cap);
/* Inserts or overwrites. Returns 0 or -1 out of memory. */
int qtm_kmap_put(qtm_kmap *m, qtm_key key, uint32_t val);
/* The slot of key: found (*found = 1), or claimed for it (*found = 0; the caller sets
 * its value); one probe sequence for "look up, else insert".  NULL: out of memory.
 * The pointer is valid until the next insertion. */
qtm_kentry *qtm_kmap_slot(qtm_kmap *m, qtm_key key, int *found);
/* 1 and *val if key is present, else 0. */
int qtm_kmap_get(const qtm_kmap *m, qtm_key key, uint32_t *val);

#endif
