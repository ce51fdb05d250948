/*
 * system_rows.c: T and Tᵀ of a condensed system, vector by vector (see system_impl.h).
 */
#include <string.h>

#include "model/system_impl.h"
#include "vibra/modal/modal.h"
#include "base/util_impl.h"

void vb_system_t_row(const vb_system *sys, long d, double *row)
{
    memset(row, 0, sys->n * sizeof *row);
    for (size_t i = 0; i < sys->n; i++)
        if ((long)sys->dof[i] == d) {
            row[i] = 1.0;
            return;
        }
    for (size_t k = 0; k < sys->n_massless; k++)
        if ((long)sys->massless[k] == d) {
            for (size_t i = 0; i < sys->n; i++)
                row[i] = VB_AT(sys->R, sys->n_massless, k, i);
            return;
        }
}

void vb_system_t_apply_transpose(const vb_system *sys, const double *g, double *f)
{
    size_t nm = sys->n_massless;
    for (size_t i = 0; i < sys->n; i++) {
        double s = g[sys->dof[i]];
        for (size_t k = 0; k < nm; k++)
            s += VB_AT(sys->R, nm, k, i) * g[sys->massless[k]];
        f[i] = s;
    }
}

double vb_system_influence(const vb_system *sys, long d)
{
    for (size_t i = 0; i < sys->n; i++)
        if ((long)sys->dof[i] == d) return sys->r[i];
    double v = 0;
    for (size_t k = 0; k < sys->n_massless; k++)
        if ((long)sys->massless[k] == d)
            for (size_t i = 0; i < sys->n; i++)
                v += VB_AT(sys->R, sys->n_massless, k, i) * sys->r[i];
    return v;
}

int vb_system_natural_omega(const vb_system *sys, double *omega, vb_error *err)
{
    vb_modal_opts mo = vb_modal_opts_default();
    mo.damped = 0;
    vb_modes m;
    int s = vb_modal_solve(sys, &mo, &m, err);
    if (s) return s;
    for (size_t r = 0; r < sys->n; r++)
        omega[r] = m.kind[r] == VB_MODE_ELASTIC ? m.omega_rad_s[r] : 0;
    vb_modes_free(&m);
    return VB_OK;
}
