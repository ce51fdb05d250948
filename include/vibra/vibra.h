/*
 * vibra/vibra.h: the whole public API of libvibra.
 */
#ifndef VIBRA_VIBRA_H
#define VIBRA_VIBRA_H

#include "vibra/version.h"
#include "vibra/base/alloc.h"
#include "vibra/base/error.h"
#include "vibra/base/expm.h"
#include "vibra/model/model.h"
#include "vibra/model/system.h"
#include "vibra/io/model_io.h"
#include "vibra/modal/modal.h"
#include "vibra/write/modal_write.h"
#include "vibra/response/sdof.h"
#include "vibra/write/response_write.h"
#include "vibra/model/load.h"
#include "vibra/io/load_io.h"
#include "vibra/response/frf.h"
#include "vibra/response/transient.h"
#include "vibra/signal/signal.h"
#include "vibra/io/signal_io.h"
#include "vibra/io/spectrum_read.h"
#include "vibra/signal/spectrum.h"
#include "vibra/signal/window.h"
#include "vibra/signal/levels.h"
#include "vibra/signal/octave.h"
#include "vibra/signal/diagnose.h"
#include "vibra/signal/envelope.h"
#include "vibra/signal/damping_id.h"
#include "vibra/signal/frf_estimate.h"
#include "vibra/write/signal_write.h"
#include "vibra/io/record_read.h"
#include "vibra/spectra/record.h"
#include "vibra/spectra/rspec.h"
#include "vibra/spectra/gm.h"
#include "vibra/spectra/srs.h"
#include "vibra/spectra/rsa.h"
#include "vibra/write/spectra_write.h"
#include "vibra/write/json.h"
#include "vibra/write/outfile.h"
#ifdef VIBRA_HAVE_PLOT
#include "vibra/plot/plot.h"
#include "vibra/plot/plot_response.h"
#include "vibra/plot/plot_signal.h"
#include "vibra/plot/plot_spectra.h"
#include "vibra/report/report.h"
#include "vibra/report/report_response.h"
#include "vibra/report/report_rsa.h"
#include "vibra/report/report_signal.h"
#endif

#endif
