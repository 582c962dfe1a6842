/* Text and numbers in report.html (html_text.c), shared by its writers. */
#ifndef VBI_REPORT_HTML_TEXT_H
#define VBI_REPORT_HTML_TEXT_H

#include <stdio.h>

/* s with & < > " ' escaped (case text, paths, labels). */
void html_esc(FILE *f, const char *s);

/* v by the printf format fmt, with a true minus sign and exponents as
 * "e11", "e−8" (no plus, no leading zeros); NaN as a dash. */
void html_num(FILE *f, const char *fmt, double v);

/* A key's value as vbi_case_get wrote it: a number as html_num would show it
 * (1.72e11 for 172000000000), anything else escaped as it is. */
void html_value(FILE *f, const char *text);

/* A unit of the key table ("N m^2", "m/s^2") as N·m², m/s². */
void html_unit(FILE *f, const char *unit);


#endif
