/* Monotonic wall clock for solver statistics. */
#ifndef ANCF_TIMER_H
#define ANCF_TIMER_H

/* Seconds from an arbitrary fixed origin, monotonic, sub-microsecond resolution. */
double ancf_now(void);

#endif
