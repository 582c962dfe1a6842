/* Output files written under a fresh temporary name and renamed when complete. */
#include <errno.h>
#include <stdbool.h>
#include <fcntl.h>
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include "vbi/io.h"

/* A fresh name beside path: "<path>.<8 hex>.partial". The suffix comes from
 * getrandom (never the clock, so nothing else varies with it); a name that
 * exists is skipped, so a link or FIFO planted at any name is never opened. */
static int create_fresh(vbi_atomic_file *af)
{
    for (int attempt = 0; attempt < 64; attempt++) {
        uint32_t r = 0;
        if (getrandom(&r, sizeof r, 0) != (ssize_t)sizeof r)
            r = (uint32_t)getpid() * 2654435761u + (uint32_t)attempt; /* no entropy: still O_EXCL */
        snprintf(af->partial_path, sizeof af->partial_path, "%s.%08" PRIx32 ".partial", af->path,
                 r);
        /* O_EXCL fails on any existing name, a link included; 0666 less the umask, as fopen */
        int fd = open(af->partial_path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd >= 0 || errno != EEXIST) return fd;
    }
    errno = EEXIST;
    return -1;
}

vbi_status vbi_atomic_open(vbi_atomic_file *af, const char *path, char *err, size_t errsz)
{
    af->f = NULL;
    af->partial_path[0] = '\0';
    if (snprintf(af->path, sizeof af->path, "%s", path) >= (int)sizeof af->path)
        return vbi_fail(err, errsz, VBI_ERR_IO, "output path too long: '%s'", path);
    struct stat sb;
    /* rename replaces a link at the final name (it never writes through one); a
     * folder there would make the rename fail only after all the work */
    if (lstat(path, &sb) == 0 && S_ISDIR(sb.st_mode))
        return vbi_fail(err, errsz, VBI_ERR_IO, "'%s' is a folder where an output file goes",
                        path);
    int fd = create_fresh(af);
    if (fd < 0)
        return vbi_fail(err, errsz, VBI_ERR_IO, "cannot write '%s': %s", af->partial_path,
                        strerror(errno));
    af->f = fdopen(fd, "wb");
    if (!af->f) {
        int e = errno;
        close(fd);
        unlink(af->partial_path);
        return vbi_fail(err, errsz, VBI_ERR_IO, "cannot write '%s': %s", af->partial_path,
                        strerror(e));
    }
    return VBI_OK;
}

vbi_status vbi_atomic_commit(vbi_atomic_file *af, char *err, size_t errsz)
{
    if (!af->f) return vbi_fail(err, errsz, VBI_ERR_IO, "'%s' is not open", af->path);
    int bad = ferror(af->f);
    int closed = fclose(af->f);
    af->f = NULL;
    if (bad || closed != 0) {
        remove(af->partial_path);
        return vbi_fail(err, errsz, VBI_ERR_IO, "error writing '%s'", af->partial_path);
    }
    if (rename(af->partial_path, af->path) != 0) {
        int e = errno;
        remove(af->partial_path);
        return vbi_fail(err, errsz, VBI_ERR_IO, "cannot rename '%s' to '%s': %s",
                        af->partial_path, af->path, strerror(e));
    }
    return VBI_OK;
}

void vbi_atomic_abandon(vbi_atomic_file *af)
{
    if (af->f) {
        fclose(af->f);
        af->f = NULL;
        remove(af->partial_path);
    }
}

vbi_status vbi_write_text_file(const char *path, const char *text, char *err, size_t errsz)
{
    vbi_atomic_file af;
    vbi_status st = vbi_atomic_open(&af, path, err, errsz);
    if (st) return st;
    fputs(text, af.f);
    fputc('\n', af.f);
    return vbi_atomic_commit(&af, err, errsz);
}

vbi_status vbi_append_open(const char *path, FILE **out, bool *existed, char *err, size_t errsz)
{
    *out = NULL;
    *existed = false;
    /* O_NONBLOCK: opening a FIFO planted here must not wait for a writer */
    int fd = open(path, O_RDWR | O_APPEND | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
    if (fd >= 0) *existed = true;
    else if (errno == ENOENT)
        fd = open(path, O_RDWR | O_APPEND | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0)
        return vbi_fail(err, errsz, VBI_ERR_IO, "cannot open '%s'%s: %s", path,
                        errno == ELOOP ? " (a link: vbi does not write through links)" : "",
                        strerror(errno));
    struct stat sb;
    if (fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode)) {
        close(fd);
        return vbi_fail(err, errsz, VBI_ERR_IO, "'%s' is not a regular file", path);
    }
    int flags = fcntl(fd, F_GETFL);
    if (flags < 0 || fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0 || !(*out = fdopen(fd, "a+b"))) {
        int e = errno;
        close(fd);
        return vbi_fail(err, errsz, VBI_ERR_IO, "cannot open '%s': %s", path, strerror(e));
    }
    return VBI_OK;
}

vbi_status vbi_remove_output(const char *path, char *err, size_t errsz)
{
    struct stat st;
    if (lstat(path, &st) != 0) return VBI_OK;
    if (S_ISDIR(st.st_mode))
        return vbi_fail(err, errsz, VBI_ERR_IO, "'%s' is a folder where an output file goes", path);
    if (unlink(path) != 0)
        return vbi_fail(err, errsz, VBI_ERR_IO, "cannot remove the earlier '%s': %s", path,
                        strerror(errno));
    return VBI_OK;
}

vbi_status vbi_make_dirs(const char *path, char *err, size_t errsz)
{
    char buf[1024];
    size_t n = strlen(path);
    if (n == 0 || n >= sizeof buf)
        return vbi_fail(err, errsz, VBI_ERR_IO, "bad output directory '%s'", path);
    memcpy(buf, path, n + 1);
    for (size_t i = 1; i <= n; i++) {
        if (buf[i] != '/' && buf[i] != '\0') continue;
        char saved = buf[i];
        buf[i] = '\0';
        if (mkdir(buf, 0777) != 0 && errno != EEXIST)
            return vbi_fail(err, errsz, VBI_ERR_IO, "cannot create directory '%s': %s", buf,
                            strerror(errno));
        buf[i] = saved;
    }
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode))
        return vbi_fail(err, errsz, VBI_ERR_IO, "'%s' is not a directory", path);
    return VBI_OK;
}

vbi_status vbi_join_path(char *out, size_t outsz, const char *dir, const char *name,
                         char *err, size_t errsz)
{
    if (snprintf(out, outsz, "%s/%s", dir, name) >= (int)outsz)
        return vbi_fail(err, errsz, VBI_ERR_IO, "path too long: '%s/%s'", dir, name);
    return VBI_OK;
}
