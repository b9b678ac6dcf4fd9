/* The REPL front end: line editing (libedit), history, Tab completion, scripts and -c. */
#ifndef ANCF_APP_REPL_H
#define ANCF_APP_REPL_H

#include "app.h"

/* 1 when the program's first argument arg starts the REPL rather than a batch command: an
   option of the REPL (-c, --echo), or anything but a command name that names a file or ends
   in .json or .ancf. */
int repl_claims(const char *arg);

/* `ancf [--echo] [SCENE.json] [-c "CMD; CMD" | SCRIPT.ancf]`: opens a session on the scene
   (default: the embedded one) and runs the REPL, the -c string or the script on it; argv[0]
   is the first argument. Returns the exit status. */
int repl_main(app_ctx *ctx, int argc, char **argv);

/* Reads commands from stdin until `quit` or end of input: with libedit line editing, history
   ($HOME/.ancf_history) and Tab completion on a terminal, plain lines without a prompt
   otherwise. echo prints each command (after "ancf> ") before its output. Errors never end
   it. Returns 0, or the status of the last failed command when stdin is not a terminal. */
int repl_interactive(app_ctx *ctx, int echo);

/* Runs the commands of text (a script's contents or a -c string) until the first failing
   one, which is reported as "SOURCE:LINE: ..." on ctx->err; returns its status (0 when all
   succeeded or `quit` came first). */
int repl_run_text(app_ctx *ctx, const char *text, const char *source, int echo);

/* repl_run_text on the contents of the file path (APP_BAD_INPUT if it cannot be read). */
int repl_run_file(app_ctx *ctx, const char *path, int echo);

#endif
