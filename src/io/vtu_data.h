/* The numbers of a VTK XML DataArray: format="ascii", "binary" (inline base64) or
 * "appended" (raw or base64 <AppendedData>), uncompressed or zlib-compressed, either
 * byte order, header UInt32 or UInt64. The file is held in memory; errors are "FILE:LINE: what".
 * Private to src/io (used by vtu_reader.c). */
#ifndef QTM_IO_VTU_DATA_H
#define QTM_IO_VTU_DATA_H

#include "../core.h"

enum { QTM_VTU_ASCII, QTM_VTU_BINARY, QTM_VTU_APPENDED };

/* The whole file and what its <VTKFile> and <AppendedData> tags say. */
typedef struct qtm_vtu_file {
    qtm_context *ctx;
    const char *path;
    const char *buf;          /* the file, NUL-terminated */
    size_t size;
    int big_endian;           /* byte_order="BigEndian" */
    int header64;             /* header_type="UInt64" */
    char compressor[64];      /* the compressor attribute's value ("": none) */
    const char *appended;     /* first byte after the '_' of <AppendedData>, or NULL */
    const char *appended_end; /* end of the appended data */
    int appended_raw;         /* encoding="raw" (else base64) */
    const char *appended_tag; /* the <AppendedData tag, for messages */
} qtm_vtu_file;

/* One <DataArray>. */
typedef struct qtm_vtu_array {
    const char *tag;          /* its '<' in the file (NULL: the array is absent) */
    int type;                 /* qtm_io_vtu_type() of its type attribute */
    long long ncomp;          /* NumberOfComponents */
    int format;               /* QTM_VTU_* */
    unsigned long long offset; /* appended: where its data starts after the '_' */
    const char *text, *text_end; /* inline content (ascii, binary) */
} qtm_vtu_array;

/* The .vtu reader on a file already in memory (buf[size] must be '\0'); path names it
 * in messages. vtu_reader.c (qtm_io_read_vtu reads the file and calls it). */
qtm_status qtm_io_vtu_parse(qtm_context *ctx, const char *path, const char *buf, size_t size,
                            qtm_mesh **out);

/* Index of a VTK type name (Int8 ... Float64) of length len, or -1. */
int qtm_io_vtu_type(const char *name, size_t len);
/* The line (1-based) of position p in the file. */
unsigned long long qtm_io_vtu_line(const qtm_vtu_file *f, const char *p);
/* Records "FILE:LINE: message" for position p and returns QTM_ERR_INPUT. */
qtm_status qtm_io_vtu_fail(const qtm_vtu_file *f, const char *p, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* The unsigned integer of size bytes at b in the given byte order. */
uint64_t qtm_io_vtu_load(const unsigned char *b, unsigned size, int big);
/* The bytes of a binary (base64 or appended) array, decompressed: *nbytes of them at
 * *data, which is either in the file or *owned (free it). vtu_binary.c. */
qtm_status qtm_io_vtu_binary(const qtm_vtu_file *f, const qtm_vtu_array *a, const char *what,
                             const unsigned char **data, size_t *nbytes, unsigned char **owned);
/* Reads exactly count values of array a (what names it in messages) into d (as doubles)
 * or iv (as integers: the array must have an integer type); one of them is NULL. */
qtm_status qtm_io_vtu_values(const qtm_vtu_file *f, const qtm_vtu_array *a, const char *what,
                             size_t count, double *d, int64_t *iv);

#endif
