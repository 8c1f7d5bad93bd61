/* Temporary files for the reader fuzz targets (see fuzz_util.h). Process-wide state is
 * fine here: this is the fuzz driver, not the library. */
#include "fuzz_util.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[256];
static char names[8][32]; /* files made in dir, removed at exit */
static int nnames;

static void cleanup(void)
{
    char p[512];
    for (int i = 0; i < nnames; i++) {
        snprintf(p, sizeof p, "%s/%s", dir, names[i]);
        unlink(p);
    }
    rmdir(dir);
}

const char *qtmf_path(const char *name)
{
    static char path[512];
    if (!dir[0]) {
        const char *t = getenv("TMPDIR");
        snprintf(dir, sizeof dir, "%s/qtm-fuzz-XXXXXX", t && t[0] ? t : "/tmp");
        if (!mkdtemp(dir)) {
            perror("qtm fuzz: mkdtemp");
            abort();
        }
        atexit(cleanup);
    }
    int known = 0;
    for (int i = 0; i < nnames; i++)
        known |= strcmp(names[i], name) == 0;
    if (!known && nnames < 8 && strlen(name) < sizeof names[0])
        strcpy(names[nnames++], name);
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return path;
}

const char *qtmf_write(const char *name, const uint8_t *data, size_t len)
{
    const char *path = qtmf_path(name);
    FILE *f = fopen(path, "wb");
    if (!f || (len && fwrite(data, 1, len, f) != len) || fclose(f) != 0) {
        perror("qtm fuzz: writing the input file");
        abort();
    }
    return path;
}

void qtmf_remove(const char *name)
{
    unlink(qtmf_path(name));
}

void qtmf_expect_clean_failure(const qtm_context *ctx, qtm_status st, int out_was_null)
{
    const char *msg = qtm_context_message(ctx);
    if ((st != QTM_ERR_INPUT && st != QTM_ERR_IO && st != QTM_ERR_UNSUPPORTED && st != QTM_ERR_LIMIT && st != QTM_ERR_NOMEM) || !msg[0] || !out_was_null) {
        fprintf(stderr, "reader failure not clean: status %d, message '%s', output %s\n", (int)st, msg,
                out_was_null ? "NULL" : "set");
        abort();
    }
}

size_t qtmf_split(const uint8_t *data, size_t size)
{
    const void *z = memchr(data, 0, size);
    return z ? (size_t)((const uint8_t *)z - data) : size;
}
