/* The static stepper against ancf_static_solve (same states bit for bit) and the interrupt
   hook of ancf_static_options (stops between load steps, keeping the converged state). */
#include <string.h>

#include "core/alloc.h"
#include "io/scene_io.h"
#include "solve/static_stepper.h"
#include "test_macros.h"

static ancf_model *build(const char *path, const char *const *sets, int n)
{
    ancf_scene_def def;
    char err[512];
    ancf_model *m = NULL;
    if (ancf_scene_load_file(path, sets, n, &def, err, sizeof err) != ANCF_OK ||
        ancf_model_build(&def, &m, err, sizeof err) != ANCF_OK) {
        fprintf(stderr, "%s\n", err);
        exit(1);
    }
    return m;
}

static int stop_after;
static int stop_hook(void *user, double lambda, int steps)
{
    (void)user;
    (void)lambda;
    return steps >= stop_after;
}

/* solve vs step-by-step on the same model: equal states, load factors and counts */
static void compare(const char *path, const char *const *sets, int n)
{
    ancf_model *m = build(path, sets, n);
    ancf_newton a, b;
    ENSURE(ancf_newton_init(&a, m, NULL) == ANCF_OK);
    ENSURE(ancf_newton_init(&b, m, NULL) == ANCF_OK);
    double *ua = ancf_calloc((size_t)m->neq + 1, sizeof *ua), *ub = ancf_calloc((size_t)m->neq + 1, sizeof *ub);
    ancf_static_options o;
    ancf_static_options_from_def(&m->def.study, &o);
    ancf_static_result ra, rb;
    ENSURE(ancf_static_solve(&a, &o, ua, &ra) == ANCF_OK);
    ancf_static_stepper st;
    ENSURE(ancf_static_stepper_init(&st, &b, &o, ub, 0.0) == ANCF_OK);
    int steps = 0;
    while (!ancf_static_stepper_done(&st) && steps < 1000) {
        ENSURE(ancf_static_stepper_step(&st) == ANCF_OK);
        steps++;
    }
    ENSURE(ancf_static_stepper_step(&st) == ANCF_ERR_INVALID); /* already at 1 */
    ancf_static_stepper_result(&st, ANCF_OK, &rb);
    ENSURE(rb.converged && ra.converged);
    ENSURE(rb.load_steps == ra.load_steps && rb.rejected_steps == ra.rejected_steps);
    ENSURE(rb.iterations == ra.iterations);
    printf("%s (%d settings): %d load steps (%d rejected), %d iterations, equal states\n", path, n, rb.load_steps,
           rb.rejected_steps, rb.iterations);
    ENSURE(memcmp(ua, ub, (size_t)m->neq * sizeof *ua) == 0);
    ENSURE(rb.energy == ra.energy);
    ancf_static_stepper_free(&st);

    /* the interrupt hook: stop halfway through the load steps; the state is that of as many
       steps of the stepper */
    ENSURE(ra.load_steps >= 2);
    memset(ua, 0, (size_t)m->neq * sizeof *ua);
    memset(ub, 0, (size_t)m->neq * sizeof *ub);
    stop_after = ra.load_steps / 2;
    o.progress = stop_hook;
    ENSURE(ancf_static_solve(&a, &o, ua, &ra) == ANCF_ERR_INTERRUPTED);
    ENSURE(!ra.converged && ra.load_steps == stop_after && ra.status == ANCF_ERR_INTERRUPTED);
    o.progress = NULL;
    ENSURE(ancf_static_stepper_init(&st, &b, &o, ub, 0.0) == ANCF_OK);
    for (int i = 0; i < stop_after; i++) ENSURE(ancf_static_stepper_step(&st) == ANCF_OK);
    ENSURE(st.lambda == ra.lambda);
    ENSURE(memcmp(ua, ub, (size_t)m->neq * sizeof *ua) == 0);
    /* ... and stepping on from the interrupted state reaches load factor 1 */
    ancf_static_stepper_free(&st);
    ENSURE(ancf_static_stepper_init(&st, &a, &o, ua, ra.lambda) == ANCF_OK);
    while (!ancf_static_stepper_done(&st) && steps++ < 2000) ENSURE(ancf_static_stepper_step(&st) == ANCF_OK);
    ENSURE(st.lambda == 1.0);
    /* and the hook interrupts a step */
    o.progress = stop_hook;
    stop_after = 0;
    ancf_static_stepper_free(&st);
    memset(ub, 0, (size_t)m->neq * sizeof *ub);
    ENSURE(ancf_static_stepper_init(&st, &b, &o, ub, 0.0) == ANCF_OK);
    ENSURE(ancf_static_stepper_step(&st) == ANCF_ERR_INTERRUPTED && st.lambda == 0.0);
    ancf_static_stepper_free(&st);

    ancf_free(ua);
    ancf_free(ub);
    ancf_newton_free(&a);
    ancf_newton_free(&b);
    ancf_model_free(m);
}

int main(void)
{
    const char *scene = "scenes/cantilever-tip-load.json";
    compare(scene, NULL, 0);
    /* with rejected steps (one load step is too big at 100 times the load) */
    const char *hard[] = {"beam.elements=64", "study.load_steps=1", "loads[0].value=[0, -129375000]"};
    compare(scene, hard, 3);
    /* with a torque (configuration-dependent load) */
    const char *torque[] = {"loads[0]={\"type\": \"torque\", \"at\": \"end\", \"value\": -2e6}", "study.load_steps=3"};
    compare(scene, torque, 2);
    TEST_EXIT();
}
