/* Merge inputs: a shard's summary.json (the input's first half) and
 * sweep.csv (its second half), read as sweep-merge and the report read them. */
#include <string.h>

#include "fuzz_util.h"
#include "sweep/sweep_internal.h"
#include "vbi/sweep.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t half = size / 2;
    const char *path = fuzz_file("summary.json", data, half);
    if (!path) return 0;
    sweep_summary sm;
    char err[VBI_ERRMSG_SIZE];
    sweep_summary_read(path, &sm, err, sizeof err);
    path = fuzz_file("sweep.csv", data + half, size - half);
    if (!path) return 0;
    vbi_sweep_grid g;
    if (vbi_sweep_grid_load(&g, path, "motion.v0", "motion.a", err, sizeof err) == VBI_OK)
        vbi_sweep_grid_free(&g);
    return 0;
}
