/* Atomic file output: temporary file (mkstemp) in the target's directory, fsync, rename. */
#include "atomic_file.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int app_write_atomic(const char *path, app_file_writer writer, const void *user, char *err, size_t errlen)
{
    char tmp[4200];
    const char *slash = strrchr(path, '/');
    const int dirlen = slash ? (int)(slash - path + 1) : 0;
    if (!path[0] || (slash && !slash[1])) {
        snprintf(err, errlen, "'%s' is not a file name", path);
        return 0;
    }
    if (snprintf(tmp, sizeof tmp, "%.*s.%s.tmp-XXXXXX", dirlen, path, slash ? slash + 1 : path) >= (int)sizeof tmp) {
        snprintf(err, errlen, "%s: file name too long", path);
        return 0;
    }
    const int fd = mkstemp(tmp);
    if (fd < 0) {
        snprintf(err, errlen, "cannot write %s: %s", path, strerror(errno));
        return 0;
    }
    const mode_t mask = umask(0);
    umask(mask);
    (void)fchmod(fd, 0666 & ~mask);
    FILE *f = fdopen(fd, "w");
    if (!f) {
        snprintf(err, errlen, "cannot write %s: %s", path, strerror(errno));
        close(fd);
        unlink(tmp);
        return 0;
    }
    int ok = writer(f, user) && fflush(f) == 0 && fsync(fileno(f)) == 0;
    int e = errno;
    if (fclose(f) != 0 && ok) {
        ok = 0;
        e = errno;
    }
    if (ok && rename(tmp, path) != 0) {
        ok = 0;
        e = errno;
    }
    if (!ok) {
        snprintf(err, errlen, "cannot write %s: %s", path, strerror(e ? e : EIO));
        unlink(tmp);
    }
    return ok;
}
