/* Case files: every key parses, overrides win, messages name file, line and key. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_util.h"

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
}

static void paper_file_matches_defaults(void)
{
    vbi_case from_file, defaults;
    char err[VBI_ERRMSG_SIZE];
    vbi_case_defaults(&from_file);
    vbi_case_defaults(&defaults);
    CHECK(vbi_case_load(&from_file, "cases/paper.ini", err, sizeof err) == VBI_OK, "%s", err);
    CHECK(vbi_case_validate(&from_file, err, sizeof err) == VBI_OK, "%s", err);
    /* every key of cases/paper.ini equals the built-in default but the probes */
    const char *section, *name, *unit, *help;
    for (int i = 0; vbi_case_key_info(i, &section, &name, &unit, &help); i++) {
        char key[96], a[256], b[256];
        snprintf(key, sizeof key, "%s.%s", section, name);
        if (strcmp(key, "output.probes") == 0 || strcmp(key, "case.title") == 0) continue;
        vbi_case_get(&from_file, key, a, sizeof a);
        vbi_case_get(&defaults, key, b, sizeof b);
        CHECK(strcmp(a, b) == 0, "%s: file %s, default %s", key, a, b);
    }
    CHECK(from_file.output.n_probes == 2 && from_file.output.probes[1] == 0.75, "probes parsed");
}

static void values_and_overrides(void)
{
    char path[] = "/tmp/vbi_test_case_XXXXXX";
    int fd = mkstemp(path);
    close(fd);
    write_file(path, "[bridge]\nspan = 60 ; inline comment\nmodes=4\n[motion]\na = -2.5\n"
                     "t_end = auto\n[physics]\nconvective_term = off\n[solver]\nmethod = bdf\n");
    vbi_case c;
    char err[VBI_ERRMSG_SIZE];
    vbi_case_defaults(&c);
    CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_OK, "%s", err);
    CHECK(c.bridge.span == 60.0 && c.bridge.modes == 4, "bridge keys");
    CHECK(c.motion.a == -2.5 && isnan(c.motion.t_end), "motion keys");
    CHECK(!c.physics.convective_term && c.solver.method == VBI_METHOD_BDF, "enum and bool keys");
    CHECK(vbi_case_set(&c, "bridge.span = 75", err, sizeof err) == VBI_OK, "%s", err);
    CHECK(c.bridge.span == 75.0, "override wins");
    CHECK(vbi_case_set(&c, "bridge.mass=-3", err, sizeof err) == VBI_OK, "%s", err);
    CHECK(vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT && strstr(err, "--set") &&
              strstr(err, "bridge.mass"),
          "override named in message: %s", err);
    CHECK(vbi_case_check_key(&c, "bridge.mass", err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "bridge.mass"), "one key's range: %s", err);
    CHECK(vbi_case_check_key(&c, "bridge.span", err, sizeof err) == VBI_OK, "%s", err);
    CHECK(vbi_case_check_key(&c, "bridge.nothing", err, sizeof err) == VBI_ERR_INPUT, "unknown key");
    CHECK(vbi_case_set(&c, "bridge.mass=15300", err, sizeof err) == VBI_OK, "%s", err);
    CHECK(vbi_case_set(&c, "vehicle.cg_to_rear=4", err, sizeof err) == VBI_OK, "%s", err);
    CHECK(vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT && strstr(err, "cg_to_rear"),
          "cg_to_rear beyond the spacing: %s", err);

    write_file(path, "[bridge]\n  span = 61\n\tmodes = 5\n");
    vbi_case_defaults(&c);
    CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_OK && c.bridge.span == 61.0 &&
              c.bridge.modes == 5, "indented keys are keys, not continuations: %s", err);

    write_file(path, "[bridge]\nspan = 60\n\n[vehicle]\nbody_mass = -5\n");
    vbi_case_defaults(&c);
    CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_OK, "%s", err);
    char where[600];
    snprintf(where, sizeof where, "%s:5", path);
    CHECK(vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT && strstr(err, where) &&
              strstr(err, "vehicle.body_mass"),
          "file and line of a bad value: %s", err);

    write_file(path, "[bridge]\nspan = 60\n[vehicle]\nwheel_count = 4\n");
    vbi_case_defaults(&c);
    snprintf(where, sizeof where, "%s:4", path);
    CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_ERR_INPUT && strstr(err, where) &&
              strstr(err, "wheel_count"),
          "unknown key: %s", err);
    remove(path);
}

typedef struct extra_keys {
    int taken, line;
    char last[64];
} extra_keys;

static int take_sweep(void *user, const char *section, const char *key, const char *value,
                      int line, char *err, size_t errsz)
{
    extra_keys *ek = user;
    if (strcmp(section, "sweep") != 0) return 0;
    if (strcmp(value, "bad") == 0) { snprintf(err, errsz, "bad range"); return -1; }
    ek->taken++;
    ek->line = line;
    snprintf(ek->last, sizeof ek->last, "%s", key);
    return 1;
}

static void sections_for_other_readers(void)
{
    char path[] = "/tmp/vbi_test_extra_XXXXXX";
    int fd = mkstemp(path);
    close(fd);
    write_file(path, "[bridge]\nspan = 60\n[sweep]\nmotion.v0 = 5:50:0.5\nmotion.a = -8:8:1\n");
    vbi_case c;
    char err[VBI_ERRMSG_SIZE];
    extra_keys ek = {0};
    vbi_case_defaults(&c);
    CHECK(vbi_case_load_with(&c, path, take_sweep, &ek, err, sizeof err) == VBI_OK, "%s", err);
    CHECK(ek.taken == 2 && ek.line == 5 && strcmp(ek.last, "motion.a") == 0, "extra section keys");
    CHECK(c.bridge.span == 60.0, "case keys still read");
    vbi_case_defaults(&c);
    CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_ERR_INPUT && strstr(err, "[sweep]"),
          "without a reader the section is unknown: %s", err);
    write_file(path, "[sweep]\nmotion.v0 = bad\n");
    vbi_case_defaults(&c);
    char where[600];
    snprintf(where, sizeof where, "%s:2", path);
    CHECK(vbi_case_load_with(&c, path, take_sweep, &ek, err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, where) && strstr(err, "bad range"),
          "the reader's message with file and line: %s", err);
    remove(path);
}

static void default_end_times(void)
{
    vbi_case c;
    vbi_model m;
    const char *exit_sets[] = {"motion.v0=20", "motion.a=0", NULL};
    test_case(&c, exit_sets);
    test_model(&m, &c);
    CHECK_CLOSE(m.t_end, (100.0 + 3.624) / 20.0, 1e-15, "end when the rear axle leaves");
    CHECK(m.n_events == 2, "events: rear entry and front exit, got %d", m.n_events);
    const char *accel_sets[] = {"motion.v0=10", "motion.a=9", "motion.front_start=-20", NULL};
    test_case(&c, accel_sets);
    test_model(&m, &c);
    double d = 100.0 + 3.624 + 20.0;
    CHECK_CLOSE(m.t_end, (-10.0 + sqrt(100.0 + 2.0 * 9.0 * d)) / 9.0, 1e-14, "accelerating exit");
    CHECK(m.n_events == 3, "front entry, rear entry, front exit: got %d", m.n_events);
}

int main(void)
{
    paper_file_matches_defaults();
    values_and_overrides();
    default_end_times();
    sections_for_other_readers();
    return test_report("test_case_file");
}
