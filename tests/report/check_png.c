/* check_png FILE: exit 0 if the PNG is not blank (a screenshot shows the
 * page): enough pixels away from the background and enough colours. */
#include <stdio.h>
#include <stdlib.h>

#include "vbi/image.h"

int main(int argc, char **argv)
{
    if (argc != 2) { fprintf(stderr, "usage: check_png FILE\n"); return 2; }
    vbi_image im;
    char err[VBI_ERRMSG_SIZE];
    if (vbi_png_read(argv[1], &im, err, sizeof err)) { fprintf(stderr, "check_png: %s\n", err); return 2; }
    const unsigned char *bg = im.rgba;
    long inked = 0, total = (long)im.width * im.height;
    unsigned char seen[4096] = {0};
    int colours = 0;
    for (long i = 0; i < total; i++) {
        const unsigned char *p = im.rgba + 4 * i;
        int d = abs(p[0] - bg[0]) + abs(p[1] - bg[1]) + abs(p[2] - bg[2]);
        inked += d > 60;
        int key = (p[0] >> 4) << 8 | (p[1] >> 4) << 4 | (p[2] >> 4);
        if (!seen[key]) { seen[key] = 1; colours++; }
    }
    double frac = (double)inked / (double)total;
    printf("check_png: %dx%d, %.1f %% inked, %d colours\n", im.width, im.height, 100 * frac, colours);
    vbi_image_free(&im);
    return frac > 0.01 && colours > 16 ? 0 : 1;
}
