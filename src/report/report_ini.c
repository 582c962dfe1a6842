/* What a case folder says of its report: report.ini holds the report's own
 * title and citation, so a folder of the paper's figures says whose figures
 * they are and any other folder carries no one else's (it is not a case:
 * list_folder skips it); and the studies are listed in their titles' order. */
#include <ctype.h>
#include <errno.h>
#include <ini.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "report/report_internal.h"

typedef struct ini_state {
    report_meta *m;
    const char *path;
    FILE *file;
    int line;
    bool failed, too_long;
    char *err;
    size_t errsz;
} ini_state;

/* fgets counting lines, so a message can name the line. */
static char *reader(char *buf, int size, void *stream)
{
    ini_state *s = stream;
    if (s->failed || s->too_long) return NULL;
    char *r = fgets(buf, size, s->file);
    if (!r) return NULL;
    s->line++;
    size_t n = strlen(buf);
    if (n == (size_t)size - 1 && buf[n - 1] != '\n' && !feof(s->file)) { s->too_long = true; return NULL; }
    return r;
}

static int on_entry(void *user, const char *section, const char *name, const char *value)
{
    ini_state *s = user;
    char *field = NULL;
    size_t size = 0;
    if (strcmp(section, "report") == 0 && strcmp(name, "title") == 0) {
        field = s->m->title;
        size = sizeof s->m->title;
    } else if (strcmp(section, "report") == 0 && strcmp(name, "citation") == 0) {
        field = s->m->citation;
        size = sizeof s->m->citation;
    }
    if (!field) {
        vbi_fail(s->err, s->errsz, VBI_ERR_INPUT, "%s:%d: unknown key '%s.%s'; report.ini takes report.title and "
                 "report.citation", s->path, s->line, section, name);
        s->failed = true;
        return 0;
    }
    if (strlen(value) >= size) {
        vbi_fail(s->err, s->errsz, VBI_ERR_INPUT, "%s:%d: %s.%s is longer than %zu bytes", s->path, s->line,
                 section, name, size - 1);
        s->failed = true;
        return 0;
    }
    snprintf(field, size, "%s", value);
    return 1;
}

vbi_status report_meta_read(const char *input, report_meta *m, char *err, size_t errsz)
{
    memset(m, 0, sizeof *m);
    struct stat sb;
    if (stat(input, &sb) != 0 || !S_ISDIR(sb.st_mode)) return VBI_OK;
    char path[VBI_PATH_SIZE + 16];
    vbi_status st = vbi_join_path(path, sizeof path, input, REPORT_INI, err, errsz);
    if (st) return st;
    if (stat(path, &sb) != 0) return VBI_OK; /* no report.ini: the report names no title or citation of its own */
    if (!S_ISREG(sb.st_mode)) return vbi_fail(err, errsz, VBI_ERR_INPUT, "%s: not a regular file", path);
    FILE *f = fopen(path, "r");
    if (!f) return vbi_fail(err, errsz, VBI_ERR_INPUT, "cannot open %s: %s", path, strerror(errno));
    ini_state s = {.m = m, .path = path, .file = f, .err = err, .errsz = errsz};
    int rc = ini_parse_stream(reader, &s, on_entry, &s);
    fclose(f);
    if (s.failed) return VBI_ERR_INPUT;
    if (s.too_long)
        return vbi_fail(err, errsz, VBI_ERR_INPUT, "%s:%d: line longer than %d characters", path, s.line,
                        INI_MAX_LINE - 2);
    if (rc != 0)
        return vbi_fail(err, errsz, VBI_ERR_INPUT, "%s:%d: syntax error: expected '[report]' or 'key = value'", path,
                        rc > 0 ? rc : s.line);
    return VBI_OK;
}

/* The title a study is listed by: its [study] title, else the case's. */
static const char *listed_title(const vbi_study *s)
{
    return s->base.study.title[0] ? s->base.study.title : s->base.title;
}

/* strcmp, but a run of digits compares by its number: "2" before "10". */
static int natural_cmp(const char *a, const char *b)
{
    while (*a && *b) {
        if (isdigit((unsigned char)*a) && isdigit((unsigned char)*b)) {
            while (*a == '0') a++;
            while (*b == '0') b++;
            size_t na = strspn(a, "0123456789"), nb = strspn(b, "0123456789");
            if (na != nb) return na < nb ? -1 : 1;
            int c = strncmp(a, b, na);
            if (c) return c;
            a += na;
            b += nb;
            continue;
        }
        if (*a != *b) return (unsigned char)*a < (unsigned char)*b ? -1 : 1;
        a++;
        b++;
    }
    return *a ? 1 : *b ? -1 : 0;
}

int report_by_title(const void *a, const void *b)
{
    const vbi_study *x = a, *y = b;
    int c = natural_cmp(listed_title(x), listed_title(y));
    return c ? c : strcmp(x->path, y->path);
}
