/* The page's plot: one bar per image in name order (the order of a frame
 * sequence), its height the share of changed pixels, so that a change
 * beginning at frame 100 shows as a step at 100. Inline SVG, no script. */
#include <stdio.h>
#include <string.h>

#include "regress/regress_write.h"

enum { W = 960, H = 250, LEFT = 64, RIGHT = 16, TOP = 30, BOTTOM = 54, MAX_BAR = 24, STRIP = 6 };

static bool compared(const vbi_regress_item *it)
{
    return it->outcome == VBI_REGRESS_PASS || it->outcome == VBI_REGRESS_FAIL;
}

/* The largest share of changed pixels a pass allows, on the scale of the
 * first compared image (0 when no limit is given: no pixel may differ). */
static double limit_ratio(const vbi_regress_options *o, const vbi_regress_report *rep)
{
    double lim = -1;
    if (o->limits.max_diff_ratio >= 0) lim = o->limits.max_diff_ratio;
    for (long i = 0; i < rep->n && o->limits.max_diff_pixels >= 0; i++)
        if (compared(&rep->items[i]) && rep->items[i].diff.total_pixels > 0) {
            double r = (double)o->limits.max_diff_pixels / (double)rep->items[i].diff.total_pixels;
            if (lim < 0 || r < lim) lim = r;
            break;
        }
    return lim < 0 ? 0 : lim;
}

static void put_text(FILE *f, double x, double y, const char *anchor, const char *cls, const char *s)
{
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\" class=\"%s\">", x, y, anchor, cls);
    regress_put_escaped(f, s);
    fputs("</text>\n", f);
}

static void put_bar(FILE *f, const vbi_regress_item *it, long i, double x, double w, double ymax)
{
    const double ph = H - TOP - BOTTOM;
    double h = compared(it) ? ph * it->diff.diff_ratio / ymax : ph;
    const char *cls = it->outcome == VBI_REGRESS_PASS ? "pass" : compared(it) ? "fail" : "nc";
    fprintf(f, "<a href=\"#%s-%ld\"><rect class=\"b %s\" data-ratio=\"%.6g\" x=\"%.2f\" y=\"%.2f\" "
               "width=\"%.2f\" height=\"%.2f\"><title>",
            it->outcome == VBI_REGRESS_PASS ? "row" : "img", i, cls, compared(it) ? it->diff.diff_ratio : 1.0,
            x, TOP + ph - h, w, h);
    regress_put_escaped(f, it->name);
    if (compared(it))
        fprintf(f, ": %s, %.4f %% changed", vbi_regress_outcome_name(it->outcome), 100 * it->diff.diff_ratio);
    else
        fprintf(f, ": %s", vbi_regress_outcome_name(it->outcome));
    fputs("</title></rect></a>\n", f);
    /* the outcome strip under the axis: a failure of a few pixels has a bar
     * too low to see, its cell in the strip still shows */
    fprintf(f, "<rect class=\"s %s\" x=\"%.2f\" y=\"%.1f\" width=\"%.2f\" height=\"%d\"/>\n", cls, x, TOP + ph + 3, w,
            STRIP);
}

void regress_put_plot(FILE *f, const vbi_regress_options *o, const vbi_regress_report *rep)
{
    if (rep->n == 0) return;
    const double pw = W - LEFT - RIGHT, ph = H - TOP - BOTTOM, slot = pw / (double)rep->n;
    double lim = limit_ratio(o, rep), ymax = lim;
    long first_fail = -1;
    for (long i = 0; i < rep->n; i++) {
        const vbi_regress_item *it = &rep->items[i];
        if (compared(it) && it->diff.diff_ratio > ymax) ymax = it->diff.diff_ratio;
        if (first_fail < 0 && it->outcome != VBI_REGRESS_PASS) first_fail = i;
    }
    /* nothing differs anywhere: an axis to 0.01 % rather than to zero */
    ymax = ymax > 0 ? 1.08 * ymax : 1e-4;
    double w = slot < MAX_BAR ? slot : MAX_BAR;
    if (slot > 3) w *= 0.8; /* a gap between bars while there is room for one */

    fprintf(f, "<figure class=\"plot\"><svg viewBox=\"0 0 %d %d\" role=\"img\" aria-labelledby=\"plot-title\">\n"
               "<title id=\"plot-title\">Share of changed pixels of each image, in name order</title>\n",
            W, H);
    fprintf(f, "<line class=\"axis\" x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\"/>\n", LEFT, TOP + ph, W - RIGHT,
            TOP + ph);
    fprintf(f, "<line class=\"axis\" x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%.1f\"/>\n", LEFT, TOP, LEFT, TOP + ph);
    for (int k = 0; k <= 2; k++) {
        char label[32];
        double v = ymax * k / 2;
        snprintf(label, sizeof label, "%.3g %%", 100 * v);
        put_text(f, LEFT - 6, TOP + ph - ph * k / 2 + 4, "end", "tick", label);
    }
    for (long i = 0; i < rep->n; i++)
        put_bar(f, &rep->items[i], i, LEFT + slot * (double)i + (slot - w) / 2, w, ymax);
    if (lim > 0) {
        double y = TOP + ph - ph * lim / ymax;
        fprintf(f, "<line class=\"limit\" x1=\"%d\" y1=\"%.2f\" x2=\"%d\" y2=\"%.2f\"/>\n", LEFT, y, W - RIGHT, y);
        put_text(f, W - RIGHT, y - 4, "end", "tick", "limit of a pass");
    }
    put_text(f, LEFT, TOP + ph + STRIP + 18, "start", "tick", rep->items[0].name);
    if (rep->n > 1) put_text(f, W - RIGHT, TOP + ph + STRIP + 18, "end", "tick", rep->items[rep->n - 1].name);
    char label[VBI_REGRESS_NAME_SIZE + 64];
    snprintf(label, sizeof label, "%ld images in name order", rep->n);
    put_text(f, LEFT + pw / 2, H - 6, "middle", "tick", label);
    if (first_fail >= 0) {
        double x = LEFT + slot * ((double)first_fail + 0.5);
        fprintf(f, "<line class=\"first\" x1=\"%.2f\" y1=\"%d\" x2=\"%.2f\" y2=\"%.1f\"/>\n", x, TOP - 4, x,
                TOP + ph);
        snprintf(label, sizeof label, "first failure: %s (image %ld of %ld)", rep->items[first_fail].name,
                 first_fail + 1, rep->n);
        put_text(f, x, TOP - 10, x > W / 2 ? "end" : "start", "first", label);
    }
    fputs("</svg><figcaption>Each bar is one image (in name order, the order of a frame sequence); its "
          "height is the share of its pixels that differ from the baseline; the strip under the axis "
          "gives each image's result: red fails, green passes, pale red could not be compared (missing, "
          "extra or an error). A bar links to the image.</figcaption>"
          "</figure>\n",
          f);
}
