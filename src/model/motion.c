/* Kinematics as phases of constant acceleration (MODEL.md "Motion"):
 * uniform acceleration with its stop, or a speed profile of points. */
#include <math.h>
#include <stdio.h>

#include "model/motion.h"

static bool phase_stopped(const vbi_motion_phase *p)
{
    return p->v0 == 0.0 && p->a == 0.0;
}

static double phase_end(const vbi_model_vehicle *v, int i)
{
    return i + 1 < v->n_phases ? v->phase[i + 1].t0 : INFINITY;
}

int motion_phase_at(const vbi_model_vehicle *v, double t)
{
    int i = 0;
    while (i + 1 < v->n_phases && v->phase[i + 1].t0 <= t) i++;
    return i;
}

void vbi_vehicle_motion_at(const vbi_model *m, int v, double t, double *x_front, double *speed,
                           double *accel)
{
    const vbi_model_vehicle *veh = &m->vehicle[v];
    const vbi_motion_phase *p = &veh->phase[motion_phase_at(veh, t)];
    double xi;
    motion_phase_state(p, t, &xi, speed);
    *x_front = veh->direction * xi;
    *accel = p->a;
}

vbi_lead_axles vbi_model_lead_axles(const vbi_model *m)
{
    /* wheels are ordered rear to front within their vehicle */
    const vbi_model_vehicle *lead = &m->vehicle[0];
    return (vbi_lead_axles){.wheel = {lead->first_wheel, lead->first_wheel + lead->n_wheels - 1},
                            .body = lead->body,
                            .pitch = lead->pitch};
}

vbi_kinematics vbi_model_kinematics(const vbi_model *m, double t)
{
    vbi_kinematics k;
    const vbi_model_vehicle *lead = &m->vehicle[0];
    const vbi_motion_phase *p = &lead->phase[motion_phase_at(lead, t)];
    const vbi_lead_axles axles = vbi_model_lead_axles(m);
    double xi;
    motion_phase_state(p, t, &xi, &k.v);
    k.a = p->a;
    k.stopped = phase_stopped(p);
    for (int i = 0; i < VBI_AXLES; i++)
        k.x[i] = lead->direction * (xi - m->wheel[axles.wheel[i]].offset);
    return k;
}

/* Time to cover distance d > 0 from rest-or-motion v at acceleration a, by
 * the form without cancellation; INFINITY if it is never covered. */
static double time_to_cover(double v, double a, double d)
{
    if (a == 0.0) return v > 0.0 ? d / v : INFINITY;
    double disc = v * v + 2.0 * a * d;
    if (disc < 0.0) return INFINITY;
    double root = v + sqrt(disc);
    return root > 0.0 ? 2.0 * d / root : INFINITY;
}

double time_to_reach(const vbi_model_vehicle *v, double target)
{
    if (target <= v->phase[0].x0) return 0.0;
    for (int i = 0; i < v->n_phases; i++) {
        const vbi_motion_phase *p = &v->phase[i];
        if (p->x0 >= target) return p->t0;
        double t = p->t0 + time_to_cover(p->v0, p->a, target - p->x0);
        if (t <= phase_end(v, i)) return t;
    }
    return INFINITY;
}

/* ---- building the phases ------------------------------------------------ */

static void add_phase(vbi_model_vehicle *veh, double t0, double x0, double v0, double a)
{
    if (veh->n_phases == VBI_MAX_PHASES) return; /* bounded by the point count */
    veh->phase[veh->n_phases++] = (vbi_motion_phase){t0, x0, v0, a};
}

/* Acceleration a from (t0, x0, v0) until t1, stopping for good or until t1
 * if it brakes to rest first. Returns the state at t1 in *x, *v. */
static void accelerate_until(vbi_model_vehicle *veh, double t0, double x0, double v0, double a, double t1,
                             double *x, double *v)
{
    if (v0 == 0.0 && a <= 0.0) {
        add_phase(veh, t0, x0, 0.0, 0.0); /* at rest: braking cannot reverse it */
        *x = x0;
        *v = 0.0;
        return;
    }
    add_phase(veh, t0, x0, v0, a);
    double t_rest = a < 0.0 ? t0 - v0 / a : INFINITY;
    if (t_rest < t1) {
        double x_rest = x0 + 0.5 * v0 * (t_rest - t0);
        add_phase(veh, t_rest, x_rest, 0.0, 0.0);
        *x = x_rest;
        *v = 0.0;
        return;
    }
    if (isfinite(t1)) motion_phase_state(&veh->phase[veh->n_phases - 1], t1, x, v);
}

static void uniform_phases(vbi_model_vehicle *veh, const vbi_motion *mo)
{
    double x, v;
    accelerate_until(veh, 0.0, mo->front_start, mo->v0, mo->a, INFINITY, &x, &v);
}

static void time_acceleration_phases(vbi_model_vehicle *veh, const vbi_motion *mo)
{
    double x = mo->front_start, v = mo->v0;
    for (int k = 0; k < mo->n_points; k++) {
        double t1 = k + 1 < mo->n_points ? mo->point_first[k + 1] : INFINITY;
        accelerate_until(veh, mo->point_first[k], x, v, mo->point_second[k], t1, &x, &v);
    }
}

/* Between points (x_k, v_k) the acceleration is (v_{k+1}^2 - v_k^2) / 2dx;
 * before the first point the speed is the first point's, after the last the
 * last's. */
static void position_speed_phases(vbi_model_vehicle *veh, const vbi_motion *mo)
{
    const double *X = mo->point_first, *V = mo->point_second;
    const int n = mo->n_points;
    double t = 0.0, x = mo->front_start;
    int k = 0; /* the next point ahead */
    while (k < n && X[k] <= x) k++;
    double v;
    if (k == 0) v = V[0];
    else if (k == n) v = V[n - 1];
    else {
        double a = (V[k] * V[k] - V[k - 1] * V[k - 1]) / (2.0 * (X[k] - X[k - 1]));
        v = sqrt(fmax(0.0, V[k - 1] * V[k - 1] + 2.0 * a * (x - X[k - 1])));
    }
    for (; k < n; k++) {
        double a = k == 0 ? 0.0 : (V[k] * V[k] - V[k - 1] * V[k - 1]) / (2.0 * (X[k] - X[k - 1]));
        /* at constant acceleration the mean speed is (v + V[k]) / 2: exact,
         * where the root of v^2 + 2 a dx can round below zero for V[k] = 0 */
        if (!(v + V[k] > 0.0)) { add_phase(veh, t, x, 0.0, 0.0); return; } /* stuck at rest */
        double dt = 2.0 * (X[k] - x) / (v + V[k]);
        add_phase(veh, t, x, v, a);
        t += dt;
        x = X[k];
        v = V[k];
    }
    add_phase(veh, t, x, v, 0.0);
}

void motion_build(vbi_model_vehicle *veh, const vbi_motion *mo)
{
    veh->n_phases = 0;
    switch (mo->profile) {
    case VBI_PROFILE_UNIFORM: uniform_phases(veh, mo); break;
    case VBI_PROFILE_TIME_ACCELERATION: time_acceleration_phases(veh, mo); break;
    case VBI_PROFILE_POSITION_SPEED: position_speed_phases(veh, mo); break;
    }
    /* stopped for good: the last phase at rest, reached after t = 0 */
    const vbi_motion_phase *last = &veh->phase[veh->n_phases - 1];
    veh->t_stop = phase_stopped(last) && last->t0 > 0.0 ? last->t0 : INFINITY;
}
