/* Known answers for constant moving forces (MODEL.md "Checks with known answers"):
 * Fryba's closed form at constant speed, his DAF table, and the static reference. */
#include <math.h>
#include <stdio.h>

#include "test_util.h"

/* Fryba: one force P entering at t = 0 at constant speed v, undamped beam:
 * q_n = 2P/(mL(w^2 - W^2)) (sin W t - (W/w) sin w t), W = n pi v / L, while on
 * the span; free vibration from its exit on. Returns q_n at time t (t < 0: 0). */
static double fryba_mode(const vbi_model *m, double P, double v, int n, double t)
{
    if (t <= 0.0) return 0.0;
    double w = m->omega[n - 1], W = n * M_PI * v / m->span;
    double amp = 2.0 * P / (m->mass * m->span * (w * w - W * W));
    double t_exit = m->span / v;
    if (t <= t_exit) return amp * (sin(W * t) - W / w * sin(w * t));
    double q_e = amp * (sin(W * t_exit) - W / w * sin(w * t_exit));
    double qd_e = amp * W * (cos(W * t_exit) - cos(w * t_exit));
    double tau = t - t_exit;
    return q_e * cos(w * tau) + qd_e / w * sin(w * tau);
}

typedef struct fryba_check {
    const vbi_model *m;
    double v;
    double max_error, max_w;
} fryba_check;

static int compare_sample(void *user, const vbi_sample *s, char *msg, size_t msgsz)
{
    (void)msg; (void)msgsz;
    fryba_check *fc = user;
    const vbi_model *m = fc->m;
    double delay = m->vehicle[0].length / fc->v; /* the rear force enters later */
    double w = 0.0;
    for (int n = 1; n <= m->modes; n++) {
        double q = fryba_mode(m, m->wheel[vbi_model_lead_axles(m).wheel[VBI_FRONT]].static_load, fc->v, n, s->t) +
                   fryba_mode(m, m->wheel[vbi_model_lead_axles(m).wheel[VBI_REAR]].static_load, fc->v, n, s->t - delay);
        w += q * sin(n * M_PI * 0.5);
    }
    fc->max_error = fmax(fc->max_error, fabs(s->w_mid - w));
    fc->max_w = fmax(fc->max_w, fabs(w));
    return 0;
}

static void closed_form_at_constant_speed(vbi_method method)
{
    const char *sets[] = {"vehicle.rear_tyre_stiffness=0", "vehicle.front_tyre_stiffness=0",
                          "motion.v0=25", "motion.a=0", "bridge.modes=5", "solver.rtol=1e-11",
                          "solver.atol=1e-15", "motion.t_end=6",
                          method == VBI_METHOD_ERK ? "solver.method=erk" : "solver.method=bdf",
                          NULL};
    vbi_case c;
    vbi_model m;
    test_case(&c, sets);
    test_model(&m, &c);
    fryba_check fc = {.m = &m, .v = 25.0};
    vbi_sampler s = {.t0 = 0.0, .step = 0.01, .fn = compare_sample, .user = &fc};
    vbi_run_result r;
    char err[VBI_ERRMSG_SIZE];
    vbi_status st = vbi_simulate_case(&c, &m, &s, 1, &r, err, sizeof err);
    CHECK(st == VBI_OK, "simulate: %s", err);
    double rel = fc.max_error / fc.max_w;
    printf("Fryba closed form (%s): max |w - w_exact| / max |w| = %.3g over %ld steps\n",
           method == VBI_METHOD_ERK ? "erk" : "bdf", rel, r.steps);
    CHECK(rel <= 1e-6, "closed form: relative error %.3g > 1e-6", rel);
}

/* DAF of one constant force with 50 modes: the peak over the crossing and one
 * fundamental period after it, over P L^3 / 48 EI. Two forces a micrometre
 * apart stand for one. */
static double fryba_daf(double alpha, double zeta)
{
    char v0[64], t_end[64], ratio[64];
    vbi_case c;
    vbi_model m;
    const char *probe[] = {"bridge.modes=50", NULL};
    test_case(&c, probe);
    test_model(&m, &c);
    double f1 = m.omega[0] / (2.0 * M_PI);
    double v = alpha * 2.0 * f1 * c.bridge.span;
    snprintf(v0, sizeof v0, "motion.v0=%.17g", v);
    snprintf(t_end, sizeof t_end, "motion.t_end=%.17g", (c.bridge.span + 1e-6) / v + 1.0 / f1);
    snprintf(ratio, sizeof ratio, "bridge.damping_ratio=%.17g", zeta);
    const char *sets[] = {"vehicle.rear_tyre_stiffness=0", "vehicle.front_tyre_stiffness=0",
                          "vehicle.axle_spacing=1e-6", "bridge.modes=50", "motion.a=0",
                          v0, t_end, ratio, "solver.rtol=1e-8", NULL};
    test_case(&c, sets);
    test_model(&m, &c);
    vbi_run_result r;
    char err[VBI_ERRMSG_SIZE];
    vbi_status st = vbi_simulate_case(&c, &m, NULL, 0, &r, err, sizeof err);
    CHECK(st == VBI_OK, "simulate: %s", err);
    double P = m.wheel[vbi_model_lead_axles(&m).wheel[VBI_REAR]].static_load + m.wheel[vbi_model_lead_axles(&m).wheel[VBI_FRONT]].static_load;
    double L = c.bridge.span;
    double w_ref = P * L * L * L / (48.0 * c.bridge.EI);
    /* with the axles together, the static reference is the same number */
    CHECK_CLOSE(r.w_static_max, w_ref, 1e-6, "static reference of one force at mid-span");
    return r.w_mid_max / w_ref;
}

static void daf_table(void)
{
    const double alpha[] = {0.1, 0.2, 0.5, 0.618, 1.0, 2.0};
    const double undamped[] = {1.0965, 1.0653, 1.7054, 1.7317, 1.5481, 0.9489};
    const double damped[] = {1.0680, 1.0481, 1.6592, 1.6820, 1.5007, 0.9157};
    for (int i = 0; i < 6; i++) {
        double d0 = fryba_daf(alpha[i], 0.0), d2 = fryba_daf(alpha[i], 0.02);
        printf("alpha %-5g DAF %.4f (table %.4f)   zeta 0.02: %.4f (table %.4f)\n", alpha[i], d0,
               undamped[i], d2, damped[i]);
        CHECK_CLOSE(d0, undamped[i], 3e-3, "Fryba DAF, undamped");
        CHECK_CLOSE(d2, damped[i], 3e-3, "Fryba DAF, zeta = 0.02");
    }
}

/* MODEL.md's static reference for two axles, against a brute-force scan of
 * the influence line w(xi) = P xi (3L^2 - 4xi^2) / 48EI over load positions. */
static void static_reference_two_axles(void)
{
    const char *sets[] = {"vehicle.axle_spacing=7.5", "vehicle.cg_to_rear=2.5", NULL};
    vbi_case c;
    vbi_model m;
    test_case(&c, sets);
    test_model(&m, &c);
    double L = m.span, best = 0.0;
    for (long k = 0; k <= 2000000; k++) {
        double xf = (L + m.vehicle[0].length) * (double)k / 2000000.0, w = 0.0;
        double x[2] = {xf - m.vehicle[0].length, xf};
        for (int i = 0; i < 2; i++) {
            if (x[i] <= 0.0 || x[i] >= L) continue;
            double xi = x[i] <= 0.5 * L ? x[i] : L - x[i];
            w += m.wheel[vbi_model_lead_axles(&m).wheel[i]].static_load * xi * (3.0 * L * L - 4.0 * xi * xi) / (48.0 * m.EI);
        }
        best = fmax(best, w);
    }
    double ref = vbi_static_midspan_max(&m);
    CHECK(ref >= best * (1.0 - 1e-15), "static reference %.15g below a scanned value %.15g", ref, best);
    CHECK_CLOSE(ref, best, 1e-9, "static reference of two axles against a scan");
}

int main(void)
{
    static_reference_two_axles();
    closed_form_at_constant_speed(VBI_METHOD_ERK);
    closed_form_at_constant_speed(VBI_METHOD_BDF);
    daf_table();
    return test_report("test_moving_force");
}
