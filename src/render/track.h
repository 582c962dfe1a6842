/* What the renderer reads from a track beyond the public API. */
#ifndef VBI_RENDER_TRACK_H
#define VBI_RENDER_TRACK_H

#include "vbi/render.h"

/* The inset's curve: n points of (t, w_mid). */
long render_track_curve(const vbi_render_track *tr, const double **t, const double **w);

/* The run's end time. */
double render_track_t_end(const vbi_render_track *tr);

#endif
