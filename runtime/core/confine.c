/* confine: opening files for the runtime (atomic writes). */
#include "confine.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* {====== Atomic files ======} */

FILE *rs_atomic_open(RsCtx *ctx, const char *path, char **tmp)
{
    size_t n = strlen(path) + 16;
    char *name = rs_malloc(ctx, n);
    if (!name)
        return NULL;
    snprintf(name, n, "%s.tmpXXXXXX", path);
    int fd = mkstemp(name);
    if (fd < 0) {
        rs_fail(ctx, "cannot write '%s': %s", path, strerror(errno));
        rs_free(ctx, name);
        return NULL;
    }
    /* mkstemp makes the file 0600; give it the permissions open() would */
    mode_t mask = umask(0);
    umask(mask);
    (void)fchmod(fd, 0666 & ~mask);
    FILE *f = fdopen(fd, "wb");
    if (!f) {
        rs_fail(ctx, "cannot write '%s': %s", path, strerror(errno));
        close(fd);
        unlink(name);
        rs_free(ctx, name);
        return NULL;
    }
    *tmp = name;
    return f;
}

int rs_atomic_close(RsCtx *ctx, FILE *f, char *tmp, const char *path, bool ok)
{
    int rc = RS_OK;
    if (fflush(f) != 0 || ferror(f)) {
        if (ok)
            rc = rs_fail(ctx, "cannot write '%s': %s", path, strerror(errno));
        ok = false;
    }
    if (fclose(f) != 0 && ok) {
        rc = rs_fail(ctx, "cannot write '%s': %s", path, strerror(errno));
        ok = false;
    }
    if (ok && rename(tmp, path) != 0) {
        rc = rs_fail(ctx, "cannot write '%s': %s", path, strerror(errno));
        ok = false;
    }
    if (!ok)
        unlink(tmp);
    rs_free(ctx, tmp);
    return ok ? RS_OK : (rc == RS_OK ? RS_ERR : rc);
}
