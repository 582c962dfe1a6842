/* Internal to the model: event times of the kinematics. */
#ifndef VBI_MODEL_MOTION_H
#define VBI_MODEL_MOTION_H

#include "vbi/model.h"

/* Time at which the front axle has travelled distance d (0 if d <= 0), or
 * INFINITY if the vehicle stops before. */
double vbi_time_to_travel(const vbi_model *m, double d);

#endif
