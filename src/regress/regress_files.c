/* The files vbi regress writes beside its page: the diff images, thumbnails
 * of the failures and copies of the failing images, so that a page kept
 * within its size budget still links every picture at full size. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "regress/regress_write.h"
#include "vbi/io.h"

/* out_dir/SUB/name, the folder made as needed. */
static vbi_status beside_path(const vbi_regress_options *o, const char *sub, const char *name,
                              char *path, size_t size, char *err, size_t errsz)
{
    char dir[1100];
    vbi_status st = vbi_join_path(dir, sizeof dir, o->out_dir, sub, err, errsz);
    if (!st) st = vbi_make_dirs(dir, err, errsz);
    if (!st) st = vbi_join_path(path, size, dir, name, err, errsz);
    return st;
}

static void note_failure(vbi_regress_item *it, const char *what, const char *msg)
{
    size_t n = strlen(it->message);
    snprintf(it->message + n, sizeof it->message - n, "; no %s: %s", what, msg);
}

void regress_write_diff(const vbi_regress_options *o, vbi_regress_item *it, const vbi_image *d)
{
    char path[1400], msg[VBI_ERRMSG_SIZE];
    if (beside_path(o, "diff", it->name, path, sizeof path, msg, sizeof msg) ||
        vbi_png_write_rgba(path, d->rgba, d->width, d->height, false, msg, sizeof msg)) {
        note_failure(it, "diff image", msg);
        return;
    }
    it->has_diff_image = true;
}

/* img shrunk to REGRESS_THUMB_WIDTH wide (never enlarged), each pixel the
 * mean of the source pixels it covers: a one-pixel red line of a diff
 * still tints its thumbnail pixel, where point sampling would drop it. */
static bool shrink(const vbi_image *img, vbi_image *out)
{
    int w = img->width < REGRESS_THUMB_WIDTH ? img->width : REGRESS_THUMB_WIDTH;
    int h = (int)((long)img->height * w / img->width);
    if (h < 1) h = 1;
    out->width = w;
    out->height = h;
    out->rgba = malloc((size_t)w * h * 4);
    if (!out->rgba) return false;
    for (int y = 0; y < h; y++) {
        int y0 = (int)((long)y * img->height / h), y1 = (int)((long)(y + 1) * img->height / h);
        if (y1 <= y0) y1 = y0 + 1;
        for (int x = 0; x < w; x++) {
            int x0 = (int)((long)x * img->width / w), x1 = (int)((long)(x + 1) * img->width / w);
            if (x1 <= x0) x1 = x0 + 1;
            unsigned long sum[4] = {0};
            for (int sy = y0; sy < y1; sy++)
                for (int sx = x0; sx < x1; sx++)
                    for (int c = 0; c < 4; c++) sum[c] += img->rgba[4 * ((size_t)sy * img->width + sx) + c];
            unsigned long n = (unsigned long)(y1 - y0) * (unsigned long)(x1 - x0);
            for (int c = 0; c < 4; c++)
                out->rgba[4 * ((size_t)y * w + x) + c] = (unsigned char)((sum[c] + n / 2) / n);
        }
    }
    return true;
}

void regress_write_thumbnail(const vbi_regress_options *o, vbi_regress_item *it, const vbi_image *img)
{
    char path[1400], msg[VBI_ERRMSG_SIZE];
    vbi_image t = {0};
    if (!shrink(img, &t)) {
        note_failure(it, "thumbnail", "out of memory");
        return;
    }
    if (beside_path(o, "thumbs", it->name, path, sizeof path, msg, sizeof msg) ||
        vbi_png_write_rgba(path, t.rgba, t.width, t.height, false, msg, sizeof msg))
        note_failure(it, "thumbnail", msg);
    else
        it->has_thumbnail = true;
    vbi_image_free(&t);
}

vbi_status regress_copy_file(const char *from, const char *to, char *err, size_t errsz)
{
    FILE *in; /* a FIFO or device is refused, not waited on */
    if (vbi_input_open(from, "image", 0, &in, err, errsz)) return VBI_ERR_IO;
    vbi_atomic_file af;
    vbi_status st = vbi_atomic_open(&af, to, err, errsz);
    char buf[65536];
    for (size_t n; !st && (n = fread(buf, 1, sizeof buf, in)) > 0;)
        if (fwrite(buf, 1, n, af.f) != n) st = vbi_fail(err, errsz, VBI_ERR_IO, "cannot write '%s'", to);
    if (!st && ferror(in)) st = vbi_fail(err, errsz, VBI_ERR_IO, "error reading '%s'", from);
    fclose(in);
    if (st) { vbi_atomic_abandon(&af); return st; }
    return vbi_atomic_commit(&af, err, errsz);
}

bool regress_has_baseline(const vbi_regress_item *it)
{
    return it->baseline[0] && it->outcome != VBI_REGRESS_EXTRA;
}

bool regress_has_actual(const vbi_regress_item *it)
{
    return it->outcome != VBI_REGRESS_MISSING && !(it->outcome == VBI_REGRESS_ERROR && it->candidates == 0);
}

vbi_status regress_copy_beside(const vbi_regress_options *o, const vbi_regress_item *it, char *err,
                               size_t errsz)
{
    char from[1100], to[1400];
    vbi_status st = VBI_OK;
    if (regress_has_baseline(it)) {
        st = vbi_join_path(from, sizeof from, o->baseline_dir, it->baseline, err, errsz);
        if (!st) st = beside_path(o, "images/baseline", it->baseline, to, sizeof to, err, errsz);
        if (!st) st = regress_copy_file(from, to, err, errsz);
    }
    if (!st && regress_has_actual(it)) {
        st = vbi_join_path(from, sizeof from, o->actual_dir, it->name, err, errsz);
        if (!st) st = beside_path(o, "images/actual", it->name, to, sizeof to, err, errsz);
        if (!st) st = regress_copy_file(from, to, err, errsz);
    }
    return st;
}
