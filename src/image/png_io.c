/* PNG files through libpng: fast writing of rendered frames, general reading. */
#include <png.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "vbi/image.h"
#include "vbi/io.h"

/* libpng reports errors by longjmp; its message is kept for ours. */
typedef struct png_errctx {
    char message[512];
    char warning[200]; /* the last warning often says why the error came */
} png_errctx;

static void on_png_error(png_structp png, png_const_charp msg)
{
    png_errctx *e = png_get_error_ptr(png);
    if (e->warning[0]) snprintf(e->message, sizeof e->message, "%s (%s)", msg, e->warning);
    else snprintf(e->message, sizeof e->message, "%s", msg);
    png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg)
{
    png_errctx *e = png_get_error_ptr(png);
    snprintf(e->warning, sizeof e->warning, "%s", msg);
}

static vbi_status write_rows(FILE *f, png_bytep *rows, int width, int height, png_errctx *e)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, e, on_png_error, on_png_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        snprintf(e->message, sizeof e->message, "out of memory");
        return VBI_ERR_MEMORY;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return VBI_ERR_IO;
    }
    png_init_io(png, f);
    /* Measured on 1280x720 paper frames and a 1600x1000 figure (best of 15):
     * level 1, no filter, zlib's default strategy 9.6 ms / 111 KB a frame;
     * with the Up filter 12.2 ms / 130 KB; Up with Z_RLE 13.4 ms / 188 KB;
     * libpng's defaults about three times slower. Flat colours repeat whole
     * pixels, which deflate's matches catch better unfiltered. */
    png_set_compression_level(png, 1);
    png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
    png_write_info(png, info);
    png_set_filler(png, 0, PNG_FILLER_AFTER); /* the input has a fourth byte to drop */
    png_write_image(png, rows);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return VBI_OK;
}

vbi_status vbi_png_write_rgba(const char *path, const unsigned char *rgba, int width, int height,
                              bool bottom_up, char *err, size_t errsz)
{
    if (width <= 0 || height <= 0)
        return vbi_fail(err, errsz, VBI_ERR_INPUT, "%s: bad image size %dx%d", path, width, height);
    png_bytep *rows = malloc((size_t)height * sizeof *rows);
    if (!rows) return vbi_fail(err, errsz, VBI_ERR_MEMORY, "%s: out of memory", path);
    /* flipping is free here: the row pointers simply run the other way */
    size_t stride = (size_t)width * 4;
    for (int y = 0; y < height; y++) {
        int src = bottom_up ? height - 1 - y : y;
        rows[y] = (png_bytep)(rgba + (size_t)src * stride);
    }
    vbi_atomic_file af;
    vbi_status st = vbi_atomic_open(&af, path, err, errsz);
    if (st) { free(rows); return st; }
    png_errctx e = {{0}, {0}};
    st = write_rows(af.f, rows, width, height, &e);
    free(rows);
    if (st) {
        vbi_atomic_abandon(&af);
        return vbi_fail(err, errsz, st, "%s: PNG encoding failed: %s", path, e.message);
    }
    return vbi_atomic_commit(&af, err, errsz);
}

static vbi_status read_file(FILE *f, vbi_image *img, png_errctx *e)
{
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, e, on_png_error, on_png_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_read_struct(&png, NULL, NULL);
        snprintf(e->message, sizeof e->message, "out of memory");
        return VBI_ERR_MEMORY;
    }
    /* volatile: modified between setjmp and a possible longjmp */
    png_bytep *volatile rows = NULL;
    if (setjmp(png_jmpbuf(png))) {
        free(rows);
        vbi_image_free(img);
        png_destroy_read_struct(&png, &info, NULL);
        return VBI_ERR_IO;
    }
    png_init_io(png, f);
    /* bound the size from the header before anything is allocated */
    png_set_user_limits(png, VBI_IMAGE_MAX_SIDE, VBI_IMAGE_MAX_SIDE);
    png_read_info(png, info);
    /* normalise every 8-bit (or lower, or 16-bit) layout to RGBA8 */
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    img->width = (int)png_get_image_width(png, info);
    img->height = (int)png_get_image_height(png, info);
    if ((long)img->width * img->height > VBI_IMAGE_MAX_PIXELS)
        png_error(png, "more pixels than the limit of 64 M");
    img->rgba = malloc((size_t)img->width * (size_t)img->height * 4);
    rows = malloc((size_t)img->height * sizeof *rows);
    if (!img->rgba || !rows) png_error(png, "out of memory");
    for (int y = 0; y < img->height; y++) rows[y] = img->rgba + (size_t)y * (size_t)img->width * 4;
    png_read_image(png, rows);
    png_read_end(png, NULL);
    free(rows);
    png_destroy_read_struct(&png, &info, NULL);
    return VBI_OK;
}

vbi_status vbi_png_read(const char *path, vbi_image *img, char *err, size_t errsz)
{
    memset(img, 0, sizeof *img);
    FILE *f; /* a FIFO or device is refused, not waited on */
    if (vbi_input_open(path, "PNG file", 0, &f, err, errsz)) return VBI_ERR_IO;
    png_errctx e = {{0}, {0}};
    vbi_status st = read_file(f, img, &e);
    fclose(f);
    if (st) return vbi_fail(err, errsz, st, "%s: not a readable PNG: %s", path, e.message);
    return VBI_OK;
}

void vbi_image_free(vbi_image *img)
{
    free(img->rgba);
    memset(img, 0, sizeof *img);
}
