/* REPL loop: command splitting (';', quotes, JSON brackets, '#' comments), libedit line
   editing with history and completion on a terminal, plain reading otherwise, scripts. */
#include "repl.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <editline/readline.h>

#include "core/alloc.h"
#include "progress.h"
#include "session.h"

#define MAX_WORDS 256
#define HISTORY_LINES 1000
#define PROMPT "ancf> "

/* ---- splitting text into commands and words ---- */

/* One command: words in buf (NUL-separated), its line and its text in the source. */
typedef struct {
    char *buf;
    char *argv[MAX_WORDS + 1];
    int argc;
    int line;
    const char *begin, *end; /* the command's text (for echo and error reports) */
    int comment;             /* 1: a comment line (argc 0; begin..end is the comment) */
} command;

typedef struct {
    const char *p;   /* next unread character */
    int line;        /* line of p */
    char *buf;       /* word storage, as long as the whole text */
} splitter;

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/* Copies a JSON array or object starting at *p (on '[' or '{') verbatim into *out. Returns 0
   when the text ends before it closes (message in err). */
static int copy_json(splitter *sp, char **out, char *err, size_t errlen)
{
    const char *p = sp->p;
    const char open = *p;
    int depth = 0, in_string = 0;
    const int line = sp->line;
    for (; *p; p++) {
        const char c = *p;
        *(*out)++ = c;
        if (c == '\n') sp->line++;
        if (in_string) {
            if (c == '\\' && p[1]) {
                *(*out)++ = *++p;
            } else if (c == '"') {
                in_string = 0;
            }
        } else if (c == '"') {
            in_string = 1;
        } else if (c == '[' || c == '{') {
            depth++;
        } else if (c == ']' || c == '}') {
            if (--depth == 0) {
                sp->p = p + 1;
                return 1;
            }
        }
    }
    snprintf(err, errlen, "line %d: unbalanced '%c' (a JSON value must close on the same command)", line, open);
    sp->p = p;
    return 0;
}

/* Reads the next command. Returns 1 (a command or a comment), 0 at the end of the text, -1 on
   a syntax error (message in err; the rest of that line is skipped). */
static int next_command(splitter *sp, command *cmd, char *err, size_t errlen)
{
    memset(cmd, 0, sizeof *cmd);
    cmd->buf = sp->buf;
    char *out = sp->buf;
    for (;;) {
        while (is_blank(*sp->p)) sp->p++;
        const char c = *sp->p;
        if (c == '\0') {
            if (cmd->argc) break;
            return 0;
        }
        if (c == '\n' || c == ';') {
            sp->p++;
            const int nl = c == '\n';
            if (cmd->argc) {
                if (nl) sp->line++;
                break;
            }
            if (nl) sp->line++;
            continue;
        }
        if (c == '#') {
            const char *b = sp->p;
            while (*sp->p && *sp->p != '\n') sp->p++;
            if (cmd->argc) continue; /* a comment after a command ends it at the newline */
            cmd->comment = 1;
            cmd->line = sp->line;
            cmd->begin = b;
            cmd->end = sp->p;
            return 1;
        }
        if (cmd->argc == MAX_WORDS) {
            snprintf(err, errlen, "line %d: too many words in one command (at most %d)", sp->line, MAX_WORDS);
            while (*sp->p && *sp->p != '\n') sp->p++;
            return -1;
        }
        if (!cmd->argc) {
            cmd->line = sp->line;
            cmd->begin = sp->p;
        }
        cmd->argv[cmd->argc++] = out;
        /* one word: quotes group, a JSON value at the start or after '=' is taken verbatim */
        int at_start = 1;
        while (*sp->p && !is_blank(*sp->p) && *sp->p != '\n' && *sp->p != ';') {
            const char ch = *sp->p;
            if ((ch == '[' || ch == '{') && (at_start || out[-1] == '=')) {
                if (!copy_json(sp, &out, err, errlen)) return -1;
            } else if (ch == '\'' || ch == '"') {
                const int line = sp->line;
                sp->p++;
                while (*sp->p && *sp->p != ch) {
                    if (ch == '"' && *sp->p == '\\' && (sp->p[1] == '"' || sp->p[1] == '\\')) sp->p++;
                    if (*sp->p == '\n') sp->line++;
                    *out++ = *sp->p++;
                }
                if (*sp->p != ch) {
                    snprintf(err, errlen, "line %d: unterminated %s quote", line, ch == '"' ? "double" : "single");
                    return -1;
                }
                sp->p++;
            } else {
                *out++ = ch;
                sp->p++;
            }
            at_start = 0;
        }
        *out++ = '\0';
        cmd->end = sp->p;
    }
    cmd->argv[cmd->argc] = NULL;
    while (cmd->end > cmd->begin && is_blank(cmd->end[-1])) cmd->end--;
    return 1;
}

static void echo_command(app_ctx *ctx, const command *cmd)
{
    fprintf(ctx->out, "%s%.*s\n", cmd->comment ? "" : PROMPT, (int)(cmd->end - cmd->begin), cmd->begin);
}

/* Runs one command through the shared dispatcher. */
static int run_command(app_ctx *ctx, command *cmd)
{
    app_interrupt_clear();
    const int rc = app_dispatch(ctx, cmd->argc, cmd->argv);
    fflush(ctx->out);
    return rc;
}

/* Runs every command of text. stop_on_error: scripts end at the first failure and report its
   line; the REPL goes on. `quit` ends it. Returns the status of the last failure. */
static int run_text(app_ctx *ctx, const char *text, const char *source, int echo, int stop_on_error, int first_line)
{
    splitter sp = {text, first_line, ancf_malloc(strlen(text) + 1)};
    if (!sp.buf) {
        fprintf(ctx->err, "ancf: out of memory\n");
        return APP_FAILED;
    }
    int status = APP_OK;
    char err[256];
    command cmd;
    int r;
    while ((r = next_command(&sp, &cmd, err, sizeof err)) != 0) {
        if (r < 0) {
            if (echo && cmd.begin) fprintf(ctx->out, "%s%.*s\n", PROMPT, (int)strcspn(cmd.begin, "\n"), cmd.begin);
            fprintf(ctx->err, "%s:%s\n", source, err + 5); /* "line N: msg" -> "SOURCE:N: msg" */
            status = APP_BAD_INPUT;
            if (stop_on_error) break;
            continue;
        }
        if (echo) echo_command(ctx, &cmd);
        if (cmd.comment) continue;
        const int rc = run_command(ctx, &cmd);
        if (rc != APP_OK) {
            status = rc;
            if (stop_on_error) {
                fprintf(ctx->err, "%s:%d: stopped at '%.*s' (exit status %d)\n", source, cmd.line,
                        (int)(cmd.end - cmd.begin), cmd.begin, rc);
                break;
            }
        }
        if (ctx->session && ctx->session->quit) break;
    }
    ancf_free(sp.buf);
    return status;
}

int repl_run_text(app_ctx *ctx, const char *text, const char *source, int echo)
{
    app_interrupt_install();
    return run_text(ctx, text, source, echo, 1, 1);
}

int repl_run_file(app_ctx *ctx, const char *path, int echo)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(ctx->err, "ancf: cannot open %s: %s\n", path, strerror(errno));
        return APP_BAD_INPUT;
    }
    size_t len = 0, cap = 4096;
    char *text = ancf_malloc(cap + 1);
    while (text) {
        len += fread(text + len, 1, cap - len, f);
        if (len < cap) break;
        char *grown = ancf_malloc(2 * cap + 1);
        if (grown) memcpy(grown, text, len);
        ancf_free(text);
        text = grown;
        cap *= 2;
    }
    const int bad = ferror(f);
    fclose(f);
    if (!text || bad) {
        fprintf(ctx->err, "ancf: cannot read %s\n", path);
        ancf_free(text);
        return APP_BAD_INPUT;
    }
    text[len] = '\0';
    if (memchr(text, '\0', len)) {
        fprintf(ctx->err, "ancf: %s: not a text file (NUL byte)\n", path);
        ancf_free(text);
        return APP_BAD_INPUT;
    }
    const int rc = repl_run_text(ctx, text, path, echo);
    ancf_free(text);
    return rc;
}

/* ---- Tab completion ---- */

static app_ctx *g_ctx; /* the REPL's context, for the completion callbacks */

/* Subcommand words per command (after the command name). */
static const struct {
    const char *cmd;
    const char *const words[12];
} k_words[] = {
    {"show", {"scene", "model", "settings", "state", NULL}},
    {"print", {"state", "energy", "fields", "start", "end", "middle", "node", "s", NULL}},
    {"probe", {"start", "end", "middle", "node", "s", NULL}},
    {"export", {"csv", "vtk", NULL}},
    {"study", {"convergence", "work-precision", "stability", NULL}},
    {"eigen", {"reference", "static", NULL}},
    {"plot", {"N", "M", "convergence", "error-time", "load-displacement", "energy", NULL}},
    {"reference", {"--json", "--samples", "--set", NULL}},
};

/* Scene keys worth offering that a scene may leave out (the rest come from the scene). */
static const char *const k_extra_keys[] = {
    "name", "description", "beam.formulation", "beam.strain.axial", "beam.strain.bending",
    "beam.quadrature.axial", "beam.quadrature.bending", "beam.section.density", "study.type",
    "study.load_steps", "study.tolerance", "study.max_iterations", "study.linear_solver", NULL,
};

/* Values of enumerated keys; [] stands for any array index. */
static const struct {
    const char *key;
    const char *const values[8];
} k_values[] = {
    {"beam.formulation", {"proposed", "berzeri-shabana", "st-venant-kirchhoff", NULL}},
    {"beam.strain.axial", {"biot", "green", NULL}},
    {"beam.strain.bending", {"material", "geometric", NULL}},
    {"beam.geometry.type", {"line", "arc", "circle", NULL}},
    {"study.type", {"static", "path", "eigen", "dynamic", NULL}},
    {"study.linear_solver", {"default", "klu", "cholmod", "umfpack", "dense", NULL}},
    {"supports[].type", {"clamped", "pinned", "fix", NULL}},
    {"supports[].at", {"start", "end", "middle", NULL}},
    {"loads[].type", {"force", "torque", "gravity", NULL}},
    {"loads[].at", {"start", "end", "middle", NULL}},
};

#define MAX_CANDIDATES 512

static struct {
    char *items[MAX_CANDIDATES];
    int n, next;
} g_cand;

static void cand_clear(void)
{
    for (int i = 0; i < g_cand.n; i++) free(g_cand.items[i]);
    g_cand.n = g_cand.next = 0;
}

/* Adds s[0..len) unless present (malloc: libedit frees what the generator returns). */
static void cand_add(const char *s, size_t len)
{
    for (int i = 0; i < g_cand.n; i++)
        if (strlen(g_cand.items[i]) == len && strncmp(g_cand.items[i], s, len) == 0) return;
    if (g_cand.n == MAX_CANDIDATES) return;
    char *d = malloc(len + 1);
    if (!d) return;
    memcpy(d, s, len);
    d[len] = '\0';
    g_cand.items[g_cand.n++] = d;
}

static char *cand_generator(const char *text, int state)
{
    (void)text;
    if (state == 0) g_cand.next = 0;
    while (g_cand.next < g_cand.n) {
        char *s = g_cand.items[g_cand.next];
        g_cand.items[g_cand.next++] = NULL;
        if (s) return s;
    }
    return NULL;
}

typedef struct {
    const char *text;
    size_t len;
} key_filter;

/* Offers key up to the end of the component after the typed text ("beam.se" ->
   "beam.section."), so keys complete one level at a time. */
static void offer_key(void *user, const char *key, int is_container)
{
    const key_filter *f = user;
    if (is_container || strncmp(key, f->text, f->len) != 0) return;
    const char *dot = strchr(key + f->len, '.');
    cand_add(key, dot ? (size_t)(dot - key + 1) : strlen(key));
}

static void complete_keys(const char *text)
{
    key_filter f = {text, strlen(text)};
    if (g_ctx && g_ctx->session) session_paths(g_ctx->session, offer_key, &f);
    for (int i = 0; k_extra_keys[i]; i++) offer_key(&f, k_extra_keys[i], 0);
}

static void offer_words(const char *text, const char *const *words)
{
    const size_t len = strlen(text);
    for (int i = 0; words[i]; i++)
        if (strncmp(words[i], text, len) == 0) cand_add(words[i], strlen(words[i]));
}

/* key with every "[digits]" written "[]". */
static void generic_key(const char *key, char *out, size_t n)
{
    size_t j = 0;
    for (size_t i = 0; key[i] && j + 1 < n; i++) {
        out[j++] = key[i];
        if (key[i] == '[') {
            while (key[i + 1] >= '0' && key[i + 1] <= '9') i++;
        }
    }
    out[j] = '\0';
}

static void complete_values(const char *key, const char *text)
{
    char g[256];
    generic_key(key, g, sizeof g);
    for (size_t i = 0; i < sizeof k_values / sizeof k_values[0]; i++)
        if (strcmp(k_values[i].key, g) == 0) offer_words(text, k_values[i].values);
}

/* File names, directories with a '/' (libedit's readline layer would append a space). */
static char *file_generator(const char *text, int state)
{
    char *name = rl_filename_completion_function(text, state);
    struct stat st;
    if (name && stat(name, &st) == 0 && S_ISDIR(st.st_mode)) {
        const size_t n = strlen(name);
        char *grown = realloc(name, n + 2);
        if (grown) {
            grown[n] = '/';
            grown[n + 1] = '\0';
            name = grown;
        }
    }
    return name;
}

static char **complete_files(const char *text)
{
    char **m = rl_completion_matches(text, file_generator);
    /* one match: [match, NULL] or [common prefix, match, NULL] */
    const char *only = !m || !m[0] ? NULL : !m[1] ? m[0] : !m[2] ? m[1] : NULL;
    if (only && only[0] && only[strlen(only) - 1] == '/') rl_completion_append_character = '\0';
    return m;
}

static char **repl_complete(const char *text, int start, int end)
{
    (void)end;
    cand_clear();
    rl_attempted_completion_over = 1;
    rl_completion_append_character = ' ';
    /* the words before the one being completed, from the last ';' */
    char before[1024];
    int b = start < (int)sizeof before - 1 ? start : (int)sizeof before - 1;
    memcpy(before, rl_line_buffer, (size_t)b);
    before[b] = '\0';
    char *semi = strrchr(before, ';');
    char *words[8];
    int nw = 0;
    for (char *tok = strtok(semi ? semi + 1 : before, " \t"); tok && nw < 8; tok = strtok(NULL, " \t"))
        words[nw++] = tok;
    if (nw == 0) {
        for (const app_command *c = app_commands(); c->name; c++)
            if (strncmp(c->name, text, strlen(text)) == 0) cand_add(c->name, strlen(c->name));
    } else {
        const char *cmd = words[0];
        if (strcmp(cmd, "help") == 0 && nw == 1) {
            for (const app_command *c = app_commands(); c->name; c++)
                if (strncmp(c->name, text, strlen(text)) == 0) cand_add(c->name, strlen(c->name));
        } else if ((strcmp(cmd, "set") == 0 || strcmp(cmd, "unset") == 0) && nw == 1) {
            complete_keys(text);
        } else if (strcmp(cmd, "set") == 0 && nw == 2) {
            complete_values(words[1], text);
        } else if (strcmp(cmd, "show") == 0 && nw == 1) {
            for (size_t i = 0; i < sizeof k_words / sizeof k_words[0]; i++)
                if (strcmp(k_words[i].cmd, "show") == 0) offer_words(text, k_words[i].words);
            complete_keys(text);
        } else if ((strcmp(cmd, "export") == 0 && nw == 2) || strcmp(cmd, "load") == 0 ||
                   strcmp(cmd, "save") == 0) {
            return complete_files(text);
        } else {
            int known = 0;
            for (size_t i = 0; i < sizeof k_words / sizeof k_words[0]; i++)
                if (strcmp(k_words[i].cmd, cmd) == 0) {
                    offer_words(text, k_words[i].words);
                    known = 1;
                }
            if (!known) return complete_files(text); /* other commands take scene files */
        }
    }
    if (g_cand.n == 0) return NULL;
    if (g_cand.n == 1) {
        const char *only = g_cand.items[0];
        if (only[strlen(only) - 1] == '.') rl_completion_append_character = '\0';
    }
    return rl_completion_matches(text, cand_generator);
}

/* ---- the interactive loop ---- */

static int g_line_cancelled; /* Ctrl-C at the prompt: the line read is dropped */

/* Reads one byte for libedit; a Ctrl-C at the prompt ends the line (dropped by the caller). */
static int repl_getc(FILE *f)
{
    unsigned char c;
    for (;;) {
        const ssize_t n = read(fileno(f), &c, 1);
        if (n == 1) return c;
        if (n == 0) return EOF;
        if (errno != EINTR) return EOF;
        if (app_interrupted()) {
            app_interrupt_clear();
            g_line_cancelled = 1;
            return '\n';
        }
    }
}

static void history_path(char *buf, size_t n)
{
    const char *home = getenv("HOME");
    buf[0] = '\0';
    if (home && home[0]) snprintf(buf, n, "%s/.ancf_history", home);
}

/* Reads a line without a prompt (stdin not a terminal); NULL at the end. */
static char *read_plain_line(char **buf, size_t *cap)
{
    const ssize_t n = getline(buf, cap, stdin);
    if (n < 0) return NULL;
    if (n > 0 && (*buf)[n - 1] == '\n') (*buf)[n - 1] = '\0';
    return *buf;
}

int repl_interactive(app_ctx *ctx, int echo)
{
    const int tty = isatty(STDIN_FILENO);
    int status = APP_OK, line_no = 0;
    char hist[4096];
    app_interrupt_install();
    g_ctx = ctx;
    if (tty) {
        history_path(hist, sizeof hist);
        rl_readline_name = "ancf";
        rl_catch_signals = 0; /* our SIGINT handler; libedit's would reset the terminal */
        rl_getc_function = repl_getc;
        rl_attempted_completion_function = repl_complete;
        using_history();
        stifle_history(HISTORY_LINES);
        if (hist[0]) read_history(hist);
    }
    char *plain = NULL;
    size_t plain_cap = 0;
    for (;;) {
        char *line;
        g_line_cancelled = 0;
        line = tty ? readline(PROMPT) : read_plain_line(&plain, &plain_cap);
        line_no++;
        if (!line) {
            if (tty && app_interrupted()) {
                app_interrupt_clear();
                continue;
            }
            if (tty) fputc('\n', ctx->out);
            break;
        }
        if (g_line_cancelled) {
            free(line);
            continue;
        }
        if (tty) {
            const char *p = line;
            while (is_blank(*p)) p++;
            HIST_ENTRY *last = history_length > 0 ? history_get(history_base + history_length - 1) : NULL;
            if (*p && (!last || strcmp(last->line, line) != 0)) {
                add_history(line);
                if (hist[0]) write_history(hist);
            }
        }
        const int rc = run_text(ctx, line, "<stdin>", echo, 0, line_no);
        if (tty) free(line);
        if (rc != APP_OK) status = rc;
        fflush(ctx->out);
        if (ctx->session && ctx->session->quit) break;
    }
    free(plain);
    cand_clear();
    g_ctx = NULL;
    return tty ? APP_OK : status;
}

/* ---- the program's REPL entry ---- */

static int ends_with(const char *s, const char *suffix)
{
    const size_t n = strlen(s), k = strlen(suffix);
    return n >= k && strcmp(s + n - k, suffix) == 0;
}

int repl_claims(const char *arg)
{
    for (const app_command *c = app_commands(); c->name; c++)
        if (strcmp(c->name, arg) == 0) return 0;
    if (strcmp(arg, "-c") == 0 || strcmp(arg, "--echo") == 0) return 1;
    if (arg[0] == '-') return 0;
    return ends_with(arg, ".json") || ends_with(arg, ".ancf") || access(arg, F_OK) == 0;
}

/* 1 when the file looks like a scene (its first non-blank byte is '{'). */
static int looks_like_scene(const char *path)
{
    if (ends_with(path, ".json")) return 1;
    if (ends_with(path, ".ancf")) return 0;
    FILE *f = fopen(path, "rb");
    int c = EOF;
    if (f) {
        while ((c = fgetc(f)) != EOF && (c == ' ' || c == '\t' || c == '\r' || c == '\n')) {}
        fclose(f);
    }
    return c == '{';
}

int repl_main(app_ctx *ctx, int argc, char **argv)
{
    const char *scene = NULL, *script = NULL, *commands = NULL;
    int echo = 0;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--echo") == 0) {
            echo = 1;
        } else if (strcmp(a, "-c") == 0) {
            if (i + 1 >= argc || commands) {
                fprintf(ctx->err, "ancf: %s\n", commands ? "one -c at a time" : "-c needs the commands, e.g. -c \"solve; probe end\"");
                return APP_BAD_INPUT;
            }
            commands = argv[++i];
        } else if (a[0] == '-' && a[1]) {
            fprintf(ctx->err, "ancf: unknown option '%s' (usage: ancf [--echo] [SCENE.json] [-c \"CMD; CMD\" | SCRIPT.ancf], or ancf COMMAND ...; see ancf help)\n", a);
            return APP_BAD_INPUT;
        } else if (!looks_like_scene(a)) {
            if (script) {
                fprintf(ctx->err, "ancf: one script at a time ('%s' and '%s')\n", script, a);
                return APP_BAD_INPUT;
            }
            script = a;
        } else {
            if (scene) {
                fprintf(ctx->err, "ancf: one scene at a time ('%s' and '%s')\n", scene, a);
                return APP_BAD_INPUT;
            }
            scene = a;
        }
    }
    if (script && commands) {
        fprintf(ctx->err, "ancf: give either -c or a script, not both\n");
        return APP_BAD_INPUT;
    }
    app_session s;
    char err[1024];
    if (session_open(&s, scene, err, sizeof err) != APP_OK) {
        fprintf(ctx->err, "%s\n", err);
        return APP_BAD_INPUT;
    }
    ctx->session = &s;
    if (!isatty(fileno(ctx->out))) setvbuf(ctx->out, NULL, _IOLBF, 0); /* stdout and stderr in order */
    int rc;
    if (commands) {
        rc = repl_run_text(ctx, commands, "-c", echo);
    } else if (script) {
        rc = repl_run_file(ctx, script, echo);
    } else {
        if (isatty(STDIN_FILENO)) {
            fprintf(ctx->out, "ancf %s: planar ANCF beams (Gerstmayr & Irschik 2008); scene %s (%s), %d elements\n",
                    ANCF_VERSION, s.def.name, s.path ? s.path : "the embedded default scene", s.model->n_elements);
            fprintf(ctx->out, "type 'help' for the commands; Tab completes, Ctrl-C stops a long run, 'quit' leaves\n");
        }
        rc = repl_interactive(ctx, echo);
    }
    ctx->session = NULL;
    session_close(&s);
    if (fflush(ctx->out) != 0) {
        fprintf(ctx->err, "ancf: cannot write the output\n");
        return APP_FAILED;
    }
    return rc;
}
