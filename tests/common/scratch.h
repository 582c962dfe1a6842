/* A scratch folder for the tests of src/common's file functions, and the
 * few file operations they check results with. */
#ifndef VBI_TEST_SCRATCH_H
#define VBI_TEST_SCRATCH_H

#include <stdbool.h>

/* Makes BASE/NAME.XXXXXX (mkdtemp); false on failure. */
bool scratch_make(const char *base, const char *name);

/* The scratch folder. */
const char *scratch_dir(void);

/* SCRATCH/name; the last four results stay valid. */
const char *scratch_at(const char *name);

/* True if something (a link included) is at path. */
bool scratch_exists(const char *path);

/* Writes text to path with plain stdio (no vbi helper). */
void scratch_put(const char *path, const char *text);

/* The first 255 bytes of a file, or "" if it cannot be read. */
const char *scratch_content(const char *path);

#endif
