/* Deriving the read-only model from a validated case: frequencies, static
 * axle loads, event times and the end of the run. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model/motion.h"
#include "vbi/model.h"

/* Rows of history a run may produce; bounds the output before it is written. */
#define MAX_SAMPLES 50000000.0

static void derive_bridge(vbi_model *m, const vbi_bridge *b)
{
    m->span = b->span;
    m->mass = b->mass;
    m->EI = b->EI;
    m->modes = b->modes;
    m->modal_load = 2.0 / (b->mass * b->span);
    for (int n = 1; n <= b->modes; n++) {
        double k = n * M_PI / b->span;
        m->omega[n - 1] = k * k * sqrt(b->EI / b->mass);
        m->modal_damping[n - 1] = b->damping / b->mass + 2.0 * b->damping_ratio * m->omega[n - 1];
    }
}

static void derive_vehicle(vbi_model *m, const vbi_vehicle *v, double g)
{
    m->body_mass = v->body_mass;
    m->pitch_inertia = v->pitch_inertia;
    m->axle_spacing = v->axle_spacing;
    m->cg_height = v->cg_height;
    m->spacing_sin = sin(M_PI * v->axle_spacing / m->span);
    m->spacing_cos = cos(M_PI * v->axle_spacing / m->span);
    double d_r = isnan(v->cg_to_rear) ? 0.5 * v->axle_spacing : v->cg_to_rear;
    m->cg_distance[VBI_REAR] = d_r;
    m->cg_distance[VBI_FRONT] = v->axle_spacing - d_r;
    m->axle_mass[VBI_REAR] = v->rear_axle_mass;
    m->axle_mass[VBI_FRONT] = v->front_axle_mass;
    m->tyre_stiffness[VBI_REAR] = v->rear_tyre_stiffness;
    m->tyre_stiffness[VBI_FRONT] = v->front_tyre_stiffness;
    m->tyre_damping[VBI_REAR] = v->rear_tyre_damping;
    m->tyre_damping[VBI_FRONT] = v->front_tyre_damping;
    m->suspension_stiffness[VBI_REAR] = v->rear_suspension_stiffness;
    m->suspension_stiffness[VBI_FRONT] = v->front_suspension_stiffness;
    m->suspension_damping[VBI_REAR] = v->rear_suspension_damping;
    m->suspension_damping[VBI_FRONT] = v->front_suspension_damping;
    /* the body's weight splits by lever rule: the rear carries d_f / lambda */
    m->static_load[VBI_REAR] =
        (v->rear_axle_mass + v->body_mass * m->cg_distance[VBI_FRONT] / v->axle_spacing) * g;
    m->static_load[VBI_FRONT] =
        (v->front_axle_mass + v->body_mass * m->cg_distance[VBI_REAR] / v->axle_spacing) * g;
}

static int compare_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Axle entries and exits and the stop that fall inside (0, t_end). */
static void collect_events(vbi_model *m)
{
    double candidates[VBI_MAX_EVENTS];
    int n = 0;
    for (int i = 1; i < m->n_phases; i++) candidates[n++] = m->phase[i].t0;
    for (int axle = 0; axle < VBI_AXLES; axle++) {
        double offset = axle == VBI_REAR ? m->axle_spacing : 0.0;
        double x0 = m->front_start - offset;
        candidates[n++] = vbi_time_to_travel(m, 0.0 - x0);     /* entry */
        candidates[n++] = vbi_time_to_travel(m, m->span - x0); /* exit */
    }
    m->n_events = 0;
    qsort(candidates, (size_t)n, sizeof candidates[0], compare_double);
    for (int i = 0; i < n; i++) {
        double t = candidates[i];
        if (!(t > 0.0 && t < m->t_end)) continue;
        if (m->n_events > 0 && t <= m->event_time[m->n_events - 1]) continue;
        m->event_time[m->n_events++] = t;
    }
}

static bool axle_on_span(const vbi_model *m, double x)
{
    return x >= 0.0 && x <= m->span;
}

/* MODEL.md's default end: the rear axle's exit, or three fundamental periods
 * after a stop with an axle on the span. */
static vbi_status default_end(vbi_model *m, const vbi_case *c, char *err, size_t errsz)
{
    char where_x[VBI_PATH_SIZE + 16], where_a[VBI_PATH_SIZE + 16];
    const char *origin_x = vbi_case_key_origin(c, "motion.front_start", where_x, sizeof where_x);
    const char *origin_a = vbi_case_key_origin(c, "motion.a", where_a, sizeof where_a);
    double rear_x0 = m->front_start - m->axle_spacing;
    double t_exit = vbi_time_to_travel(m, m->span - rear_x0);
    if (rear_x0 >= m->span)
        return vbi_fail(err, errsz, VBI_ERR_INPUT,
                        "%s: motion.front_start = %g: the rear axle starts beyond the span "
                        "(L = %g m); set motion.t_end to simulate anyway",
                        origin_x, m->front_start, m->span);
    if (isfinite(t_exit)) {
        m->t_end = t_exit;
        return VBI_OK;
    }
    if (isfinite(m->t_stop)) {
        vbi_kinematics k = vbi_model_kinematics(m, m->t_stop);
        if (axle_on_span(m, k.x[VBI_REAR]) || axle_on_span(m, k.x[VBI_FRONT])) {
            m->t_end = m->t_stop + 3.0 * 2.0 * M_PI / m->omega[0];
            return VBI_OK;
        }
        return vbi_fail(err, errsz, VBI_ERR_INPUT,
                        "%s: motion.a = %g: the vehicle stops at x_front = %g m, before the span "
                        "(v0 = %g); set motion.t_end to simulate anyway",
                        origin_a, m->a, k.x[VBI_FRONT], m->v0);
    }
    return vbi_fail(err, errsz, VBI_ERR_INPUT, "motion: the vehicle never leaves the span; set motion.t_end");
}

vbi_status vbi_model_init(vbi_model *m, const vbi_case *c, char *err, size_t errsz)
{
    memset(m, 0, sizeof *m);
    derive_bridge(m, &c->bridge);
    derive_vehicle(m, &c->vehicle, c->physics.gravity);
    m->front_start = c->motion.front_start;
    vbi_motion_build(m, &c->motion);
    m->slope_traction = c->physics.slope_traction;
    m->convective_term = c->physics.convective_term;
    m->gravity = c->physics.gravity;

    if (isnan(c->motion.t_end)) {
        vbi_status st = default_end(m, c, err, errsz);
        if (st) return st;
    } else {
        m->t_end = c->motion.t_end;
    }
    if (m->t_end / c->output.step > MAX_SAMPLES) {
        char where[VBI_PATH_SIZE + 16];
        return vbi_fail(err, errsz, VBI_ERR_INPUT,
                        "%s: output.step = %g s: a run of %g s would write more than %.0f history "
                        "rows; raise output.step or shorten motion.t_end",
                        vbi_case_key_origin(c, "output.step", where, sizeof where), c->output.step,
                        m->t_end, MAX_SAMPLES);
    }
    collect_events(m);

    m->n_probes = c->output.n_probes;
    for (int i = 0; i < m->n_probes; i++) m->probe_x[i] = c->output.probes[i] * m->span;
    return VBI_OK;
}

/* sqrt(k/m), or the fundamental frequency of the beam when the coordinate
 * has no stiffness of its own (a moving-force run with tyre stiffness 0). */
static double uncoupled_frequency(const vbi_model *m, double stiffness, double mass)
{
    double w = sqrt(stiffness / mass);
    return w > m->omega[0] ? w : m->omega[0];
}

void vbi_model_tolerance_scales(const vbi_model *m, double *scale)
{
    for (int i = 0; i < VBI_VEHICLE_DOFS; i++) scale[i] = 1.0;
    for (int i = 0; i < VBI_AXLES; i++)
        scale[VBI_VEHICLE_DOFS + i] = uncoupled_frequency(
            m, m->suspension_stiffness[i] + m->tyre_stiffness[i], m->axle_mass[i]);
    const double *ks = m->suspension_stiffness, *d = m->cg_distance;
    scale[VBI_VEHICLE_DOFS + 2] = uncoupled_frequency(m, ks[0] + ks[1], m->body_mass);
    scale[VBI_VEHICLE_DOFS + 3] =
        uncoupled_frequency(m, ks[0] * d[0] * d[0] + ks[1] * d[1] * d[1], m->pitch_inertia);
    for (int n = 0; n < m->modes; n++) {
        scale[2 * VBI_VEHICLE_DOFS + n] = 1.0;
        scale[2 * VBI_VEHICLE_DOFS + m->modes + n] = m->omega[n];
    }
}

int vbi_model_state_size(const vbi_model *m)
{
    return 2 * VBI_VEHICLE_DOFS + 2 * m->modes;
}

vbi_segment vbi_model_segment(const vbi_model *m, double t0, double t1)
{
    vbi_segment seg = {.t0 = t0, .t1 = t1};
    /* the axle set is fixed inside a segment: decide it at the midpoint */
    double mid = 0.5 * (t0 + t1);
    vbi_kinematics k = vbi_model_kinematics(m, mid);
    for (int i = 0; i < VBI_AXLES; i++) seg.on_bridge[i] = axle_on_span(m, k.x[i]);
    seg.phase = vbi_motion_phase_at(m, mid);
    return seg;
}
