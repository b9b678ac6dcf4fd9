/* Scene definition: the plain data a scene file describes, filled by io, turned into a model by fem. */
#ifndef ANCF_SCENE_DEF_H
#define ANCF_SCENE_DEF_H

#include <stddef.h>

#define ANCF_MAX_SUPPORTS 32
#define ANCF_MAX_LOADS 64
#define ANCF_MAX_GAUSS 10
#define ANCF_NAME_MAX 128
#define ANCF_TEXT_MAX 512

typedef enum { ANCF_GEOM_LINE, ANCF_GEOM_ARC, ANCF_GEOM_CIRCLE } ancf_geometry_type;

/* beam.geometry */
typedef struct {
    ancf_geometry_type type;
    double start[2], end[2];          /* line */
    double center[2], radius;         /* arc, circle */
    double start_angle_deg, sweep_deg; /* arc; positive sweep counter-clockwise */
} ancf_geometry_def;

/* Axial strain measure: Biot |r'|-1 (Eq. 45) or Green (|r'|^2-1)/2 (Eq. 17). */
typedef enum { ANCF_AXIAL_BIOT, ANCF_AXIAL_GREEN } ancf_axial_measure;
/* Bending measure: material K = (r' x r'').e3/|r'|^2 (Eq. 36) or signed geometric
   kappa = (r' x r'').e3/|r'|^3 (Eq. 18). */
typedef enum { ANCF_BENDING_MATERIAL, ANCF_BENDING_GEOMETRIC } ancf_bending_measure;
/* Energy: decoupled EA e^2/2 + EI k^2/2 (Eq. 16, 53) or coupled St. Venant-Kirchhoff (Eq. 83). */
typedef enum { ANCF_ENERGY_DECOUPLED, ANCF_ENERGY_SVK } ancf_energy_kind;

/* beam.formulation + beam.strain: presets proposed = biot + material, berzeri-shabana =
   green + geometric, st-venant-kirchhoff = SVK energy (Green strain, material K). */
typedef struct {
    ancf_energy_kind energy;
    ancf_axial_measure axial;
    ancf_bending_measure bending;
    int quad_axial;   /* Gauss points for the axial term, default 5 */
    int quad_bending; /* Gauss points for the bending term, default 3 */
} ancf_formulation_def;

/* beam.section: geometric form (E, width, height [, density]) or resultants (EA, EI [, rhoA]). */
typedef struct {
    int geometric;     /* 1: E, width, height given; EA, EI, EI4 derived */
    double E, width, height, density;
    double EA, EI, rhoA; /* always filled (derived from the geometric form when given) */
    double EI4;          /* E W H^5 / 80 (geometric form only; 0 otherwise) */
} ancf_section_def;

typedef enum { ANCF_AT_START, ANCF_AT_END, ANCF_AT_MIDDLE, ANCF_AT_NODE, ANCF_AT_S } ancf_at_kind;

/* A point on the beam: "start", "end", "middle", {"node": i}, {"s": arc_length}. */
typedef struct {
    ancf_at_kind kind;
    int node;
    double s;
} ancf_at_def;

typedef enum { ANCF_SUPPORT_CLAMPED, ANCF_SUPPORT_PINNED, ANCF_SUPPORT_FIX } ancf_support_type;

/* Bits of ancf_support_def.fix_mask, in nodal coordinate order r_x, r_y, r'_x, r'_y. */
enum { ANCF_FIX_X = 1, ANCF_FIX_Y = 2, ANCF_FIX_SLOPE_X = 4, ANCF_FIX_SLOPE_Y = 8 };

typedef struct {
    ancf_at_def at;
    ancf_support_type type;
    int slope_vector;   /* clamped: 1 = fix the whole slope vector ("slope": "vector") */
    unsigned fix_mask;  /* fix: ANCF_FIX_* bits */
} ancf_support_def;

typedef enum { ANCF_LOAD_FORCE, ANCF_LOAD_TORQUE, ANCF_LOAD_GRAVITY } ancf_load_type;

typedef struct {
    ancf_load_type type;
    ancf_at_def at;     /* force, torque */
    double value[2];    /* force [Fx, Fy] (N); torque value[0] (N m); gravity [gx, gy] (m/s^2) */
} ancf_load_def;

typedef enum { ANCF_STUDY_STATIC, ANCF_STUDY_PATH, ANCF_STUDY_EIGEN, ANCF_STUDY_DYNAMIC } ancf_study_type;

/* study (type "path"): arc-length or displacement-controlled path following. The owner of
   the path-following work extends this struct (and documents its keys in README). */
typedef struct {
    int method;            /* 0 = arc-length, 1 = displacement control */
    ancf_at_def control;   /* point whose displacement is controlled / reported */
    int component;         /* 0 = x, 1 = y */
    double step;           /* initial arc length (or displacement increment); 0 = automatic */
    double max_load_factor;
    int max_steps;
    /* Added by the path-following work (keys in README; src/solve/path.h has the meaning).
       step: arc length: first load-factor increment; displacement: first increment in m. */
    int has_control;       /* 1: "control" given (else the point of loads[0], its main component) */
    int constraint;        /* 0 = cylindrical, 1 = spherical */
    double max_displacement; /* stop once |controlled displacement| >= it; 0 = none */
    int target_iterations; /* adaptive step: desired corrector iterations per step */
    double max_step_ratio; /* step at most this multiple of the first one */
    int detect;            /* detect and refine limit and bifurcation points */
    int stop_after_critical; /* > 0: stop once this many critical points were found */
    int n_report_loads;    /* equilibria wanted at these loads (magnitude units of loads[0]) */
    double report_loads[16];
} ancf_path_def;

/* study (type "eigen"): linearised vibration / buckling. Extended by the eigen work. */
typedef struct {
    int modes;             /* number of elastic modes wanted */
    int about_static;      /* 0 = about the reference, 1 = about the static solution */
    char solver[16];       /* "auto" | "dense" | "sparse" */
    /* Added by the eigen work (keys in README "Eigen analysis"; the parser fills defaults): */
    int vibration;         /* 1 = vibration modes (default); 0 = only buckling / load path */
    double shift;          /* eigensolver shift (< 0, rad^2/s^2); 0 = automatic */
    double rigid_tolerance;      /* relative, see ancf_modal_options; 0 = default */
    double degenerate_tolerance; /* relative, see ancf_modal_options; 0 = default */
    double amplitude;      /* mode-shape amplitude as a fraction of the beam length (0.05) */
    int buckling;          /* 1 = also the linearised buckling load factors */
    int path_steps;        /* > 0: lowest tangent eigenvalues along a load path of this many steps */
    double path_max_load_factor; /* its last load factor (default 1) */
} ancf_eigen_def;

/* study (type "dynamic"): time integration. Extended by the dynamics work. */
typedef struct {
    int integrator;        /* 0 = trapezoidal, 1 = generalized-alpha, 2 = explicit */
    double dt, t_end, output_every, rho_inf;
    /* Added by the dynamics work (src/solve/dynamics.h documents the defaults; 0 = default). */
    int newton;            /* 0 = modified, 1 = full */
    double tolerance;      /* Newton: scaled increment */
    int max_iterations;    /* Newton updates per step */
    int adaptive;          /* 1 = step size from a local error estimate (implicit only) */
    double error_tolerance, dt_min, dt_max;
    int has_velocity;      /* initial rigid velocity field v0 + omega e3 x (r0 - center) */
    double velocity[2], angular_velocity, center[2];
    int n_points;          /* output points besides "end" (at most 8) */
    ancf_at_def points[8];
    char csv[ANCF_TEXT_MAX]; /* CSV file for the series ("" = none) */
} ancf_dynamic_def;

typedef struct {
    ancf_study_type type;
    int load_steps;      /* static: initial number of equal load increments, default 10 */
    double tolerance;    /* static: Newton tolerance (scaled residual and increment), default 1e-10 */
    int max_iterations;  /* static: per load step, default 25 */
    char linear_solver[32]; /* "default" | "klu" | "cholmod" | "umfpack" | "dense" */
    ancf_path_def path;
    ancf_eigen_def eigen;
    ancf_dynamic_def dynamic;
} ancf_study_def;

/* A quantity of interest of a study (the accuracy key, the convergence, work-precision and
   stability studies): spelled "tip", "tip.x", "tip.y", "critical-load", "frequency[:K]". */
typedef enum {
    ANCF_Q_TIP,           /* end point r(L) (2 components; error = distance), static or dynamic (at t_end) */
    ANCF_Q_TIP_X,         /* its x component */
    ANCF_Q_TIP_Y,         /* its y component */
    ANCF_Q_CRITICAL_LOAD, /* load at the first critical point of a path study (N, or N m for a torque) */
    ANCF_Q_FREQUENCY      /* frequency of the k-th elastic mode of an eigen study (Hz) */
} ancf_quantity_kind;

typedef struct {
    ancf_quantity_kind kind;
    int mode; /* frequency: 1-based elastic mode (degenerate pairs count once) */
} ancf_quantity_def;

/* The accepted spellings, for messages and help. */
#define ANCF_QUANTITY_NAMES "tip, tip.x, tip.y, critical-load, frequency[:K]"

/* Parses "tip", "tip.x", "tip.y", "critical-load", "frequency" (mode 1) or "frequency:K"
   (1 <= K <= 1000). Returns 1, or 0 for anything else. */
int ancf_quantity_parse(const char *text, ancf_quantity_def *q);
/* 1 if a study of type `study` (with vibration modes when eigen: `vibration`) produces q: tip
   needs a static or dynamic study, critical-load a path study, frequency an eigen study with
   vibration modes; else 0 with *need naming what it needs ("a path study", ...). */
int ancf_quantity_fits(const ancf_quantity_def *q, int study, int vibration, const char **need);
/* Writes the canonical name (e.g. "frequency:2") into buf (n >= 16); returns buf. */
const char *ancf_quantity_name(const ancf_quantity_def *q, char *buf, size_t n);

/* accuracy: the discretisation chosen by the program so that the estimated error of a
   quantity is below a tolerance (src/app/accuracy.h does the sizing). Either beam.elements or
   (dynamic study) study.dt is left out of the scene and chosen (when both are given the key
   is unused: a fixed discretisation wins, so --set beam.elements=N works on a sized scene);
   the loader checks which and
   fills the defaults of the sizing keys. */
typedef struct {
    int given;              /* 1: the scene has an "accuracy" key that sizes the discretisation */
    int unused;             /* 1: it has one, but beam.elements (and a dynamic study's dt) are
                               given, so nothing is left to choose: the fixed values win */
    ancf_quantity_def quantity;
    double tolerance;       /* > 0, in the quantity's unit (m, N, Hz) */
    int size_dt;            /* 0: beam.elements is chosen; 1: study.dt (dynamic, elements given) */
    int start_elements;     /* first mesh of the doubling sequence, default 2 (3 on a circle) */
    int max_elements;       /* finest mesh allowed, default 4096 */
    double start_dt;        /* size_dt: first step of the halving sequence (default t_end / 10) */
    double min_dt;          /* size_dt: smallest step allowed (default start_dt / 4096) */
} ancf_accuracy_def;

typedef struct {
    char name[ANCF_NAME_MAX];
    char description[ANCF_TEXT_MAX];
    ancf_geometry_def geometry;
    int elements;
    ancf_formulation_def formulation;
    ancf_section_def section;
    int n_supports;
    ancf_support_def supports[ANCF_MAX_SUPPORTS];
    int n_loads;
    ancf_load_def loads[ANCF_MAX_LOADS];
    ancf_study_def study;
    ancf_accuracy_def accuracy; /* given = 0 when the scene has no "accuracy" key */
} ancf_scene_def;

/* Fills d with the defaults the scene format documents (no geometry, no supports or loads;
   formulation proposed with quadrature 5/3; static study with 10 steps, tol 1e-10; no
   accuracy key, its sizing defaults start_elements 2, max_elements 4096). */
void ancf_scene_def_defaults(ancf_scene_def *d);

#endif
