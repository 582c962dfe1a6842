/* PNG round trip: bottom-up input comes out top-down, alpha is dropped,
 * bad paths and files fail with a message. */
#include <stdlib.h>
#include <string.h>

#include "render_test.h"
#include "vbi/image.h"

int main(void)
{
    enum { W = 37, H = 23 };
    unsigned char *px = malloc(W * H * 4);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            unsigned char *p = px + (y * W + x) * 4;
            p[0] = (unsigned char)(x * 7);
            p[1] = (unsigned char)(y * 11);
            p[2] = (unsigned char)(x ^ y);
            p[3] = 17; /* dropped: files are RGB */
        }
    char err[VBI_ERRMSG_SIZE];
    const char *path = VBI_TEST_OUT "/round_trip.png";
    CHECK(vbi_png_write_rgba(path, px, W, H, true, err, sizeof err) == VBI_OK, "%s", err);
    vbi_image img;
    CHECK(vbi_png_read(path, &img, err, sizeof err) == VBI_OK, "%s", err);
    CHECK(img.width == W && img.height == H, "size %dx%d", img.width, img.height);
    int bad = 0;
    for (int y = 0; y < H && img.rgba; y++)
        for (int x = 0; x < W; x++) {
            const unsigned char *a = px + ((H - 1 - y) * W + x) * 4, *b = img.rgba + (y * W + x) * 4;
            bad += a[0] != b[0] || a[1] != b[1] || a[2] != b[2] || b[3] != 255;
        }
    CHECK(bad == 0, "%d pixels differ after the round trip", bad);
    vbi_image_free(&img);
    remove(path);

    /* a noisy picture with flat areas and long runs, both row orders,
     * through libpng and back */
    enum { FW = 301, FH = 41 };
    unsigned char *fp = malloc(FW * FH * 4);
    unsigned seed = 12345;
    for (int y = 0; y < FH; y++)
        for (int x = 0; x < FW; x++) {
            unsigned char *p = fp + (y * FW + x) * 4;
            seed = seed * 1103515245u + 12345u;
            bool noisy = y % 7 == 3 || (x > 100 && x < 100 + y * 4 && y % 2);
            unsigned char v = noisy ? (unsigned char)(seed >> 16) : (unsigned char)(y < 20 ? 255 : 40 + x / 37);
            p[0] = v;
            p[1] = noisy ? (unsigned char)(seed >> 8) : v;
            p[2] = (unsigned char)(x == y ? 0 : v);
            p[3] = 255;
        }
    for (int bottom_up = 0; bottom_up < 2; bottom_up++) {
        CHECK(vbi_png_write_rgba(path, fp, FW, FH, bottom_up, err, sizeof err) == VBI_OK, "%s", err);
        CHECK(vbi_png_read(path, &img, err, sizeof err) == VBI_OK, "noisy PNG unreadable: %s", err);
        bad = img.width != FW || img.height != FH;
        for (int y = 0; y < FH && !bad; y++)
            for (int x = 0; x < FW; x++) {
                const unsigned char *a = fp + ((bottom_up ? FH - 1 - y : y) * FW + x) * 4;
                const unsigned char *b = img.rgba + (y * FW + x) * 4;
                bad += a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
            }
        CHECK(bad == 0, "noisy round trip (bottom_up %d): %d pixels differ", bottom_up, bad);
        vbi_image_free(&img);
    }
    remove(path);
    free(fp);

    CHECK(vbi_png_write_rgba("/nonexistent-dir/x.png", px, W, H, false, err, sizeof err) == VBI_ERR_IO,
          "writing into a missing directory");
    CHECK(strstr(err, "/nonexistent-dir/x.png") != NULL, "message names the file: %s", err);
    CHECK(vbi_png_read("tests/render/test_png.c", &img, err, sizeof err) == VBI_ERR_IO, "a C file is no PNG");
    free(px);
    return TEST_RESULT();
}
