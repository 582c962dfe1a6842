/* Case files: the key table, defaults, INI parsing (libinih) and overrides. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ini.h>

#include "case/case_keys.h"
#include "vbi/case.h"

#define OFF(member) offsetof(vbi_case, member)

static const char *const method_names[] = {"erk", "bdf", NULL};
static const char *const erk_table_names[] = {"auto", "dormand_prince", "zonneveld", NULL};
static const char *const backend_names[] = {"auto", "osmesa", "egl", NULL};
static const char *const antialias_names[] = {"analytic", "msaa", NULL};
static const char *const axis_names[] = {"time", "front_position", NULL};
static const char *const profile_names[] = {"uniform", "position_speed", "time_acceleration", NULL};

#define POS RANGE_LO_OPEN, 0, 0       /* > 0 */
#define NONNEG RANGE_LO, 0, 0         /* >= 0 */
#define ANY RANGE_NONE, 0, 0

static const key_def key_table[] = {
    {"case", "title", KEY_STRING, OFF(title), NULL, ANY, "", "title shown in frames and reports (default: the case file's name)"},

    {"bridge", "span", KEY_DOUBLE, OFF(bridge.span), NULL, POS, "m", "span L"},
    {"bridge", "mass", KEY_DOUBLE, OFF(bridge.mass), NULL, POS, "kg/m", "mass per length m"},
    {"bridge", "EI", KEY_DOUBLE, OFF(bridge.EI), NULL, POS, "N m^2", "flexural stiffness"},
    {"bridge", "damping", KEY_DOUBLE, OFF(bridge.damping), NULL, NONNEG, "N s/m^2",
     "distributed viscous damping c"},
    {"bridge", "damping_ratio", KEY_DOUBLE, OFF(bridge.damping_ratio), NULL,
     RANGE_LO | RANGE_HI_OPEN, 0, 1, "", "modal damping ratio zeta, every mode"},
    {"bridge", "modes", KEY_INT, OFF(bridge.modes), NULL, RANGE_LO | RANGE_HI, 1, VBI_MAX_MODES,
     "", "number of sine modes N"},

    {"vehicle", "body_mass", KEY_DOUBLE, OFF(vehicle.body_mass), NULL, POS, "kg", "body mass m_b"},
    {"vehicle", "pitch_inertia", KEY_DOUBLE, OFF(vehicle.pitch_inertia), NULL, POS, "kg m^2",
     "body pitch inertia I"},
    {"vehicle", "axle_spacing", KEY_DOUBLE, OFF(vehicle.axle_spacing), NULL, POS, "m",
     "axle spacing lambda"},
    {"vehicle", "cg_to_rear", KEY_AUTO_DOUBLE, OFF(vehicle.cg_to_rear), NULL, NONNEG, "m",
     "centre of gravity to rear axle d_r (auto: half the spacing)"},
    {"vehicle", "cg_height", KEY_DOUBLE, OFF(vehicle.cg_height), NULL, NONNEG, "m",
     "centre of gravity above the deck h"},
    {"vehicle", "rear_axle_mass", KEY_DOUBLE, OFF(vehicle.rear_axle_mass), NULL, POS, "kg",
     "rear axle mass m_r"},
    {"vehicle", "front_axle_mass", KEY_DOUBLE, OFF(vehicle.front_axle_mass), NULL, POS, "kg",
     "front axle mass m_f"},
    {"vehicle", "rear_tyre_stiffness", KEY_DOUBLE, OFF(vehicle.rear_tyre_stiffness), NULL, NONNEG,
     "N/m", "rear tyre stiffness"},
    {"vehicle", "front_tyre_stiffness", KEY_DOUBLE, OFF(vehicle.front_tyre_stiffness), NULL,
     NONNEG, "N/m", "front tyre stiffness"},
    {"vehicle", "rear_tyre_damping", KEY_DOUBLE, OFF(vehicle.rear_tyre_damping), NULL, NONNEG,
     "N s/m", "rear tyre damping"},
    {"vehicle", "front_tyre_damping", KEY_DOUBLE, OFF(vehicle.front_tyre_damping), NULL, NONNEG,
     "N s/m", "front tyre damping"},
    {"vehicle", "rear_suspension_stiffness", KEY_DOUBLE, OFF(vehicle.rear_suspension_stiffness),
     NULL, NONNEG, "N/m", "rear suspension stiffness"},
    {"vehicle", "front_suspension_stiffness", KEY_DOUBLE, OFF(vehicle.front_suspension_stiffness),
     NULL, NONNEG, "N/m", "front suspension stiffness"},
    {"vehicle", "rear_suspension_damping", KEY_DOUBLE, OFF(vehicle.rear_suspension_damping), NULL,
     NONNEG, "N s/m", "rear suspension damping"},
    {"vehicle", "front_suspension_damping", KEY_DOUBLE, OFF(vehicle.front_suspension_damping),
     NULL, NONNEG, "N s/m", "front suspension damping"},

    {"motion", "v0", KEY_DOUBLE, OFF(motion.v0), NULL, NONNEG, "m/s", "speed at t = 0"},
    {"motion", "a", KEY_DOUBLE, OFF(motion.a), NULL, ANY, "m/s^2",
     "uniform acceleration (negative: braking, the vehicle stops at -v0/a)"},
    {"motion", "front_start", KEY_DOUBLE, OFF(motion.front_start), NULL, ANY, "m",
     "x of the front axle at t = 0"},
    {"motion", "profile", KEY_ENUM, OFF(motion.profile), profile_names, ANY, "",
     "uniform (v0, a), position_speed or time_acceleration (a table in motion.points)"},
    {"motion", "points", KEY_PAIRS, OFF(motion.point_first), NULL, ANY, "",
     "the table: x:v pairs (m, m/s) or t:a pairs (s, m/s^2), comma-separated, ascending"},
    {"motion", "t_end", KEY_AUTO_DOUBLE, OFF(motion.t_end), NULL, POS, "s",
     "end of the run (auto: rear axle exit, or 3 periods after a stop on the span)"},

    {"physics", "slope_traction", KEY_BOOL, OFF(physics.slope_traction), NULL, ANY, "",
     "traction's vertical component F_i Y'(x_i)"},
    {"physics", "convective_term", KEY_BOOL, OFF(physics.convective_term), NULL, ANY, "",
     "v Y'(x_i) in the road rate under each tyre"},
    {"physics", "gravity", KEY_DOUBLE, OFF(physics.gravity), NULL, POS, "m/s^2", "g"},

    {"solver", "method", KEY_ENUM, OFF(solver.method), method_names, ANY, "",
     "erk (ARKODE explicit Runge-Kutta, see solver.erk_table) or bdf (CVODE)"},
    {"solver", "erk_table", KEY_ENUM, OFF(solver.erk_table), erk_table_names, ANY, "",
     "auto (Dormand-Prince below 20 modes, else Zonneveld), dormand_prince or zonneveld"},
    {"solver", "rtol", KEY_DOUBLE, OFF(solver.rtol), NULL, RANGE_LO | RANGE_HI, 1e-14, 1e-2, "",
     "relative tolerance"},
    {"solver", "atol", KEY_DOUBLE, OFF(solver.atol), NULL, RANGE_LO_OPEN | RANGE_HI, 0, 1, "",
     "absolute tolerance (m, rad and their rates)"},
    {"solver", "max_steps", KEY_LONG, OFF(solver.max_steps), NULL, RANGE_LO | RANGE_HI, 1, 1e9,
     "", "internal steps allowed for the whole run"},

    {"output", "step", KEY_DOUBLE, OFF(output.step), NULL, RANGE_LO | RANGE_HI, 1e-6, 1e3, "s",
     "sampling interval of history.csv"},
    {"output", "probes", KEY_LIST, OFF(output.probes), NULL, RANGE_LO | RANGE_HI, 0, 1, "",
     "extra deflection points, fractions of the span, comma-separated"},

    {"render", "backend", KEY_ENUM, OFF(render.backend), backend_names, ANY, "",
     "auto, osmesa or egl"},
    {"render", "width", KEY_INT, OFF(render.width), NULL, RANGE_LO | RANGE_HI, 64, 7680, "px",
     "frame width"},
    {"render", "height", KEY_INT, OFF(render.height), NULL, RANGE_LO | RANGE_HI, 64, 4320, "px",
     "frame height"},
    {"render", "fps", KEY_DOUBLE, OFF(render.fps), NULL, RANGE_LO_OPEN | RANGE_HI, 0, 1000, "1/s",
     "frames per second"},
    {"render", "time_scale", KEY_DOUBLE, OFF(render.time_scale), NULL,
     RANGE_LO_OPEN | RANGE_HI, 0, 1000, "", "simulated seconds per animation second"},
    {"render", "exaggeration", KEY_AUTO_DOUBLE, OFF(render.exaggeration), NULL, POS, "",
     "factor on deflection and pitch (auto: from the run's peak)"},
    {"render", "antialias", KEY_ENUM, OFF(render.antialias), antialias_names, ANY, "",
     "analytic (shader coverage, fast) or msaa (4x multisampling)"},
    {"render", "force_arrows", KEY_BOOL, OFF(render.force_arrows), NULL, ANY, "",
     "draw contact-force arrows"},

    {"study", "vary", KEY_STRING, OFF(study.vary), NULL, ANY, "",
     "key varied by the study, e.g. motion.a"},
    {"study", "values", KEY_STRING, OFF(study.values), NULL, ANY, "",
     "its values, comma-separated"},
    {"study", "title", KEY_STRING, OFF(study.title), NULL, ANY, "", "figure title"},
    {"study", "x_axis", KEY_ENUM, OFF(study.x_axis), axis_names, ANY, "",
     "time or front_position"},

    {"report", "animate", KEY_BOOL, OFF(report.animate), NULL, ANY, "",
     "embed an animation of this crossing in the report"},

    {"figure", "width", KEY_INT, OFF(figure.width), NULL, RANGE_LO | RANGE_HI, 200, 8000, "px",
     "figure width at scale 1"},
    {"figure", "height", KEY_INT, OFF(figure.height), NULL, RANGE_LO | RANGE_HI, 150, 8000, "px",
     "figure height at scale 1"},
    {"figure", "scale", KEY_INT, OFF(figure.scale), NULL, RANGE_LO | RANGE_HI, 1, 2, "",
     "1 for screen, 2 for print"},
};

#define N_KEYS ((int)(sizeof key_table / sizeof key_table[0]))
_Static_assert(N_KEYS <= VBI_MAX_KEYS, "raise VBI_MAX_KEYS");

const key_def *case_key_table(int *count)
{
    *count = N_KEYS;
    return key_table;
}

int case_key_find(const char *section, const char *name)
{
    for (int i = 0; i < N_KEYS; i++)
        if (strcmp(key_table[i].section, section) == 0 && strcmp(key_table[i].name, name) == 0)
            return i;
    return -1;
}

bool vbi_case_key_info(int i, const char **section, const char **name, const char **unit,
                       const char **help)
{
    if (i < 0 || i >= N_KEYS) return false;
    *section = key_table[i].section;
    *name = key_table[i].name;
    *unit = key_table[i].unit;
    *help = key_table[i].help;
    return true;
}

void vbi_case_defaults(vbi_case *c)
{
    memset(c, 0, sizeof *c);
    snprintf(c->title, sizeof c->title, "%s", "vbi case");
    /* MODEL.md, "Paper parameters" */
    c->bridge = (vbi_bridge){.span = 100.0, .mass = 15.3e3, .EI = 1.72e11, .damping = 0.0,
                             .damping_ratio = 0.0, .modes = 3};
    c->vehicle = (vbi_vehicle){
        .body_mass = 32025.0, .pitch_inertia = 82615.67, .axle_spacing = 3.624,
        .cg_to_rear = NAN, .cg_height = 0.0,
        .rear_axle_mass = 945.0, .front_axle_mass = 480.0,
        .rear_tyre_stiffness = 1.9e6, .front_tyre_stiffness = 9.5e5,
        .rear_tyre_damping = 0.0, .front_tyre_damping = 0.0,
        .rear_suspension_stiffness = 4.8e5, .front_suspension_stiffness = 1.7e5,
        .rear_suspension_damping = 1.4e4, .front_suspension_damping = 1.7e5};
    c->motion = (vbi_motion){.v0 = 20.0, .a = 0.0, .front_start = 0.0, .t_end = NAN};
    c->physics = (vbi_physics){.slope_traction = true, .convective_term = true, .gravity = 9.81};
    c->solver = (vbi_solver_settings){.method = VBI_METHOD_ERK, .rtol = 1e-8, .atol = 1e-10,
                                      .max_steps = 10000000};
    c->output = (vbi_output_settings){.step = 0.005, .n_probes = 0};
    c->render = (vbi_render_settings){.backend = VBI_BACKEND_AUTO, .width = 1280, .height = 720,
                                      .fps = 30.0, .time_scale = 1.0, .exaggeration = NAN,
                                      .antialias = VBI_AA_ANALYTIC, .force_arrows = true};
    c->figure = (vbi_figure_settings){.width = 1600, .height = 1000, .scale = 1};
    for (int i = 0; i < VBI_MAX_KEYS; i++) c->key_line[i] = -1;
}

/* ---- value parsing ---------------------------------------------------- */

static int parse_double(const char *text, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    if (end == text || errno == ERANGE) return -1;
    while (isspace((unsigned char)*end)) end++;
    if (*end != '\0' || !isfinite(v)) return -1;
    *out = v;
    return 0;
}

static int parse_long(const char *text, long *out)
{
    char *end;
    errno = 0;
    long v = strtol(text, &end, 10);
    if (end == text || errno == ERANGE) return -1;
    while (isspace((unsigned char)*end)) end++;
    if (*end != '\0') return -1;
    *out = v;
    return 0;
}

static int parse_bool(const char *text, bool *out)
{
    static const char *const yes[] = {"true", "yes", "on", "1"};
    static const char *const no[] = {"false", "no", "off", "0"};
    for (int i = 0; i < 4; i++) {
        if (strcmp(text, yes[i]) == 0) { *out = true; return 0; }
        if (strcmp(text, no[i]) == 0) { *out = false; return 0; }
    }
    return -1;
}

static const char *expected_text(const key_def *k, char *buf, size_t bufsz)
{
    switch (k->type) {
    case KEY_DOUBLE: return "a finite number";
    case KEY_AUTO_DOUBLE: return "a finite number or 'auto'";
    case KEY_INT:
    case KEY_LONG: return "an integer";
    case KEY_BOOL: return "true or false";
    case KEY_LIST: return "comma-separated numbers";
    case KEY_PAIRS: return "comma-separated first:second pairs of numbers";
    case KEY_STRING: return "text";
    case KEY_ENUM: {
        size_t used = 0;
        buf[0] = '\0';
        for (int i = 0; k->names[i]; i++)
            used += (size_t)snprintf(buf + used, used < bufsz ? bufsz - used : 0, "%s%s",
                                     i ? " | " : "one of ", k->names[i]);
        return buf;
    }
    }
    return "?";
}

/* Buffer size of a text key's field. */
static size_t string_capacity(const key_def *k)
{
    if (k->offset == OFF(study.vary)) return sizeof(((vbi_case *)0)->study.vary);
    if (k->offset == OFF(study.values)) return sizeof(((vbi_case *)0)->study.values);
    return VBI_TITLE_SIZE;
}

/* Shortest of %.15g and %.17g that reads back as v. */
static void format_exact(char *out, size_t outsz, double v)
{
    snprintf(out, outsz, "%.15g", v);
    if (strtod(out, NULL) != v) snprintf(out, outsz, "%.17g", v);
}

/* The next comma-separated item of *p into item, advancing *p past its
 * comma: 1 for an item, 0 at the end, -1 if it does not fit. *last says no
 * comma followed it. */
static int next_item(const char **p, char *item, size_t itemsz, bool *last)
{
    if (**p == '\0') return 0;
    size_t len = strcspn(*p, ",");
    if (len >= itemsz) return -1;
    memcpy(item, *p, len);
    item[len] = '\0';
    *p += len;
    *last = **p != ',';
    if (!*last) (*p)++;
    return 1;
}

/* Parses text into the key's field of c; returns 0, or -1 with *why set. */
static int parse_value(vbi_case *c, const key_def *k, const char *text, const char **why)
{
    char *field = (char *)c + k->offset;
    *why = NULL;
    switch (k->type) {
    case KEY_DOUBLE:
        return parse_double(text, (double *)field);
    case KEY_AUTO_DOUBLE:
        if (strcmp(text, "auto") == 0) { *(double *)field = NAN; return 0; }
        return parse_double(text, (double *)field);
    case KEY_INT: {
        long v;
        if (parse_long(text, &v) != 0) return -1;
        if (v < -1000000000L || v > 1000000000L) { *why = "out of range"; return -1; }
        *(int *)field = (int)v;
        return 0;
    }
    case KEY_LONG:
        return parse_long(text, (long *)field);
    case KEY_BOOL:
        return parse_bool(text, (bool *)field);
    case KEY_ENUM:
        for (int i = 0; k->names[i]; i++)
            if (strcmp(text, k->names[i]) == 0) { *(int *)field = i; return 0; }
        return -1;
    case KEY_STRING: {
        size_t n = strlen(text), size = string_capacity(k);
        if (n >= size) { *why = "too long"; return -1; }
        memcpy(field, text, n + 1);
        return 0;
    }
    case KEY_PAIRS: {
        /* only motion.points holds pairs */
        double first[VBI_MAX_PROFILE_POINTS], second[VBI_MAX_PROFILE_POINTS];
        int n = 0, got;
        char item[96];
        bool last;
        for (const char *p = text; (got = next_item(&p, item, sizeof item, &last)) > 0;) {
            char *colon = strchr(item, ':');
            if (!colon) { *why = "a point lacks its ':'"; return -1; }
            *colon = '\0';
            if (n == VBI_MAX_PROFILE_POINTS) { *why = "more than 32 points"; return -1; }
            if (parse_double(item, &first[n]) != 0 || parse_double(colon + 1, &second[n]) != 0)
                return -1;
            n++;
        }
        if (got < 0) return -1;
        memcpy(c->motion.point_first, first, sizeof first);
        memcpy(c->motion.point_second, second, sizeof second);
        c->motion.n_points = n;
        return 0;
    }
    case KEY_LIST: {
        /* only output.probes is a list */
        double values[VBI_MAX_PROBES];
        int n = 0, got;
        char item[64];
        bool last;
        const char *p = text;
        while ((got = next_item(&p, item, sizeof item, &last)) > 0) {
            char *v = item;
            while (isspace((unsigned char)*v)) v++;
            if (*v == '\0') { if (last && n > 0) break; return -1; } /* blank after a last comma */
            if (n == VBI_MAX_PROBES) { *why = "more than 32 values"; return -1; }
            if (parse_double(v, &values[n]) != 0) return -1;
            n++;
        }
        if (got < 0) return -1;
        memcpy(c->output.probes, values, sizeof values);
        c->output.n_probes = n;
        return 0;
    }
    }
    return -1;
}

/* ---- files and overrides ---------------------------------------------- */

typedef struct parse_state {
    vbi_case *c;
    const char *path;
    FILE *file;
    int line;          /* line the reader last returned */
    int section_line;  /* line of the last [section] header */
    bool line_too_long;
    bool failed;
    bool seen[VBI_MAX_KEYS];
    vbi_case_section_fn extra;
    void *extra_user;
    char *err;
    size_t errsz;
} parse_state;

/* fgets for ini_parse_stream that counts lines, so the handler knows where it is. */
/* A line that does not fit ends the parse (as end of file) with a message:
 * libinih would otherwise read its rest as a line of its own. Leading blanks
 * are dropped so that an indented key is a key, not libinih's continuation
 * of the previous value. */
static char *counting_reader(char *buf, int size, void *stream)
{
    parse_state *ps = stream;
    if (ps->line_too_long) return NULL;
    char *r = fgets(buf, size, ps->file);
    if (!r) return NULL;
    ps->line++;
    size_t n = strlen(buf);
    if (n == (size_t)size - 1 && buf[n - 1] != '\n' && !feof(ps->file)) {
        ps->line_too_long = true;
        return NULL;
    }
    size_t blanks = 0;
    while (buf[blanks] == ' ' || buf[blanks] == '\t') blanks++;
    if (blanks) memmove(buf, buf + blanks, n - blanks + 1);
    if (buf[0] == '[') ps->section_line = ps->line;
    return r;
}

static int set_key(vbi_case *c, int idx, const char *value, const char *where, int line,
                   char *err, size_t errsz)
{
    const key_def *k = &key_table[idx];
    const char *why;
    char buf[160];
    if (parse_value(c, k, value, &why) != 0) {
        vbi_fail(err, errsz, VBI_ERR_INPUT, "%s: %s.%s = '%s': %s; expected %s", where,
                 k->section, k->name, value, why ? why : "malformed value",
                 expected_text(k, buf, sizeof buf));
        return -1;
    }
    c->key_line[idx] = line;
    c->key_from_override[idx] = (line == 0);
    return 0;
}

static int on_ini_entry(void *user, const char *section, const char *name, const char *value)
{
    parse_state *ps = user;
    char where[VBI_PATH_SIZE + 32];
    if (ps->failed) return 1;
    snprintf(where, sizeof where, "%s:%d", ps->path, ps->line);
    if (section[0] == '\0') {
        vbi_fail(ps->err, ps->errsz, VBI_ERR_INPUT,
                 "%s: '%s' comes before any [section]; keys belong to a section such as [bridge]",
                 where, name);
        ps->failed = true;
        return 0;
    }
    int idx = case_key_find(section, name);
    if (idx < 0) {
        bool known_section = false;
        for (int i = 0; i < N_KEYS; i++) known_section |= strcmp(key_table[i].section, section) == 0;
        int taken = 0;
        if (!known_section && ps->extra) {
            char msg[VBI_ERRMSG_SIZE] = "rejected";
            taken = ps->extra(ps->extra_user, section, name, value, ps->line, msg, sizeof msg);
            if (taken > 0) return 1;
            if (taken < 0) {
                vbi_fail(ps->err, ps->errsz, VBI_ERR_INPUT, "%s: [%s] %s: %s", where, section,
                         name, msg);
                ps->failed = true;
                return 0;
            }
        }
        if (!known_section)
            vbi_fail(ps->err, ps->errsz, VBI_ERR_INPUT,
                     "%s:%d: unknown section [%s]; sections are case, bridge, vehicle, "
                     "motion, physics, solver, output, render, study, report, figure",
                     ps->path, ps->section_line, section);
        else
            vbi_fail(ps->err, ps->errsz, VBI_ERR_INPUT,
                     "%s: unknown key '%s' in [%s] (see README.md, 'Case files')", where, name,
                     section);
        ps->failed = true;
        return 0;
    }
    if (ps->seen[idx]) {
        vbi_fail(ps->err, ps->errsz, VBI_ERR_INPUT, "%s: %s.%s is set twice (first on line %d)",
                 where, section, name, ps->c->key_line[idx]);
        ps->failed = true;
        return 0;
    }
    ps->seen[idx] = true;
    if (set_key(ps->c, idx, value, where, ps->line, ps->err, ps->errsz) != 0) {
        ps->failed = true;
        return 0;
    }
    return 1;
}

static void title_from_path(vbi_case *c, const char *path)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    size_t n = strcspn(base, ".");
    if (n == 0) return;
    if (n >= sizeof c->title) n = sizeof c->title - 1;
    memcpy(c->title, base, n);
    c->title[n] = '\0';
}

vbi_status vbi_case_load(vbi_case *c, const char *path, char *err, size_t errsz)
{
    return vbi_case_load_with(c, path, NULL, NULL, err, errsz);
}

vbi_status vbi_case_load_with(vbi_case *c, const char *path, vbi_case_section_fn extra,
                              void *user, char *err, size_t errsz)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return vbi_fail(err, errsz, VBI_ERR_INPUT, "cannot open case file '%s': %s", path,
                        strerror(errno));
    parse_state ps = {.c = c, .path = path, .file = f, .err = err, .errsz = errsz,
                      .extra = extra, .extra_user = user};
    snprintf(c->source, sizeof c->source, "%s", path);
    title_from_path(c, path);
    int rc = ini_parse_stream(counting_reader, &ps, on_ini_entry, &ps);
    fclose(f);
    if (ps.failed) return VBI_ERR_INPUT;
    if (ps.line_too_long)
        return vbi_fail(err, errsz, VBI_ERR_INPUT, "%s:%d: line longer than %d characters", path,
                        ps.line, INI_MAX_LINE - 2);
    if (rc < 0)
        return vbi_fail(err, errsz, VBI_ERR_IO, "cannot read case file '%s'", path);
    if (rc > 0)
        return vbi_fail(err, errsz, VBI_ERR_INPUT,
                        "%s:%d: syntax error: expected '[section]' or 'key = value'", path, rc);
    return VBI_OK;
}

vbi_status vbi_case_set(vbi_case *c, const char *assignment, char *err, size_t errsz)
{
    const char *eq = strchr(assignment, '=');
    const char *dot = strchr(assignment, '.');
    if (!eq || !dot || dot > eq)
        return vbi_fail(err, errsz, VBI_ERR_INPUT,
                        "--set '%s': expected section.key=value, e.g. motion.a=-6", assignment);
    char section[64], name[64], value[512];
    size_t ls = (size_t)(dot - assignment), ln = (size_t)(eq - dot - 1);
    if (ls == 0 || ln == 0 || ls >= sizeof section || ln >= sizeof name ||
        strlen(eq + 1) >= sizeof value)
        return vbi_fail(err, errsz, VBI_ERR_INPUT, "--set '%s': malformed or too long",
                        assignment);
    memcpy(section, assignment, ls);
    section[ls] = '\0';
    memcpy(name, dot + 1, ln);
    name[ln] = '\0';
    for (size_t n = strlen(name); n > 0 && isspace((unsigned char)name[n - 1]); n--)
        name[n - 1] = '\0';
    /* trim spaces around the value, as the INI parser does */
    const char *v = eq + 1;
    while (isspace((unsigned char)*v)) v++;
    snprintf(value, sizeof value, "%s", v);
    for (size_t n = strlen(value); n > 0 && isspace((unsigned char)value[n - 1]); n--)
        value[n - 1] = '\0';
    int idx = case_key_find(section, name);
    if (idx < 0)
        return vbi_fail(err, errsz, VBI_ERR_INPUT,
                        "--set %s.%s: unknown key '%s' (see README.md, 'Case files')", section,
                        name, name);
    char where[600];
    snprintf(where, sizeof where, "--set %s.%s", section, name);
    if (set_key(c, idx, value, where, 0, err, errsz) != 0) return VBI_ERR_INPUT;
    return VBI_OK;
}

vbi_status vbi_case_get(const vbi_case *c, const char *name, char *out, size_t outsz)
{
    const char *dot = strchr(name, '.');
    char section[64];
    if (!dot || (size_t)(dot - name) >= sizeof section)
        return vbi_fail(out, outsz, VBI_ERR_INPUT, "unknown key '%s'", name);
    memcpy(section, name, (size_t)(dot - name));
    section[dot - name] = '\0';
    int idx = case_key_find(section, dot + 1);
    if (idx < 0) return vbi_fail(out, outsz, VBI_ERR_INPUT, "unknown key '%s'", name);
    const key_def *k = &key_table[idx];
    const char *field = (const char *)c + k->offset;
    switch (k->type) {
    case KEY_DOUBLE: format_exact(out, outsz, *(const double *)field); break;
    case KEY_AUTO_DOUBLE: {
        double v = *(const double *)field;
        if (isnan(v)) snprintf(out, outsz, "auto");
        else format_exact(out, outsz, v);
        break;
    }
    case KEY_INT: snprintf(out, outsz, "%d", *(const int *)field); break;
    case KEY_LONG: snprintf(out, outsz, "%ld", *(const long *)field); break;
    case KEY_BOOL: snprintf(out, outsz, "%s", *(const bool *)field ? "true" : "false"); break;
    case KEY_ENUM: snprintf(out, outsz, "%s", k->names[*(const int *)field]); break;
    case KEY_STRING: snprintf(out, outsz, "%s", field); break;
    case KEY_PAIRS: {
        size_t used = 0;
        out[0] = '\0';
        for (int i = 0; i < c->motion.n_points; i++) {
            char a[32], b[32];
            format_exact(a, sizeof a, c->motion.point_first[i]);
            format_exact(b, sizeof b, c->motion.point_second[i]);
            used += (size_t)snprintf(out + used, used < outsz ? outsz - used : 0, "%s%s:%s",
                                     i ? ", " : "", a, b);
        }
        break;
    }
    case KEY_LIST: {
        size_t used = 0;
        out[0] = '\0';
        for (int i = 0; i < c->output.n_probes; i++)
        {
            char num[32];
            format_exact(num, sizeof num, c->output.probes[i]);
            used += (size_t)snprintf(out + used, used < outsz ? outsz - used : 0, "%s%s",
                                     i ? ", " : "", num);
        }
        break;
    }
    }
    return VBI_OK;
}
