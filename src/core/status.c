/* Strings of the status codes, generated from the X-macro in status.h. */
#include "status.h"

const char *ancf_status_str(ancf_status s)
{
    static const char *const names[] = {
#define ANCF_STATUS_TEXT(name, text) text,
        ANCF_STATUS_LIST(ANCF_STATUS_TEXT)
#undef ANCF_STATUS_TEXT
    };
    if ((int)s < 0 || s >= ANCF_STATUS_COUNT) return "unknown status";
    return names[s];
}
