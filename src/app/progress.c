/* SIGINT flag and the terminal progress bar shared by long REPL commands. */
#include "progress.h"

#include <string.h>
#include <unistd.h>

#include "core/timer.h"

static volatile sig_atomic_t g_interrupt;

static volatile sig_atomic_t g_presses; /* Ctrl-C presses not yet taken up */

/* Sets the flag; a third Ctrl-C that nothing took up (a command that does not poll the flag)
   ends the program as Ctrl-C normally does. */
static void on_sigint(int sig)
{
    (void)sig;
    g_interrupt = 1;
    if (++g_presses >= 3) {
        static const char msg[] = "\nancf: Ctrl-C three times: exiting\n";
        (void)!write(STDERR_FILENO, msg, sizeof msg - 1);
        _exit(130);
    }
}

void app_interrupt_install(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0; /* no SA_RESTART: a blocking read returns so the prompt can be redrawn */
    sigaction(SIGINT, &sa, NULL);
}

const volatile sig_atomic_t *app_interrupt_flag(void) { return &g_interrupt; }

int app_interrupted(void) { return g_interrupt != 0; }

void app_interrupt_clear(void)
{
    g_interrupt = 0;
    g_presses = 0;
}

void app_progress_begin(app_progress *p, FILE *out, const char *unit)
{
    memset(p, 0, sizeof *p);
    p->out = out;
    p->tty = out && isatty(fileno(out));
    p->t0 = ancf_now();
    p->unit = unit ? unit : "steps";
}

static void format_seconds(char *buf, size_t n, double s)
{
    if (!(s >= 0) || s > 359999) snprintf(buf, n, "?");
    else if (s < 60) snprintf(buf, n, "%.0f s", s);
    else if (s < 3600) snprintf(buf, n, "%d min %02d s", (int)s / 60, (int)s % 60);
    else snprintf(buf, n, "%d h %02d min", (int)s / 3600, ((int)s % 3600) / 60);
}

void app_progress_update(app_progress *p, double fraction, long count, const char *detail)
{
    if (!p->tty) return;
    const double now = ancf_now(), elapsed = now - p->t0;
    if (elapsed < 0.3 || (p->shown && now - p->last < 0.1)) return;
    p->last = now;
    if (!(fraction >= 0)) fraction = 0;
    if (fraction > 1) fraction = 1;
    enum { WIDTH = 24 };
    char bar[WIDTH + 1], eta[32];
    const int full = (int)(fraction * WIDTH + 0.5);
    for (int i = 0; i < WIDTH; i++) bar[i] = i < full ? '#' : '.';
    bar[WIDTH] = '\0';
    if (fraction > 0) format_seconds(eta, sizeof eta, elapsed * (1 - fraction) / fraction);
    else snprintf(eta, sizeof eta, "?");
    fprintf(p->out, "\r\033[K[%s] %3.0f%%  %s%s%.3g %s/s  ETA %s  (Ctrl-C stops)", bar, 100 * fraction,
            detail ? detail : "", detail ? "  " : "", (double)count / elapsed, p->unit, eta);
    fflush(p->out);
    p->shown = 1;
}

void app_progress_end(app_progress *p)
{
    if (p->shown) {
        fprintf(p->out, "\r\033[K");
        fflush(p->out);
    }
    p->shown = 0;
}
