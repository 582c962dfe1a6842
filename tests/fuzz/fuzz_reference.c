/* report.reference CSVs. */
#include "fuzz_util.h"
#include "report/report_internal.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_file("reference.csv", data, size);
    if (!path) return 0;
    vbi_reference *r = NULL;
    char err[VBI_ERRMSG_SIZE];
    report_reference_read(path, &r, err, sizeof err);
    report_reference_free(r);
    return 0;
}
