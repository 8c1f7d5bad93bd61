/* Helpers shared by the reader fuzz targets: the readers take paths, so each input is
 * written to a file with the right extension in a private temporary folder (made once
 * per process, removed at exit), and what every reader failure must look like. */
#ifndef QTM_FUZZ_UTIL_H
#define QTM_FUZZ_UTIL_H

#include "qtmesh.h"
#include <stddef.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Path of NAME ("in.node") in the temporary folder; aborts if it cannot be made. */
const char *qtmf_path(const char *name);
/* Writes len bytes to NAME in the folder (replacing it); returns its path. */
const char *qtmf_write(const char *name, const uint8_t *data, size_t len);
/* Removes NAME from the folder if present. */
void qtmf_remove(const char *name);

/* A reader that failed must say why and return nothing: aborts unless st is
 * QTM_ERR_INPUT, QTM_ERR_LIMIT or QTM_ERR_NOMEM, the message is not empty and
 * out_was_null. */
void qtmf_expect_clean_failure(const qtm_context *ctx, qtm_status st, int out_was_null);

/* Length of data up to the first NUL byte (size if none): the targets that read a
 * pair of files take the first file before it and the second after it. */
size_t qtmf_split(const uint8_t *data, size_t size);

#endif
