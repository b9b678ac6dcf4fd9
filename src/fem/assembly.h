/* Assembly of the reduced residual and tangent: sparsity pattern and per-element scatter map
   built once; each call is gather -> element kernel -> nodal basis change -> scatter. */
#ifndef ANCF_ASSEMBLY_H
#define ANCF_ASSEMBLY_H

#include "core/status.h"
#include "fem/model.h"

/* The reduced system's matrix in CSC form with both triangles stored (the layout of
   linalg's ancf_csc, so the solver layer can wrap these arrays without copying). */
typedef struct {
    int n, nnz;
    int *colptr, *rowind;
    double *values;
    int *elem_eq;  /* n_elements x 8: equation of each element coordinate, -1 if fixed */
    int *scatter;  /* n_elements x 64: index into values of element entry (i, j), -1 if fixed */
} ancf_system;

/* Builds the pattern and scatter map for a model. */
ancf_status ancf_system_init(const ancf_model *m, ancf_system *s);
/* Frees the arrays of s. */
void ancf_system_free(ancf_system *s);

/* Assembles at full coordinates q (ndof) and load factor lambda:
   r = f_int(q) - lambda (f_ext + f_torque(q))  (reduced, nodal basis, length neq),
   rabs (if not NULL) = sum of |element internal force contributions| per equation, the scale
   of the round-off in r; and, if want_tangent, the tangent dr/du into s->values.
   Returns the strain energy. Allocates nothing. */
double ancf_system_assemble(const ancf_model *m, ancf_system *s, const double *q, double lambda,
                            double *r, double *rabs, int want_tangent);

/* The reference load at full coordinates q: p(q) = f_ext + f_torque(q) (reduced, nodal
   basis, length neq), so that r = f_int(q) - lambda p(q) and dr/dlambda = -p. Path following
   needs it for the load direction of the arc-length and displacement constraints. Allocates
   nothing. */
void ancf_system_load(const ancf_model *m, const ancf_system *s, const double *q, double *p);

/* Assembles the reduced constant mass matrix into values (same pattern as s). */
void ancf_system_assemble_mass(const ancf_model *m, const ancf_system *s, double *values);

#endif
