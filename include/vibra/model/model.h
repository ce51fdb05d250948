/*
 * vibra/model/model.h: lumped-parameter models (their assembly into M, C, K is
 * vibra/model/system.h).
 *
 * A vb_model is a plain description: named degrees of freedom (translation or
 * rotation, each with a mass in kg or an inertia in kg·m², or massless), and
 * two-node elements (springs, dampers) between two DOFs or a DOF and ground.
 * Build one in code with vb_model_create / vb_model_add_dof /
 * vb_model_add_element, or read one from YAML with vb_model_read_yaml
 * (vibra/io.h). The caller owns the model and frees it with vb_model_free.
 * vb_model_assemble (vibra/model/system.h) turns it into a vb_system.
 */
#ifndef VIBRA_MODEL_H
#define VIBRA_MODEL_H

#include <stddef.h>

#include "vibra/base/error.h"

#pragma GCC visibility push(default)
#ifdef __cplusplus
extern "C" {
#endif

/* Index that stands for ground in an element's end. */
#define VB_GROUND (-1L)

typedef enum vb_dof_kind {
    VB_DOF_UNSET = 0,   /* not yet known (massless node); inferred from its elements */
    VB_DOF_TRANSLATION, /* displacement in m, mass in kg, stiffness N/m */
    VB_DOF_ROTATION     /* rotation in rad, inertia in kg·m², stiffness N·m/rad */
} vb_dof_kind;

typedef struct vb_dof {
    char *name; /* unique name, owned by the model */
    vb_dof_kind kind;
    double mass; /* kg or kg·m²; 0 for a massless node */
    long line;   /* line in the model file that defines it, 0 if none */
} vb_dof;

typedef enum vb_element_kind {
    VB_ELEMENT_SPRING, /* value: stiffness k, N/m or N·m/rad */
    VB_ELEMENT_DAMPER  /* value: viscous coefficient c, N·s/m or N·m·s/rad */
} vb_element_kind;

typedef struct vb_element {
    vb_element_kind kind;
    char *label;   /* optional name for messages, owned by the model; may be NULL */
    long a, b;     /* DOF indices, or VB_GROUND */
    double value;  /* k or c, finite and >= 0 */
    int torsional; /* 1 if it can only join rotational DOFs (a shaft) */
    long line;     /* line in the model file, 0 if none */
} vb_element;

typedef enum vb_damping_kind {
    VB_DAMPING_NONE,     /* element dampers only */
    VB_DAMPING_RAYLEIGH, /* C += alpha M + beta K */
    VB_DAMPING_MODAL     /* C += M Phi diag(2 zeta_j omega_j) Phi' M */
} vb_damping_kind;

typedef struct vb_damping {
    vb_damping_kind kind;
    double alpha;       /* Rayleigh mass coefficient, 1/s */
    double beta;        /* Rayleigh stiffness coefficient, s */
    size_t n_zeta;      /* modal: 1 (same ratio for every mode) or one per mode */
    double *zeta;       /* modal damping ratios, owned by the model */
    double loss_factor; /* hysteretic loss factor eta >= 0 (frequency domain only:
                           K -> K(1 + i eta)); 0 for none; adds to the kind above */
    long line;          /* line of the damping entry, 0 if none */
} vb_damping;

typedef struct vb_model {
    char *name;   /* model name, may be NULL */
    char *source; /* file it was read from, NULL if built in code */
    size_t n_dofs;
    vb_dof *dofs;
    size_t n_elements;
    vb_element *elements;
    vb_damping damping;
    size_t cap_dofs, cap_elements; /* allocation bookkeeping */
} vb_model;

/* A new empty model named name (may be NULL). Returns NULL when out of memory. */
vb_model *vb_model_create(const char *name);
void vb_model_free(vb_model *model);

/* "translation", "rotation" ("unset" for a massless DOF not yet inferred). */
const char *vb_dof_kind_name(vb_dof_kind kind);

/* Index of the DOF called name, or -1 if there is none. */
long vb_model_find_dof(const vb_model *model, const char *name);

/* Add a DOF. mass is in kg (translation) or kg·m² (rotation), finite and > 0,
 * or exactly 0 for a massless node. Fails with VB_EMODEL if the name is taken.
 * The new DOF's index is stored in *index when index is not NULL. */
int vb_model_add_dof(vb_model *model, const char *name, vb_dof_kind kind, double mass, long line,
                     long *index, vb_error *err);

/* Add a spring or damper between DOFs a and b (indices or VB_GROUND). value is
 * the stiffness (finite; negative for a negative-stiffness element) or the
 * damping coefficient (finite, >= 0). label may be NULL. */
int vb_model_add_element(vb_model *model, vb_element_kind kind, const char *label, long a, long b,
                         double value, int torsional, long line, vb_error *err);

/* Rayleigh coefficients that give damping ratio zeta at f1_hz and f2_hz:
 * zeta(w) = alpha/(2w) + beta w/2, so alpha = 2 zeta w1 w2/(w1+w2), beta = 2 zeta/(w1+w2).
 * f1_hz, f2_hz > 0 and distinct; zeta >= 0. */
int vb_rayleigh_from_zeta(double zeta, double f1_hz, double f2_hz, double *alpha, double *beta,
                          vb_error *err);

/* Check the model and infer the kind of massless DOFs from their elements.
 * Errors (VB_EMODEL, located at the element's line): an empty model, an element
 * from a DOF to itself, a massless DOF named by only one element (a typo, most
 * likely), a rotational DOF joined to a translational one, a shaft on a
 * translational DOF, a DOF that no element and no mass defines. */
int vb_model_validate(vb_model *model, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
