/* vbi_remove_tree and vbi_move_into_place (src/common/file_tree.c). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "common/file_tree.h"
#include "test_util.h"

static char dir[1024];

static const char *at(const char *rel)
{
    static char buf[8][1200];
    static int k;
    k = (k + 1) % 8;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir, rel);
    return buf[k];
}

static void put(const char *rel, const char *text)
{
    FILE *f = fopen(at(rel), "wb");
    if (f) { fputs(text, f); fclose(f); }
}

static bool exists(const char *rel)
{
    struct stat st;
    return lstat(at(rel), &st) == 0;
}

static const char *content(const char *rel)
{
    static char buf[64];
    buf[0] = '\0';
    FILE *f = fopen(at(rel), "rb");
    if (!f) return buf;
    buf[fread(buf, 1, sizeof buf - 1, f)] = '\0';
    fclose(f);
    return buf;
}

static void remove_tree(void)
{
    mkdir(at("t"), 0777);
    mkdir(at("t/a"), 0777);
    mkdir(at("t/a/b"), 0777);
    put("t/x", "1");
    put("t/a/b/y", "2");
    put("outside", "keep");
    mkdir(at("outside_dir"), 0777);
    put("outside_dir/z", "keep");
    CHECK(symlink(at("outside"), at("t/a/link")) == 0, "symlink: %s", strerror(errno));
    CHECK(symlink(at("outside_dir"), at("t/dirlink")) == 0, "symlink: %s", strerror(errno));
    vbi_remove_tree(at("t"));
    CHECK(!exists("t"), "the tree is gone");
    CHECK(strcmp(content("outside"), "keep") == 0 && strcmp(content("outside_dir/z"), "keep") == 0,
          "what links in it pointed to stays");
    put("single", "x");
    vbi_remove_tree(at("single"));
    CHECK(!exists("single"), "a plain file is removed too");
    vbi_remove_tree(at("never")); /* a missing path is nothing to do */
    CHECK(symlink(at("outside_dir"), at("toplink")) == 0, "symlink: %s", strerror(errno));
    vbi_remove_tree(at("toplink"));
    CHECK(!exists("toplink") && strcmp(content("outside_dir/z"), "keep") == 0,
          "a link given itself is removed as a name");
    vbi_remove_tree(at("outside_dir"));
    vbi_remove_tree(at("outside"));
}

static void move_into_place(void)
{
    char err[VBI_ERRMSG_SIZE];
    mkdir(at("build"), 0777);
    mkdir(at("final"), 0777);
    put("build/report.html", "new");
    put("final/report.html", "old");
    CHECK(vbi_move_into_place(at("build"), at("final"), "report.html", false, err, sizeof err) == VBI_OK,
          "move a file: %s", err);
    CHECK(strcmp(content("final/report.html"), "new") == 0 && !exists("build/report.html"),
          "the file replaced its namesake");

    /* a folder is merged file by file: namesakes replaced, the rest kept */
    mkdir(at("build/figures"), 0777);
    mkdir(at("final/figures"), 0777);
    put("build/figures/a.png", "new a");
    put("build/figures/b.png", "new b");
    put("final/figures/a.png", "old a");
    put("final/figures/mine.txt", "user's");
    CHECK(vbi_move_into_place(at("build"), at("final"), "figures", true, err, sizeof err) == VBI_OK,
          "merge a folder: %s", err);
    CHECK(strcmp(content("final/figures/a.png"), "new a") == 0 && strcmp(content("final/figures/b.png"), "new b") == 0,
          "moved files replace and join");
    CHECK(strcmp(content("final/figures/mine.txt"), "user's") == 0, "nothing else in the folder is deleted");
    /* into a folder that does not exist yet */
    mkdir(at("build/data"), 0777);
    put("build/data/d.csv", "t");
    CHECK(vbi_move_into_place(at("build"), at("final"), "data", true, err, sizeof err) == VBI_OK &&
              strcmp(content("final/data/d.csv"), "t") == 0, "a new folder is made: %s", err);
    CHECK(vbi_move_into_place(at("build"), at("final"), "absent", false, err, sizeof err) == VBI_ERR_IO,
          "moving what is not there fails");
    vbi_remove_tree(at("build"));
    vbi_remove_tree(at("final"));
}

int main(int argc, char **argv)
{
    snprintf(dir, sizeof dir, "%s/file_tree.XXXXXX", argc > 1 ? argv[1] : ".");
    if (!mkdtemp(dir)) { perror("mkdtemp"); return 2; }
    remove_tree();
    move_into_place();
    rmdir(dir);
    CHECK(access(dir, F_OK) != 0, "the scratch folder is empty at the end");
    return test_report("test_file_tree");
}
