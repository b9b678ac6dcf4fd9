/* Ctrl-C handling and progress bars (rate, ETA) of long commands, shown on a terminal only. */
#ifndef ANCF_APP_PROGRESS_H
#define ANCF_APP_PROGRESS_H

#include <signal.h>
#include <stdio.h>

/* Installs the SIGINT handler that only sets the interrupt flag (the REPL and scripts do so;
   in batch mode Ctrl-C keeps its default and ends the program). A third Ctrl-C before the flag
   is cleared (a command that never looks at it) ends the program with status 130. */
void app_interrupt_install(void);

/* The flag the handler sets, for solver options of the form
   `const volatile sig_atomic_t *interrupt`. */
const volatile sig_atomic_t *app_interrupt_flag(void);

/* 1 when Ctrl-C was pressed since the last app_interrupt_clear. */
int app_interrupted(void);

/* Clears the flag (each command starts with it clear). */
void app_interrupt_clear(void);

/* A progress bar on `out`, drawn only when out is a terminal, no more than 10 times a second
   and only once the run has lasted 0.3 s (short runs show nothing). */
typedef struct {
    FILE *out;
    int tty;        /* out is a terminal */
    int shown;      /* a bar is on screen */
    double t0;      /* start (wall clock, s) */
    double last;    /* last draw */
    const char *unit; /* what count counts ("steps") */
} app_progress;

/* Starts a bar; unit names the counted things of the rate ("steps" -> "12.3 steps/s"). */
void app_progress_begin(app_progress *p, FILE *out, const char *unit);

/* Updates the bar: fraction done in [0, 1], count done so far (for the rate), detail a short
   text such as "load factor 0.45" (may be NULL). */
void app_progress_update(app_progress *p, double fraction, long count, const char *detail);

/* Removes the bar from the screen (call before printing the command's result). */
void app_progress_end(app_progress *p);

#endif
