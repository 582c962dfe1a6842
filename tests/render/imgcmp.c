/* imgcmp A.png B.png THRESHOLD MAX_FRACTION: succeeds when the fraction of
 * pixels whose colour differs by more than THRESHOLD (largest channel
 * difference, 0-255) is at most MAX_FRACTION. Prints the fraction. */
#include <stdio.h>
#include <stdlib.h>

#include "vbi/image.h"

int main(int argc, char **argv)
{
    if (argc != 5) { fprintf(stderr, "usage: imgcmp A.png B.png THRESHOLD MAX_FRACTION\n"); return 2; }
    char err[VBI_ERRMSG_SIZE];
    vbi_image a, b;
    if (vbi_png_read(argv[1], &a, err, sizeof err) || vbi_png_read(argv[2], &b, err, sizeof err)) {
        fprintf(stderr, "imgcmp: %s\n", err);
        return 2;
    }
    if (a.width != b.width || a.height != b.height) {
        fprintf(stderr, "imgcmp: sizes differ: %dx%d and %dx%d\n", a.width, a.height, b.width, b.height);
        return 1;
    }
    int threshold = atoi(argv[3]);
    double max_fraction = atof(argv[4]);
    long n = (long)a.width * a.height, differ = 0;
    for (long i = 0; i < n; i++) {
        int d = 0;
        for (int c = 0; c < 3; c++) {
            int x = abs(a.rgba[4 * i + c] - b.rgba[4 * i + c]);
            if (x > d) d = x;
        }
        differ += d > threshold;
    }
    double fraction = (double)differ / (double)n;
    printf("imgcmp: %ld of %ld pixels (%.5f) differ by more than %d\n", differ, n, fraction, threshold);
    vbi_image_free(&a);
    vbi_image_free(&b);
    return fraction <= max_fraction ? 0 : 1;
}
