/* `ancf study stability`, private to its files: the statics map (largest single load
   increment Newton converges with) and the dynamics map (largest stable time step, error
   growth toward it), each parsing nothing (study_stability.c parses) and printing its table,
   JSON, CSV and chart. */
#ifndef ANCF_STUDY_STABILITY_H
#define ANCF_STUDY_STABILITY_H

#include "study_sweep.h"

/* Relative width (hi - lo) / lo of the final bracket of the statics bisection on the load
   increment, and the smallest increment tried when the coarse grid fails everywhere. */
#define STAB_DELTA_RTOL 1e-3
#define STAB_DELTA_MIN 1e-6

/* Ratio hi / lo of the final bracket of the dynamics' geometric bisection on dt. */
#define STAB_DT_RATIO 1.02

/* An implicit run that completes is still counted unstable (energy growth) when E - E0 rose
   above this fraction of its energy scale (largest kinetic energy + |initial energies|). */
#define STAB_ENERGY_RISE 0.01

/* Number of steps dt_max / 2^k, k = 0 .. STAB_ERROR_STEPS - 1, of the error table. */
#define STAB_ERROR_STEPS 5

/* --- dynamics: shared by the search (study_stability_dynamic.c) and its output
   (study_stability_dyn_out.c) ------------------------------------------------------------------- */

/* How a run ended: stable (reached t_end without energy growth) or why not. */
typedef enum { DY_STABLE, DY_BLOWUP, DY_ENERGY, DY_NEWTON } dy_class;

/* "stable", "explicit blow-up", "energy growth", "Newton failure". */
const char *dy_class_name(dy_class c);

typedef struct {
    dy_class cls;
    int completed;         /* reached t_end (possibly with energy growth) */
    double t;              /* time reached */
    double tip[2];         /* end point at t */
    double rise;           /* max (E - E0) over the run / its energy scale */
    char why[240];
} dy_run;

/* One integrator on one model. */
typedef struct {
    int integrator;        /* ancf_dyn_integrator */
    int found;             /* 1: bracket [dt_max, dt_unstable]; 0: stable up to dt = t_end;
                              -1: no stable step (dt_unstable the smallest tried) */
    double dt_max, dt_unstable;
    dy_run fail;           /* the run at dt_unstable */
    dy_run last_ok;        /* the run at dt_max */
    int runs;
    double err_dt[STAB_ERROR_STEPS], err[STAB_ERROR_STEPS]; /* err NaN: run failed / no reference */
    dy_run err_run[STAB_ERROR_STEPS];
} dy_row;

/* One model: a formulation / linear-solver variant at one mesh, with every integrator. */
typedef struct {
    const sweep_variant *v;
    int elements, neq;
    double omega_max;        /* largest eigenvalue of K x = omega^2 M x about the reference */
    double omega_power;      /* the same by the integrator's power iteration (cross-check) */
    const char *omega_method;/* "dense LAPACK" | "ARPACK" | "power iteration" */
    double dt_lin;           /* 2 / omega_max (NaN when unknown) */
    int n_rows;
    dy_row row[3];
    int has_ref;
    double ref[2], ref_dt[2], ref_est; /* Richardson limit of the trapezoidal rule at ref_dt */
    char ref_why[240];
} dy_model;

typedef struct {
    sweep_args *s;
    sweep_variant v[SWEEP_MAX_VARIANTS];
    int nv, n_el, n_integ;
    int elements[SWEEP_MAX_RES];
    int integ[3];
    double t_end, tol;       /* tol: the implicit schemes' Newton tolerance */
    int max_it;
    int n_models;
    dy_model m[SWEEP_MAX_VARIANTS * SWEEP_MAX_RES];
} dy_job;

/* Prints j's table (or JSON), writes PREFIX.csv and PREFIX.png. Returns APP_OK or APP_FAILED. */
int dy_output(const dy_job *j);

/* Label of row r of model m ("explicit", or "explicit, berzeri-shabana" with variants). */
void dy_label(const dy_model *m, const dy_row *r, char *buf, size_t n);

/* Statics map of a static scene over s's formulations (and solvers) and meshes (default 2,
   4, ..., 64): prints, writes PREFIX.csv / PREFIX.png. Returns APP_OK, APP_BAD_INPUT
   (a variant's scene or model is invalid) or APP_FAILED (output not written, interrupt). */
int stab_static(sweep_args *s);

/* Dynamics map of a dynamic scene over s's integrators (default all three), formulations and
   meshes (default the scene's), to t_end (--time or the scene's): same returns. */
int stab_dynamic(sweep_args *s);

#endif
