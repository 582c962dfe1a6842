/* Optimised kernels for the hot operations of SUNDIALS' serial vector.
 *
 * Debian 12 builds libsundials without optimisation (-O0: every local lives
 * on the stack), and for our 14-element state the vector kernels then cost
 * more than the physics: N_VLinearCombination alone took half of a paper run
 * (callgrind). SUNDIALS lets a user replace entries of a vector's operation
 * table, and clones inherit the table, so the integrators run on the same
 * serial vectors with these kernels compiled at our optimisation level. */
#include <math.h>

#include "solver/fast_vector.h"

static void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(x);
    const realtype *xd = NV_DATA_S(x), *yd = NV_DATA_S(y);
    realtype *zd = NV_DATA_S(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = a * xd[i] + b * yd[i];
}

static void scale(realtype c, N_Vector x, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(x);
    const realtype *xd = NV_DATA_S(x);
    realtype *zd = NV_DATA_S(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = c * xd[i];
}

static void set_constant(realtype c, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(z);
    realtype *zd = NV_DATA_S(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = c;
}

/* z = sum_k c_k X_k in one pass with the k sum unrolled, for the counts the
 * Runge-Kutta stages use: one store per element and loops the compiler
 * vectorises. z may be one of the X (each element is read before written). */
#define LINCOMB_TERM(k) + c[k] * x##k[i]
#define LINCOMB_CASE(count, ...)                                                                   \
    case count: {                                                                                  \
        for (sunindextype i = 0; i < n; i++) zd[i] = c[0] * x0[i] __VA_ARGS__;                      \
        return 0;                                                                                  \
    }

static int linear_combination(int nvec, realtype *c, N_Vector *X, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(z);
    realtype *zd = NV_DATA_S(z);
    if (nvec < 1) return -1;
    const realtype *x0 = NV_DATA_S(X[0]);
    const realtype *x1 = nvec > 1 ? NV_DATA_S(X[1]) : NULL, *x2 = nvec > 2 ? NV_DATA_S(X[2]) : NULL;
    const realtype *x3 = nvec > 3 ? NV_DATA_S(X[3]) : NULL, *x4 = nvec > 4 ? NV_DATA_S(X[4]) : NULL;
    const realtype *x5 = nvec > 5 ? NV_DATA_S(X[5]) : NULL, *x6 = nvec > 6 ? NV_DATA_S(X[6]) : NULL;
    const realtype *x7 = nvec > 7 ? NV_DATA_S(X[7]) : NULL;
    switch (nvec) {
        LINCOMB_CASE(1, )
        LINCOMB_CASE(2, LINCOMB_TERM(1))
        LINCOMB_CASE(3, LINCOMB_TERM(1) LINCOMB_TERM(2))
        LINCOMB_CASE(4, LINCOMB_TERM(1) LINCOMB_TERM(2) LINCOMB_TERM(3))
        LINCOMB_CASE(5, LINCOMB_TERM(1) LINCOMB_TERM(2) LINCOMB_TERM(3) LINCOMB_TERM(4))
        LINCOMB_CASE(6, LINCOMB_TERM(1) LINCOMB_TERM(2) LINCOMB_TERM(3) LINCOMB_TERM(4)
                            LINCOMB_TERM(5))
        LINCOMB_CASE(7, LINCOMB_TERM(1) LINCOMB_TERM(2) LINCOMB_TERM(3) LINCOMB_TERM(4)
                            LINCOMB_TERM(5) LINCOMB_TERM(6))
        LINCOMB_CASE(8, LINCOMB_TERM(1) LINCOMB_TERM(2) LINCOMB_TERM(3) LINCOMB_TERM(4)
                            LINCOMB_TERM(5) LINCOMB_TERM(6) LINCOMB_TERM(7))
    default:
        break;
    }
    /* more terms than our tables use: accumulate, as SUNDIALS does (z may be
     * X[0] but no other X) */
    for (sunindextype i = 0; i < n; i++) zd[i] = c[0] * x0[i];
    for (int k = 1; k < nvec; k++) {
        const realtype *xk = NV_DATA_S(X[k]);
        for (sunindextype i = 0; i < n; i++) zd[i] += c[k] * xk[i];
    }
    return 0;
}

static realtype weighted_square_sum(N_Vector x, N_Vector w)
{
    const sunindextype n = NV_LENGTH_S(x);
    const realtype *xd = NV_DATA_S(x), *wd = NV_DATA_S(w);
    realtype sum = 0.0;
    for (sunindextype i = 0; i < n; i++) {
        realtype p = xd[i] * wd[i];
        sum += p * p;
    }
    return sum;
}

static realtype weighted_rms_norm(N_Vector x, N_Vector w)
{
    return sqrt(weighted_square_sum(x, w) / (realtype)NV_LENGTH_S(x));
}

/* The error weights 1 / (rtol |y| + atol) are rebuilt every step from these. */
static void absolute(N_Vector x, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(x);
    const realtype *xd = NV_DATA_S(x);
    realtype *zd = NV_DATA_S(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = fabs(xd[i]);
}

static void add_constant(N_Vector x, realtype b, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(x);
    const realtype *xd = NV_DATA_S(x);
    realtype *zd = NV_DATA_S(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = xd[i] + b;
}

static void inverse(N_Vector x, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(x);
    const realtype *xd = NV_DATA_S(x);
    realtype *zd = NV_DATA_S(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = 1.0 / xd[i];
}

void use_fast_vector_kernels(N_Vector v)
{
    v->ops->nvabs = absolute;
    v->ops->nvaddconst = add_constant;
    v->ops->nvinv = inverse;
    v->ops->nvlinearsum = linear_sum;
    v->ops->nvscale = scale;
    v->ops->nvconst = set_constant;
    v->ops->nvlinearcombination = linear_combination;
    v->ops->nvwsqrsumlocal = weighted_square_sum;
    v->ops->nvwrmsnorm = weighted_rms_norm;
}
