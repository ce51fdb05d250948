/*
 * stab_json.c: the stabilisation diagram as JSON (stab_json_impl.h).
 */
#include "write/stab_json_impl.h"

void stab_json_write(vb_json *js, const vb_stab_diagram *d)
{
    vb_json_object_begin(js, "stabilisation");
    vb_json_array_begin(js, "orders");
    for (size_t i = 0; i < d->n_orders; i++) {
        vb_json_object_begin(js, NULL);
        vb_json_integer(js, "order", (long long)d->order[i]);
        vb_json_array_begin(js, "poles");
        for (size_t p = d->first[i]; p < d->first[i + 1]; p++) {
            vb_json_object_begin(js, NULL);
            vb_json_number(js, "freq_hz", d->pole[p].freq_hz);
            vb_json_number(js, "zeta", d->pole[p].zeta);
            vb_json_string(js, "status", vb_stab_status_name(d->pole[p].status));
            vb_json_object_end(js);
        }
        vb_json_array_end(js);
        vb_json_object_end(js);
    }
    vb_json_array_end(js);
    vb_json_object_end(js);
}
