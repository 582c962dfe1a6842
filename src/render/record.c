/* vbi_render_track_record: one simulation that fills a render track (its
 * frames and curve, a still if asked) beside the caller's own samplers, so
 * that vbi render and the report's animation record a run the same way. */
#include <math.h>
#include <stdlib.h>

#include "vbi/render.h"

vbi_status vbi_render_track_record(vbi_render_track *tr, const vbi_model *m,
                                   const vbi_solver_settings *ss, double still_t,
                                   const vbi_sampler *extra, int n_extra, vbi_run_result *result,
                                   char *err, size_t errsz)
{
    bool still = !isnan(still_t);
    if (still && !(still_t >= 0.0 && still_t <= m->t_end))
        return vbi_fail(err, errsz, VBI_ERR_INPUT, "a still at t = %g s: the run lasts from 0 to %g s", still_t,
                        m->t_end);
    if (n_extra < 0 || (n_extra > 0 && !extra))
        return vbi_fail(err, errsz, VBI_ERR_INPUT, "render track: %d extra samplers", n_extra);
    vbi_sampler *s = malloc((size_t)(n_extra + 3) * sizeof *s);
    if (!s) return vbi_fail(err, errsz, VBI_ERR_MEMORY, "out of memory");
    /* the caller's first: the order in which samplers see each time */
    int n = 0;
    for (int k = 0; k < n_extra; k++) s[n++] = extra[k];
    vbi_render_track_samplers(tr, s + n);
    n += 2;
    if (still) s[n++] = vbi_render_track_still_sampler(tr, still_t);
    vbi_run_result own;
    vbi_status st = vbi_simulate(m, ss, s, n, result ? result : &own, err, errsz);
    free(s);
    if (!st) st = vbi_render_track_finish(tr, err, errsz);
    if (!st && still && !vbi_render_track_still(tr))
        st = vbi_fail(err, errsz, VBI_ERR_RENDER, "the solver gave no state at t = %g s", still_t);
    return st;
}
