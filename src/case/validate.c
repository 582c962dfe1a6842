/* Case validation: the ranges of the key table and the relations between keys.
 * Every message names the key, where its value came from and what is allowed. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "case/case_keys.h"
#include "vbi/case.h"

/* "cases/x.ini:12", "--set" or "default", for the key at idx. */
static const char *origin(const vbi_case *c, int idx, char *buf, size_t bufsz)
{
    if (idx < 0 || c->key_line[idx] < 0) return "default";
    if (c->key_from_override[idx]) return "--set";
    snprintf(buf, bufsz, "%s:%d", c->source, c->key_line[idx]);
    return buf;
}

static vbi_status key_error(const vbi_case *c, const char *section, const char *name,
                            char *err, size_t errsz, double value, const char *allowed)
{
    char where[VBI_PATH_SIZE + 16];
    int idx = case_key_find(section, name);
    char valbuf[64];
    if (isnan(value)) snprintf(valbuf, sizeof valbuf, "auto");
    else snprintf(valbuf, sizeof valbuf, "%g", value);
    return vbi_fail(err, errsz, VBI_ERR_INPUT, "%s: %s.%s = %s: %s",
                    origin(c, idx, where, sizeof where), section, name, valbuf, allowed);
}

static bool in_range(const key_def *k, double v)
{
    if ((k->range & RANGE_LO) && !(v >= k->lo)) return false;
    if ((k->range & RANGE_LO_OPEN) && !(v > k->lo)) return false;
    if ((k->range & RANGE_HI) && !(v <= k->hi)) return false;
    if ((k->range & RANGE_HI_OPEN) && !(v < k->hi)) return false;
    return true;
}

static void range_text(const key_def *k, char *buf, size_t bufsz)
{
    const char *lo = (k->range & RANGE_LO) ? ">= " : (k->range & RANGE_LO_OPEN) ? "> " : NULL;
    const char *hi = (k->range & RANGE_HI) ? "<= " : (k->range & RANGE_HI_OPEN) ? "< " : NULL;
    if (lo && hi)
        snprintf(buf, bufsz, "must be %s%g and %s%g%s%s", lo, k->lo, hi, k->hi,
                 *k->unit ? " " : "", k->unit);
    else if (lo)
        snprintf(buf, bufsz, "must be %s%g%s%s", lo, k->lo, *k->unit ? " " : "", k->unit);
    else
        snprintf(buf, bufsz, "must be %s%g%s%s", hi, k->hi, *k->unit ? " " : "", k->unit);
}

/* The range of one key of the table. */
static vbi_status check_range(const vbi_case *c, const key_def *k, char *err, size_t errsz)
{
    if (k->range == RANGE_NONE) return VBI_OK;
    const char *field = (const char *)c + k->offset;
    char allowed[128];
    range_text(k, allowed, sizeof allowed);
    if (k->type == KEY_LIST) {
        for (int j = 0; j < c->output.n_probes; j++)
            if (!in_range(k, c->output.probes[j]))
                return key_error(c, k->section, k->name, err, errsz, c->output.probes[j], allowed);
        return VBI_OK;
    }
    double v;
    switch (k->type) {
    case KEY_DOUBLE: v = *(const double *)field; break;
    case KEY_AUTO_DOUBLE:
        v = *(const double *)field;
        if (isnan(v)) return VBI_OK; /* auto */
        break;
    case KEY_INT: v = *(const int *)field; break;
    case KEY_LONG: v = (double)*(const long *)field; break;
    default: return VBI_OK;
    }
    if (!isfinite(v)) return key_error(c, k->section, k->name, err, errsz, v, "must be finite");
    if (!in_range(k, v)) return key_error(c, k->section, k->name, err, errsz, v, allowed);
    return VBI_OK;
}

static vbi_status check_ranges(const vbi_case *c, char *err, size_t errsz)
{
    int n;
    const key_def *table = case_key_table(&n);
    for (int i = 0; i < n; i++) {
        vbi_status st = check_range(c, &table[i], err, errsz);
        if (st) return st;
    }
    return VBI_OK;
}

const char *vbi_case_key_origin(const vbi_case *c, const char *name, char *buf, size_t bufsz)
{
    const char *dot = strchr(name, '.');
    char section[64];
    if (!dot || (size_t)(dot - name) >= sizeof section) return "default";
    memcpy(section, name, (size_t)(dot - name));
    section[dot - name] = '\0';
    return origin(c, case_key_find(section, dot + 1), buf, bufsz);
}

vbi_status vbi_case_check_key(const vbi_case *c, const char *name, char *err, size_t errsz)
{
    const char *dot = strchr(name, '.');
    char section[64];
    if (!dot || (size_t)(dot - name) >= sizeof section)
        return vbi_fail(err, errsz, VBI_ERR_INPUT, "unknown key '%s'", name);
    memcpy(section, name, (size_t)(dot - name));
    section[dot - name] = '\0';
    int idx = case_key_find(section, dot + 1);
    if (idx < 0) return vbi_fail(err, errsz, VBI_ERR_INPUT, "unknown key '%s'", name);
    int n;
    return check_range(c, &case_key_table(&n)[idx], err, errsz);
}

static bool key_was_set(const vbi_case *c, const char *section, const char *name)
{
    int idx = case_key_find(section, name);
    return idx >= 0 && c->key_line[idx] >= 0;
}

/* A speed profile: points ascending in their first value; speeds >= 0; a
 * time table from t = 0; motion.a (and for positions motion.v0) not given a
 * value other than its default, so that no value is silently ignored. */
static vbi_status validate_profile(const vbi_case *c, char *err, size_t errsz)
{
    const vbi_motion *mo = &c->motion;
    bool by_time = mo->profile == VBI_PROFILE_TIME_ACCELERATION;
    if (mo->n_points == 0)
        return key_error(c, "motion", "points", err, errsz, NAN,
                         "this motion.profile needs a table of points (first:second, ...)");
    vbi_case defaults;
    vbi_case_defaults(&defaults);
    if (key_was_set(c, "motion", "a") && mo->a != defaults.motion.a)
        return key_error(c, "motion", "a", err, errsz, mo->a,
                         "not used with a table in motion.points; leave it out");
    if (!by_time && key_was_set(c, "motion", "v0") && mo->v0 != defaults.motion.v0)
        return key_error(c, "motion", "v0", err, errsz, mo->v0,
                         "not used with motion.profile = position_speed (the table gives the "
                         "speed); leave it out");
    if (by_time && mo->point_first[0] != 0.0)
        return key_error(c, "motion", "points", err, errsz, mo->point_first[0],
                         "a time_acceleration table starts at t = 0 (its first point is 0:a)");
    for (int i = 0; i < mo->n_points; i++) {
        if (i > 0 && !(mo->point_first[i] > mo->point_first[i - 1]))
            return key_error(c, "motion", "points", err, errsz, mo->point_first[i],
                             by_time ? "times must increase from point to point"
                                     : "positions must increase from point to point");
        if (!by_time && mo->point_second[i] < 0.0)
            return key_error(c, "motion", "points", err, errsz, mo->point_second[i],
                             "speeds must be >= 0 m/s");
    }
    return VBI_OK;
}

vbi_status vbi_case_validate(const vbi_case *c, char *err, size_t errsz)
{
    vbi_status st = check_ranges(c, err, errsz);
    if (st) return st;

    const vbi_vehicle *veh = &c->vehicle;
    if (!isnan(veh->cg_to_rear) && veh->cg_to_rear > veh->axle_spacing) {
        char allowed[128];
        snprintf(allowed, sizeof allowed, "must lie in [0, vehicle.axle_spacing] = [0, %g] m",
                 veh->axle_spacing);
        return key_error(c, "vehicle", "cg_to_rear", err, errsz, veh->cg_to_rear, allowed);
    }

    const vbi_motion *mo = &c->motion;
    if (mo->profile != VBI_PROFILE_UNIFORM) return validate_profile(c, err, errsz);
    if (mo->n_points > 0)
        return key_error(c, "motion", "points", err, errsz, mo->point_first[0],
                         "a table of points needs motion.profile = position_speed or "
                         "time_acceleration");
    if (mo->v0 == 0.0 && mo->a < 0.0)
        return key_error(c, "motion", "a", err, errsz, mo->a,
                         "a vehicle at rest (motion.v0 = 0) cannot brake; use a >= 0");
    if (mo->v0 == 0.0 && mo->a == 0.0 && isnan(mo->t_end))
        return key_error(c, "motion", "t_end", err, errsz, NAN,
                         "a parked vehicle (motion.v0 = motion.a = 0) needs an explicit t_end");
    return VBI_OK;
}
