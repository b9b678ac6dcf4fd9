/* The arguments and runs shared by `ancf study convergence|work-precision|stability`: a scene
   swept over meshes, time steps and variants (formulation x integrator x linear solver), the
   CSV table and the chart they write. */
#ifndef ANCF_STUDY_SWEEP_H
#define ANCF_STUDY_SWEEP_H

#include "app.h"
#include "quantity.h"
#include "render_cli.h"
#include "scene_args.h"

#define SWEEP_MAX_RES 32
#define SWEEP_MAX_VARIANTS 12

/* One variant: the scene keys it sets (NULL: the scene's own value) and its legend label. */
typedef struct {
    const char *formulation, *integrator, *solver;
    char label[96];
} sweep_variant;

typedef struct {
    app_ctx *ctx;
    char cmd[40];            /* "study convergence", for messages */
    scene_args a;            /* scene and the user's --set overrides */
    ancf_scene_def base;     /* the scene with them applied */
    app_quantity q;
    int has_quantity;
    int elements[SWEEP_MAX_RES];
    int n_elements;          /* 0: not given */
    double dt[SWEEP_MAX_RES];
    int n_dt;                /* 0: not given */
    const char *forms[4], *integrators[4], *solvers[6];
    int n_forms, n_integrators, n_solvers;
    double t_end;            /* --time T: dynamic t_end (0: the scene's) */
    double min_time;         /* --min-time S: timing: repeat each solve until S seconds (0.2) */
    int repeat;              /* --repeat N: timing: at least N solves (3 for work-precision) */
    double targets[8];       /* --targets LIST: work-precision: error levels to reach */
    int n_targets;           /* 0: not given */
    const char *out;         /* --out PREFIX: PREFIX.csv and PREFIX.png (NULL: table only); a
                                given .png or .csv ending is dropped from PREFIX */
    char out_buf[4096];
    int json;                /* --json: one JSON object on stdout instead of the table */
    render_cli cli;
} sweep_args;

/* Parses SCENE --quantity Q --elements LIST --dt LIST --formulations LIST --integrators LIST
   --solvers LIST --targets LIST --time T --repeat N --min-time S --out PREFIX --json --set P=V and the image
   options (--size, --backend, --png-level); loads the scene. cmd names the command in
   messages. Returns APP_OK or APP_BAD_INPUT (reported on ctx->err). */
int sweep_parse(app_ctx *ctx, const char *cmd, int argc, char **argv, sweep_args *s);

/* The variants: every combination of the given formulation, integrator and solver lists
   (a list not given contributes the scene's value). Returns their number. */
int sweep_variants(const sweep_args *s, sweep_variant *v, int max);

/* The scene with variant v applied and, when > 0, beam.elements = elements and study.dt = dt
   (study.t_end = --time when given), validated like the file. Returns APP_OK or APP_BAD_INPUT
   (reported). */
int sweep_load(const sweep_args *s, const sweep_variant *v, int elements, double dt, ancf_scene_def *def);

/* Writes PREFIX.csv atomically with writer (the table's rows) when --out was given; reports
   the file on ctx->out. Returns APP_OK or APP_FAILED (reported). */
int sweep_write_csv(const sweep_args *s, int (*writer)(FILE *f, const void *user), const void *user);

/* Draws plot p and writes PREFIX.png when --out was given (with the scene and study in its
   metadata). Returns APP_OK or APP_FAILED (reported). */
int sweep_write_chart(const sweep_args *s, const char *kind, const rd_plot *p);

/* A one-line description of this machine ("AMD EPYC 7B13, 2 CPUs, Linux 6.1") for charts. */
void sweep_machine(char *buf, size_t n);

/* Parses a comma-separated list of positive integers / numbers; 1 on success. */
int sweep_list_int(const char *text, int *out, int max, int *n);
int sweep_list_double(const char *text, double *out, int max, int *n);

#endif
