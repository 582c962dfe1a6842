/* vbi/clock.h: the monotonic clock behind the wall times vbi reports
 * (summaries, statistics, benchmarks); never an input to a result. */
#ifndef VBI_CLOCK_H
#define VBI_CLOCK_H

/* Seconds on CLOCK_MONOTONIC, for differences. */
double vbi_wall_seconds(void);

#endif
