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
#include "vibra/base/sparse.h"
#include "vibra/model/nl_element.h"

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

/* One segment of a shaft spring, in order from the element's end a to end b. */
typedef struct vb_shaft_segment {
    double length_m; /* segment length, m (> 0) */
    double k;        /* its torsional stiffness, N·m/rad (> 0) */
} vb_shaft_segment;

typedef struct vb_element {
    vb_element_kind kind;
    char *label;   /* optional name for messages, owned by the model; may be NULL */
    long a, b;     /* DOF indices, or VB_GROUND */
    double value;  /* k or c, finite and >= 0 */
    int torsional; /* 1 if it can only join rotational DOFs (a shaft) */
    long line;     /* line in the model file, 0 if none */
    size_t n_segments;          /* shaft segments (a spring given by geometry), 0 if none */
    vb_shaft_segment *segments; /* owned by the model; 1/value = Σ 1/segments[i].k */
} vb_element;

/* A gear mesh between two rotational DOFs (each gear's inertia is its DOF's J).
 * Sign convention: the rotations of all parallel shafts are measured positive
 * in the same sense (counter-clockwise seen from the same end of the machine),
 * so an external mesh reverses the sense and an internal (ring) mesh keeps it:
 * a rigid mesh imposes theta_b = vb_gear_ratio(g) * theta_a. A flexible mesh
 * (mesh_stiffness > 0) is a spring k_m along the line of action on the mesh
 * deflection delta = r_a theta_a + s r_b theta_b (s = +1 external, -1
 * internal), i.e. it adds k_m [r_a², s r_a r_b; s r_a r_b, r_b²] to K; its
 * rigid limit is the same constraint. */
typedef struct vb_gear {
    long a, b;                 /* DOF indices: driving gear a, driven gear b */
    long teeth_a, teeth_b;     /* tooth counts, > 0 */
    int internal;              /* 0 external mesh (opposite sense), 1 internal mesh */
    double mesh_stiffness;     /* N/m along the line of action; 0 for a rigid mesh */
    double radius_a, radius_b; /* base radii, m: > 0 when mesh_stiffness > 0, else unused */
    long line;                 /* line in the model file, 0 if none */
} vb_gear;

/* A symmetric stiffness matrix joining n DOFs (a beam's point-mass model, a
 * condensed substructure); stamped into K as is. */
typedef struct vb_stiffness_block {
    char *label; /* name for messages, owned; may be NULL */
    size_t n;    /* number of DOFs joined, >= 1 */
    long *dofs;  /* n distinct DOF indices (never ground), owned */
    double *K;   /* n×n symmetric, column-major, owned: N/m, N/rad or N·m/rad by DOF kinds */
    long line;   /* line in the model file, 0 if none */
} vb_stiffness_block;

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

/* Matrices given whole (a finite-element model exported from elsewhere, read
 * from Matrix Market files by the `matrices:` entry of a model file): K, M and
 * optionally C over all of the model's DOFs in DOF order, each symmetric CSC
 * (vibra/base/sparse.h, upper triangle stored). They add to the model's
 * elements, if it also has any; each DOF's `mass` is then the diagonal of M
 * (0 where M has no diagonal entry). Owned by the model. */
typedef struct vb_model_matrices {
    vb_csc *K, *M; /* n_dofs × n_dofs each */
    vb_csc *C;     /* may be NULL */
    long line;     /* line of the `matrices:` entry, 0 if none */
} vb_model_matrices;

typedef struct vb_model {
    char *name;   /* model name, may be NULL */
    char *source; /* file it was read from, NULL if built in code */
    size_t n_dofs;
    vb_dof *dofs;
    size_t n_elements;
    vb_element *elements;
    vb_damping damping;
    size_t n_gears;
    vb_gear *gears;
    size_t n_blocks;
    vb_stiffness_block *blocks;
    size_t n_nonlinear;        /* nonlinear elements (vibra/model/nl_element.h) */
    vb_nl_element *nonlinear;  /* left out of vb_model_assemble's M, C, K */
    vb_model_matrices *matrices; /* whole matrices (large models), NULL if none */
    size_t cap_dofs, cap_elements, cap_gears, cap_blocks, cap_nonlinear; /* bookkeeping */
    struct vb_dof_hash *dof_hash; /* private (model.c): DOF names hashed, for O(1) lookup */
} vb_model;

/* A new empty model named name (may be NULL). Returns NULL when out of memory. */
vb_model *vb_model_create(const char *name);
void vb_model_free(vb_model *model);

/* "translation", "rotation" ("unset" for a massless DOF not yet inferred). */
const char *vb_dof_kind_name(vb_dof_kind kind);

/* Index of the DOF called name, or -1 if there is none. O(1) on average
 * (a hash of the names kept by vb_model_add_dof). */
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

/* Give spring element `element` (an index into model->elements) its shaft
 * segments (copied), in order from end a to end b; every length and k > 0. */
int vb_model_set_shaft_segments(vb_model *model, size_t element, size_t n,
                                const vb_shaft_segment *segments, vb_error *err);

/* Speed ratio of a mesh: theta_b = ratio * theta_a, ratio = -(teeth_a/teeth_b)
 * for an external mesh, +(teeth_a/teeth_b) for an internal one. */
double vb_gear_ratio(const vb_gear *gear);

/* Add a gear mesh (copied). Fails with VB_EMODEL for teeth <= 0, equal or
 * invalid ends, a negative or non-finite mesh stiffness, missing base radii for
 * a flexible mesh, or base radii whose ratio differs from the teeth ratio by
 * more than 1 %. Kinds (rotation only) and loops are checked by vb_model_validate. */
int vb_model_add_gear(vb_model *model, const vb_gear *gear, vb_error *err);

/* Add a stiffness block joining n distinct DOFs (indices, not ground) with the
 * symmetric n×n matrix K (column-major, copied; finite; symmetric to 1e-12
 * relative). label may be NULL. */
int vb_model_add_stiffness_block(vb_model *model, const char *label, size_t n, const long *dofs,
                                 const double *K, long line, vb_error *err);

/* Rayleigh coefficients that give damping ratio zeta at f1_hz and f2_hz:
 * zeta(w) = alpha/(2w) + beta w/2, so alpha = 2 zeta w1 w2/(w1+w2), beta = 2 zeta/(w1+w2).
 * f1_hz, f2_hz > 0 and distinct; zeta >= 0. */
int vb_rayleigh_from_zeta(double zeta, double f1_hz, double f2_hz, double *alpha, double *beta,
                          vb_error *err);

/* Check the model and infer the kind of massless DOFs from their elements.
 * Errors (VB_EMODEL, located at the element's line): an empty model, an element
 * from a DOF to itself, a massless DOF named by only one element (a typo, most
 * likely), a rotational DOF joined to a translational one, a shaft on a
 * translational DOF, a DOF that no element and no mass defines, a gear on a
 * translational DOF, rigid gear meshes that close a loop (the train would be
 * over-constrained; a flexible mesh may close one). */
int vb_model_validate(vb_model *model, vb_error *err);

#ifdef __cplusplus
}
#endif
#pragma GCC visibility pop
#endif
