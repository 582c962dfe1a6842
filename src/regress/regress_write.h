/* The two reports of a regression run, written by regress.c once every image
 * is compared. Inside src/regress only. */
#ifndef VBI_REGRESS_WRITE_H
#define VBI_REGRESS_WRITE_H

#include <stdbool.h>
#include <stdio.h>

#include "vbi/regress.h"

/* out_dir/index.html (see vbi/regress.h); sets rep's shown_* counts and
 * page_bytes. */
vbi_status regress_write_html(const vbi_regress_options *o, vbi_regress_report *rep, char *err,
                              size_t errsz);

/* out_dir/junit.xml: a testsuite with one testcase per image. */
vbi_status regress_write_junit(const vbi_regress_options *o, const vbi_regress_report *rep,
                               char *err, size_t errsz);

/* Thumbnails are this wide (smaller images are kept as they are). */
#define REGRESS_THUMB_WIDTH 240

/* out_dir/diff/<name> and out_dir/thumbs/<name> (regress_files.c); on
 * failure the item's message says why and its flag stays false. */
void regress_write_diff(const vbi_regress_options *o, vbi_regress_item *it, const vbi_image *diff);
void regress_write_thumbnail(const vbi_regress_options *o, vbi_regress_item *it, const vbi_image *img);

/* Whether the item has a baseline file, and an actual file, to show. */
bool regress_has_baseline(const vbi_regress_item *it);
bool regress_has_actual(const vbi_regress_item *it);

/* Copies the item's baseline and actual image to out_dir/images/baseline/
 * and out_dir/images/actual/, for a page that links instead of embedding. */
vbi_status regress_copy_beside(const vbi_regress_options *o, const vbi_regress_item *it, char *err,
                               size_t errsz);

/* A byte-for-byte copy through a .partial file. */
vbi_status regress_copy_file(const char *from, const char *to, char *err, size_t errsz);

/* The SVG plot of the share of changed pixels of each image in name order
 * (regress_plot.c): a failing bar links to its section "#img-I", a passing
 * one to its table row "#row-I". */
void regress_put_plot(FILE *f, const vbi_regress_options *o, const vbi_regress_report *rep);

/* Writes s with &, <, >, " and ' escaped, and control characters (which
 * XML 1.0 cannot hold) as '?': safe in HTML and XML text and attributes. */
void regress_put_escaped(FILE *f, const char *s);

#endif
