/* MODEL.md's static reference for the DAF: the largest mid-span deflection of
 * the exact Euler-Bernoulli influence line under the two static axle loads. */
#include <math.h>

#include "vbi/model.h"

/* Mid-span deflection under a unit load at xi: xi (3L^2 - 4xi^2) / (48 EI) for
 * xi <= L/2, mirrored beyond, zero off the span. */
static double midspan_influence(const vbi_model *m, double xi)
{
    double L = m->span;
    if (xi <= 0.0 || xi >= L) return 0.0;
    if (xi > 0.5 * L) xi = L - xi;
    return xi * (3.0 * L * L - 4.0 * xi * xi) / (48.0 * m->EI);
}

static double static_midspan(const vbi_model *m, double x_front)
{
    return m->static_load[VBI_FRONT] * midspan_influence(m, x_front) +
           m->static_load[VBI_REAR] * midspan_influence(m, x_front - m->axle_spacing);
}

/* Golden-section search for the maximum of static_midspan on [a, b]. */
static double golden_max(const vbi_model *m, double a, double b)
{
    const double r = 0.5 * (sqrt(5.0) - 1.0);
    double c = b - r * (b - a), d = a + r * (b - a);
    double fc = static_midspan(m, c), fd = static_midspan(m, d);
    for (int it = 0; it < 200 && b - a > 1e-13 * m->span; it++) {
        if (fc > fd) { b = d; d = c; fd = fc; c = b - r * (b - a); fc = static_midspan(m, c); }
        else { a = c; c = d; fc = fd; d = a + r * (b - a); fd = static_midspan(m, d); }
    }
    return static_midspan(m, 0.5 * (a + b));
}

double vbi_static_midspan_max(const vbi_model *m)
{
    /* The load position x_front runs over [0, L + lambda]; between the kinks
     * (an axle at a support or at mid-span) the curve is a cubic, so a coarse
     * scan per piece followed by a golden-section refinement finds its maximum. */
    double L = m->span, lam = m->axle_spacing;
    double kinks[] = {0.0, 0.5 * L, L, lam, 0.5 * L + lam, L + lam};
    double best = 0.0;
    for (int i = 0; i < 6; i++) best = fmax(best, static_midspan(m, kinks[i]));
    const int scan = 256;
    for (int i = 0; i <= scan; i++) {
        double x = (L + lam) * i / scan;
        double h = (L + lam) / scan;
        double f = static_midspan(m, x);
        double fl = static_midspan(m, x - h), fr = static_midspan(m, x + h);
        if (f >= fl && f >= fr) best = fmax(best, golden_max(m, fmax(0.0, x - h), x + h));
    }
    return best;
}
