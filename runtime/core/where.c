/* where: the running program's folder, and the source tree of a build
 * tree (see where.h). */
#include "core/where.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The file a build tree keeps beside its programs: the source tree's path. */
#define SOURCE_TREE_FILE "gfxlab-source-tree"

bool rs_exe_dir(char *buf, size_t cap)
{
    char exe[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0)
        return false;
    exe[n] = 0;
    char *slash = strrchr(exe, '/');
    if (!slash)
        return false;
    *slash = 0;
    int k = snprintf(buf, cap, "%s", slash == exe ? "/" : exe);
    return k > 0 && (size_t)k < cap;
}

bool rs_find_under(const char *dir, const char *rel, bool want_dir, char *buf, size_t cap)
{
    char path[PATH_MAX], real[PATH_MAX];
    int k = snprintf(path, sizeof path, "%s/%s", dir, rel);
    if (k < 0 || (size_t)k >= sizeof path || !realpath(path, real))
        return false;
    struct stat st;
    if (stat(real, &st) != 0 || (want_dir ? !S_ISDIR(st.st_mode) : !S_ISREG(st.st_mode)))
        return false;
    k = snprintf(buf, cap, "%s", real);
    return k > 0 && (size_t)k < cap;
}

/* The marker beside the program, or one folder up (the test programs in
 * the build tree's subfolders). */
static FILE *open_marker(void)
{
    char dir[PATH_MAX], file[PATH_MAX + 32];
    if (!rs_exe_dir(dir, sizeof dir))
        return NULL;
    snprintf(file, sizeof file, "%s/" SOURCE_TREE_FILE, dir);
    FILE *f = fopen(file, "r");
    if (!f) {
        snprintf(file, sizeof file, "%s/../" SOURCE_TREE_FILE, dir);
        f = fopen(file, "r");
    }
    return f;
}

bool rs_source_dir(char *buf, size_t cap)
{
    char line[PATH_MAX];
    FILE *f = open_marker();
    if (!f)
        return false;
    bool ok = fgets(line, sizeof line, f) != NULL;
    fclose(f);
    if (!ok)
        return false;
    line[strcspn(line, "\n")] = 0;
    return line[0] == '/' && rs_find_under(line, ".", true, buf, cap);
}
