/* Axes, ticks and curves. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/number_text.h"
#include "render/plot.h"

static const rgba8 INK = {40, 40, 40, 255};
static const rgba8 GRID = {228, 228, 228, 255};
static const rgba8 PAPER = {255, 255, 255, 255};

plot_ticks plot_nice_ticks(double lo, double hi, int max_ticks)
{
    plot_ticks t = {lo, 1.0, 1, 0};
    if (!(hi > lo) || !isfinite(lo) || !isfinite(hi)) return t;
    if (max_ticks < 2) max_ticks = 2;
    if (max_ticks > PLOT_MAX_TICKS) max_ticks = PLOT_MAX_TICKS;
    double raw = (hi - lo) / (max_ticks - 1);
    double mag = pow(10.0, floor(log10(raw)));
    static const double mult[] = {1, 2, 2.5, 5, 10};
    double step = 10 * mag;
    for (int i = 0; i < 5; i++) {
        double s = mult[i] * mag;
        double first = ceil(lo / s - 1e-9) * s;
        int count = (int)floor((hi - first) / s + 1e-9) + 1;
        if (count <= max_ticks) { step = s; break; }
    }
    t.step = step;
    t.first = ceil(lo / step - 1e-9) * step;
    t.count = (int)floor((hi - t.first) / step + 1e-9) + 1;
    /* 2.5 steps need one more decimal than their magnitude */
    int dec = (int)-floor(log10(step) + 1e-9);
    if (fabs(step / pow(10.0, floor(log10(step) + 1e-9)) - 2.5) < 1e-9) dec++;
    t.decimals = dec > 0 ? dec : 0;
    return t;
}

void plot_format_tick(double v, int decimals, char *out, size_t outsz)
{
    if (decimals > 12) decimals = 12;
    if (!(fabs(v) < 1e15)) v = 0; /* ticks are finite and modest; keep the text short */
    number_text_format(out, outsz, "%.*f", decimals, v);
}

void plot_begin(plot *p, canvas *cv, const text_atlas *ta, plot_rect r)
{
    memset(p, 0, sizeof *p);
    p->cv = cv;
    p->ta = ta;
    p->outer = r;
    float em = (float)ta->styles[TEXT_SMALL].px;
    float left = 4.4f * em, bottom = 2.9f * em, top = 0.8f * em, right = 1.0f * em;
    p->area = (plot_rect){r.x + left, r.y + top, r.w - left - right, r.h - top - bottom};
    p->x = (plot_axis){0, 1, plot_nice_ticks(0, 1, 6), ""};
    p->y = p->x;
    p->line_scale = 1.0f;
}

void plot_set_x(plot *p, double lo, double hi, const char *label)
{
    if (!(hi > lo)) hi = lo + 1;
    int max_ticks = (int)(p->area.w / (5.0f * (float)p->ta->styles[TEXT_SMALL].px)) + 1;
    p->x = (plot_axis){lo, hi, plot_nice_ticks(lo, hi, max_ticks), label};
}

void plot_set_y(plot *p, double lo, double hi, const char *label)
{
    if (!(hi > lo)) { lo -= 0.5; hi += 0.5; }
    int max_ticks = (int)(p->area.h / (2.6f * (float)p->ta->styles[TEXT_SMALL].px)) + 1;
    plot_ticks t = plot_nice_ticks(lo, hi, max_ticks);
    /* widen to whole ticks so the curve never touches the box */
    double lo2 = floor(lo / t.step + 1e-9) * t.step, hi2 = ceil(hi / t.step - 1e-9) * t.step;
    t = plot_nice_ticks(lo2, hi2, max_ticks + 1);
    p->y = (plot_axis){lo2, hi2, t, label};
}

void plot_set_y_exact(plot *p, double lo, double hi, const char *label)
{
    if (!(hi > lo)) hi = lo + 1;
    int max_ticks = (int)(p->area.h / (2.6f * (float)p->ta->styles[TEXT_SMALL].px)) + 1;
    p->y = (plot_axis){lo, hi, plot_nice_ticks(lo, hi, max_ticks), label};
}

float plot_px(const plot *p, double x)
{
    return p->area.x + (float)((x - p->x.lo) / (p->x.hi - p->x.lo)) * p->area.w;
}

float plot_py(const plot *p, double y)
{
    return p->area.y + p->area.h - (float)((y - p->y.lo) / (p->y.hi - p->y.lo)) * p->area.h;
}

static void tick_labels(plot *p)
{
    const text_atlas *ta = p->ta;
    float em = (float)ta->styles[TEXT_SMALL].px, tick = 0.35f * em;
    char buf[64];
    plot_rect a = p->area;
    for (int i = 0; i < p->x.ticks.count; i++) {
        double v = p->x.ticks.first + i * p->x.ticks.step;
        float x = plot_px(p, v);
        canvas_line(p->cv, x, a.y + a.h, x, a.y + a.h - tick, p->line_scale, INK);
        plot_format_tick(v, p->x.ticks.decimals, buf, sizeof buf);
        text_draw(ta, p->cv, TEXT_SMALL, x, a.y + a.h + 1.25f * em, buf, INK, 0.5f);
    }
    for (int i = 0; i < p->y.ticks.count; i++) {
        double v = p->y.ticks.first + i * p->y.ticks.step;
        float y = plot_py(p, v);
        canvas_line(p->cv, a.x, y, a.x + tick, y, p->line_scale, INK);
        plot_format_tick(v, p->y.ticks.decimals, buf, sizeof buf);
        text_draw(ta, p->cv, TEXT_SMALL, a.x - 0.4f * em, y + 0.36f * em, buf, INK, 1.0f);
    }
}

void plot_axes(plot *p)
{
    plot_rect a = p->area;
    const text_atlas *ta = p->ta;
    float em = (float)ta->styles[TEXT_SMALL].px;
    for (int i = 0; i < p->x.ticks.count; i++) {
        float x = plot_px(p, p->x.ticks.first + i * p->x.ticks.step);
        canvas_line(p->cv, x, a.y, x, a.y + a.h, p->line_scale, GRID);
    }
    for (int i = 0; i < p->y.ticks.count; i++) {
        float y = plot_py(p, p->y.ticks.first + i * p->y.ticks.step);
        canvas_line(p->cv, a.x, y, a.x + a.w, y, p->line_scale, GRID);
    }
    float box[8] = {a.x, a.y, a.x + a.w, a.y, a.x + a.w, a.y + a.h, a.x, a.y + a.h};
    canvas_stroke(p->cv, box, 4, 1.2f * p->line_scale, INK, true);
    tick_labels(p);
    text_draw(ta, p->cv, TEXT_SMALL, a.x + 0.5f * a.w, a.y + a.h + 2.6f * em, p->x.label, INK, 0.5f);
    text_draw_up(ta, p->cv, TEXT_SMALL, p->outer.x + 1.0f * em, a.y + 0.5f * a.h, p->y.label, INK);
}

void plot_frame(plot *p)
{
    plot_rect a = p->area;
    float tick = 0.35f * (float)p->ta->styles[TEXT_SMALL].px;
    for (int i = 0; i < p->x.ticks.count; i++) {
        float x = plot_px(p, p->x.ticks.first + i * p->x.ticks.step);
        canvas_line(p->cv, x, a.y + a.h, x, a.y + a.h - tick, p->line_scale, INK);
    }
    for (int i = 0; i < p->y.ticks.count; i++) {
        float y = plot_py(p, p->y.ticks.first + i * p->y.ticks.step);
        canvas_line(p->cv, a.x, y, a.x + tick, y, p->line_scale, INK);
    }
    float box[8] = {a.x, a.y, a.x + a.w, a.y, a.x + a.w, a.y + a.h, a.x, a.y + a.h};
    canvas_stroke(p->cv, box, 4, 1.2f * p->line_scale, INK, true);
}

/* The points of a curve inside the x range, in px; returns how many. */
static int curve_pixels(const plot *p, const double *x, const double *y, int n, float *xy)
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        if (x[i] < p->x.lo || x[i] > p->x.hi || !isfinite(y[i])) continue;
        xy[2 * m] = plot_px(p, x[i]);
        xy[2 * m + 1] = plot_py(p, y[i]);
        m++;
    }
    return m;
}

void plot_curve_dashed(plot *p, const double *x, const double *y, int n, rgba8 c, float width,
                       const float *dash, int n_dash)
{
    if (n < 2) return;
    float *xy = malloc((size_t)n * 2 * sizeof *xy);
    if (!xy) { p->cv->out_of_memory = true; return; }
    int m = curve_pixels(p, x, y, n, xy);
    canvas_stroke_dashed(p->cv, xy, m, width, c, dash, dash ? n_dash : 0);
    free(xy);
}

void plot_curve(plot *p, const double *x, const double *y, int n, rgba8 c, float width)
{
    plot_curve_dashed(p, x, y, n, c, width, NULL, 0);
}

void plot_vline(plot *p, double x, rgba8 c, float width, bool dashed)
{
    float px = plot_px(p, x);
    if (dashed)
        canvas_dashed(p->cv, px, p->area.y, px, p->area.y + p->area.h, width, 5.0f, 3.0f, c);
    else
        canvas_line(p->cv, px, p->area.y, px, p->area.y + p->area.h, width, c);
}

void plot_hline(plot *p, double y, rgba8 c, float width, bool dashed)
{
    float py = plot_py(p, y);
    if (dashed)
        canvas_dashed(p->cv, p->area.x, py, p->area.x + p->area.w, py, width, 5.0f, 3.0f, c);
    else
        canvas_line(p->cv, p->area.x, py, p->area.x + p->area.w, py, width, c);
}

void plot_dot(plot *p, double x, double y, float radius, rgba8 c)
{
    canvas_disc(p->cv, plot_px(p, x), plot_py(p, y), radius, c);
}

void plot_legend(plot *p, const plot_legend_entry *entries, int n, plot_legend_place place)
{
    const text_atlas *ta = p->ta;
    float em = (float)ta->styles[TEXT_SMALL].px, sample = 2.0f * em;
    if (place == PLOT_LEGEND_ABOVE) {
        /* one row, right-aligned over the data area, outside it */
        float x = p->area.x + p->area.w, cy = p->outer.y - 0.45f * em;
        for (int i = n - 1; i >= 0; i--) {
            float w = text_width(ta, TEXT_SMALL, entries[i].label);
            x -= w;
            text_draw(ta, p->cv, TEXT_SMALL, x, cy + 0.36f * em, entries[i].label, INK, 0);
            x -= 0.5f * em + sample;
            canvas_line(p->cv, x, cy, x + sample, cy, entries[i].width, entries[i].color);
            x -= 1.5f * em;
        }
        return;
    }
    float w, h;
    plot_legend_size(p, entries, n, &w, &h);
    plot_legend_at(p, entries, n, p->area.x + p->area.w - w - 0.6f * em, p->area.y + 0.6f * em);
}

/* The legend's line sample length and widest label, px. */
static void legend_metrics(const plot *p, const plot_legend_entry *entries, int n, float *sample,
                           float *wide)
{
    const text_atlas *ta = p->ta;
    float em = (float)ta->styles[TEXT_SMALL].px;
    *sample = 2.0f * em;
    *wide = 0;
    for (int i = 0; i < n; i++) {
        *wide = fmaxf(*wide, text_width(ta, TEXT_SMALL, entries[i].label));
        if (entries[i].dash) *sample = 3.2f * em; /* room for a whole dash pattern */
    }
}

void plot_legend_size(const plot *p, const plot_legend_entry *entries, int n, float *w, float *h)
{
    float em = (float)p->ta->styles[TEXT_SMALL].px, sample, wide;
    legend_metrics(p, entries, n, &sample, &wide);
    *w = wide + sample + 1.6f * em;
    *h = 1.45f * em * (float)n + 0.6f * em;
}

void plot_legend_at(plot *p, const plot_legend_entry *entries, int n, float x, float y)
{
    const text_atlas *ta = p->ta;
    float em = (float)ta->styles[TEXT_SMALL].px, line = 1.45f * em, w, h, sample, wide;
    plot_legend_size(p, entries, n, &w, &h);
    legend_metrics(p, entries, n, &sample, &wide);
    canvas_rect(p->cv, x, y, w, h, PAPER);
    float box[8] = {x, y, x + w, y, x + w, y + h, x, y + h};
    canvas_stroke(p->cv, box, 4, p->line_scale, (rgba8){190, 190, 190, 255}, true);
    for (int i = 0; i < n; i++) {
        float cy = y + 0.3f * em + line * ((float)i + 0.5f);
        float seg[4] = {x + 0.5f * em, cy, x + 0.5f * em + sample, cy};
        canvas_stroke_dashed(p->cv, seg, 2, entries[i].width, entries[i].color, entries[i].dash,
                             entries[i].dash ? entries[i].n_dash : 0);
        text_draw(ta, p->cv, TEXT_SMALL, x + sample + 1.0f * em, cy + 0.36f * em, entries[i].label, INK, 0);
    }
}
