/* Linear probing, load factor <= 1/2, growth by doubling. */
#include "vertex_table.h"
#include <stdlib.h>
#include <string.h>

static size_t slot_of(qtm_key k, size_t mask)
{
    uint64_t h = (uint64_t)(k >> 64) * 0x9E3779B97F4A7C15ULL ^ (uint64_t)k * 0xC2B2AE3D27D4EB4FULL;
    h ^= h >> 29;
    return (size_t)h & mask;
}

static int alloc_table(qtm_vtable *t, size_t cap)
{
    t->keys = malloc(cap * sizeof *t->keys);
    t->vals = malloc(cap * sizeof *t->vals);
    if (!t->keys || !t->vals) {
        free(t->keys);
        free(t->vals);
        t->keys = NULL;
        t->vals = NULL;
        return -1;
    }
    memset(t->vals, 0xff, cap * sizeof *t->vals);
    t->cap = cap;
    t->n = 0;
    return 0;
}

int qtm_vtable_init(qtm_vtable *t, size_t expected)
{
    size_t cap = 64;
    while (cap < 2 * expected + 2)
        cap *= 2;
    return alloc_table(t, cap);
}

void qtm_vtable_free(qtm_vtable *t)
{
    free(t->keys);
    free(t->vals);
    memset(t, 0, sizeof *t);
}

uint32_t qtm_vtable_get(const qtm_vtable *t, qtm_key key)
{
    size_t mask = t->cap - 1;
    for (size_t s = slot_of(key, mask);; s = (s + 1) & mask) {
        if (t->vals[s] == UINT32_MAX)
            return UINT32_MAX;
        if (t->keys[s] == key)
            return t->vals[s];
    }
}

static int grow(qtm_vtable *t)
{
    qtm_vtable old = *t;
    if (alloc_table(t, old.cap * 2)) {
        *t = old;
        return -1;
    }
    size_t mask = t->cap - 1;
    for (size_t i = 0; i < old.cap; i++) {
        if (old.vals[i] == UINT32_MAX)
            continue;
        size_t s = slot_of(old.keys[i], mask);
        while (t->vals[s] != UINT32_MAX)
            s = (s + 1) & mask;
        t->keys[s] = old.keys[i];
        t->vals[s] = old.vals[i];
    }
    t->n = old.n;
    free(old.keys);
    free(old.vals);
    return 0;
}

int qtm_vtable_get_or_put(qtm_vtable *t, qtm_key key, uint32_t *val)
{
    if (2 * (t->n + 1) > t->cap && grow(t))
        return -1;
    size_t mask = t->cap - 1;
    for (size_t s = slot_of(key, mask);; s = (s + 1) & mask) {
        if (t->vals[s] == UINT32_MAX) {
            t->keys[s] = key;
            t->vals[s] = *val;
            t->n++;
            return 1;
        }
        if (t->keys[s] == key) {
            *val = t->vals[s];
            return 0;
        }
    }
}
