/* The measured result Q of a scene's study (tip position, a critical load, a frequency) for
   the convergence, work-precision and stability studies and the scene's accuracy key: how
   it is named, measured with its cost, and compared with a built-in reference. */
#ifndef ANCF_QUANTITY_H
#define ANCF_QUANTITY_H

#include <stddef.h>

#include "app.h"

typedef ancf_quantity_def app_quantity; /* parsed by ancf_quantity_parse (fem/scene_def.h) */

/* Unit of the quantity's values: "m", "N" or "Hz". */
const char *app_quantity_unit(const app_quantity *q, const ancf_scene_def *def);
/* 1 if the scene's study produces q (tip: static or dynamic; critical-load: path; frequency:
   eigen with vibration modes); else 0 with a reason in why. */
int app_quantity_fits(const app_quantity *q, const ancf_scene_def *def, char *why, size_t n);
/* Number of components: 2 for tip, else 1. */
int app_quantity_dim(const app_quantity *q);

/* Distance between two values of q: Euclidean for tip, |a - b| otherwise. */
double app_quantity_distance(const app_quantity *q, const double *a, const double *b);

/* The built-in reference of q for the scene, independent of the discretisation: the
   extensible elastica (cantilever with a tip force: tip), the exact circular arc (beam
   clamped at its start, loaded only by an end torque: tip), the inextensible ring (free
   circle, reference state: frequency), Euler-Bernoulli (straight beam clamped at the start or
   free, no loads, reference state: frequency, while mode k lies below the first axial
   mode). Returns 1 and fills value and name (e.g. "extensible elastica"), else 0. */
int app_quantity_reference(const app_quantity *q, const ancf_scene_def *def, double value[2], char *name,
                           size_t n);

/* One measurement: the scene built and solved, q read off. */
typedef struct {
    int ok;            /* 1: solved and measured */
    double value[2];   /* value (dim components) */
    double time_s;     /* wall time of model build + solve, best of the repeats */
    int repeats;       /* solves timed */
    int iterations;    /* Newton iterations (static, path), time steps (dynamic), 0 (eigen) */
    char why[256];     /* the solver's message when !ok */
} app_measurement;

/* Builds and solves def's study and measures q. Repeats the whole solve until at least
   min_repeats runs and min_time_s of solving were timed (at most 50 runs); the time is the
   best run. Prints nothing (a failure's message goes to out->why). Returns APP_OK,
   APP_FAILED (the solve failed: out->ok = 0) or APP_BAD_INPUT (the model cannot be built or
   q does not fit the study; the reason in out->why). */
int app_measure(const ancf_scene_def *def, const app_quantity *q, int min_repeats, double min_time_s,
                app_measurement *out);

#endif
