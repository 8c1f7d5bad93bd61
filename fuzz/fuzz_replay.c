/* main() for the fuzz targets built as plain programs (no libFuzzer): replays every
 * file named on the command line, and every file in a named folder, through
 * LLVMFuzzerTestOneInput. A bad input aborts (the test fails); otherwise it prints
 * how many inputs ran. Used by ctest to replay the committed corpora. */
#include "fuzz_util.h"
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>

static int replay(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return 0;
    static uint8_t buf[1 << 20]; /* corpus files are far smaller */
    size_t len = fread(buf, 1, sizeof buf, f);
    fclose(f);
    if (getenv("QTM_FUZZ_VERBOSE"))
        fprintf(stderr, "%s\n", path);
    /* a copy of exactly len bytes, so ASan sees reads past the end */
    uint8_t *copy = malloc(len ? len : 1);
    if (!copy)
        return 0;
    for (size_t i = 0; i < len; i++)
        copy[i] = buf[i];
    LLVMFuzzerTestOneInput(copy, len);
    free(copy);
    return 1;
}

int main(int argc, char **argv)
{
    int count = 0;
    for (int i = 1; i < argc; i++) {
        DIR *d = opendir(argv[i]);
        if (!d) {
            count += replay(argv[i]);
            continue;
        }
        struct dirent *e;
        while ((e = readdir(d))) {
            if (e->d_name[0] == '.')
                continue;
            char path[4096];
            snprintf(path, sizeof path, "%s/%s", argv[i], e->d_name);
            count += replay(path);
        }
        closedir(d);
    }
    printf("replayed %d inputs\n", count);
    return count > 0 ? 0 : 1;
}
