/* The heat-map kind of report figure (vbi_figure.map): cells in viridis, a
 * colour bar, a marked cell; drawn with plot.c's axes, so it looks like the
 * line figures. */
#ifndef VBI_RENDER_FIGURE_MAP_H
#define VBI_RENDER_FIGURE_MAP_H

#include "render/plot.h"
#include "vbi/figure.h"

/* Checks m (sizes, data, ascending axes); the message names the field. */
vbi_status figure_map_check(const vbi_figure_map *m, char *err, size_t errsz);

/* Draws the map of f into rect r (px) of the canvas: axes, cells, colour
 * bar, mark; k is the text and line scale. Fills the bar's part of layout. */
void figure_map_compose(plot *p, canvas *cv, const text_atlas *ta, const vbi_figure *f, plot_rect r,
                        float k, vbi_figure_layout *bar);

#endif
