/* vbi_fail: the message, the status, and buffers that are short or absent. */
#include <stdbool.h>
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
    /* issue 13.6: a cut never splits a UTF-8 character ("é" is 2 bytes, "€" 3) */
    for (size_t size = 2; size <= 12; size++) {
        char buf[16];
        vbi_fail(buf, size, VBI_ERR_INPUT, "%s", "a\xc3\xa9\xe2\x82\xac\xc3\xa9\xe2\x82\xac");
        size_t n = strlen(buf), i = 0;
        bool whole = true;
        while (i < n) {
            unsigned char c = (unsigned char)buf[i];
            size_t len = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
            if (i + len > n) whole = false;
            i += len;
        }
        CHECK(whole, "size %zu: '%s' ends inside a character", size, buf);
    }

    /* issue 13.8: an excerpt is short and escaped */
    char ex[VBI_EXCERPT_SIZE];
    vbi_excerpt("ok\x01\x1b[2J'\\", 100, ex, sizeof ex);
    CHECK(strcmp(ex, "ok\\x01\\x1b[2J\\x27\\x5c") == 0, "escaped: '%s'", ex);
    char longtext[200];
    memset(longtext, 'a', sizeof longtext - 1);
    longtext[sizeof longtext - 1] = '\0';
    vbi_excerpt(longtext, sizeof longtext, ex, sizeof ex);
    CHECK(strlen(ex) < sizeof ex && strcmp(ex + strlen(ex) - 3, "...") == 0, "cut: '%s'", ex);
    return test_report("test_status");
}
