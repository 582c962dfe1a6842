/* The one plotter: axes with nice ticks, curves, a cursor and a legend,
 * drawn on a canvas. The frame's inset uses it, and so will the report
 * figures, so it knows nothing of vehicles or bridges.
 *
 *     plot p;
 *     plot_begin(&p, cv, ta, (plot_rect){x, y, w, h});
 *     plot_set_x(&p, 0, t_end, "time t (s)");
 *     plot_set_y(&p, ymin, ymax, "w_mid (mm)");      // ranges widened to ticks
 *     plot_axes(&p);
 *     plot_curve(&p, t, w, n, colour, 2.0f);
 *     plot_legend(&p, entries, 2, PLOT_LEGEND_INSIDE);                   */
#ifndef VBI_RENDER_PLOT_H
#define VBI_RENDER_PLOT_H

#include "render/canvas.h"
#include "render/text.h"

#define PLOT_MAX_TICKS 16

typedef struct plot_rect {
    float x, y, w, h; /* px, y down */
} plot_rect;

/* Ticks at first, first + step, ... (count of them), covering [lo, hi]. */
typedef struct plot_ticks {
    double first, step;
    int count;
    int decimals; /* for the labels */
} plot_ticks;

typedef struct plot_axis {
    double lo, hi;
    plot_ticks ticks;
    const char *label;
} plot_axis;

typedef struct plot {
    canvas *cv;
    const text_atlas *ta;
    plot_rect outer; /* everything, labels included */
    plot_rect area;  /* the data area inside the axes */
    plot_axis x, y;
    float line_scale; /* widths of the grid, box and ticks; plot_begin sets 1 */
} plot;

typedef struct plot_legend_entry {
    const char *label;
    rgba8 color;
    float width;
    const float *dash; /* optional dash pattern (canvas_stroke_dashed), NULL: solid */
    int n_dash;
} plot_legend_entry;

/* Ticks for [lo, hi] at a 1-2-5 step giving at most max_ticks of them. */
plot_ticks plot_nice_ticks(double lo, double hi, int max_ticks);

/* Formats v with the ticks' decimals, a true minus sign, no "-0". */
void plot_format_tick(double v, int decimals, char *out, size_t outsz);

/* Starts a plot in rect r (px); the data area leaves room for labels. */
void plot_begin(plot *p, canvas *cv, const text_atlas *ta, plot_rect r);

/* The x range and label; the range is used as given (time axes). */
void plot_set_x(plot *p, double lo, double hi, const char *label);

/* The y range, widened outwards to whole ticks, and label. */
void plot_set_y(plot *p, double lo, double hi, const char *label);

/* The y range used as given (a heat map's cell edges), and label. */
void plot_set_y_exact(plot *p, double lo, double hi, const char *label);

/* The box and the tick marks alone, over what was drawn into the area. */
void plot_frame(plot *p);

/* Data to pixel coordinates. */
float plot_px(const plot *p, double x);
float plot_py(const plot *p, double y);

/* Background, light grid, the axes box, ticks, tick labels and axis labels. */
void plot_axes(plot *p);

/* A polyline through n points, clipped to the data area's x range. */
void plot_curve(plot *p, const double *x, const double *y, int n, rgba8 c, float width);

/* As plot_curve, with a dash pattern (px, on/off pairs) running along it. */
void plot_curve_dashed(plot *p, const double *x, const double *y, int n, rgba8 c, float width,
                       const float *dash, int n_dash);

/* A vertical line at x across the data area (a time cursor). */
void plot_vline(plot *p, double x, rgba8 c, float width, bool dashed);

/* A dot at (x, y). */
void plot_dot(plot *p, double x, double y, float radius, rgba8 c);

/* A horizontal line at y (a zero or reference line). */
void plot_hline(plot *p, double y, rgba8 c, float width, bool dashed);

typedef enum plot_legend_place {
    PLOT_LEGEND_INSIDE, /* a box in the upper right corner of the data area */
    PLOT_LEGEND_ABOVE   /* one row over the data area's right end, outside it */
} plot_legend_place;

/* A legend of n line samples and labels. */
void plot_legend(plot *p, const plot_legend_entry *entries, int n, plot_legend_place place);

/* Size in px of the boxed legend plot_legend_at draws. */
void plot_legend_size(const plot *p, const plot_legend_entry *entries, int n, float *w, float *h);

/* The boxed legend with its top left corner at (x, y) px. */
void plot_legend_at(plot *p, const plot_legend_entry *entries, int n, float x, float y);

#endif
