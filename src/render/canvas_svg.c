/* The canvas as SVG: each drawing call of a canvas whose svg stream is set
 * becomes one element, in drawing order, in the canvas's pixel coordinates.
 * Text stays text (DejaVu Sans, the size the atlas baked), so a figure is
 * searchable and sharp at any zoom. */
#include <stdio.h>

#include "render/canvas.h"

bool canvas_svg_records(const canvas *cv)
{
    return cv->svg && cv->svg_depth == 0;
}

static void colour(FILE *f, const char *attr, rgba8 c)
{
    fprintf(f, " %s=\"#%02x%02x%02x\"", attr, c.r, c.g, c.b);
    if (c.a < 255) fprintf(f, " %s-opacity=\"%.3f\"", attr, c.a / 255.0);
}

static void points(FILE *f, const float *xy, int n)
{
    fputs(" points=\"", f);
    for (int i = 0; i < n; i++) fprintf(f, "%s%.2f,%.2f", i ? " " : "", xy[2 * i], xy[2 * i + 1]);
    fputc('"', f);
}

void canvas_svg_polyline(canvas *cv, const float *xy, int n, float width, rgba8 c, bool closed,
                         const float *pattern, int n_pattern)
{
    FILE *f = cv->svg;
    fputs(closed ? "<polygon" : "<polyline", f);
    points(f, xy, n);
    fputs(" fill=\"none\"", f);
    colour(f, "stroke", c);
    fprintf(f, " stroke-width=\"%.2f\" stroke-linejoin=\"round\"", width);
    if (n_pattern >= 2) {
        fputs(" stroke-dasharray=\"", f);
        for (int i = 0; i < n_pattern; i++) fprintf(f, "%s%.2f", i ? " " : "", pattern[i]);
        fputc('"', f);
    }
    fputs("/>\n", f);
}

void canvas_svg_polygon(canvas *cv, const float *xy, int n, rgba8 c)
{
    fputs("<polygon", cv->svg);
    points(cv->svg, xy, n);
    colour(cv->svg, "fill", c);
    fputs("/>\n", cv->svg);
}

void canvas_svg_rect(canvas *cv, float x, float y, float w, float h, rgba8 c)
{
    fprintf(cv->svg, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\"", x, y, w, h);
    colour(cv->svg, "fill", c);
    fputs("/>\n", cv->svg);
}

void canvas_svg_circle(canvas *cv, float cx, float cy, float r, float width, rgba8 c, bool filled)
{
    fprintf(cv->svg, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\"", cx, cy, r);
    if (filled) colour(cv->svg, "fill", c);
    else {
        fputs(" fill=\"none\"", cv->svg);
        colour(cv->svg, "stroke", c);
        fprintf(cv->svg, " stroke-width=\"%.2f\"", width);
    }
    fputs("/>\n", cv->svg);
}

void canvas_svg_text(canvas *cv, float x, float y, float px, bool bold, float align, bool up,
                     const char *utf8, rgba8 c)
{
    FILE *f = cv->svg;
    const char *anchor = align >= 0.75f ? "end" : align >= 0.25f ? "middle" : "start";
    if (up) fprintf(f, "<text transform=\"translate(%.2f %.2f) rotate(-90)\"", x, y);
    else fprintf(f, "<text x=\"%.2f\" y=\"%.2f\"", x, y);
    fprintf(f, " font-size=\"%.1f\" text-anchor=\"%s\"%s", px, anchor, bold ? " font-weight=\"bold\"" : "");
    colour(f, "fill", c);
    fputc('>', f);
    for (const char *s = utf8; *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        default: fputc(*s, f);
        }
    }
    fputs("</text>\n", f);
}
