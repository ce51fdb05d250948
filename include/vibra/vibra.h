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
#include "vibra/report.h"
#endif

#endif
