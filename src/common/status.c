/* The one helper every module uses to report a failure, the one way a
 * message quotes text from a file, and the status list's names. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "vbi/status.h"

/* A message cut to fit ends before a UTF-8 character it would split. */
static void utf8_trim(char *s)
{
    size_t n = strlen(s), i = n;
    while (i > 0 && ((unsigned char)s[i - 1] & 0xC0) == 0x80) i--; /* continuation bytes */
    if (i == 0) return;
    unsigned char lead = (unsigned char)s[i - 1];
    size_t want = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 1;
    if (n - (i - 1) < want) s[i - 1] = '\0';
}

vbi_status vbi_fail(char *err, size_t errsz, vbi_status status, const char *fmt, ...)
{
    if (err && errsz > 0) {
        va_list ap;
        va_start(ap, fmt);
        int n = vsnprintf(err, errsz, fmt, ap);
        va_end(ap);
        if (n >= (int)errsz) utf8_trim(err);
    }
    return status;
}

const char *vbi_excerpt(const char *text, size_t n, char *out, size_t outsz)
{
    static const char hex[] = "0123456789abcdef";
    size_t k = 0;
    bool cut = false;
    for (size_t i = 0; i < n && text[i]; i++) {
        unsigned char c = (unsigned char)text[i];
        bool plain = c >= 0x20 && c < 0x7f && c != '\\' && c != '\'';
        if (k + (plain ? 1 : 4) + 4 > outsz) { cut = true; break; } /* room for "..." */
        if (plain) out[k++] = (char)c;
        else {
            out[k++] = '\\';
            out[k++] = 'x';
            out[k++] = hex[c >> 4];
            out[k++] = hex[c & 15];
        }
    }
    if (cut) { memcpy(out + k, "...", 3); k += 3; }
    out[k] = '\0';
    return out;
}

const char *vbi_status_name(vbi_status st)
{
    switch (st) {
#define NAME_CASE(id, value, name, exit_code, meaning) case id: return name;
        VBI_STATUS_LIST(NAME_CASE)
#undef NAME_CASE
    }
    return "unknown";
}

int vbi_status_exit_code(vbi_status st)
{
    switch (st) {
#define EXIT_CASE(id, value, name, exit_code, meaning) case id: return exit_code;
        VBI_STATUS_LIST(EXIT_CASE)
#undef EXIT_CASE
    }
    return 3;
}
