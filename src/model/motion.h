/* Internal to the model: the motion phases and their event times. */
#ifndef VBI_MODEL_MOTION_H
#define VBI_MODEL_MOTION_H

#include "vbi/model.h"

/* Builds vehicle v's phases (and t_stop) from a motion whose positions are
 * already along its direction of travel (xi = direction * x). */
void motion_build(vbi_model_vehicle *v, const vbi_motion *mo);

/* Index of the phase of v in force at time t. */
int motion_phase_at(const vbi_model_vehicle *v, double t);

/* Front-wheel travel xi and speed at time t within phase p (inline: the
 * right-hand side asks it for every vehicle at every stage). */
static inline void motion_phase_state(const vbi_motion_phase *p, double t, double *xi,
                                          double *speed)
{
    double tau = t - p->t0;
    *xi = p->x0 + p->v0 * tau + 0.5 * p->a * tau * tau;
    *speed = p->v0 + p->a * tau;
}

/* Time at which v's front wheel has travelled to xi (0 if it starts past it),
 * or INFINITY if it never does. */
double time_to_reach(const vbi_model_vehicle *v, double xi);

#endif
