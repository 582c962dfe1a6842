/* What the page of a regression run holds within its budget, and its CSS
 * and script (regress_page.c); written out by regress_html.c. */
#ifndef VBI_REGRESS_PAGE_H
#define VBI_REGRESS_PAGE_H

#include "regress/regress_write.h"

/* How an item's pictures appear: linked to the files beside the page, as an
 * embedded thumbnail, or embedded in full. A pass shown LINK has no section
 * of its own (its table row says enough). */
typedef enum regress_show { REGRESS_SHOW_LINK, REGRESS_SHOW_THUMBNAIL, REGRESS_SHOW_FULL } regress_show;

/* Chooses each item's regress_show (*show: rep->n entries, freed by the
 * caller) so that the page stays within o->max_page_mb, `used` bytes being
 * written already: first a thumbnail for every failure, worst first, then
 * the worst failures in full, then passes in full, each step while it fits.
 * Sets rep's shown_* counts. */
vbi_status regress_plan_page(const vbi_regress_options *o, vbi_regress_report *rep, long used,
                             regress_show **show, char *err, size_t errsz);

extern const char regress_page_css[], regress_page_js[];

#endif
