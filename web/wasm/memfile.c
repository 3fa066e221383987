/* memfile: the module's tmpfile(), a temporary file in the module's own
 * memory.
 *
 * A run's temporary files (the recorded frames of an animation, the GIF
 * encoder's spilled frames and its palette needs) hold every frame's
 * pixels: tens of megabytes for a long animation, written and read back in
 * rows. Emscripten's tmpfile() puts them in its in-memory file system,
 * which lives in JavaScript: every row written or read crosses from the
 * module into JavaScript, and the file's JavaScript array is copied to a
 * larger one (growing by 1/8) again and again as it grows. Here a temporary
 * file is a growable buffer in the module's memory behind a stdio stream
 * (fopencookie), so reading and writing it is a copy inside the module.
 *
 * The stream behaves as tmpfile()'s: read and write ("w+"), seekable,
 * nothing left behind when it is closed. A write the memory cannot take
 * fails as a write to a full disk would (fwrite returns short, errno
 * ENOSPC), so the callers' "cannot write the temporary file" errors stay.
 * Only the WebAssembly module links this file (web/CMakeLists.txt): it
 * takes the place of the C library's tmpfile(). */
#define _GNU_SOURCE
#include <errno.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* One temporary file: size bytes of data in a buffer of cap bytes. */
typedef struct MemFile {
    unsigned char *data;
    size_t size;   /* bytes written (the file's length) */
    size_t cap;    /* bytes allocated */
    size_t pos;    /* the stream's position */
} MemFile;

/* Make room for need bytes (doubling, so a growing file is copied a few
 * times in all); false when the memory cannot take it. */
static bool mem_reserve(MemFile *m, size_t need)
{
    if (need <= m->cap)
        return true;
    size_t cap = m->cap ? m->cap : 64 * 1024;
    while (cap < need) {
        if (cap > SIZE_MAX / 2)
            return false;
        cap *= 2;
    }
    unsigned char *d = realloc(m->data, cap);
    if (!d)
        return false;
    m->data = d;
    m->cap = cap;
    return true;
}

static ssize_t mem_read(void *cookie, char *buf, size_t n)
{
    MemFile *m = cookie;
    size_t left = m->pos < m->size ? m->size - m->pos : 0;
    if (n > left)
        n = left;
    memcpy(buf, m->data + m->pos, n);
    m->pos += n;
    return (ssize_t)n;
}

static ssize_t mem_write(void *cookie, const char *buf, size_t n)
{
    MemFile *m = cookie;
    if (n > SIZE_MAX - m->pos || !mem_reserve(m, m->pos + n)) {
        errno = ENOSPC;
        return -1;
    }
    if (m->pos > m->size) /* a seek past the end: the gap reads as zeros */
        memset(m->data + m->size, 0, m->pos - m->size);
    memcpy(m->data + m->pos, buf, n);
    m->pos += n;
    if (m->pos > m->size)
        m->size = m->pos;
    return (ssize_t)n;
}

static int mem_seek(void *cookie, off_t *off, int whence)
{
    MemFile *m = cookie;
    off_t base = whence == SEEK_SET ? 0 : whence == SEEK_CUR ? (off_t)m->pos
               : whence == SEEK_END ? (off_t)m->size : -1;
    if (base < 0 || (*off < 0 && -*off > base)) {
        errno = EINVAL;
        return -1;
    }
    m->pos = (size_t)(base + *off);
    *off = (off_t)m->pos;
    return 0;
}

static int mem_close(void *cookie)
{
    MemFile *m = cookie;
    free(m->data);
    free(m);
    return 0;
}

FILE *tmpfile(void)
{
    MemFile *m = calloc(1, sizeof *m);
    if (!m) {
        errno = ENOMEM;
        return NULL;
    }
    cookie_io_functions_t io = {mem_read, mem_write, mem_seek, mem_close};
    FILE *f = fopencookie(m, "w+", io);
    if (!f)
        free(m);
    return f;
}
