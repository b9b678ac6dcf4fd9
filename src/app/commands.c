/* The command table and dispatcher shared by the command line and the REPL. */
#include <string.h>

#include "app.h"

static const app_command k_commands[] = {
    {"run", "run [SCENE] [--set PATH=VALUE]... [--json] [--samples K]",
     "solve the scene's study (default: the embedded cantilever) and print the result", cmd_run},
    {"reference", "reference [SCENE] [--set PATH=VALUE]... [--json] [--samples K]",
     "the built-in reference solution of the scene (extensible elastica for a cantilever with a tip force)",
     cmd_reference},
    {"bench", "bench [--elements LIST] [--solvers LIST] [--steps LIST] [--repeat N]",
     "time the static solve of the cantilever per element count and linear solver", cmd_bench},
    {"help", "help [COMMAND]", "list the commands or show one command's usage", cmd_help},
    {NULL, NULL, NULL, NULL},
};

const app_command *app_commands(void) { return k_commands; }

/* Levenshtein distance, for "did you mean" (short strings only). */
static int edit_distance(const char *a, const char *b)
{
    int la = (int)strlen(a), lb = (int)strlen(b);
    if (la > 63 || lb > 63) return 99;
    int d[64][64];
    for (int i = 0; i <= la; i++) d[i][0] = i;
    for (int j = 0; j <= lb; j++) d[0][j] = j;
    for (int i = 1; i <= la; i++)
        for (int j = 1; j <= lb; j++) {
            int best = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            if (d[i - 1][j] + 1 < best) best = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < best) best = d[i][j - 1] + 1;
            d[i][j] = best;
        }
    return d[la][lb];
}

int app_dispatch(app_ctx *ctx, int argc, char **argv)
{
    if (argc < 1) return APP_BAD_INPUT;
    const app_command *best = NULL;
    int best_d = 99;
    for (const app_command *c = k_commands; c->name; c++) {
        if (strcmp(c->name, argv[0]) == 0) return c->fn(ctx, argc - 1, argv + 1);
        const int dd = edit_distance(c->name, argv[0]);
        if (dd < best_d) {
            best_d = dd;
            best = c;
        }
    }
    if (best && best_d <= 2)
        fprintf(ctx->err, "unknown command '%s' (did you mean '%s'?); try 'help'\n", argv[0], best->name);
    else
        fprintf(ctx->err, "unknown command '%s'; try 'help'\n", argv[0]);
    return APP_BAD_INPUT;
}

int cmd_help(app_ctx *ctx, int argc, char **argv)
{
    if (argc >= 1) {
        for (const app_command *c = k_commands; c->name; c++)
            if (strcmp(c->name, argv[0]) == 0) {
                fprintf(ctx->out, "usage: ancf %s\n  %s\n", c->usage, c->summary);
                return APP_OK;
            }
        fprintf(ctx->err, "help: unknown command '%s'\n", argv[0]);
        return APP_BAD_INPUT;
    }
    fprintf(ctx->out, "commands:\n");
    for (const app_command *c = k_commands; c->name; c++) fprintf(ctx->out, "  %-10s %s\n", c->name, c->summary);
    fprintf(ctx->out, "'ancf help COMMAND' shows a command's usage.\n");
    return APP_OK;
}
