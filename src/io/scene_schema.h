/* The scene schema (DESIGN.md "Scene files"), one parser per part of the file. */
/* Each parser returns 1, or 0 after reporting the first problem through sc_fail. */
/* Decisions the format leaves open (DESIGN.md is the contract for the key names):
   - Keys are case-sensitive; unknown and duplicate keys are errors (with a "did you mean").
   - Optional: name, description, beam.formulation (proposed), beam.strain, beam.quadrature
     (5/3), supports, loads, study, study.type (static), and every static study member.
   - A support may omit "type" when it gives "fix" (then it is a "fix" support).
   - density / rhoA are optional (massless beam), but must be > 0 when given; a gravity
     load on a massless beam is an error.
   - Sanity limits: elements, load_steps, max_iterations <= 1000000; |sweep| <= 360, not 0.
   - at.s must lie in [0, length]; up to 1e-12 (relative) beyond the end counts as the end.
     Filled members: start -> node 0, s 0; end -> node nodes-1, s length; middle -> s
     length/2; on a circle "start" and "end" are {"node": 0}.
   - Only the first problem is reported, in schema order (beam before supports and loads;
     accuracy last, as it is checked against the study).
   - With an "accuracy" key, beam.elements (or a dynamic study's dt) may be left out for the
     program to choose; then {"node": i} positions are errors (their meaning would change
     with the mesh). */
#ifndef ANCF_IO_SCENE_SCHEMA_H
#define ANCF_IO_SCENE_SCHEMA_H

#include "io/scene_check.h"

/* Whole scene: the top-level object into c->def (which holds the defaults on entry). */
int sc_parse_scene(sc_ctx *c, const cJSON *root);

/* beam: geometry, elements, formulation, strain, section, quadrature; sets c->length,
   c->nodes and c->closed. */
int sc_parse_beam(sc_ctx *c, const cJSON *beam, const char *path);

/* beam.geometry; *length is the arc length of the centreline. */
int sc_parse_geometry(sc_ctx *c, const cJSON *g, const char *path, ancf_geometry_def *out,
                      double *length);

/* beam.section, either form; derives EA, EI, EI4, rhoA. */
int sc_parse_section(sc_ctx *c, const cJSON *s, const char *path, ancf_section_def *out);

/* A point on the beam ("start", "end", "middle", {"node": i}, {"s": arc_length}); needs the
   beam parsed. On a closed ring "start" and "end" both become node 0. */
int sc_parse_at(sc_ctx *c, const cJSON *v, const char *path, ancf_at_def *out);

/* supports / loads arrays (up to ANCF_MAX_SUPPORTS / ANCF_MAX_LOADS entries). */
int sc_parse_supports(sc_ctx *c, const cJSON *v, const char *path);
int sc_parse_loads(sc_ctx *c, const cJSON *v, const char *path);

/* study: a table of study types, each with its own parser (unimplemented ones rejected). */
int sc_parse_study(sc_ctx *c, const cJSON *v, const char *path);

/* accuracy: quantity (ancf_quantity_parse, fitting the study), tolerance, and the sizing
   keys of what is left out (beam.elements: start_elements, max_elements; a dynamic study's
   dt: start_dt, min_dt), defaults filled; exactly one of beam.elements and study.dt must be
   missing. Needs beam and study parsed (c->accuracy set before them). */
int sc_parse_accuracy(sc_ctx *c, const cJSON *v, const char *path);

#endif
