/* vbi/regress.h: visual regression tests of a directory of images.
 *
 * Every PNG of the actual directory is compared, by file name, with the PNG
 * of the same name in the baseline directory, or with one of its alternates
 * NAME_1.png, NAME_2.png, ... (as VTK keeps alternates for platforms that
 * draw a little differently): a match with any one passes. A baseline with
 * no actual image is "missing", an actual image with no baseline "extra";
 * both fail. Two directories with no PNG at all are an error (nothing was
 * compared) unless allow_empty. The run writes, under out_dir:
 *
 *     index.html   the comparison rule, a plot of the changed-pixel ratio of
 *                  every image in name (sequence) order, a table failures
 *                  first and worst first, then each failure with baseline,
 *                  actual and diff and a swipe / onion-skin view; inline
 *                  CSS/JS, no external request. Within max_page_mb, images
 *                  are embedded as data URIs: the worst failures in full,
 *                  the rest as thumbnails linking to the files below
 *     junit.xml    one testcase per image, for CI systems
 *     diff/NAME    the diff image of each compared image (vbi_imgdiff)
 *     thumbs/NAME  a thumbnail of each failing image (of its diff if any)
 *     images/baseline/NAME, images/actual/NAME
 *                  copies of the failing images not embedded in full
 *
 * each under a ".partial" name renamed into place when complete.
 *
 *     vbi_regress_options o;  vbi_regress_report rep;
 *     vbi_regress_defaults(&o);
 *     o.baseline_dir = "tests/visual/baselines"; o.actual_dir = "out"; o.out_dir = "report";
 *     vbi_regress_run(&o, &rep, err, n);   ... rep.failed, rep.items[i] ...
 *     vbi_regress_report_free(&rep); */
#ifndef VBI_REGRESS_H
#define VBI_REGRESS_H

#include <stdbool.h>
#include <stddef.h>

#include "vbi/image.h"
#include "vbi/status.h"

#define VBI_REGRESS_NAME_SIZE 256

typedef enum vbi_regress_outcome {
    VBI_REGRESS_PASS,
    VBI_REGRESS_FAIL,    /* differs from the baseline and every alternate */
    VBI_REGRESS_MISSING, /* a baseline with no actual image */
    VBI_REGRESS_EXTRA,   /* an actual image with no baseline */
    VBI_REGRESS_ERROR    /* unreadable file or different sizes */
} vbi_regress_outcome;

/* One image's result. */
typedef struct vbi_regress_item {
    char name[VBI_REGRESS_NAME_SIZE];     /* file name in the actual (or baseline) directory */
    char baseline[VBI_REGRESS_NAME_SIZE]; /* the baseline compared: the best one, "" if none */
    int candidates;                       /* baseline plus alternates tried */
    vbi_regress_outcome outcome;
    vbi_imgdiff_result diff; /* of the best candidate (fewest differing pixels) */
    bool has_diff_image;     /* out_dir/diff/<name> was written */
    bool has_thumbnail;      /* out_dir/thumbs/<name> was written */
    bool updated;            /* --update copied the actual image over the baseline */
    char message[VBI_ERRMSG_SIZE];
} vbi_regress_item;

/* What to compare and how. */
typedef struct vbi_regress_options {
    const char *baseline_dir, *actual_dir, *out_dir;
    vbi_imgdiff_options diff;
    vbi_imgdiff_limits limits;
    bool update;      /* copy failing and extra actual images over the baselines */
    bool allow_empty; /* two directories without any PNG pass instead of failing */
    double max_page_mb; /* budget of index.html, MB of 10^6 bytes; 0 embeds no image */
} vbi_regress_options;

/* The page budget by default: a page any browser opens at once. */
#define VBI_REGRESS_DEFAULT_MAX_MB 10.0

/* The whole run: items sorted by name, and the counts of each outcome. */
typedef struct vbi_regress_report {
    vbi_regress_item *items;
    long n;
    long passed, failed, missing, extra, errors, updated;
    /* indices into items: failures first (errors, missing, extra, then the
     * failing comparisons by their share of changed pixels, largest first),
     * then the passes; names break ties */
    long *worst_first;
    /* how index.html shows the images of each item: embedded in full, as a
     * thumbnail, or only linked; and the page's size in bytes */
    long shown_full, shown_thumbnail, shown_linked;
    long page_bytes;
    char html_path[1100], junit_path[1100];
} vbi_regress_report;

/* Default imgdiff options and limits, update off, empty directories an
 * error, page budget VBI_REGRESS_DEFAULT_MAX_MB, no directories. */
void vbi_regress_defaults(vbi_regress_options *o);

/* Compares the directories and writes the report (see the top of this file).
 * Failing images are results, not errors: the status is not VBI_OK only when
 * a directory cannot be listed, neither holds a PNG (VBI_ERR_INPUT, nothing
 * written, unless allow_empty) or the report cannot be written. Free rep with
 * vbi_regress_report_free, whatever the status. */
vbi_status vbi_regress_run(const vbi_regress_options *o, vbi_regress_report *rep, char *err,
                           size_t errsz);

/* The word for an outcome: "pass", "fail", "missing", "extra", "error". */
const char *vbi_regress_outcome_name(vbi_regress_outcome out);

/* Frees rep's items and zeroes it. */
void vbi_regress_report_free(vbi_regress_report *rep);

#endif
