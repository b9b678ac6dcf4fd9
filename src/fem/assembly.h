/* Assembly of the reduced residual and tangent: sparsity pattern and per-element scatter map
   built once; each call is gather -> element kernel -> nodal basis change -> scatter, over the
   elements on one or more threads with results bit-identical to the serial run. */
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
    int threads;   /* threads the element loop runs on (see ancf_system_set_threads) */
    struct ancf_assembly_work *work; /* private: ownership masks, energies, thread pool */
} ancf_system;

/* Elements from which the automatic rule assembles on more than one thread. Measured on a
   2-core AMD EPYC VM (README, Speed, "Parallel assembly"): 2 threads pay from 16 elements on
   in back-to-back assemblies and from 48-64 in a whole static solve (Newton, a factorisation
   between assemblies); when the other core is busy they cost 0-5 %. */
#define ANCF_ASSEMBLY_PARALLEL_MIN 64

/* Builds the pattern and scatter map for a model, directly from the element connectivity
   (rows ascending within each column), and sets the automatic thread count
   (ancf_system_set_threads(s, 0)). */
ancf_status ancf_system_init(const ancf_model *m, ancf_system *s);
/* Frees the arrays of s and stops its threads. */
void ancf_system_free(ancf_system *s);

/* Most threads an element loop runs on. */
#define ANCF_ASSEMBLY_MAX_THREADS 256

/* Sets the number of threads of the element loop. n >= 1: exactly n, but at most one per
   element and ANCF_ASSEMBLY_MAX_THREADS (ANCF_THREADS does not apply). n = 0, automatic:
   serial below ANCF_ASSEMBLY_PARALLEL_MIN elements, else min(ancf_threads_available(),
   elements / (ANCF_ASSEMBLY_PARALLEL_MIN / 2)), i.e. the CPUs the process may use, capped by
   the environment variable ANCF_THREADS (ANCF_THREADS=1 keeps every automatic choice serial).
   The results of ancf_system_assemble do not depend on the thread count, bit for bit: each
   value is summed in element order whatever the split. Starts a persistent pool of n - 1
   workers (stopping the previous one); call it outside the Newton loop. On ANCF_ERR_NOMEM or
   ANCF_ERR_UNSUPPORTED (threads cannot be started) the system stays usable, serially. */
ancf_status ancf_system_set_threads(ancf_system *s, int n);
/* Threads the element loop of s runs on (1 = serial). */
int ancf_system_threads(const ancf_system *s);
/* The automatic thread count for a model of n_elements elements (the rule above). */
int ancf_assembly_auto_threads(int n_elements);

/* Assembles at full coordinates q (ndof) and load factor lambda:
   r = f_int(q) - lambda (f_ext + f_torque(q))  (reduced, nodal basis, length neq),
   rabs (if not NULL) = sum of |element internal force contributions| per equation, the scale
   of the round-off in r; and, if want_tangent, the tangent dr/du into s->values.
   Returns the strain energy. Runs on s->threads threads, bit-identical for any count.
   Allocates nothing. */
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
