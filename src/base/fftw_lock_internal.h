/*
 * fftw_lock_internal.h: FFTW planning under one process-wide lock (library only).
 *
 * FFTW's planner keeps global state (wisdom, the plan cache): fftw_plan_* and
 * fftw_destroy_plan must never run in two threads at once, while
 * fftw_execute on distinct plans may. Every plan the library makes or
 * destroys goes through these wrappers, so analyses may run side by side in
 * threads. They behave as the FFTW calls of the same name.
 */
#ifndef VIBRA_FFTW_LOCK_INTERNAL_H
#define VIBRA_FFTW_LOCK_INTERNAL_H

#include <fftw3.h>

fftw_plan vb_fftw_plan_r2c_1d(int n, double *in, fftw_complex *out, unsigned flags);
fftw_plan vb_fftw_plan_c2r_1d(int n, fftw_complex *in, double *out, unsigned flags);
fftw_plan vb_fftw_plan_dft_1d(int n, fftw_complex *in, fftw_complex *out, int sign, unsigned flags);
/* fftw_destroy_plan; p may be NULL. */
void vb_fftw_destroy_plan(fftw_plan p);

#endif
