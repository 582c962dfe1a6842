/* What the report's parts share: the animation's frames, the figures'
 * placement, and the document handed to the HTML writer. */
#ifndef VBI_REPORT_INTERNAL_H
#define VBI_REPORT_INTERNAL_H

#include <stdint.h>

#include "vbi/report.h"

typedef struct report_frame {
    uint8_t *bytes; /* WebP, from libwebp's allocator */
    size_t size;
} report_frame;

typedef struct report_animation {
    report_frame *frames;
    long n_frames;          /* 0: no animation */
    int width, height;
    double frame_step;      /* simulated seconds between frames */
    double fps;             /* frames per animation second */
    double t_end;
    char backend[16];
} report_animation;

/* Simulates case c again with the frame recorder, renders every frame and
 * encodes each to WebP in memory on `threads` workers (0: one per CPU). */
vbi_status report_animation_make(const vbi_case *c, int threads, report_animation *a, char *err,
                                 size_t errsz);
void report_animation_free(report_animation *a);

typedef struct report_figure {
    char file[VBI_STUDY_ID_SIZE + 16]; /* "figures/<id>.png", relative to the report */
    char data_file[VBI_STUDY_ID_SIZE + 16]; /* "data/<id>.csv" */
    vbi_figure_layout layout;
    bool time_axis;
} report_figure;

typedef struct report_doc {
    const char *input;       /* as given on the command line */
    const char *command;     /* how the report was made, or NULL */
    const char *build_dir;   /* where figures/ lies while the report is built */
    vbi_study *studies;
    int n_studies;
    const report_figure *figures;      /* one per study */
    const report_animation *animations; /* one per study, n_frames 0 if none */
    vbi_claim claims[VBI_CLAIMS];
    size_t max_bytes;
} report_doc;

/* Writes report.html to path; says how big it came out and how many
 * animation frames it holds (fewer than rendered when the budget needs). */
vbi_status report_html_write(const report_doc *d, const char *path, size_t *bytes,
                             long *frames_embedded, char *err, size_t errsz);

/* Writes f's runs as one CSV in long form: one row per sample of each run. */
vbi_status report_csv_write(const vbi_study *s, const char *path, char *err, size_t errsz);

/* The legend text of a run: "a = −6 m/s²" (the study key and value), or
 * "v0 = 20 m/s, a = −6 m/s²" for a case without [study]. */
void report_run_label(const vbi_study *s, const vbi_study_run *r, char *out, size_t outsz);

#endif
