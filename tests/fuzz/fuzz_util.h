/* libFuzzer harnesses: the input bytes become a file, since vbi reads paths. */
#ifndef VBI_FUZZ_UTIL_H
#define VBI_FUZZ_UTIL_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

/* Writes data to a per-process file named after tag (under TMPDIR or /tmp) and
 * returns its path (a static buffer: one harness, one file). */
static inline const char *fuzz_file(const char *tag, const uint8_t *data, size_t size)
{
    static char path[256];
    const char *dir = getenv("TMPDIR");
    snprintf(path, sizeof path, "%s/vbi-fuzz-%ld-%s", dir && *dir ? dir : "/tmp", (long)getpid(), tag);
    FILE *f = fopen(path, "wb");
    if (!f) return NULL;
    if (size) fwrite(data, 1, size, f);
    fclose(f);
    return path;
}

#endif
