/* Internal to the model: the motion phases and their event times. */
#ifndef VBI_MODEL_MOTION_H
#define VBI_MODEL_MOTION_H

#include "vbi/model.h"

/* Builds m's phases (and v0, a, t_stop) from the case's motion. */
void vbi_motion_build(vbi_model *m, const vbi_motion *mo);

/* Index of the phase in force at time t. */
int vbi_motion_phase_at(const vbi_model *m, double t);

/* Front-axle position and speed at time t within phase p. */
void vbi_motion_phase_state(const vbi_motion_phase *p, double t, double *x, double *v);

/* Time at which the front axle has travelled distance d (0 if d <= 0), or
 * INFINITY if it never does. */
double vbi_time_to_travel(const vbi_model *m, double d);

#endif
