/* vbi_input_open, vbi_text_open and vbi_input_line (src/common/input_file.c). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "test_util.h"
#include "vbi/io.h"

static char dir[1024];

static const char *at(const char *rel)
{
    static char buf[8][1200];
    static int k;
    k = (k + 1) % 8;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir, rel);
    return buf[k];
}

static void put(const char *rel, const char *bytes, size_t n)
{
    FILE *f = fopen(at(rel), "wb");
    if (f) { fwrite(bytes, 1, n, f); fclose(f); }
}

static void opening(void)
{
    char err[VBI_ERRMSG_SIZE];
    FILE *f = NULL;
    put("ok.ini", "[case]\n", 7);
    CHECK(vbi_input_open(at("ok.ini"), "case file", 0, &f, err, sizeof err) == VBI_OK && f, "a file: %s", err);
    if (f) fclose(f);
    CHECK(vbi_input_open(at("ok.ini"), "case file", 7, &f, err, sizeof err) == VBI_OK, "7 bytes within 7: %s", err);
    if (f) fclose(f);
    f = NULL;
    CHECK(vbi_input_open(at("ok.ini"), "case file", 6, &f, err, sizeof err) == VBI_ERR_INPUT && !f &&
              strstr(err, "case file") && strstr(err, "6"),
          "7 bytes over 6 refused, naming what and the bound: %s", err);
    mkdir(at("folder"), 0777);
    CHECK(vbi_input_open(at("folder"), "case file", 0, &f, err, sizeof err) == VBI_ERR_INPUT && strstr(err, "folder"),
          "a folder is refused: %s", err);
    CHECK(mkfifo(at("fifo"), 0666) == 0, "mkfifo: %s", strerror(errno));
    CHECK(vbi_input_open(at("fifo"), "road file", 0, &f, err, sizeof err) == VBI_ERR_INPUT && strstr(err, "FIFO"),
          "a FIFO is refused, not waited on: %s", err);
    CHECK(vbi_input_open(at("missing"), "case file", 0, &f, err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, at("missing")),
          "a missing file names its path: %s", err);
    remove(at("fifo"));
    rmdir(at("folder"));
    remove(at("ok.ini"));
}

static void lines(void)
{
    char err[VBI_ERRMSG_SIZE];
    static const char text[] = "one\n\ntoo long a line\nx\0y\nlast";
    put("lines.txt", text, sizeof text - 1);
    FILE *f = NULL;
    CHECK(vbi_input_open(at("lines.txt"), "file", 0, &f, err, sizeof err) == VBI_OK, "%s", err);
    if (!f) return;
    char buf[8];
    CHECK(vbi_input_line(f, buf, sizeof buf) == 4 && strcmp(buf, "one\n") == 0, "line 1 with its newline");
    CHECK(vbi_input_line(f, buf, sizeof buf) == 1 && strcmp(buf, "\n") == 0, "an empty line is 1, not the end");
    CHECK(vbi_input_line(f, buf, sizeof buf) == VBI_LINE_TOO_LONG, "16 bytes do not fit in 8");
    CHECK(vbi_input_line(f, buf, sizeof buf) == VBI_LINE_NUL, "a NUL byte is refused");
    CHECK(vbi_input_line(f, buf, sizeof buf) == 4 && strcmp(buf, "last") == 0,
          "a last line without a newline, after the long line and the NUL one were consumed whole");
    CHECK(vbi_input_line(f, buf, sizeof buf) == 0, "then the end");
    fclose(f);

    /* vbi_text_open: a NUL anywhere is refused with path:line */
    CHECK(vbi_text_open(at("lines.txt"), "file", 0, &f, err, sizeof err) == VBI_ERR_INPUT, "text with a NUL");
    char want[1200];
    snprintf(want, sizeof want, "%s:4:", at("lines.txt"));
    CHECK(strstr(err, want) != NULL, "the message names line 4: %s", err);
    put("clean.txt", "a\nb\n", 4);
    f = NULL;
    CHECK(vbi_text_open(at("clean.txt"), "file", 0, &f, err, sizeof err) == VBI_OK && f, "clean text: %s", err);
    CHECK(f && vbi_input_line(f, buf, sizeof buf) == 2 && strcmp(buf, "a\n") == 0, "rewound to the start");
    if (f) fclose(f);
    remove(at("lines.txt"));
    remove(at("clean.txt"));
}

int main(int argc, char **argv)
{
    snprintf(dir, sizeof dir, "%s/input_file.XXXXXX", argc > 1 ? argv[1] : ".");
    if (!mkdtemp(dir)) { perror("mkdtemp"); return 2; }
    opening();
    lines();
    rmdir(dir);
    return test_report("test_input_file");
}
