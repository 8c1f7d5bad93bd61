/* Hash map from a 128-bit key to a uint32 (see key_map.h). */
#include "key_map.h"
#include <stdlib.h>
#include <string.h>

static size_t kmap_hash(uint64_t a, uint64_t b)
{
    uint64_t h = a * 0x9E3779B97F4A7C15ULL ^ (b + 0x632BE59BD9B4E019ULL) * 0xC2B2AE3D27D4EB4FULL;
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 29;
    return (size_t)h;
}

void qtm_kmap_free(qtm_kmap *m)
{
    free(m->e);
    memset(m, 0, sizeof *m);
}

int qtm_kmap_rehash(qtm_kmap *m, size_t cap)
{
    qtm_kentry *e = malloc(cap * sizeof *e);
    if (!e)
        return -1;
    for (size_t i = 0; i < cap; i++)
        e[i].lo = e[i].hi = UINT64_MAX;
    for (size_t i = 0; i < m->cap; i++) {
        if (qtm_kentry_empty(&m->e[i]))
            continue;
        size_t j = kmap_hash(m->e[i].lo, m->e[i].hi) & (cap - 1);
        while (!qtm_kentry_empty(&e[j]))
            j = (j + 1) & (cap - 1);
        e[j] = m->e[i];
    }
    free(m->e);
    m->e = e;
    m->cap = cap;
    return 0;
}

/* The slot of key: found (*found = 1), or claimed for it (*found = 0; the caller sets
 * its value); one probe sequence for "look up, else insert".  NULL: out of memory. */
qtm_kentry *qtm_kmap_slot(qtm_kmap *m, qtm_key key, int *found)
{
    if (2 * (m->n + 1) > m->cap && qtm_kmap_rehash(m, m->cap ? 2 * m->cap : 1024))
        return NULL;
    uint64_t lo = (uint64_t)key, hi = (uint64_t)(key >> 64);
    size_t j = kmap_hash(lo, hi) & (m->cap - 1);
    while (!qtm_kentry_empty(&m->e[j])) {
        if (m->e[j].lo == lo && m->e[j].hi == hi) {
            *found = 1;
            return &m->e[j];
        }
        j = (j + 1) & (m->cap - 1);
    }
    m->e[j].lo = lo;
    m->e[j].hi = hi;
    m->n++;
    *found = 0;
    return &m->e[j];
}

int qtm_kmap_get(const qtm_kmap *m, qtm_key key, uint32_t *val)
{
    if (!m->cap)
        return 0;
    uint64_t lo = (uint64_t)key, hi = (uint64_t)(key >> 64);
    size_t j = kmap_hash(lo, hi) & (m->cap - 1);
    while (!qtm_kentry_empty(&m->e[j])) {
        if (m->e[j].lo == lo && m->e[j].hi == hi) {
            *val = m->e[j].v;
            return 1;
        }
        j = (j + 1) & (m->cap - 1);
    }
    return 0;
}

int qtm_kmap_put(qtm_kmap *m, qtm_key key, uint32_t val)
{
    int found;
    qtm_kentry *e = qtm_kmap_slot(m, key, &found);
    if (!e)
        return -1;
    e->v = val;
    return 0;
}
