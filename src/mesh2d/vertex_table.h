/* Open-addressing hash from a grid point (integer coordinates at the finest level,
 * packed in a 128-bit key) to a mesh vertex index. */
#ifndef QTM_VERTEX_TABLE_H
#define QTM_VERTEX_TABLE_H

#include "../tree/tree_key.h"
#include <stddef.h>
#include <stdint.h>

typedef struct qtm_vtable {
    qtm_key *keys;
    uint32_t *vals;   /* UINT32_MAX = empty slot */
    size_t cap, n;    /* cap is a power of two */
} qtm_vtable;

int qtm_vtable_init(qtm_vtable *t, size_t expected);
void qtm_vtable_free(qtm_vtable *t);
/* Index stored for key, or UINT32_MAX. */
uint32_t qtm_vtable_get(const qtm_vtable *t, qtm_key key);
/* Finds key; if absent inserts it with value *val (unchanged); else sets *val to the
 * stored value. Returns 1 if inserted, 0 if found, -1 out of memory. */
int qtm_vtable_get_or_put(qtm_vtable *t, qtm_key key, uint32_t *val);

static inline qtm_key qtm_vkey(uint64_t x, uint64_t y) { return ((qtm_key)x << 64) | y; }

#endif
