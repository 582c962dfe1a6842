/* The figure API on known curves: image size at scale 1 and 2, a curve's
 * pixels where the layout says, distinct colours per curve, and the same
 * pixels when drawn twice. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "render_test.h"
#include "vbi/figure.h"

static const unsigned char *px(const vbi_image *im, int x, int y)
{
    return im->rgba + ((size_t)y * (size_t)im->width + (size_t)x) * 4;
}

/* The most saturated pixel in a small window around (x, y). */
static void colour_near(const vbi_image *im, double x, double y, unsigned char out[3])
{
    int best = -1;
    for (int dy = -3; dy <= 3; dy++)
        for (int dx = -3; dx <= 3; dx++) {
            int X = (int)lround(x) + dx, Y = (int)lround(y) + dy;
            if (X < 0 || Y < 0 || X >= im->width || Y >= im->height) continue;
            const unsigned char *p = px(im, X, Y);
            int mx = p[0] > p[1] ? (p[0] > p[2] ? p[0] : p[2]) : (p[1] > p[2] ? p[1] : p[2]);
            int mn = p[0] < p[1] ? (p[0] < p[2] ? p[0] : p[2]) : (p[1] < p[2] ? p[1] : p[2]);
            if (mx - mn > best) { best = mx - mn; memcpy(out, p, 3); }
        }
}

/* viridis at its ends and middle (matplotlib's values), and a 4 x 3 map:
 * a cell's colour, the colour bar's range, a NaN cell grey, bad maps refused. */
static void map_checks(vbi_figure_renderer *fr)
{
    char err[VBI_ERRMSG_SIZE];
    unsigned char c[3];
    vbi_figure_viridis(0, c);
    CHECK(c[0] == 68 && c[1] == 1 && c[2] == 84, "viridis(0) = %d,%d,%d", c[0], c[1], c[2]);
    vbi_figure_viridis(0.5, c);
    CHECK(c[0] == 33 && c[1] == 144 && c[2] == 140, "viridis(0.5) = %d,%d,%d", c[0], c[1], c[2]);
    vbi_figure_viridis(2, c);
    CHECK(c[0] == 253 && c[1] == 231 && c[2] == 37, "viridis(2) clamps to viridis(1) = %d,%d,%d", c[0], c[1], c[2]);
    double x[4] = {10, 20, 30, 40}, y[3] = {-1, 0, 1}, z[12];
    for (int i = 0; i < 12; i++) z[i] = 1.0 + 0.1 * i; /* 1.0 .. 2.1 */
    z[5] = NAN;                                         /* (20, 0) */
    vbi_figure_map m = {4, 3, x, y, z, "DAF", true, 40, 1, "max"};
    vbi_figure f = {.title = "Map", .x_label = "v0 (m/s)", .y_label = "a (m/s²)", .x_lo = NAN, .x_hi = NAN,
                    .width = 800, .height = 500, .scale = 1, .map = &m};
    vbi_image im, again;
    vbi_figure_layout l;
    CHECK(vbi_figure_draw(fr, &f, &im, &l, err, sizeof err) == VBI_OK, "map: %s", err);
    CHECK(l.x_lo == 5 && l.x_hi == 45 && l.y_lo == -1.5 && l.y_hi == 1.5, "cell edges [%g, %g] x [%g, %g]", l.x_lo,
          l.x_hi, l.y_lo, l.y_hi);
    CHECK(fabs(l.z_lo - 1.0) < 1e-12 && fabs(l.z_hi - 2.1) < 1e-12 && l.bar_w > 0 && l.bar_x > l.area_x + l.area_w,
          "bar [%g, %g] at x %g", l.z_lo, l.z_hi, l.bar_x);
    /* cell (30, -1) = z[2] = 1.2, at the centre of its cell */
    double X = l.area_x + l.area_w * (30 - l.x_lo) / (l.x_hi - l.x_lo);
    double Y = l.area_y + l.area_h * (l.y_hi - (-1)) / (l.y_hi - l.y_lo);
    vbi_figure_viridis((1.2 - 1.0) / 1.1, c);
    const unsigned char *p = px(&im, (int)X, (int)Y);
    CHECK(abs(p[0] - c[0]) <= 2 && abs(p[1] - c[1]) <= 2 && abs(p[2] - c[2]) <= 2, "cell colour %d,%d,%d want %d,%d,%d",
          p[0], p[1], p[2], c[0], c[1], c[2]);
    X = l.area_x + l.area_w * (20 - l.x_lo) / (l.x_hi - l.x_lo);
    Y = l.area_y + l.area_h * 0.5;
    p = px(&im, (int)X, (int)Y);
    CHECK(p[0] == 214 && p[1] == 214 && p[2] == 214, "NaN cell grey, got %d,%d,%d", p[0], p[1], p[2]);
    CHECK(vbi_figure_draw(fr, &f, &again, NULL, err, sizeof err) == VBI_OK &&
              memcmp(im.rgba, again.rgba, (size_t)im.width * (size_t)im.height * 4) == 0, "map drawn twice, same pixels");
    vbi_image_free(&im);
    vbi_image_free(&again);
    x[2] = 15; /* not ascending */
    CHECK(vbi_figure_check(&f, err, sizeof err) == VBI_ERR_INPUT && strstr(err, "ascending"), "unsorted x: %s", err);
    x[2] = 30;
    vbi_figure_curve cv = {"c", x, y, 3, false};
    f.curves = &cv;
    f.n_curves = 1;
    CHECK(vbi_figure_check(&f, err, sizeof err) == VBI_ERR_INPUT, "a map with curves is refused");
}

int main(void)
{
    char err[VBI_ERRMSG_SIZE];
    vbi_figure_renderer *fr;
    if (vbi_figure_renderer_create(VBI_BACKEND_AUTO, &fr, err, sizeof err)) {
        fprintf(stderr, "no GL: %s\n", err);
        return 1;
    }
    enum { N = 200 };
    double x[N], y1[N], y2[N];
    for (int i = 0; i < N; i++) {
        x[i] = 10.0 * i / (N - 1);
        y1[i] = 2.0;  /* flat lines: easy to find in pixels */
        y2[i] = 6.0;
    }
    vbi_figure_curve curves[2] = {{"low", x, y1, N, false}, {"high", x, y2, N, false}};
    vbi_figure f = {.title = "Two lines", .x_label = "x (m)", .y_label = "y (mm)", .x_lo = NAN, .x_hi = NAN,
                    .y_from_zero = true, .width = 800, .height = 500, .scale = 1, .curves = curves, .n_curves = 2};
    vbi_image a, b, big;
    vbi_figure_layout la, lbig;
    CHECK(vbi_figure_draw(fr, &f, &a, &la, err, sizeof err) == VBI_OK, "draw: %s", err);
    CHECK(a.width == 800 && a.height == 500, "size %dx%d", a.width, a.height);
    CHECK(la.x_lo == 0 && la.x_hi == 10 && la.y_lo <= 0 && la.y_hi >= 6, "ranges [%g, %g] x [%g, %g]", la.x_lo,
          la.x_hi, la.y_lo, la.y_hi);
    /* a point of each line, a quarter of the way along (clear of the legend) */
    double X = la.area_x + 0.25 * la.area_w;
    double Y1 = la.area_y + la.area_h * (la.y_hi - 2.0) / (la.y_hi - la.y_lo);
    double Y2 = la.area_y + la.area_h * (la.y_hi - 6.0) / (la.y_hi - la.y_lo);
    unsigned char c1[3], c2[3];
    colour_near(&a, X, Y1, c1);
    colour_near(&a, X + 1, Y2, c2);
    CHECK(abs(c1[0] - 0) < 40 && abs(c1[1] - 114) < 40 && abs(c1[2] - 178) < 40, "curve 1 is Okabe-Ito blue: %d %d %d",
          c1[0], c1[1], c1[2]);
    CHECK(abs(c2[0] - 213) < 40 && abs(c2[1] - 94) < 40 && abs(c2[2] - 0) < 40, "curve 2 is vermillion: %d %d %d",
          c2[0], c2[1], c2[2]);
    CHECK(vbi_figure_draw(fr, &f, &b, NULL, err, sizeof err) == VBI_OK, "second draw: %s", err);
    CHECK(b.rgba && memcmp(a.rgba, b.rgba, (size_t)a.width * (size_t)a.height * 4) == 0, "drawn twice, same pixels");
    vbi_image_free(&b);
    f.scale = 2;
    CHECK(vbi_figure_draw(fr, &f, &big, &lbig, err, sizeof err) == VBI_OK, "scale 2: %s", err);
    CHECK(big.width == 1600 && big.height == 1000, "scale 2 size %dx%d", big.width, big.height);
    CHECK(fabs(lbig.area_x / big.width - la.area_x / a.width) < 0.01, "scale 2 keeps the layout");
    f.scale = 3;
    CHECK(vbi_figure_draw(fr, &f, &b, NULL, err, sizeof err) == VBI_ERR_INPUT && strstr(err, "figure.scale"),
          "scale 3 is refused naming figure.scale: %s", err);
    f.scale = 1;
    f.n_curves = 0;
    CHECK(vbi_figure_check(&f, err, sizeof err) == VBI_ERR_INPUT, "no curves is refused");
    vbi_image_free(&a);
    vbi_image_free(&b);
    vbi_image_free(&big);
    map_checks(fr);
    vbi_figure_renderer_free(fr);
    return TEST_RESULT();
}
