/* Shared by the unit tests: a CHECK that counts failures and prints the first 30, EXPECT, and
 * a seeded splitmix64 uniform generator (each test sets its own seed in `rng`). */
#ifndef QTM_TEST_CHECK_H
#define QTM_TEST_CHECK_H
#include <stdint.h>
#include <stdio.h>

static int failures;
#define CHECK(cond, ...)                                                               \
    do {                                                                               \
        if (!(cond)) {                                                                 \
            failures++;                                                                \
            if (failures < 30) {                                                       \
                fprintf(stderr, "%s:%d: FAILED %s: ", __FILE__, __LINE__, #cond);      \
                fprintf(stderr, __VA_ARGS__);                                          \
                fputc('\n', stderr);                                                   \
            }                                                                          \
        }                                                                              \
    } while (0)

/* CHECK without a message: the condition is the message. */
#define EXPECT(cond)                                                                   \
    do {                                                                               \
        if (!(cond)) {                                                                 \
            fprintf(stderr, "%s:%d: expected %s\n", __FILE__, __LINE__, #cond);        \
            failures++;                                                                \
        }                                                                              \
    } while (0)

/* [0, 1) from the state *s */
static inline double test_urand_state(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return (double)((z ^ (z >> 31)) >> 11) * 0x1p-53;
}
#endif
