/* The DAF only where it means something (MODEL.md: the static reference is
 * the largest static mid-span deflection over every position of the
 * vehicle): a run that stops, or ends, before the vehicle reaches the static
 * peak position has no DAF and says why; one that passes it keeps its DAF. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "test_util.h"

static vbi_run_result run_case(const char *const *sets, vbi_model *m)
{
    vbi_case c;
    test_case(&c, sets);
    test_model(m, &c);
    vbi_run_result r;
    char err[VBI_ERRMSG_SIZE];
    vbi_status st = vbi_simulate_case(&c, m, NULL, 0, &r, err, sizeof err);
    CHECK(st == VBI_OK, "simulate: %s", err);
    return r;
}

/* Mid-span deflection under a unit load at x, written out again here:
 * x (3L^2 - 4x^2) / 48EI on the left half, mirrored. */
static double influence(double L, double EI, double x)
{
    if (x <= 0.0 || x >= L) return 0.0;
    if (x > 0.5 * L) x = L - x;
    return x * (3.0 * L * L - 4.0 * x * x) / (48.0 * EI);
}

/* The paper vehicle's static peak position by brute force: the front wheel
 * on a 1 mm grid, then on a 1 um grid around the best point. */
static void static_peak_position(void)
{
    const char *sets[] = {NULL};
    vbi_model m;
    vbi_case c;
    test_case(&c, sets);
    test_model(&m, &c);
    const vbi_wheel *rear = &m.wheel[0], *front = &m.wheel[1];
    double best = 0.0, at = 0.0;
    for (int pass = 0; pass < 2; pass++) {
        double lo = pass ? at - 1e-3 : 0.0, h = pass ? 1e-6 : 1e-3;
        int n = pass ? 2000 : (int)((m.span + 4.0) / h);
        for (int i = 0; i <= n; i++) {
            double x = lo + h * i;
            double f = front->static_load * influence(m.span, m.EI, x - front->offset) +
                       rear->static_load * influence(m.span, m.EI, x - rear->offset);
            if (f > best) { best = f; at = x; }
        }
    }
    vbi_static_peak p = vbi_static_midspan_peak(&m);
    printf("paper vehicle: static peak %.12g m with the front wheel at %.9g m (scan %.9g m)\n", p.w,
           p.x_front, at);
    CHECK_CLOSE(p.w, best, 1e-12, "static peak against the scan");
    CHECK(fabs(p.x_front - at) < 2e-6, "static peak position %.9g m, scan %.9g m", p.x_front, at);
    CHECK(p.x_front > 51.0 && p.x_front < 52.5, "the peak lies past mid-span (front wheel %.9g m)",
          p.x_front);
    vbi_model_free(&m);
}

static void braking_before_and_after_the_peak(void)
{
    /* 20 m/s at -4 m/s^2 stops after 50 m; the static peak has the front
     * wheel at ~51.84 m. At -3 m/s^2 it stops after 66.7 m. */
    const char *before[] = {"motion.v0=20", "motion.a=-4", NULL};
    const char *after[] = {"motion.v0=20", "motion.a=-3", NULL};
    vbi_model m;
    vbi_run_result r = run_case(before, &m);
    CHECK(isnan(r.daf), "stops at 50 m, before the peak: DAF n/a, got %g", r.daf);
    CHECK(strstr(r.daf_na_reason, "stops at x = 50 m") &&
              strstr(r.daf_na_reason, "static peak position x = 51.84 m"),
          "reason names the stop and the peak position: '%s'", r.daf_na_reason);
    CHECK(r.w_mid_max > 0.0 && r.w_static_max > 0.0, "the peak and the reference are still there");
    vbi_model_free(&m);

    r = run_case(after, &m);
    CHECK(isfinite(r.daf) && r.daf == r.w_mid_max / r.w_static_max,
          "stops at 66.7 m, past the peak: DAF %g = %g / %g", r.daf, r.w_mid_max, r.w_static_max);
    CHECK(r.daf_na_reason[0] == '\0', "no reason when the DAF is there: '%s'", r.daf_na_reason);
    CHECK(r.daf > 1.0 && r.daf < 1.5, "braking past the peak: DAF %g", r.daf);
    vbi_model_free(&m);
}

static void run_ending_before_the_peak(void)
{
    /* t_end = 2 s at 20 m/s: the front wheel is at 40 m when the run ends */
    const char *sets[] = {"motion.t_end=2", NULL};
    vbi_model m;
    vbi_run_result r = run_case(sets, &m);
    CHECK(isnan(r.daf) && strstr(r.daf_na_reason, "ends at x = 40 m"),
          "a run that ends at 40 m has no DAF: %g '%s'", r.daf, r.daf_na_reason);
    vbi_model_free(&m);
}

static void convoy_meets_its_first_peak(void)
{
    /* two paper vehicles 150 m apart give two equal static peaks; the run
     * ends with the lead at 120 m, the second not yet on the span: the
     * first peak has been seen, so the DAF stands */
    const char *convoy[] = {"vehicle.convoy=2", "vehicle.convoy_spacing=150", "motion.t_end=6", NULL};
    const char *single[] = {NULL};
    vbi_model m;
    vbi_run_result r = run_case(convoy, &m);
    vbi_static_peak p = vbi_static_midspan_peak(&m);
    vbi_model_free(&m);
    vbi_model one;
    vbi_case c;
    test_case(&c, single);
    test_model(&one, &c);
    vbi_static_peak q = vbi_static_midspan_peak(&one);
    vbi_model_free(&one);
    CHECK_CLOSE(p.w, q.w, 1e-12, "far apart, the convoy's static peak is one vehicle's");
    CHECK(fabs(p.x_front - q.x_front) < 1e-6, "the first of two equal peaks: %.9g m, alone %.9g m",
          p.x_front, q.x_front);
    CHECK(isfinite(r.daf) && r.daf_na_reason[0] == '\0', "convoy past its first peak: DAF %g '%s'",
          r.daf, r.daf_na_reason);
}

static void independent_vehicles_keep_their_daf(void)
{
    /* vehicles moving independently: the reference is over the run's own
     * times, so the run has always seen it, even when one of them stops */
    const char *sets[] = {"vehicle.east.front_start=-10", "vehicle.east.v0=20",
                          "vehicle.west.direction=-x", "vehicle.west.front_start=115",
                          "vehicle.west.v0=15", "vehicle.west.a=-3", NULL};
    vbi_model m;
    vbi_run_result r = run_case(sets, &m);
    vbi_static_peak p = vbi_static_midspan_peak(&m);
    CHECK(isnan(p.x_front), "independent vehicles: no peak position, got %g", p.x_front);
    CHECK(isfinite(r.daf) && r.daf_na_reason[0] == '\0', "two vehicles: DAF %g '%s'", r.daf,
          r.daf_na_reason);
    vbi_model_free(&m);
}

int main(void)
{
    static_peak_position();
    braking_before_and_after_the_peak();
    run_ending_before_the_peak();
    convoy_meets_its_first_peak();
    independent_vehicles_keep_their_daf();
    return test_report("test_daf");
}
