/* Thread pool over pthreads: a generation counter wakes the workers, a count-down of unclaimed
   items hands out the work, a count of finished items ends a loop; waits spin briefly before
   they block on a condition variable. */
#define _GNU_SOURCE /* sched_getaffinity, CPU_COUNT */
#include "thread_pool.h"

#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <unistd.h>

#include "alloc.h"
#include "timer.h"

#define SPIN_SECONDS 200e-6 /* wait this long before blocking */
#define PAUSE_SECONDS 5e-6 /* of which this long with pause instructions only */

struct ancf_thread_pool {
    int n;
    pthread_t *threads; /* n - 1 workers */
    pthread_mutex_t mu;
    pthread_cond_t wake, done_cv;
    atomic_uint gen;    /* incremented to wake the workers for a loop */
    atomic_int stop;
    /* The current loop. fn, arg and n_items are written before `left` is set (release); a
       thread reads them only after claiming an item, i.e. after an acquire that read that
       store, and the caller changes them only once every item has finished. */
    ancf_thread_item fn;
    void *arg;
    int n_items;
    atomic_int left; /* unclaimed items; a claim takes the value v > 0 and runs item v - 1 */
    atomic_int done; /* finished items */
};

/* One turn of a wait loop begun at t0 (k = turns so far): a pause instruction for the first
   PAUSE_SECONDS, then sched_yield, so a thread that waits for one sharing its CPU (a busy
   machine) lets it run instead of burning its time slice. Returns 1 once SPIN_SECONDS have
   passed: time to block. */
static int wait_turn(double t0, int k)
{
    const double dt = k < 16 ? 0.0 : ancf_now() - t0;
    if (dt > SPIN_SECONDS) return 1;
    if (dt < PAUSE_SECONDS) {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#elif defined(__aarch64__)
        __asm__ __volatile__("yield");
#endif
    } else {
        sched_yield();
    }
    return 0;
}

/* Claims and runs items until none is left. */
static void run_items(ancf_thread_pool *p)
{
    for (;;) {
        const int v = atomic_fetch_sub_explicit(&p->left, 1, memory_order_acquire);
        if (v <= 0) return;
        const int n = p->n_items;
        p->fn(p->arg, v - 1);
        if (atomic_fetch_add_explicit(&p->done, 1, memory_order_release) + 1 == n) {
            pthread_mutex_lock(&p->mu);
            pthread_cond_signal(&p->done_cv);
            pthread_mutex_unlock(&p->mu);
        }
    }
}

static void *worker_main(void *argp)
{
    ancf_thread_pool *p = argp;
    unsigned seen = 0;
    for (;;) {
        unsigned g = atomic_load_explicit(&p->gen, memory_order_acquire);
        const double t0 = ancf_now();
        for (int k = 1; g == seen; k++) { /* spin a little, then sleep */
            const int block = wait_turn(t0, k);
            g = atomic_load_explicit(&p->gen, memory_order_acquire);
            if (g == seen && block) {
                pthread_mutex_lock(&p->mu);
                while ((g = atomic_load_explicit(&p->gen, memory_order_acquire)) == seen)
                    pthread_cond_wait(&p->wake, &p->mu);
                pthread_mutex_unlock(&p->mu);
            }
        }
        seen = g;
        if (atomic_load_explicit(&p->stop, memory_order_acquire)) break;
        run_items(p);
    }
    return NULL;
}

/* Wakes the workers (for a new loop or to stop). */
static void wake_workers(ancf_thread_pool *p)
{
    pthread_mutex_lock(&p->mu);
    atomic_fetch_add_explicit(&p->gen, 1u, memory_order_release);
    pthread_cond_broadcast(&p->wake);
    pthread_mutex_unlock(&p->mu);
}

static void stop_workers(ancf_thread_pool *p, int started)
{
    atomic_store_explicit(&p->stop, 1, memory_order_release);
    wake_workers(p);
    for (int i = 0; i < started; i++) pthread_join(p->threads[i], NULL);
}

ancf_thread_pool *ancf_thread_pool_create(int n)
{
    if (n < 2) return NULL;
    ancf_thread_pool *p = ancf_calloc(1, sizeof *p);
    if (!p) return NULL;
    p->n = n;
    p->threads = ancf_calloc((size_t)n - 1, sizeof *p->threads);
    if (!p->threads) {
        ancf_free(p);
        return NULL;
    }
    pthread_mutex_init(&p->mu, NULL);
    pthread_cond_init(&p->wake, NULL);
    pthread_cond_init(&p->done_cv, NULL);
    atomic_init(&p->gen, 0u);
    atomic_init(&p->stop, 0);
    atomic_init(&p->left, 0);
    atomic_init(&p->done, 0);
    /* workers start with every signal blocked, so signals (SIGINT for interruption, SIGWINCH
       for the line editor) keep going to the application's threads */
    sigset_t all, old;
    sigfillset(&all);
    pthread_sigmask(SIG_SETMASK, &all, &old);
    int started = 0;
    while (started < n - 1 && pthread_create(&p->threads[started], NULL, worker_main, p) == 0) started++;
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    if (started < n - 1) {
        stop_workers(p, started);
        p->n = 1;
        ancf_thread_pool_destroy(p);
        return NULL;
    }
    return p;
}

void ancf_thread_pool_destroy(ancf_thread_pool *p)
{
    if (!p) return;
    if (p->n > 1) stop_workers(p, p->n - 1);
    pthread_cond_destroy(&p->done_cv);
    pthread_cond_destroy(&p->wake);
    pthread_mutex_destroy(&p->mu);
    ancf_free(p->threads);
    ancf_free(p);
}

int ancf_thread_pool_size(const ancf_thread_pool *p) { return p ? p->n : 1; }

void ancf_thread_pool_for(ancf_thread_pool *p, int n, ancf_thread_item fn, void *arg)
{
    if (n <= 0) return;
    if (!p || n == 1) {
        for (int i = 0; i < n; i++) fn(arg, i);
        return;
    }
    p->fn = fn;
    p->arg = arg;
    p->n_items = n;
    atomic_store_explicit(&p->done, 0, memory_order_relaxed);
    atomic_store_explicit(&p->left, n, memory_order_release);
    wake_workers(p);
    run_items(p);
    /* every item is claimed; wait for those still running on workers */
    const double t0 = ancf_now();
    for (int k = 1; atomic_load_explicit(&p->done, memory_order_acquire) != n; k++) {
        if (wait_turn(t0, k)) {
            pthread_mutex_lock(&p->mu);
            while (atomic_load_explicit(&p->done, memory_order_acquire) != n) pthread_cond_wait(&p->done_cv, &p->mu);
            pthread_mutex_unlock(&p->mu);
        }
    }
}

int ancf_cpu_count(void)
{
#ifdef CPU_COUNT
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) == 0) {
        const int c = CPU_COUNT(&set);
        if (c > 0) return c;
    }
#endif
    const long c = sysconf(_SC_NPROCESSORS_ONLN);
    return c > 0 ? (int)(c < 1024 ? c : 1024) : 1;
}

int ancf_threads_available(void)
{
    int n = ancf_cpu_count();
    const char *env = getenv("ANCF_THREADS");
    if (env && *env) {
        char *end;
        const long v = strtol(env, &end, 10);
        if (*end == '\0' && v >= 1 && v < n) n = (int)v;
    }
    return n;
}
