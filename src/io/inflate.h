/* zlib stream decoder (RFC 1950 wrapper around RFC 1951 DEFLATE), for the compressed
 * blocks of VTK XML files (vtkZLibDataCompressor). No dependency on libz.
 * Private to src/io (prefix qtm_io_). */
#ifndef QTM_IO_INFLATE_H
#define QTM_IO_INFLATE_H

#include <stddef.h>

/* Decodes the zlib stream in[0, n) into out, which must come out exactly out_n bytes
 * long (the size the caller knows from its container). Returns NULL on success, else
 * a short reason ("bad zlib header", "corrupt data", "checksum mismatch", ...). */
const char *qtm_io_inflate(const unsigned char *in, size_t n, unsigned char *out, size_t out_n);

#endif
