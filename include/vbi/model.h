/* vbi/model.h: the coupled vehicle-bridge equations of MODEL.md.
 *
 * A vbi_model is derived once from a validated case and is read-only after
 * that (as MuJoCo's mjModel): natural frequencies, static axle loads, the
 * kinematics and its event times. The right-hand side below is the whole of
 * MODEL.md's dynamics and knows nothing of SUNDIALS, GL or files.
 *
 * State vector, n = 8 + 2N:
 *   y[0..3]  u_r, u_f, u_b, theta       (downward / nose-down positive)
 *   y[4..7]  their rates
 *   y[8 .. 8+N-1]     q_1 .. q_N         (beam modal coordinates)
 *   y[8+N .. 8+2N-1]  their rates */
#ifndef VBI_MODEL_H
#define VBI_MODEL_H

#include <stdbool.h>

#include "vbi/case.h"

enum { VBI_REAR = 0, VBI_FRONT = 1, VBI_AXLES = 2 };
enum { VBI_VEHICLE_DOFS = 4 };

/* Phases of constant acceleration: two per profile point (a stop may split
 * one) and a lead-in. */
#define VBI_MAX_PHASES (2 * VBI_MAX_PROFILE_POINTS + 4)

/* The entries and exits of two axles and the start of every phase. */
#define VBI_MAX_EVENTS (VBI_MAX_PHASES + 4)

/* From t0 on, until the next phase: front axle at x0 + v0 tau + a tau^2/2,
 * tau = t - t0. A stopped phase has v0 = a = 0. */
typedef struct vbi_motion_phase {
    double t0, x0, v0, a;
} vbi_motion_phase;

typedef struct vbi_model {
    /* bridge */
    double span, mass, EI;
    int modes;
    double omega[VBI_MAX_MODES];      /* omega_n, rad/s */
    double modal_damping[VBI_MAX_MODES]; /* c/m + 2 zeta omega_n, 1/s */
    double modal_load;                /* 2 / (m L): force to modal acceleration */

    /* vehicle; index VBI_REAR / VBI_FRONT */
    double body_mass, pitch_inertia, axle_spacing, cg_height;
    double cg_distance[VBI_AXLES]; /* d_r, d_f */
    double axle_mass[VBI_AXLES];
    double tyre_stiffness[VBI_AXLES], tyre_damping[VBI_AXLES];
    double suspension_stiffness[VBI_AXLES], suspension_damping[VBI_AXLES];
    double static_load[VBI_AXLES]; /* W_i, N */
    double spacing_sin, spacing_cos; /* sin and cos of pi lambda / L (mode shapes at the rear) */

    /* motion: phases of constant acceleration from t = 0 */
    double v0, a, front_start; /* of the first phase */
    int n_phases;
    vbi_motion_phase phase[VBI_MAX_PHASES];
    double t_stop; /* when it stops for good; INFINITY if it never does */
    double t_end;

    /* physics */
    bool slope_traction, convective_term;
    double gravity;

    /* times in (0, t_end) where the right-hand side is discontinuous,
     * ascending: axle entries and exits, the stop */
    int n_events;
    double event_time[VBI_MAX_EVENTS];

    /* output points: probe positions in m */
    int n_probes;
    double probe_x[VBI_MAX_PROBES];
} vbi_model;

/* Kinematics of the vehicle at time t. */
typedef struct vbi_kinematics {
    double x[VBI_AXLES]; /* axle positions x_r, x_f */
    double v, a;         /* speed and acceleration (0 once stopped) */
    bool stopped;
} vbi_kinematics;

/* Which axles are on the span during one integration segment. The
 * integrator fixes this per segment so that the right-hand side stays smooth
 * inside a step even when a stage lands a hair past an event time. */
typedef struct vbi_segment {
    double t0, t1;
    bool on_bridge[VBI_AXLES];
    int phase; /* the motion phase of the whole segment */
} vbi_segment;

/* Derives the model from a validated case. Fails (VBI_ERR_INPUT) when the
 * default end time does not exist, e.g. a vehicle that never reaches the span. */
vbi_status vbi_model_init(vbi_model *m, const vbi_case *c, char *err, size_t errsz);

/* Absolute-tolerance scale of each state variable: 1 for displacements and
 * the pitch, and for each rate the natural frequency of its coordinate
 * (omega_n for q_n', sqrt(k/m) of the uncoupled vehicle coordinate), so one
 * atol in metres asks the same accuracy of a displacement and of its rate
 * over one radian of its motion. Without it the rates of high modes would
 * be resolved far below the accuracy of their tiny displacements. */
void vbi_model_tolerance_scales(const vbi_model *m, double *scale);

/* Number of state variables, 8 + 2N. */
int vbi_model_state_size(const vbi_model *m);

/* Position, speed and acceleration at time t (MODEL.md "Motion"). */
vbi_kinematics vbi_model_kinematics(const vbi_model *m, double t);

/* The segment between consecutive event times that contains [t0, t1]. */
vbi_segment vbi_model_segment(const vbi_model *m, double t0, double t1);

/* dy/dt = f(t, y) within segment seg. */
void vbi_coupled_rhs(const vbi_model *m, const vbi_segment *seg, double t,
                     const double *y, double *ydot);

/* Beam deflection Y(x) from modal coordinates q (downward positive). */
double vbi_beam_deflection(const vbi_model *m, const double *q, double x);

/* What acts at one axle at one time (MODEL.md "Vehicle"). */
typedef struct vbi_axle_state {
    double x;                /* position along the span, m */
    bool on_bridge;
    double road, road_rate;  /* r_i and its rate (with the convective term) */
    double deck_slope;       /* Y'(x_i), 0 off the span */
    double suspension_force; /* S_i, positive in compression */
    double tyre_force;       /* T_i, positive in compression */
    double traction;         /* F_i = W_i a / g */
    double contact_force;    /* P_i = W_i + T_i - F_i Y'(x_i), N */
} vbi_axle_state;

/* The state of both axles at time t, state y, within segment seg. */
void vbi_axle_states(const vbi_model *m, const vbi_segment *seg, double t, const double *y,
                     vbi_axle_state axles[VBI_AXLES]);

/* Largest mid-span deflection of the exact Euler-Bernoulli influence line
 * under the two static axle loads (MODEL.md's DAF reference). */
double vbi_static_midspan_max(const vbi_model *m);

#endif
