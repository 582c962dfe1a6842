/* The status list (include/vbi/status.h): names and exit codes by value,
 * distinct, with the contract's 1 for bad input. */
#include <string.h>

#include "test_util.h"
#include "vbi/status.h"

int main(void)
{
    const vbi_status all[] = {VBI_OK, VBI_ERR_INPUT, VBI_ERR_SOLVER, VBI_ERR_IO, VBI_ERR_RENDER, VBI_ERR_MEMORY};
    const char *names[] = {"ok", "input", "solver", "io", "render", "memory"};
    const int exits[] = {0, 1, 2, 3, 4, 5};
    for (int i = 0; i < 6; i++) {
        CHECK(strcmp(vbi_status_name(all[i]), names[i]) == 0, "status %d is named %s", i, vbi_status_name(all[i]));
        CHECK(vbi_status_exit_code(all[i]) == exits[i], "status %s exits %d", names[i], vbi_status_exit_code(all[i]));
        for (int j = 0; j < i; j++) CHECK(vbi_status_exit_code(all[i]) != vbi_status_exit_code(all[j]),
                                          "%s and %s share an exit code", names[i], names[j]);
    }
    CHECK(strcmp(vbi_status_name((vbi_status)99), "unknown") == 0, "an unknown value is named unknown");
    CHECK(vbi_status_exit_code((vbi_status)99) == 3, "an unknown value exits 3");
    char err[8];
    CHECK(vbi_fail(err, sizeof err, VBI_ERR_IO, "%s", "truncated message") == VBI_ERR_IO &&
          strcmp(err, "truncat") == 0, "vbi_fail truncates into the buffer: '%s'", err);
    return test_report("test_status");
}
