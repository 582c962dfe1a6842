/* The case loader, then --set: the first line of the input is an assignment
 * given as --set, the rest a case file. Validation runs on what loads. */
#include <stdlib.h>
#include <string.h>

#include "fuzz_util.h"
#include "vbi/case.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const uint8_t *nl = memchr(data, '\n', size);
    size_t first = nl ? (size_t)(nl - data) : size;
    char *set = malloc(first + 1);
    if (!set) return 0;
    memcpy(set, data, first);
    set[first] = '\0';
    const uint8_t *rest = nl ? nl + 1 : data + size;
    const char *path = fuzz_file("case.ini", rest, size - (size_t)(rest - data));
    vbi_case *c = malloc(sizeof *c);
    char err[VBI_ERRMSG_SIZE];
    if (path && c) {
        vbi_case_defaults(c);
        if (vbi_case_load(c, path, err, sizeof err) == VBI_OK) {
            vbi_case_set(c, set, err, sizeof err);
            vbi_case_validate(c, err, sizeof err);
        }
        vbi_case_defaults(c);
        vbi_case_set(c, set, err, sizeof err);
    }
    free(c);
    free(set);
    return 0;
}
