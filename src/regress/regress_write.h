/* The two reports of a regression run, written by regress.c once every image
 * is compared. Inside src/regress only. */
#ifndef VBI_REGRESS_WRITE_H
#define VBI_REGRESS_WRITE_H

#include <stdio.h>

#include "vbi/regress.h"

/* out_dir/index.html: one self-contained page (see vbi/regress.h). */
vbi_status regress_write_html(const vbi_regress_options *o, const vbi_regress_report *rep,
                              char *err, size_t errsz);

/* out_dir/junit.xml: a testsuite with one testcase per image. */
vbi_status regress_write_junit(const vbi_regress_options *o, const vbi_regress_report *rep,
                               char *err, size_t errsz);

/* Writes s with &, <, >, " and ' escaped, and control characters (which
 * XML 1.0 cannot hold) as '?': safe in HTML and XML text and attributes. */
void regress_put_escaped(FILE *f, const char *s);

#endif
