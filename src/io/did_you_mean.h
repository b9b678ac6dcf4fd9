/* "Did you mean" suggestions for misspelt keys and names, by optimal string alignment distance. */
#ifndef ANCF_IO_DID_YOU_MEAN_H
#define ANCF_IO_DID_YOU_MEAN_H

/* Returns the candidate (from the NULL-terminated list) closest to word when it is close
   enough to be a likely typo (case differences are free; at most 2 edits, and at most a
   third of the longer string), or NULL. */
const char *io_did_you_mean(const char *word, const char *const *candidates);

#endif
