/* Monotonic wall clock via clock_gettime(CLOCK_MONOTONIC). */
#include "timer.h"

#include <time.h>

double ancf_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
