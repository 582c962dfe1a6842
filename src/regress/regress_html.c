/* index.html of a regression run: a summary table, then every image's
 * baseline, actual and diff side by side and a swipe slider between baseline
 * and actual. One self-contained file: inline CSS and JS, the PNGs as base64
 * data URIs, so it opens anywhere (a CI artifact, a mail) with no request. */
#include <string.h>

#include "regress/regress_write.h"
#include "vbi/io.h"

static const char css[] =
    "body{font:14px/1.4 system-ui,sans-serif;margin:24px;color:#222}\n"
    "h1{font-size:20px;margin:0 0 4px}h2{font-size:16px;display:inline}\n"
    "table{border-collapse:collapse;margin:12px 0 24px}\n"
    "th,td{border:1px solid #ccc;padding:3px 8px;text-align:left;vertical-align:top}\n"
    "th{background:#f3f3f3}td.n{text-align:right;font-variant-numeric:tabular-nums}\n"
    ".pass{color:#17702d}.fail,.missing,.extra,.error{color:#b3141e;font-weight:600}\n"
    "details{border-top:1px solid #ddd;padding:10px 0}summary{cursor:pointer}\n"
    ".row{display:flex;gap:12px;margin:10px 0}.row figure{margin:0;flex:0 1 33%;min-width:0}\n"
    "figure img{width:100%;border:1px solid #ccc;display:block}\n"
    "figcaption{font-size:12px;color:#555}\n"
    ".swipe{position:relative;display:inline-block;max-width:100%;border:1px solid #ccc}\n"
    ".swipe img{display:block;max-width:100%}\n"
    ".swipe .pair{position:relative}\n"
    ".swipe img.top{position:absolute;left:0;top:0;clip-path:inset(0 0 0 50%)}\n"
    ".swipe .bar{position:absolute;top:0;bottom:0;left:50%;width:1px;background:#d00}\n"
    ".swipe input{width:100%;margin:4px 0 0}\n"
    ".msg{font-family:monospace;font-size:12px;color:#555}\n";

/* Fills each swipe with its baseline and actual, and moves the clip of the
 * top one (actual) and the line with the slider. */
static const char js[] =
    "document.querySelectorAll('.swipe').forEach(function(s){\n"
    "  var row=s.previousElementSibling.querySelectorAll('img');\n"
    "  s.querySelector('img.under').src=row[0].src;\n"
    "  s.querySelector('img.top').src=row[1].src;});\n"
    "document.querySelectorAll('.swipe input').forEach(function(r){\n"
    "  r.addEventListener('input',function(){\n"
    "    var p=r.parentNode;\n"
    "    p.querySelector('img.top').style.clipPath='inset(0 0 0 '+r.value+'%)';\n"
    "    p.querySelector('.bar').style.left=r.value+'%';});});\n";

void regress_put_escaped(FILE *f, const char *s)
{
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        switch (c) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&#39;", f); break;
        default: fputc(c < 0x20 || c == 0x7f ? '?' : c, f);
        }
    }
}

/* The bytes of `in` in base64 (RFC 4648), streamed. */
static bool put_base64(FILE *out, FILE *in)
{
    static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    unsigned char b[3 * 4096];
    size_t n;
    /* a full buffer is a multiple of 3, so padding only ever ends the file */
    while ((n = fread(b, 1, sizeof b, in)) > 0)
        for (size_t i = 0; i < n; i += 3) {
            unsigned long v = (unsigned long)b[i] << 16 | (i + 1 < n ? (unsigned long)b[i + 1] << 8 : 0) |
                              (i + 2 < n ? b[i + 2] : 0);
            fputc(digits[v >> 18 & 63], out);
            fputc(digits[v >> 12 & 63], out);
            fputc(i + 1 < n ? digits[v >> 6 & 63] : '=', out);
            fputc(i + 2 < n ? digits[v & 63] : '=', out);
        }
    return !ferror(in);
}

/* An <img> with the file as a data URI; a file that cannot be read shows as
 * a note (the item's message says why), it does not stop the report. */
static vbi_status put_img(FILE *f, const char *dir, const char *name, const char *cls, char *err,
                          size_t errsz)
{
    char path[1400];
    vbi_status st = vbi_join_path(path, sizeof path, dir, name, err, errsz);
    if (st) return st;
    FILE *in;
    if (vbi_input_open(path, "image", 0, &in, NULL, 0)) {
        fputs("<p class=\"msg\">cannot read ", f);
        regress_put_escaped(f, path);
        fputs("</p>", f);
        return VBI_OK;
    }
    fprintf(f, "<img%s%s%s alt=\"", cls ? " class=\"" : "", cls ? cls : "", cls ? "\"" : "");
    regress_put_escaped(f, name);
    fputs("\" src=\"data:image/png;base64,", f);
    bool ok = put_base64(f, in);
    fclose(in);
    fputs("\">", f);
    return ok ? VBI_OK : vbi_fail(err, errsz, VBI_ERR_IO, "error reading '%s' for the report", path);
}

static void put_summary_row(FILE *f, const vbi_regress_item *it, long i)
{
    const char *word = vbi_regress_outcome_name(it->outcome);
    fprintf(f, "<tr><td><a href=\"#img-%ld\">", i);
    regress_put_escaped(f, it->name);
    fprintf(f, "</a></td><td class=\"%s\">%s%s</td><td>", word, word, it->updated ? " (updated)" : "");
    regress_put_escaped(f, it->baseline);
    const vbi_imgdiff_result *d = &it->diff;
    bool compared = it->outcome == VBI_REGRESS_PASS || it->outcome == VBI_REGRESS_FAIL;
    if (compared) {
        fprintf(f, "</td><td class=\"n\">%ld</td><td class=\"n\">%.5f</td><td class=\"n\">%ld</td>",
                d->diff_pixels, d->diff_ratio, d->aa_pixels);
        if (d->has_box)
            fprintf(f, "<td>%d,%d &ndash; %d,%d</td>", d->box_x0, d->box_y0, d->box_x1, d->box_y1);
        else
            fputs("<td>&ndash;</td>", f);
    } else {
        fputs("</td><td></td><td></td><td></td><td></td>", f);
    }
    fputs("<td class=\"msg\">", f);
    regress_put_escaped(f, it->message);
    fputs("</td></tr>\n", f);
}

static void put_summary(FILE *f, const vbi_regress_options *o, const vbi_regress_report *rep)
{
    fprintf(f, "<h1>vbi regress: %ld images, %ld passed, %ld failed, %ld missing, %ld extra, %ld errors</h1>\n",
            rep->n, rep->passed, rep->failed, rep->missing, rep->extra, rep->errors);
    fputs("<p class=\"msg\">baselines ", f);
    regress_put_escaped(f, o->baseline_dir);
    fputs(", actual ", f);
    regress_put_escaped(f, o->actual_dir);
    fprintf(f, "; threshold %g%s", o->diff.threshold, o->diff.count_aa ? ", anti-aliasing counted" : "");
    if (o->limits.max_diff_pixels >= 0) fprintf(f, ", max %ld pixels", o->limits.max_diff_pixels);
    if (o->limits.max_diff_ratio >= 0) fprintf(f, ", max ratio %g", o->limits.max_diff_ratio);
    if (rep->updated) fprintf(f, "; %ld baselines updated", rep->updated);
    fputs("</p>\n<table><tr><th>image</th><th>result</th><th>baseline</th><th>diff pixels</th>"
          "<th>ratio</th><th>anti-aliased</th><th>box (x0,y0 &ndash; x1,y1)</th><th>message</th></tr>\n",
          f);
    for (long i = 0; i < rep->n; i++) put_summary_row(f, &rep->items[i], i);
    fputs("</table>\n", f);
}

static vbi_status put_figure(FILE *f, const char *caption, const char *dir, const char *name, char *err,
                             size_t errsz)
{
    fputs("<figure>", f);
    vbi_status st = put_img(f, dir, name, NULL, err, errsz);
    fprintf(f, "<figcaption>%s</figcaption></figure>", caption);
    return st;
}

/* Baseline, actual and diff side by side, and the swipe between the first two. */
static vbi_status put_images(FILE *f, const vbi_regress_options *o, const vbi_regress_item *it,
                             const char *diff_dir, char *err, size_t errsz)
{
    bool base = it->baseline[0] && it->outcome != VBI_REGRESS_EXTRA;
    bool act = it->outcome != VBI_REGRESS_MISSING &&
               !(it->outcome == VBI_REGRESS_ERROR && it->candidates == 0);
    vbi_status st = VBI_OK;
    fputs("<div class=\"row\">", f);
    if (base) st = put_figure(f, "baseline", o->baseline_dir, it->baseline, err, errsz);
    if (!st && act) st = put_figure(f, "actual", o->actual_dir, it->name, err, errsz);
    if (!st && it->has_diff_image)
        st = put_figure(f, "diff: red differs, yellow anti-aliasing", diff_dir, it->name, err, errsz);
    fputs("</div>\n", f);
    if (st || !base || !act || it->outcome == VBI_REGRESS_ERROR) return st;
    /* the script copies the two pictures in from the row above: each is
     * embedded once, which halves the page */
    fputs("<div class=\"swipe\"><div class=\"pair\"><img class=\"under\" alt=\"baseline\">"
          "<img class=\"top\" alt=\"actual\">", f);
    fputs("<div class=\"bar\"></div></div><input type=\"range\" min=\"0\" max=\"100\" value=\"50\" "
          "title=\"left: baseline, right: actual\"></div>\n"
          "<p class=\"msg\">swipe: baseline left of the line, actual right of it</p>\n", f);
    return st;
}

static vbi_status put_item(FILE *f, const vbi_regress_options *o, const vbi_regress_item *it, long i,
                           const char *diff_dir, char *err, size_t errsz)
{
    const char *word = vbi_regress_outcome_name(it->outcome);
    fprintf(f, "<details id=\"img-%ld\"%s><summary><h2>", i, it->outcome == VBI_REGRESS_PASS ? "" : " open");
    regress_put_escaped(f, it->name);
    fprintf(f, "</h2> <span class=\"%s\">%s</span> <span class=\"msg\">", word, word);
    regress_put_escaped(f, it->message);
    fputs("</span></summary>\n", f);
    vbi_status st = put_images(f, o, it, diff_dir, err, errsz);
    fputs("</details>\n", f);
    return st;
}

vbi_status regress_write_html(const vbi_regress_options *o, const vbi_regress_report *rep,
                              char *err, size_t errsz)
{
    char diff_dir[1100];
    vbi_status st = vbi_join_path(diff_dir, sizeof diff_dir, o->out_dir, "diff", err, errsz);
    vbi_atomic_file af;
    if (!st) st = vbi_atomic_open(&af, rep->html_path, err, errsz);
    if (st) return st;
    FILE *f = af.f;
    fprintf(f, "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
               "<title>vbi regress: %ld failed of %ld</title>\n<style>\n%s</style></head><body>\n",
            rep->n - rep->passed, rep->n, css);
    put_summary(f, o, rep);
    for (long i = 0; !st && i < rep->n; i++) st = put_item(f, o, &rep->items[i], i, diff_dir, err, errsz);
    fprintf(f, "<script>\n%s</script>\n</body></html>\n", js);
    if (st) { vbi_atomic_abandon(&af); return st; }
    return vbi_atomic_commit(&af, err, errsz);
}
