/* `ancf study stability SCENE ...`: where the methods fail, as a map; parses the options and
   hands a static scene to the statics map, a dynamic one to the dynamics map. */
#include "study_stability.h"

#include "core/alloc.h"
#include "study_commands.h"

/* The shared options that have no meaning here are refused rather than ignored. */
static int check_options(const sweep_args *s)
{
    const char *bad = NULL;
    if (s->n_dt) bad = "--dt (the study searches the step itself)";
    else if (s->n_targets) bad = "--targets";
    else if (s->repeat) bad = "--repeat (nothing is timed)";
    else if (s->has_quantity && s->base.study.type == ANCF_STUDY_STATIC)
        bad = "--quantity on a static scene (the map is of Newton's convergence)";
    if (!bad) return APP_OK;
    fprintf(s->ctx->err, "%s: %s is not an option of this study\n", s->cmd, bad);
    return APP_BAD_INPUT;
}

int study_stability(app_ctx *ctx, int argc, char **argv)
{
    sweep_args *s = ancf_calloc(1, sizeof *s);
    if (!s) {
        fprintf(ctx->err, "study stability: out of memory\n");
        return APP_FAILED;
    }
    int rc = sweep_parse(ctx, "study stability", argc, argv, s);
    if (rc == APP_OK) rc = check_options(s);
    if (rc == APP_OK) {
        switch (s->base.study.type) {
        case ANCF_STUDY_STATIC: rc = stab_static(s); break;
        case ANCF_STUDY_DYNAMIC: rc = stab_dynamic(s); break;
        default:
            fprintf(ctx->err, "%s: needs a static scene (load increments) or a dynamic one (time steps); this one is %s\n",
                    s->cmd, s->base.study.type == ANCF_STUDY_PATH ? "a path study" : "an eigen study");
            rc = APP_BAD_INPUT;
        }
    }
    ancf_free(s);
    return rc;
}
