/* Log callback through which the numerical layers report; only src/app prints. */
#ifndef ANCF_LOG_H
#define ANCF_LOG_H

typedef enum { ANCF_LOG_DEBUG, ANCF_LOG_INFO, ANCF_LOG_WARN, ANCF_LOG_ERROR } ancf_log_level;

typedef void (*ancf_log_fn)(ancf_log_level level, const char *message, void *user);

/* Installs the process-wide log sink (NULL silences logging). */
void ancf_set_log(ancf_log_fn fn, void *user);

/* Formats a message and passes it to the installed sink, if any. */
void ancf_log(ancf_log_level level, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
