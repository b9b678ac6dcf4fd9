/* `ancf study stability`: placeholder until the stability maps land (reports not implemented). */
#include "study_commands.h"

int study_stability(app_ctx *ctx, int argc, char **argv)
{
    fprintf(ctx->err, "study stability: not implemented yet\n");
    return APP_FAILED;
}
