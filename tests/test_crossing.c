/* Whole crossings of the paper vehicle: a parked vehicle settles to the
 * static modal solution, braking to a stop on the span, ERK against BDF. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "test_util.h"

#define MAX_ROWS 20000

/* What history.csv records of the lead vehicle: its motion by
 * vbi_model_kinematics, its axles and body from the sample's wheels and state. */
typedef struct recorded {
    const vbi_model *m;
    int n;
    double t[MAX_ROWS], x_front[MAX_ROWS], v[MAX_ROWS], a[MAX_ROWS], w[MAX_ROWS];
    double u_body[MAX_ROWS];
    double last_q[VBI_MAX_MODES], last_u[VBI_AXLES];
} recorded;

static int record(void *user, const vbi_sample *s, char *msg, size_t msgsz)
{
    recorded *rec = user;
    if (rec->n == MAX_ROWS) { snprintf(msg, msgsz, "too many rows"); return 1; }
    int i = rec->n++;
    const vbi_kinematics kin = vbi_model_kinematics(rec->m, s->t);
    const vbi_lead_axles lead = vbi_model_lead_axles(rec->m);
    rec->t[i] = s->t;
    rec->x_front[i] = kin.x[VBI_FRONT];
    rec->v[i] = kin.v;
    rec->a[i] = kin.a;
    rec->w[i] = s->w_mid;
    rec->u_body[i] = s->state[lead.body];
    for (int n = 0; n < s->modes; n++) rec->last_q[n] = s->q[n];
    for (int k = 0; k < VBI_AXLES; k++) rec->last_u[k] = s->wheels[lead.wheel[k]].mass_displacement;
    return 0;
}

static vbi_run_result run_case(const char *const *sets, recorded *rec, double step, vbi_model *m)
{
    vbi_case c;
    test_case(&c, sets);
    test_model(m, &c);
    vbi_run_result r;
    char err[VBI_ERRMSG_SIZE];
    if (rec) rec->m = m;
    vbi_sampler s = {.t0 = 0.0, .step = step, .fn = record, .user = rec};
    vbi_status st = vbi_simulate_case(&c, m, rec ? &s : NULL, rec ? 1 : 0, &r, err, sizeof err);
    CHECK(st == VBI_OK, "simulate: %s", err);
    return r;
}

static void parked_vehicle_settles(void)
{
    const char *sets[] = {"motion.v0=0", "motion.a=0", "motion.front_start=41.5",
                          "motion.t_end=60", "bridge.damping_ratio=0.2", "bridge.modes=7", NULL};
    recorded *rec = calloc(1, sizeof *rec);
    vbi_model m;
    run_case(sets, rec, 0.05, &m);
    double x[VBI_AXLES] = {41.5 - m.vehicle[0].length, 41.5};
    for (int n = 1; n <= m.modes; n++) {
        double q = 0.0;
        for (int i = 0; i < VBI_AXLES; i++)
            q += 2.0 * m.wheel[vbi_model_lead_axles(&m).wheel[i]].static_load * sin(n * M_PI * x[i] / m.span) /
                 (m.mass * m.span * m.omega[n - 1] * m.omega[n - 1]);
        CHECK(fabs(rec->last_q[n - 1] - q) <= 1e-6 * fabs(rec->last_q[0]) + 1e-7 * fabs(q),
              "parked: q_%d = %.10g, static modal solution %.10g", n, rec->last_q[n - 1], q);
    }
    /* the tyres carry the static loads again: each axle rests on the deck */
    for (int i = 0; i < VBI_AXLES; i++) {
        double deck = vbi_beam_deflection(&m, rec->last_q, x[i]);
        CHECK(fabs(rec->last_u[i] - deck) <= 1e-6 * fabs(deck), "parked: axle %d at %.10g, deck %.10g",
              i, rec->last_u[i], deck);
    }
    free(rec);
}

static void braking_to_a_stop_on_the_span(void)
{
    /* 20 m/s at -4 m/s^2: stops after 5 s and 50 m, on the span */
    const char *sets[] = {"motion.v0=20", "motion.a=-4", NULL};
    recorded *rec = calloc(1, sizeof *rec);
    vbi_model m;
    vbi_run_result r = run_case(sets, rec, 0.005, &m);
    double period = 2.0 * M_PI / m.omega[0];
    CHECK_CLOSE(r.t_stop, 5.0, 1e-14, "t_stop");
    CHECK_CLOSE(r.t_end, 5.0 + 3.0 * period, 1e-14, "run ends three periods after the stop");
    CHECK_CLOSE(rec->t[rec->n - 1], r.t_end, 1e-14, "last sample at t_end");
    bool kinematics_ok = true, continuous = true;
    double max_rate = 0.0;
    for (int i = 1; i < rec->n; i++)
        max_rate = fmax(max_rate, fabs(rec->w[i] - rec->w[i - 1]) / (rec->t[i] - rec->t[i - 1]));
    for (int i = 0; i < rec->n; i++) {
        double t = rec->t[i];
        double v = t < 5.0 ? 20.0 - 4.0 * t : 0.0;
        double x = t < 5.0 ? 20.0 * t - 2.0 * t * t : 50.0;
        if (fabs(rec->v[i] - v) > 1e-12 || fabs(rec->x_front[i] - x) > 1e-11 ||
            (t >= 5.0 && rec->a[i] != 0.0) || (t < 5.0 && rec->a[i] != -4.0))
            kinematics_ok = false;
        /* across the stop the deflection moves no faster than anywhere else */
        if (i > 0 && rec->t[i - 1] <= 5.0 && t >= 5.0 &&
            fabs(rec->w[i] - rec->w[i - 1]) > 1.01 * max_rate * (t - rec->t[i - 1]) + 1e-15)
            continuous = false;
    }
    CHECK(kinematics_ok, "braking: speed, position and acceleration follow MODEL.md, v = 0 after the stop");
    CHECK(continuous, "braking: deflection continuous across t_stop");
    /* parked afterwards, the beam vibrates about the static deflection of the parked vehicle */
    /* ...given by hand from MODEL.md's parked solution for the paper vehicle
     * at x_f = 50 m: q_n = 2 sum W_i phi_n(x_i) / (m L w_n^2), three modes */
    const double L = 100, mass = 15.3e3, EI = 1.72e11, g = 9.81, m_b = 32025, spacing = 3.624;
    const double W[2] = {(945 + m_b / 2) * g, (480 + m_b / 2) * g}, xs[2] = {50 - spacing, 50};
    double w_static = 0;
    for (int n = 1; n <= 3; n++) {
        double wn = pow(n * M_PI / L, 2) * sqrt(EI / mass), q = 0;
        for (int i = 0; i < 2; i++) q += 2 * W[i] * sin(n * M_PI * xs[i] / L) / (mass * L * wn * wn);
        w_static += q * sin(n * M_PI / 2);
    }
    double sum = 0;
    int count = 0;
    for (int i = 0; i < rec->n; i++)
        if (rec->t[i] >= 5.0) { sum += rec->w[i]; count++; }
    /* over the three fundamental periods after the stop the mean is the
     * static deflection (0.1 % off: the vehicle's own bounce), the peak above
     * it and below twice it (a load put down at once gives at most twice) */
    CHECK(count > 0 && fabs(sum / count - w_static) <= 0.01 * w_static,
          "braking: mean deflection after the stop %.6g m, parked static %.6g m", sum / count, w_static);
    CHECK(r.w_mid_max > w_static && r.w_mid_max < 2 * w_static, "braking: peak %.6g m, static %.6g m",
          r.w_mid_max, w_static);
    CHECK(isfinite(r.w_static_max), "braking: a finite static reference");
    CHECK(isnan(r.daf), "braking: stops at 50 m, before the static peak: DAF n/a (test_daf.c)");
    free(rec);
}

/* Speed profiles: a table that describes uniform braking gives the uniform
 * run; a time table stops, waits and drives on, with its events. */
static void speed_profiles(void)
{
    const char *uniform[] = {"motion.v0=20", "motion.a=-6", NULL};
    const char *by_time[] = {"motion.v0=20", "motion.profile=time_acceleration",
                             "motion.points=0:-6", NULL};
    const char *uniform4[] = {"motion.v0=20", "motion.a=-4", NULL};
    const char *by_position[] = {"motion.profile=position_speed", "motion.points=0:20, 50:0", NULL};
    vbi_model m;
    vbi_run_result a = run_case(uniform, NULL, 0.005, &m);
    vbi_run_result b = run_case(by_time, NULL, 0.005, &m);
    CHECK(a.w_mid_max == b.w_mid_max && a.t_stop == b.t_stop && a.steps == b.steps,
          "time table 0:-6 differs from uniform a = -6: %.15g vs %.15g", b.w_mid_max, a.w_mid_max);
    vbi_run_result c = run_case(uniform4, NULL, 0.005, &m);
    vbi_run_result d = run_case(by_position, NULL, 0.005, &m);
    CHECK_CLOSE(d.w_mid_max, c.w_mid_max, 1e-12, "position table 0:20, 50:0 against a = -4");
    CHECK_CLOSE(d.t_stop, 5.0, 1e-14, "position table stops at 2 dx / v");
    /* a table ending at rest stops where it says, whatever the rounding of
     * v^2 + 2 a dx (this one rounds it below zero) */
    const char *to_rest[] = {"motion.front_start=-10", "motion.profile=position_speed",
                             "motion.points=-10:21, 59.6:0", NULL};
    vbi_run_result e = run_case(to_rest, NULL, 0.005, &m);
    CHECK_CLOSE(e.t_stop, 2.0 * 69.6 / 21.0, 1e-13, "table -10:21, 59.6:0 stops at 2 dx / v");
    CHECK_CLOSE(vbi_model_kinematics(&m, e.t_end).x[VBI_FRONT], 59.6, 1e-13, "and stays at 59.6 m");

    const char *stop_and_go[] = {"motion.v0=20", "motion.profile=time_acceleration",
                                 "motion.points=0:-4, 10:2", NULL};
    recorded *rec = calloc(1, sizeof *rec);
    vbi_run_result r = run_case(stop_and_go, rec, 0.005, &m);
    bool events = false, five = false, ten = false;
    for (int i = 0; i < m.n_events; i++) {
        five |= fabs(m.event_time[i] - 5.0) < 1e-12;
        ten |= fabs(m.event_time[i] - 10.0) < 1e-12;
    }
    events = five && ten;
    CHECK(events, "events at the stop (5 s) and the restart (10 s)");
    CHECK(!isfinite(r.t_stop) || isnan(r.t_stop), "drives on: no final stop");
    CHECK_CLOSE(r.t_end, 10.0 + sqrt(100.0 + 3.624 - 50.0), 1e-12, "rear exit after the restart");
    bool kinematics_ok = true;
    for (int i = 0; i < rec->n; i++) {
        double t = rec->t[i], x, v, acc;
        if (t < 5.0) { x = 20.0 * t - 2.0 * t * t; v = 20.0 - 4.0 * t; acc = -4.0; }
        else if (t < 10.0) { x = 50.0; v = 0.0; acc = 0.0; }
        else { x = 50.0 + (t - 10.0) * (t - 10.0); v = 2.0 * (t - 10.0); acc = 2.0; }
        if (fabs(rec->x_front[i] - x) > 1e-10 || fabs(rec->v[i] - v) > 1e-12 || rec->a[i] != acc)
            kinematics_ok = false;
    }
    CHECK(kinematics_ok, "stop-and-go kinematics: brake to 50 m, wait, accelerate at 2 m/s^2");
    free(rec);
}

static void erk_and_bdf_agree(void)
{
    const char *erk[] = {"solver.method=erk", NULL};
    const char *bdf[] = {"solver.method=bdf", NULL};
    vbi_model m;
    vbi_run_result a = run_case(erk, NULL, 0.005, &m);
    vbi_run_result b = run_case(bdf, NULL, 0.005, &m);
    printf("paper case: erk peak %.10g m at %.6f s (%ld steps), bdf %.10g m at %.6f s (%ld steps)\n",
           a.w_mid_max, a.t_at_max, a.steps, b.w_mid_max, b.t_at_max, b.steps);
    CHECK_CLOSE(b.w_mid_max, a.w_mid_max, 1e-5, "peak, bdf vs erk");
    CHECK(fabs(a.t_at_max - b.t_at_max) < 1e-3, "time of peak: erk %.9g, bdf %.9g", a.t_at_max,
          b.t_at_max);
}

static void erk_tables_agree(void)
{
    const char *dp[] = {"bridge.modes=30", "solver.erk_table=dormand_prince", NULL};
    const char *zv[] = {"bridge.modes=30", "solver.erk_table=zonneveld", NULL};
    vbi_model m;
    vbi_run_result a = run_case(dp, NULL, 0.005, &m);
    vbi_run_result b = run_case(zv, NULL, 0.005, &m);
    printf("30 modes: Dormand-Prince peak %.10g m (%ld steps), Zonneveld %.10g m (%ld steps)\n",
           a.w_mid_max, a.steps, b.w_mid_max, b.steps);
    CHECK_CLOSE(b.w_mid_max, a.w_mid_max, 1e-5, "peak, Zonneveld vs Dormand-Prince");
}

static void peak_is_refined_between_samples(void)
{
    /* the refined peak is at least every sampled value and beats a coarse grid */
    const char *sets[] = {NULL};
    recorded *rec = calloc(1, sizeof *rec);
    vbi_model m;
    vbi_run_result r = run_case(sets, rec, 0.05, &m);
    double sampled = 0.0;
    for (int i = 0; i < rec->n; i++) sampled = fmax(sampled, rec->w[i]);
    CHECK(r.w_mid_max >= sampled, "refined peak %.12g below a sample %.12g", r.w_mid_max, sampled);
    vbi_run_result fine = run_case(sets, NULL, 0.05, &m);
    CHECK(fine.w_mid_max == r.w_mid_max, "peak does not depend on the sampling grid");
    free(rec);
}

static void deterministic(void)
{
    const char *sets[] = {"motion.a=3", NULL};
    vbi_model m;
    vbi_run_result a = run_case(sets, NULL, 0.005, &m);
    vbi_run_result b = run_case(sets, NULL, 0.005, &m);
    CHECK(a.w_mid_max == b.w_mid_max && a.steps == b.steps, "two runs of one case differ");
}

int main(void)
{
    parked_vehicle_settles();
    braking_to_a_stop_on_the_span();
    erk_and_bdf_agree();
    speed_profiles();
    erk_tables_agree();
    peak_is_refined_between_samples();
    deterministic();
    return test_report("test_crossing");
}
