/*
 * stab_json_impl.h: the "stabilisation" member of the identified-modes JSON
 * (docs/ema.md, docs/oma.md), shared by the EMA and OMA writers.
 */
#ifndef VIBRA_STAB_JSON_IMPL_H
#define VIBRA_STAB_JSON_IMPL_H

#include "vibra/ident/stab.h"
#include "vibra/write/json.h"

/* "stabilisation": {"orders": [{"order": n, "poles": [{"freq_hz", "zeta",
 * "status"}, ...]}, ...]} */
void stab_json_write(vb_json *js, const vb_stab_diagram *d);

#endif
