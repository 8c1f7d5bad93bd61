/* Buffered output file for the writers: writes to a temporary file in the target's
 * directory and renames it over the target only on success, so a failed write never
 * leaves a partial output file. A symlinked target is written through: the file it
 * names is replaced, the link kept. A target that is a device or pipe (/dev/null)
 * is written in place; a directory is refused at open. Numbers are formatted by
 * hand (no printf per number).
 * Private to src/io (prefix qtm_io_). */
#ifndef QTM_IO_OUTBUF_H
#define QTM_IO_OUTBUF_H

#include "../core.h"
#include <stddef.h>
#include <stdint.h>

#define QTM_OUTBUF_SIZE (1u << 20)

typedef struct qtm_outbuf {
    int fd;             /* -1 when closed */
    int failed;         /* a write failed (errno in err) */
    int err;
    size_t len;         /* bytes in buf */
    unsigned long long written;
    char *path;         /* final path (a symlink's target) */
    char *tmp;          /* temporary path; NULL when written in place */
    char *buf;
    qtm_context *ctx;   /* for progress reports and cancellation */
    unsigned long long expected; /* estimated total bytes (0: unknown) */
    int cancelled;      /* the progress callback asked to stop */
} qtm_outbuf;

/* Creates the temporary file for path. On failure returns QTM_ERR_INPUT (cannot create:
 * message names the path and the reason) or QTM_ERR_NOMEM, and *ob needs no cleanup. */
qtm_status qtm_io_out_open(qtm_context *ctx, const char *path, qtm_outbuf *ob);
/* Sets the estimated size, for progress reports ("write", written/expected) made at
 * every flush. A progress callback returning non-zero cancels the write: commit then
 * fails with QTM_ERR_LIMIT and removes the temporary file. */
void qtm_io_out_expect(qtm_outbuf *ob, unsigned long long bytes);
/* Flushes, closes and renames over the target. On failure the temporary file is
 * removed and the target is untouched. Either way ob is closed afterwards. */
qtm_status qtm_io_out_commit(qtm_context *ctx, qtm_outbuf *ob);
/* commit in two steps, for sets of files that all replace their targets or none:
 * finish flushes and closes (on failure ob is aborted: temporary removed); publish
 * renames the temporary over the target and closes ob. */
qtm_status qtm_io_out_finish(qtm_context *ctx, qtm_outbuf *ob);
qtm_status qtm_io_out_publish(qtm_context *ctx, qtm_outbuf *ob);
/* Closes and removes the temporary file (no-op on a closed ob). */
void qtm_io_out_abort(qtm_outbuf *ob);

void qtm_io_out_flush(qtm_outbuf *ob);
/* Room for at least n more bytes (n <= QTM_OUTBUF_SIZE / 2); returns the write position.
 * Advance with qtm_io_out_advance. */
static inline char *qtm_io_out_reserve(qtm_outbuf *ob, size_t n)
{
    if (ob->len + n > QTM_OUTBUF_SIZE)
        qtm_io_out_flush(ob);
    return ob->buf + ob->len;
}
static inline void qtm_io_out_advance(qtm_outbuf *ob, char *end) { ob->len = (size_t)(end - ob->buf); }

void qtm_io_out_str(qtm_outbuf *ob, const char *s);
void qtm_io_out_mem(qtm_outbuf *ob, const char *s, size_t n);

/* Formatters: write into p, return the end. Need at most 24 (integers) / 32 bytes. */
char *qtm_io_fmt_u64(char *p, uint64_t v);
char *qtm_io_fmt_i64(char *p, int64_t v);
/* Shortest-in-practice decimal that strtod reads back to exactly d: a fixed-point fast
 * path (verified by an exact division check), else "%.17g". NaN/Inf print as nan/inf. */
char *qtm_io_fmt_double(char *p, double d);

#endif
