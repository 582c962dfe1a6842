/* perturb: makes test images and damages rendered ones on purpose, so the
 * visual tests can prove what the tolerance catches and what it lets pass.
 *
 *   perturb solid   OUT W H RRGGBB             a flat image
 *   perturb edge    OUT W H X                  black | one grey column at X | white
 *   perturb pixel   IN OUT X Y RRGGBB          one pixel set
 *   perturb blank   IN OUT X Y W H RRGGBB      a rectangle filled (a label removed)
 *   perturb recolour IN OUT X Y W H DR DG DB   every non-white pixel of a rectangle
 *                                              shifted in colour (a changed fill)
 *   perturb shift   IN OUT X Y W H DX          a rectangle's content moved DX px right
 *   perturb noise   IN OUT AMP SEED            +-1..AMP levels on every pixel that
 *                                              differs from a neighbour (the edges,
 *                                              where rasterisers disagree)
 *   perturb size    OUT W H                    a valid PNG header claiming W x H, no data
 * Exit 0, or 2 with a message. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <zlib.h>

#include "vbi/image.h"

static int fail(const char *msg)
{
    fprintf(stderr, "perturb: %s\n", msg);
    return 2;
}

static unsigned char *at(vbi_image *im, int x, int y)
{
    return im->rgba + 4 * ((size_t)y * im->width + x);
}

static void set_hex(unsigned char *p, const char *hex)
{
    unsigned long v = strtoul(hex, NULL, 16);
    p[0] = (unsigned char)(v >> 16);
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)v;
    p[3] = 255;
}

static int clamp(int v)
{
    return v < 0 ? 0 : v > 255 ? 255 : v;
}

static bool inside(const vbi_image *im, int x, int y)
{
    return x >= 0 && y >= 0 && x < im->width && y < im->height;
}

static void noise(vbi_image *im, int amp, unsigned seed)
{
    vbi_image src = {im->width, im->height, malloc((size_t)im->width * im->height * 4)};
    memcpy(src.rgba, im->rgba, (size_t)im->width * im->height * 4);
    for (int y = 0; y < im->height; y++)
        for (int x = 0; x < im->width; x++) {
            bool edge = false;
            for (int k = 0; k < 4 && !edge; k++) {
                int u = x + (k == 0) - (k == 1), v = y + (k == 2) - (k == 3);
                edge = inside(&src, u, v) && memcmp(at(&src, x, y), at(&src, u, v), 3) != 0;
            }
            if (!edge) continue;
            for (int c = 0; c < 3; c++) {
                seed = seed * 1103515245u + 12345u;
                int d = 1 + (int)((seed >> 16) % (unsigned)amp);
                at(im, x, y)[c] = (unsigned char)clamp(at(im, x, y)[c] + ((seed >> 8) & 1 ? d : -d));
            }
        }
    vbi_image_free(&src);
}

static int write_header_only(const char *out, unsigned long w, unsigned long h)
{
    unsigned char hdr[33] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
    for (int i = 0; i < 4; i++) {
        hdr[16 + i] = (unsigned char)(w >> (24 - 8 * i));
        hdr[20 + i] = (unsigned char)(h >> (24 - 8 * i));
    }
    hdr[24] = 8; /* 8-bit RGB */
    hdr[25] = 2;
    /* a correct CRC, so the claimed size is the only thing wrong */
    unsigned long crc = crc32(0L, hdr + 12, 17);
    for (int i = 0; i < 4; i++) hdr[29 + i] = (unsigned char)(crc >> (24 - 8 * i));
    FILE *f = fopen(out, "wb");
    if (!f) return fail("cannot write the output");
    fwrite(hdr, 1, sizeof hdr, f);
    fclose(f);
    return 0;
}

static int make(int argc, char **argv)
{
    const char *mode = argv[1], *out = argv[2];
    if (strcmp(mode, "size") == 0) return write_header_only(out, strtoul(argv[3], NULL, 10), strtoul(argv[4], NULL, 10));
    if (argc < 6) return fail("solid and edge need OUT W H and a colour or X");
    vbi_image im = {atoi(argv[3]), atoi(argv[4]), NULL};
    if (im.width <= 0 || im.height <= 0 || im.width > 8192 || im.height > 8192) return fail("bad size");
    im.rgba = malloc((size_t)im.width * im.height * 4);
    for (int y = 0; y < im.height; y++)
        for (int x = 0; x < im.width; x++) {
            unsigned char *p = at(&im, x, y);
            if (strcmp(mode, "solid") == 0) set_hex(p, argv[5]);
            else set_hex(p, x < atoi(argv[5]) ? "000000" : x == atoi(argv[5]) ? "808080" : "ffffff");
        }
    char err[VBI_ERRMSG_SIZE];
    int rc = vbi_png_write_rgba(out, im.rgba, im.width, im.height, false, err, sizeof err) ? fail(err) : 0;
    vbi_image_free(&im);
    return rc;
}

/* The rectangle operations, on a copy `src` of the input. */
static void rect_op(vbi_image *im, const vbi_image *src, const char *mode, char **a)
{
    int x0 = atoi(a[0]), y0 = atoi(a[1]), w = atoi(a[2]), h = atoi(a[3]);
    for (int y = y0; y < y0 + h; y++)
        for (int x = x0; x < x0 + w; x++) {
            if (!inside(im, x, y)) continue;
            unsigned char *p = at(im, x, y);
            if (strcmp(mode, "blank") == 0) {
                set_hex(p, a[4]);
            } else if (strcmp(mode, "recolour") == 0) {
                if (p[0] == 255 && p[1] == 255 && p[2] == 255) continue;
                for (int c = 0; c < 3; c++) p[c] = (unsigned char)clamp(p[c] + atoi(a[4 + c]));
            } else {
                int sx = x - atoi(a[4]);
                if (inside(src, sx, y)) memcpy(p, at((vbi_image *)src, sx, y), 4);
            }
        }
}

int main(int argc, char **argv)
{
    if (argc < 4) return fail("usage: see the top of tests/visual/perturb.c");
    const char *mode = argv[1];
    if (strcmp(mode, "solid") == 0 || strcmp(mode, "edge") == 0 || strcmp(mode, "size") == 0)
        return make(argc, argv);
    char err[VBI_ERRMSG_SIZE];
    vbi_image im, src;
    if (vbi_png_read(argv[2], &im, err, sizeof err) || vbi_png_read(argv[2], &src, err, sizeof err))
        return fail(err);
    int need = strcmp(mode, "pixel") == 0 ? 7 : strcmp(mode, "noise") == 0 ? 6
             : strcmp(mode, "recolour") == 0 ? 11 : 9;
    if (argc < need) return fail("too few arguments for this mode");
    if (strcmp(mode, "pixel") == 0) {
        int x = atoi(argv[4]), y = atoi(argv[5]);
        if (!inside(&im, x, y)) return fail("pixel outside the image");
        set_hex(at(&im, x, y), argv[6]);
    } else if (strcmp(mode, "noise") == 0) {
        noise(&im, atoi(argv[4]) > 0 ? atoi(argv[4]) : 1, (unsigned)strtoul(argv[5], NULL, 10));
    } else if (strcmp(mode, "blank") == 0 || strcmp(mode, "recolour") == 0 || strcmp(mode, "shift") == 0) {
        rect_op(&im, &src, mode, argv + 4);
    } else {
        return fail("unknown mode");
    }
    int rc = vbi_png_write_rgba(argv[3], im.rgba, im.width, im.height, false, err, sizeof err) ? fail(err) : 0;
    vbi_image_free(&im);
    vbi_image_free(&src);
    return rc;
}
