/* The scratch folder of tests/common (scratch.h). */
#include "scratch.h"

#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>

static char dir[1024];

bool scratch_make(const char *base, const char *name)
{
    snprintf(dir, sizeof dir, "%s/%s.XXXXXX", base, name);
    if (mkdtemp(dir)) return true;
    perror("mkdtemp");
    return false;
}

const char *scratch_dir(void) { return dir; }

const char *scratch_at(const char *name)
{
    static char buf[4][1200];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
    return buf[k];
}

bool scratch_exists(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0;
}

void scratch_put(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (f) { fputs(text, f); fclose(f); }
}

const char *scratch_content(const char *path)
{
    static char buf[256];
    buf[0] = '\0';
    FILE *f = fopen(path, "rb");
    if (!f) return buf;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}
