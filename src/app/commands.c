/* The command table and dispatcher shared by the command line and the REPL. */
#include <string.h>

#include "app.h"

static const app_command k_commands[] = {
    {"run", "run [SCENE] [--set PATH=VALUE]... [--json] [--samples K]  (REPL, dynamic scene: run [until T])",
     "solve the scene's study (default: the embedded cantilever) and print the result; in the REPL on a "
     "dynamic scene: integrate to t_end or T s (Ctrl-C keeps the last completed step)",
     cmd_run_session},
    {"reference", "reference [SCENE] [--set PATH=VALUE]... [--json] [--samples K]",
     "the built-in reference solution of the scene (extensible elastica for a cantilever with a tip force)",
     cmd_reference},
    {"bench", "bench [--elements LIST] [--solvers LIST] [--steps LIST] [--threads LIST] [--repeat N]",
     "time the static solve of the cantilever per element count and linear solver", cmd_bench},
    {"render", "render [SCENE] --out DIR|FILE.png [--field N|M|strain|curvature|none] [--frames | --overlay K] "
               "[--steps K] [--mode K] [--time T] [--size WxH] [--range MIN:MAX] [--backend auto|osmesa|egl] [--png-level 0-9] "
               "[--set PATH=VALUE]...",
     "solve the scene and draw it to PNG, coloured by a field (in the REPL: the current state); "
     "--frames: one image per load step", cmd_render},
    {"plot", "plot [SCENE] N|M|convergence|error-time|load-displacement --out FILE.png [--formulations LIST] "
             "[--elements LIST] [--steps K] [--size WxH] [--backend B] [--png-level L] [--set PATH=VALUE]...",
     "line charts: N(x), M(x) per formulation vs the elastica, convergence with fitted order, ...", cmd_plot},
    {"study", "study convergence|work-precision|stability [SCENE] [--quantity Q] [--elements LIST] [--dt LIST] "
              "[--formulations LIST] [--integrators LIST] [--solvers LIST] [--targets LIST] [--time T] [--repeat N] "
              "[--min-time S] [--out PREFIX] [--json] [--set PATH=VALUE]... [--size WxH] [--backend B] [--png-level L]",
     "sweep the scene over meshes, time steps and methods: error and observed order (convergence), error against "
     "solve time (work-precision), where each method fails (stability); PREFIX.csv and PREFIX.png",
     cmd_study},
    /* REPL commands on the session's state (cmd_session.c, session.h) */
    {"load", "load [SCENE.json]", "load a scene file (none: the embedded default scene); clears the settings",
     cmd_load},
    {"reload", "reload", "read the scene file again and re-apply the settings", cmd_reload},
    {"show", "show [scene|model|settings|state|KEY]",
     "the session: the effective scene JSON, model size and section, settings, state, or one key's value",
     cmd_show},
    {"set", "set KEY VALUE", "set any scene key (e.g. beam.elements 64), validated like the scene file", cmd_set},
    {"unset", "unset KEY", "drop the settings of a key (and of the keys below it)", cmd_unset},
    {"reset", "reset", "back to the reference state (load factor 0)", cmd_reset},
    {"solve", "solve", "solve the scene's study from the reference (Ctrl-C keeps the last converged state); path, "
     "eigen and dynamic studies only report: print/probe/export keep the static state (solve/step)",
     cmd_solve},
    {"eigen", "eigen [K] [reference|static]",
     "K vibration modes (Hz, rigid-body modes, multiplicities) about the reference or the static solution "
     "(default: static when the state is the solved static state)",
     cmd_eigen},
    {"path", "path",
     "the scene's path study, or an arc-length path of a static scene: critical points and the traced path",
     cmd_path},
    {"step", "step [N]", "advance the static load stepping by N load steps (default 1), showing each", cmd_step},
    {"print", "print [state|energy|fields [K]|POINT...]",
     "the state: load factor, energies, end point; K equally spaced samples; or points as probe does", cmd_print},
    {"probe", "probe POINT...",
     "position, displacement, rotation, N, M at points: start, end, middle, node I, s S, or S (arc length, m)",
     cmd_probe},
    {"export", "export csv|vtk FILE [--samples K]",
     "write the sampled centreline with its fields: CSV, or VTK polydata (N, M point data) for ParaView",
     cmd_export},
    {"save", "save FILE.json", "write the scene with the current settings applied", cmd_save},
    {"quit", "quit", "leave the REPL (also: exit, Ctrl-D)", cmd_quit},
    {"exit", "exit", "leave the REPL", cmd_quit},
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

/* The command nearest to name by edit distance, if within 2 edits; else NULL. */
static const app_command *nearest_command(const char *name)
{
    const app_command *best = NULL;
    int best_d = 3;
    for (const app_command *c = k_commands; c->name; c++) {
        const int dd = edit_distance(c->name, name);
        if (dd < best_d) {
            best_d = dd;
            best = c;
        }
    }
    return best;
}

int app_dispatch(app_ctx *ctx, int argc, char **argv)
{
    if (argc < 1) return APP_BAD_INPUT;
    for (const app_command *c = k_commands; c->name; c++)
        if (strcmp(c->name, argv[0]) == 0) return c->fn(ctx, argc - 1, argv + 1);
    const app_command *near = nearest_command(argv[0]);
    if (near) fprintf(ctx->err, "unknown command '%s' (did you mean '%s'?); try 'help'\n", argv[0], near->name);
    else fprintf(ctx->err, "unknown command '%s'; try 'help'\n", argv[0]);
    return APP_BAD_INPUT;
}

int cmd_help(app_ctx *ctx, int argc, char **argv)
{
    if (argc >= 1) {
        for (const app_command *c = k_commands; c->name; c++)
            if (strcmp(c->name, argv[0]) == 0) {
                fprintf(ctx->out, "usage: %s%s\n  %s\n", ctx->session ? "" : "ancf ", c->usage, c->summary);
                return APP_OK;
            }
        const app_command *near = nearest_command(argv[0]);
        if (near) fprintf(ctx->err, "help: unknown command '%s' (did you mean '%s'?)\n", argv[0], near->name);
        else fprintf(ctx->err, "help: unknown command '%s'\n", argv[0]);
        return APP_BAD_INPUT;
    }
    fprintf(ctx->out, "commands:\n");
    for (const app_command *c = k_commands; c->name; c++) fprintf(ctx->out, "  %-10s %s\n", c->name, c->summary);
    if (ctx->session)
        fprintf(ctx->out, "'help COMMAND' shows a command's usage; Tab completes, Ctrl-C stops a long run.\n");
    else
        fprintf(ctx->out, "'ancf help COMMAND' shows a command's usage. 'ancf' alone opens the REPL (also: ancf "
                          "SCENE.json, ancf -c \"CMD; CMD\", ancf SCRIPT.ancf).\n");
    return APP_OK;
}
