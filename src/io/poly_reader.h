/* Reader for Triangle's .poly format (points, segments, holes, regional attributes).
 * What it accepts is documented in docs/pslg-input.md. */
#ifndef QTM_IO_POLY_READER_H
#define QTM_IO_POLY_READER_H

#include "../core.h"

/* Reads path into a new input (dimension 2). When the file's vertex count is 0 the
 * vertices come from BASE.node next to it (BASE = path without ".poly").
 * On success *out owns the new input (free with qtm_input_free). On failure *out is
 * NULL and the context message reads "FILE:LINE: what is wrong" (QTM_ERR_INPUT, also
 * when a file cannot be opened: "FILE: cannot open: reason"; QTM_ERR_NOMEM;
 * QTM_ERR_LIMIT for counts of 2^32 or more). Records the source line of every
 * segment, hole and region and the file name in the input, for later messages. */
qtm_status qtm_io_read_poly(qtm_context *ctx, const char *path, qtm_input **out);

#endif
