/* Line-oriented tokenizer for the text formats (.node, .ele, .msh): reads a file in
 * large chunks, hands out one line at a time with '#' comments (optional) removed,
 * and parses numbers strictly (the whole token must be a number). Every error message
 * is "FILE:LINE: what is wrong" and is recorded with status QTM_ERR_INPUT.
 * Private to src/io (prefix qtm_io_). */
#ifndef QTM_IO_LEXER_H
#define QTM_IO_LEXER_H

#include "../core.h"
#include <stdio.h>

typedef struct qtm_lexer {
    qtm_context *ctx;
    const char *path;
    FILE *f;
    unsigned long long file_size; /* bytes, from fstat (0 if unknown) */
    unsigned long long line_no;   /* number of the current line (1-based) */
    int hash_comments;            /* '#' starts a comment */
    char *line;                   /* current line, NUL-terminated, comment removed */
    char *pos;                    /* tokenizer position in line */
    char *buf;                    /* read buffer: unread data in [beg, end) */
    size_t cap, beg, end;
    int eof;                      /* no more lines */
    int src_eof;                  /* the file is read to its end */
} qtm_lexer;

/* Opens path. Failure: QTM_ERR_INPUT "PATH: cannot open: reason" or QTM_ERR_NOMEM. */
qtm_status qtm_io_lex_open(qtm_context *ctx, const char *path, int hash_comments, qtm_lexer *lx);
void qtm_io_lex_close(qtm_lexer *lx);

/* Next line (raw; comments removed). Returns 1 with a line, 0 at end of file, -1 on a
 * read error or no memory (already recorded in ctx). */
int qtm_io_lex_next_line(qtm_lexer *lx);
/* Next line that has a token; blank and comment-only lines are skipped. Returns 1, 0 at
 * end of file, -1 on error. */
int qtm_io_lex_next_data_line(qtm_lexer *lx);
/* Item `found` (0-based) of `count` promised by the header at `header_line`: the next
 * data line, or QTM_ERR_INPUT "unexpected end of file ... promised COUNT WHAT, found
 * FOUND" (a read error is already recorded). */
qtm_status qtm_io_lex_counted_line(qtm_lexer *lx, unsigned long long header_line, long long count,
                                   size_t found, const char *what);
/* Skips spaces; returns 1 if another token is on the line. */
int qtm_io_lex_has_token(qtm_lexer *lx);

/* Records "PATH:LINE: message" and returns QTM_ERR_INPUT. */
qtm_status qtm_io_lex_error(qtm_lexer *lx, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Reads one token as a number; `what` names it in error messages. Integers: decimal,
 * optional sign, within [lo, hi]. Doubles: any strtod syntax; nonfinite values are
 * rejected unless allow_nonfinite. Return QTM_OK or QTM_ERR_INPUT (message recorded). */
qtm_status qtm_io_lex_int(qtm_lexer *lx, const char *what, long long lo, long long hi,
                          long long *out);
qtm_status qtm_io_lex_double(qtm_lexer *lx, const char *what, double *out);
/* Reads one token as a word (returns a pointer into the line, NUL-terminated, valid
 * until the next line); NULL with an error recorded when there is none. */
const char *qtm_io_lex_word(qtm_lexer *lx, const char *what);
/* strtod with a fast exact path (Clinger: at most 19 digits giving an integer below
 * 2^53, decimal exponent within +-22: one correctly rounded multiply or divide), so
 * the result is always bit-identical to strtod's. */
double qtm_io_parse_double(const char *s, char **end);

/* Error unless the rest of the line is empty. */
qtm_status qtm_io_lex_end(qtm_lexer *lx);

#endif
