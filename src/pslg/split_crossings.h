/* Crossing segments made valid input by inserting their crossing points (Triangle
 * does this by default; qtmesh only on request, qtm_input_split_crossings, CLI
 * --split-crossings, because the inserted point is rounded).
 *
 * Each pair of segments that cross at a point interior to both gets a new vertex at
 * the crossing, rounded to doubles and kept inside both segments' bounding boxes;
 * both segments are split there, the pieces keeping the segment's marker, source
 * line and user index. A rounded point lies off the exact lines, so the pieces can
 * cross other segments: the pass repeats until nothing crosses (a bounded number of
 * rounds). Vertices that then lie exactly on a piece are split at later, as for any
 * input (split_segments.h). Overlapping segments stay an error. Prefix
 * qtm_pslg_split_crossings. */
#ifndef QTM_PSLG_SPLIT_CROSSINGS_H
#define QTM_PSLG_SPLIT_CROSSINGS_H

#include "../core.h"

/* At most this many rounds of inserting crossing points. */
#define QTM_PSLG_CROSSING_ROUNDS 16

#endif
