/* Kinematics of uniformly variable speed with stopping (MODEL.md "Motion"). */
#include <math.h>

#include "model/motion.h"

vbi_kinematics vbi_model_kinematics(const vbi_model *m, double t)
{
    vbi_kinematics k;
    double tm = t < m->t_stop ? t : m->t_stop; /* parked after the stop */
    double s = m->v0 * tm + 0.5 * m->a * tm * tm;
    k.stopped = t >= m->t_stop;
    k.v = k.stopped ? 0.0 : m->v0 + m->a * t;
    k.a = k.stopped ? 0.0 : m->a;
    k.x[VBI_FRONT] = m->front_start + s;
    k.x[VBI_REAR] = k.x[VBI_FRONT] - m->axle_spacing;
    return k;
}

/* Time at which the front axle has travelled distance d > 0, or INFINITY if
 * it never does (it stops first). Uses the form without cancellation. */
double vbi_time_to_travel(const vbi_model *m, double d)
{
    if (d <= 0.0) return 0.0;
    if (m->a == 0.0) return m->v0 > 0.0 ? d / m->v0 : INFINITY;
    double disc = m->v0 * m->v0 + 2.0 * m->a * d;
    if (disc < 0.0) return INFINITY;
    double t = 2.0 * d / (m->v0 + sqrt(disc));
    return t < m->t_stop ? t : INFINITY;
}
