/* Case files: every key parses, overrides win, messages name file, line and key. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "case/case_keys.h"
#include "test_util.h"

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
}

/* Index of a key in vbi_case_key_info's order (and key_line's). */
static int case_key_index(const char *section, const char *name)
{
    const char *s, *n, *unit, *help;
    for (int i = 0; vbi_case_key_info(i, &s, &n, &unit, &help); i++)
        if (strcmp(s, section) == 0 && strcmp(n, name) == 0) return i;
    return -1;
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

/* A temp file holding text; its path in path (a mkstemp template). */
static void temp_file(char *path, const char *text)
{
    int fd = mkstemp(path);
    close(fd);
    write_file(path, text);
}

static bool get_is(const vbi_case *c, const char *key, const char *want)
{
    char v[256];
    return vbi_case_get(c, key, v, sizeof v) == VBI_OK && strcmp(v, want) == 0;
}

static void new_key_defaults(void)
{
    vbi_case c;
    vbi_case_defaults(&c);
    const vbi_vehicle *v = &c.vehicle;
    CHECK(v->model == VBI_VEHICLE_HALF_CAR && v->direction == 1 && v->convoy == 1 &&
              v->convoy_spacing == 30.0, "vehicle model, direction and convoy defaults");
    CHECK(isnan(v->axle_mass) && isnan(v->suspension_stiffness) &&
              isnan(v->suspension_damping) && isnan(v->tyre_stiffness) && isnan(v->tyre_damping),
          "one-wheel keys default to auto");
    const vbi_road_settings *r = &c.road;
    CHECK(r->profile == VBI_ROAD_SMOOTH && r->iso_class == 2 && isnan(r->gd_n0) &&
              r->n_min == 0.011 && r->n_max == 2.83 && r->dn == 0.002 && isnan(r->dx) &&
              r->seed == 1 && r->file[0] == '\0' && r->start == 0.0 && isnan(r->length) &&
              r->dz == 0.01 && r->amplitude == 0.005 && r->wavelength == 10.0,
          "road defaults");
    CHECK(c.n_named == 0 && c.view_name[0] == '\0', "no named vehicles");
    CHECK(get_is(&c, "vehicle.model", "half_car") && get_is(&c, "vehicle.direction", "+x") &&
              get_is(&c, "vehicle.axle_mass", "auto") && get_is(&c, "road.class", "C") &&
              get_is(&c, "road.profile", "smooth") && get_is(&c, "road.length", "auto"),
          "new keys as text");
    char err[VBI_ERRMSG_SIZE];
    CHECK(vbi_case_validate(&c, err, sizeof err) == VBI_OK, "defaults validate: %s", err);
    CHECK(vbi_case_vehicle_count(&c) == 1, "one vehicle without named sections");
    vbi_case *view = malloc(sizeof *view);
    CHECK(vbi_case_set(&c, "vehicle.body_mass=1000", err, sizeof err) == VBI_OK, "%s", err);
    vbi_case_vehicle_view(&c, 0, view);
    CHECK(view->vehicle.body_mass == 1000.0 && view->view_name[0] == '\0' &&
              view->key_from_override[case_key_index("vehicle", "body_mass")],
          "the view of a case without named sections is the case");
    free(view);
}

static void new_key_values(void)
{
    vbi_case c;
    char err[VBI_ERRMSG_SIZE];
    const char *sets[] = {"vehicle.model = sprung_mass", "vehicle.direction=-x",
                          "vehicle.convoy=3", "vehicle.tyre_stiffness=2e6", "road.profile=iso8608",
                          "road.class=E", "road.gd_n0=auto", "road.seed=42", "road.dx=0.1",
                          "road.dz=-0.02", "road.file=rel/road.csv"};
    vbi_case_defaults(&c);
    for (size_t i = 0; i < sizeof sets / sizeof sets[0]; i++)
        CHECK(vbi_case_set(&c, sets[i], err, sizeof err) == VBI_OK, "%s: %s", sets[i], err);
    CHECK(c.vehicle.model == VBI_VEHICLE_SPRUNG_MASS && c.vehicle.direction == -1 &&
              c.vehicle.convoy == 3 && c.vehicle.tyre_stiffness == 2e6, "vehicle keys set");
    CHECK(c.road.profile == VBI_ROAD_ISO8608 && c.road.iso_class == 4 && isnan(c.road.gd_n0) &&
              c.road.seed == 42 && c.road.dx == 0.1 && c.road.dz == -0.02 &&
              strcmp(c.road.file, "rel/road.csv") == 0, "road keys set; --set keeps a path as given");
    CHECK(get_is(&c, "vehicle.direction", "-x") && get_is(&c, "road.class", "E"), "as text");
    CHECK(vbi_case_set(&c, "vehicle.direction=x", err, sizeof err) == VBI_OK &&
              c.vehicle.direction == 1, "'x' is +x");
    CHECK(vbi_case_validate(&c, err, sizeof err) == VBI_OK, "%s", err);
    /* a one-wheel model ignores the half car's relations */
    CHECK(vbi_case_set(&c, "vehicle.cg_to_rear=9", err, sizeof err) == VBI_OK &&
              vbi_case_set(&c, "vehicle.convoy_spacing=1", err, sizeof err) == VBI_OK &&
              vbi_case_validate(&c, err, sizeof err) == VBI_OK, "half-car keys ignored: %s", err);
    CHECK(vbi_case_set(&c, "vehicle.model=half_car", err, sizeof err) == VBI_OK &&
              vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "vehicle.cg_to_rear"), "...but not by the half car: %s", err);
    CHECK(vbi_case_set(&c, "vehicle.cg_to_rear=auto", err, sizeof err) == VBI_OK &&
              vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "vehicle.convoy_spacing = 1: must exceed the axle spacing 3.624 m"),
          "convoy spacing: %s", err);

    const char *bad[][2] = {
        {"vehicle.model=bicycle", "half_car | quarter_car | sprung_mass | moving_force"},
        {"vehicle.direction=up", "+x (or x) or -x"},
        {"road.class=Z", "one of A | B"},
        {"road.seed=1.5", "integer"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        CHECK(vbi_case_set(&c, bad[i][0], err, sizeof err) == VBI_ERR_INPUT &&
                  strstr(err, bad[i][1]), "%s: %s", bad[i][0], err);
    const char *invalid[][3] = {
        {"vehicle.convoy=17", NULL, "vehicle.convoy = 17: must be >= 1 and <= 16"},
        {"vehicle.axle_mass=0", NULL, "vehicle.axle_mass = 0: must be > 0 kg"},
        {"vehicle.tyre_damping=-1", NULL, "vehicle.tyre_damping"},
        {"road.n_max=0.01", NULL, "road.n_max = 0.01: must be > road.n_min"},
        {"road.dn=3", NULL, "road.dn = 3: must be < road.n_max - road.n_min"},
        {"road.profile=file", NULL, "road.file: required by road.profile = file"},
        {"road.profile=iso8608", "road.dx=0.2", "road.dx = 0.2: must be < 1/(2 road.n_max)"},
        {"road.profile=iso8608", "road.dn=1e-7", "road.dn = 1e-07: gives"},
        {"road.seed=-1", NULL, "road.seed = -1: must be >= 0"},
        {"road.wavelength=0", NULL, "road.wavelength"},
    };
    for (size_t i = 0; i < sizeof invalid / sizeof invalid[0]; i++) {
        vbi_case_defaults(&c);
        CHECK(vbi_case_set(&c, invalid[i][0], err, sizeof err) == VBI_OK, "%s", err);
        if (invalid[i][1])
            CHECK(vbi_case_set(&c, invalid[i][1], err, sizeof err) == VBI_OK, "%s", err);
        CHECK(vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT &&
                  strstr(err, invalid[i][2]), "%s: %s", invalid[i][0], err);
    }
    /* a table in travel order: positions descend for -x */
    const char *reverse[] = {"vehicle.direction=-x", "motion.profile=position_speed",
                             "motion.points=100:20, 50:10"};
    vbi_case_defaults(&c);
    for (int i = 0; i < 3; i++) CHECK(vbi_case_set(&c, reverse[i], err, sizeof err) == VBI_OK, "%s", err);
    CHECK(vbi_case_validate(&c, err, sizeof err) == VBI_OK, "descending for -x: %s", err);
    CHECK(vbi_case_set(&c, "vehicle.direction=+x", err, sizeof err) == VBI_OK &&
              vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT && strstr(err, "increase"),
          "ascending for +x: %s", err);
    CHECK(vbi_case_set(&c, "vehicle.direction=-x", err, sizeof err) == VBI_OK &&
              vbi_case_set(&c, "motion.points=50:20, 100:10", err, sizeof err) == VBI_OK &&
              vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT && strstr(err, "decrease"),
          "ascending fails for -x: %s", err);
}

static void road_file_path(void)
{
    char dir[] = "/tmp/vbi_test_road_XXXXXX";
    CHECK(mkdtemp(dir) != NULL, "temp folder");
    char path[600], want[700], err[VBI_ERRMSG_SIZE];
    snprintf(path, sizeof path, "%s/x.ini", dir);
    write_file(path, "[road]\nprofile = file\nfile = roads/r.csv\n");
    vbi_case c;
    vbi_case_defaults(&c);
    CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_OK, "%s", err);
    snprintf(want, sizeof want, "%s/roads/r.csv", dir);
    CHECK(strcmp(c.road.file, want) == 0 && c.road.profile == VBI_ROAD_FILE,
          "relative to the case file's folder: %s", c.road.file);
    CHECK(vbi_case_validate(&c, err, sizeof err) == VBI_OK, "%s", err);
    write_file(path, "[road]\nfile = /data/r.csv\n");
    vbi_case_defaults(&c);
    CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_OK &&
              strcmp(c.road.file, "/data/r.csv") == 0, "absolute kept: %s", c.road.file);
    write_file(path, "[road]\nprofile = file\n");
    vbi_case_defaults(&c);
    char where[700];
    snprintf(where, sizeof where, "%s:2: road.file: required by road.profile = file", path);
    CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_OK &&
              vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT && strstr(err, where),
          "the profile's line: %s", err);
    remove(path);
    remove(dir);
}

static void named_vehicles(void)
{
    char path[] = "/tmp/vbi_test_named_XXXXXX";
    temp_file(path, "[vehicle.b]\n"            /* 1: before [vehicle]: order does not matter */
                    "v0 = 15\n"
                    "body_mass = 20000\n"
                    "[vehicle]\n"              /* 4 */
                    "body_mass = 40000\n"
                    "axle_spacing = 4\n"
                    "[vehicle.a]\n"            /* 7 */
                    "model = quarter_car\n"
                    "front_start = -30\n"
                    "[motion]\n"               /* 10 */
                    "v0 = 25\n"
                    "[vehicle.empty-1]\n");    /* 12: all inherited */
    vbi_case c;
    char err[VBI_ERRMSG_SIZE], buf[700], want[700];
    vbi_case_defaults(&c);
    CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_OK, "%s", err);
    CHECK(c.n_named == 3 && vbi_case_vehicle_count(&c) == 3 && strcmp(c.named[0].name, "b") == 0 &&
              strcmp(c.named[1].name, "a") == 0 && strcmp(c.named[2].name, "empty-1") == 0,
          "named sections in file order: %d", c.n_named);
    CHECK(c.vehicle.body_mass == 40000.0 && c.motion.v0 == 25.0, "the template keeps its own");
    CHECK(vbi_case_validate(&c, err, sizeof err) == VBI_OK, "%s", err);

    vbi_case *view = malloc(sizeof *view);
    vbi_case_vehicle_view(&c, 0, view);
    CHECK(strcmp(view->view_name, "b") == 0 && view->n_named == 0 &&
              vbi_case_vehicle_count(view) == 1, "view of b");
    CHECK(view->vehicle.body_mass == 20000.0 && view->motion.v0 == 15.0, "b's own keys");
    CHECK(view->vehicle.axle_spacing == 4.0 && view->vehicle.model == VBI_VEHICLE_HALF_CAR &&
              view->motion.front_start == 0.0, "b inherits from a later [vehicle]");
    snprintf(want, sizeof want, "%s:3", path);
    CHECK(strcmp(vbi_case_key_origin(view, "vehicle.body_mass", buf, sizeof buf), want) == 0,
          "a view's key lines are its section's: %s", buf);
    vbi_case_vehicle_view(&c, 1, view);
    CHECK(strcmp(view->view_name, "a") == 0 && view->vehicle.model == VBI_VEHICLE_QUARTER_CAR &&
              view->motion.front_start == -30.0 && view->vehicle.body_mass == 40000.0 &&
              view->motion.v0 == 25.0, "view of a: own and inherited");
    vbi_case_vehicle_view(&c, 2, view);
    CHECK(view->vehicle.body_mass == 40000.0 && view->motion.v0 == 25.0 &&
              view->vehicle.axle_spacing == 4.0, "an empty section inherits everything");

    CHECK(strcmp(vbi_case_key_origin(&c, "vehicle.b.body_mass", buf, sizeof buf), want) == 0,
          "origin of a named key: %s", buf);
    snprintf(want, sizeof want, "%s:6", path);
    CHECK(strcmp(vbi_case_key_origin(&c, "vehicle.b.axle_spacing", buf, sizeof buf), want) == 0,
          "an inherited key's origin is [vehicle]'s: %s", buf);
    snprintf(want, sizeof want, "%s:11", path);
    CHECK(strcmp(vbi_case_key_origin(&c, "vehicle.a.v0", buf, sizeof buf), want) == 0,
          "and [motion]'s: %s", buf);
    CHECK(get_is(&c, "vehicle.b.v0", "15") && get_is(&c, "vehicle.a.v0", "25") &&
              get_is(&c, "vehicle.a.model", "quarter_car") &&
              get_is(&c, "vehicle.b.body_mass", "20000") && get_is(&c, "motion.v0", "25"),
          "vbi_case_get of named keys");
    CHECK(vbi_case_get(&c, "vehicle.zz.v0", buf, sizeof buf) == VBI_ERR_INPUT && strstr(buf, "zz") &&
              strstr(buf, "b, a, empty-1"), "get of an unknown vehicle: %s", buf);
    CHECK(vbi_case_get(&c, "vehicle.a.t_end", buf, sizeof buf) == VBI_ERR_INPUT &&
              strstr(buf, "one for the whole run"), "%s", buf);

    /* --set on a named key */
    CHECK(vbi_case_set(&c, "vehicle.a.v0 = 12", err, sizeof err) == VBI_OK, "%s", err);
    CHECK(get_is(&c, "vehicle.a.v0", "12") && get_is(&c, "vehicle.b.v0", "15") &&
              get_is(&c, "motion.v0", "25"), "--set on a named key changes only it");
    CHECK(strcmp(vbi_case_key_origin(&c, "vehicle.a.v0", buf, sizeof buf), "--set") == 0, "%s", buf);
    vbi_case_vehicle_view(&c, 1, view);
    CHECK(view->motion.v0 == 12.0 && view->key_from_override[case_key_index("motion", "v0")],
          "the view takes the override");
    CHECK(vbi_case_set(&c, "vehicle.ghost.v0=fast", err, sizeof err) == VBI_ERR_INPUT &&
              c.n_named == 3, "a bad value adds no vehicle: %s", err);
    CHECK(vbi_case_set(&c, "vehicle.ghost.v0=1", err, sizeof err) == VBI_OK && c.n_named == 4 &&
              strcmp(c.named[3].name, "ghost") == 0, "--set adds a vehicle: %s", err);
    vbi_case_vehicle_view(&c, 3, view);
    CHECK(view->motion.v0 == 1.0 && view->vehicle.body_mass == 40000.0, "which inherits the rest");
    CHECK(get_is(&c, "vehicle.ghost.v0", "1"), "and is a vehicle like the others");
    CHECK(vbi_case_set(&c, "vehicle.a.t_end=3", err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "one for the whole run"), "%s", err);
    CHECK(vbi_case_set(&c, "vehicle.a.wheels=3", err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "unknown key 'wheels'"), "%s", err);
    CHECK(vbi_case_set(&c, "vehicle.a b.v0=3", err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "no vehicle name"), "%s", err);
    CHECK(vbi_case_set(&c, "vehicle.a.v0=fast", err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "vehicle.a.v0 = 'fast'"), "malformed named value: %s", err);
    CHECK(vbi_case_set(&c, "vehicle.b.body_mass=-1", err, sizeof err) == VBI_OK, "%s", err);
    CHECK(vbi_case_check_key(&c, "vehicle.b.body_mass", err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "--set: vehicle.b.body_mass = -1: must be > 0 kg"), "%s", err);
    CHECK(vbi_case_check_key(&c, "vehicle.a.body_mass", err, sizeof err) == VBI_OK, "%s", err);
    CHECK(vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "--set: vehicle.b.body_mass = -1"), "named value validated: %s", err);

    /* a bad value in a named section: its own line; a relation with inherited keys */
    write_file(path, "[vehicle]\naxle_spacing = 3\n[vehicle.truck]\nv0 = 10\nbody_mass = -1\n");
    vbi_case_defaults(&c);
    snprintf(want, sizeof want, "%s:5: vehicle.truck.body_mass = -1: must be > 0 kg", path);
    CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_OK &&
              vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT && strstr(err, want),
          "named line: %s", err);
    write_file(path, "[vehicle]\ncg_to_rear = 3.7\n[vehicle.truck]\naxle_spacing = 3\n"
                     "[vehicle.car]\nconvoy = 9\nconvoy_spacing = 2\n");
    vbi_case_defaults(&c);
    snprintf(want, sizeof want,
             "%s:2: vehicle.truck.cg_to_rear = 3.7: must lie in [0, vehicle.truck.axle_spacing]",
             path);
    CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_OK &&
              vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT && strstr(err, want),
          "relation in a view: %s", err);
    CHECK(vbi_case_set(&c, "vehicle.truck.axle_spacing=4", err, sizeof err) == VBI_OK &&
              vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "vehicle.car.cg_to_rear"), "the other vehicle too: %s", err);
    CHECK(vbi_case_set(&c, "vehicle.cg_to_rear=auto", err, sizeof err) == VBI_OK &&
              vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "vehicle.car.convoy_spacing = 2: must exceed the axle spacing"),
          "%s", err);
    CHECK(vbi_case_set(&c, "vehicle.car.convoy_spacing=20", err, sizeof err) == VBI_OK &&
              vbi_case_set(&c, "vehicle.truck.convoy=8", err, sizeof err) == VBI_OK &&
              vbi_case_validate(&c, err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "vehicle.car.convoy = 9: brings the run's vehicles to 17"),
          "at most 16 vehicles in a run: %s", err);
    /* with named vehicles the template's own relations are not checked */
    write_file(path, "[motion]\nv0 = 0\n[vehicle.x]\nv0 = 10\n");
    vbi_case_defaults(&c);
    CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_OK &&
              vbi_case_validate(&c, err, sizeof err) == VBI_OK, "template: %s", err);
    free(view);
    remove(path);
}

static void named_vehicle_errors(void)
{
    char path[] = "/tmp/vbi_test_named_bad_XXXXXX";
    temp_file(path, "");
    const char *cases[][3] = {
        {"[vehicle.a]\nv0 = 1\n[vehicle.a]\n", "3", "[vehicle.a] appears twice (first on line 1)"},
        {"[bridge]\n[vehicle.a.b]\n", "2", "a vehicle name is 1 to 31"},
        {"[vehicle.]\n", "1", "a vehicle name"},
        {"[vehicle.abcdefghijklmnopqrstuvwxyz0123456]\n", "1", "a vehicle name"},
        {"[vehicle.x]\nwheels = 2\n", "2", "unknown key 'wheels'"},
        {"[vehicle.x]\nt_end = 2\n", "2", "motion.t_end is one for the whole run"},
        {"[vehicle.x]\nv0 = 2\nv0 = 3\n", "3", "vehicle.x.v0 is set twice (first on line 2)"},
        {"[vehicle.x]\nv0 = fast\n", "2", "vehicle.x.v0 = 'fast'"},
    };
    vbi_case c;
    char err[VBI_ERRMSG_SIZE], where[700];
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        write_file(path, cases[i][0]);
        vbi_case_defaults(&c);
        snprintf(where, sizeof where, "%s:%s:", path, cases[i][1]);
        CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_ERR_INPUT && strstr(err, where) &&
                  strstr(err, cases[i][2]), "%s: %s", cases[i][0], err);
    }
    char text[2048] = "";
    for (int j = 0; j <= VBI_MAX_VEHICLES; j++)
        snprintf(text + strlen(text), sizeof text - strlen(text), "[vehicle.v%d]\nv0 = %d\n", j, j + 1);
    write_file(path, text);
    vbi_case_defaults(&c);
    snprintf(where, sizeof where, "%s:%d: [vehicle.v16]: more than 16", path, 2 * VBI_MAX_VEHICLES + 1);
    CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_ERR_INPUT && strstr(err, where),
          "too many vehicles: %s", err);
    vbi_case_defaults(&c);
    for (int j = 0; j < VBI_MAX_VEHICLES; j++) {
        char set[64];
        snprintf(set, sizeof set, "vehicle.v%d.v0=%d", j, j + 1);
        CHECK(vbi_case_set(&c, set, err, sizeof err) == VBI_OK, "%s", err);
    }
    CHECK(vbi_case_set(&c, "vehicle.v16.v0=1", err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "no room for vehicle 'v16'") && c.n_named == VBI_MAX_VEHICLES,
          "--set adds at most 16: %s", err);
    CHECK(vbi_case_set(&c, "vehicle.v3.a=1", err, sizeof err) == VBI_OK &&
              c.named[3].motion.a == 1.0, "...and still sets the named ones: %s", err);
    remove(path);
}

/* A [sweep] reader that looks its keys up as they are read. */
static int probe_sweep(void *user, const char *section, const char *key, const char *value,
                       int line, char *err, size_t errsz)
{
    (void)value;
    (void)line;
    if (strcmp(section, "sweep") != 0) return 0;
    char v[64];
    if (vbi_case_get(user, key, v, sizeof v) != VBI_OK) { snprintf(err, errsz, "%s", v); return -1; }
    return 1;
}

static void named_vehicle_before_its_section(void)
{
    char path[] = "/tmp/vbi_test_named_sweep_XXXXXX";
    temp_file(path, "[sweep]\nvehicle.late.v0 = 1:2:1\n[vehicle.late]\nv0 = 3\n");
    vbi_case c;
    char err[VBI_ERRMSG_SIZE];
    vbi_case_defaults(&c);
    CHECK(vbi_case_load_with(&c, path, probe_sweep, &c, err, sizeof err) == VBI_OK,
          "a key names a vehicle whose section comes later: %s", err);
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

/* A near-miss key gets the nearest key of the table after the message that
 * was there before; a key near nothing gets none. */
static void did_you_mean(void)
{
    static const struct { const char *section, *name, *want; bool per_vehicle; } cases[] = {
        {"motion", "vo", "motion.v0", false},          /* a letter for a digit */
        {"motion", "V0", "motion.v0", false},          /* the case */
        {"bridge", "sapn", "bridge.span", false},      /* two letters swapped */
        {"bridge", "v0", "motion.v0", false},          /* the right name in another section */
        {"moton", "v0", "motion.v0", false},           /* a slip in the section */
        {"", "v0", "motion.v0", false},                /* no section */
        {"vehicle", "rear_tyre_stifness", "vehicle.rear_tyre_stiffness", false},
        {"solver", "metod", "solver.method", false},
        {"", "body_mas", "body_mass", true},           /* in a [vehicle.NAME] section */
        {"motion", "x", NULL, false},                  /* one letter is no slip of "a" */
        {"bridge", "no_such_key", NULL, false},
        {"", "t_end", NULL, true},                     /* the run's, not a vehicle's */
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char got[160] = "";
        bool found = case_key_suggest(cases[i].section, cases[i].name, cases[i].per_vehicle, got, sizeof got);
        if (cases[i].want)
            CHECK(found && strcmp(got, cases[i].want) == 0, "%s.%s: suggested '%s', want %s", cases[i].section,
                  cases[i].name, found ? got : "nothing", cases[i].want);
        else
            CHECK(!found, "%s.%s: suggested '%s', want nothing", cases[i].section, cases[i].name, got);
    }
    vbi_case c;
    char err[VBI_ERRMSG_SIZE];
    vbi_case_defaults(&c);
    CHECK(vbi_case_set(&c, "motion.vo=10", err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "unknown key 'motion.vo' (see README.md, 'Case files'); did you mean motion.v0?"),
          "--set motion.vo: %s", err);
    CHECK(vbi_case_set(&c, "v0=10", err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, "expected section.key=value") && strstr(err, "did you mean motion.v0?"),
          "--set v0: %s", err);
    const char *path = "/tmp/vbi_test_did_you_mean.ini";
    write_file(path, "[bridge]\nspan = 100\nEl = 1.7e11\n");
    CHECK(vbi_case_load(&c, path, err, sizeof err) == VBI_ERR_INPUT &&
              strstr(err, ":3: unknown key 'El' in [bridge] (see README.md, 'Case files'); did you mean bridge.EI?"),
          "case file: %s", err);
    unlink(path);
}

/* Render settings filled by hand are held to the key table's ranges (the
 * table's own numbers: width 64..7680, height 64..4320, 0 < fps <= 1000). */
static void render_settings_by_hand(void)
{
    vbi_case c;
    char err[VBI_ERRMSG_SIZE];
    vbi_case_defaults(&c);
    CHECK(vbi_render_settings_check(&c.render, err, sizeof err) == VBI_OK, "defaults pass: %s", err);
    struct { const char *field; double value; bool ok; } cases[] = {
        {"width", 64, true}, {"width", 63, false}, {"width", 7680, true}, {"width", 7681, false},
        {"height", 4320, true}, {"height", 4321, false}, {"fps", 1000, true}, {"fps", 1000.5, false},
        {"fps", 0, false}, {"time_scale", -1, false}, {"exaggeration", NAN, true},
        {"exaggeration", 0, false}, {"exaggeration", INFINITY, false}, {"backend", 2, true},
        {"backend", 3, false}, {"antialias", -1, false}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        vbi_render_settings rs = c.render;
        const char *f = cases[i].field;
        double v = cases[i].value;
        if (!strcmp(f, "width")) rs.width = (int)v;
        else if (!strcmp(f, "height")) rs.height = (int)v;
        else if (!strcmp(f, "fps")) rs.fps = v;
        else if (!strcmp(f, "time_scale")) rs.time_scale = v;
        else if (!strcmp(f, "exaggeration")) rs.exaggeration = v;
        else if (!strcmp(f, "backend")) rs.backend = (vbi_backend)(int)v;
        else rs.antialias = (vbi_antialias)(int)v;
        err[0] = '\0';
        vbi_status st = vbi_render_settings_check(&rs, err, sizeof err);
        char key[32];
        snprintf(key, sizeof key, "render.%s = ", f);
        if (cases[i].ok) CHECK(st == VBI_OK, "render.%s = %g is allowed: %s", f, v, err);
        else
            CHECK(st == VBI_ERR_INPUT && strncmp(err, key, strlen(key)) == 0,
                  "render.%s = %g is refused, naming the key: '%s'", f, v, err);
    }
    vbi_render_settings rs = c.render;
    rs.backend = (vbi_backend)5;
    vbi_render_settings_check(&rs, err, sizeof err);
    CHECK(strstr(err, "auto | osmesa | egl") != NULL, "a bad backend lists the names: %s", err);
}

int main(void)
{
    render_settings_by_hand();
    paper_file_matches_defaults();
    values_and_overrides();
    default_end_times();
    sections_for_other_readers();
    new_key_defaults();
    new_key_values();
    road_file_path();
    named_vehicles();
    named_vehicle_errors();
    named_vehicle_before_its_section();
    did_you_mean();
    return test_report("test_case_file");
}
