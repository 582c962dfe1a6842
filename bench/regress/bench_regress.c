/* bench_regress [A.png B.png]: time of vbi_imgdiff alone, files already
 * decoded. Without arguments it compares two synthetic 1280x720 pictures
 * (anti-aliased discs and lines on a gradient, the second shifted by one
 * pixel in a quarter of the frame), and also a worst case where every pixel
 * differs. Reports the median and the fastest of many runs; asserts nothing. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "vbi/clock.h"
#include "vbi/image.h"

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* A gradient with anti-aliased discs; dx shifts the discs right of x_from. */
static void synth(vbi_image *im, int w, int h, int dx, int x_from)
{
    im->width = w;
    im->height = h;
    im->rgba = malloc((size_t)w * h * 4);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            unsigned char *p = im->rgba + 4 * ((size_t)y * w + x);
            double v = 255 - 40.0 * y / h;
            for (int k = 0; k < 24; k++) {
                double cx = 60 + 50.0 * k + (60 + 50.0 * k > x_from ? dx : 0), cy = 120 + 20 * (k % 7);
                double d = hypot(x + 0.5 - cx, y + 0.5 - cy) - 18;
                double cover = d < -0.5 ? 1 : d > 0.5 ? 0 : 0.5 - d;
                v = v * (1 - cover) + 30 * cover;
            }
            p[0] = p[1] = (unsigned char)v;
            p[2] = (unsigned char)(v * 0.9);
            p[3] = 255;
        }
}

static void time_it(const char *what, const vbi_image *a, const vbi_image *b, bool with_diff)
{
    enum { RUNS = 41 };
    double t[RUNS];
    vbi_imgdiff_options o;
    vbi_imgdiff_defaults(&o);
    vbi_imgdiff_result r;
    char err[VBI_ERRMSG_SIZE];
    for (int i = 0; i < RUNS; i++) {
        vbi_image d;
        double t0 = vbi_wall_seconds();
        if (vbi_imgdiff(a, b, &o, &r, with_diff ? &d : NULL, err, sizeof err)) {
            fprintf(stderr, "bench_regress: %s\n", err);
            exit(1);
        }
        t[i] = vbi_wall_seconds() - t0;
        if (with_diff) vbi_image_free(&d);
    }
    qsort(t, RUNS, sizeof t[0], compare_doubles);
    printf("%-34s %dx%d%s: median %6.2f ms, fastest %6.2f ms  (%ld differ, %ld anti-aliased)\n", what,
           a->width, a->height, with_diff ? " +diff" : "      ", 1e3 * t[RUNS / 2], 1e3 * t[0],
           r.diff_pixels, r.aa_pixels);
}

int main(int argc, char **argv)
{
    vbi_image a, b;
    char err[VBI_ERRMSG_SIZE];
    if (argc == 3) {
        if (vbi_png_read(argv[1], &a, err, sizeof err) || vbi_png_read(argv[2], &b, err, sizeof err)) {
            fprintf(stderr, "bench_regress: %s\n", err);
            return 1;
        }
        time_it("the two files", &a, &b, false);
        time_it("the two files", &a, &b, true);
        time_it("first file against itself", &a, &a, false);
    } else {
        synth(&a, 1280, 720, 0, 0);
        synth(&b, 1280, 720, 1, 900);
        time_it("synthetic, identical", &a, &a, false);
        time_it("synthetic, shifted quarter", &a, &b, false);
        time_it("synthetic, shifted quarter", &a, &b, true);
        vbi_image inv = {a.width, a.height, malloc((size_t)a.width * a.height * 4)};
        for (size_t i = 0; i < (size_t)a.width * a.height * 4; i++)
            inv.rgba[i] = i % 4 == 3 ? 255 : (unsigned char)(255 - a.rgba[i]);
        time_it("worst case: every pixel differs", &a, &inv, false);
        vbi_image_free(&inv);
    }
    vbi_image_free(&a);
    vbi_image_free(&b);
    return 0;
}
