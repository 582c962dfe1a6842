/* vbi_fail: the message, the status, and buffers that are short or absent. */
#include <string.h>

#include "test_util.h"
#include "vbi/status.h"

int main(void)
{
    char err[64];
    vbi_status st = vbi_fail(err, sizeof err, VBI_ERR_INPUT, "%s = %d: must be > %g", "bridge.modes", -1, 0.0);
    CHECK(st == VBI_ERR_INPUT, "returns the status given (%d)", (int)st);
    CHECK(strcmp(err, "bridge.modes = -1: must be > 0") == 0, "message '%s'", err);

    for (int s = VBI_OK; s <= VBI_ERR_MEMORY; s++)
        CHECK(vbi_fail(err, sizeof err, (vbi_status)s, "x") == (vbi_status)s, "status %d comes back", s);

    /* cut to the buffer, always terminated */
    char small[8];
    memset(small, 'x', sizeof small);
    vbi_fail(small, sizeof small, VBI_ERR_IO, "cannot write '%s'", "out/history.csv");
    CHECK(strcmp(small, "cannot ") == 0, "cut message '%s'", small);

    /* no buffer, or one of size 0: the status only, nothing written */
    CHECK(vbi_fail(NULL, 0, VBI_ERR_SOLVER, "ignored %d", 1) == VBI_ERR_SOLVER, "NULL buffer");
    char untouched[4] = "abc";
    CHECK(vbi_fail(untouched, 0, VBI_ERR_RENDER, "ignored") == VBI_ERR_RENDER && strcmp(untouched, "abc") == 0,
          "size 0 leaves the buffer alone: '%s'", untouched);
    return test_report("test_status");
}
