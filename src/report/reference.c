/* report.reference: reference histories of the mid-span deflection, read
 * from a CSV and compared with a run's samples.
 *
 *     # comment lines, shown with the comparison
 *     t,VBI-2D modal,VBI-2D FE
 *     0,0,0
 *     0.001,-1.05e-12,
 *
 * An empty field is no value. Every size is bounded before it is allocated
 * (rows grow in chunks up to REPORT_REFERENCE_MAX_ROWS), and every fault
 * names the file and line. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report/report_internal.h"
#include "common/decimal.h"
#include "vbi/io.h"

/* Longest line read, without its line break. */
#define MAX_LINE 4096
#define VBI_STR_(x) #x
#define VBI_STR(x) VBI_STR_(x)

/* REPORT_REFERENCE_MAX_ROWS rows of a few numbers each, with room for
 * comments: a larger file is no reference history. */
#define REFERENCE_MAX_BYTES (256.0 * 1024 * 1024)

typedef struct reader {
    FILE *f;
    const char *path;
    int line;
    char *err;
    size_t errsz;
} reader;

/* The next line without its line break into buf; 1, 0 at the end, -1 on a
 * line too long (message written). */
static int next_line(reader *rd, char *buf, size_t bufsz)
{
    long got = vbi_input_line(rd->f, buf, bufsz);
    if (got == 0) return 0;
    rd->line++;
    size_t n = (size_t)got;
    if (got < 0) {
        vbi_fail(rd->err, rd->errsz, got == VBI_LINE_ERROR ? VBI_ERR_IO : VBI_ERR_INPUT, "%s:%d: %s", rd->path,
                 rd->line, got == VBI_LINE_NUL ? "a NUL byte in the line (a text CSV)"
                           : got == VBI_LINE_ERROR ? "cannot read the line"
                                                   : "line longer than " VBI_STR(MAX_LINE) " characters");
        return -1;
    }
    if (rd->line == 1 && strncmp(buf, "\xEF\xBB\xBF", 3) == 0) memmove(buf, buf + 3, n - 2);
    buf[strcspn(buf, "\r\n")] = '\0';
    return 1;
}

/* Field text between p and the next comma (or end), blanks trimmed, into
 * out; returns where the next field starts, or NULL past the last. */
static const char *next_field(const char *p, char *out, size_t outsz, bool *fits)
{
    size_t n = strcspn(p, ",");
    const char *q = p, *e = p + n;
    while (q < e && (*q == ' ' || *q == '\t')) q++;
    while (e > q && (e[-1] == ' ' || e[-1] == '\t')) e--;
    *fits = (size_t)(e - q) < outsz;
    size_t k = *fits ? (size_t)(e - q) : outsz - 1;
    memcpy(out, q, k);
    out[k] = '\0';
    return p[n] == ',' ? p + n + 1 : NULL;
}

static bool blank(const char *s)
{
    return s[strspn(s, " \t")] == '\0';
}

static bool comment(const char *s)
{
    return s[strspn(s, " \t")] == '#';
}

/* Appends a comment line (without '#' and one blank) to r->comment. */
static vbi_status add_comment(vbi_reference *r, const char *line, size_t *cap, char *err, size_t errsz)
{
    const char *p = line + strspn(line, " \t") + 1;
    if (*p == ' ') p++;
    size_t len = r->comment ? strlen(r->comment) : 0, n = strlen(p);
    if (len + n + 2 > REPORT_REFERENCE_MAX_COMMENT) return VBI_OK; /* the rest is not shown */
    if (len + n + 2 > *cap) {
        size_t c = (len + n + 2) * 2;
        char *t = realloc(r->comment, c);
        if (!t) return vbi_fail(err, errsz, VBI_ERR_MEMORY, "out of memory");
        r->comment = t;
        *cap = c;
    }
    memcpy(r->comment + len, p, n);
    r->comment[len + n] = '\n';
    r->comment[len + n + 1] = '\0';
    return VBI_OK;
}

static vbi_status read_header(reader *rd, vbi_reference *r, const char *line)
{
    char field[REPORT_REFERENCE_LABEL_SIZE];
    bool fits;
    const char *p = next_field(line, field, sizeof field, &fits);
    /* not yet a reference file: nothing of it is quoted (it may be any file at all) */
    if (strcmp(field, "t") != 0)
        return vbi_fail(rd->err, rd->errsz, VBI_ERR_INPUT,
                        "%s:%d: not a reference file: the header must be t,<label 1>,<label 2>,... (the "
                        "first line that is not a '#' comment)", rd->path, rd->line);
    while (p) {
        if (r->n_columns == REPORT_REFERENCE_MAX_COLUMNS)
            return vbi_fail(rd->err, rd->errsz, VBI_ERR_INPUT, "%s:%d: more than %d reference columns", rd->path,
                            rd->line, REPORT_REFERENCE_MAX_COLUMNS);
        char *label = r->label[r->n_columns++];
        p = next_field(p, label, REPORT_REFERENCE_LABEL_SIZE, &fits);
        if (!fits)
            return vbi_fail(rd->err, rd->errsz, VBI_ERR_INPUT, "%s:%d: the label of column %d is longer than %d characters",
                            rd->path, rd->line, r->n_columns + 1, REPORT_REFERENCE_LABEL_SIZE - 1);
        if (!label[0])
            return vbi_fail(rd->err, rd->errsz, VBI_ERR_INPUT, "%s:%d: column %d has an empty label", rd->path,
                            rd->line, r->n_columns + 1);
    }
    if (r->n_columns == 0)
        return vbi_fail(rd->err, rd->errsz, VBI_ERR_INPUT,
                        "%s:%d: the header names no reference column: t,<label 1>,<label 2>,...", rd->path, rd->line);
    return VBI_OK;
}

/* Room for one more row: the arrays grow by doubling, never past the bound. */
static vbi_status grow(reader *rd, vbi_reference *r, long *cap)
{
    if (r->n_rows < *cap) return VBI_OK;
    if (r->n_rows == REPORT_REFERENCE_MAX_ROWS)
        return vbi_fail(rd->err, rd->errsz, VBI_ERR_INPUT, "%s:%d: more than %d rows", rd->path, rd->line,
                        REPORT_REFERENCE_MAX_ROWS);
    long c = *cap ? *cap * 2 : 1024;
    if (c > REPORT_REFERENCE_MAX_ROWS) c = REPORT_REFERENCE_MAX_ROWS;
    double *t = realloc(r->t, (size_t)c * sizeof *t);
    if (!t) return vbi_fail(rd->err, rd->errsz, VBI_ERR_MEMORY, "out of memory for %ld rows of %s", c, rd->path);
    r->t = t;
    for (int j = 0; j < r->n_columns; j++) {
        double *w = realloc(r->w[j], (size_t)c * sizeof *w);
        if (!w) return vbi_fail(rd->err, rd->errsz, VBI_ERR_MEMORY, "out of memory for %ld rows of %s", c, rd->path);
        r->w[j] = w;
    }
    *cap = c;
    return VBI_OK;
}

/* A finite number filling the whole field. */
static bool number(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = vbi_strtod_decimal(s, &end);
    return end != s && *end == '\0' && isfinite(*v) && errno != ERANGE;
}

static vbi_status read_row(reader *rd, vbi_reference *r, const char *line, long *cap)
{
    vbi_status st = grow(rd, r, cap);
    if (st) return st;
    char field[64];
    bool fits;
    const char *p = next_field(line, field, sizeof field, &fits);
    double t;
    char ex[VBI_EXCERPT_SIZE], label[VBI_EXCERPT_SIZE];
    if (!fits || !number(field, &t))
        return vbi_fail(rd->err, rd->errsz, VBI_ERR_INPUT, "%s:%d: t '%s%s' is not a number", rd->path, rd->line,
                        vbi_excerpt(field, sizeof field, ex, sizeof ex), fits ? "" : "...");
    if (r->n_rows > 0 && !(t > r->t[r->n_rows - 1]))
        return vbi_fail(rd->err, rd->errsz, VBI_ERR_INPUT, "%s:%d: t = %.17g does not follow the previous row's %.17g",
                        rd->path, rd->line, t, r->t[r->n_rows - 1]);
    int fields = 1;
    for (int j = 0; p; j++) {
        p = next_field(p, field, sizeof field, &fits);
        fields++;
        if (j >= r->n_columns) continue; /* counted for the message below */
        double v = NAN;
        if (field[0] && (!fits || !number(field, &v)))
            return vbi_fail(rd->err, rd->errsz, VBI_ERR_INPUT, "%s:%d: field %d (%s) '%s%s' is not a number",
                            rd->path, rd->line, j + 2, vbi_excerpt(r->label[j], sizeof r->label[j], label, sizeof label),
                            vbi_excerpt(field, sizeof field, ex, sizeof ex), fits ? "" : "...");
        r->w[j][r->n_rows] = v;
    }
    if (fields != r->n_columns + 1)
        return vbi_fail(rd->err, rd->errsz, VBI_ERR_INPUT, "%s:%d: %d fields; the header has %d", rd->path, rd->line,
                        fields, r->n_columns + 1);
    r->t[r->n_rows++] = t;
    return VBI_OK;
}

static vbi_status read_all(reader *rd, vbi_reference *r)
{
    char line[MAX_LINE + 2];
    size_t comment_cap = 0;
    long cap = 0;
    int header_line = 0, rc;
    vbi_status st = VBI_OK;
    while (!st && (rc = next_line(rd, line, sizeof line)) > 0) {
        if (blank(line)) continue;
        if (comment(line)) st = add_comment(r, line, &comment_cap, rd->err, rd->errsz);
        else if (!header_line) { header_line = rd->line; st = read_header(rd, r, line); }
        else st = read_row(rd, r, line, &cap);
    }
    if (st) return st;
    if (rc < 0) return VBI_ERR_INPUT;
    if (ferror(rd->f)) return vbi_fail(rd->err, rd->errsz, VBI_ERR_IO, "%s:%d: read error", rd->path, rd->line);
    if (!header_line)
        return vbi_fail(rd->err, rd->errsz, VBI_ERR_INPUT, "%s:%d: no header line t,<label 1>,<label 2>,...",
                        rd->path, rd->line > 0 ? rd->line : 1);
    if (r->n_rows == 0)
        return vbi_fail(rd->err, rd->errsz, VBI_ERR_INPUT, "%s:%d: no rows after the header", rd->path, rd->line);
    for (int j = 0; j < r->n_columns; j++) {
        long k = 0;
        while (k < r->n_rows && isnan(r->w[j][k])) k++;
        if (k == r->n_rows)
            return vbi_fail(rd->err, rd->errsz, VBI_ERR_INPUT, "%s:%d: column %d (%s) has no values", rd->path,
                            header_line, j + 2, r->label[j]);
    }
    return VBI_OK;
}

vbi_status report_reference_read(const char *path, vbi_reference **out, char *err, size_t errsz)
{
    *out = NULL;
    FILE *f;
    vbi_status opened = vbi_input_open(path, "report.reference file", REFERENCE_MAX_BYTES, &f, err, errsz);
    if (opened) return opened;
    vbi_reference *r = calloc(1, sizeof *r);
    if (!r) { fclose(f); return vbi_fail(err, errsz, VBI_ERR_MEMORY, "out of memory"); }
    snprintf(r->path, sizeof r->path, "%s", path);
    reader rd = {f, path, 0, err, errsz};
    vbi_status st = read_all(&rd, r);
    fclose(f);
    if (st) { report_reference_free(r); return st; }
    *out = r;
    return VBI_OK;
}

void report_reference_free(vbi_reference *r)
{
    if (!r) return;
    free(r->t);
    for (int j = 0; j < REPORT_REFERENCE_MAX_COLUMNS; j++) free(r->w[j]);
    free(r->comment);
    free(r);
}

/* ---- comparison ---------------------------------------------------------- */

bool report_reference_ours(const vbi_study_run *run, double t, long *i, double *w)
{
    if (run->n < 1 || !(t >= run->t[0] && t <= run->t[run->n - 1])) return false;
    if (*i < 0 || *i >= run->n || run->t[*i] > t) *i = 0;
    while (*i + 1 < run->n - 1 && run->t[*i + 1] < t) ++*i;
    long a = *i, b = a + 1 < run->n ? a + 1 : a;
    double span = run->t[b] - run->t[a], f = span > 0 ? (t - run->t[a]) / span : 0;
    *w = run->w_mid[a] + f * (run->w_mid[b] - run->w_mid[a]);
    return true;
}

void report_reference_compare(const vbi_study_run *run, const vbi_reference *ref, int column, report_gap *g)
{
    *g = (report_gap){.t_from = NAN, .t_to = NAN, .peak_ours = run->result.w_mid_max, .peak_ref = -INFINITY,
                      .peak_diff = NAN, .max_gap = NAN};
    const double *w = ref->w[column];
    for (long k = 0; k < ref->n_rows; k++)
        if (!isnan(w[k])) g->peak_ref = fmax(g->peak_ref, w[k]);
    if (g->peak_ref > 0) g->peak_diff = (g->peak_ours - g->peak_ref) / g->peak_ref;
    double max_diff = 0, max_ref = 0;
    long i = 0;
    for (long k = 0; k < ref->n_rows; k++) {
        double t = ref->t[k], ours;
        if (isnan(w[k]) || !report_reference_ours(run, t, &i, &ours)) continue;
        if (g->points == 0) g->t_from = t;
        g->t_to = t;
        g->points++;
        max_diff = fmax(max_diff, fabs(ours - w[k]));
        max_ref = fmax(max_ref, fabs(w[k]));
    }
    if (g->points > 0 && max_ref > 0) g->max_gap = max_diff / max_ref;
}

vbi_status report_reference_csv_write(const vbi_study *s, const char *path, char *err, size_t errsz)
{
    vbi_atomic_file af;
    vbi_status st = report_csv_begin(&af, s, path,
                                     ",reference,peak_ours_mm,peak_reference_mm,peak_difference_pct,"
                                     "points,t_from_s,t_to_s,max_gap_pct_of_max_abs_reference\n",
                                     err, errsz);
    if (st) return st;
    FILE *f = af.f;
    for (int i = 0; i < s->n_runs; i++)
        for (int j = 0; j < s->reference->n_columns; j++) {
            report_gap g;
            report_reference_compare(&s->runs[i], s->reference, j, &g);
            report_csv_field(f, s->varies ? s->runs[i].value : s->id);
            fputc(',', f);
            report_csv_field(f, s->reference->label[j]);
            fprintf(f, ",%.9g,%.9g,%.6g,%ld,%.6f,%.6f,%.6g\n", 1e3 * g.peak_ours, 1e3 * g.peak_ref,
                    100 * g.peak_diff, g.points, g.t_from, g.t_to, 100 * g.max_gap);
        }
    if (ferror(f)) { vbi_atomic_abandon(&af); return vbi_fail(err, errsz, VBI_ERR_IO, "%s: write failed", path); }
    return vbi_atomic_commit(&af, err, errsz);
}
