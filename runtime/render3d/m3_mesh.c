/* m3_mesh: polygon meshes — allocation, normals, the solid generators, mesh
 * from lists, and the closedness check. */
#include "m3_int.h"

#include <stdlib.h>
#include <string.h>

M3Mesh *m3_mesh_alloc(RsCtx *ctx, int nv, int nf, size_t ni)
{
    M3Mesh *m = rs_calloc(ctx, 1, sizeof *m);
    if (!m)
        return NULL;
    m->refs = 1;
    m->nverts = nv;
    m->nfaces = nf;
    m->v = rs_calloc(ctx, (size_t)nv, sizeof *m->v);
    m->vn = rs_calloc(ctx, (size_t)nv, sizeof *m->vn);
    m->fstart = rs_calloc(ctx, (size_t)nf + 1, sizeof *m->fstart);
    m->fidx = rs_calloc(ctx, ni, sizeof *m->fidx);
    m->fn = rs_calloc(ctx, (size_t)nf, sizeof *m->fn);
    if (!m->v || !m->vn || !m->fstart || !m->fidx || !m->fn) {
        m3_mesh_free(ctx, m);
        return NULL;
    }
    m->fstart[nf] = (int)ni;
    return m;
}

M3Mesh *m3_mesh_ref(M3Mesh *m)
{
    if (m)
        m->refs++;
    return m;
}

void m3_mesh_free(RsCtx *ctx, M3Mesh *m)
{
    if (!m || --m->refs > 0)
        return;
    rs_free(ctx, m->v);
    rs_free(ctx, m->vn);
    rs_free(ctx, m->fstart);
    rs_free(ctx, m->fidx);
    rs_free(ctx, m->fn);
    rs_free(ctx, m->cn);
    rs_free(ctx, m);
}

M3Vec3 m3_newell(const M3Vec3 *v, const int *idx, int n)
{
    /* Newell's method: n = sum over edges (i, j) of (yi - yj)(zi + zj), ...
     * robust for any planar or near-planar polygon */
    M3Vec3 s = {0, 0, 0};
    for (int i = 0; i < n; i++) {
        M3Vec3 a = v[idx[i]], b = v[idx[i + 1 < n ? i + 1 : 0]];
        s.x += (a.y - b.y) * (a.z + b.z);
        s.y += (a.z - b.z) * (a.x + b.x);
        s.z += (a.x - b.x) * (a.y + b.y);
    }
    return s;
}

void m3_mesh_finish(M3Mesh *m)
{
    memset(m->vn, 0, (size_t)m->nverts * sizeof *m->vn);
    for (int f = 0; f < m->nfaces; f++) {
        const int *idx = m->fidx + m->fstart[f];
        int n = m->fstart[f + 1] - m->fstart[f];
        M3Vec3 nn = m3_newell(m->v, idx, n);
        m->fn[f] = m3_normalize(nn);
        for (int i = 0; i < n; i++) /* area-weighted vertex normals */
            m->vn[idx[i]] = m3_add(m->vn[idx[i]], nn);
    }
    for (int i = 0; i < m->nverts; i++)
        m->vn[i] = m3_normalize(m->vn[i]);
}

/* {====== Generators ======} */

static int bad_size(RsCtx *ctx, const char *who, const char *what, double v)
{
    if (v > 0 && isfinite(v))
        return 0;
    rs_fail(ctx, "%s: %s must be positive and finite", who, what);
    return 1;
}

static int bad_count(RsCtx *ctx, const char *who, const char *what, int v, int lo)
{
    if (v >= lo && v <= M3_MAX_SEGMENTS)
        return 0;
    rs_fail(ctx, "%s: %s must be between %d and %d (got %d)", who, what, lo, M3_MAX_SEGMENTS, v);
    return 1;
}

static int too_many_faces(RsCtx *ctx, const char *who, long long nf)
{
    if (nf <= M3_MAX_FACES)
        return 0;
    rs_fail(ctx, "%s: %lld faces exceeds the limit of %d", who, nf, M3_MAX_FACES);
    return 1;
}

/* Finish a generated mesh and count its faces and vertices as work; NULL
 * (the mesh freed) when a limit of the run was reached. */
static M3Mesh *mesh_done(RsCtx *ctx, M3Mesh *m)
{
    m3_mesh_finish(m);
    if (rs_tick(ctx, (uint64_t)m->nfaces + (uint64_t)m->nverts) != RS_OK ||
        rs_poll(ctx) != RS_OK) {
        m3_mesh_free(ctx, m);
        return NULL;
    }
    return m;
}

/* Set face f to the n indices given; fstart[f] must be set. */
static void set_face(M3Mesh *m, int f, int n, const int *idx)
{
    memcpy(m->fidx + m->fstart[f], idx, (size_t)n * sizeof *idx);
    m->fstart[f + 1] = m->fstart[f] + n;
}

M3Mesh *m3_box(RsCtx *ctx, double w, double h, double d)
{
    if (bad_size(ctx, "box", "width", w) || bad_size(ctx, "box", "height", h) ||
        bad_size(ctx, "box", "depth", d))
        return NULL;
    M3Mesh *m = m3_mesh_alloc(ctx, 8, 6, 24);
    if (!m)
        return NULL;
    /* vertex i has x from bit 0, y from bit 1, z from bit 2 */
    for (int i = 0; i < 8; i++)
        m->v[i] = m3_vec3(i & 1 ? w / 2 : -w / 2, i & 2 ? h / 2 : -h / 2, i & 4 ? d / 2 : -d / 2);
    /* +x, -x, +y, -y, +z, -z; each counter-clockwise seen from outside */
    static const int faces[6][4] = {{5, 1, 3, 7}, {0, 4, 6, 2}, {6, 7, 3, 2},
                                    {0, 1, 5, 4}, {4, 5, 7, 6}, {1, 0, 2, 3}};
    for (int f = 0; f < 6; f++)
        set_face(m, f, 4, faces[f]);
    return mesh_done(ctx, m);
}

M3Mesh *m3_cube(RsCtx *ctx, double s)
{
    if (bad_size(ctx, "cube", "size", s))
        return NULL;
    return m3_box(ctx, s, s, s);
}

/* Point k of a regular n-gon of radius r at height y: angle (k + 1/2) * 360/n
 * measured from +z towards +x, so increasing k runs counter-clockwise seen
 * from +y and, for n = 4, the polygon is an axis-aligned square. */
static M3Vec3 ring_point(int k, int n, double r, double y, int half_offset)
{
    double deg = half_offset ? 360.0 * (2.0 * k + 1) / (2.0 * n) : 360.0 * k / n;
    return m3_vec3(r * m3_sin_deg(deg), y, r * m3_cos_deg(deg));
}

/* A pointed solid: an n-gon of radius r at y = yb and an apex at y = ya
 * (apex above: base faces down; apex below: base faces up). */
static M3Mesh *apex_solid(RsCtx *ctx, int n, double r, double yb, double ya)
{
    M3Mesh *m = m3_mesh_alloc(ctx, n + 1, n + 1, (size_t)4 * n);
    if (!m)
        return NULL;
    for (int k = 0; k < n; k++)
        m->v[k] = ring_point(k, n, r, yb, 1);
    m->v[n] = m3_vec3(0, ya, 0);
    int up = ya > yb;
    for (int k = 0; k < n; k++) {
        int k1 = (k + 1) % n;
        int tri[3] = {up ? k : k1, up ? k1 : k, n};
        set_face(m, k, 3, tri);
    }
    /* the base, counter-clockwise seen from outside */
    for (int k = 0; k < n; k++)
        m->fidx[m->fstart[n] + k] = up ? n - 1 - k : k;
    m->fstart[n + 1] = m->fstart[n] + n;
    return mesh_done(ctx, m);
}

/* Two n-gons (radius r1 at y = -h/2, r2 at +h/2) joined by quads. */
static M3Mesh *ring_solid(RsCtx *ctx, int n, double r1, double r2, double h, int half)
{
    M3Mesh *m = m3_mesh_alloc(ctx, 2 * n, n + 2, (size_t)6 * n);
    if (!m)
        return NULL;
    for (int k = 0; k < n; k++) {
        m->v[k] = ring_point(k, n, r1, -h / 2, half);
        m->v[n + k] = ring_point(k, n, r2, h / 2, half);
    }
    for (int k = 0; k < n; k++) {
        int k1 = (k + 1) % n;
        int q[4] = {k, k1, n + k1, n + k};
        set_face(m, k, 4, q);
    }
    int *bot = m->fidx + m->fstart[n];
    for (int k = 0; k < n; k++) /* bottom cap faces -y: clockwise seen from above */
        bot[k] = n - 1 - k;
    m->fstart[n + 1] = m->fstart[n] + n;
    int *top = m->fidx + m->fstart[n + 1];
    for (int k = 0; k < n; k++)
        top[k] = n + k;
    m->fstart[n + 2] = m->fstart[n + 1] + n;
    return mesh_done(ctx, m);
}

M3Mesh *m3_frustum(RsCtx *ctx, double r1, double r2, double h, int segments)
{
    if (bad_count(ctx, "frustum", "segments", segments, 3) ||
        bad_size(ctx, "frustum", "height", h))
        return NULL;
    if (!(r1 >= 0 && r2 >= 0 && isfinite(r1) && isfinite(r2) && r1 + r2 > 0)) {
        rs_fail(ctx, "frustum: radii must be finite, >= 0 and not both 0");
        return NULL;
    }
    if (r2 == 0)
        return apex_solid(ctx, segments, r1, -h / 2, h / 2);
    if (r1 == 0)
        return apex_solid(ctx, segments, r2, h / 2, -h / 2);
    return ring_solid(ctx, segments, r1, r2, h, 1);
}

M3Mesh *m3_cone(RsCtx *ctx, double r, double h, int segments)
{
    if (bad_count(ctx, "cone", "segments", segments, 3) || bad_size(ctx, "cone", "radius", r) ||
        bad_size(ctx, "cone", "height", h))
        return NULL;
    return apex_solid(ctx, segments, r, -h / 2, h / 2);
}

M3Mesh *m3_cylinder(RsCtx *ctx, double r, double h, int segments)
{
    if (bad_count(ctx, "cylinder", "segments", segments, 3) ||
        bad_size(ctx, "cylinder", "radius", r) || bad_size(ctx, "cylinder", "height", h))
        return NULL;
    return ring_solid(ctx, segments, r, r, h, 1);
}

M3Mesh *m3_pyramid(RsCtx *ctx, int sides, double r, double h)
{
    if (bad_count(ctx, "pyramid", "sides", sides, 3) || bad_size(ctx, "pyramid", "radius", r) ||
        bad_size(ctx, "pyramid", "height", h))
        return NULL;
    return apex_solid(ctx, sides, r, -h / 2, h / 2);
}

M3Mesh *m3_prism(RsCtx *ctx, int sides, double r, double h)
{
    if (bad_count(ctx, "prism", "sides", sides, 3) || bad_size(ctx, "prism", "radius", r) ||
        bad_size(ctx, "prism", "height", h))
        return NULL;
    return ring_solid(ctx, sides, r, r, h, 1);
}

/* Sphere faces: triangle fans at the poles, quads between the rings. */
static void sphere_faces(M3Mesh *m, int seg, int rings)
{
    int f = 0, south = m->nverts - 1;
    for (int k = 0; k < seg; k++) {
        int t[3] = {0, 1 + k, 1 + (k + 1) % seg};
        set_face(m, f++, 3, t);
    }
    for (int i = 0; i + 1 < rings - 1; i++)
        for (int k = 0; k < seg; k++) {
            int u = 1 + i * seg, l = u + seg, k1 = (k + 1) % seg;
            int q[4] = {u + k, l + k, l + k1, u + k1};
            set_face(m, f++, 4, q);
        }
    int last = 1 + (rings - 2) * seg;
    for (int k = 0; k < seg; k++) {
        int t[3] = {last + k, south, last + (k + 1) % seg};
        set_face(m, f++, 3, t);
    }
}

M3Mesh *m3_sphere(RsCtx *ctx, double r, int segments, int rings)
{
    if (bad_size(ctx, "sphere", "radius", r) ||
        bad_count(ctx, "sphere", "segments", segments, 3) ||
        bad_count(ctx, "sphere", "rings", rings, 2) ||
        too_many_faces(ctx, "sphere", (long long)segments * rings))
        return NULL;
    int nv = 2 + segments * (rings - 1), nf = segments * rings;
    size_t ni = (size_t)segments * 6 + (size_t)segments * (rings - 2) * 4;
    M3Mesh *m = m3_mesh_alloc(ctx, nv, nf, ni);
    if (!m)
        return NULL;
    m->v[0] = m3_vec3(0, r, 0);
    for (int i = 1; i < rings; i++) {
        if (rs_poll(ctx) != RS_OK) {
            m3_mesh_free(ctx, m);
            return NULL;
        }
        double phi = 180.0 * i / rings; /* from the north pole */
        for (int k = 0; k < segments; k++)
            m->v[1 + (i - 1) * segments + k] =
                ring_point(k, segments, r * m3_sin_deg(phi), r * m3_cos_deg(phi), 0);
    }
    m->v[nv - 1] = m3_vec3(0, -r, 0);
    sphere_faces(m, segments, rings);
    return mesh_done(ctx, m);
}

M3Mesh *m3_torus(RsCtx *ctx, double R, double r, int segments, int rings)
{
    if (bad_size(ctx, "torus", "ring radius", R) || bad_size(ctx, "torus", "tube radius", r) ||
        bad_count(ctx, "torus", "segments", segments, 3) ||
        bad_count(ctx, "torus", "rings", rings, 3) ||
        too_many_faces(ctx, "torus", (long long)segments * rings))
        return NULL;
    int n = segments * rings;
    M3Mesh *m = m3_mesh_alloc(ctx, n, n, (size_t)n * 4);
    if (!m)
        return NULL;
    for (int k = 0; k < segments; k++) {
        if (rs_poll(ctx) != RS_OK) {
            m3_mesh_free(ctx, m);
            return NULL;
        }
        double th = 360.0 * k / segments;
        M3Vec3 u = m3_vec3(m3_sin_deg(th), 0, m3_cos_deg(th)); /* outward from the axis */
        for (int j = 0; j < rings; j++) {
            double ph = 360.0 * j / rings, c = m3_cos_deg(ph), s = m3_sin_deg(ph);
            m->v[k * rings + j] = m3_vec3(u.x * (R + r * c), r * s, u.z * (R + r * c));
        }
    }
    for (int k = 0; k < segments; k++)
        for (int j = 0; j < rings; j++) {
            int k1 = (k + 1) % segments, j1 = (j + 1) % rings;
            int q[4] = {k * rings + j, k1 * rings + j, k1 * rings + j1, k * rings + j1};
            set_face(m, k * rings + j, 4, q);
        }
    return mesh_done(ctx, m);
}

M3Mesh *m3_grid(RsCtx *ctx, double w, double d, int nx, int nz)
{
    if (bad_size(ctx, "grid", "width", w) || bad_size(ctx, "grid", "depth", d) ||
        bad_count(ctx, "grid", "nx", nx, 1) || bad_count(ctx, "grid", "nz", nz, 1) ||
        too_many_faces(ctx, "grid", (long long)nx * nz))
        return NULL;
    int nv = (nx + 1) * (nz + 1), nf = nx * nz;
    M3Mesh *m = m3_mesh_alloc(ctx, nv, nf, (size_t)nf * 4);
    if (!m)
        return NULL;
    for (int i = 0; i <= nx; i++) {
        if (rs_poll(ctx) != RS_OK) {
            m3_mesh_free(ctx, m);
            return NULL;
        }
        for (int j = 0; j <= nz; j++)
            m->v[i * (nz + 1) + j] = m3_vec3(-w / 2 + w * i / nx, 0, -d / 2 + d * j / nz);
    }
    for (int i = 0; i < nx; i++)
        for (int j = 0; j < nz; j++) {
            int a = i * (nz + 1) + j, b = a + nz + 1;
            int q[4] = {a, a + 1, b + 1, b}; /* counter-clockwise seen from +y */
            set_face(m, i * nz + j, 4, q);
        }
    return mesh_done(ctx, m);
}

M3Mesh *m3_plane(RsCtx *ctx, double w, double d)
{
    if (bad_size(ctx, "plane", "width", w) || bad_size(ctx, "plane", "depth", d))
        return NULL;
    return m3_grid(ctx, w, d, 1, 1);
}

/* {====== Mesh from lists ======} */

/* Check the face list; on success *ni is the total index count. */
static int check_faces(RsCtx *ctx, int nverts, const int *idx, const int *fcount, int nfaces,
                       size_t *ni)
{
    size_t n = 0;
    for (int f = 0; f < nfaces; f++) {
        if (fcount[f] < 3)
            return rs_fail(ctx, "mesh: face %d has %d vertices (at least 3 needed)", f, fcount[f]);
        for (int i = 0; i < fcount[f]; i++) {
            int k = idx[n + (size_t)i];
            if (k < 0 || k >= nverts)
                return rs_fail(ctx, "mesh: face %d index %d out of range (%d vertices)", f, k,
                               nverts);
        }
        n += (size_t)fcount[f];
        if (n > (size_t)INT32_MAX)
            return rs_fail(ctx, "mesh: too many face indices");
    }
    *ni = n;
    return RS_OK;
}

M3Mesh *m3_mesh_new(RsCtx *ctx, const M3Vec3 *v, int nverts, const int *idx,
                    const int *fcount, int nfaces, long max_faces)
{
    long lim = max_faces > 0 && max_faces < M3_MAX_FACES ? max_faces : M3_MAX_FACES;
    if (nverts < 1) {
        rs_fail(ctx, "mesh: no vertices");
        return NULL;
    }
    if (nfaces < 1 || nfaces > lim) {
        if (nfaces < 1)
            rs_fail(ctx, "mesh: no faces");
        else
            rs_fail(ctx, "mesh: %d faces exceeds the limit of %ld", nfaces, lim);
        return NULL;
    }
    for (int i = 0; i < nverts; i++)
        if (!m3_vec3_finite(v[i])) {
            rs_fail(ctx, "mesh: vertex %d is not finite", i);
            return NULL;
        }
    size_t ni = 0;
    if (check_faces(ctx, nverts, idx, fcount, nfaces, &ni) != RS_OK)
        return NULL;
    M3Mesh *m = m3_mesh_alloc(ctx, nverts, nfaces, ni);
    if (!m)
        return NULL;
    memcpy(m->v, v, (size_t)nverts * sizeof *v);
    memcpy(m->fidx, idx, ni * sizeof *idx);
    for (int f = 0; f < nfaces; f++)
        m->fstart[f + 1] = m->fstart[f] + fcount[f];
    return mesh_done(ctx, m);
}

M3Mesh *m3_mesh_clone(RsCtx *ctx, const M3Mesh *src)
{
    size_t ni = (size_t)src->fstart[src->nfaces];
    M3Mesh *m = m3_mesh_alloc(ctx, src->nverts, src->nfaces, ni);
    if (!m)
        return NULL;
    memcpy(m->v, src->v, (size_t)src->nverts * sizeof *m->v);
    memcpy(m->vn, src->vn, (size_t)src->nverts * sizeof *m->vn);
    memcpy(m->fstart, src->fstart, ((size_t)src->nfaces + 1) * sizeof *m->fstart);
    memcpy(m->fidx, src->fidx, ni * sizeof *m->fidx);
    memcpy(m->fn, src->fn, (size_t)src->nfaces * sizeof *m->fn);
    if (src->cn) {
        m->cn = rs_malloc(ctx, ni * sizeof *m->cn);
        if (!m->cn) {
            m3_mesh_free(ctx, m);
            return NULL;
        }
        memcpy(m->cn, src->cn, ni * sizeof *m->cn);
    }
    return m;
}

/* {====== Closedness ======} */

typedef struct DirEdge {
    int lo, hi; /* endpoints, lo < hi */
    int fwd;    /* 1 if traversed lo -> hi */
} DirEdge;

static int cmp_edge(const void *a, const void *b)
{
    const DirEdge *x = a, *y = b;
    if (x->lo != y->lo)
        return x->lo < y->lo ? -1 : 1;
    if (x->hi != y->hi)
        return x->hi < y->hi ? -1 : 1;
    return x->fwd - y->fwd;
}

int m3_mesh_check_closed(RsCtx *ctx, const M3Mesh *m, long *open_edges, long *inconsistent)
{
    size_t ni = (size_t)m->fstart[m->nfaces], ne = 0;
    DirEdge *e = rs_calloc(ctx, ni ? ni : 1, sizeof *e);
    if (!e)
        return RS_ERR;
    for (int f = 0; f < m->nfaces; f++) {
        int s = m->fstart[f], n = m->fstart[f + 1] - s;
        for (int i = 0; i < n; i++) {
            int a = m->fidx[s + i], b = m->fidx[s + (i + 1) % n];
            if (a == b)
                continue; /* a repeated vertex is no edge */
            e[ne].lo = a < b ? a : b;
            e[ne].hi = a < b ? b : a;
            e[ne++].fwd = a < b;
        }
    }
    qsort(e, ne, sizeof *e, cmp_edge);
    long open = 0, bad = 0;
    for (size_t i = 0; i < ne;) {
        size_t j = i;
        while (j < ne && e[j].lo == e[i].lo && e[j].hi == e[i].hi)
            j++;
        if (j - i != 2)
            open++;
        else if (e[i].fwd == e[i + 1].fwd)
            bad++;
        i = j;
    }
    rs_free(ctx, e);
    *open_edges = open;
    *inconsistent = bad;
    return RS_OK;
}
