/* Internal helpers around the PSLG part of qtm_input (segments, holes, regions) that
 * also record source lines, for readers. Prefix qtm_pslg_input_. */
#ifndef QTM_PSLG_INPUT_H
#define QTM_PSLG_INPUT_H

#include "../core.h"

/* As the public add functions, with lines[i] the file line of item i (lines may be
 * NULL: unknown). On failure the input is unchanged. */
qtm_status qtm_pslg_input_add_segments(qtm_context *ctx, qtm_input *in, size_t n,
                                       const uint32_t *endpoints, const int32_t *markers,
                                       const uint32_t *lines);
qtm_status qtm_pslg_input_add_holes(qtm_context *ctx, qtm_input *in, size_t n,
                                    const double *xy, const uint32_t *lines);
qtm_status qtm_pslg_input_add_regions(qtm_context *ctx, qtm_input *in, size_t n,
                                      const double *xy, const double *attr,
                                      const double *max_area, const uint32_t *lines);
/* Records the boundary markers of the first n points (NULL: all 0). */
qtm_status qtm_pslg_input_set_point_markers(qtm_context *ctx, qtm_input *in, size_t n,
                                            const int32_t *markers);
/* Records the file name the input was read from (copied). */
qtm_status qtm_pslg_input_set_source(qtm_context *ctx, qtm_input *in, const char *path);

/* "FILE:LINE: " (or "" when the line is unknown) into buf, for messages. */
const char *qtm_pslg_input_where(const qtm_input *in, uint32_t line, char *buf, size_t len);

#endif
