/* libFuzzer target: the REPL's command splitter and the shared dispatcher on a session of the
   embedded default scene. Each input is a script or a sequence of interactive lines; every
   command must end in a status, never crash, hang or leak (run under ASan/UBSan). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "app/repl.h"
#include "app/scene_args.h"
#include "app/session.h"
#include "core/alloc.h"

/* The harness only: commands are kept cheap and side-effect free (no files written or read,
   no long solves), so that an input runs in well under a second. A command outside these
   bounds is refused before it reaches the dispatcher (status 2, as for bad input). */
#define FUZZ_MAX_ELEMENTS 64
#define FUZZ_MAX_LOAD_STEPS 20
#define FUZZ_MAX_ITERATIONS 25
#define FUZZ_MAX_PATH_STEPS 30
#define FUZZ_MAX_EIGEN_PATH_STEPS 10
#define FUZZ_MAX_DYNAMIC_STEPS 100
#define FUZZ_MAX_MODES 20
#define FUZZ_MAX_SAMPLES 1000 /* print fields K, --samples K */
#define FUZZ_MAX_COMMANDS 200 /* dispatched per input */
#define FUZZ_MAX_SOLVES 4     /* solve, step, eigen, path, run, reference per input */

static int g_commands, g_solves; /* of the current input */

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
/* The linker (-Wl,--wrap=app_dispatch) sends the REPL's calls here; __real_app_dispatch is
   commands.c's dispatcher. */
int __wrap_app_dispatch(app_ctx *ctx, int argc, char **argv);
int __real_app_dispatch(app_ctx *ctx, int argc, char **argv);

/* 1 when the definition is within the harness's bounds. */
static int def_ok(const ancf_scene_def *d)
{
    const ancf_study_def *st = &d->study;
    if (d->elements > FUZZ_MAX_ELEMENTS) return 0;
    if (st->load_steps > FUZZ_MAX_LOAD_STEPS || st->max_iterations > FUZZ_MAX_ITERATIONS) return 0;
    switch (st->type) {
    case ANCF_STUDY_STATIC: return 1;
    case ANCF_STUDY_PATH: return st->path.max_steps <= FUZZ_MAX_PATH_STEPS;
    case ANCF_STUDY_EIGEN: return st->eigen.path_steps <= FUZZ_MAX_EIGEN_PATH_STEPS && st->eigen.modes <= FUZZ_MAX_MODES;
    case ANCF_STUDY_DYNAMIC: {
        const ancf_dynamic_def *dd = &st->dynamic;
        return !dd->adaptive && !dd->csv[0] && dd->max_iterations <= FUZZ_MAX_ITERATIONS &&
               dd->t_end / dd->dt <= FUZZ_MAX_DYNAMIC_STEPS;
    }
    }
    return 0;
}

/* 1 when the session's scene with the extra settings is within bounds (or does not load:
   the command itself will then report the loader's message). */
static int def_with_ok(const app_session *s, const char *const *extra, int n)
{
    ancf_scene_def def;
    char err[1024];
    if (session_def_with(s, extra, n, &def, err, sizeof err) != APP_OK) return 1;
    return def_ok(&def);
}

/* `set KEY VALUE` / `set KEY=VALUE` as cmd_set joins it, checked before the model is built. */
static int set_ok(const app_session *s, int argc, char **argv)
{
    if (argc < 2) return 1;
    static char setting[8192];
    size_t used = (size_t)snprintf(setting, sizeof setting, "%s", argv[1]);
    if (!strchr(argv[1], '=')) used += (size_t)snprintf(setting + used, sizeof setting - used, "=");
    for (int i = 2; i < argc && used < sizeof setting; i++)
        used += (size_t)snprintf(setting + used, sizeof setting - used, "%s%s", i > 2 ? " " : "", argv[i]);
    if (used >= sizeof setting) return 1; /* cmd_set rejects it as too long */
    const char *extra[] = {setting};
    return def_with_ok(s, extra, 1);
}

/* `run` / `reference` in the REPL: only on the session's scene (no SCENE file), within bounds;
   `run until T` with t_end = T. */
static int scene_command_ok(app_ctx *ctx, int argc, char **argv)
{
    const app_session *s = ctx->session;
    if (strcmp(argv[0], "run") == 0 && argc >= 2 && strcmp(argv[1], "until") == 0) {
        if (argc != 3) return 1; /* a usage error */
        static char tend[512];
        snprintf(tend, sizeof tend, "study.t_end=%s", argv[2]);
        const char *extra[] = {tend};
        return def_ok(&s->def) && def_with_ok(s, extra, 1);
    }
    scene_args a;
    if (scene_args_parse(ctx, argv[0], argc - 1, argv + 1, &a) != APP_OK) return 1; /* reported by the command */
    if (a.scene || a.samples > FUZZ_MAX_SAMPLES) return 0;
    return def_with_ok(s, a.overrides, a.n_overrides);
}

/* 1 when the harness lets the command through. */
static int allowed(app_ctx *ctx, int argc, char **argv)
{
    const app_session *s = ctx->session;
    const char *c = argv[0];
    if (!s) return 0;
    /* files written, GL, benchmarks, mesh studies: not here (they have their own tests) */
    static const char *const refused[] = {"bench", "study", "render", "plot", "export", "save", NULL};
    for (int i = 0; refused[i]; i++)
        if (!strcmp(c, refused[i])) return 0;
    if (++g_commands > FUZZ_MAX_COMMANDS) return 0;
    static const char *const solves[] = {"solve", "step", "eigen", "path", "run", "reference", NULL};
    for (int i = 0; solves[i]; i++)
        if (!strcmp(c, solves[i]) && ++g_solves > FUZZ_MAX_SOLVES) return 0;
    if (!strcmp(c, "load")) return argc == 1; /* the default scene; no arbitrary files */
    if (!strcmp(c, "set")) return set_ok(s, argc, argv);
    if (!strcmp(c, "print") && argc >= 3 && !strcmp(argv[1], "fields")) return atol(argv[2]) <= FUZZ_MAX_SAMPLES;
    if (!strcmp(c, "run") || !strcmp(c, "reference")) return scene_command_ok(ctx, argc, argv);
    if (!strcmp(c, "solve") || !strcmp(c, "step") || !strcmp(c, "eigen") || !strcmp(c, "path"))
        return def_ok(&s->def);
    return 1; /* show, unset, reset, print, probe, help, quit, reload, unknown words, ... */
}

int __wrap_app_dispatch(app_ctx *ctx, int argc, char **argv)
{
    if (argc >= 1 && !allowed(ctx, argc, argv)) {
        if (getenv("ANCF_FUZZ_VERBOSE")) fprintf(ctx->err, "fuzz_repl: '%s' refused by the harness\n", argv[0]);
        return APP_BAD_INPUT;
    }
    return __real_app_dispatch(ctx, argc, argv);
}

/* /dev/null for the commands' output, or NULL (stdout and stderr) with ANCF_FUZZ_VERBOSE set
   (to replay an input: ANCF_FUZZ_VERBOSE=1 fuzz_repl FILE). */
static FILE *sink(void)
{
    static FILE *null_file;
    if (getenv("ANCF_FUZZ_VERBOSE")) return NULL;
    if (!null_file) null_file = fopen("/dev/null", "w");
    return null_file;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* A first byte below 0x08 selects the mode: bit 0 the whole input as one script (stops at
       the first failure), else line by line as the interactive REPL reads a pipe; bit 1
       echo. Other inputs (e.g. the transcripts of tests/repl) are read line by line. */
    int script = 0, echo = 0;
    if (size > 0 && data[0] < 0x08) {
        script = data[0] & 1;
        echo = (data[0] >> 1) & 1;
        data++;
        size--;
    }
    char *text = ancf_malloc(size + 1);
    if (!text) return 0;
    memcpy(text, data, size);
    text[size] = '\0';

    FILE *null_file = sink();
    app_ctx ctx = {null_file ? null_file : stdout, null_file ? null_file : stderr, NULL};
    app_session s;
    char err[1024];
    if (session_open(&s, NULL, err, sizeof err) != APP_OK) {
        fprintf(stderr, "fuzz_repl: cannot open the default scene: %s\n", err);
        abort();
    }
    ctx.session = &s;
    g_commands = g_solves = 0;
    if (script) {
        repl_run_text(&ctx, text, "fuzz", echo);
    } else {
        char *line = text;
        while (line && !s.quit) {
            char *nl = strchr(line, '\n');
            if (nl) *nl = '\0';
            repl_run_text(&ctx, line, "<stdin>", echo);
            line = nl ? nl + 1 : NULL;
        }
    }
    ctx.session = NULL;
    session_close(&s);
    ancf_free(text);
    return 0;
}
