/* Scenes sized to a tolerance: the scene's "accuracy" key picks beam.elements (or a dynamic
   study's dt) from a few runs, their Richardson extrapolation and the observed order. */
#ifndef ANCF_ACCURACY_H
#define ANCF_ACCURACY_H

#include <stdio.h>

#include "app.h"
#include "json_writer.h"

#define APP_ACCURACY_MAX_RUNS 64

/* One sizing run. n is the element count, or the number of time steps (dt = t_end / n). */
typedef struct {
    int n;
    int ok;             /* 0: the solve failed (left out of the extrapolation) */
    double value[2];    /* the quantity (dim components) */
    double estimate;    /* |value - extrapolated value|; NAN when there is no extrapolation */
    double time_s;      /* wall time of the build + solve */
    char why[256];      /* !ok: the solver's message */
} app_accuracy_run;

typedef struct {
    int reached;        /* 1: a discretisation below the tolerance was chosen */
    int size_dt;        /* 0: elements chosen; 1: dt chosen (n = time steps) */
    int chosen;         /* elements, or time steps */
    double dt;          /* size_dt: the chosen step t_end / chosen */
    double estimate;    /* estimated error of the chosen run */
    double order;       /* observed order p (error ~ C n^-p); NAN when none */
    int have_extrapolation;
    double v_inf[2];    /* Richardson extrapolation of the quantity */
    int dim;            /* components of the quantity (2 for tip) */
    int n_runs;
    app_accuracy_run runs[APP_ACCURACY_MAX_RUNS]; /* in the order they were made */
    double time_s;      /* sum of the runs' times */
    double wall_s;      /* wall time of the whole sizing */
    int has_reference;  /* a built-in reference exists (only reported, never used to choose) */
    char reference[64]; /* its name, e.g. "extensible elastica" */
    double reference_value[2];
    double actual_error; /* the chosen run against the reference */
    char why[512];      /* !reached: why, with the best estimate reached */
    char note[256];     /* a caveat on a chosen discretisation ("" = none) */
} app_accuracy_report;

/* Sizes def per def->accuracy (given): runs the study silently (app_measure) at n = start,
   2 start, 4 start, ... (elements; or time steps from t_end / start_dt) until the Richardson
   estimate of the finest run is below tolerance / 10 (or the next doubling would pass the
   limit and it is below the tolerance), predicts the smallest n with C n^-p below the
   tolerance and confirms it by runs at n, n - 1 (stepping by one, bisecting a wide bracket).
   On success writes the choice into def (beam.elements, or study.dt with output_every raised
   to at least dt) and returns APP_OK. Returns APP_FAILED when the tolerance is not reached
   below the limit or the runs do not converge (r->why says why and names the best estimate),
   APP_BAD_INPUT when a run cannot be built (r->why). Prints nothing. */
int app_accuracy_size(ancf_scene_def *def, app_accuracy_report *r);

/* The report as text lines (choice, estimate, order, the runs and their cost, the check
   against a built-in reference), for the chosen or the failed sizing. */
void app_accuracy_print(FILE *out, const ancf_scene_def *def, const app_accuracy_report *r);

/* The report as the member "accuracy" of the object being written by w. */
void app_accuracy_json(json_writer *w, const ancf_scene_def *def, const app_accuracy_report *r);

#endif
