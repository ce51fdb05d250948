/*
 * vibra/signal/diagnose.h: machine-fault diagnosis from one vibration channel:
 * bearing defect frequencies, shaft-order, gear-mesh and bearing lines (the
 * latter in the envelope spectrum of vibra/signal/envelope.h), and a short
 * list of findings with their evidence.
 *
 * Input is acceleration in m/s^2 (scale g by 9.80665 first). The caller frees
 * results with vb_diagnosis_free.
 */
#ifndef VIBRA_DIAGNOSE_H
#define VIBRA_DIAGNOSE_H

#include <stddef.h>

#include "vibra/base/error.h"
#include "vibra/signal/envelope.h"
#include "vibra/signal/spectrum.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* ---- bearing defect frequencies ------------------------------------------ */

/* Defect frequencies as orders of the shaft speed (multiply by shaft Hz). */
typedef struct vb_bearing_orders {
    double bpfo, bpfi, bsf, ftf;
} vb_bearing_orders;

typedef struct vb_bearing_geometry {
    int n_elements;           /* rolling elements, >= 3 */
    double element_diameter;  /* d, any length unit, > 0 */
    double pitch_diameter;    /* D, same unit, > d */
    double contact_angle_deg; /* phi, [0, 90) */
} vb_bearing_geometry;

/* Kinematic frequencies for a stationary outer ring (e.g. Harris, Rolling
 * Bearing Analysis, ch. 7; Randall & Antoni MSSP 25 (2011) eq. (1)-(4)):
 * r = d/D cos phi; FTF = (1 - r)/2, BPFO = n (1 - r)/2, BPFI = n (1 + r)/2,
 * BSF = D/(2d) (1 - r^2). Validated against the CWRU 6205 multipliers. */
int vb_bearing_orders_from_geometry(const vb_bearing_geometry *g, vb_bearing_orders *out,
                                    vb_error *err);

/* ---- diagnosis ------------------------------------------------------------ */

typedef struct vb_diagnose_opts {
    double shaft_hz;   /* running speed; 0 = estimate from the spectrum */
    int gear_teeth[2]; /* Z1 on the measured shaft, Z2 mating; 0 = no gear */
    int has_bearing;   /* bearing orders below are given */
    vb_bearing_orders bearing;
    vb_envelope_opts envelope;
    size_t nfft;           /* spectrum segment length; 0 = power of 2 giving
                              df <= shaft/20 when known, else 16384 capped by n */
    double snr_min;        /* a line counts when amplitude / median floor >= snr_min; 4 */
    double min_order_mm_s; /* shaft-order findings need the line >= this velocity (mm/s
                              rms): below it a machine runs smoothly whatever the
                              pattern; 0.1 */
} vb_diagnose_opts;

vb_diagnose_opts vb_diagnose_opts_default(void);

#define VB_LABEL_MAX 32

typedef struct vb_line {
    char label[VB_LABEL_MAX];      /* "1x", "2x", "0.5x", "GMF", "GMF-1x", "BPFO", "2xBPFI" */
    double expected_hz;            /* computed frequency */
    int found;                     /* 1: a peak lies within max(2 lines, 2 %) of expected_hz
                                      and no earlier label of the list has it */
    double freq_hz;                /* measured peak near it (interpolated); NAN if not found */
    double amplitude;              /* velocity mm/s rms (orders), acceleration m/s^2 rms
                                      (gear), envelope m/s^2 rms (bearing); 0 if not found */
    double snr;                    /* amplitude / median spectral floor around it; 0 if not found */
    char claimed_by[VB_LABEL_MAX]; /* the earlier label whose peak this window holds ("" if
                                      none): e.g. "GMF" for a sideband window reaching it */
} vb_line;

typedef struct vb_finding {
    char fault[VB_LABEL_MAX];  /* "unbalance", "misalignment", "looseness",
                                  "gear mesh", "outer race", "inner race", "ball", "cage" */
    char evidence[200];        /* one line in words */
    double freq_hz, amplitude; /* the line that supports it */
    const char *amplitude_unit;
    double score; /* larger is stronger evidence */
} vb_finding;

typedef struct vb_diagnosis {
    double shaft_hz;
    int shaft_estimated;
    double velocity_rms_mm_s; /* overall 10-1000 Hz (2-1000 Hz below 10 Hz shaft) */
    double accel_rms;         /* overall m/s^2 rms */
    vb_spectrum velocity;     /* velocity spectrum, mm/s rms per line */
    vb_envelope envelope;     /* empty (n_bins 0) when no bearing data */
    vb_line *lines;           /* spectrum lines (orders, gear) */
    size_t n_lines;
    vb_line *env_lines; /* envelope lines (bearing frequencies and harmonics) */
    size_t n_env_lines;
    vb_finding *findings; /* strongest first */
    size_t n_findings;
} vb_diagnosis;

int vb_diagnose(size_t n, const double *accel_m_s2, double fs_hz, const vb_diagnose_opts *opts,
                vb_diagnosis *out, vb_error *err);
void vb_diagnosis_free(vb_diagnosis *d);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
