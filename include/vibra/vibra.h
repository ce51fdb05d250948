/*
 * vibra/vibra.h: the whole public API of libvibra.
 */
#ifndef VIBRA_VIBRA_H
#define VIBRA_VIBRA_H

#include "vibra/version.h"
#include "vibra/error.h"
#include "vibra/model.h"
#include "vibra/model_io.h"
#include "vibra/modal.h"
#include "vibra/sdof.h"
#include "vibra/sdof_io.h"
#include "vibra/load.h"
#include "vibra/load_io.h"
#include "vibra/frf.h"
#include "vibra/frf_io.h"
#include "vibra/transient.h"
#include "vibra/transient_io.h"
#include "vibra/signal.h"
#include "vibra/signal_io.h"
#include "vibra/spectrum.h"
#include "vibra/levels.h"
#include "vibra/diagnose.h"
#include "vibra/damping.h"
#include "vibra/frf_estimate.h"
#include "vibra/signal_write.h"
#include "vibra/record.h"
#include "vibra/rspec.h"
#include "vibra/gm.h"
#include "vibra/srs.h"
#include "vibra/rsa.h"
#include "vibra/spectra_io.h"
#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot.h"
#include "vibra/plot_response.h"
#include "vibra/plot_signal.h"
#include "vibra/plot_spectra.h"
#include "vibra/report.h"
#include "vibra/report_response.h"
#include "vibra/report_rsa.h"
#endif

#endif
