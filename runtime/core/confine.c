/* confine: every file the runtime reads or writes is opened here (see
 * confine.h): the lookup of reads, the sandbox's rules, atomic writes and
 * the list of files written. */
#define _GNU_SOURCE /* fopencookie, O_DIRECTORY, O_NOFOLLOW */
#include "confine.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define TMP_PREFIX ".gfxlab-tmp-"
#define MAX_PARTS 256

/* {====== Names ======} */

/* The name as messages show it: control characters escaped, long names cut. */
static void shown(const char *path, char *buf, size_t cap)
{
    size_t k = 0;
    for (const unsigned char *p = (const unsigned char *)path; *p && k + 8 < cap; p++) {
        if (*p < 0x20 || *p == 0x7f)
            k += (size_t)snprintf(buf + k, cap - k, *p == '\n' ? "\\n" : "\\x%02x", *p);
        else
            buf[k++] = (char)*p;
        if (k > 200) {
            k += (size_t)snprintf(buf + k, cap - k, "...");
            break;
        }
    }
    buf[k] = 0;
}

/* "cannot <verb> '<path>': <reason>" into ctx->err; returns RS_ERR. */
static int name_fail(RsCtx *ctx, const char *verb, const char *path, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static int name_fail(RsCtx *ctx, const char *verb, const char *path, const char *fmt, ...)
{
    char name[256], reason[200];
    shown(path, name, sizeof name);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(reason, sizeof reason, fmt, ap);
    va_end(ap);
    return rs_fail(ctx, "cannot %s '%s': %s", verb, name, reason);
}

static bool strict(const RsCtx *ctx)
{
    return ctx->files && ctx->files->strict;
}

/* A path cut into its components ("." and empty ones dropped). */
typedef struct Parts {
    char buf[4096];
    const char *p[MAX_PARTS];
    int n;
    bool absolute;
} Parts;

static int split(RsCtx *ctx, const char *path, const char *verb, Parts *ps)
{
    if (strlen(path) >= sizeof ps->buf)
        return name_fail(ctx, verb, path, "the name is too long");
    memcpy(ps->buf, path, strlen(path) + 1);
    ps->n = 0;
    ps->absolute = path[0] == '/';
    char *save = NULL;
    for (char *s = strtok_r(ps->buf, "/", &save); s; s = strtok_r(NULL, "/", &save)) {
        if (strcmp(s, ".") == 0)
            continue;
        if (ps->n == MAX_PARTS)
            return name_fail(ctx, verb, path, "the name has too many folders");
        ps->p[ps->n++] = s;
    }
    if (ps->n == 0)
        return name_fail(ctx, verb, path, "it names a folder, not a file");
    return RS_OK;
}

int rs_check_name(RsCtx *ctx, const char *path, const char *verb)
{
    if (!path[0])
        return name_fail(ctx, verb, path, "the name is empty");
    for (const unsigned char *p = (const unsigned char *)path; *p; p++)
        if (*p < 0x20 || *p == 0x7f)
            return name_fail(ctx, verb, path, "a file name cannot hold control characters "
                                              "such as a newline");
    if (!strict(ctx))
        return RS_OK;
    if (path[0] == '/')
        return name_fail(ctx, verb, path, "absolute paths are refused in the sandbox (use a "
                                          "name relative to the folder)");
    for (const char *s = path; (s = strstr(s, "..")); s += 2)
        if ((s == path || s[-1] == '/') && (s[2] == 0 || s[2] == '/'))
            return name_fail(ctx, verb, path, "'..' is refused in the sandbox (files stay "
                                              "inside their folders)");
    return RS_OK;
}

/* The relative name files are listed under: the components joined by '/'. */
static void list_name(const Parts *ps, char *buf, size_t cap)
{
    size_t k = 0;
    if (ps->absolute)
        k += (size_t)snprintf(buf, cap, "/");
    for (int i = 0; i < ps->n && k < cap; i++)
        k += (size_t)snprintf(buf + k, cap - k, "%s%s", i ? "/" : "", ps->p[i]);
}

/* {====== Folders ======} */

/* Open a folder of the policy (followed as given: the caller chose it). */
static int open_root(RsCtx *ctx, int which)
{
    const char *d = ctx->files ? ctx->files->dir[which] : "";
    if (!d)
        return -1;
    return open(d[0] ? d : ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
}

/* Why step `part` of a strict walk failed, as a reason. */
static void walk_reason(int dfd, const char *part, int err, char *buf, size_t cap)
{
    struct stat st;
    if (fstatat(dfd, part, &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode))
        snprintf(buf, cap, "'%s' is a symbolic link (the sandbox follows no links)", part);
    else if (err == ENOTDIR)
        snprintf(buf, cap, "'%s' is not a folder", part);
    else
        snprintf(buf, cap, "%s", strerror(err));
}

/* The folder holding the file of ps, from the folder root: under the
 * sandbox one component at a time with O_NOFOLLOW, else as the system
 * resolves it. A descriptor, or -1 with errno set and a reason. */
static int open_parent(RsCtx *ctx, int root, const Parts *ps, char *why, size_t cap)
{
    if (!strict(ctx)) {
        char dir[4096] = "";
        size_t k = 0;
        if (ps->absolute)
            k += (size_t)snprintf(dir, sizeof dir, "/");
        for (int i = 0; i + 1 < ps->n; i++)
            k += (size_t)snprintf(dir + k, sizeof dir - k, "%s/", ps->p[i]);
        int fd = openat(root, dir[0] ? dir : ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd < 0)
            snprintf(why, cap, "%s", strerror(errno));
        return fd;
    }
    int fd = dup(root);
    for (int i = 0; fd >= 0 && i + 1 < ps->n; i++) {
        int next = openat(fd, ps->p[i], O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (next < 0) {
            int err = errno;
            walk_reason(fd, ps->p[i], err, why, cap);
            close(fd);
            errno = err;
            return -1;
        }
        close(fd);
        fd = next;
    }
    if (fd < 0)
        snprintf(why, cap, "%s", strerror(errno));
    return fd;
}

/* {====== Reading ======} */

/* Open the file of ps in folder root for reading and check what it is.
 * A descriptor; -1 and *missing when it does not exist; -1 and a reason. */
static int open_in(RsCtx *ctx, int root, const Parts *ps, bool *missing, char *why, size_t cap)
{
    *missing = false;
    int dfd = open_parent(ctx, root, ps, why, cap);
    if (dfd < 0) {
        *missing = errno == ENOENT;
        return -1;
    }
    const char *base = ps->p[ps->n - 1];
    int flags = O_RDONLY | O_NONBLOCK | O_CLOEXEC | (strict(ctx) ? O_NOFOLLOW : 0);
    int fd = openat(dfd, base, flags);
    if (fd < 0) {
        int err = errno;
        *missing = err == ENOENT;
        walk_reason(dfd, base, err, why, cap);
        close(dfd);
        return -1;
    }
    close(dfd);
    struct stat st;
    const char *bad = NULL;
    if (fstat(fd, &st) != 0)
        bad = strerror(errno);
    else if (S_ISDIR(st.st_mode))
        bad = "it is a folder";
    else if (!S_ISREG(st.st_mode))
        bad = "not a regular file";
    else if (strict(ctx) && st.st_nlink > 1)
        bad = "the file has other names (hard links are refused in the sandbox)";
    if (bad) {
        snprintf(why, cap, "%s", bad);
        close(fd);
        return -1;
    }
    fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    return fd;
}

/* The distinct folders of the lookup, in order (by device and inode). */
static int lookup_roots(RsCtx *ctx, int fds[3], int which[3])
{
    int n = 0;
    struct stat seen[3];
    for (int d = 0; d < 3; d++) {
        int fd = open_root(ctx, d);
        struct stat st;
        if (fd < 0 || fstat(fd, &st) != 0) {
            if (fd >= 0)
                close(fd);
            continue;
        }
        bool dup_root = false;
        for (int k = 0; k < n; k++)
            dup_root |= seen[k].st_dev == st.st_dev && seen[k].st_ino == st.st_ino;
        if (dup_root) {
            close(fd);
            continue;
        }
        seen[n] = st;
        which[n] = d;
        fds[n++] = fd;
    }
    return n;
}

/* "the output folder, the script's folder and the sample images". */
static void looked_in(const int *which, int n, char *buf, size_t cap)
{
    static const char *const names[3] = {"the output folder", "the script's folder",
                                         "the sample images"};
    size_t k = 0;
    buf[0] = 0;
    for (int i = 0; i < n && k < cap; i++) {
        const char *sep = i == 0 ? "" : i == n - 1 ? " and " : ", ";
        k += (size_t)snprintf(buf + k, cap - k, "%s%s", sep, names[which[i]]);
    }
}

int rs_open_read(RsCtx *ctx, const char *path, const char *verb, int *which)
{
    Parts ps;
    char why[300];
    bool missing;
    if (which)
        *which = -1;
    if (rs_check_name(ctx, path, verb) != RS_OK || split(ctx, path, verb, &ps) != RS_OK)
        return -1;
    if (!ctx->files || ps.absolute) {
        int fd = open_in(ctx, AT_FDCWD, &ps, &missing, why, sizeof why);
        if (fd < 0)
            name_fail(ctx, verb, path, "%s", why);
        return fd;
    }
    int fds[3], dirs[3], n = lookup_roots(ctx, fds, dirs), fd = -1, i;
    for (i = 0; i < n; i++) {
        fd = open_in(ctx, fds[i], &ps, &missing, why, sizeof why);
        if (fd >= 0 || !missing)
            break;
    }
    for (int k = 0; k < n; k++)
        close(fds[k]);
    if (fd >= 0 && which)
        *which = dirs[i];
    if (fd >= 0)
        return fd;
    if (i < n)
        return name_fail(ctx, verb, path, "%s", why), -1;
    char where[1000];
    looked_in(dirs, n, where, sizeof where);
    return name_fail(ctx, verb, path, "No such file (looked in %s)", where), -1;
}

FILE *rs_fopen_read(RsCtx *ctx, const char *path, const char *verb)
{
    int fd = rs_open_read(ctx, path, verb, NULL);
    if (fd < 0)
        return NULL;
    FILE *f = fdopen(fd, "rb");
    if (!f) {
        name_fail(ctx, verb, path, "%s", strerror(errno));
        close(fd);
    }
    return f;
}

/* "256 MiB" when whole, else "N bytes". */
static void size_text(char *buf, size_t n, size_t bytes)
{
    if (bytes >= ((size_t)1 << 20) && bytes % ((size_t)1 << 20) == 0)
        snprintf(buf, n, "%zu MiB", bytes >> 20);
    else
        snprintf(buf, n, "%zu bytes", bytes);
}

unsigned char *rs_read_file(RsCtx *ctx, const char *path, size_t max, const char *verb,
                            size_t *n)
{
    int fd = rs_open_read(ctx, path, verb, NULL);
    if (fd < 0)
        return NULL;
    struct stat st;
    unsigned char *buf = NULL;
    if (fstat(fd, &st) != 0) {
        name_fail(ctx, verb, path, "%s", strerror(errno));
    } else if ((uintmax_t)st.st_size > max) {
        char t[40];
        size_text(t, sizeof t, max);
        name_fail(ctx, verb, path, "file is %jd bytes, larger than the limit of %s",
                  (intmax_t)st.st_size, t);
    } else if ((buf = rs_malloc(ctx, (size_t)st.st_size + 1))) {
        size_t size = (size_t)st.st_size, got = 0;
        while (got < size) {
            ssize_t r = read(fd, buf + got, size - got);
            if (r <= 0)
                break;
            got += (size_t)r;
        }
        if (got != size) {
            name_fail(ctx, verb, path, "%s", got < size ? "the file changed while being read"
                                                        : strerror(errno));
            rs_free(ctx, buf);
            buf = NULL;
        } else {
            buf[size] = 0;
            *n = size;
        }
    }
    close(fd);
    return buf;
}

/* {====== The list of files written ======} */

static int find_output(const RsFiles *f, const char *name)
{
    for (int i = 0; f && i < f->nout; i++)
        if (strcmp(f->out[i].path, name) == 0)
            return i;
    return -1;
}

/* List name with its size (replacing an earlier write of the same name). */
static void note_output(RsCtx *ctx, RsFiles *f, const char *name, uint64_t bytes)
{
    int i = find_output(f, name);
    if (i < 0) {
        size_t cap = (size_t)f->cap_out;
        char *copy = rs_strdup(ctx, name);
        if (!copy || rs_grow(ctx, (void **)&f->out, &cap, (size_t)f->nout + 1,
                             sizeof *f->out) != RS_OK) {
            rs_free(ctx, copy);
            return; /* the file is written; only the list misses it */
        }
        f->cap_out = (int)cap;
        i = f->nout++;
        f->out[i] = (RsOutput){copy, 0, false};
    }
    f->bytes = f->bytes - f->out[i].bytes + bytes;
    f->out[i].bytes = bytes;
    f->out[i].implicit = f->implicit;
    if (f->on_output)
        f->on_output(f->on_output_ud, &f->out[i], false);
}

static void drop_output(RsCtx *ctx, RsFiles *f, const char *name)
{
    int i = find_output(f, name);
    if (i < 0)
        return;
    if (f->on_output)
        f->on_output(f->on_output_ud, &f->out[i], true);
    f->bytes -= f->out[i].bytes;
    rs_free(ctx, f->out[i].path);
    memmove(f->out + i, f->out + i + 1, sizeof *f->out * (size_t)(f->nout - i - 1));
    f->nout--;
}

/* {====== Atomic writes ======} */

/* The state of one write; *tmp handed to the caller points at name. */
typedef struct RsAtomic {
    RsCtx *ctx;
    int dfd;              /* the target's folder */
    int fd;               /* the temporary file, -1 when discarding */
    uint64_t pos, size;   /* stream position and size written */
    uint64_t others;      /* bytes of the other files listed (for the size limit) */
    char list[4096];      /* the name the file is listed under */
    char base[256];       /* the target's name in its folder */
    char name[64];        /* the temporary file's name in that folder */
} RsAtomic;

static RsAtomic *atomic_of(char *tmp)
{
    return (RsAtomic *)(void *)(tmp - offsetof(RsAtomic, name));
}

static bool over_bytes(const RsAtomic *a, uint64_t size)
{
    const RsFiles *f = a->ctx->files;
    return f && f->max_bytes && a->others + size > f->max_bytes;
}

static int bytes_limit(RsCtx *ctx)
{
    double mib = (double)ctx->files->max_bytes / (1 << 20);
    return rs_stop(ctx, RS_LIMIT_BYTES, "output size limit of %g MiB reached", mib);
}

/* The stream's write: counts the bytes as work, keeps to the size limit. */
static ssize_t aw_write(void *cookie, const char *buf, size_t n)
{
    RsAtomic *a = cookie;
    if (over_bytes(a, a->pos + n > a->size ? a->pos + n : a->size)) {
        bytes_limit(a->ctx);
        errno = EFBIG;
        return -1;
    }
    if (rs_tick(a->ctx, n) != RS_OK) {
        errno = ECANCELED;
        return -1;
    }
    size_t done = 0;
    while (a->fd >= 0 && done < n) {
        ssize_t w = pwrite(a->fd, buf + done, n - done, (off_t)(a->pos + done));
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            return done ? (ssize_t)done : -1;
        done += (size_t)w;
    }
    a->pos += n;
    if (a->pos > a->size)
        a->size = a->pos;
    return (ssize_t)n;
}

static int aw_seek(void *cookie, off64_t *off, int whence)
{
    RsAtomic *a = cookie;
    int64_t base = whence == SEEK_SET ? 0 : whence == SEEK_CUR ? (int64_t)a->pos
                                                               : (int64_t)a->size;
    if (base + *off < 0) {
        errno = EINVAL;
        return -1;
    }
    a->pos = (uint64_t)(base + *off);
    *off = (off64_t)a->pos;
    return 0;
}

static int aw_close(void *cookie)
{
    (void)cookie; /* the descriptors are closed by rs_atomic_close */
    return 0;
}

/* Is the temporary file `name` in folder dfd left by a process that is
 * gone? Its writer holds a lock on it while it lives; a file just made may
 * not be locked yet, so only files older than two seconds count. */
static bool stale(int dfd, const char *name)
{
    struct stat st;
    if (fstatat(dfd, name, &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode) ||
        time(NULL) - st.st_mtime < 2)
        return false;
    int fd = openat(dfd, name, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return false;
    bool free_lock = flock(fd, LOCK_EX | LOCK_NB) == 0;
    close(fd);
    return free_lock;
}

/* Remove the stale temporary files of folder dfd, once per folder. */
static void clean_folder(RsCtx *ctx, int dfd)
{
    struct stat st;
    RsFiles *f = ctx->files;
    if (fstat(dfd, &st) != 0)
        return;
    for (int i = 0; f && i < f->ncleaned; i++)
        if (f->cleaned[i][0] == st.st_dev && f->cleaned[i][1] == st.st_ino)
            return;
    if (f && f->ncleaned < 16) {
        f->cleaned[f->ncleaned][0] = st.st_dev;
        f->cleaned[f->ncleaned++][1] = st.st_ino;
    }
    int fd = dup(dfd);
    DIR *d = fd >= 0 ? fdopendir(fd) : NULL;
    if (!d) {
        if (fd >= 0)
            close(fd);
        return;
    }
    rewinddir(d);
    for (struct dirent *e; (e = readdir(d));)
        if (strncmp(e->d_name, TMP_PREFIX, strlen(TMP_PREFIX)) == 0 && stale(dfd, e->d_name))
            unlinkat(dfd, e->d_name, 0);
    closedir(d);
}

/* Create a fresh temporary file in dfd, locked while it is written. */
static int make_temp(RsAtomic *a)
{
    static const char digits[] = "0123456789abcdefghijklmnopqrstuvwxyz";
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    uint64_t x = (uint64_t)ts.tv_nsec ^ ((uint64_t)getpid() << 32) ^ (uint64_t)(uintptr_t)a;
    for (int tries = 0; tries < 100; tries++) {
        char r[9];
        for (int i = 0; i < 8; i++, x = x * 6364136223846793005ull + 1442695040888963407ull)
            r[i] = digits[(x >> 33) % 36];
        r[8] = 0;
        snprintf(a->name, sizeof a->name, TMP_PREFIX "%ld-%s", (long)getpid(), r);
        int fd = openat(a->dfd, a->name, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
                        0666);
        if (fd >= 0) {
            (void)flock(fd, LOCK_EX | LOCK_NB);
            return fd;
        }
        if (errno != EEXIST)
            return -1;
    }
    return -1;
}

/* Resolve the target of a write: its folder (a->dfd) and name. */
static int write_target(RsCtx *ctx, const char *path, RsAtomic *a)
{
    Parts ps;
    char why[300];
    if (rs_check_name(ctx, path, "write") != RS_OK || split(ctx, path, "write", &ps) != RS_OK)
        return RS_ERR;
    if (strlen(ps.p[ps.n - 1]) >= sizeof a->base)
        return name_fail(ctx, "write", path, "the name is too long");
    snprintf(a->base, sizeof a->base, "%s", ps.p[ps.n - 1]);
    list_name(&ps, a->list, sizeof a->list);
    int root = ps.absolute ? AT_FDCWD : open_root(ctx, RS_DIR_OUT);
    if (root == -1)
        return name_fail(ctx, "write", path, "the output folder: %s", strerror(errno));
    a->dfd = open_parent(ctx, root, &ps, why, sizeof why);
    if (root >= 0)
        close(root);
    if (a->dfd < 0)
        return name_fail(ctx, "write", path, "%s", why);
    struct stat st;
    if (fstatat(a->dfd, a->base, &st, AT_SYMLINK_NOFOLLOW) == 0) {
        if (S_ISLNK(st.st_mode) && strict(ctx))
            return name_fail(ctx, "write", path, "'%s' is a symbolic link (the sandbox follows "
                                                 "no links)", a->base);
        if (S_ISDIR(st.st_mode))
            return name_fail(ctx, "write", path, "it is a folder");
    }
    return RS_OK;
}

static void atomic_free(RsAtomic *a)
{
    RsCtx *ctx = a->ctx;
    if (a->fd >= 0)
        close(a->fd);
    if (a->dfd >= 0)
        close(a->dfd);
    rs_free(ctx, a);
}

/* The file-count limit: a new name past max_files stops the run. */
static int check_count(RsCtx *ctx, RsAtomic *a)
{
    RsFiles *f = ctx->files;
    if (!f)
        return RS_OK;
    int i = find_output(f, a->list);
    a->others = f->bytes - (i >= 0 ? f->out[i].bytes : 0);
    if (i < 0 && f->max_files && f->nout >= f->max_files)
        return rs_stop(ctx, RS_LIMIT_FILES, "output file limit of %ld files reached",
                       f->max_files);
    return RS_OK;
}

FILE *rs_atomic_open(RsCtx *ctx, const char *path, char **tmp)
{
    if (ctx->stopped)
        return NULL;
    RsAtomic *a = rs_calloc(ctx, 1, sizeof *a);
    if (!a)
        return NULL;
    a->ctx = ctx;
    a->fd = a->dfd = -1;
    bool discard = ctx->files && ctx->files->discard;
    if (write_target(ctx, path, a) != RS_OK || check_count(ctx, a) != RS_OK) {
        atomic_free(a);
        return NULL;
    }
    if (!discard) {
        clean_folder(ctx, a->dfd);
        a->fd = make_temp(a);
        if (a->fd < 0) {
            name_fail(ctx, "write", path, "%s", strerror(errno));
            atomic_free(a);
            return NULL;
        }
    }
    cookie_io_functions_t io = {NULL, aw_write, aw_seek, aw_close};
    FILE *f = fopencookie(a, "wb", io);
    if (!f) {
        name_fail(ctx, "write", path, "%s", strerror(errno));
        if (a->fd >= 0)
            unlinkat(a->dfd, a->name, 0);
        atomic_free(a);
        return NULL;
    }
    *tmp = a->name;
    return f;
}

/* Has a limit of the run been reached (checked now)? */
static bool limit_reached(RsCtx *ctx)
{
    if (ctx->stopped)
        return true;
    bool limited = ctx->max_steps || ctx->max_wall > 0 || ctx->max_cpu > 0;
    return limited && rs_check(ctx) != RS_OK;
}

int rs_atomic_close(RsCtx *ctx, FILE *f, char *tmp, const char *path, bool ok)
{
    RsAtomic *a = atomic_of(tmp);
    int rc = RS_OK;
    if ((fflush(f) != 0 || ferror(f)) && ok) {
        rc = ctx->stopped ? RS_STOP : name_fail(ctx, "write", path, "%s", strerror(errno));
        ok = false;
    }
    fclose(f);
    if (ok && limit_reached(ctx)) {
        rc = RS_STOP;
        ok = false;
    }
    if (ok && over_bytes(a, a->size)) {
        rc = bytes_limit(ctx);
        ok = false;
    }
    if (ok && a->fd >= 0 && renameat(a->dfd, a->name, a->dfd, a->base) != 0) {
        rc = name_fail(ctx, "write", path, "%s", strerror(errno));
        ok = false;
    }
    if (!ok && a->fd >= 0)
        unlinkat(a->dfd, a->name, 0);
    if (ok && a->fd >= 0 && ctx->files)
        note_output(ctx, ctx->files, a->list, a->size);
    atomic_free(a);
    return ok ? RS_OK : (rc == RS_OK ? RS_ERR : rc);
}

int rs_remove_output(RsCtx *ctx, const char *path)
{
    RsAtomic a = {.ctx = ctx, .fd = -1, .dfd = -1};
    if (write_target(ctx, path, &a) != RS_OK) {
        if (a.dfd >= 0)
            close(a.dfd);
        return RS_ERR;
    }
    int rc = RS_OK;
    if (!(ctx->files && ctx->files->discard) && unlinkat(a.dfd, a.base, 0) != 0 &&
        errno != ENOENT)
        rc = name_fail(ctx, "remove", path, "%s", strerror(errno));
    close(a.dfd);
    if (ctx->files)
        drop_output(ctx, ctx->files, a.list);
    return rc;
}

int rs_make_dirs(RsCtx *ctx, const char *path)
{
    Parts ps;
    if (rs_check_name(ctx, path, "create folder") != RS_OK ||
        split(ctx, path, "create folder", &ps) != RS_OK)
        return RS_ERR;
    int fd = ps.absolute ? open("/", O_RDONLY | O_DIRECTORY | O_CLOEXEC) : open_root(ctx, 0);
    for (int i = 0; fd >= 0 && i < ps.n; i++) {
        if (ctx->files && ctx->files->discard)
            break;
        int flags = O_RDONLY | O_DIRECTORY | O_CLOEXEC | (strict(ctx) ? O_NOFOLLOW : 0);
        int next = openat(fd, ps.p[i], flags);
        if (next < 0 && errno == ENOENT && mkdirat(fd, ps.p[i], 0777) == 0)
            next = openat(fd, ps.p[i], flags);
        if (next < 0) {
            char why[300];
            walk_reason(fd, ps.p[i], errno, why, sizeof why);
            close(fd);
            return name_fail(ctx, "create folder", path, "%s", why);
        }
        close(fd);
        fd = next;
    }
    if (fd < 0)
        return name_fail(ctx, "create folder", path, "%s", strerror(errno));
    close(fd);
    return RS_OK;
}

/* {====== The policy ======} */

RsFiles *rs_files_new(RsCtx *ctx, const char *out_dir, const char *script_dir,
                      const char *samples_dir, bool strict_rules)
{
    RsFiles *f = rs_calloc(ctx, 1, sizeof *f);
    if (!f)
        return NULL;
    f->strict = strict_rules;
    const char *dirs[3] = {out_dir ? out_dir : "", script_dir, samples_dir};
    for (int i = 0; i < 3; i++)
        if (dirs[i] && !(f->dir[i] = rs_strdup(ctx, dirs[i]))) {
            rs_files_free(ctx, f);
            return NULL;
        }
    return f;
}

void rs_files_free(RsCtx *ctx, RsFiles *f)
{
    if (!f)
        return;
    for (int i = 0; i < 3; i++)
        rs_free(ctx, f->dir[i]);
    for (int i = 0; i < f->nout; i++)
        rs_free(ctx, f->out[i].path);
    rs_free(ctx, f->out);
    rs_free(ctx, f);
}
