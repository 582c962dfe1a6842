/* Optimised kernels for SUNDIALS serial vectors (see fast_vector.c for why). */
#ifndef VBI_SOLVER_FAST_VECTOR_H
#define VBI_SOLVER_FAST_VECTOR_H

#include <nvector/nvector_serial.h>

/* Replaces the hot operations of v's table; clones made later inherit them. */
void use_fast_vector_kernels(N_Vector v);

#endif
