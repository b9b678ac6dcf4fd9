/* JSON output of sampled beam points and fields, shared by the study reports. */
#ifndef ANCF_JSON_SAMPLE_H
#define ANCF_JSON_SAMPLE_H

#include "fem/sampling.h"
#include "json_writer.h"

/* Member `key`: {s, position, displacement, rotation, N, M} of one sample. */
void json_sample_point(json_writer *w, const char *key, const ancf_sample *s);
/* Member "fields": arrays s, x, y, N, M, strain, curvature over k samples. */
void json_sample_fields(json_writer *w, const ancf_sample *f, int k);

#endif
