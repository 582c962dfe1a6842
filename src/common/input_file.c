/* Input files: regular files only, bounded, read line by line with NUL bytes
 * refused (a NUL would silently end a value in every string function). */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "vbi/io.h"

/* What a stat mode is, for the message that refuses it. */
static const char *kind(mode_t m)
{
    if (S_ISDIR(m)) return "a folder";
    if (S_ISFIFO(m)) return "a FIFO";
    if (S_ISCHR(m) || S_ISBLK(m)) return "a device";
    if (S_ISSOCK(m)) return "a socket";
    return "not a regular file";
}

vbi_status vbi_input_open(const char *path, const char *what, double max_bytes, FILE **out,
                          char *err, size_t errsz)
{
    *out = NULL;
    /* O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused below) */
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
    if (fd < 0)
        return vbi_fail(err, errsz, VBI_ERR_INPUT, "%s: cannot open the %s: %s", path, what,
                        strerror(errno));
    struct stat sb;
    vbi_status st = VBI_OK;
    if (fstat(fd, &sb) != 0)
        st = vbi_fail(err, errsz, VBI_ERR_IO, "%s: cannot read the %s: %s", path, what,
                      strerror(errno));
    else if (!S_ISREG(sb.st_mode))
        st = vbi_fail(err, errsz, VBI_ERR_INPUT, "%s: is %s; the %s must be a regular file", path,
                      kind(sb.st_mode), what);
    else if (max_bytes > 0 && (double)sb.st_size > max_bytes)
        st = vbi_fail(err, errsz, VBI_ERR_INPUT, "%s: %lld bytes; the %s may have at most %.0f",
                      path, (long long)sb.st_size, what, max_bytes);
    int flags = st ? 0 : fcntl(fd, F_GETFL);
    if (!st && (flags < 0 || fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0 ||
                !(*out = fdopen(fd, "rb"))))
        st = vbi_fail(err, errsz, VBI_ERR_IO, "%s: cannot read the %s: %s", path, what,
                      strerror(errno));
    if (st) close(fd);
    return st;
}

long vbi_input_line(FILE *f, char *buf, size_t size)
{
    size_t n = 0;
    bool nul = false;
    int c;
    flockfile(f);
    while ((c = getc_unlocked(f)) != EOF) {
        if (c == '\0') nul = true;
        if (n + 1 < size) buf[n] = (char)c;
        n++;
        if (c == '\n') break;
    }
    int bad = ferror(f);
    funlockfile(f);
    buf[n < size ? n : size - 1] = '\0';
    if (bad) return VBI_LINE_ERROR;
    if (nul) return VBI_LINE_NUL;
    if (n >= size) return VBI_LINE_TOO_LONG;
    return (long)n;
}

vbi_status vbi_text_open(const char *path, const char *what, double max_bytes, FILE **out,
                         char *err, size_t errsz)
{
    vbi_status st = vbi_input_open(path, what, max_bytes, out, err, errsz);
    if (st) return st;
    char buf[65536];
    long line = 1;
    size_t got;
    while (!st && (got = fread(buf, 1, sizeof buf, *out)) > 0) {
        const char *nul = memchr(buf, '\0', got);
        size_t upto = nul ? (size_t)(nul - buf) : got;
        for (const char *p = buf; (p = memchr(p, '\n', upto - (size_t)(p - buf))); p++) line++;
        if (nul)
            st = vbi_fail(err, errsz, VBI_ERR_INPUT, "%s:%ld: a NUL byte in the line (the %s is text)",
                          path, line, what);
    }
    if (!st && ferror(*out))
        st = vbi_fail(err, errsz, VBI_ERR_IO, "%s:%ld: cannot read the %s: %s", path, line, what,
                      strerror(errno));
    if (!st && fseek(*out, 0, SEEK_SET) != 0)
        st = vbi_fail(err, errsz, VBI_ERR_IO, "%s: cannot read the %s: %s", path, what, strerror(errno));
    if (st) {
        fclose(*out);
        *out = NULL;
    }
    return st;
}
