/*
 * vibra/report/report_response.h: the report's frequency-response and time-response
 * sections (needs PLplot, like vibra/report.h).
 *
 * vb_report_frf adds "Frequency response": the receptance at the DOF where
 * the first force load acts (else the last DOF with mass) for a unit force
 * there (vb_frf_solve defaults: direct, 0 .. 2 × the highest natural
 * frequency, refined peaks), its Bode figure and a table of the peaks with
 * Q and ζ from the half-power bandwidth.
 *
 * vb_report_response adds "Time response" when loads has a load or an
 * initial condition (otherwise it adds nothing and returns VB_OK): the exact
 * method over 10 fundamental periods (at least 5 periods of the slowest
 * harmonic load and 3 fundamental periods past the last load event; at most
 * 200 000 steps), the displacement, velocity and acceleration figure (at most
 * 4000 points per line) and a table of each DOF's peak |x|, |v|, |a| with the
 * time of the peak displacement.
 */
#ifndef VIBRA_REPORT_RESPONSE_H
#define VIBRA_REPORT_RESPONSE_H

#include "vibra/base/error.h"
#include "vibra/model/load.h"
#include "vibra/model/system.h"
#include "vibra/report/report.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

int vb_report_frf(vb_report *rep, const vb_model *model, const vb_system *sys,
                  const vb_loads *loads, vb_error *err);

int vb_report_response(vb_report *rep, const vb_model *model, const vb_system *sys,
                       const vb_loads *loads, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
