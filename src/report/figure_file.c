/* A report figure's PNG: drawn into the build folder and read back once,
 * so that the HTML writer is handed its bytes and reads no files; and the
 * same figure as SVG beside it, which the report links. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report/report_internal.h"
#include "vbi/io.h"

/* A figure is a few hundred kB; anything past this is not one we drew. */
#define PNG_MAX_BYTES (64L * 1024 * 1024)

static vbi_status read_back(const char *path, report_png *png, char *err, size_t errsz)
{
    FILE *f = fopen(path, "rb");
    if (!f) return vbi_fail(err, errsz, VBI_ERR_IO, "cannot read %s", path);
    long len = fseek(f, 0, SEEK_END) == 0 ? ftell(f) : -1;
    if (len < 0 || len > PNG_MAX_BYTES || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        return vbi_fail(err, errsz, VBI_ERR_IO, "%s: not a figure of at most %ld bytes", path, PNG_MAX_BYTES);
    }
    png->bytes = malloc(len > 0 ? (size_t)len : 1);
    if (!png->bytes) { fclose(f); return vbi_fail(err, errsz, VBI_ERR_MEMORY, "out of memory reading %s", path); }
    png->size = fread(png->bytes, 1, (size_t)len, f);
    fclose(f);
    if ((long)png->size != len) {
        report_png_free(png);
        return vbi_fail(err, errsz, VBI_ERR_IO, "short read of %s", path);
    }
    return VBI_OK;
}

vbi_status report_png_draw(vbi_figure_renderer *fr, const vbi_figure *f, const char *build, const char *file,
                           vbi_figure_layout *layout, report_png *png, char *err, size_t errsz)
{
    char path[VBI_PATH_SIZE * 2];
    report_png_free(png);
    vbi_status st = vbi_join_path(path, sizeof path, build, file, err, errsz);
    if (!st) st = vbi_figure_write_png(fr, f, path, layout, err, errsz);
    if (!st) st = read_back(path, png, err, errsz);
    /* beside it the same figure as SVG, linked from the report (file ends in .png) */
    size_t n = strlen(path);
    if (!st && n > 4 && n < sizeof path) {
        memcpy(path + n - 4, ".svg", 4);
        st = vbi_figure_write_svg(fr, f, path, err, errsz);
    }
    return st;
}

void report_png_free(report_png *png)
{
    free(png->bytes);
    png->bytes = NULL;
    png->size = 0;
}
