/* Files that appear only when complete (vbi/io.h), in a scratch folder. */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "test_util.h"
#include "vbi/io.h"

static char dir[1024];

static const char *at(const char *name)
{
    static char buf[4][1200];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
    return buf[k];
}

static bool exists(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0;
}

/* The whole content of a file, or "" if it cannot be read. */
static const char *content(const char *path)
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

/* Files in the scratch folder whose names end in ".partial". */
static int partial_files(void)
{
    int n = 0;
    DIR *d = opendir(dir);
    for (struct dirent *e; d && (e = readdir(d));) {
        size_t len = strlen(e->d_name);
        n += len > 8 && strcmp(e->d_name + len - 8, ".partial") == 0;
    }
    if (d) closedir(d);
    return n;
}

static void write_plain(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (f) { fputs(text, f); fclose(f); }
}

static void commit_and_abandon(void)
{
    char err[VBI_ERRMSG_SIZE];
    const char *path = at("out.csv");
    write_plain(path, "old\n");

    vbi_atomic_file af;
    CHECK(vbi_atomic_open(&af, path, err, sizeof err) == VBI_OK, "open: %s", err);
    char partial[sizeof af.partial_path];
    snprintf(partial, sizeof partial, "%s", af.partial_path);
    fputs("new\n", af.f);
    fflush(af.f);
    size_t len = strlen(partial);
    CHECK(strncmp(partial, path, strlen(path)) == 0 && len > 8 && strcmp(partial + len - 8, ".partial") == 0,
          "the writing goes to OUTPUT...partial: %s", partial);
    CHECK(exists(partial) && partial_files() == 1, "one .partial file holds the writing");
    CHECK(strcmp(content(path), "old\n") == 0, "the old file stays whole while writing: '%s'", content(path));
    CHECK(vbi_atomic_commit(&af, err, sizeof err) == VBI_OK, "commit: %s", err);
    CHECK(partial_files() == 0, "no .partial after the commit");
    CHECK(strcmp(content(path), "new\n") == 0, "committed: '%s'", content(path));
    CHECK(vbi_atomic_commit(&af, err, sizeof err) == VBI_ERR_IO, "a second commit fails");

    CHECK(vbi_atomic_open(&af, path, err, sizeof err) == VBI_OK, "open again: %s", err);
    fputs("half", af.f);
    vbi_atomic_abandon(&af);
    CHECK(partial_files() == 0, "abandon removes the .partial file");
    CHECK(strcmp(content(path), "new\n") == 0, "abandon leaves the file before it: '%s'", content(path));
    vbi_atomic_abandon(&af); /* twice is harmless */

    /* a folder that does not exist: an I/O error naming the .partial file */
    CHECK(vbi_atomic_open(&af, at("missing/x.csv"), err, sizeof err) == VBI_ERR_IO,
          "open in a missing folder: %s", err);
    CHECK(strstr(err, "x.csv") && strstr(err, ".partial"), "the message names the .partial file: %s", err);
    /* a path too long for the struct is refused, not cut */
    char longpath[1100];
    memset(longpath, 'a', sizeof longpath - 1);
    longpath[sizeof longpath - 1] = '\0';
    CHECK(vbi_atomic_open(&af, longpath, err, sizeof err) == VBI_ERR_IO, "a 1099-byte path is refused");
}

static void text_file(void)
{
    char err[VBI_ERRMSG_SIZE];
    CHECK(vbi_write_text_file(at("t.txt"), "one line", err, sizeof err) == VBI_OK, "%s", err);
    CHECK(strcmp(content(at("t.txt")), "one line\n") == 0, "text and a newline: '%s'", content(at("t.txt")));
    CHECK(partial_files() == 0, "no .partial left");
}

/* A link at the output's name is replaced by the file, not written through. */
static void link_replaced(void)
{
    char err[VBI_ERRMSG_SIZE];
    write_plain(at("victim"), "keep\n");
    CHECK(symlink(at("victim"), at("linked.csv")) == 0, "symlink: %s", strerror(errno));
    CHECK(vbi_write_text_file(at("linked.csv"), "out", err, sizeof err) == VBI_OK, "%s", err);
    struct stat st;
    CHECK(lstat(at("linked.csv"), &st) == 0 && S_ISREG(st.st_mode), "the output is a file now, not a link");
    CHECK(strcmp(content(at("victim")), "keep\n") == 0, "the file behind the link is untouched: '%s'",
          content(at("victim")));
    remove(at("linked.csv"));
    remove(at("victim"));
}

static void remove_output(void)
{
    char err[VBI_ERRMSG_SIZE];
    write_plain(at("target"), "keep\n");
    CHECK(symlink(at("target"), at("link")) == 0, "symlink: %s", strerror(errno));
    CHECK(vbi_remove_output(at("link"), err, sizeof err) == VBI_OK, "remove a link: %s", err);
    CHECK(!exists(at("link")) && strcmp(content(at("target")), "keep\n") == 0,
          "the link goes, the file behind it stays");
    CHECK(vbi_remove_output(at("target"), err, sizeof err) == VBI_OK && !exists(at("target")), "remove a file");
    CHECK(vbi_remove_output(at("never"), err, sizeof err) == VBI_OK, "a missing file is fine");
    CHECK(mkdir(at("folder"), 0777) == 0 || errno == EEXIST, "mkdir");
    CHECK(vbi_remove_output(at("folder"), err, sizeof err) == VBI_ERR_IO && exists(at("folder")),
          "a folder is refused and kept: %s", err);
    rmdir(at("folder"));
}

static void dirs_and_paths(void)
{
    char err[VBI_ERRMSG_SIZE];
    CHECK(vbi_make_dirs(at("a/b/c"), err, sizeof err) == VBI_OK, "make a/b/c: %s", err);
    struct stat st;
    CHECK(stat(at("a/b/c"), &st) == 0 && S_ISDIR(st.st_mode), "a/b/c is a folder");
    CHECK(vbi_make_dirs(at("a/b/c"), err, sizeof err) == VBI_OK, "again: %s", err);
    CHECK(vbi_make_dirs(at("a/b/c/"), err, sizeof err) == VBI_OK, "with a trailing slash: %s", err);
    write_plain(at("a/file"), "x");
    CHECK(vbi_make_dirs(at("a/file"), err, sizeof err) == VBI_ERR_IO, "a file is no folder");
    CHECK(vbi_make_dirs(at("a/file/sub"), err, sizeof err) == VBI_ERR_IO, "nor a folder below a file");
    CHECK(vbi_make_dirs("", err, sizeof err) == VBI_ERR_IO, "an empty path is refused");
    remove(at("a/file"));
    rmdir(at("a/b/c"));
    rmdir(at("a/b"));
    rmdir(at("a"));

    char out[16];
    CHECK(vbi_join_path(out, sizeof out, "dir", "name.csv", err, sizeof err) == VBI_OK &&
              strcmp(out, "dir/name.csv") == 0, "join: '%s'", out);
    CHECK(vbi_join_path(out, sizeof out, "directory", "name.csv", err, sizeof err) == VBI_ERR_IO,
          "19 bytes do not fit in 16");
    CHECK(vbi_join_path(out, 13, "dir", "name.csv", err, sizeof err) == VBI_OK, "12 bytes fit in 13");
    CHECK(vbi_join_path(out, 12, "dir", "name.csv", err, sizeof err) == VBI_ERR_IO, "but not in 12");
}

int main(int argc, char **argv)
{
    const char *base = argc > 1 ? argv[1] : ".";
    snprintf(dir, sizeof dir, "%s/atomic_file.XXXXXX", base);
    if (!mkdtemp(dir)) { perror("mkdtemp"); return 2; }
    commit_and_abandon();
    text_file();
    link_replaced();
    remove_output();
    dirs_and_paths();
    remove(at("out.csv"));
    remove(at("t.txt"));
    rmdir(dir);
    return test_report("test_atomic_file");
}
