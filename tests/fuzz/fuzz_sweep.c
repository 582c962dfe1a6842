/* Sweep definitions: a case file with a [sweep] section. */
#include <stdlib.h>

#include "fuzz_util.h"
#include "vbi/sweep.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_file("sweep.ini", data, size);
    if (!path) return 0;
    vbi_sweep *s = calloc(1, sizeof *s);
    if (!s) return 0;
    char err[VBI_ERRMSG_SIZE];
    if (vbi_sweep_load(s, path, NULL, 0, err, sizeof err) == VBI_OK && s->runs > 0) {
        vbi_case *c = malloc(sizeof *c);
        if (c) vbi_sweep_run_case(s, s->runs - 1, c, err, sizeof err);
        free(c);
    }
    free(s);
    return 0;
}
