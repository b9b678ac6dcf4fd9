/* Discrete model of one beam: nodes, elements, reference configuration, supports (as a dof
   map with nodal change of basis) and loads, built from an ancf_scene_def. */
#ifndef ANCF_MODEL_H
#define ANCF_MODEL_H

#include <stddef.h>

#include "core/status.h"
#include "fem/element.h"
#include "fem/scene_def.h"

#define ANCF_NODE_DOFS 4 /* r_x, r_y, r'_x, r'_y */

/* A point load whose work depends on the configuration: a torque M at x of an element,
   virtual work M delta theta, theta = atan2(r'_y, r'_x) (Eq. 15, 23). */
typedef struct {
    int elem;
    double x;
    double value;
} ancf_torque_load;

typedef struct {
    ancf_scene_def def; /* the definition the model was built from */
    int n_nodes, n_elements, ndof, closed;
    int (*conn)[2];          /* element -> (first node, second node) */
    double *q0;              /* reference coordinates, ndof */
    ancf_element_params params;
    ancf_element_ref *refs;  /* per element: length and reference strains */
    double *s_node;          /* arc-length coordinate of each node (reference) */
    double length;           /* total reference length */
    double rhoA;

    /* Supports, eliminated: each node's coordinates are expressed in a nodal basis: position
       in the global axes, slope in the orthonormal frame (t, n) of frame[4*node] =
       [t_x, t_y, n_x, n_y] (identity unless a slope-direction clamp needs a change of basis).
       eq[c] is the equation of nodal coordinate c in that basis, or -1 if fixed. */
    double *frame;
    unsigned char *rotated;
    int *eq;
    int neq;

    double *fext;            /* reference (load factor 1) dead external load, reduced, neq */
    int n_torques;
    ancf_torque_load *torques;
} ancf_model;

/* Builds a model; on a definition the model cannot represent returns ANCF_ERR_INVALID and a
   one-line message "json.path: message" in err. */
ancf_status ancf_model_build(const ancf_scene_def *def, ancf_model **out, char *err, size_t errlen);

/* Frees a model (NULL ignored). */
void ancf_model_free(ancf_model *m);

/* Element and local coordinate x of a point on the beam; *node is the node index when the
   point is a node, else -1. Returns 0 if the point is not on the beam. */
int ancf_model_locate(const ancf_model *m, const ancf_at_def *at, int *elem, double *x, int *node);

/* Full coordinates q (ndof) of the reduced displacement u (neq): q = q0 + T u. */
void ancf_model_expand(const ancf_model *m, const double *u, double *q);

/* Gathers the 8 element coordinates of element e from full coordinates q. */
void ancf_model_gather(const ancf_model *m, int e, const double *q, double qe[8]);

#endif
