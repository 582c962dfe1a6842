/* index.html of a regression run: the counts and the comparison rule, a plot
 * of the changed pixels per image in sequence order, a table failures first
 * and worst first, then each failure. Inline CSS and JS, no external
 * request; images as base64 data URIs within the page's budget (the plan
 * is regress_page.c's), the rest linked to the files beside the page. */
#include <stdlib.h>
#include <string.h>

#include "regress/regress_page.h"
#include "vbi/io.h"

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

/* A relative URL "dir/name": every byte of name outside RFC 3986's
 * unreserved set percent-encoded, so '#', '?', '%' and quotes in file
 * names neither cut the link nor leave the attribute. */
static void put_url(FILE *f, const char *dir, const char *name)
{
    fputs(dir, f);
    fputc('/', f);
    for (const unsigned char *p = (const unsigned char *)name; *p; p++)
        if ((*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') ||
            strchr("-._~", *p))
            fputc(*p, f);
        else
            fprintf(f, "%%%02X", *p);
}

/* The bytes of `in` in base64 (RFC 4648), streamed. */
static bool put_base64(FILE *out, FILE *in)
{
    static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    unsigned char b[3 * 4096];
    char text[4 * 4096];
    size_t n;
    /* a full buffer is a multiple of 3, so padding only ever ends the file */
    while ((n = fread(b, 1, sizeof b, in)) > 0) {
        size_t k = 0;
        for (size_t i = 0; i < n; i += 3) {
            unsigned long v = (unsigned long)b[i] << 16 | (i + 1 < n ? (unsigned long)b[i + 1] << 8 : 0) |
                              (i + 2 < n ? b[i + 2] : 0);
            text[k++] = digits[v >> 18 & 63];
            text[k++] = digits[v >> 12 & 63];
            text[k++] = i + 1 < n ? digits[v >> 6 & 63] : '=';
            text[k++] = i + 2 < n ? digits[v & 63] : '=';
        }
        fwrite(text, 1, k, out);
    }
    return !ferror(in);
}

/* An <img> with the file as a data URI; a file that cannot be read shows as
 * a note (the item's message says why), it does not stop the report. */
static vbi_status put_data_img(FILE *f, const char *dir, const char *name, const char *cls, const char *alt,
                               char *err, size_t errsz)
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
    fprintf(f, "<img class=\"%s\" alt=\"%s ", cls, alt);
    regress_put_escaped(f, name);
    fputs("\" src=\"data:image/png;base64,", f);
    bool ok = put_base64(f, in);
    fclose(in);
    fputs("\">", f);
    return ok ? VBI_OK : vbi_fail(err, errsz, VBI_ERR_IO, "error reading '%s' for the report", path);
}

/* ---- the head of the page ------------------------------------------------ */

static void put_rule(FILE *f, const vbi_regress_options *o)
{
    fputs("<p class=\"rule\"><b>The rule.</b> Each actual image is compared with the baseline of the same "
          "name, or with an alternate <code>NAME_1.png</code>, <code>NAME_2.png</code>, &hellip; (the closest "
          "one counts). ", f);
    fprintf(f, "A pixel differs when its colour distance (YIQ, as pixelmatch measures it) exceeds "
               "<b>%g</b> of the largest possible distance; differing pixels that look like anti-aliasing in "
               "either image are counted apart%s. ",
            o->diff.threshold, o->diff.count_aa ? " and count as differences too (--count-aa)" : " and do not count");
    const vbi_imgdiff_limits *l = &o->limits;
    if (l->max_diff_pixels < 0 && l->max_diff_ratio < 0) fputs("An image passes when <b>no pixel</b> differs", f);
    else fputs("An image passes when", f);
    if (l->max_diff_pixels >= 0) fprintf(f, " at most <b>%ld pixels</b> differ", l->max_diff_pixels);
    if (l->max_diff_pixels >= 0 && l->max_diff_ratio >= 0) fputs(" and", f);
    if (l->max_diff_ratio >= 0) fprintf(f, " at most <b>%g %%</b> of its pixels differ", 100 * l->max_diff_ratio);
    fputs(". A baseline with no actual image (missing) and an actual image with no baseline (extra) fail; "
          "an unreadable image or one of another size is an error.</p>\n", f);
}

static void put_head(FILE *f, const vbi_regress_options *o, const vbi_regress_report *rep)
{
    long bad = rep->n - rep->passed;
    fprintf(f, "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
               "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
               "<title>vbi regress: %ld of %ld fail</title>\n<style>\n%s</style></head><body>\n",
            bad, rep->n, regress_page_css);
    if (bad) fprintf(f, "<h1>vbi regress: <span class=\"fail\">%ld of %ld images fail</span></h1>\n", bad, rep->n);
    else fprintf(f, "<h1>vbi regress: <span class=\"pass\">all %ld images pass</span></h1>\n", rep->n);
    fprintf(f, "<p>%ld images: %ld passed, %ld failed, %ld missing, %ld extra, %ld errors", rep->n,
            rep->passed, rep->failed, rep->missing, rep->extra, rep->errors);
    if (rep->updated) fprintf(f, "; %ld baselines updated", rep->updated);
    fputs(".</p>\n<p class=\"msg\">baselines ", f);
    regress_put_escaped(f, o->baseline_dir);
    fputs(", actual ", f);
    regress_put_escaped(f, o->actual_dir);
    fputs("</p>\n", f);
    put_rule(f, o);
}

static void put_row(FILE *f, const vbi_regress_item *it, long i)
{
    const char *word = vbi_regress_outcome_name(it->outcome);
    fprintf(f, "<tr id=\"row-%ld\"><td class=\"n\">%ld</td><td>", i, i + 1);
    if (it->outcome == VBI_REGRESS_PASS) regress_put_escaped(f, it->name);
    else {
        fprintf(f, "<a href=\"#img-%ld\">", i);
        regress_put_escaped(f, it->name);
        fputs("</a>", f);
    }
    fprintf(f, "</td><td class=\"%s\">%s%s</td>", word, word, it->updated ? " (updated)" : "");
    const vbi_imgdiff_result *d = &it->diff;
    if (it->outcome == VBI_REGRESS_PASS || it->outcome == VBI_REGRESS_FAIL) {
        fprintf(f, "<td class=\"n\">%.4f</td><td class=\"n\">%ld</td><td class=\"n\">%ld</td>",
                100 * d->diff_ratio, d->diff_pixels, d->aa_pixels);
        if (d->has_box) fprintf(f, "<td>%d,%d &ndash; %d,%d</td>", d->box_x0, d->box_y0, d->box_x1, d->box_y1);
        else fputs("<td>&ndash;</td>", f);
    } else {
        fputs("<td></td><td></td><td></td><td></td>", f);
    }
    fputs("<td>", f);
    regress_put_escaped(f, it->baseline);
    fputs("</td><td class=\"msg\">", f);
    regress_put_escaped(f, it->message);
    fputs("</td></tr>\n", f);
}

static void put_table(FILE *f, const vbi_regress_report *rep)
{
    fputs("<h2>Images, failures first and worst first</h2>\n<div class=\"scroll\"><table>"
          "<tr><th>#</th><th>image</th><th>result</th><th>changed %</th><th>changed pixels</th>"
          "<th>anti-aliased</th><th>box (x0,y0 &ndash; x1,y1)</th><th>baseline</th><th>message</th></tr>\n",
          f);
    for (long k = 0; k < rep->n; k++) put_row(f, &rep->items[rep->worst_first[k]], rep->worst_first[k]);
    fputs("</table></div>\n", f);
}

/* ---- one image ------------------------------------------------------------ */

/* Swipe and onion skin between baseline and actual. Embedded pictures are
 * taken from the figures above by the script (each is embedded once);
 * linked ones load when their <details> opens. */
static void put_compare(FILE *f, const vbi_regress_item *it, long i, bool linked)
{
    fputs("<div class=\"cmp\"><div class=\"stage\"><img class=\"under\" alt=\"baseline\"", f);
    if (linked) {
        fputs(" data-src=\"", f);
        put_url(f, "images/baseline", it->baseline);
        fputs("\"", f);
    }
    fputs("><img class=\"over\" alt=\"actual\"", f);
    if (linked) {
        fputs(" data-src=\"", f);
        put_url(f, "images/actual", it->name);
        fputs("\"", f);
    }
    fprintf(f, "><div class=\"bar\"></div></div>\n<div class=\"ctl\" role=\"group\" aria-label=\"compare\">"
               "<label><input type=\"radio\" name=\"mode-%ld\" value=\"swipe\" checked> swipe</label> "
               "<label><input type=\"radio\" name=\"mode-%ld\" value=\"onion\"> onion skin</label> "
               "<input type=\"range\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"position\"> "
               "<span class=\"hint\" aria-live=\"polite\"></span></div></div>\n",
            i, i);
}

static void put_links(FILE *f, const vbi_regress_item *it)
{
    fputs("<p class=\"msg\">full size beside this page:", f);
    if (regress_has_baseline(it)) {
        fputs(" <a href=\"", f);
        put_url(f, "images/baseline", it->baseline);
        fputs("\">baseline</a>", f);
    }
    if (regress_has_actual(it)) {
        fputs(" <a href=\"", f);
        put_url(f, "images/actual", it->name);
        fputs("\">actual</a>", f);
    }
    if (it->has_diff_image) {
        fputs(" <a href=\"", f);
        put_url(f, "diff", it->name);
        fputs("\">diff</a>", f);
    }
    fputs("</p>\n", f);
}

static vbi_status put_full(FILE *f, const vbi_regress_options *o, const vbi_regress_item *it,
                           const char *diff_dir, char *err, size_t errsz)
{
    vbi_status st = VBI_OK;
    fputs("<div class=\"row\">", f);
    if (regress_has_baseline(it)) {
        fputs("<figure>", f);
        st = put_data_img(f, o->baseline_dir, it->baseline, "full", "baseline", err, errsz);
        fputs("<figcaption>baseline</figcaption></figure>", f);
    }
    if (!st && regress_has_actual(it)) {
        fputs("<figure>", f);
        st = put_data_img(f, o->actual_dir, it->name, "full", "actual", err, errsz);
        fputs("<figcaption>actual</figcaption></figure>", f);
    }
    if (!st && it->has_diff_image) {
        fputs("<figure>", f);
        st = put_data_img(f, diff_dir, it->name, "full", "diff", err, errsz);
        fputs("<figcaption>diff: red differs, yellow anti-aliasing</figcaption></figure>", f);
    }
    fputs("</div>\n", f);
    return st;
}

static vbi_status put_item(FILE *f, const vbi_regress_options *o, const vbi_regress_item *it, long i,
                           regress_show show, char *err, size_t errsz)
{
    char diff_dir[1100], thumb_dir[1100];
    vbi_status st = vbi_join_path(diff_dir, sizeof diff_dir, o->out_dir, "diff", err, errsz);
    if (!st) st = vbi_join_path(thumb_dir, sizeof thumb_dir, o->out_dir, "thumbs", err, errsz);
    if (st) return st;
    const char *word = vbi_regress_outcome_name(it->outcome);
    bool pass = it->outcome == VBI_REGRESS_PASS;
    bool pair = regress_has_baseline(it) && regress_has_actual(it) && it->outcome != VBI_REGRESS_ERROR;
    fprintf(f, "<%s id=\"img-%ld\" class=\"item\">%s<h3><span class=\"%s\">%s</span> ", pass ? "details" : "section",
            i, pass ? "<summary>" : "", word, word);
    regress_put_escaped(f, it->name);
    fputs(" <span class=\"msg\">", f);
    regress_put_escaped(f, it->message);
    fprintf(f, "</span></h3>%s\n", pass ? "</summary>" : "");
    if (pass) {
        fputs("<figure>", f);
        st = put_data_img(f, o->actual_dir, it->name, "full", "actual", err, errsz);
        fputs("<figcaption>actual (passes)</figcaption></figure>\n</details>\n", f);
        return st;
    }
    if (show == REGRESS_SHOW_FULL) {
        st = put_full(f, o, it, diff_dir, err, errsz);
        if (pair) put_compare(f, it, i, false);
    } else {
        fputs("<div class=\"brief\">", f);
        if (show == REGRESS_SHOW_THUMBNAIL) {
            fputs("<a href=\"", f);
            put_url(f, it->has_diff_image ? "diff" : "images/actual", it->name);
            fputs("\">", f);
            st = put_data_img(f, thumb_dir, it->name, "thumb", "thumbnail of", err, errsz);
            fputs("</a>", f);
        }
        put_links(f, it);
        fputs("</div>\n", f);
        if (pair) {
            fputs("<details class=\"lazy\"><summary>swipe / onion skin (loads the full-size files)</summary>\n", f);
            put_compare(f, it, i, true);
            fputs("</details>\n", f);
        }
    }
    fputs("</section>\n", f);
    return st;
}

/* ---- the page ------------------------------------------------------------- */

static void put_budget_note(FILE *f, const vbi_regress_options *o, const vbi_regress_report *rep)
{
    fprintf(f, "<p class=\"msg\">Page budget %g MB (--max-mb): %ld failing images shown in full, %ld as "
               "thumbnails, %ld only linked (worst first); full-size files are beside this page in "
               "<code>diff/</code> and <code>images/</code>.</p>\n",
            o->max_page_mb, rep->shown_full, rep->shown_thumbnail, rep->shown_linked);
}

vbi_status regress_write_html(const vbi_regress_options *o, vbi_regress_report *rep, char *err,
                              size_t errsz)
{
    regress_show *show = NULL;
    vbi_atomic_file af;
    vbi_status st = vbi_atomic_open(&af, rep->html_path, err, errsz);
    if (st) return st;
    FILE *f = af.f;
    put_head(f, o, rep);
    regress_put_plot(f, o, rep);
    put_table(f, rep);
    long head = ftell(f);
    st = regress_plan_page(o, rep, head < 0 ? 0 : head, &show, err, errsz);
    if (!st && rep->n > rep->passed) {
        fputs("<h2>Failures, worst first</h2>\n", f);
        put_budget_note(f, o, rep);
    }
    for (long k = 0; !st && k < rep->n; k++) {
        long i = rep->worst_first[k];
        const vbi_regress_item *it = &rep->items[i];
        if (it->outcome == VBI_REGRESS_PASS && show[i] != REGRESS_SHOW_FULL) continue;
        if (it->outcome == VBI_REGRESS_PASS && (k == 0 || rep->items[rep->worst_first[k - 1]].outcome != VBI_REGRESS_PASS))
            fputs("<h2>Passing images</h2>\n", f);
        if (it->outcome != VBI_REGRESS_PASS && show[i] != REGRESS_SHOW_FULL)
            st = regress_copy_beside(o, it, err, errsz);
        if (!st) st = put_item(f, o, it, i, show[i], err, errsz);
    }
    fprintf(f, "<script>\n%s</script>\n</body></html>\n", regress_page_js);
    free(show);
    long size = ftell(f);
    rep->page_bytes = size < 0 ? 0 : size;
    if (st) { vbi_atomic_abandon(&af); return st; }
    return vbi_atomic_commit(&af, err, errsz);
}
