/* Status codes shared by every layer, defined once as an X-macro with their strings. */
#ifndef ANCF_STATUS_H
#define ANCF_STATUS_H

#define ANCF_STATUS_LIST(X)                                                        \
    X(ANCF_OK, "ok")                                                               \
    X(ANCF_ERR_INVALID, "invalid argument")                                        \
    X(ANCF_ERR_NOMEM, "out of memory")                                             \
    X(ANCF_ERR_SINGULAR, "singular tangent: unstable structure (missing supports?)") \
    X(ANCF_ERR_DIVERGED, "Newton iteration diverged")                              \
    X(ANCF_ERR_MAX_ITER, "Newton iteration did not converge in max_iterations")     \
    X(ANCF_ERR_STEP_TOO_SMALL, "load step too small: step cutting gave up")         \
    X(ANCF_ERR_NOT_FINITE, "non-finite value (NaN or Inf) in the solution")         \
    X(ANCF_ERR_BLOWUP, "energy grew without bound (unstable time step)")           \
    X(ANCF_ERR_INTERRUPTED, "interrupted")                                         \
    X(ANCF_ERR_UNSUPPORTED, "not supported")                                       \
    X(ANCF_ERR_IO, "input/output error")

typedef enum {
#define ANCF_STATUS_ENUM(name, text) name,
    ANCF_STATUS_LIST(ANCF_STATUS_ENUM)
#undef ANCF_STATUS_ENUM
    ANCF_STATUS_COUNT
} ancf_status;

/* Returns a static human-readable string for a status code (never NULL). */
const char *ancf_status_str(ancf_status s);

#endif
