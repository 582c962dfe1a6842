/* Heat-map figures: one rectangle per cell, pixel-snapped so neighbours
 * share their edge exactly (no seams, no overlaps), a colour bar with nice
 * ticks beside the plot, and a ring-and-cross mark with a boxed label. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "render/figure_map.h"

static const rgba8 INK = {25, 25, 25, 255};
static const rgba8 NO_VALUE = {214, 214, 214, 255};
static const rgba8 WHITE = {255, 255, 255, 255};

/* matplotlib's viridis at t = 0, 1/8, ..., 1 (as R's viridisLite::viridis(9)):
 * perceptually uniform, and it still reads in grey. */
static const unsigned char VIRIDIS[9][3] = {
    {68, 1, 84},    {71, 45, 123},  {59, 82, 139},  {44, 114, 142}, {33, 144, 140},
    {39, 173, 129}, {93, 200, 99},  {170, 220, 50}, {253, 231, 37}};

void vbi_figure_viridis(double t, unsigned char rgb[3])
{
    if (!(t > 0)) t = 0; /* NaN too */
    if (t > 1) t = 1;
    double u = t * 8;
    int i = (int)u;
    if (i > 7) i = 7;
    double f = u - i;
    for (int c = 0; c < 3; c++)
        rgb[c] = (unsigned char)lround(VIRIDIS[i][c] + f * (VIRIDIS[i + 1][c] - VIRIDIS[i][c]));
}

static rgba8 viridis8(double t)
{
    unsigned char c[3];
    vbi_figure_viridis(t, c);
    return (rgba8){c[0], c[1], c[2], 255};
}

static bool ascending(const double *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i]) || (i > 0 && !(v[i] > v[i - 1]))) return false;
    return true;
}

vbi_status figure_map_check(const vbi_figure_map *m, char *err, size_t errsz)
{
    if (m->nx < 1 || m->ny < 1 || (long)m->nx * m->ny > 4000000L)
        return vbi_fail(err, errsz, VBI_ERR_INPUT, "figure map of %d x %d cells", m->nx, m->ny);
    if (!m->x || !m->y || !m->z) return vbi_fail(err, errsz, VBI_ERR_INPUT, "figure map has no data");
    if (!ascending(m->x, m->nx)) return vbi_fail(err, errsz, VBI_ERR_INPUT, "figure map x values are not ascending");
    if (!ascending(m->y, m->ny)) return vbi_fail(err, errsz, VBI_ERR_INPUT, "figure map y values are not ascending");
    return VBI_OK;
}

/* Edge i (0..n) of the cells centred on v[0..n-1]. */
static double edge(const double *v, int n, int i)
{
    if (n == 1) {
        double h = v[0] != 0 ? 0.05 * fabs(v[0]) : 0.5;
        return i == 0 ? v[0] - h : v[0] + h;
    }
    if (i == 0) return v[0] - 0.5 * (v[1] - v[0]);
    if (i == n) return v[n - 1] + 0.5 * (v[n - 1] - v[n - 2]);
    return 0.5 * (v[i - 1] + v[i]);
}

static void z_range(const vbi_figure_map *m, double *lo, double *hi, bool *any_nan)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    *any_nan = false;
    for (long i = 0; i < (long)m->nx * m->ny; i++) {
        if (!isfinite(m->z[i])) { *any_nan = true; continue; }
        *lo = fmin(*lo, m->z[i]);
        *hi = fmax(*hi, m->z[i]);
    }
    if (!(*hi >= *lo)) { *lo = 0; *hi = 1; }
    if (!(*hi > *lo)) { *lo -= 0.5; *hi += 0.5; }
}

static void cells(plot *p, const vbi_figure_map *m, double zlo, double zhi)
{
    for (int iy = 0; iy < m->ny; iy++) {
        /* y grows upwards: the top edge of a cell is its upper value's edge */
        float y0 = roundf(plot_py(p, edge(m->y, m->ny, iy + 1))), y1 = roundf(plot_py(p, edge(m->y, m->ny, iy)));
        for (int ix = 0; ix < m->nx; ix++) {
            float x0 = roundf(plot_px(p, edge(m->x, m->nx, ix))), x1 = roundf(plot_px(p, edge(m->x, m->nx, ix + 1)));
            double z = m->z[(size_t)iy * (size_t)m->nx + (size_t)ix];
            rgba8 c = isfinite(z) ? viridis8((z - zlo) / (zhi - zlo)) : NO_VALUE;
            canvas_rect(p->cv, x0, y0, x1 - x0, y1 - y0, c);
        }
    }
}

/* The colour bar in bar->bar_*: a stack of one-pixel slabs, a box, ticks
 * and labels on its right, and the label reading upwards beyond them. */
static void colour_bar(plot *p, const vbi_figure_map *m, const vbi_figure_layout *bar, float k)
{
    const text_atlas *ta = p->ta;
    float em = (float)ta->styles[TEXT_SMALL].px;
    float x = (float)bar->bar_x, y = (float)bar->bar_y, w = (float)bar->bar_w, h = (float)bar->bar_h;
    for (int j = 0; j < (int)h; j++)
        canvas_rect(p->cv, x, y + h - (float)(j + 1), w, 1, viridis8(((double)j + 0.5) / h));
    float box[8] = {x, y, x + w, y, x + w, y + h, x, y + h};
    canvas_stroke(p->cv, box, 4, 1.2f * k, INK, true);
    int max_ticks = (int)(h / (2.6f * em)) + 1;
    plot_ticks t = plot_nice_ticks(bar->z_lo, bar->z_hi, max_ticks);
    float widest = 0;
    char buf[64];
    for (int i = 0; i < t.count; i++) {
        double v = t.first + i * t.step;
        float ty = y + h - (float)((v - bar->z_lo) / (bar->z_hi - bar->z_lo)) * h;
        canvas_line(p->cv, x + w, ty, x + w + 0.35f * em, ty, k, INK);
        plot_format_tick(v, t.decimals, buf, sizeof buf);
        text_draw(ta, p->cv, TEXT_SMALL, x + w + 0.55f * em, ty + 0.36f * em, buf, INK, 0);
        widest = fmaxf(widest, text_width(ta, TEXT_SMALL, buf));
    }
    if (m->z_label)
        text_draw_up(ta, p->cv, TEXT_SMALL, x + w + 1.1f * em + widest + (float)ta->styles[TEXT_SMALL].ascender,
                     y + 0.5f * h, m->z_label, INK);
}

/* The ring and cross, and the label in a white box on the side with room. */
static void mark(plot *p, const vbi_figure_map *m, float k)
{
    const text_atlas *ta = p->ta;
    float em = (float)ta->styles[TEXT_SMALL].px, r = 0.75f * em;
    float cx = plot_px(p, m->mark_x), cy = plot_py(p, m->mark_y);
    canvas_circle(p->cv, cx, cy, r, 3.2f * k, WHITE);
    canvas_circle(p->cv, cx, cy, r, 1.4f * k, INK);
    canvas_line(p->cv, cx - 1.6f * r, cy, cx - 0.45f * r, cy, 1.4f * k, INK);
    canvas_line(p->cv, cx + 0.45f * r, cy, cx + 1.6f * r, cy, 1.4f * k, INK);
    canvas_line(p->cv, cx, cy - 1.6f * r, cx, cy - 0.45f * r, 1.4f * k, INK);
    canvas_line(p->cv, cx, cy + 0.45f * r, cx, cy + 1.6f * r, 1.4f * k, INK);
    if (!m->mark_label || !m->mark_label[0]) return;
    float tw = text_width(ta, TEXT_SMALL, m->mark_label), pad = 0.4f * em;
    float bw = tw + 2 * pad, bh = 1.5f * em;
    plot_rect a = p->area;
    /* left of the mark when it is in the right half, below it when in the top half */
    float bx = cx > a.x + 0.5f * a.w ? cx - 1.9f * r - bw : cx + 1.9f * r;
    float by = cy < a.y + 0.5f * a.h ? cy + 1.2f * r : cy - 1.2f * r - bh;
    bx = fmaxf(a.x + 0.3f * em, fminf(bx, a.x + a.w - bw - 0.3f * em));
    by = fmaxf(a.y + 0.3f * em, fminf(by, a.y + a.h - bh - 0.3f * em));
    canvas_rect(p->cv, bx, by, bw, bh, WHITE);
    float outline[8] = {bx, by, bx + bw, by, bx + bw, by + bh, bx, by + bh};
    canvas_stroke(p->cv, outline, 4, k, INK, true);
    text_draw(ta, p->cv, TEXT_SMALL, bx + pad, by + 0.5f * bh + 0.36f * em, m->mark_label, INK, 0);
}

/* The width the colour bar's strip needs: gap, bar, tick labels, label. */
static float bar_strip(const text_atlas *ta, double zlo, double zhi)
{
    float em = (float)ta->styles[TEXT_SMALL].px, widest = 0;
    plot_ticks t = plot_nice_ticks(zlo, zhi, 8);
    char buf[64];
    for (int i = 0; i < t.count; i++) {
        plot_format_tick(t.first + i * t.step, t.decimals + 1, buf, sizeof buf);
        widest = fmaxf(widest, text_width(ta, TEXT_SMALL, buf));
    }
    return 1.2f * em + 1.2f * em + 1.1f * em + widest + 1.6f * em;
}

void figure_map_compose(plot *p, canvas *cv, const text_atlas *ta, const vbi_figure *f, plot_rect r,
                        float k, vbi_figure_layout *bar)
{
    const vbi_figure_map *m = f->map;
    float em = (float)ta->styles[TEXT_SMALL].px;
    double zlo, zhi;
    bool any_nan;
    z_range(m, &zlo, &zhi, &any_nan);
    r.w -= bar_strip(ta, zlo, zhi);
    plot_begin(p, cv, ta, r);
    p->line_scale = k;
    plot_set_x(p, edge(m->x, m->nx, 0), edge(m->x, m->nx, m->nx), f->x_label ? f->x_label : "");
    plot_set_y_exact(p, edge(m->y, m->ny, 0), edge(m->y, m->ny, m->ny), f->y_label ? f->y_label : "");
    plot_axes(p);
    cells(p, m, zlo, zhi);
    plot_frame(p);
    /* a grey swatch under the bar says what grey cells mean, when there are any */
    float swatch = any_nan ? 2.2f * em : 0;
    bar->bar_x = roundf(p->area.x + p->area.w + 1.2f * em);
    bar->bar_y = p->area.y;
    bar->bar_w = roundf(1.2f * em);
    bar->bar_h = roundf(p->area.h - swatch);
    bar->z_lo = zlo;
    bar->z_hi = zhi;
    colour_bar(p, m, bar, k);
    if (any_nan) {
        float sy = (float)(bar->bar_y + bar->bar_h) + 0.9f * em;
        canvas_rect(cv, (float)bar->bar_x, sy, (float)bar->bar_w, 1.0f * em, NO_VALUE);
        text_draw(ta, cv, TEXT_SMALL, (float)(bar->bar_x + bar->bar_w) + 0.55f * em, sy + 0.85f * em, "failed",
                  INK, 0);
    }
    if (m->mark) mark(p, m, k);
}
