/* `ancf study convergence|work-precision|stability [SCENE] ...`: dispatch to the sweep studies. */
#include <string.h>

#include "app.h"
#include "study_commands.h"

static const struct {
    const char *name;
    app_cmd_fn fn;
} k_kinds[] = {
    {"convergence", study_convergence},
    {"work-precision", study_work_precision},
    {"stability", study_stability},
};

int cmd_study(app_ctx *ctx, int argc, char **argv)
{
    const char *kind = argc > 0 ? argv[0] : NULL;
    for (size_t i = 0; kind && i < sizeof k_kinds / sizeof k_kinds[0]; i++)
        if (strcmp(kind, k_kinds[i].name) == 0) return k_kinds[i].fn(ctx, argc - 1, argv + 1);
    if (kind) fprintf(ctx->err, "study: unknown study '%s'; expected convergence, work-precision or stability\n", kind);
    else fprintf(ctx->err, "study: which study? convergence, work-precision or stability\n");
    return APP_BAD_INPUT;
}
