/* Files that appear only when complete (vbi/io.h), in a scratch folder. */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "scratch.h"
#include "test_util.h"
#include "vbi/io.h"

/* Files in the scratch folder whose names end in ".partial". */
static int partial_files(void)
{
    int n = 0;
    DIR *d = opendir(scratch_dir());
    for (struct dirent *e; d && (e = readdir(d));) {
        size_t len = strlen(e->d_name);
        n += len > 8 && strcmp(e->d_name + len - 8, ".partial") == 0;
    }
    if (d) closedir(d);
    return n;
}

static void commit_and_abandon(void)
{
    char err[VBI_ERRMSG_SIZE];
    const char *path = scratch_at("out.csv");
    scratch_put(path, "old\n");

    vbi_atomic_file af;
    CHECK(vbi_atomic_open(&af, path, err, sizeof err) == VBI_OK, "open: %s", err);
    char partial[sizeof af.partial_path];
    snprintf(partial, sizeof partial, "%s", af.partial_path);
    fputs("new\n", af.f);
    fflush(af.f);
    size_t len = strlen(partial);
    CHECK(strncmp(partial, path, strlen(path)) == 0 && len > 8 && strcmp(partial + len - 8, ".partial") == 0,
          "the writing goes to OUTPUT...partial: %s", partial);
    CHECK(scratch_exists(partial) && partial_files() == 1, "one .partial file holds the writing");
    CHECK(strcmp(scratch_content(path), "old\n") == 0, "the old file stays whole while writing: '%s'", scratch_content(path));
    CHECK(vbi_atomic_commit(&af, err, sizeof err) == VBI_OK, "commit: %s", err);
    CHECK(partial_files() == 0, "no .partial after the commit");
    CHECK(strcmp(scratch_content(path), "new\n") == 0, "committed: '%s'", scratch_content(path));
    CHECK(vbi_atomic_commit(&af, err, sizeof err) == VBI_ERR_IO, "a second commit fails");

    CHECK(vbi_atomic_open(&af, path, err, sizeof err) == VBI_OK, "open again: %s", err);
    fputs("half", af.f);
    vbi_atomic_abandon(&af);
    CHECK(partial_files() == 0, "abandon removes the .partial file");
    CHECK(strcmp(scratch_content(path), "new\n") == 0, "abandon leaves the file before it: '%s'", scratch_content(path));
    vbi_atomic_abandon(&af); /* twice is harmless */

    /* a folder that does not exist: an I/O error naming the .partial file */
    CHECK(vbi_atomic_open(&af, scratch_at("missing/x.csv"), err, sizeof err) == VBI_ERR_IO,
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
    CHECK(vbi_write_text_file(scratch_at("t.txt"), "one line", err, sizeof err) == VBI_OK, "%s", err);
    CHECK(strcmp(scratch_content(scratch_at("t.txt")), "one line\n") == 0, "text and a newline: '%s'", scratch_content(scratch_at("t.txt")));
    CHECK(partial_files() == 0, "no .partial left");
}

/* A link at the output's name is replaced by the file, not written through. */
static void link_replaced(void)
{
    char err[VBI_ERRMSG_SIZE];
    scratch_put(scratch_at("victim"), "keep\n");
    CHECK(symlink(scratch_at("victim"), scratch_at("linked.csv")) == 0, "symlink: %s", strerror(errno));
    CHECK(vbi_write_text_file(scratch_at("linked.csv"), "out", err, sizeof err) == VBI_OK, "%s", err);
    struct stat st;
    CHECK(lstat(scratch_at("linked.csv"), &st) == 0 && S_ISREG(st.st_mode), "the output is a file now, not a link");
    CHECK(strcmp(scratch_content(scratch_at("victim")), "keep\n") == 0, "the file behind the link is untouched: '%s'",
          scratch_content(scratch_at("victim")));
    remove(scratch_at("linked.csv"));
    remove(scratch_at("victim"));
}

static void remove_output(void)
{
    char err[VBI_ERRMSG_SIZE];
    scratch_put(scratch_at("target"), "keep\n");
    CHECK(symlink(scratch_at("target"), scratch_at("link")) == 0, "symlink: %s", strerror(errno));
    CHECK(vbi_remove_output(scratch_at("link"), err, sizeof err) == VBI_OK, "remove a link: %s", err);
    CHECK(!scratch_exists(scratch_at("link")) && strcmp(scratch_content(scratch_at("target")), "keep\n") == 0,
          "the link goes, the file behind it stays");
    CHECK(vbi_remove_output(scratch_at("target"), err, sizeof err) == VBI_OK && !scratch_exists(scratch_at("target")), "remove a file");
    CHECK(vbi_remove_output(scratch_at("never"), err, sizeof err) == VBI_OK, "a missing file is fine");
    CHECK(mkdir(scratch_at("folder"), 0777) == 0 || errno == EEXIST, "mkdir");
    CHECK(vbi_remove_output(scratch_at("folder"), err, sizeof err) == VBI_ERR_IO && scratch_exists(scratch_at("folder")),
          "a folder is refused and kept: %s", err);
    rmdir(scratch_at("folder"));
}

static void dirs_and_paths(void)
{
    char err[VBI_ERRMSG_SIZE];
    CHECK(vbi_make_dirs(scratch_at("a/b/c"), err, sizeof err) == VBI_OK, "make a/b/c: %s", err);
    struct stat st;
    CHECK(stat(scratch_at("a/b/c"), &st) == 0 && S_ISDIR(st.st_mode), "a/b/c is a folder");
    CHECK(vbi_make_dirs(scratch_at("a/b/c"), err, sizeof err) == VBI_OK, "again: %s", err);
    CHECK(vbi_make_dirs(scratch_at("a/b/c/"), err, sizeof err) == VBI_OK, "with a trailing slash: %s", err);
    scratch_put(scratch_at("a/file"), "x");
    CHECK(vbi_make_dirs(scratch_at("a/file"), err, sizeof err) == VBI_ERR_IO, "a file is no folder");
    CHECK(vbi_make_dirs(scratch_at("a/file/sub"), err, sizeof err) == VBI_ERR_IO, "nor a folder below a file");
    CHECK(vbi_make_dirs("", err, sizeof err) == VBI_ERR_IO, "an empty path is refused");
    remove(scratch_at("a/file"));
    rmdir(scratch_at("a/b/c"));
    rmdir(scratch_at("a/b"));
    rmdir(scratch_at("a"));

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
    if (!scratch_make(base, "atomic_file")) return 2;
    commit_and_abandon();
    text_file();
    link_replaced();
    remove_output();
    dirs_and_paths();
    remove(scratch_at("out.csv"));
    remove(scratch_at("t.txt"));
    rmdir(scratch_dir());
    return test_report("test_atomic_file");
}
