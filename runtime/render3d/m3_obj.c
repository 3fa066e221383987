/* m3_obj: a Wavefront OBJ reader (geometry only: v, vn, f; see m3.h). */
#include "m3_int.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define OBJ_MAX_FILE ((size_t)256 << 20)

typedef struct ObjParser {
    RsCtx *ctx;
    long max_faces, max_verts; /* limits */
    bool triangulate;          /* fan-triangulate faces */
    int line;                  /* current line number, from 1 */
    M3Vec3 *v;                 /* positions */
    size_t nv, capv;
    M3Vec3 *vn;                /* normals */
    size_t nvn, capvn;
    int *cv, *cn;              /* per corner: vertex index, normal index or -1 */
    size_t nc, capc, capcn;
    int *fcount;               /* corners per face as written */
    int *fline;                /* line number of each face */
    size_t nf, capf, capfl;
    long long out_faces;       /* faces the mesh will have */
    bool any_vn;               /* some corner names a normal */
} ObjParser;


static int perr(ObjParser *P, const char *what, const char *arg)
{
    if (arg)
        return rs_fail(P->ctx, "malformed OBJ: line %d: %s '%.40s'", P->line, what, arg);
    return rs_fail(P->ctx, "malformed OBJ: line %d: %s", P->line, what);
}

/* Split s in place at blanks into at most max tokens; returns the count
 * (max + 1 if there were more). */
static int tokenize(char *s, char **tok, int max)
{
    int n = 0;
    for (;;) {
        while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\f' || *s == '\v')
            s++;
        if (!*s)
            return n;
        if (n == max)
            return max + 1;
        tok[n++] = s;
        while (*s && *s != ' ' && *s != '\t' && *s != '\r' && *s != '\f' && *s != '\v')
            s++;
        if (*s)
            *s++ = '\0';
    }
}

static int parse_num(ObjParser *P, const char *t, double *out)
{
    char *end;
    errno = 0;
    double d = strtod(t, &end);
    if (end == t || *end)
        return perr(P, "bad number", t);
    if (!isfinite(d))
        return perr(P, "vertex coordinate is not finite", NULL);
    *out = d;
    return RS_OK;
}

/* v x y z [w] (extra numbers such as vertex colours are ignored) and vn. */
static int parse_vec(ObjParser *P, char **tok, int n, bool normal)
{
    if (n < 4 || n > 8)
        return perr(P, normal ? "expected 3 numbers after 'vn'"
                              : "expected 3 coordinates after 'v'", NULL);
    double c[3];
    for (int i = 0; i < 3; i++)
        if (parse_num(P, tok[1 + i], &c[i]) != RS_OK)
            return RS_ERR;
    for (int i = 4; i < n; i++) {
        double ignored;
        if (parse_num(P, tok[i], &ignored) != RS_OK)
            return RS_ERR;
    }
    if (normal) {
        if (rs_grow(P->ctx, (void **)&P->vn, &P->capvn, P->nvn + 1, sizeof *P->vn) != RS_OK)
            return RS_ERR;
        P->vn[P->nvn++] = m3_vec3(c[0], c[1], c[2]);
        return RS_OK;
    }
    if ((long)P->nv >= P->max_verts)
        return rs_fail(P->ctx, "malformed OBJ: line %d: more than %ld vertices", P->line,
                       P->max_verts);
    if (rs_grow(P->ctx, (void **)&P->v, &P->capv, P->nv + 1, sizeof *P->v) != RS_OK)
        return RS_ERR;
    P->v[P->nv++] = m3_vec3(c[0], c[1], c[2]);
    return RS_OK;
}

static int out_of_range(RsCtx *ctx, int line, const char *kind, long long k, size_t count)
{
    return rs_fail(ctx, "malformed OBJ: line %d: %s index %lld out of range (%zu %s)", line, kind,
                   k, count, kind[0] == 'f' ? "vertices" : "normals");
}

/* One index of a corner: 1-based (it may name a vertex defined further on:
 * checked when the file is read), or negative relative to the count so far.
 * Writes the 0-based index. */
static int resolve(ObjParser *P, long k, size_t count, const char *kind, int *out)
{
    if (k == 0)
        return rs_fail(P->ctx, "malformed OBJ: line %d: %s index 0 is invalid (indices start at 1)",
                       P->line, kind);
    long long i = k > 0 ? (long long)k - 1 : (long long)count + k;
    if (i < 0 || i >= INT32_MAX)
        return out_of_range(P->ctx, P->line, kind, k, count);
    *out = (int)i;
    return RS_OK;
}

/* Read an optional integer at *s; *has says whether there was one. */
static int read_int(const char **s, long *out, bool *has)
{
    const char *p = *s;
    *has = false;
    if (*p == '/' || *p == '\0')
        return RS_OK;
    char *end;
    errno = 0;
    long k = strtol(p, &end, 10);
    if (end == p || errno == ERANGE || (*end && *end != '/'))
        return RS_ERR;
    *out = k;
    *has = true;
    *s = end;
    return RS_OK;
}

/* A corner "v", "v/vt", "v//vn" or "v/vt/vn". */
static int parse_corner(ObjParser *P, const char *t, int *vi, int *ni)
{
    const char *s = t;
    long k[3] = {0, 0, 0};
    bool has[3] = {false, false, false};
    for (int part = 0; part < 3; part++) {
        if (read_int(&s, &k[part], &has[part]) != RS_OK || (part == 0 && !has[0]))
            return perr(P, "bad face corner", t);
        if (*s == '\0')
            break;
        if (*s != '/' || part == 2)
            return perr(P, "bad face corner", t);
        s++;
    }
    *ni = -1;
    if (resolve(P, k[0], P->nv, "face", vi) != RS_OK)
        return RS_ERR;
    if (has[2] && resolve(P, k[2], P->nvn, "normal", ni) != RS_OK)
        return RS_ERR;
    return RS_OK;
}

static int parse_face(ObjParser *P, char **tok, int n)
{
    int corners = n - 1;
    if (corners < 3)
        return rs_fail(P->ctx, "malformed OBJ: line %d: face has %d vertices (at least 3 needed)",
                       P->line, corners);
    long long add = P->triangulate ? corners - 2 : 1;
    if (P->out_faces + add > P->max_faces)
        return rs_fail(P->ctx, "malformed OBJ: line %d: more than %ld faces", P->line,
                       P->max_faces);
    if (rs_grow(P->ctx, (void **)&P->cv, &P->capc, P->nc + (size_t)corners, sizeof *P->cv) != RS_OK)
        return RS_ERR;
    if (rs_grow(P->ctx, (void **)&P->cn, &P->capcn, P->nc + (size_t)corners, sizeof *P->cn) != RS_OK ||
        rs_grow(P->ctx, (void **)&P->fcount, &P->capf, P->nf + 1, sizeof *P->fcount) != RS_OK ||
        rs_grow(P->ctx, (void **)&P->fline, &P->capfl, P->nf + 1, sizeof *P->fline) != RS_OK)
        return RS_ERR;
    for (int i = 0; i < corners; i++) {
        if (parse_corner(P, tok[1 + i], &P->cv[P->nc + i], &P->cn[P->nc + i]) != RS_OK)
            return RS_ERR;
        if (P->cn[P->nc + i] >= 0)
            P->any_vn = true;
    }
    P->nc += (size_t)corners;
    P->fline[P->nf] = P->line;
    P->fcount[P->nf++] = corners;
    P->out_faces += add;
    return RS_OK;
}

/* One line, NUL-terminated and writable. */
static int parse_line(ObjParser *P, char *s)
{
    char *hash = strchr(s, '#');
    if (hash)
        *hash = '\0';
    enum { MAXTOK = 4096 };
    char *tok[MAXTOK];
    int n = tokenize(s, tok, MAXTOK);
    if (n == 0)
        return RS_OK;
    if (n > MAXTOK)
        return perr(P, "line has too many items", NULL);
    if (strcmp(tok[0], "v") == 0)
        return parse_vec(P, tok, n, false);
    if (strcmp(tok[0], "vn") == 0)
        return parse_vec(P, tok, n, true);
    if (strcmp(tok[0], "f") == 0)
        return parse_face(P, tok, n);
    return RS_OK; /* vt, o, g, s, usemtl, mtllib, l, p and the rest carry no geometry we use */
}

/* Every corner names an existing vertex (and normal). */
static int check_refs(ObjParser *P)
{
    size_t c = 0;
    for (size_t f = 0; f < P->nf; f++)
        for (int i = 0; i < P->fcount[f]; i++, c++) {
            if ((size_t)P->cv[c] >= P->nv)
                return out_of_range(P->ctx, P->fline[f], "face", (long long)P->cv[c] + 1, P->nv);
            if (P->cn[c] >= 0 && (size_t)P->cn[c] >= P->nvn)
                return out_of_range(P->ctx, P->fline[f], "normal", (long long)P->cn[c] + 1, P->nvn);
        }
    return RS_OK;
}

/* Build the mesh from the parsed lists. */
static M3Mesh *obj_build(ObjParser *P)
{
    if (check_refs(P) != RS_OK)
        return NULL;
    size_t ni = 0;
    for (size_t f = 0; f < P->nf; f++)
        ni += P->triangulate ? (size_t)(P->fcount[f] - 2) * 3 : (size_t)P->fcount[f];
    M3Mesh *m = m3_mesh_alloc(P->ctx, (int)P->nv, (int)P->out_faces, ni);
    if (!m)
        return NULL;
    if (P->any_vn && !(m->cn = rs_calloc(P->ctx, ni, sizeof *m->cn))) {
        m3_mesh_free(P->ctx, m);
        return NULL;
    }
    memcpy(m->v, P->v, P->nv * sizeof *m->v);
    int face = 0;
    size_t at = 0, c0 = 0;
    for (size_t f = 0; f < P->nf; c0 += (size_t)P->fcount[f], f++) {
        if (rs_tick(P->ctx, (uint64_t)P->fcount[f]) != RS_OK) {
            m3_mesh_free(P->ctx, m);
            return NULL;
        }
        int n = P->fcount[f], tris = P->triangulate ? n - 2 : 1;
        for (int t = 0; t < tris; t++) {
            int k = P->triangulate ? 3 : n;
            for (int i = 0; i < k; i++) {
                size_t c = c0 + (size_t)(P->triangulate ? (i == 0 ? 0 : t + i) : i);
                m->fidx[at] = P->cv[c];
                if (m->cn) /* a missing vn is filled in below */
                    m->cn[at] = P->cn[c] >= 0 ? m3_normalize(P->vn[P->cn[c]]) : m3_vec3(NAN, 0, 0);
                at++;
            }
            m->fstart[++face] = (int)at;
        }
    }
    m3_mesh_finish(m);
    for (size_t i = 0; m->cn && i < ni; i++)
        if (isnan(m->cn[i].x))
            m->cn[i] = m->vn[m->fidx[i]];
    return m;
}

static void parser_free(ObjParser *P)
{
    rs_free(P->ctx, P->v);
    rs_free(P->ctx, P->vn);
    rs_free(P->ctx, P->cv);
    rs_free(P->ctx, P->cn);
    rs_free(P->ctx, P->fcount);
    rs_free(P->ctx, P->fline);
}

/* Run parse_line over every line of text; buf is scratch of size len+1.
 * RS_OK, RS_ERR, or RS_STOP when the tick hook asks to stop. */
static int parse_all(ObjParser *P, const char *text, size_t len, char *buf)
{
    size_t i = 0;
    while (i < len) {
        size_t j = i;
        while (j < len && text[j] != '\n')
            j++;
        P->line++;
        if (rs_tick(P->ctx, (uint64_t)(j - i) + 1) != RS_OK) /* bytes read as work */
            return RS_STOP;
        if (memchr(text + i, '\0', j - i))
            return perr(P, "NUL byte in text", NULL);
        memcpy(buf, text + i, j - i);
        buf[j - i] = '\0';
        if (parse_line(P, buf) != RS_OK)
            return RS_ERR;
        i = j + 1;
    }
    return RS_OK;
}

M3Mesh *m3_obj_parse(RsCtx *ctx, const char *text, size_t len, const M3ObjOpts *opts)
{
    ObjParser P;
    memset(&P, 0, sizeof P);
    P.ctx = ctx;
    P.triangulate = opts && opts->triangulate;
    P.max_faces = opts && opts->max_faces > 0 && opts->max_faces < M3_MAX_FACES
                      ? opts->max_faces : M3_MAX_FACES;
    P.max_verts = opts && opts->max_verts > 0 && opts->max_verts < 4L * M3_MAX_FACES
                      ? opts->max_verts : 4L * M3_MAX_FACES;
    char *buf = rs_malloc(ctx, len + 1);
    M3Mesh *m = NULL;
    if (buf && parse_all(&P, text, len, buf) == RS_OK) {
        if (P.nf == 0)
            rs_fail(ctx, "malformed OBJ: no faces");
        else
            m = obj_build(&P);
    }
    rs_free(ctx, buf);
    parser_free(&P);
    return m;
}

M3Mesh *m3_obj_load(RsCtx *ctx, const char *path, const M3ObjOpts *opts)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        rs_fail(ctx, "cannot read '%s': %s", path, strerror(errno));
        return NULL;
    }
    char *data = NULL;
    size_t len = 0, cap = 0;
    for (;;) {
        if (rs_grow(ctx, (void **)&data, &cap, len + 65536, 1) != RS_OK)
            break;
        size_t got = fread(data + len, 1, cap - len, f);
        len += got;
        if (got == 0 || len > OBJ_MAX_FILE)
            break;
    }
    M3Mesh *m = NULL;
    if (data && ferror(f))
        rs_fail(ctx, "cannot read '%s': %s", path, strerror(errno));
    else if (data && len > OBJ_MAX_FILE)
        rs_fail(ctx, "cannot read '%s': file is larger than 256 MiB", path);
    else if (data)
        m = m3_obj_parse(ctx, data, len, opts);
    fclose(f);
    rs_free(ctx, data);
    return m;
}
