/*
 * fftw_lock.c: FFTW planning under one mutex (base/fftw_lock_internal.h).
 *
 * A plain pthread mutex rather than fftw_make_planner_thread_safe: that needs
 * libfftw3_threads and a call before the first plan anywhere in the process,
 * which a library cannot promise. Planning is rare (plans are made once per
 * analysis), so the lock costs nothing measurable.
 */
#include "base/fftw_lock_internal.h"

#include <pthread.h>

static pthread_mutex_t planner = PTHREAD_MUTEX_INITIALIZER;

fftw_plan vb_fftw_plan_r2c_1d(int n, double *in, fftw_complex *out, unsigned flags)
{
    pthread_mutex_lock(&planner);
    fftw_plan p = fftw_plan_dft_r2c_1d(n, in, out, flags);
    pthread_mutex_unlock(&planner);
    return p;
}

fftw_plan vb_fftw_plan_c2r_1d(int n, fftw_complex *in, double *out, unsigned flags)
{
    pthread_mutex_lock(&planner);
    fftw_plan p = fftw_plan_dft_c2r_1d(n, in, out, flags);
    pthread_mutex_unlock(&planner);
    return p;
}

fftw_plan vb_fftw_plan_dft_1d(int n, fftw_complex *in, fftw_complex *out, int sign, unsigned flags)
{
    pthread_mutex_lock(&planner);
    fftw_plan p = fftw_plan_dft_1d(n, in, out, sign, flags);
    pthread_mutex_unlock(&planner);
    return p;
}

void vb_fftw_destroy_plan(fftw_plan p)
{
    if (!p) return;
    pthread_mutex_lock(&planner);
    fftw_destroy_plan(p);
    pthread_mutex_unlock(&planner);
}
