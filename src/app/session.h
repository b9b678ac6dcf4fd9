/* The REPL's state: scene source and settings, the model built from them, the current state
   (coordinates and load factor) and the static solver that produced it. */
#ifndef ANCF_APP_SESSION_H
#define ANCF_APP_SESSION_H

#include <stddef.h>

#include "app.h"
#include "fem/model.h"
#include "solve/newton.h"
#include "solve/static_stepper.h"
#include "solve/statics.h"

#define SESSION_MAX_SETTINGS 256

/* How a command that uses the session is added (render, plot, path, eigen, run [until T],
   frames, ...), as a row of the shared command table:

   1. Write `int cmd_NAME(app_ctx *ctx, int argc, char **argv)` in its own cmd_NAME.c and add
      the row {"NAME", "NAME ARGS", "summary", cmd_NAME} to commands.c (the REPL, -c, scripts
      and the command line all dispatch through that table; `help` and Tab completion of
      command names pick the row up by themselves).
   2. Get the session with `app_session *s = session_get(ctx, "NAME");`; it is NULL (and the
      message is printed) when the command is given on the shell's command line without a
      REPL: return APP_BAD_INPUT then. A command that also works in batch mode checks
      ctx->session itself instead. Batch commands that load a scene through scene_args_load
      without a SCENE argument already get the session's scene with its settings.
   3. Read the scene from s->def and s->model (never NULL), the state from s->q (full
      coordinates, ndof, always the expansion of s->u) and s->lambda; the static solver's
      Newton context from session_newton(s).
   4. A command that computes a new state (a path point, a time step, a mode shape to show)
      writes s->u (reduced, neq) and s->lambda, then calls session_state_changed(s, "label")
      so that print/probe/export/save and the other commands see it. Results that belong to
      one scene or one state can be cached against s->scene_gen / s->state_gen, which grow
      whenever the definition or the state change (set, load, reload, solve, step, ...).
   5. Long loops show app_progress (progress.h) and poll app_interrupted() (or pass
      app_interrupt_flag() to a solver): on Ctrl-C keep the last good state, say so, and
      return APP_FAILED; errors go to ctx->err, results to ctx->out, with SI units.
   6. Subcommand words for Tab completion go into the k_words table of repl.c; scene keys that
      a scene may leave out into k_extra_keys, and enumerated values into k_values (keys that
      the loaded scene has are offered anyway). */
typedef struct app_session {
    /* The scene: a file (path) or the embedded default scene (path NULL), its text as last
       (re)loaded, and the settings ("json.path=value", applied in order on top of it). */
    char *path;
    char *text;
    char *settings[SESSION_MAX_SETTINGS];
    int n_settings;
    ancf_scene_def def;       /* effective definition: validated scene + settings */
    ancf_model *model;        /* built from def */
    char sizing[256];         /* the accuracy key's choice ("" = the scene fixes its mesh) */
    unsigned long scene_gen;  /* grows whenever def and model change */

    /* The current state. */
    double *u;                /* reduced coordinates (neq); zeros = the reference */
    double *q;                /* full coordinates (ndof) of u */
    double lambda;            /* load factor of u */
    char state[128];          /* what u is: "reference", "static, load factor 1", ... */
    unsigned long state_gen;  /* grows whenever u changes */

    /* The static solver (created on first use for the current model). */
    ancf_newton nw;
    int nw_ready;
    ancf_static_stepper stepper; /* `step`: live while stepping the current state */
    int stepping;
    ancf_static_result before;   /* counts of the solve the stepping continues (interrupted) */
    ancf_static_result result;   /* of the last solve or of the steps so far */
    int has_result;

    int quit;                    /* set by `quit`: the REPL or script ends */
} app_session;

/* Opens a session on the scene file path (NULL: the embedded default scene). Returns APP_OK,
   or APP_BAD_INPUT with the loader's one-line message in err (the session is then closed). */
int session_open(app_session *s, const char *path, char *err, size_t errlen);

/* Frees everything the session owns. */
void session_close(app_session *s);

/* Replaces the scene by the file path (NULL: the default scene) and clears the settings.
   On an error nothing changes; APP_BAD_INPUT with the message in err. */
int session_load(app_session *s, const char *path, char *err, size_t errlen);

/* Reads the scene file again and re-applies the settings. On an error nothing changes. */
int session_reload(app_session *s, char *err, size_t errlen);

/* Sets the scene value at the JSON path to value (JSON, or a plain string), replacing an
   earlier setting of the same path and of anything below it, and re-validates the whole
   scene and model. On an error (the loader's message with "set PATH: ...") nothing changes.
   On success the state is back at the reference. */
int session_set(app_session *s, const char *path, const char *value, char *err, size_t errlen);

/* Drops the settings of path and of anything below it (APP_BAD_INPUT when there are none). */
int session_unset(app_session *s, const char *path, char *err, size_t errlen);

/* The definition of the session's scene with its settings and then extra[0..n) applied
   (the loader's messages). Returns APP_OK or APP_BAD_INPUT. */
int session_def_with(const app_session *s, const char *const *extra, int n, ancf_scene_def *def, char *err,
                     size_t errlen);

/* The effective scene JSON, whole (path NULL or "") or the value at path, as ancf_scene_emit
   writes it; NULL with the message in err. Free with ancf_free. */
char *session_emit(const app_session *s, const char *path, char *err, size_t errlen);

/* Calls fn for the JSON path of every value of the effective scene (Tab completion). */
void session_paths(const app_session *s, void (*fn)(void *user, const char *path, int is_container), void *user);

/* "FILE" or "(default scene)". */
const char *session_source(const app_session *s);

/* The Newton context of the current model, created on first use (NULL with err on failure). */
ancf_newton *session_newton(app_session *s, char *err, size_t errlen);

/* Back to the reference state (u = 0, load factor 0); stops stepping. */
void session_reset_state(app_session *s);

/* Records that u (and lambda) changed: expands q, bumps state_gen, sets the label. */
void session_state_changed(app_session *s, const char *label);

/* Ends `step`'s stepping (a command other than step that changes the state calls this first,
   so that the next `step` starts over from the state it leaves). */
void session_stop_stepping(app_session *s);

/* `solve` of a path, eigen or dynamic scene (cmd_session_studies.c): runs the scene's study on
   the session's scene and reports it; the session's state is not changed. APP_BAD_INPUT for a
   static scene (solve does that itself). */
int session_solve_study(app_ctx *ctx, app_session *s);

/* The session of ctx for the REPL command cmd, or NULL after telling (on ctx->err) that cmd
   works in the REPL only. */
app_session *session_get(app_ctx *ctx, const char *cmd);

#endif
