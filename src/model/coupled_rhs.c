/* MODEL.md's equations of motion, and nothing else. */
#include <math.h>

#include "model/motion.h"

/* The segment's phase gives position, speed and acceleration: its formulas
 * hold even a rounding error past the phase's end, so each step stays smooth. */
static void segment_motion(const vbi_model *m, const vbi_segment *seg, double t, double *x_front,
                           double *v, double *a)
{
    const vbi_motion_phase *p = &m->phase[seg->phase];
    vbi_motion_phase_state(p, t, x_front, v);
    *a = p->a;
}

/* Mode shapes sin(n pi x / L) and slopes (n pi / L) cos(n pi x / L) for
 * n = 1..N, by the Chebyshev recurrence (one sin and cos per axle). */
static void mode_shapes(const vbi_model *m, double x, double *phi, double *slope)
{
    double k = M_PI / m->span;
    double s1 = sin(k * x), c1 = cos(k * x);
    double s_prev = 0.0, c_prev = 1.0, s = s1, c = c1;
    for (int n = 1; n <= m->modes; n++) {
        phi[n - 1] = s;
        slope[n - 1] = n * k * c;
        double s_next = 2.0 * c1 * s - s_prev;
        double c_next = 2.0 * c1 * c - c_prev;
        s_prev = s;
        c_prev = c;
        s = s_next;
        c = c_next;
    }
}

/* The deck under one axle in one pass of the mode recurrence, from the first
 * mode's sin and cos at the axle: deflection Y, its rate, its slope Y', and
 * the mode shapes (kept for the loads). */
static void deck_under_axle(const vbi_model *m, double s1, double c1, const double *q,
                            const double *q_rate, double *phi, double *Y, double *Y_rate,
                            double *Y_slope)
{
    const double k = M_PI / m->span, two_c1 = 2.0 * c1;
    double s_prev = 0.0, c_prev = 1.0, s = s1, c = c1;
    double y = 0.0, y_rate = 0.0, slope = 0.0;
    for (int n = 0; n < m->modes; n++) {
        phi[n] = s;
        y += s * q[n];
        y_rate += s * q_rate[n];
        slope += (n + 1) * c * q[n];
        double s_next = two_c1 * s - s_prev, c_next = two_c1 * c - c_prev;
        s_prev = s;
        c_prev = c;
        s = s_next;
        c = c_next;
    }
    *Y = y;
    *Y_rate = y_rate;
    *Y_slope = k * slope;
}

/* Fills the axle states; phi[axle] receives the mode shapes at on-span axles. */
static void axle_states_with_shapes(const vbi_model *m, const vbi_segment *seg, double t,
                                    const double *y, vbi_axle_state ax[VBI_AXLES],
                                    double phi[VBI_AXLES][VBI_MAX_MODES])
{
    const int N = m->modes;
    const double *q = y + 2 * VBI_VEHICLE_DOFS, *q_rate = q + N;
    const double u_body = y[2], theta = y[3], u_body_rate = y[6], theta_rate = y[7];
    double x_front, v, a;
    segment_motion(m, seg, t, &x_front, &v, &a);

    /* first-mode sin and cos at both axles from one sincos: the rear's angle
     * is the front's less k lambda */
    const double k = M_PI / m->span;
    double sin1[VBI_AXLES] = {0.0, 0.0}, cos1[VBI_AXLES] = {1.0, 1.0};
    if (seg->on_bridge[VBI_REAR] || seg->on_bridge[VBI_FRONT]) {
        double sf = sin(k * x_front), cf = cos(k * x_front);
        sin1[VBI_FRONT] = sf;
        cos1[VBI_FRONT] = cf;
        sin1[VBI_REAR] = sf * m->spacing_cos - cf * m->spacing_sin;
        cos1[VBI_REAR] = cf * m->spacing_cos + sf * m->spacing_sin;
    }
    for (int i = 0; i < VBI_AXLES; i++) {
        vbi_axle_state *s = &ax[i];
        s->x = i == VBI_FRONT ? x_front : x_front - m->axle_spacing;
        s->on_bridge = seg->on_bridge[i];
        s->road = s->road_rate = s->deck_slope = 0.0;
        if (s->on_bridge) {
            double Y, Y_rate, Y_slope;
            deck_under_axle(m, sin1[i], cos1[i], q, q_rate, phi[i], &Y, &Y_rate, &Y_slope);
            s->road = Y;
            s->road_rate = Y_rate + (m->convective_term ? v * Y_slope : 0.0);
            s->deck_slope = Y_slope;
        }
        /* body point above the axle: z_r = u_b - d_r theta, z_f = u_b + d_f theta */
        double lever = i == VBI_FRONT ? m->cg_distance[VBI_FRONT] : -m->cg_distance[VBI_REAR];
        double z = u_body + lever * theta, z_rate = u_body_rate + lever * theta_rate;
        double u = y[i], u_rate = y[4 + i];
        s->suspension_force =
            m->suspension_stiffness[i] * (z - u) + m->suspension_damping[i] * (z_rate - u_rate);
        s->tyre_force =
            m->tyre_stiffness[i] * (u - s->road) + m->tyre_damping[i] * (u_rate - s->road_rate);
        s->traction = m->static_load[i] / m->gravity * a;
        double vertical_traction = m->slope_traction ? s->traction * s->deck_slope : 0.0;
        s->contact_force = m->static_load[i] + s->tyre_force - vertical_traction;
    }
}

void vbi_axle_states(const vbi_model *m, const vbi_segment *seg, double t, const double *y,
                     vbi_axle_state axles[VBI_AXLES])
{
    double phi[VBI_AXLES][VBI_MAX_MODES];
    axle_states_with_shapes(m, seg, t, y, axles, phi);
}

void vbi_coupled_rhs(const vbi_model *m, const vbi_segment *seg, double t, const double *y,
                     double *ydot)
{
    const int N = m->modes;
    double phi[VBI_AXLES][VBI_MAX_MODES];
    vbi_axle_state ax[VBI_AXLES];
    axle_states_with_shapes(m, seg, t, y, ax, phi);

    /* vehicle: m_i u_i'' = S_i - T_i + F_i Y'(x_i); body bounce and pitch */
    for (int i = 0; i < VBI_VEHICLE_DOFS; i++) ydot[i] = y[VBI_VEHICLE_DOFS + i];
    for (int i = 0; i < VBI_AXLES; i++) {
        double vertical_traction = m->slope_traction ? ax[i].traction * ax[i].deck_slope : 0.0;
        ydot[4 + i] = (ax[i].suspension_force - ax[i].tyre_force + vertical_traction) / m->axle_mass[i];
    }
    double a = m->phase[seg->phase].a;
    const double S_r = ax[VBI_REAR].suspension_force, S_f = ax[VBI_FRONT].suspension_force;
    ydot[6] = (-S_r - S_f) / m->body_mass;
    ydot[7] = (m->cg_distance[VBI_REAR] * S_r - m->cg_distance[VBI_FRONT] * S_f -
               m->body_mass * a * m->cg_height) / m->pitch_inertia;

    /* beam: q_n'' + (c/m + 2 zeta w_n) q_n' + w_n^2 q_n = 2/(mL) sum P_i phi_n(x_i) */
    const double *q = y + 2 * VBI_VEHICLE_DOFS, *q_rate = q + N;
    double *q_dot = ydot + 2 * VBI_VEHICLE_DOFS, *q_acc = q_dot + N;
    double load[VBI_AXLES] = {0.0, 0.0};
    for (int i = 0; i < VBI_AXLES; i++)
        if (ax[i].on_bridge) load[i] = m->modal_load * ax[i].contact_force;
    for (int n = 0; n < N; n++) {
        double force = 0.0;
        for (int i = 0; i < VBI_AXLES; i++)
            if (ax[i].on_bridge) force += load[i] * phi[i][n];
        q_dot[n] = q_rate[n];
        q_acc[n] = force - m->modal_damping[n] * q_rate[n] - m->omega[n] * m->omega[n] * q[n];
    }
}

double vbi_beam_deflection(const vbi_model *m, const double *q, double x)
{
    if (x < 0.0 || x > m->span) return 0.0;
    double phi[VBI_MAX_MODES], slope[VBI_MAX_MODES];
    mode_shapes(m, x, phi, slope);
    double Y = 0.0;
    for (int n = 0; n < m->modes; n++) Y += phi[n] * q[n];
    return Y;
}
