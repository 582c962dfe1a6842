/* The vehicle library against its limits and against independent answers:
 * a stiff-tyred quarter car is a sprung mass, a stiff sprung mass is a moving
 * mass (integrated here on its own), a half car without pitch coupling is two
 * quarter cars, and moving forces superpose. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "vbi/solver.h"

#define MAX_ROWS 50000

/* What a run leaves behind, sampled every `step`. */
typedef struct trace {
    int n;
    int body; /* the lead vehicle's body coordinate, or -1 */
    double t[MAX_ROWS], w_mid[MAX_ROWS], u_body[MAX_ROWS], P[MAX_ROWS];
    double P_last[MAX_ROWS]; /* the last wheel's (the lead's front) */
} trace;

static int record(void *user, const vbi_sample *s, char *msg, size_t msgsz)
{
    (void)msg; (void)msgsz;
    trace *tr = user;
    if (tr->n == MAX_ROWS) return 0;
    tr->t[tr->n] = s->t;
    tr->w_mid[tr->n] = s->w_mid;
    tr->u_body[tr->n] = tr->body >= 0 ? s->state[tr->body] : 0.0;
    tr->P[tr->n] = s->wheels[0].contact_force;
    tr->P_last[tr->n] = s->wheels[s->n_wheels - 1].contact_force;
    tr->n++;
    return 0;
}

/* Length of "section" in "section.key=value" (the section may hold a dot). */
static int section_length(const char *set)
{
    const char *dot = strchr(set, '=');
    while (dot > set && *dot != '.') dot--;
    return (int)(dot - set);
}

/* The case of "section.key=value" lines, written as an INI file so that
 * [vehicle.NAME] sections are read as a user's file would be. */
static void load_sets(vbi_case *c, const char *const *sets)
{
    char path[] = "/tmp/vbi-test-vehicles-XXXXXX";
    int fd = mkstemp(path);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!f) { perror("mkstemp"); exit(2); }
    /* each section once, with its keys in the order given */
    for (int i = 0; sets[i]; i++) {
        int len = section_length(sets[i]);
        bool seen = false;
        for (int j = 0; j < i && !seen; j++)
            seen = section_length(sets[j]) == len && strncmp(sets[j], sets[i], (size_t)len) == 0;
        if (seen) continue;
        fprintf(f, "[%.*s]\n", len, sets[i]);
        for (int j = i; sets[j]; j++)
            if (section_length(sets[j]) == len && strncmp(sets[j], sets[i], (size_t)len) == 0)
                fprintf(f, "%s\n", sets[j] + len + 1);
    }
    fclose(f);
    char err[VBI_ERRMSG_SIZE];
    vbi_case_defaults(c);
    if (vbi_case_load(c, path, err, sizeof err) || vbi_case_validate(c, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        exit(2);
    }
    remove(path);
}

static void run(const char *const *sets, double step, trace *tr, vbi_run_result *r)
{
    vbi_case c;
    vbi_model m;
    char err[VBI_ERRMSG_SIZE];
    load_sets(&c, sets);
    test_model(&m, &c);
    tr->n = 0;
    tr->body = m.vehicle[0].body;
    vbi_sampler s = {.t0 = 0.0, .step = step, .fn = record, .user = tr};
    vbi_run_result own;
    if (vbi_simulate_case(&c, &m, &s, 1, r ? r : &own, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        exit(2);
    }
    vbi_model_free(&m);
}

static double max_abs(const double *a, int n)
{
    double mx = 0.0;
    for (int i = 0; i < n; i++) mx = fmax(mx, fabs(a[i]));
    return mx;
}

/* max |a - b| over max |b|, on the common rows */
static double relative_gap(const double *a, const double *b, int n)
{
    double gap = 0.0;
    for (int i = 0; i < n; i++) gap = fmax(gap, fabs(a[i] - b[i]));
    return gap / max_abs(b, n);
}

/* ---- quarter car -> sprung mass --------------------------------------------- */

static void quarter_car_with_stiff_tyre_is_a_sprung_mass(void)
{
    static trace quarter, sprung;
    const char *common[] = {"bridge.modes=5", "motion.v0=20", "motion.a=-1",
                            "vehicle.suspension_stiffness=6.5e5",
                            "vehicle.suspension_damping=4e4", NULL};
    const char *q[16], *s[16];
    int k = 0;
    for (; common[k]; k++) q[k] = s[k] = common[k];
    q[k] = "vehicle.model=quarter_car";
    q[k + 1] = "vehicle.axle_mass=3";
    q[k + 2] = "vehicle.tyre_stiffness=1e9";
    q[k + 3] = "vehicle.tyre_damping=0";
    q[k + 4] = NULL;
    s[k] = "vehicle.model=sprung_mass";
    s[k + 1] = NULL;
    run(q, 0.01, &quarter, NULL);
    run(s, 0.01, &sprung, NULL);
    CHECK(quarter.n == sprung.n, "same rows: %d vs %d", quarter.n, sprung.n);
    double gap_w = relative_gap(quarter.w_mid, sprung.w_mid, sprung.n);
    double gap_u = relative_gap(quarter.u_body, sprung.u_body, sprung.n);
    printf("quarter car (axle 3 kg, tyre 1e9 N/m) vs sprung mass: w_mid %.3g, u_body %.3g\n",
           gap_w, gap_u);
    CHECK(gap_w < 1e-3, "quarter car -> sprung mass, w_mid gap %.3g", gap_w);
    CHECK(gap_u < 1e-3, "quarter car -> sprung mass, u_body gap %.3g", gap_u);
    /* the limit is not trivial: a soft tyre changes the answer */
    static trace soft;
    q[k + 2] = "vehicle.tyre_stiffness=2e5";
    run(q, 0.01, &soft, NULL);
    double gap_soft = relative_gap(soft.u_body, sprung.u_body, sprung.n);
    CHECK(gap_soft > 100 * gap_u, "a soft tyre should differ: %.3g", gap_soft);
}

/* ---- sprung mass -> moving mass (independent integration) -------------------- */

/* A mass riding the deck: u = Y(x(t), t), P = m (g - d2u/dt2). With
 * phi = phi(x): (I + alpha m phi phi^T) q'' = b, solved by Sherman-Morrison. */
typedef struct moving_mass {
    int N;
    double L, EI, mu, mass, g, x0, v0, a;
    double omega[16];
} moving_mass;

static void moving_mass_rhs(const moving_mass *mm, double t, const double *y, double *dy)
{
    const int N = mm->N;
    const double *q = y, *qd = y + N;
    double x = mm->x0 + mm->v0 * t + 0.5 * mm->a * t * t, v = mm->v0 + mm->a * t;
    double alpha = 2.0 / (mm->mu * mm->L);
    double phi[16], known = 0.0;
    for (int n = 0; n < N; n++) {
        double k = (n + 1) * M_PI / mm->L;
        phi[n] = sin(k * x);
        double slope = k * cos(k * x), curvature = -k * k * sin(k * x);
        known += 2.0 * v * slope * qd[n] + v * v * curvature * q[n] + mm->a * slope * q[n];
    }
    double b[16], phi_b = 0.0, phi_phi = 0.0;
    for (int n = 0; n < N; n++) {
        b[n] = -mm->omega[n] * mm->omega[n] * q[n] + alpha * phi[n] * mm->mass * (mm->g - known);
        phi_b += phi[n] * b[n];
        phi_phi += phi[n] * phi[n];
    }
    double c = alpha * mm->mass * phi_b / (1.0 + alpha * mm->mass * phi_phi);
    for (int n = 0; n < N; n++) {
        dy[n] = qd[n];
        dy[N + n] = b[n] - c * phi[n];
    }
}

/* Classical RK4 with a fixed step; mid-span deflection every `every` steps. */
static int moving_mass_history(const moving_mass *mm, double t_end, double h, int every,
                               double *w_mid)
{
    const int N = mm->N, n = 2 * N;
    double y[32] = {0}, k1[32], k2[32], k3[32], k4[32], tmp[32];
    long steps = lround(t_end / h);
    int rows = 0;
    for (long i = 0; i <= steps; i++) {
        if (i % every == 0 && rows < MAX_ROWS) {
            double w = 0.0;
            for (int j = 0; j < N; j++) w += sin((j + 1) * M_PI * 0.5) * y[j];
            w_mid[rows++] = w;
        }
        if (i == steps) break;
        double t = i * h;
        moving_mass_rhs(mm, t, y, k1);
        for (int j = 0; j < n; j++) tmp[j] = y[j] + 0.5 * h * k1[j];
        moving_mass_rhs(mm, t + 0.5 * h, tmp, k2);
        for (int j = 0; j < n; j++) tmp[j] = y[j] + 0.5 * h * k2[j];
        moving_mass_rhs(mm, t + 0.5 * h, tmp, k3);
        for (int j = 0; j < n; j++) tmp[j] = y[j] + h * k3[j];
        moving_mass_rhs(mm, t + h, tmp, k4);
        for (int j = 0; j < n; j++) y[j] += h / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    return rows;
}

static void stiff_sprung_mass_is_a_moving_mass(void)
{
    /* a light bridge (mass ratio 0.21) so the inertia of the mass matters */
    const char *sets[] = {"bridge.mass=1500", "bridge.modes=4", "motion.v0=25", "motion.a=-2",
                          "physics.slope_traction=false", "vehicle.model=sprung_mass",
                          "vehicle.suspension_stiffness=1e10", "vehicle.suspension_damping=2e7",
                          "motion.t_end=5", NULL};
    static trace sprung, force;
    run(sets, 0.01, &sprung, NULL);
    vbi_case c;
    vbi_model m;
    load_sets(&c, sets);
    test_model(&m, &c);
    moving_mass mm = {.N = 4, .L = c.bridge.span, .EI = c.bridge.EI, .mu = c.bridge.mass,
                      .mass = c.vehicle.body_mass, .g = c.physics.gravity, .x0 = 0.0,
                      .v0 = 25.0, .a = -2.0};
    for (int n = 0; n < mm.N; n++) mm.omega[n] = m.omega[n];
    vbi_model_free(&m);
    static double w_mm[MAX_ROWS];
    int rows = moving_mass_history(&mm, 5.0, 1e-4, 100, w_mm);
    CHECK(rows == sprung.n, "rows %d vs %d", rows, sprung.n);
    double gap = relative_gap(sprung.w_mid, w_mm, rows);
    /* the moving force: the same weight without its inertia */
    const char *force_sets[] = {"bridge.mass=1500", "bridge.modes=4", "motion.v0=25",
                                "motion.a=-2", "physics.slope_traction=false",
                                "vehicle.model=moving_force", "motion.t_end=5", NULL};
    run(force_sets, 0.01, &force, NULL);
    double inertia = relative_gap(force.w_mid, w_mm, rows);
    printf("sprung mass (1e10 N/m) vs moving mass: %.3g; moving force vs moving mass: %.3g\n",
           gap, inertia);
    CHECK(gap < 2e-3, "stiff sprung mass -> moving mass gap %.3g", gap);
    CHECK(inertia > 10 * gap, "the mass's inertia should matter: %.3g", inertia);
}

/* ---- half car without pitch coupling = two quarter cars ---------------------- */

static void half_car_without_pitch_coupling_is_two_quarter_cars(void)
{
    /* d_r = d_f = lambda/2 and I = m_b (lambda/2)^2: the body is two point
     * masses m_b/2 over the axles, each a quarter car of its own */
    const double lambda = 3.624, mb = 32025.0;
    char inertia[64], half_body[64], rear_start[64];
    snprintf(inertia, sizeof inertia, "vehicle.pitch_inertia=%.17g", mb * 0.25 * lambda * lambda);
    snprintf(half_body, sizeof half_body, "%.17g", 0.5 * mb);
    snprintf(rear_start, sizeof rear_start, "vehicle.r.front_start=%.17g", -lambda);
    char rb[96], fb[96];
    snprintf(rb, sizeof rb, "vehicle.r.body_mass=%s", half_body);
    snprintf(fb, sizeof fb, "vehicle.f.body_mass=%s", half_body);
    const char *half[] = {inertia, "vehicle.rear_tyre_damping=3000", "motion.a=-3", NULL};
    const char *two[] = {"vehicle.r.model=quarter_car", rb, "vehicle.r.axle_mass=945",
                         "vehicle.r.suspension_stiffness=4.8e5",
                         "vehicle.r.suspension_damping=1.4e4", "vehicle.r.tyre_stiffness=1.9e6",
                         "vehicle.r.tyre_damping=3000", rear_start, "vehicle.r.a=-3",
                         "vehicle.f.model=quarter_car", fb, "vehicle.f.axle_mass=480",
                         "vehicle.f.suspension_stiffness=1.7e5",
                         "vehicle.f.suspension_damping=1.7e5", "vehicle.f.tyre_stiffness=9.5e5",
                         "vehicle.f.tyre_damping=0", "vehicle.f.front_start=0", "vehicle.f.a=-3",
                         NULL};
    static trace h, q;
    vbi_run_result rh, rq;
    run(half, 0.01, &h, &rh);
    run(two, 0.01, &q, &rq);
    double gap = relative_gap(q.w_mid, h.w_mid, h.n);
    printf("half car without pitch coupling vs two quarter cars: w_mid %.3g, peak %.12g vs %.12g\n",
           gap, rq.w_mid_max, rh.w_mid_max);
    CHECK(h.n == q.n, "rows %d vs %d", h.n, q.n);
    CHECK(gap < 1e-6, "half car = two quarter cars: gap %.3g", gap);
    CHECK_CLOSE(rq.w_mid_max, rh.w_mid_max, 1e-7, "peak");
    CHECK_CLOSE(rq.w_static_max, rh.w_static_max, 1e-9, "static reference");
}

/* ---- superposition ------------------------------------------------------------- */

static void moving_forces_superpose(void)
{
    /* linear and uncoupled: two forces in opposite directions add up exactly
     * (without the traction's vertical component, which reads the deck's
     * slope under a, so b would change a's force) */
    const char *both[] = {"physics.slope_traction=false", "vehicle.a.model=moving_force", "vehicle.a.v0=20", "vehicle.a.a=1",
                          "vehicle.b.model=moving_force", "vehicle.b.body_mass=12000",
                          "vehicle.b.direction=-x", "vehicle.b.front_start=100",
                          "vehicle.b.v0=15", "motion.t_end=6", NULL};
    const char *a[] = {"physics.slope_traction=false", "vehicle.model=moving_force", "motion.v0=20", "motion.a=1",
                       "motion.t_end=6", NULL};
    const char *b[] = {"physics.slope_traction=false", "vehicle.model=moving_force", "vehicle.body_mass=12000",
                       "vehicle.direction=-x", "motion.front_start=100", "motion.v0=15",
                       "motion.t_end=6", NULL};
    static trace tab, ta, tb;
    run(both, 0.01, &tab, NULL);
    run(a, 0.01, &ta, NULL);
    run(b, 0.01, &tb, NULL);
    static double sum[MAX_ROWS];
    for (int i = 0; i < ta.n; i++) sum[i] = ta.w_mid[i] + tb.w_mid[i];
    double gap = relative_gap(tab.w_mid, sum, ta.n);
    printf("two moving forces vs the sum of single runs: %.3g\n", gap);
    CHECK(tab.n == ta.n && ta.n == tb.n, "rows");
    CHECK(gap < 1e-6, "superposition of moving forces: %.3g", gap);
    CHECK(max_abs(tb.w_mid, tb.n) > 0.1 * max_abs(ta.w_mid, ta.n), "b loads the beam");
}

static void vehicles_far_apart_superpose_until_the_second_enters(void)
{
    /* the second half car starts 150 m behind: until it enters, the two-vehicle
     * run is the first's run plus the second's (a beam untouched by it) */
    const char *both[] = {"vehicle.one.v0=20", "vehicle.two.v0=20",
                          "vehicle.two.front_start=-150", NULL};
    const char *one[] = {"motion.v0=20", "motion.t_end=12.5", NULL};
    const char *two[] = {"motion.v0=20", "motion.front_start=-150", "motion.t_end=12.5", NULL};
    static trace tab, t1, t2;
    run(both, 0.01, &tab, NULL);
    run(one, 0.01, &t1, NULL);
    run(two, 0.01, &t2, NULL);
    int before = (int)(7.5 / 0.01); /* the second enters at 150 / 20 = 7.5 s */
    double gap = 0.0;
    for (int i = 0; i < before; i++) gap = fmax(gap, fabs(tab.w_mid[i] - (t1.w_mid[i] + t2.w_mid[i])));
    gap /= max_abs(t1.w_mid, before);
    printf("two half cars 150 m apart, before the second enters: %.3g\n", gap);
    CHECK(gap < 1e-6, "superposition before the second vehicle enters: %.3g", gap);
    /* and the second vehicle does change the response once on */
    double after = 0.0;
    for (int i = before + 50; i < t1.n && i < tab.n; i++) after = fmax(after, fabs(tab.w_mid[i] - t1.w_mid[i]));
    CHECK(after > 0.1 * max_abs(t1.w_mid, t1.n), "the second vehicle loads the beam: %.3g", after);
}

/* ---- on the road ----------------------------------------------------------- */

/* A damped sprung mass driven by a sine road at frequency w: in steady state
 * |u| / |z| = sqrt(k^2 + (c w)^2) / sqrt((k - m w^2)^2 + (c w)^2), the
 * textbook base-excitation transmissibility; the damper sees v z_road'. */
static void sprung_mass_on_a_sine_road_follows_its_transmissibility(void)
{
    const double m = 5750, k = 1.595e6, c = 2e4, v = 20, amplitude = 0.01;
    const double wavelengths[] = {20.0, 2.0 * M_PI * v / sqrt(k / m), 3.0};
    for (int i = 0; i < 3; i++) {
        char wl[64];
        snprintf(wl, sizeof wl, "road.wavelength=%.17g", wavelengths[i]);
        /* all on the approach road: the beam plays no part */
        const char *sets[] = {"vehicle.model=sprung_mass", "vehicle.body_mass=5750",
                              "vehicle.suspension_stiffness=1.595e6",
                              "vehicle.suspension_damping=2e4", "motion.front_start=-2000",
                              "motion.v0=20", "motion.t_end=40", "road.profile=sine",
                              "road.start=-2000", "road.length=1900", "road.amplitude=0.01", wl,
                              "output.step=0.001", NULL};
        static trace tr;
        run(sets, 0.001, &tr, NULL);
        double w = 2.0 * M_PI * v / wavelengths[i];
        double expected = amplitude * sqrt((k * k + c * c * w * w) /
                                           ((k - m * w * w) * (k - m * w * w) + c * c * w * w));
        double seen = 0.0;
        for (int j = tr.n / 2; j < tr.n; j++) seen = fmax(seen, fabs(tr.u_body[j]));
        printf("sprung mass on a sine road, wavelength %.3g m: amplitude %.6e vs %.6e\n",
               wavelengths[i], seen, expected);
        /* sampled every 1 ms the crest is missed by at most (w dt / 2)^2 / 2 = 2.2e-4 */
        CHECK_CLOSE(seen, expected, 5e-4, "steady-state amplitude");
    }
}

/* The same seed gives the same rough road and run; another seed another. */
static void iso_roads_are_seeded(void)
{
    const char *a[] = {"road.profile=iso8608", "road.class=C", "road.seed=7", "bridge.modes=5", NULL};
    const char *b[] = {"road.profile=iso8608", "road.class=C", "road.seed=8", "bridge.modes=5", NULL};
    static trace t1, t2, t3;
    run(a, 0.01, &t1, NULL);
    run(a, 0.01, &t2, NULL);
    run(b, 0.01, &t3, NULL);
    bool same = t1.n == t2.n && memcmp(t1.P, t2.P, sizeof t1.P[0] * (size_t)t1.n) == 0 &&
                memcmp(t1.w_mid, t2.w_mid, sizeof t1.w_mid[0] * (size_t)t1.n) == 0;
    CHECK(same, "two runs with road.seed = 7 differ");
    double gap = relative_gap(t3.P, t1.P, t1.n < t3.n ? t1.n : t3.n);
    CHECK(gap > 1e-3, "road.seed = 8 gives the same contact forces as 7 (%.3g)", gap);
    /* and the roughness does load the wheels: P varies well beyond the smooth run's */
    const char *smooth[] = {"bridge.modes=5", NULL};
    static trace t0;
    run(smooth, 0.01, &t0, NULL);
    double spread_rough = 0.0, spread_smooth = 0.0;
    for (int i = 0; i < t1.n; i++) spread_rough = fmax(spread_rough, fabs(t1.P[i] - t1.P[0]));
    for (int i = 0; i < t0.n; i++) spread_smooth = fmax(spread_smooth, fabs(t0.P[i] - t0.P[0]));
    printf("ISO class C: contact force spread %.3g kN (smooth %.3g kN)\n", 1e-3 * spread_rough,
           1e-3 * spread_smooth);
    CHECK(spread_rough > 3 * spread_smooth, "class C spread %.3g vs smooth %.3g", spread_rough, spread_smooth);
}

/* A file profile sampling a sine reproduces the sine profile's run. */
static void file_profile_interpolates(void)
{
    char path[] = "/tmp/vbi-test-road-XXXXXX";
    int fd = mkstemp(path);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!f) { perror("mkstemp"); exit(2); }
    fprintf(f, "x,z\n");
    for (int i = 0; i <= 2000; i++) {
        double x = 0.05 * i;
        fprintf(f, "%.17g,%.17g\n", x, 0.005 * sin(2.0 * M_PI * x / 10.0));
    }
    fclose(f);
    char file_key[128];
    snprintf(file_key, sizeof file_key, "road.file=%s", path);
    const char *from_file[] = {"road.profile=file", file_key, "bridge.modes=5", NULL};
    const char *sine[] = {"road.profile=sine", "road.start=0", "road.length=100",
                          "road.amplitude=0.005", "road.wavelength=10", "bridge.modes=5", NULL};
    static trace tf, ts;
    run(from_file, 0.01, &tf, NULL);
    run(sine, 0.01, &ts, NULL);
    remove(path);
    double gap = relative_gap(tf.u_body, ts.u_body, ts.n);
    double gap_P = relative_gap(tf.P, ts.P, ts.n);
    printf("file profile (sine sampled every 5 cm) vs the sine profile: u_body %.3g, P %.3g\n", gap, gap_P);
    CHECK(tf.n == ts.n, "rows");
    CHECK(gap < 1e-3, "file vs sine: u_body gap %.3g", gap);
    CHECK(gap_P < 1e-4, "file vs sine: contact force gap %.3g", gap_P);
}

/* A vehicle driving toward -x from beyond the far support is the mirror image
 * of one driving toward +x: the same mid-span history and contact forces,
 * with traction, its slope term and the convective term all mirrored. */
static void a_vehicle_toward_minus_x_mirrors_one_toward_plus_x(void)
{
    const char *plus[] = {"motion.front_start=-5", "motion.v0=25", "motion.a=-3",
                          "vehicle.cg_height=1.2", "vehicle.rear_tyre_damping=2000", NULL};
    const char *minus[] = {"vehicle.direction=-x", "motion.front_start=105", "motion.v0=25",
                           "motion.a=-3", "vehicle.cg_height=1.2",
                           "vehicle.rear_tyre_damping=2000", NULL};
    static trace tp, tm;
    vbi_run_result rp, rm;
    run(plus, 0.01, &tp, &rp);
    run(minus, 0.01, &tm, &rm);
    double gap_w = relative_gap(tm.w_mid, tp.w_mid, tp.n);
    double gap_P = relative_gap(tm.P, tp.P, tp.n);
    printf("toward -x vs toward +x: w_mid %.3g, rear P %.3g, peaks %.12g vs %.12g\n", gap_w, gap_P,
           rm.w_mid_max, rp.w_mid_max);
    CHECK(tp.n == tm.n, "rows %d vs %d", tp.n, tm.n);
    CHECK(gap_w < 1e-7 && gap_P < 1e-7, "mirror: w_mid %.3g, P %.3g", gap_w, gap_P);
    CHECK_CLOSE(rm.w_static_max, rp.w_static_max, 1e-9, "static reference");
    CHECK_CLOSE(rm.t_stop, rp.t_stop, 1e-12, "stop time");
}

/* A wheel that starts on a kink stands on the side it drives onto, in
 * static equilibrium: the contact force at t = 0 is the static load. */
static void vehicles_start_in_equilibrium_on_a_kink(void)
{
    const char *sets[][8] = {
        /* toward -x, the front wheel exactly on a step it drives off */
        {"vehicle.direction=-x", "motion.front_start=50", "road.profile=step", "road.start=50",
         "road.dz=-0.01", NULL},
        /* toward +x, the rear wheel at a sine's end that is not at zero */
        {"road.profile=sine", "road.start=-10", "road.length=7.3", "road.amplitude=0.01",
         "road.wavelength=10", "motion.front_start=-2.7", NULL},
        /* on a ramp's middle */
        {"road.profile=ramp", "road.start=-5", "road.length=4", "road.dz=-0.02",
         "motion.front_start=0", NULL}};
    for (int k = 0; k < 3; k++) {
        vbi_case c;
        vbi_model m;
        load_sets(&c, sets[k]);
        test_model(&m, &c);
        static trace tr;
        char err[VBI_ERRMSG_SIZE];
        vbi_sampler s = {.t0 = 0.0, .step = 0.01, .fn = record, .user = &tr};
        vbi_run_result r;
        tr.n = 0;
        if (vbi_simulate_case(&c, &m, &s, 1, &r, err, sizeof err)) { fprintf(stderr, "%s\n", err); exit(2); }
        CHECK_CLOSE(tr.P[0], m.wheel[0].static_load, 1e-12, "rear contact force at t = 0 on a kink");
        CHECK_CLOSE(tr.P_last[0], m.wheel[m.n_wheels - 1].static_load, 1e-12,
                    "front contact force at t = 0 on a kink");
        vbi_model_free(&m);
    }
}

int main(void)
{
    quarter_car_with_stiff_tyre_is_a_sprung_mass();
    stiff_sprung_mass_is_a_moving_mass();
    half_car_without_pitch_coupling_is_two_quarter_cars();
    moving_forces_superpose();
    vehicles_far_apart_superpose_until_the_second_enters();
    sprung_mass_on_a_sine_road_follows_its_transmissibility();
    a_vehicle_toward_minus_x_mirrors_one_toward_plus_x();
    vehicles_start_in_equilibrium_on_a_kink();
    iso_roads_are_seeded();
    file_profile_interpolates();
    return test_report("test_vehicles");
}
