/* vbi/image.h: pixels in memory and PNG files, no GL.
 *
 * Frames are RGBA8 in memory. PNG files are written as RGB8 with the
 * settings measured fastest for rendered frames (zlib level 1, the Up
 * filter, Z_RLE: about 3x faster than libpng's defaults) and, like every
 * vbi output, under a ".partial" name renamed into place when complete. */
#ifndef VBI_IMAGE_H
#define VBI_IMAGE_H

#include <stdbool.h>
#include <stddef.h>

#include "vbi/status.h"

/* An RGBA8 image, rows top to bottom, width * 4 bytes a row. */
typedef struct vbi_image {
    int width, height;
    unsigned char *rgba;
} vbi_image;

/* Writes rgba (width x height, 4 bytes a pixel) to path as an RGB PNG,
 * dropping alpha. bottom_up says the first row in memory is the bottom of the
 * picture (as glReadPixels returns it); the file is always top-down. */
vbi_status vbi_png_write_rgba(const char *path, const unsigned char *rgba, int width, int height,
                              bool bottom_up, char *err, size_t errsz);

/* Reads any 8-bit PNG (grey, RGB, with or without alpha, palette) into img as
 * RGBA8, top-down; free it with vbi_image_free. */
vbi_status vbi_png_read(const char *path, vbi_image *img, char *err, size_t errsz);

/* Frees the pixels of img and zeroes it. */
void vbi_image_free(vbi_image *img);

#endif
