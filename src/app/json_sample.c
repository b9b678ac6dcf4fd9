/* JSON output of sampled beam points and fields, shared by the study reports. */
#include "json_sample.h"

void json_sample_point(json_writer *w, const char *key, const ancf_sample *s)
{
    jw_object(w, key);
    jw_number(w, "s", s->s);
    jw_vec2(w, "position", s->x, s->y);
    jw_vec2(w, "displacement", s->ux, s->uy);
    jw_number(w, "rotation", s->rotation);
    jw_number(w, "N", s->N);
    jw_number(w, "M", s->M);
    jw_end(w, '}');
}

void json_sample_fields(json_writer *w, const ancf_sample *f, int k)
{
    static const char *const names[] = {"s", "x", "y", "N", "M", "strain", "curvature"};
    jw_object(w, "fields");
    for (int c = 0; c < 7; c++) {
        jw_array(w, names[c]);
        for (int i = 0; i < k; i++) {
            const ancf_sample *s = &f[i];
            const double v[7] = {s->s, s->x, s->y, s->N, s->M, s->strain, s->curvature};
            jw_number(w, NULL, v[c]);
        }
        jw_end(w, ']');
    }
    jw_end(w, '}');
}
