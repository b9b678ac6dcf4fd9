/* Linearised vibration about any configuration, linearised buckling, and the lowest
   eigenvalues of the tangent along a static load path. */
#ifndef ANCF_MODAL_H
#define ANCF_MODAL_H

#include "core/status.h"
#include "fem/model.h"
#include "linalg/eigen.h"
#include "solve/statics.h"

/* Default relative tolerances (see modal.c for the measurements behind them). */
#define ANCF_MODAL_RIGID_RTOL 1e-15
#define ANCF_MODAL_DEGENERATE_RTOL 1e-7

typedef struct {
    int modes;              /* elastic modes wanted, a degenerate group counting once (>= 1) */
    ancf_eigen_options eig; /* method (auto/dense/sparse) and solver settings */
    double shift;           /* shift sigma (< 0) of the eigensolver; >= 0 means automatic:
                               -min(EI / (rhoA L^4), EA / (rhoA L^2)), L the beam length */
    double rigid_rtol;      /* rigid when |omega^2| <= rigid_rtol * omega2_scale; <= 0: default */
    double degenerate_rtol; /* neighbours within this relative distance of omega^2 form one
                               degenerate group; <= 0: default */
} ancf_modal_options;

/* Fills o: 6 modes, automatic method and shift, default tolerances. */
void ancf_modal_options_default(ancf_modal_options *o);

/* One elastic mode: a group of eigenpairs with (numerically) equal omega^2. */
typedef struct {
    int first;          /* index of its first pair in ancf_modal_result.omega2 */
    int multiplicity;   /* number of pairs in the group (2 for a degenerate pair of a ring) */
    double omega2;      /* mean omega^2 of the group (rad^2/s^2) */
    double frequency_hz;/* sqrt(omega2) / (2 pi); NaN-free: negative omega2 gives -sqrt(-omega2)/(2 pi) */
    double spread;      /* max |omega2_i - omega2| / |omega2| within the group */
} ancf_modal_mode;

typedef struct {
    int neq;
    int n_pairs;         /* eigenpairs computed, ascending in omega2 */
    double *omega2;      /* n_pairs */
    double *vectors;     /* neq x n_pairs, column major, M-orthonormal reduced shapes */
    double *omega2_scale;/* n_pairs: |phi|'|K_T||phi| / phi'M phi, the size of the terms that
                            cancel in omega^2 = phi'K_T phi / phi'M phi (the rigid test's scale) */
    int n_rigid;         /* pairs 0 .. n_rigid-1 are rigid-body modes */
    int n_modes;         /* elastic modes found (== options.modes unless the system is small) */
    ancf_modal_mode *modes;
    ancf_eigen_method used;
    double shift;        /* sparse: the shift used */
    int restarts, operator_applies, factorizations;
    double time_s, time_assembly, time_eigen; /* seconds */
} ancf_modal_result;

/* Frees the arrays of r and zeroes it. */
void ancf_modal_result_free(ancf_modal_result *r);

/* Linearised free vibration about the full configuration q (ndof; NULL = the reference) at
   load factor lambda: K_T(q, lambda) phi = omega^2 M phi on the reduced (supports
   eliminated) coordinates, K_T including the load stiffness of configuration-dependent loads.
   At an equilibrium q of load factor lambda these are the small vibrations about it
   (pre-stressed). Computes enough of the lowest pairs that o->modes complete elastic groups
   are known (pairs are added until a distinct frequency follows the last group or the whole
   spectrum is known), classifies the rigid-body modes (|omega^2| <= rigid_rtol *
   omega2_scale: zero within the round-off of its own terms), puts them first, and groups
   the other pairs into modes of equal omega^2 (degenerate pairs). Needs a mass (model rhoA > 0; else
   ANCF_ERR_INVALID). Errors of the eigensolver are passed on (ANCF_ERR_SINGULAR, ...). */
ancf_status ancf_modal_solve(const ancf_model *m, const double *q, double lambda,
                             const ancf_modal_options *o, ancf_modal_result *r);

/* The automatic eigensolver shift of a model: -min(EI / (rhoA L^4), EA / (rhoA L^2)) with mass,
   -min(EI / L^3, EA / L) for an identity mass (massless: K phi = mu phi), L the beam length. */
double ancf_modal_auto_shift(const ancf_model *m, int with_mass);

/* Mode shape as a full configuration for rendering and output: q_out = expand(u_base + a phi)
   (ndof), u_base the reduced state the vibration is about (NULL = reference), phi a reduced
   shape (neq) and a chosen so that the largest nodal position change is `amplitude` (m)
   (a positive, the sign of phi kept). Returns a (0 when phi moves no node: q_out = base).
   work: neq doubles. */
double ancf_modal_shape(const ancf_model *m, const double *u_base, const double *phi,
                        double amplitude, double *work, double *q_out);

/* Linearised buckling about the reference with the scene's load pattern f (load factor 1):
   u1 = K_0^-1 f(q0), K_sigma = d/dt K_T(q0 + t u1, t) at t = 0 (initial stress and
   initial displacement terms of the internal force, minus the load stiffness), and
   (K_0 + lambda K_sigma) phi = 0 for the smallest positive load factors lambda. */
typedef struct {
    int n;                /* positive load factors found */
    double *load_factors; /* n, ascending */
    double *vectors;      /* neq x n buckling shapes (K_0-orthonormal) */
    int n_reversed;       /* negative load factors found (buckling under the reversed load) */
    double *reversed_load_factors; /* their magnitudes, ascending */
    int neq;
    double fd_step;       /* the central-difference step t used for K_sigma */
    ancf_eigen_method used;
    double time_s;
} ancf_buckling_result;

/* Frees the arrays of r and zeroes it. */
void ancf_buckling_result_free(ancf_buckling_result *r);

/* Solves the linearised buckling problem above for the `modes` load factors of smallest
   magnitude, either sign (ARPACK "LM" / both ends of the dense spectrum): the positive ones
   are the buckling loads of the scene's load pattern, the negative ones those of the reversed
   pattern. Needs K_0 positive definite (a supported structure; else ANCF_ERR_SINGULAR) and a
   non-zero load (else ANCF_ERR_INVALID). r->n == 0 with ANCF_OK: no positive load factor
   among them (e.g. the load only stretches the structure). eo NULL = defaults. */
ancf_status ancf_modal_buckling(const ancf_model *m, int modes, const ancf_eigen_options *eo,
                                ancf_buckling_result *r);

/* Lowest eigenvalues of K_T(q(lambda), lambda) phi = omega^2 M phi (M = identity for a
   massless model) along the static load path lambda_i = i * max_load_factor / steps,
   i = 0 .. steps, each equilibrium found by Newton from the previous one. */
typedef struct {
    int steps;              /* >= 1 */
    double max_load_factor; /* > 0 */
    int modes;              /* eigenvalues per state, >= 1 */
    ancf_static_options statics; /* tolerance and max_iterations per step */
    ancf_modal_options modal;    /* eigensolver settings (modes ignored) */
} ancf_load_path_options;

typedef struct {
    int n_states;          /* converged states recorded (the reference is state 0) */
    int modes;
    double *load_factor;   /* n_states */
    double *lowest;        /* n_states x modes, row i = state i, ascending */
    ancf_status status;    /* why the path stopped early (ANCF_OK: reached max_load_factor) */
    int crossed;           /* 1: the lowest eigenvalue changed sign between two states */
    double critical_load_factor; /* zero of the lowest eigenvalue: linear interpolation
                                    between the bracketing states when crossed, else linear
                                    extrapolation of the last two (NaN if not decreasing) */
    double time_s;
} ancf_load_path_result;

/* Frees the arrays of r and zeroes it. */
void ancf_load_path_result_free(ancf_load_path_result *r);

/* Runs the load path with the Newton context nw (of the model to analyse; u is left at the
   last converged state). Newton failures end the path with r->status set and ANCF_OK
   returned (the states so far are valid); eigensolver and memory errors are returned. The
   Newton steps allocate nothing; each state's eigensolve sets up (and frees) its own
   factorisation and workspace. */
ancf_status ancf_modal_load_path(ancf_newton *nw, const ancf_load_path_options *o, double *u,
                                 ancf_load_path_result *r);

#endif
