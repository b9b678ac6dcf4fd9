/* Time integration of M u'' + r(u) = 0 (r = f_int - f_ext on the reduced coordinates of a
   model): trapezoidal rule, generalized-alpha, explicit Verlet; energy bookkeeping; series. */
#ifndef ANCF_DYNAMICS_H
#define ANCF_DYNAMICS_H

#include <signal.h>
#include <stddef.h>

#include "core/status.h"
#include "fem/assembly.h"
#include "fem/model.h"
#include "linalg/linsolve.h"

/* Integrators (the values of ancf_dynamic_def.integrator). */
typedef enum {
    ANCF_DYN_TRAPEZOIDAL = 0,       /* Newmark beta = 1/4, gamma = 1/2 (implicit) */
    ANCF_DYN_GENERALIZED_ALPHA = 1, /* Chung-Hulbert parameters, Arnold-Bruls form (implicit) */
    ANCF_DYN_EXPLICIT = 2           /* velocity Verlet / central difference, consistent mass */
} ancf_dyn_integrator;

/* Newton variants for the implicit integrators (ancf_dynamic_def.newton). */
typedef enum {
    ANCF_DYN_NEWTON_MODIFIED = 0, /* reuse the factorisation while it contracts fast enough */
    ANCF_DYN_NEWTON_FULL = 1      /* new tangent and factorisation at every iterate updated from */
} ancf_dyn_newton;

typedef struct {
    int integrator;          /* ancf_dyn_integrator */
    double dt;               /* time step (the initial one when adaptive), > 0 */
    double t_end;            /* >= 0 */
    double output_every;     /* output interval, >= dt; 0 = every step */
    double rho_inf;          /* generalized-alpha: spectral radius at infinite step, [0, 1] */
    int newton;              /* ancf_dyn_newton */
    double tolerance;        /* Newton: scaled increment (positions / beam length), absolute */
    int max_iterations;      /* Newton updates per step */
    double refactor_theta;   /* modified Newton: refactorise when the contraction exceeds this */
    int adaptive;            /* implicit only: step size from a local error estimate */
    double error_tolerance;  /* adaptive: allowed local error per step (scaled like increments) */
    double dt_min, dt_max;   /* adaptive: bounds of the step (0 = dt * 1e-6, output_every) */
    double blowup_ratio;     /* stop when |E - E0| > ratio * the largest energy scale so far */
    int extrapolate;         /* predictor: 1 = a_{n+1} = 2 a_n - a_{n-1}, 0 = a_{n+1} = a_n */
    /* Checked before every step; when it becomes nonzero the run stops with
       ANCF_ERR_INTERRUPTED, keeping the last completed step. May be NULL. */
    const volatile sig_atomic_t *interrupt;
} ancf_dynamic_options;

/* Energies at one state (J). total = kinetic + strain + gravity - work; drift = total - total(0). */
typedef struct {
    double kinetic;  /* v' M v / 2 */
    double strain;   /* strain energy of the active formulation */
    double gravity;  /* potential of the gravity loads: -int rhoA g . (r - r0) ds (exact) */
    double work;     /* work of the other external loads: dead forces f . u, torques M (theta - theta0) */
    double total;
    double drift;
} ancf_dyn_energy;

/* The state passed to the callbacks (views into the integrator; valid during the call). */
typedef struct {
    double t;
    long step;           /* completed steps */
    double dt;           /* the last step size */
    const double *q;     /* full coordinates (ndof) */
    const double *u;     /* reduced displacement, velocity, acceleration (neq) */
    const double *v;
    const double *a;
    ancf_dyn_energy energy;
} ancf_dyn_state;

typedef struct {
    /* Called at t = 0, at every output time, and once more at the final state when the run
       stops elsewhere (failure, interrupt). */
    void (*output)(void *user, const ancf_dyn_state *s);
    /* Called about every progress_interval seconds of wall time (0 = never). */
    void (*progress)(void *user, const ancf_dyn_state *s, double t_end, double wall_s);
    double progress_interval;
    void *user;
} ancf_dyn_callbacks;

typedef struct {
    ancf_status status;
    int completed;            /* reached t_end */
    double t;                 /* time of the last completed step (the final state) */
    long steps, rejected_steps, outputs;
    long iterations;          /* Newton updates */
    long factorizations;      /* of the iteration matrix (the mass factorisation not counted) */
    long assemblies, tangent_assemblies;
    int max_step_iterations;
    double dt_min_used, dt_max_used;
    double time_s, time_assembly, time_factor, time_solve; /* wall time of the run and its parts */
    ancf_dyn_energy e0, e_end;
    double max_kinetic;       /* max over the steps of the kinetic energy */
    double max_drift;         /* max over the steps of |E - E0| */
    double max_rise;          /* max over the steps of E - E0 (0 if E never rose) */
    int blowup;               /* stopped by the energy blow-up test (status ANCF_ERR_BLOWUP) */
    char message[200];        /* why the run stopped early ("" when completed) */
} ancf_dynamic_result;

/* The integrator: pattern, mass matrix, factorisations and all workspace of one model. */
typedef struct {
    const ancf_model *model;
    ancf_dynamic_options opt;
    double alpha_m, alpha_f, beta, gamma; /* integrator parameters */
    ancf_system sys;          /* pattern; sys.values holds the tangent K */
    double *mass, *jac;       /* M and the iteration matrix M + K / c on the pattern */
    int *mcol, *mrow;         /* compact copy of M without its exact zeros (for products) */
    double *mval;
    ancf_csc Mcsc, Jcsc;
    const ancf_linsolver_ops *ops;
    void *mctx, *jctx;        /* factorisations of M and of the iteration matrix */
    double h_factored;        /* step of the current iteration-matrix factorisation (0 = none) */
    /* state (reduced): current, previous (for rollback and the predictor), trial */
    double *u, *v, *acc, *ap;         /* ap: generalized-alpha pseudo-acceleration */
    double *u1, *v1, *acc1, *ap1;     /* trial of the step being taken */
    double *ap_old;                   /* pseudo-acceleration one step back (predictor) */
    double *u_init;                   /* initial displacement and velocity */
    double *v_init;
    double *q, *r, *w, *ubase, *scale;
    double *uls, *dls;        /* line search: iterate before the last update, and the update */
    double *fg;               /* full-coordinate consistent gravity load (ndof) */
    double *theta, *rp_prev;  /* per torque: unwrapped slope angle, previous r' */
    double omega_max;         /* set by ancf_dynamics_omega_max (0 before) */
    double newton_c;          /* Newton: estimate of C in du_{k+1} ~ C du_k^2 */
    int have_old;             /* ap_old holds the previous step's pseudo-acceleration */
} ancf_dynamics;

/* Options from a scene's dynamic study; zero fields take the documented defaults
   (tolerance 1e-10, 25 iterations, refactor_theta 3e-3, error tolerance 1e-6, blow-up ratio 0.5,
   extrapolating predictor). */
void ancf_dynamic_options_from_def(const ancf_dynamic_def *d, ancf_dynamic_options *o);

/* Checks o; on a problem returns ANCF_ERR_INVALID and writes "key: message" to err. */
ancf_status ancf_dynamic_options_check(const ancf_dynamic_options *o, char *err, size_t errlen);

/* Creates the integrator for model m (ops NULL = default linear solver): pattern, mass matrix
   (assembled and factorised once), symbolic analysis of the iteration matrix, workspace. The
   initial state is the reference configuration at rest. Returns ANCF_ERR_INVALID for bad
   options or a massless beam, or the linear solver's error for the mass matrix. */
ancf_status ancf_dynamics_init(ancf_dynamics *d, const ancf_model *m, const ancf_linsolver_ops *ops,
                               const ancf_dynamic_options *o);
/* Frees everything d owns. */
void ancf_dynamics_free(ancf_dynamics *d);

/* Full-coordinate velocity (ndof) of the rigid motion v(x) = v0 + omega e3 x (x - c) of the
   reference configuration: positions get v0 + omega e3 x (r0 - c), slopes omega e3 x r0'. */
void ancf_dynamics_rigid_velocity(const ancf_model *m, const double v0[2], double omega, const double c[2],
                                  double *vfull);
/* Sets the initial velocity from full coordinates (ndof; slopes rotated into the nodal
   frames). Fixed coordinates keep zero velocity; returns the largest |velocity| dropped there. */
double ancf_dynamics_set_velocity(ancf_dynamics *d, const double *vfull);

/* Largest eigenvalue omega^2 of K x = omega^2 M x at the current state (the initial one before
   a run, the final one after it), by power iteration on M^{-1} K (Rayleigh quotient, up to
   max_iter iterations, relative change < 1e-7 over 10 iterations). Returns omega_max (also stored in d->omega_max); 2 / omega_max is the
   stability limit of the explicit scheme in the linearised problem. Negative on failure. */
double ancf_dynamics_omega_max(ancf_dynamics *d, int max_iter);

/* Integrates from the initial state (t = 0) to opt.t_end. The initial acceleration is the
   consistent one, M a0 = -r(u0). Calls the callbacks as documented; allocates nothing after
   the first factorisations. The final state (u, v, acc of d) is always the last completed
   step; res->status tells why the run stopped (ANCF_OK when completed): ANCF_ERR_BLOWUP
   with res->message for an energy blow-up (non-finite values or |E - E0| above
   blowup_ratio times the energy scale), the Newton status when a step failed to converge
   (fixed step) or the step fell below dt_min (adaptive: ANCF_ERR_STEP_TOO_SMALL),
   ANCF_ERR_INTERRUPTED. A run may be repeated on the same d (it restarts from the initial
   state). */
ancf_status ancf_dynamics_run(ancf_dynamics *d, const ancf_dyn_callbacks *cb, ancf_dynamic_result *res);

#endif
