/* Removing and merging output folders (common/file_tree.h), in a scratch folder. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "common/file_tree.h"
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

static void put(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) { fputs(text, f); fclose(f); }
}

static const char *content(const char *path)
{
    static char buf[64];
    buf[0] = '\0';
    FILE *f = fopen(path, "r");
    if (!f) return buf;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

/* A tree with files two levels down and a link to a folder outside it: all
 * of the tree goes, nothing behind the link. */
static void remove_tree(void)
{
    char err[VBI_ERRMSG_SIZE];
    CHECK(vbi_make_dirs(at("tree/a/b"), err, sizeof err) == VBI_OK, "%s", err);
    CHECK(vbi_make_dirs(at("outside"), err, sizeof err) == VBI_OK, "%s", err);
    put(at("tree/one"), "1");
    put(at("tree/a/two"), "2");
    put(at("tree/a/b/three"), "3");
    put(at("outside/keep"), "kept");
    CHECK(symlink(at("outside"), at("tree/a/link")) == 0, "symlink: %s", strerror(errno));
    vbi_remove_tree(at("tree"));
    CHECK(!exists(at("tree")), "the tree is gone");
    CHECK(strcmp(content(at("outside/keep")), "kept") == 0, "the folder behind the link is untouched");
    put(at("file"), "x");
    vbi_remove_tree(at("file"));
    CHECK(!exists(at("file")), "a plain file is removed too");
    vbi_remove_tree(at("never-was")); /* quiet */
    remove(at("outside/keep"));
    rmdir(at("outside"));
}

/* build/data merged into out/data: namesakes replaced, the rest kept. */
static void move_into_place(void)
{
    char err[VBI_ERRMSG_SIZE];
    CHECK(vbi_make_dirs(at("build/data"), err, sizeof err) == VBI_OK, "%s", err);
    CHECK(vbi_make_dirs(at("out/data"), err, sizeof err) == VBI_OK, "%s", err);
    put(at("build/data/new.csv"), "new");
    put(at("build/data/same.csv"), "ours");
    put(at("build/report.html"), "html");
    put(at("out/data/same.csv"), "theirs");
    put(at("out/data/mine.txt"), "mine");
    CHECK(vbi_move_into_place(at("build"), at("out"), "data", true, err, sizeof err) == VBI_OK, "%s", err);
    CHECK(vbi_move_into_place(at("build"), at("out"), "report.html", false, err, sizeof err) == VBI_OK, "%s", err);
    CHECK(strcmp(content(at("out/data/new.csv")), "new") == 0, "a new file is moved in");
    CHECK(strcmp(content(at("out/data/same.csv")), "ours") == 0, "a namesake is replaced");
    CHECK(strcmp(content(at("out/data/mine.txt")), "mine") == 0, "anything else stays");
    CHECK(strcmp(content(at("out/report.html")), "html") == 0, "a file is moved");
    CHECK(!exists(at("build/data/new.csv")) && !exists(at("build/report.html")), "nothing is left behind");
    CHECK(vbi_move_into_place(at("build"), at("out"), "report.html", false, err, sizeof err) == VBI_ERR_IO &&
              strstr(err, "report.html"),
          "a missing file fails, named: %s", err);
    vbi_remove_tree(at("build"));
    vbi_remove_tree(at("out"));
}

int main(int argc, char **argv)
{
    const char *base = argc > 1 ? argv[1] : ".";
    snprintf(dir, sizeof dir, "%s/file_tree.XXXXXX", base);
    if (!mkdtemp(dir)) { perror("mkdtemp"); return 2; }
    remove_tree();
    move_into_place();
    rmdir(dir);
    CHECK(!exists(dir), "the scratch folder is empty at the end");
    return test_report("test_file_tree");
}
