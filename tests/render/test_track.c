/* Frames come from the solver's dense output at k * time_scale / fps, and
 * their number is floor(t_end * fps / time_scale) + 1, t = 0 included. */
#include <math.h>

#include "render_test.h"
#include "vbi/render.h"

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
    CHECK(vbi_render_track_exaggeration(tr) >= 1, "an exaggeration factor");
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
    return TEST_RESULT();
}
