/*
 * runup_impl.h: the speed law's representation, shared by tacho.c (which
 * builds and evaluates it) and order_track.c (which inverts it segment by
 * segment while resampling). Private to src/signal.
 */
#ifndef VIBRA_RUNUP_IMPL_H
#define VIBRA_RUNUP_IMPL_H

#include <stddef.h>

#include "vibra/signal/runup.h"

/* Piecewise-cubic Hermite theta(t) through n >= 2 knots. */
struct vb_speed_law {
    size_t n;
    double *t;     /* knot times, s, strictly increasing */
    double *theta; /* knot angles, rad, strictly increasing */
    double *slope; /* dtheta/dt at the knots, rad/s, > 0 */
};

/* Index k of the segment [t_k, t_k+1] holding t (clamped to 0..n-2). */
size_t runup_segment_at_time(const vb_speed_law *law, double t);
/* Angle and slope on segment k at t. */
double runup_angle_on(const vb_speed_law *law, size_t k, double t, double *slope);
/* The time on segment k where theta(t) = th (th within the segment's angles). */
double runup_time_on(const vb_speed_law *law, size_t k, double th);
/* The same from the first guess t (inside the segment, else its middle). */
double runup_time_near(const vb_speed_law *law, size_t k, double th, double t);

#endif
