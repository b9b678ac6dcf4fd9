/* `ancf reference SCENE`: the built-in reference solution of a scene (extensible elastica of a
   straight cantilever, clamped at its start, with one dead force at its end, any direction). */
#include <string.h>

#include "app.h"
#include "core/alloc.h"
#include "json_writer.h"
#include "reference/elastica.h"
#include "scene_args.h"
#include "scene_solve.h"

/* local (along t, along n) -> global */
static void to_global(const double t[2], const double v[2], double out[2])
{
    out[0] = t[0] * v[0] - t[1] * v[1];
    out[1] = t[1] * v[0] + t[0] * v[1];
}

int cmd_reference(app_ctx *ctx, int argc, char **argv)
{
    scene_args a;
    ancf_scene_def def;
    if (scene_args_parse(ctx, "reference", argc, argv, &a) != APP_OK) return APP_BAD_INPUT;
    if (scene_args_load(ctx, &a, &def) != APP_OK) return APP_BAD_INPUT;
    ancf_elastica_problem p;
    double t[2];
    const char *why = NULL;
    double start[2];
    if (!app_elastica_problem(&def, &p, start, t, &why)) {
        fprintf(ctx->err, "reference: no built-in reference for scene '%s': %s\n", def.name, why);
        return APP_BAD_INPUT;
    }
    ancf_elastica_solution sol;
    ancf_status st = ancf_elastica_solve(&p, NULL, &sol);
    if (st != ANCF_OK) {
        fprintf(ctx->err, "reference: elastica solve failed: %s\n", ancf_status_str(st));
        return APP_FAILED;
    }
    ancf_elastica_point *pts = NULL;
    if (a.samples) {
        pts = ancf_calloc((size_t)a.samples, sizeof *pts);
        if (!pts || ancf_elastica_sample_uniform(&sol, (size_t)a.samples, pts) != ANCF_OK) {
            fprintf(ctx->err, "reference: sampling failed\n");
            ancf_free(pts);
            return APP_FAILED;
        }
    }
    double pos[2], disp[2];
    to_global(t, sol.tip_position, pos);
    pos[0] += start[0];
    pos[1] += start[1];
    to_global(t, sol.tip_displacement, disp);
    if (a.json) {
        json_writer w;
        jw_init(&w, ctx->out);
        jw_object(&w, NULL);
        jw_string(&w, "scene", def.name);
        jw_string(&w, "reference", "extensible-elastica");
        jw_object(&w, "end");
        jw_vec2(&w, "position", pos[0], pos[1]);
        jw_vec2(&w, "displacement", disp[0], disp[1]);
        jw_number(&w, "rotation", sol.tip_rotation);
        jw_number(&w, "N", sol.tip_normal_force);
        jw_end(&w, '}');
        jw_number(&w, "root_moment", sol.root_moment);
        if (a.samples) {
            static const char *const names[] = {"s", "x", "y", "N", "M", "strain", "curvature"};
            jw_object(&w, "fields");
            for (int c = 0; c < 7; c++) {
                jw_array(&w, names[c]);
                for (int i = 0; i < a.samples; i++) {
                    double gp[2];
                    to_global(t, pts[i].position, gp);
                    const double v[7] = {pts[i].x, gp[0] + start[0], gp[1] + start[1],
                                         pts[i].N, pts[i].M, pts[i].eps, pts[i].K};
                    jw_number(&w, NULL, v[c]);
                }
                jw_end(&w, ']');
            }
            jw_end(&w, '}');
        }
        jw_end(&w, '}');
    } else {
        fprintf(ctx->out, "extensible elastica for scene %s (L = %g m, EA = %g N, EI = %g N m^2)\n", def.name,
                p.length, p.EA, p.EI);
        fprintf(ctx->out, "end position [%.16f, %.16f] m  displacement [%.16f, %.16f] m  rotation %.16f rad\n", pos[0],
                pos[1], disp[0], disp[1], sol.tip_rotation);
        fprintf(ctx->out, "root moment %.12g N m, tip normal force %.12g N\n", sol.root_moment, sol.tip_normal_force);
        if (a.samples) {
            fprintf(ctx->out, "%14s %14s %14s %14s %14s\n", "s [m]", "N [N]", "M [N m]", "strain", "K [1/m]");
            for (int i = 0; i < a.samples; i++)
                fprintf(ctx->out, "%14.6g %14.6g %14.6g %14.6g %14.6g\n", pts[i].x, pts[i].N, pts[i].M, pts[i].eps,
                        pts[i].K);
        }
    }
    ancf_free(pts);
    return APP_OK;
}
