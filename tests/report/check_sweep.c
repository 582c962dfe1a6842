/* Checks of a sweep's part of a report, for CTest:
 *   check_sweep REPORT_DIR ID SUMMARY_JSON
 * - the worst-case label in report.html names summary.json's worst DAF
 *   (to 3 decimals) at its v0 and a;
 * - in figures/ID-daf-map.png, at the centre of every run's cell (placed by
 *   the figure's data-area and data-range), the viridis colour of its DAF on
 *   the data-z scale, or light grey for a failed run (from data/ID-sweep.csv);
 * - the worst cell, and no other, has the marker's dark cross arms around it;
 * - the colour bar runs from viridis(0) at the bottom to viridis(1) at the top;
 * - the failed-run count in the HTML is the CSV's. Exit 0 if all hold. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vbi/figure.h"
#include "vbi/image.h"

static int failures;

#define FAIL(...) (failures++, fprintf(stderr, "check_sweep: " __VA_ARGS__), fputc('\n', stderr))

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) { free(s); s = NULL; }
    if (s) s[n] = '\0';
    fclose(f);
    return s;
}

/* The number after "key": in json, from `from` on. */
static double json_number(const char *from, const char *key)
{
    char pat[64];
    snprintf(pat, sizeof pat, "\"%s\":", key);
    const char *p = from ? strstr(from, pat) : NULL;
    return p ? strtod(p + strlen(pat), NULL) : NAN;
}

/* Replaces each U+2212 minus sign by '-' in place. */
static void ascii_minus(char *s)
{
    char *w = s;
    for (const char *r = s; *r;) {
        if (strncmp(r, "\xe2\x88\x92", 3) == 0) { *w++ = '-'; r += 3; }
        else *w++ = *r++;
    }
    *w = '\0';
}

static bool attr4(const char *tag, const char *name, double v[4])
{
    char pat[32];
    snprintf(pat, sizeof pat, "%s=\"", name);
    const char *p = strstr(tag, pat);
    return p && sscanf(p + strlen(pat), "%lf %lf %lf %lf", &v[0], &v[1], &v[2], &v[3]) == 4;
}

static const unsigned char *px(const vbi_image *im, double x, double y)
{
    int X = (int)floor(x), Y = (int)floor(y);
    if (X < 0) X = 0;
    if (Y < 0) Y = 0;
    if (X >= im->width) X = im->width - 1;
    if (Y >= im->height) Y = im->height - 1;
    return im->rgba + ((size_t)Y * (size_t)im->width + (size_t)X) * 4;
}

static bool near(const unsigned char *p, const unsigned char want[3], int tol)
{
    for (int c = 0; c < 3; c++)
        if (abs(p[c] - want[c]) > tol) return false;
    return true;
}

static bool dark(const unsigned char *p)
{
    return p[0] < 60 && p[1] < 60 && p[2] < 60;
}

/* The marker's cross: dark pixels left, right, above and below within reach px, none at the centre. */
static bool marked(const vbi_image *im, double x, double y, double reach)
{
    bool l = false, r = false, u = false, d = false;
    for (double k = 3; k <= reach; k += 1) {
        l |= dark(px(im, x - k, y));
        r |= dark(px(im, x + k, y));
        u |= dark(px(im, x, y - k));
        d |= dark(px(im, x, y + k));
    }
    return l && r && u && d && !dark(px(im, x, y));
}

typedef struct layout {
    double area[4], range[4], bar[4], z[2];
} layout;

static bool read_layout(const char *html, const char *id, layout *L)
{
    char pat[128];
    snprintf(pat, sizeof pat, "data-figure=\"%s-daf-map\"", id);
    const char *tag = strstr(html, pat);
    if (!tag) return false;
    char head[1024];
    size_t n = strcspn(tag, ">");
    snprintf(head, sizeof head, "%.*s", (int)(n < 1000 ? n : 1000), tag);
    double z[4] = {0};
    const char *zp = strstr(head, "data-z=\"");
    if (!zp || sscanf(zp + 8, "%lf %lf", &z[0], &z[1]) != 2) return false;
    L->z[0] = z[0];
    L->z[1] = z[1];
    return attr4(head, "data-area", L->area) && attr4(head, "data-range", L->range) && attr4(head, "data-bar", L->bar);
}

static void check_label(char *html, const char *summary)
{
    const char *worst = strstr(summary, "\"worst\"");
    double daf = json_number(worst, "daf"), v0 = json_number(worst, "motion.v0"), a = json_number(worst, "motion.a");
    char *p = strstr(html, "class=\"worst\">");
    if (!p) { FAIL("no worst-case label in report.html"); return; }
    char label[256];
    snprintf(label, sizeof label, "%.*s", (int)strcspn(p + 14, "<"), p + 14);
    ascii_minus(label);
    double ld, lv, la;
    if (sscanf(label, "max DAF %lf at v0 = %lf, a = %lf", &ld, &lv, &la) != 3) { FAIL("label '%s'", label); return; }
    if (fabs(ld - daf) > 0.0005 || lv != v0 || la != a)
        FAIL("label '%s', summary.json's worst is DAF %.6g at v0 = %g, a = %g", label, daf, v0, a);
    else printf("check_sweep: label '%s' matches summary.json\n", label);
}

/* One CSV row's cell: its colour at the centre, and whether it carries the mark. */
static void check_cell(const vbi_image *im, const layout *L, double v0, double a, double daf, bool ok, bool worst,
                       int *marks)
{
    double x = L->area[0] + (v0 - L->range[0]) / (L->range[1] - L->range[0]) * L->area[2];
    double y = L->area[1] + L->area[3] - (a - L->range[2]) / (L->range[3] - L->range[2]) * L->area[3];
    unsigned char want[3] = {214, 214, 214};
    if (ok) vbi_figure_viridis((daf - L->z[0]) / (L->z[1] - L->z[0]), want);
    const unsigned char *p = px(im, x, y);
    if (!near(p, want, 4))
        FAIL("cell v0 = %g, a = %g at (%.0f, %.0f): colour %d,%d,%d, want %d,%d,%d", v0, a, x, y, p[0], p[1], p[2],
             want[0], want[1], want[2]);
    bool m = marked(im, x, y, 0.06 * L->area[2]);
    *marks += m;
    if (worst && !m) FAIL("no marker around the worst cell at (%.0f, %.0f)", x, y);
}

static void check_bar(const vbi_image *im, const layout *L)
{
    unsigned char lo[3], hi[3];
    vbi_figure_viridis(0, lo);
    vbi_figure_viridis(1, hi);
    double x = L->bar[0] + 0.5 * L->bar[2];
    if (!near(px(im, x, L->bar[1] + L->bar[3] - 3), lo, 8)) FAIL("the colour bar's foot is not viridis(0)");
    if (!near(px(im, x, L->bar[1] + 3), hi, 8)) FAIL("the colour bar's top is not viridis(1)");
}

static void check_map(const char *dir, const char *id, const char *html)
{
    layout L;
    if (!read_layout(html, id, &L)) { FAIL("no layout attributes on the %s-daf-map figure", id); return; }
    char path[1024], err[VBI_ERRMSG_SIZE];
    vbi_image im;
    snprintf(path, sizeof path, "%s/figures/%s-daf-map.png", dir, id);
    if (vbi_png_read(path, &im, err, sizeof err)) { FAIL("%s", err); return; }
    check_bar(&im, &L);
    snprintf(path, sizeof path, "%s/data/%s-sweep.csv", dir, id);
    FILE *f = fopen(path, "r");
    if (!f) { FAIL("no %s", path); vbi_image_free(&im); return; }
    char line[1024];
    double worst = -INFINITY, wv = NAN, wa = NAN;
    long failed = 0, cells = 0;
    int marks = 0;
    /* first pass: the worst (first of ties); second: every cell */
    for (int pass = 0; pass < 2; pass++) {
        rewind(f);
        if (!fgets(line, sizeof line, f)) break; /* header: run,motion.v0,motion.a,w_mid_max,daf,...,status */
        while (fgets(line, sizeof line, f)) {
            long run;
            double v0, a, w, daf;
            char status[32] = "";
            const char *last = strrchr(line, ',');
            if (sscanf(line, "%ld,%lf,%lf,%lf,%lf", &run, &v0, &a, &w, &daf) != 5 || !last) { FAIL("row '%s'", line); continue; }
            sscanf(last + 1, "%31[a-z]", status);
            bool ok = strcmp(status, "ok") == 0;
            if (pass == 0) {
                if (ok && daf > worst) { worst = daf; wv = v0; wa = a; }
                continue;
            }
            failed += !ok;
            cells++;
            check_cell(&im, &L, v0, a, daf, ok, ok && v0 == wv && a == wa, &marks);
        }
    }
    fclose(f);
    vbi_image_free(&im);
    if (marks != 1) FAIL("%d cells look marked, want 1", marks);
    char want[64];
    snprintf(want, sizeof want, "data-sweep-failed=\"%ld\"", failed);
    if (!strstr(html, want)) FAIL("report.html does not say %ld failed runs", failed);
    printf("check_sweep: %ld cells (%ld failed) coloured as their DAF, worst marked\n", cells, failed);
}

int main(int argc, char **argv)
{
    if (argc != 4) { fprintf(stderr, "usage: check_sweep REPORT_DIR ID SUMMARY_JSON\n"); return 2; }
    char path[1024];
    snprintf(path, sizeof path, "%s/report.html", argv[1]);
    char *html = slurp(path), *summary = slurp(argv[3]);
    if (!html || !summary) { fprintf(stderr, "check_sweep: cannot read %s or %s\n", path, argv[3]); return 2; }
    check_label(html, summary);
    check_map(argv[1], argv[2], html);
    free(html);
    free(summary);
    return failures ? 1 : 0;
}
