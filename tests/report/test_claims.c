/* The claim judge on synthetic peaks whose verdicts are known by construction. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "render_test.h"
#include "vbi/report.h"

#define MM 1e-3

/* The paper's grid: a = 0, 9, 12, 15, 18 at v0 = 10..40; decelerations
 * 0..-8 at v0 = 20, 30, 40; a = +-6 at v0 = 10..40. peak(v0, a) is the
 * model's answer for every point. */
typedef double (*peak_fn)(double v0, double a);

static int grid(vbi_claim_point *p, peak_fn f)
{
    static const double acc[] = {0, 9, 12, 15, 18}, dec[] = {0, -2, -4, -6, -8}, v[] = {10, 20, 30, 40};
    int n = 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 5; j++) p[n++] = (vbi_claim_point){v[i], acc[j], f(v[i], acc[j])};
    for (int i = 1; i < 4; i++)
        for (int j = 0; j < 5; j++) p[n++] = (vbi_claim_point){v[i], dec[j], f(v[i], dec[j])};
    for (int i = 0; i < 4; i++) {
        p[n++] = (vbi_claim_point){v[i], 6, f(v[i], 6)};
        p[n++] = (vbi_claim_point){v[i], -6, f(v[i], -6)};
    }
    return n;
}

/* Everything the paper says, exactly: grows with a at low speed, barely at
 * high speed, falls with deceleration, grows with v0. */
static double paper_world(double v0, double a)
{
    double base = 40 + 0.5 * v0;
    if (a >= 0) return MM * (base + (v0 <= 20 ? 0.5 * a : 0.05 * a));
    return MM * (base + 1.0 * a);
}

/* The opposite of every claim. */
static double contrary_world(double v0, double a)
{
    double base = 60 - 0.2 * v0;
    if (a >= 0) return MM * (base - (v0 <= 20 ? 0.5 * a : 0.0) + (v0 > 20 && a >= 9 ? 2.0 * a : 0.0));
    return MM * (base - 1.0 * a);
}

/* Mixed: C1 true at v0 = 10 only, C3 true overall but not at every step. */
static double mixed_world(double v0, double a)
{
    double base = 40 + 0.2 * v0;
    if (a >= 0) return MM * (base + (v0 == 10 ? 0.5 * a : (a == 9 ? 5 : 0)) + (v0 > 20 ? 0.9 * a : 0));
    /* falls from 0 to -8 overall, but -2 is above 0 */
    return MM * (base + (a == -2 ? 1.0 : 0.8 * a));
}

static void expect(const vbi_claim *c, int i, vbi_verdict want, const char *world)
{
    CHECK(c[i].verdict == want, "%s world: %s is '%s', want '%s' (%s)", world, c[i].id,
          vbi_verdict_name(c[i].verdict), vbi_verdict_name(want), c[i].evidence);
}

/* The text between `from` and `to` in s, or "" (for comparing lists). */
static const char *between(const char *s, const char *from, const char *to, char *buf, size_t bufsz)
{
    buf[0] = '\0';
    const char *a = strstr(s, from);
    if (!a) return buf;
    a += strlen(from);
    const char *b = strstr(a, to);
    if (!b) return buf;
    snprintf(buf, bufsz, "%.*s", (int)(b - a), a);
    return buf;
}

/* C1's series at v0 = 10 with steps of `step` times the tolerance. */
static vbi_verdict c1_with_steps(double step)
{
    vbi_claim_point p[5];
    static const double acc[5] = {0, 9, 12, 15, 18};
    for (int j = 0; j < 5; j++)
        p[j] = (vbi_claim_point){10, acc[j], MM * 40 * (1 + step * VBI_CLAIM_TREND_TOL * j)};
    vbi_claim c[VBI_CLAIMS];
    vbi_claims_judge(p, 5, c);
    return c[0].verdict;
}

/* C2 at v0 = 30 and 40 with a spread of `spread` times the limit. */
static vbi_verdict c2_with_spread(double spread)
{
    vbi_claim_point p[4];
    for (int i = 0; i < 2; i++) {
        p[2 * i] = (vbi_claim_point){30 + 10 * i, 0, 40 * MM};
        p[2 * i + 1] = (vbi_claim_point){30 + 10 * i, 18, 40 * MM * (1 + spread * VBI_CLAIM_SMALL_SPREAD)};
    }
    vbi_claim c[VBI_CLAIMS];
    vbi_claims_judge(p, 4, c);
    return c[1].verdict;
}

/* The rules as printed are the rules applied: the tolerances the judge uses
 * (found by moving across them) are the numbers the rule texts state, and the
 * accelerations a statement lists are those its series take. */
static void printed_rules_are_the_judged_ones(void)
{
    CHECK(c1_with_steps(1.05) == VBI_VERDICT_HOLDS && c1_with_steps(0.95) == VBI_VERDICT_PARTLY,
          "C1 holds only with every step above VBI_CLAIM_TREND_TOL (below: partly, as the first to the last point rises)");
    CHECK(c2_with_spread(0.99) == VBI_VERDICT_HOLDS && c2_with_spread(1.01) != VBI_VERDICT_HOLDS,
          "C2 turns at a spread of VBI_CLAIM_SMALL_SPREAD");

    vbi_claim_point p[128];
    vbi_claim c[VBI_CLAIMS];
    vbi_claims_judge(p, grid(p, paper_world), c);
    char want[64], got[256], listed[256];
    snprintf(want, sizeof want, "more than %g %% of", 100 * VBI_CLAIM_TREND_TOL);
    for (int i = 0; i < VBI_CLAIMS; i++)
        if (i != 1) CHECK(strstr(c[i].rule, want) != NULL, "%s's rule states '%s': %s", c[i].id, want, c[i].rule);
    snprintf(want, sizeof want, "at most %g %%", 100 * VBI_CLAIM_SMALL_SPREAD);
    CHECK(strstr(c[1].rule, want) != NULL, "C2's rule states '%s': %s", want, c[1].rule);

    /* C1's statement lists a = 0, 9, 12, 15, 18 as its evidence uses them;
     * C2's rule lists the same; both name the grid this test feeds in */
    between(c[0].statement, "a = ", " m/s", listed, sizeof listed);
    between(c[0].evidence, "v0 = 10 m/s: a = ", " m/s", got, sizeof got);
    CHECK(strcmp(listed, "0, 9, 12, 15, 18") == 0 && strcmp(listed, got) == 0,
          "C1 states a = '%s' and judges a = '%s'", listed, got);
    between(c[1].rule, "over a = ", " m/s", got, sizeof got);
    CHECK(strcmp(listed, got) == 0, "C2's rule lists a = '%s'", got);
    between(c[1].statement, "At v0 = ", " m/s", listed, sizeof listed);
    CHECK(strcmp(listed, "30, 40") == 0 && strstr(c[1].evidence, "v0 = 30 m/s: a =") &&
              strstr(c[1].evidence, "v0 = 40 m/s: a ="),
          "C2 states v0 = '%s' and judges those series: %s", listed, c[1].evidence);
    between(c[2].statement, "v0 = ", " m/s", listed, sizeof listed);
    CHECK(strcmp(listed, "20, 30, 40") == 0, "C3 states v0 = '%s'", listed);
    for (int v = 20; v <= 40; v += 10) {
        snprintf(want, sizeof want, "v0 = %d m/s: |a| =", v);
        CHECK(strstr(c[2].evidence, want) != NULL, "C3 judges '%s': %s", want, c[2].evidence);
    }
    CHECK(strstr(c[3].statement, "a = +6 and -6 m/s") && strstr(c[3].evidence, "a = 6 m/s\u00b2: v0 =") &&
              strstr(c[3].evidence, "a = -6 m/s\u00b2: v0 ="),
          "C4 states and judges a = +6 and -6: %s | %s", c[3].statement, c[3].evidence);
    for (int i = 0; i < VBI_CLAIMS; i++) {
        snprintf(want, sizeof want, "C%d", i + 1);
        CHECK(strcmp(c[i].id, want) == 0, "claim %d is %s", i, c[i].id);
    }
}

int main(void)
{
    vbi_claim_point p[128];
    vbi_claim c[VBI_CLAIMS];

    vbi_claims_judge(p, grid(p, paper_world), c);
    for (int i = 0; i < VBI_CLAIMS; i++) expect(c, i, VBI_VERDICT_HOLDS, "paper");
    CHECK(strstr(c[0].evidence, "v0 = 10 m/s") && strstr(c[0].evidence, "rises at every step"),
          "C1 evidence names the series and its trend: %s", c[0].evidence);

    vbi_claims_judge(p, grid(p, contrary_world), c);
    for (int i = 0; i < VBI_CLAIMS; i++) expect(c, i, VBI_VERDICT_FAILS, "contrary");

    vbi_claims_judge(p, grid(p, mixed_world), c);
    expect(c, 0, VBI_VERDICT_PARTLY, "mixed");  /* v0 = 10 rises, v0 = 20 does not */
    expect(c, 1, VBI_VERDICT_FAILS, "mixed");   /* 0.9 mm per m/s^2: spreads ~ 30 % */
    expect(c, 2, VBI_VERDICT_PARTLY, "mixed");  /* falls overall, not at every step */
    expect(c, 3, VBI_VERDICT_PARTLY, "mixed");  /* a = -6 rises with v0; a = +6 only overall */

    /* steps below the tolerance count as flat, so a flat world does not hold */
    vbi_claim_point flat[5];
    for (int j = 0; j < 5; j++) flat[j] = (vbi_claim_point){10, 3.0 * j, MM * (40 + 1e-5 * j)};
    vbi_claims_judge(flat, 5, c);
    expect(c, 0, VBI_VERDICT_FAILS, "flat");
    expect(c, 2, VBI_VERDICT_UNTESTED, "flat"); /* no deceleration runs at all */
    expect(c, 3, VBI_VERDICT_UNTESTED, "flat");

    /* repeated (v0, a) pairs count once, the first kept; order does not matter */
    vbi_claim_point rep[4] = {{10, 9, 42 * MM}, {10, 0, 40 * MM}, {10, 9, 1 * MM}, {10, 18, 44 * MM}};
    vbi_claims_judge(rep, 4, c);
    expect(c, 0, VBI_VERDICT_HOLDS, "repeated");

    printed_rules_are_the_judged_ones();
    return TEST_RESULT();
}
