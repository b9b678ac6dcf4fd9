/* Persistent thread pool for parallel loops: n - 1 workers created once, the caller joins in. */
#ifndef ANCF_THREAD_POOL_H
#define ANCF_THREAD_POOL_H

typedef struct ancf_thread_pool ancf_thread_pool;

/* One item of a parallel loop: called once for each item index in [0, n). */
typedef void (*ancf_thread_item)(void *arg, int item);

/* Creates a pool of n threads in all (n - 1 workers plus the calling thread). Returns NULL
   when n < 2, on allocation failure, or when a worker cannot be started. The pool struct is
   allocated through ancf_malloc; nothing the pool does later allocates. Workers run with all
   signals blocked. */
ancf_thread_pool *ancf_thread_pool_create(int n);

/* Stops and joins the workers and frees the pool (NULL ignored). */
void ancf_thread_pool_destroy(ancf_thread_pool *p);

/* Number of threads of the pool including the caller (1 for NULL). */
int ancf_thread_pool_size(const ancf_thread_pool *p);

/* Runs fn(arg, i) once for every i in [0, n) on the caller and the workers and returns when
   all have returned; their writes are then visible to the caller. Items are claimed one at a
   time (from n - 1 down), so a worker that is slow to wake (a busy machine) takes fewer and the
   caller may run them all: results must not depend on which thread runs an item. Workers keep
   polling for 200 us after their last item (pause, then sched_yield) before they sleep, so a
   loop that follows within that time (the next Newton assembly after a factorisation) starts
   without a wake-up.
   With p NULL runs the items in order on the caller. One caller at a time per pool. Allocates
   nothing. */
void ancf_thread_pool_for(ancf_thread_pool *p, int n, ancf_thread_item fn, void *arg);

/* CPUs this process may run on (sched_getaffinity, else sysconf), at least 1. */
int ancf_cpu_count(void);

/* Threads available to automatic choices: ancf_cpu_count() capped by the environment variable
   ANCF_THREADS when it is set to a positive integer (ANCF_THREADS=1 means serial). */
int ancf_threads_available(void);

#endif
