/*
 * order_track.c: computed order tracking (vibra/signal/runup.h): band-limited
 * resampling of a signal to uniform shaft angle and order spectra per block
 * of revolutions.
 *
 * Each angle sample j (theta_j = 2 pi j / S) gets its time t_j by inverting
 * the speed law, then y_j = sum_i x_i h_j(t_j - i/fs) / sum_i h_j(...) with
 * the Kaiser-windowed sinc h_j(tau) = sinc(2 fc tau) w(2 fc tau / Z) whose
 * cutoff fc = 0.75 (S/2) f_rot follows the local speed (f_rot the mean speed
 * of the pulse interval holding t_j), capped at 0.75 fs/2: the interpolation
 * kernel is the anti-alias filter (Smith & Gossett 1984, "A flexible
 * sampling-rate conversion method", ICASSP; J. O. Smith, "Digital Audio
 * Resampling", CCRMA). Kaiser beta = 0.1102 (80 - 8.7) for 80 dB stopband
 * (Kaiser 1974); Z = 8 zero crossings each side; the kernel is tabulated at
 * 1024 points per zero crossing and linearly interpolated.
 *
 * Cost per input second: about 2 Z fs / 0.75 kernel taps, whatever the speed
 * (a slow shaft has fewer output samples but wider kernels). Memory: the
 * input samples one kernel wide, one block, and the growing tracks.
 */
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/fftw_lock_internal.h"
#include "signal/runup_impl.h"
#include "vibra/base/alloc.h"
#include "vibra/signal/window.h"

#define PI     3.14159265358979323846
#define TWO_PI 6.28318530717958647692
#define ZC     8    /* zero crossings each side */
#define TAB_L  1024 /* table points per zero crossing */
#define KBETA  7.857
#define CUT    0.75 /* fc as a fraction of the output (or input) Nyquist */
#define CHUNK  65536

struct vb_order_plan {
    size_t S, R, N, n_orders;
    double *orders;
    double fs; /* rate of buf: the input's, or the decimated rate fs / D */
    /* stage 1 (D > 1): linear-phase FIR low-pass h[0..2M] and decimation */
    size_t D, M;
    double *fir;
    double *raw; /* input samples raw_base .. raw_base + raw_len - 1 */
    size_t raw_cap, raw_len, raw_base, next_m;
    size_t n_pushed;
    double last_t, last_th, last_w; /* the last angle sample's time, angle, speed */
    const vb_speed_law *law;
    double theta_end;
    double *tab, *dtab; /* kernel table and its forward differences */
    double *buf;        /* input samples base .. base + len - 1 */
    size_t cap, len, base;
    size_t blk, j, seg; /* block index, sample in it, speed-law segment cursor */
    int done;
    double t_start;
    double *block, *win, wsum;
    double *in;
    fftw_complex *out;
    fftw_plan fft;
    size_t nb, capb;              /* blocks finished */
    double *rpm, *time, *re, *im; /* re, im: n_orders per block */
    int keep;
    double *spectra;
};

vb_order_opts vb_order_opts_default(void)
{
    vb_order_opts o = {64, 8, 1, NULL, 0};
    return o;
}

static double bessel_i0(double x)
{
    double sum = 1, term = 1, q = 0.25 * x * x;
    for (int k = 1; k < 200 && term > 1e-17 * sum; k++) {
        term *= q / ((double)k * (double)k);
        sum += term;
    }
    return sum;
}

static void fill_table(double *tab, double *dtab)
{
    size_t n = 2 * ZC * TAB_L + 1;
    double i0b = bessel_i0(KBETA);
    for (size_t i = 0; i < n; i++) {
        double u = (double)i / TAB_L - ZC, r = u / ZC;
        double sinc = u == 0 ? 1 : sin(PI * u) / (PI * u);
        double w = bessel_i0(KBETA * sqrt(fmax(0, 1 - r * r))) / i0b;
        tab[i] = sinc * w;
    }
    tab[n] = 0;
    for (size_t i = 0; i < n; i++)
        dtab[i] = tab[i + 1] - tab[i];
    dtab[n] = 0;
}

static int check_opts(const vb_order_opts *o, double fs, const vb_speed_law *law, vb_error *err)
{
    if (o->samples_per_rev < 8 || o->samples_per_rev % 2)
        return vb_error_set(err, VB_EINVAL, "samples per rev must be even and >= 8, not %zu",
                            o->samples_per_rev);
    if (o->block_revs < 1) return vb_error_set(err, VB_EINVAL, "block revs must be >= 1");
    if (!(fs > 0 && isfinite(fs))) return vb_error_set(err, VB_EINVAL, "sample rate must be > 0");
    if (o->n_orders < 1 || (o->n_orders > 1 && !o->orders))
        return vb_error_set(err, VB_EINVAL, "no orders to track");
    double lim = (double)o->samples_per_rev / 4, lo, hi;
    vb_speed_law_range(law, &lo, &hi);
    for (size_t i = 0; i < o->n_orders; i++) {
        double n = o->orders ? o->orders[i] : 1, k = n * (double)o->block_revs;
        if (!(n > 0) || !isfinite(n) || fabs(k - round(k)) > 1e-9 * k)
            return vb_error_set(err, VB_EINVAL,
                                "order %g is not a positive multiple of 1/%zu (1 / block revs)", n,
                                o->block_revs);
        if (n > lim)
            return vb_error_set(err, VB_EINVAL,
                                "order %g is above the limit %g orders: the anti-alias passband "
                                "is a quarter of the %zu samples per rev (angle-domain Nyquist "
                                "%g orders); raise --samples-per-rev",
                                n, lim, o->samples_per_rev, 2 * lim);
        if (n * hi / 60 > fs / 4)
            return vb_error_set(err, VB_EINVAL,
                                "order %g at the highest speed %.6g rpm is %.6g Hz, above the "
                                "limit fs/4 = %g Hz of the signal's passband",
                                n, hi, n * hi / 60, fs / 4);
    }
    return VB_OK;
}

void vb_order_plan_free(vb_order_plan *p)
{
    if (!p) return;
    if (p->fft) vb_fftw_destroy_plan(p->fft);
    fftw_free(p->in);
    fftw_free(p->out);
    free(p->orders);
    free(p->fir);
    free(p->raw);
    free(p->tab);
    free(p->dtab);
    free(p->buf);
    free(p->block);
    free(p->win);
    free(p->rpm);
    free(p->time);
    free(p->re);
    free(p->im);
    free(p->spectra);
    free(p);
}

static int plan_alloc(vb_order_plan *p)
{
    size_t nt = 2 * ZC * TAB_L + 2;
    p->orders = vb_calloc(p->n_orders, sizeof *p->orders);
    p->tab = vb_calloc(nt, sizeof *p->tab);
    p->dtab = vb_calloc(nt, sizeof *p->dtab);
    p->block = vb_calloc(p->N, sizeof *p->block);
    p->win = vb_calloc(p->N, sizeof *p->win);
    p->in = fftw_alloc_real(p->N);
    p->out = fftw_alloc_complex(p->N / 2 + 1);
    if (!p->orders || !p->tab || !p->dtab || !p->block || !p->win || !p->in || !p->out)
        return VB_ENOMEM;
    p->fft = vb_fftw_plan_r2c_1d((int)p->N, p->in, p->out, FFTW_ESTIMATE);
    return p->fft ? VB_OK : VB_ENOMEM;
}

/* Stage 1: when the highest tracked frequency (n_max at the highest speed)
 * is far below fs, the record is first low-passed and decimated by D so that
 * fs / D >= 4.4 n_max f_max: a Kaiser-windowed sinc FIR (90 dB, beta 8.96,
 * Kaiser's length formula) passing 0.26 fs/D (above every tracked order, and
 * the kernel's whole passband at its cap 0.75 fs/D / 2) and stopping at
 * fs/(2D); odd length 2M + 1, symmetric, so its delay of M samples is exact
 * and decimated sample m is the input at time m D / fs. */
static int design_stage1(vb_order_plan *p, const vb_speed_law *law)
{
    double lo, hi, nmax = 0;
    vb_speed_law_range(law, &lo, &hi);
    for (size_t i = 0; i < p->n_orders; i++)
        nmax = fmax(nmax, p->orders[i]);
    if (p->keep) nmax = fmax(nmax, (double)p->S / 4); /* spectra valid to S/4 */
    double need = 4.4 * nmax * hi / 60;
    size_t D = need > 0 ? (size_t)floor(p->fs / need) : 1;
    p->D = D < 2 ? 1 : (D > 512 ? 512 : D);
    if (p->D == 1) return VB_OK;
    double fsd = p->fs / (double)p->D, fp = 0.26 * fsd, fst = 0.5 * fsd;
    double wc = 0.5 * (fp + fst) / p->fs, dw = 2 * PI * (fst - fp) / p->fs, beta = 8.96;
    p->M = (size_t)ceil((90.0 - 8) / (2.285 * dw) / 2) + 1;
    p->fir = vb_calloc(2 * p->M + 1, sizeof *p->fir);
    if (!p->fir) return VB_ENOMEM;
    double i0b = bessel_i0(beta), sum = 0;
    for (size_t k = 0; k <= 2 * p->M; k++) {
        double u = (double)k - (double)p->M, r = u / (double)p->M;
        double sinc = u == 0 ? 2 * wc : sin(2 * PI * wc * u) / (PI * u);
        p->fir[k] = sinc * bessel_i0(beta * sqrt(fmax(0, 1 - r * r))) / i0b;
        sum += p->fir[k];
    }
    for (size_t k = 0; k <= 2 * p->M; k++)
        p->fir[k] /= sum;
    p->fs = fsd;
    p->next_m = (p->M + p->D - 1) / p->D; /* the first output with all its input */
    p->base = p->next_m;
    return VB_OK;
}

int vb_order_plan_create(const vb_order_opts *opts, double fs_hz, const vb_speed_law *law,
                         vb_order_plan **out, vb_error *err)
{
    vb_order_opts o = opts ? *opts : vb_order_opts_default();
    *out = NULL;
    int s = check_opts(&o, fs_hz, law, err);
    if (s) return s;
    vb_order_plan *p = vb_calloc(1, sizeof *p);
    if (!p) return vb_error_set(err, VB_ENOMEM, "out of memory for the order plan");
    p->S = o.samples_per_rev, p->R = o.block_revs, p->N = p->S * p->R;
    p->n_orders = o.n_orders, p->fs = fs_hz, p->law = law, p->keep = o.keep_spectra;
    p->theta_end = law->theta[law->n - 1];
    if (plan_alloc(p)) {
        vb_order_plan_free(p);
        return vb_error_set(err, VB_ENOMEM, "out of memory for the order plan");
    }
    for (size_t i = 0; i < p->n_orders; i++)
        p->orders[i] = o.orders ? o.orders[i] : 1;
    if (design_stage1(p, law)) {
        vb_order_plan_free(p);
        return vb_error_set(err, VB_ENOMEM, "out of memory for the order plan");
    }
    fill_table(p->tab, p->dtab);
    vb_window w = {VB_WINDOW_HANN, 0};
    vb_window_fill(&w, p->N, p->win);
    for (size_t i = 0; i < p->N; i++)
        p->wsum += p->win[i];
    *out = p;
    return VB_OK;
}

/* Time at angle th, moving the segment cursor forward (angles only grow);
 * Newton starts from the last sample's time and speed (1-2 steps). */
static double time_at(vb_order_plan *p, double th)
{
    const vb_speed_law *l = p->law;
    size_t k0 = p->seg;
    while (p->seg + 2 < l->n && l->theta[p->seg + 1] <= th)
        p->seg++;
    double t = p->seg == k0 && p->last_w > 0
                   ? runup_time_near(l, p->seg, th, p->last_t + (th - p->last_th) / p->last_w)
                   : runup_time_on(l, p->seg, th);
    runup_angle_on(l, p->seg, t, &p->last_w);
    p->last_t = t, p->last_th = th;
    return t;
}

/* Time at angle th anywhere in the law (binary search on the angles). */
static double time_of_angle(const vb_speed_law *l, double th)
{
    size_t lo = 0, hi = l->n - 1;
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (l->theta[mid] <= th)
            lo = mid;
        else
            hi = mid;
    }
    return runup_time_on(l, lo, th);
}

static int grow_results(vb_order_plan *p)
{
    if (p->nb < p->capb) return VB_OK;
    size_t c = p->capb ? 2 * p->capb : 64, no = p->n_orders, nk = p->N / 2 + 1;
    double *a = vb_realloc_array(p->rpm, c, sizeof *a);
    if (a) p->rpm = a;
    double *b = vb_realloc_array(p->time, c, sizeof *b);
    if (b) p->time = b;
    double *r = vb_realloc_array(p->re, c * no, sizeof *r);
    if (r) p->re = r;
    double *i = vb_realloc_array(p->im, c * no, sizeof *i);
    if (i) p->im = i;
    double *sp = p->keep ? vb_realloc_array(p->spectra, c * nk, sizeof *sp) : NULL;
    if (sp) p->spectra = sp;
    if (!a || !b || !r || !i || (p->keep && !sp)) return VB_ENOMEM;
    p->capb = c;
    return VB_OK;
}

static int finish_block(vb_order_plan *p)
{
    if (grow_results(p)) return VB_ENOMEM;
    double th0 = TWO_PI * (double)(p->blk * p->R), span = TWO_PI * (double)p->R;
    double t_end = time_of_angle(p->law, th0 + span);
    double t_mid = time_of_angle(p->law, th0 + 0.5 * span);
    for (size_t i = 0; i < p->N; i++)
        p->in[i] = p->block[i] * p->win[i];
    fftw_execute(p->fft);
    size_t b = p->nb;
    p->rpm[b] = 60.0 * (double)p->R / (t_end - p->t_start);
    p->time[b] = t_mid;
    double g = 2 / p->wsum;
    for (size_t o = 0; o < p->n_orders; o++) {
        size_t k = (size_t)llround(p->orders[o] * (double)p->R);
        p->re[b * p->n_orders + o] = g * p->out[k][0];
        p->im[b * p->n_orders + o] = g * p->out[k][1];
    }
    if (p->keep) {
        size_t nk = p->N / 2 + 1;
        for (size_t k = 0; k < nk; k++)
            p->spectra[b * nk + k] = (k ? g : g / 2) * hypot(p->out[k][0], p->out[k][1]);
    }
    p->nb++;
    return VB_OK;
}

/* The interpolated sample at time t with cutoff fc over input i_lo..i_hi. */
static double interpolate(const vb_order_plan *p, double t, double fc, long long i_lo,
                          long long i_hi)
{
    double scale = 2 * fc * TAB_L, step = scale / p->fs;
    double pos = (t - (double)i_lo / p->fs) * scale; /* table offset of u = 2 fc (t - t_i) */
    const double *x = p->buf + (i_lo - (long long)p->base);
    /* index of -u = 2 fc (t_i - t) in the table: i_lo, i_hi are the ceil and
     * floor of (t -+ hw) fs, so q runs within [0, 2 Z L] up to rounding, which
     * (long) truncates to 0 at the low end and the table's two zero entries
     * past 2 Z L absorb at the high end */
    double q = ZC * TAB_L - pos;
    double num = 0, den = 0;
    for (long long i = 0; i <= i_hi - i_lo; i++, q += step) {
        long idx = (long)q;
        double h = p->tab[idx] + (q - (double)idx) * p->dtab[idx];
        num += x[i] * h;
        den += h;
    }
    return num / den;
}

/* Produce angle samples while the kernel's input is at hand. */
static int produce(vb_order_plan *p)
{
    const vb_speed_law *l = p->law;
    long long n_in = (long long)(p->base + p->len);
    double dth = TWO_PI / (double)p->S;
    while (!p->done) {
        double th_blk = TWO_PI * (double)(p->blk * p->R);
        if (th_blk + TWO_PI * (double)p->R > p->theta_end) {
            p->done = 1;
            break;
        }
        double th = th_blk + dth * (double)p->j;
        double t = time_at(p, th);
        size_t k = p->seg;
        double f_rot = (l->theta[k + 1] - l->theta[k]) / (l->t[k + 1] - l->t[k]) / TWO_PI;
        double fc = fmin(CUT * 0.5 * (double)p->S * f_rot, CUT * 0.5 * p->fs);
        double hw = ZC / (2 * fc);
        long long i_lo = (long long)ceil((t - hw) * p->fs);
        long long i_hi = (long long)floor((t + hw) * p->fs);
        if (i_lo < (long long)p->base) { /* before the record (or already dropped) */
            p->blk++, p->j = 0;
            continue;
        }
        if (i_hi >= n_in) break;
        if (p->j == 0) p->t_start = t;
        p->block[p->j++] = interpolate(p, t, fc, i_lo, i_hi);
        if (p->j == p->N) {
            if (finish_block(p)) return VB_ENOMEM;
            p->blk++, p->j = 0;
            /* keep one kernel width before this kernel's start */
            long long keep = i_lo - (i_hi - i_lo) - 1;
            if (keep > (long long)p->base) {
                size_t drop = (size_t)(keep - (long long)p->base);
                memmove(p->buf, p->buf + drop, (p->len - drop) * sizeof *p->buf);
                p->len -= drop, p->base += drop;
            }
        }
    }
    return VB_OK;
}

/* Append x[0..n) to the growing buffer (*buf, *cap, *len). */
static int grow_append(double **buf, size_t *cap, size_t *len, size_t n, const double *x)
{
    if (*len + n > *cap) {
        size_t c = *cap ? *cap : CHUNK;
        while (c < *len + n)
            c *= 2;
        double *b = vb_realloc_array(*buf, c, sizeof *b);
        if (!b) return VB_ENOMEM;
        *buf = b, *cap = c;
    }
    memcpy(*buf + *len, x, n * sizeof *x);
    *len += n;
    return VB_OK;
}

static int append(vb_order_plan *p, size_t n, const double *x)
{
    return grow_append(&p->buf, &p->cap, &p->len, n, x);
}

/* One decimated sample: the symmetric FIR centred on input c. */
static double fir_at(const vb_order_plan *p, size_t c)
{
    const double *x = p->raw + (c - p->raw_base), *h = p->fir + p->M;
    double a0 = h[0] * x[0], a1 = 0, a2 = 0, a3 = 0;
    size_t k = 1, M = p->M;
    for (; k + 3 <= M; k += 4) {
        a0 += h[k] * (x[-(long)k] + x[k]);
        a1 += h[k + 1] * (x[-(long)k - 1] + x[k + 1]);
        a2 += h[k + 2] * (x[-(long)k - 2] + x[k + 2]);
        a3 += h[k + 3] * (x[-(long)k - 3] + x[k + 3]);
    }
    for (; k <= M; k++)
        a0 += h[k] * (x[-(long)k] + x[k]);
    return (a0 + a1) + (a2 + a3);
}

/* Stage 1 on the new raw samples: decimated samples into buf, then produce. */
static int decimate(vb_order_plan *p, size_t n, const double *x)
{
    double out[512];
    if (grow_append(&p->raw, &p->raw_cap, &p->raw_len, n, x)) return VB_ENOMEM;
    size_t end = p->raw_base + p->raw_len;
    while (p->next_m * p->D + p->M < end) {
        size_t k = 0;
        while (k < 512 && p->next_m * p->D + p->M < end)
            out[k++] = fir_at(p, p->next_m++ * p->D);
        if (append(p, k, out) || produce(p)) return VB_ENOMEM;
        if (p->done) break;
    }
    size_t keep = p->next_m * p->D - p->M; /* first input the next output needs */
    if (keep > p->raw_base) {
        size_t drop = keep - p->raw_base;
        memmove(p->raw, p->raw + drop, (p->raw_len - drop) * sizeof *p->raw);
        p->raw_len -= drop, p->raw_base += drop;
    }
    return VB_OK;
}

int vb_order_plan_push(vb_order_plan *p, size_t n, const double *x, vb_error *err)
{
    double z = 0; /* 0 * Inf and 0 * NaN are NaN */
    for (size_t i = 0; i < n; i++)
        z += 0 * x[i];
    for (size_t i = 0; z != 0 && i < n; i++)
        if (!isfinite(x[i]))
            return vb_error_set(err, VB_EINVAL, "sample %zu is not finite", p->n_pushed + i + 1);
    p->n_pushed += n;
    if (p->done) return VB_OK;
    for (size_t off = 0; off < n; off += CHUNK) {
        size_t m = n - off < CHUNK ? n - off : CHUNK;
        int s = p->D > 1 ? decimate(p, m, x + off) : (append(p, m, x + off) || produce(p));
        if (s) return vb_error_set(err, VB_ENOMEM, "out of memory while order tracking");
    }
    return VB_OK;
}

void vb_order_result_free(vb_order_result *r)
{
    if (!r) return;
    free(r->orders);
    free(r->rpm);
    free(r->time_s);
    free(r->amplitude);
    free(r->phase_deg);
    free(r->spectra);
    memset(r, 0, sizeof *r);
}

static void unwrap_deg(size_t n, double *ph)
{
    for (size_t b = 1; b < n; b++) {
        double d = ph[b] - ph[b - 1];
        ph[b] -= 360 * round(d / 360);
    }
}

int vb_order_plan_result(const vb_order_plan *p, vb_order_result *out, vb_error *err)
{
    memset(out, 0, sizeof *out);
    if (p->nb == 0)
        return vb_error_set(err, VB_EINVAL,
                            "no complete block of %zu revolutions lies inside both the record "
                            "and the speed span",
                            p->R);
    size_t nb = p->nb, no = p->n_orders, nk = p->keep ? p->N / 2 + 1 : 0;
    out->orders = vb_calloc(no, sizeof *out->orders);
    out->rpm = vb_calloc(nb, sizeof *out->rpm);
    out->time_s = vb_calloc(nb, sizeof *out->time_s);
    out->amplitude = vb_calloc(no * nb, sizeof *out->amplitude);
    out->phase_deg = vb_calloc(no * nb, sizeof *out->phase_deg);
    out->spectra = nk ? vb_calloc(nk * nb, sizeof *out->spectra) : NULL;
    if (!out->orders || !out->rpm || !out->time_s || !out->amplitude || !out->phase_deg ||
        (nk && !out->spectra)) {
        vb_order_result_free(out);
        return vb_error_set(err, VB_ENOMEM, "out of memory for the order tracks");
    }
    out->n_blocks = nb, out->n_orders = no, out->n_order_bins = nk;
    out->order_step = 1.0 / (double)p->R;
    out->samples_per_rev = p->S, out->block_revs = p->R;
    memcpy(out->orders, p->orders, no * sizeof *out->orders);
    memcpy(out->rpm, p->rpm, nb * sizeof *out->rpm);
    memcpy(out->time_s, p->time, nb * sizeof *out->time_s);
    if (nk) memcpy(out->spectra, p->spectra, nk * nb * sizeof *out->spectra);
    for (size_t o = 0; o < no; o++) {
        for (size_t b = 0; b < nb; b++) {
            double re = p->re[b * no + o], im = p->im[b * no + o];
            out->amplitude[o * nb + b] = hypot(re, im);
            out->phase_deg[o * nb + b] = -atan2(im, re) * 180 / PI;
        }
        unwrap_deg(nb, out->phase_deg + o * nb);
    }
    return VB_OK;
}

int vb_order_track(size_t n, const double *x, double fs_hz, const vb_speed_law *law,
                   const vb_order_opts *opts, vb_order_result *out, vb_error *err)
{
    vb_order_plan *p = NULL;
    memset(out, 0, sizeof *out);
    int s = vb_order_plan_create(opts, fs_hz, law, &p, err);
    if (!s) s = vb_order_plan_push(p, n, x, err);
    if (!s) s = vb_order_plan_result(p, out, err);
    vb_order_plan_free(p);
    return s;
}
