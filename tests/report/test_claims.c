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

    for (int i = 0; i < VBI_CLAIMS; i++)
        CHECK(c[i].rule && strlen(c[i].rule) > 40 && c[i].statement, "%s states its rule", c[i].id);
    return TEST_RESULT();
}
