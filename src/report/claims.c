/* The paper's claims C1-C4 (MODEL.md) judged from computed peaks.
 *
 * Each claim is read as a trend of the peak mid-span deflection along one
 * parameter, over series of runs the paper's figures hold. The rules are
 * fixed here and printed in the report; they use only the numbers, so a
 * claim may well fail. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vbi/report.h"

#define MAX_SERIES_POINTS 64
#define COUNT(a) (int)(sizeof(a) / sizeof((a)[0]))

/* The paper's series, each number typed once: the rules, the statements and
 * the evidence are printed from these. */
static const double PAPER_ACCELERATIONS[] = {0, 9, 12, 15, 18}; /* Figs 2-5, m/s^2 (0: the reference) */
static const double LOW_SPEEDS[] = {10, 20};       /* C1, m/s */
static const double HIGH_SPEEDS[] = {30, 40};      /* C2 */
static const double BRAKING_SPEEDS[] = {20, 30, 40}; /* C3 */
static const double SPEED_ACCELERATIONS[] = {6, -6}; /* C4, m/s^2 */

/* One series: peaks along one parameter with the other held. */
typedef struct series {
    char name[64];           /* "v0 = 10 m/s" */
    int n;
    double along[MAX_SERIES_POINTS]; /* the varied parameter */
    double peak[MAX_SERIES_POINTS];
} series;

static bool same(double a, double b)
{
    return fabs(a - b) <= 1e-9 * fmax(1.0, fabs(b));
}

/* Points with v0 (or a, when by_v0 is false) equal to `held`, whose other
 * parameter passes `keep`, sorted along it; repeated pairs count once. */
typedef bool (*point_filter)(double along);

/* The accelerations of the paper's Figs 2-5, with 0 as the constant-speed
 * reference; other a >= 0 runs of a report (Fig. 9's a = 6) stay out, so a
 * series is one figure's curves. */
static bool paper_acceleration(double a)
{
    for (int i = 0; i < COUNT(PAPER_ACCELERATIONS); i++)
        if (same(a, PAPER_ACCELERATIONS[i])) return true;
    return false;
}
static bool non_positive(double a) { return a <= 0; }
static bool any_value(double a) { (void)a; return true; }

static void build_series(const vbi_claim_point *pts, int n, bool hold_v0, double held,
                         point_filter keep, bool by_magnitude, series *s)
{
    memset(s, 0, sizeof *s);
    for (int i = 0; i < n; i++) {
        double h = hold_v0 ? pts[i].v0 : pts[i].a, along = hold_v0 ? pts[i].a : pts[i].v0;
        if (!same(h, held) || !keep(along) || !isfinite(pts[i].peak)) continue;
        if (by_magnitude) along = fabs(along);
        bool seen = false;
        for (int k = 0; k < s->n; k++) seen |= same(s->along[k], along);
        if (seen || s->n == MAX_SERIES_POINTS) continue;
        /* insertion keeps the series sorted along its parameter */
        int k = s->n++;
        while (k > 0 && s->along[k - 1] > along) {
            s->along[k] = s->along[k - 1];
            s->peak[k] = s->peak[k - 1];
            k--;
        }
        s->along[k] = along;
        s->peak[k] = pts[i].peak;
    }
}

/* One series per held value, named by name_fmt ("v0 = %g m/s") of it. */
static void build_group(const vbi_claim_point *pts, int n, const double *held, int n_held, bool hold_v0,
                        point_filter keep, bool by_magnitude, const char *name_fmt, series *out)
{
    for (int i = 0; i < n_held; i++) {
        build_series(pts, n, hold_v0, held[i], keep, by_magnitude, &out[i]);
        snprintf(out[i].name, sizeof out[i].name, name_fmt, held[i]);
    }
}

typedef enum trend { TREND_MONOTONE, TREND_NET, TREND_NONE } trend;

/* MONOTONE: every step moves the peak in direction dir by more than the
 * tolerance; NET: only last against first does; NONE: neither. */
static trend series_trend(const series *s, int dir)
{
    double ref = fabs(s->peak[0]) > 0 ? fabs(s->peak[0]) : 1.0;
    bool every = true;
    for (int i = 0; i + 1 < s->n; i++)
        every &= dir * (s->peak[i + 1] - s->peak[i]) / ref > VBI_CLAIM_TREND_TOL;
    if (every) return TREND_MONOTONE;
    if (dir * (s->peak[s->n - 1] - s->peak[0]) / ref > VBI_CLAIM_TREND_TOL) return TREND_NET;
    return TREND_NONE;
}

static double spread(const series *s)
{
    double lo = s->peak[0], hi = s->peak[0];
    for (int i = 1; i < s->n; i++) { lo = fmin(lo, s->peak[i]); hi = fmax(hi, s->peak[i]); }
    return fabs(s->peak[0]) > 0 ? (hi - lo) / fabs(s->peak[0]) : 0;
}

/* "v0 = 10 m/s: a = 0, 9 m/s² → 42.63, 45.10 mm; rises at every step" */
static void describe(char *out, size_t outsz, const series *s, const char *along_name,
                     const char *unit, const char *verdict)
{
    size_t len = strlen(out);
    int w = snprintf(out + len, outsz - len, "%s%s: %s = ", len ? "; " : "", s->name, along_name);
    for (int i = 0; i < s->n && w > 0; i++) {
        len = strlen(out);
        w = snprintf(out + len, outsz - len, "%s%g", i ? ", " : "", s->along[i]);
    }
    len = strlen(out);
    snprintf(out + len, outsz - len, " %s → peak", unit);
    for (int i = 0; i < s->n; i++) {
        len = strlen(out);
        snprintf(out + len, outsz - len, "%s %.2f", i ? "," : "", 1e3 * s->peak[i]);
    }
    len = strlen(out);
    snprintf(out + len, outsz - len, " mm (%s)", verdict);
}

/* A claim that peaks move in direction dir along every series. */
static void judge_trend(vbi_claim *c, series *ss, int n_series, int dir, const char *along_name,
                        const char *unit)
{
    int tested = 0, monotone = 0, net = 0;
    c->evidence[0] = '\0';
    for (int i = 0; i < n_series; i++) {
        if (ss[i].n < 2) continue;
        trend t = series_trend(&ss[i], dir);
        tested++;
        monotone += t == TREND_MONOTONE;
        net += t == TREND_NET;
        const char *word = dir > 0 ? "rises" : "falls";
        char v[64];
        if (t == TREND_MONOTONE) snprintf(v, sizeof v, "%s at every step", word);
        else if (t == TREND_NET) snprintf(v, sizeof v, "%s overall, not at every step", word);
        else snprintf(v, sizeof v, "does not %s", dir > 0 ? "rise" : "fall");
        describe(c->evidence, sizeof c->evidence, &ss[i], along_name, unit, v);
    }
    if (tested == 0) { c->verdict = VBI_VERDICT_UNTESTED; snprintf(c->evidence, sizeof c->evidence, "the report has no runs for this claim"); }
    else if (monotone == tested) c->verdict = VBI_VERDICT_HOLDS;
    else if (monotone + net > 0) c->verdict = VBI_VERDICT_PARTLY;
    else c->verdict = VBI_VERDICT_FAILS;
}

/* "10, 20" (sep ", ") or "30 and 40" (sep " and "); fmt "%g" or "%+g". */
static const char *join(const double *v, int n, const char *fmt, const char *sep, char *buf, size_t bufsz)
{
    buf[0] = '\0';
    for (int i = 0; i < n; i++) {
        size_t len = strlen(buf);
        char num[32];
        snprintf(num, sizeof num, fmt, v[i]);
        snprintf(buf + len, bufsz - len, "%s%s", i ? sep : "", num);
    }
    return buf;
}

static void judge_c2(vbi_claim *c, const series *high, int n_high, const series *low, int n_low)
{
    double low_min = INFINITY;
    for (int i = 0; i < n_low; i++)
        if (low[i].n >= 2) low_min = fmin(low_min, spread(&low[i]));
    int tested = 0, small = 0, below_low = 0;
    c->evidence[0] = '\0';
    for (int i = 0; i < n_high; i++) {
        if (high[i].n < 2) continue;
        double s = spread(&high[i]);
        tested++;
        small += s <= VBI_CLAIM_SMALL_SPREAD;
        below_low += s < low_min;
        char v[64];
        snprintf(v, sizeof v, "spread %.1f %%", 100 * s);
        describe(c->evidence, sizeof c->evidence, &high[i], "a", "m/s²", v);
    }
    size_t len = strlen(c->evidence);
    char lows[64];
    if (isfinite(low_min))
        snprintf(c->evidence + len, sizeof c->evidence - len, "; smallest spread at v0 = %s m/s: %.1f %%",
                 join(LOW_SPEEDS, COUNT(LOW_SPEEDS), "%g", ", ", lows, sizeof lows), 100 * low_min);
    if (tested == 0) { c->verdict = VBI_VERDICT_UNTESTED; snprintf(c->evidence, sizeof c->evidence, "the report has no runs for this claim"); }
    else if (small == tested) c->verdict = VBI_VERDICT_HOLDS;
    else if (small > 0 || below_low == tested) c->verdict = VBI_VERDICT_PARTLY;
    else c->verdict = VBI_VERDICT_FAILS;
}

/* The claims' statements and rules, printed from the constants above. */
static void state_claims(vbi_claim out[VBI_CLAIMS])
{
    char acc[64], lows[64], highs[64], highs_and[64], braking[64], speed_acc[64];
    join(PAPER_ACCELERATIONS, COUNT(PAPER_ACCELERATIONS), "%g", ", ", acc, sizeof acc);
    join(LOW_SPEEDS, COUNT(LOW_SPEEDS), "%g", ", ", lows, sizeof lows);
    join(HIGH_SPEEDS, COUNT(HIGH_SPEEDS), "%g", ", ", highs, sizeof highs);
    join(HIGH_SPEEDS, COUNT(HIGH_SPEEDS), "%g", " and ", highs_and, sizeof highs_and);
    join(BRAKING_SPEEDS, COUNT(BRAKING_SPEEDS), "%g", ", ", braking, sizeof braking);
    join(SPEED_ACCELERATIONS, COUNT(SPEED_ACCELERATIONS), "%+g", " and ", speed_acc, sizeof speed_acc);
    char trend_rule[sizeof out[0].rule];
    snprintf(trend_rule, sizeof trend_rule,
             "Peak = the largest mid-span deflection of a run. Along each series the peak must move the "
             "claimed way at every step by more than %g %% of the series' first peak (smaller steps count "
             "as no change). Holds: every series does so. Partly: some series does, or moves that way from "
             "its first to its last point. Does not hold: no series moves that way even overall. "
             "Series with fewer than two runs are left out.",
             100 * VBI_CLAIM_TREND_TOL);
    const char *ids[VBI_CLAIMS] = {"C1", "C2", "C3", "C4"};
    for (int i = 0; i < VBI_CLAIMS; i++) {
        out[i].id = ids[i];
        snprintf(out[i].rule, sizeof out[i].rule, "%s", trend_rule);
    }
    snprintf(out[0].statement, sizeof out[0].statement,
             "At low initial speed (v0 = %s m/s) the mid-span response grows with the acceleration a "
             "(Figs 2-3; a = %s m/s²).", lows, acc);
    snprintf(out[1].statement, sizeof out[1].statement,
             "At v0 = %s m/s the acceleration changes the mid-span response little (Figs 4-5; a = %s m/s²).",
             highs, acc);
    snprintf(out[1].rule, sizeof out[1].rule,
             "Spread = (largest peak - smallest peak) / peak at the smallest a, over a = %s m/s² at one v0. "
             "Holds: the spread is at most %g %% at both v0 = %s m/s. Partly: at one of them, "
             "or both spreads are below the smallest spread at v0 = %s m/s (a smaller effect, "
             "though not a little one). Does not hold: otherwise.",
             acc, 100 * VBI_CLAIM_SMALL_SPREAD, highs_and, lows);
    snprintf(out[2].statement, sizeof out[2].statement,
             "A larger deceleration gives a smaller mid-span deflection (Figs 6-8, v0 = %s m/s; every a ≤ 0 "
             "of the report).", braking);
    snprintf(out[3].statement, sizeof out[3].statement,
             "A higher initial speed gives a larger mid-span deflection (Figs 9-10, a = %s m/s²).", speed_acc);
}

void vbi_claims_judge(const vbi_claim_point *points, int n, vbi_claim out[VBI_CLAIMS])
{
    memset(out, 0, sizeof(vbi_claim) * VBI_CLAIMS);
    state_claims(out);
    series low[COUNT(LOW_SPEEDS)], high[COUNT(HIGH_SPEEDS)], decel[COUNT(BRAKING_SPEEDS)],
        speed[COUNT(SPEED_ACCELERATIONS)];
    build_group(points, n, LOW_SPEEDS, COUNT(LOW_SPEEDS), true, paper_acceleration, false, "v0 = %g m/s", low);
    build_group(points, n, HIGH_SPEEDS, COUNT(HIGH_SPEEDS), true, paper_acceleration, false, "v0 = %g m/s", high);
    build_group(points, n, BRAKING_SPEEDS, COUNT(BRAKING_SPEEDS), true, non_positive, true, "v0 = %g m/s", decel);
    build_group(points, n, SPEED_ACCELERATIONS, COUNT(SPEED_ACCELERATIONS), false, any_value, false,
                "a = %g m/s²", speed);
    judge_trend(&out[0], low, COUNT(low), +1, "a", "m/s²");
    judge_c2(&out[1], high, COUNT(high), low, COUNT(low));
    judge_trend(&out[2], decel, COUNT(decel), -1, "|a|", "m/s²");
    judge_trend(&out[3], speed, COUNT(speed), +1, "v0", "m/s");
}

const char *vbi_verdict_name(vbi_verdict v)
{
    switch (v) {
    case VBI_VERDICT_HOLDS: return "holds";
    case VBI_VERDICT_PARTLY: return "partly";
    case VBI_VERDICT_FAILS: return "does not hold";
    default: return "not tested";
    }
}
