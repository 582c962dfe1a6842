/* vbi/progress.h: how far a long job has gone, for a caller that shows it.
 *
 * The library calls fn as work advances (each frame, each stage, each sweep
 * run), one call at a time though maybe from a worker thread, and never
 * prints: the caller decides how often and where to show it. With fn NULL
 * nothing is called.
 *
 *     void show(void *user, const char *stage, double done, double total);
 *     out.progress = (vbi_progress){show, my_state};                       */
#ifndef VBI_PROGRESS_H
#define VBI_PROGRESS_H

/* stage: a short phrase ("frames", "simulating 12 runs"); done of total
 * units (total 0: no count, only the stage). */
typedef void (*vbi_progress_fn)(void *user, const char *stage, double done, double total);

typedef struct vbi_progress {
    vbi_progress_fn fn;
    void *user;
} vbi_progress;

static inline void vbi_progress_tell(const vbi_progress *p, const char *stage, double done, double total)
{
    if (p && p->fn) p->fn(p->user, stage, done, total);
}

#endif
