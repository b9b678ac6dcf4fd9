/* Entry point: `ancf COMMAND ...` runs one command of the shared command table; `ancf` alone,
   with a scene, -c or a script opens the REPL's session (repl.h). */
#include <stdio.h>
#include <string.h>

#include "app.h"
#include "repl.h"
#include "core/log.h"

static void log_to_stderr(ancf_log_level level, const char *message, void *user)
{
    (void)user;
    if (level >= ANCF_LOG_WARN) fprintf(stderr, "%s\n", message);
}

int main(int argc, char **argv)
{
    app_ctx ctx = {stdout, stderr, NULL};
    ancf_set_log(log_to_stderr, NULL);
    if (argc < 2 || repl_claims(argv[1])) return repl_main(&ctx, argc - 1, argv + 1); /* REPL, -c, script */
    if (strcmp(argv[1], "--version") == 0) {
        printf("ancf %s\n", ANCF_VERSION);
        return APP_OK;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) return cmd_help(&ctx, argc - 2, argv + 2);
    const int rc = app_dispatch(&ctx, argc - 1, argv + 1);
    if (fflush(stdout) != 0) {
        fprintf(stderr, "ancf: cannot write the output\n");
        return APP_FAILED;
    }
    return rc;
}
