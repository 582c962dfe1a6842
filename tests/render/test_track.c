/* Frames come from the solver's dense output at k * time_scale / fps, and
 * their number is floor(t_end * fps / time_scale) + 1, t = 0 included. A
 * frame holds every wheel and vehicle coordinate (the lead's also in its
 * own fields); a made-up sample without them gives the lead's from those
 * fields. The auto exaggeration counts the road under every wheel. */
#include <math.h>
#include <string.h>

#include "render_test.h"
#include "vbi/render.h"

/* The largest 1, 2 or 5 times a power of ten at or below x (x >= 1). */
static double one_two_five_floor(double x)
{
    double p = pow(10, floor(log10(x)));
    double f = x / p;
    return (f >= 5 ? 5 : f >= 2 ? 2 : 1) * p;
}

/* README: auto exaggeration is the 1-2-5 factor that puts the run's peak at
 * about 5 % of the span (at most). The peak lies between the frames' largest
 * |w_mid| and their largest sum of |q_n| (a bound on |Y| anywhere), widened a
 * little for the curve's samples between frames; on a smooth road nothing
 * else counts. The paper's runs peak at 0.025-0.05 m on a 100 m span: 100. */
static void check_auto_exaggeration(const vbi_render_track *tr, const vbi_model *m)
{
    double lo = 0, hi = 0;
    for (long i = 0; i < vbi_render_track_frames(tr); i++) {
        const vbi_frame_state *f = vbi_render_track_frame(tr, i);
        double sum = 0;
        for (int n = 0; n < f->modes; n++) sum += fabs(f->q[n]);
        lo = fmax(lo, fabs(f->w_mid));
        hi = fmax(hi, sum);
    }
    hi *= 1.05;
    double e = vbi_render_track_exaggeration(tr);
    double e_lo = one_two_five_floor(0.05 * m->span / hi), e_hi = one_two_five_floor(0.05 * m->span / lo);
    CHECK(e >= e_lo && e <= e_hi && e == one_two_five_floor(e),
          "auto exaggeration %g: a 1-2-5 factor in [%g, %g] (peak in [%g, %g] m)", e, e_lo, e_hi, lo, hi);
    CHECK(e == 100, "the paper's runs peak at 0.025-0.05 m of 100 m: exaggeration %g, want 100 (peak %g-%g m)", e,
          lo, hi);
}

static void run(double fps, double time_scale, const char *motion)
{
    char err[VBI_ERRMSG_SIZE];
    vbi_case c;
    vbi_case_defaults(&c);
    c.render.fps = fps;
    c.render.time_scale = time_scale;
    if (motion) CHECK(vbi_case_set(&c, motion, err, sizeof err) == VBI_OK, "%s", err);
    vbi_model m;
    CHECK(vbi_model_init(&m, &c, err, sizeof err) == VBI_OK, "%s", err);
    vbi_render_track *tr;
    CHECK(vbi_render_track_create(&m, &c.render, &tr, err, sizeof err) == VBI_OK, "%s", err);
    vbi_sampler s[2];
    vbi_render_track_samplers(tr, s);
    vbi_run_result res;
    CHECK(vbi_simulate_case(&c, &m, s, 2, &res, err, sizeof err) == VBI_OK, "%s", err);
    CHECK(vbi_render_track_finish(tr, err, sizeof err) == VBI_OK, "%s", err);
    long want = (long)floor(m.t_end * fps / time_scale + 1e-9) + 1;
    CHECK(vbi_render_track_frames(tr) == want, "fps %g, scale %g, t_end %g: %ld frames, want %ld", fps,
          time_scale, m.t_end, vbi_render_track_frames(tr), want);
    CHECK(vbi_render_frame_count(m.t_end, fps, time_scale) == want, "vbi_render_frame_count");
    double step = time_scale / fps;
    for (long i = 0; i < vbi_render_track_frames(tr); i++) {
        const vbi_frame_state *f = vbi_render_track_frame(tr, i);
        CHECK(fabs(f->t - (double)i * step) < 1e-9, "frame %ld at t = %.12g, want %.12g", i, f->t, i * step);
    }
    /* a frame between history rows: the state moves smoothly, and w_mid is Y(L/2) of q */
    const vbi_frame_state *f = vbi_render_track_frame(tr, vbi_render_track_frames(tr) / 2);
    double y = 0;
    for (int n = 0; n < f->modes; n++) y += f->q[n] * sin((n + 1) * 3.14159265358979323846 / 2);
    CHECK(fabs(y - f->w_mid) < 1e-12, "w_mid %g against the modal sum %g", f->w_mid, y);
    check_auto_exaggeration(tr, &m);
    /* every wheel and coordinate; the lead's agree with its own fields */
    CHECK(f->n_wheels == m.n_wheels && f->n_coords == m.n_dofs, "%d wheels, %d coordinates",
          f->n_wheels, f->n_coords);
    const vbi_model_vehicle *lead = &m.vehicle[0];
    for (int i = 0; i < VBI_AXLES; i++) {
        const vbi_frame_wheel *w = &f->wheels[m.lead_wheel[i]];
        CHECK(fabs(w->x - f->kin.x[i]) < 1e-9 && w->road == f->road[i] &&
                  w->contact_force == f->contact_force[i] && w->on_bridge == f->on_bridge[i] &&
                  w->mass_displacement == f->u[i],
              "lead wheel %d as in the lead's fields", i);
    }
    CHECK(f->coords[lead->body] == f->u_body && f->coords[lead->pitch] == f->theta,
          "body and pitch coordinates");
    vbi_model_free(&m);
    vbi_render_track_free(tr);
}

/* Two vehicles, and a sample made up without wheels or state. */
static void made_up_sample(void)
{
    char err[VBI_ERRMSG_SIZE];
    vbi_case c;
    vbi_case_defaults(&c);
    CHECK(vbi_case_set(&c, "vehicle.convoy=2", err, sizeof err) == VBI_OK, "%s", err);
    vbi_model m;
    CHECK(vbi_model_init(&m, &c, err, sizeof err) == VBI_OK, "%s", err);
    vbi_render_track *tr;
    CHECK(vbi_render_track_create(&m, &c.render, &tr, err, sizeof err) == VBI_OK, "%s", err);
    vbi_sample s;
    memset(&s, 0, sizeof s);
    double q[3] = {0.01, 0, 0};
    s.kin.x[VBI_FRONT] = 30;
    s.kin.x[VBI_REAR] = 30 - m.axle_spacing;
    s.modes = 3;
    s.q = q;
    s.u[0] = 1e-3;
    s.u[1] = 2e-3;
    s.u_body = 3e-3;
    s.theta = 4e-4;
    s.road[0] = 5e-3;
    s.contact_force[1] = 1.5e5;
    CHECK(vbi_render_track_add(tr, &s, err, sizeof err) == 0, "add");
    const vbi_frame_state *f = vbi_render_track_frame(tr, 0);
    CHECK(f && f->n_wheels == 4 && f->n_coords == 8, "a convoy of two: 4 wheels, 8 coordinates");
    if (f && f->n_wheels == 4) {
        const vbi_model_vehicle *lead = &m.vehicle[0];
        CHECK(f->wheels[m.lead_wheel[VBI_FRONT]].x == 30 && f->wheels[m.lead_wheel[VBI_REAR]].road == 5e-3 &&
                  f->wheels[m.lead_wheel[VBI_FRONT]].contact_force == 1.5e5,
              "the lead's wheels from its fields");
        CHECK(f->coords[m.wheel[m.lead_wheel[VBI_FRONT]].mass] == 2e-3 && f->coords[lead->body] == 3e-3 &&
                  f->coords[lead->pitch] == 4e-4,
              "the lead's coordinates from its fields");
        const vbi_model_vehicle *second = &m.vehicle[1];
        CHECK(isnan(f->wheels[second->first_wheel].x) && f->coords[second->body] == 0,
              "the other vehicle not drawn");
    }
    vbi_model_free(&m);
    vbi_render_track_free(tr);
}

/* The auto exaggeration counts the road under every wheel, on the span or
 * off it: a 9 cm step before the span dwarfs the deflection. */
static void road_peak(void)
{
    char err[VBI_ERRMSG_SIZE];
    vbi_case c;
    vbi_case_defaults(&c);
    const char *sets[] = {"road.profile=step", "road.start=-8", "road.dz=-0.09", "motion.front_start=-4"};
    for (int i = 0; i < 4; i++) CHECK(vbi_case_set(&c, sets[i], err, sizeof err) == VBI_OK, "%s", err);
    c.motion.t_end = 0.5;
    vbi_model m;
    CHECK(vbi_model_init(&m, &c, err, sizeof err) == VBI_OK, "%s", err);
    vbi_render_track *tr;
    CHECK(vbi_render_track_create(&m, &c.render, &tr, err, sizeof err) == VBI_OK, "%s", err);
    vbi_sampler s[2];
    vbi_render_track_samplers(tr, s);
    vbi_run_result res;
    CHECK(vbi_simulate_case(&c, &m, s, 2, &res, err, sizeof err) == VBI_OK, "%s", err);
    /* |r| up to 0.09 m under the wheels: 0.05 L / 0.09 = 55.6, rounded down to 50
     * (the deflection alone would give hundreds) */
    CHECK(vbi_render_track_exaggeration(tr) == 50, "auto exaggeration %g with a 9 cm step, want 50",
          vbi_render_track_exaggeration(tr));
    vbi_model_free(&m);
    vbi_render_track_free(tr);
}

int main(void)
{
    CHECK(vbi_render_frame_count(1.0, 30, 1) == 31, "1 s at 30 fps");
    CHECK(vbi_render_frame_count(0.999, 30, 1) == 30, "just short of 1 s");
    CHECK(vbi_render_frame_count(10.0, 30, 2) == 151, "time scale 2");
    CHECK(vbi_render_frame_count(1.0, 0, 1) == 0, "fps 0 gives none");
    run(30, 1, NULL);
    run(24, 2.5, NULL);
    run(10, 1, "motion.a=-3");
    made_up_sample();
    road_peak();
    return TEST_RESULT();
}
