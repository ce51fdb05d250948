/*
 * test_fftw_threads.c: spectra planned and computed in several threads at once.
 *
 * FFTW's planner is not thread-safe; the library plans under one lock
 * (src/base/fftw_lock.c). Threads that each make, use and free their own
 * plans over and over must all get the single-thread result, bit for bit
 * (FFTW_ESTIMATE plans of one size are the same plan), and never crash (the
 * ASan build catches the races a missing lock causes in FFTW's plan cache).
 */
#include <math.h>
#include <pthread.h>
#include <string.h>

#include "check.h"
#include "vibra/signal/diagnose.h"
#include "vibra/signal/frf_estimate.h"
#include "vibra/signal/spectrum.h"

#define N_THREADS 4
#define N_ROUNDS  40
#define N_SAMPLES 4096

static double x[N_SAMPLES], y[N_SAMPLES];

typedef struct job {
    size_t nfft;
    double sum; /* of the spectrum values of the last round */
    int failures;
} job;

static double spectrum_sum(size_t nfft, int *fail)
{
    vb_spectrum_opts o = vb_spectrum_opts_default();
    o.nfft = nfft;
    vb_spectrum s;
    if (vb_spectrum_compute(N_SAMPLES, x, 1000, &o, &s, NULL)) {
        (*fail)++;
        return NAN;
    }
    double sum = 0;
    for (size_t k = 0; k < s.n_bins; k++)
        sum += s.value[k];
    vb_spectrum_free(&s);
    /* other planners too: envelope (forward and inverse plans) and FRF estimate */
    vb_envelope e;
    vb_envelope_opts eo = vb_envelope_opts_default();
    eo.f_lo_hz = 100, eo.f_hi_hz = 300;
    if (vb_envelope_compute(N_SAMPLES, x, 1000, &eo, &e, NULL))
        (*fail)++;
    else
        vb_envelope_free(&e);
    vb_frf_estimate_opts fo = vb_frf_estimate_opts_default();
    fo.nfft = nfft;
    vb_frf_estimate h;
    if (vb_frf_estimate_compute(N_SAMPLES, x, y, 1000, &fo, &h, NULL))
        (*fail)++;
    else
        vb_frf_estimate_free(&h);
    return sum;
}

static void *worker(void *arg)
{
    job *j = arg;
    for (int r = 0; r < N_ROUNDS; r++)
        j->sum = spectrum_sum(j->nfft, &j->failures);
    return NULL;
}

Test(fftw_threads, threads_planning_at_once_get_the_serial_result)
{
    for (size_t i = 0; i < N_SAMPLES; i++) {
        x[i] = sin(0.3871 * (double)i) + 0.25 * cos(1.9013 * (double)i);
        y[i] = 0.5 * x[i] + 0.1 * sin(0.7 * (double)i);
    }
    static const size_t sizes[N_THREADS] = {256, 512, 256, 1024};
    double want[N_THREADS];
    int fail = 0;
    for (int t = 0; t < N_THREADS; t++)
        want[t] = spectrum_sum(sizes[t], &fail);
    cr_assert_eq(fail, 0);
    pthread_t th[N_THREADS];
    job jobs[N_THREADS];
    for (int t = 0; t < N_THREADS; t++) {
        jobs[t] = (job){.nfft = sizes[t]};
        cr_assert_eq(pthread_create(&th[t], NULL, worker, &jobs[t]), 0);
    }
    for (int t = 0; t < N_THREADS; t++)
        pthread_join(th[t], NULL);
    for (int t = 0; t < N_THREADS; t++) {
        cr_expect_eq(jobs[t].failures, 0, "thread %d: %d failures", t, jobs[t].failures);
        cr_expect_eq(jobs[t].sum, want[t], "thread %d (nfft %zu): %.17g, want %.17g", t, sizes[t],
                     jobs[t].sum, want[t]);
    }
}
