/* The monotonic clock for reported wall times. */
#include <time.h>

#include "vbi/clock.h"

double vbi_wall_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
