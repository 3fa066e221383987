/* bi_3d: the 3D language of labs 4-9 — solids and meshes collected into a
 * scene, the camera and the projections, render(hsr: ...) with the
 * hidden-surface methods of runtime/render3d/m3.h, stats() and the depth image.
 *
 * Model: each solid call (cube, cone, ..., solid(mesh)) adds one solid to
 * the scene with the current 3D model transform (I->gs.xf3, composed by
 * `with` items and push/pop), the current fill colour and the current style
 * (style(), outline()). render() draws the scene into the current layer over
 * what is there and then empties it (keep: true keeps the solids, so one
 * scene can be rendered with several methods). Camera, projection,
 * viewport and shading are settings of the scene: they persist until
 * changed. docs/lang/3d.md explains the decisions.
 *
 * State: the Bi3D of bi_3d.h. Mesh values (load_obj, mesh) are natives
 * holding one reference each. */
#include "bi_3d.h"
#include "bi_image.h"
#include "diag.h"

#include <math.h>
#include <string.h>

/* Scene defaults when a script sets none: a camera that frames a scene of
 * unit-size solids around the origin, showing three faces of each. */
static const M3Vec3 default_eye = {4, 3, 6};
#define DEFAULT_FOV 45.0
#define DEFAULT_NEAR 0.1
#define DEFAULT_FAR 100.0
/* Parallel views see the model whatever the camera's distance. */
#define PARALLEL_NEAR -100.0
#define PARALLEL_FAR 100.0
/* Faces a scene may hold (the largest mesh a generator accepts). */
#define SCENE_MAX_FACES ((long long)M3_MAX_FACES)

/* {====== State and errors ======} */

int bi_3d_init(Interp *I)
{
    I->d3 = NULL; /* created on first use */
    return 0;
}

void bi_3d_free(Interp *I)
{
    if (!I->d3)
        return;
    m3_scene_free(&I->rs, I->d3->sc);
    gfx_free(I, I->d3, sizeof *I->d3);
    I->d3 = NULL;
}

void bi_3d_mark(Interp *I)
{
    (void)I; /* the scene holds no values: meshes are reference counted */
}

/* Raise the runtime's failure as an error of the current builtin, without
 * repeating its name when the runtime's reason already starts with it. */
void bi_3d_fail(Interp *I, int rc)
{
    if (rc == RS_STOP || I->rs.stopped)
        interp_rs_fail(I, RS_STOP);
    const char *msg = I->rs.err;
    size_t n = strlen(I->cur_bi->name);
    if (strncmp(msg, I->cur_bi->name, n) == 0 && msg[n] == ':' && msg[n + 1] == ' ')
        msg += n + 2;
    bi_error(I, "%s", msg[0] ? msg : "failed");
}

Bi3D *bi_3d_state(Interp *I)
{
    if (I->d3)
        return I->d3;
    Bi3D *d = gfx_alloc(I, sizeof *d);
    memset(d, 0, sizeof *d);
    d->sc = m3_scene_new(&I->rs);
    if (!d->sc ||
        m3_scene_camera(&I->rs, d->sc, default_eye, m3_vec3(0, 0, 0), m3_vec3(0, 1, 0)) ||
        m3_scene_perspective(&I->rs, d->sc, DEFAULT_FOV, DEFAULT_NEAR, DEFAULT_FAR)) {
        m3_scene_free(&I->rs, d->sc);
        gfx_free(I, d, sizeof *d);
        bi_3d_fail(I, RS_ERR);
    }
    d->sc->max_faces = SCENE_MAX_FACES;
    d->shading = M3_SHADE_FLAT;
    I->d3 = d;
    return d;
}

/* {====== Argument helpers ======} */

static const char *numtext(double x, char *buf, size_t n)
{
    val_format_num(buf, n, x);
    return buf;
}

/* Argument i as a positive finite number. */
static double pos_arg(Interp *I, BiArgs *a, int i, const char *what)
{
    double x = bi_num(a, i);
    char b[32];
    if (!(x > 0 && isfinite(x)))
        bi_arg_error(I, a, i, "%s must be positive and finite, got %s", what,
                     numtext(x, b, sizeof b));
    return x;
}

/* Argument i as a finite number. */
static double fin_arg(Interp *I, BiArgs *a, int i, const char *what)
{
    double x = bi_num(a, i);
    char b[32];
    if (!isfinite(x))
        bi_arg_error(I, a, i, "%s must be finite, got %s", what, numtext(x, b, sizeof b));
    return x;
}

/* Argument i as a count in lo..hi. */
static int count_arg(Interp *I, BiArgs *a, int i, const char *what, int lo, int hi)
{
    int k = bi_int(I, a, i);
    if (k < lo || k > hi)
        bi_arg_error(I, a, i, "%s must be between %d and %d, got %d", what, lo, hi, k);
    return k;
}

/* The 3D point of value v, or false if it is not three finite numbers. */
static bool point3_of(Value v, M3Vec3 *p)
{
    const Value *it;
    int n;
    if (val_is(v, OBJ_TUPLE)) {
        it = AS_TUPLE(v)->items, n = AS_TUPLE(v)->len;
    } else if (val_is(v, OBJ_LIST)) {
        it = AS_LIST(v)->items, n = AS_LIST(v)->len;
    } else {
        return false;
    }
    if (n != 3)
        return false;
    for (int k = 0; k < 3; k++)
        if (it[k].type != VAL_NUM || !isfinite(it[k].as.num))
            return false;
    *p = m3_vec3(it[0].as.num, it[1].as.num, it[2].as.num);
    return true;
}

M3Vec3 bi_3d_point(Interp *I, BiArgs *a, int i)
{
    M3Vec3 p;
    if (!point3_of(a->v[i], &p)) {
        StrBuf *sb = interp_scratch(I);
        val_format(I, sb, a->v[i], true);
        bi_arg_error(I, a, i, "coordinates must be finite, got %.60s", sb->s);
    }
    return p;
}

/* The palette paints are taken from: the document's, or BGI's default
 * before the document exists (so adding a solid does not create one). */
static const RsPalette *palette(Interp *I, RsPalette *dflt)
{
    if (I->doc)
        return &I->doc->pal;
    rs_palette_default(dflt);
    return dflt;
}

/* An opaque paint for colour c (a palette colour keeps its index). */
static RsPaint paint_of(const RsPalette *pal, Color c)
{
    if (c.index != COLOR_RGB)
        return rs_paint_index(pal, c.index & 15, RS_OP_COPY);
    uint8_t rgba[4] = {c.r, c.g, c.b, 255};
    return rs_paint_rgba(rgba, RS_OP_COPY);
}

/* Check that argument i, if given, is a non-empty list of colours (or BGI
 * colour numbers 0..15); returns its length (0 when not given). */
static int check_colors(Interp *I, BiArgs *a, int i)
{
    if (!a->given[i] || a->v[i].type == VAL_NIL)
        return 0;
    ObjList *l = AS_LIST(a->v[i]);
    if (l->len == 0)
        bi_arg_error(I, a, i, "the list of face colours is empty");
    for (int k = 0; k < l->len; k++) {
        Value c = l->items[k];
        bool bgi = c.type == VAL_NUM && c.as.num >= 0 && c.as.num <= 15 &&
                   c.as.num == floor(c.as.num);
        if (c.type != VAL_COLOR && !bgi)
            bi_arg_error(I, a, i, "face colour %d is %s, not a colour", k + 1, val_type_name(c));
    }
    return l->len;
}

/* Colour k of a list that check_colors accepted. */
static Color list_color(Value list, int k)
{
    Value c = AS_LIST(list)->items[k];
    if (c.type == VAL_COLOR)
        return c.as.color;
    Color bgi = {0, 0, 0, 255, (uint8_t)c.as.num};
    return bgi;
}

/* {====== Adding solids ======} */

M3Mat4 bi_3d_model(Interp *I)
{
    bi_need_3d(I);
    M3Mat4 m;
    memcpy(&m.m[0][0], I->gs.xf3, sizeof m.m);
    if (!m3_mat_finite(&m))
        bi_error(I, "the current 3D transform is not finite");
    return m;
}

/* The style of a new solid from the graphics state: fill() colour (light
 * gray when none was set), outline() colour, style(). */
static void current_style(Interp *I, const RsPalette *pal, M3Style *st)
{
    m3_style_default(st);
    if (I->gs.solid_fill_set)
        st->fill = paint_of(pal, I->gs.solid_fill);
    st->edge = paint_of(pal, I->gs.solid_edge);
    st->draw = I->gs.solid_style == SOLID_WIREFRAME ? M3_DRAW_WIREFRAME
               : I->gs.solid_style == SOLID_EDGES   ? M3_DRAW_OUTLINED
                                                    : M3_DRAW_FILLED;
}

/* Add mesh m (NULL: the generator failed) with the current transform and
 * style, face colours from argument ci (-1: none). Consumes the caller's
 * reference to m, also when it raises. Arguments were checked before m was
 * made, so nothing here raises while m is held except out of memory. */
static Value add_solid(Interp *I, BiArgs *a, M3Mesh *m, int ci, const M3Mat4 *model)
{
    Bi3D *d = I->d3;
    if (!m)
        bi_3d_fail(I, RS_ERR);
    if (d->sc->nfaces + m->nfaces > d->sc->max_faces) {
        long long have = d->sc->nfaces;
        m3_mesh_free(&I->rs, m);
        bi_error(I, "the scene would have more than %lld faces (it has %lld); render it "
                    "or call clear_scene() first", d->sc->max_faces, have);
    }
    RsPalette dflt;
    const RsPalette *pal = palette(I, &dflt);
    M3Style st;
    current_style(I, pal, &st);
    RsPaint *faces = NULL;
    int nc = ci >= 0 && a->given[ci] && a->v[ci].type != VAL_NIL ? AS_LIST(a->v[ci])->len : 0;
    if (nc > 0) {
        faces = rs_calloc(&I->rs, (size_t)nc, sizeof *faces);
        for (int k = 0; faces && k < nc; k++)
            faces[k] = paint_of(pal, list_color(a->v[ci], k));
        st.faces = faces;
        st.nfaces_fill = nc;
    }
    int rc = nc > 0 && !faces ? RS_ERR : m3_scene_add(&I->rs, d->sc, m, model, &st);
    rs_free(&I->rs, faces);
    m3_mesh_free(&I->rs, m);
    if (rc != RS_OK)
        bi_3d_fail(I, rc);
    d->unrendered++;
    d->last_add = I->cur_call;
    d->last_src = I->cur_src;
    return val_nil();
}

/* Checks shared by every solid builtin before its mesh is made: the
 * scene exists, the transform is finite, the face colours are colours. */
static M3Mat4 solid_prologue(Interp *I, BiArgs *a, int ci)
{
    bi_3d_state(I);
    M3Mat4 m = bi_3d_model(I);
    check_colors(I, a, ci);
    return m;
}

static Value bi_cube(Interp *I, BiArgs *a)
{
    double s = pos_arg(I, a, 0, "size");
    M3Mat4 model = solid_prologue(I, a, 1);
    return add_solid(I, a, m3_cube(&I->rs, s), 1, &model);
}

/* box(w, h, d): h defaults to w and d to h (as in p5.js). */
static Value bi_box(Interp *I, BiArgs *a)
{
    double w = pos_arg(I, a, 0, "width");
    double h = a->given[1] ? pos_arg(I, a, 1, "height") : w;
    double dd = a->given[2] ? pos_arg(I, a, 2, "depth") : h;
    M3Mat4 model = solid_prologue(I, a, 3);
    return add_solid(I, a, m3_box(&I->rs, w, h, dd), 3, &model);
}

static Value bi_cone(Interp *I, BiArgs *a)
{
    double r = pos_arg(I, a, 0, "radius"), h = pos_arg(I, a, 1, "height");
    int n = count_arg(I, a, 2, "segments", 3, M3_MAX_SEGMENTS);
    M3Mat4 model = solid_prologue(I, a, 3);
    return add_solid(I, a, m3_cone(&I->rs, r, h, n), 3, &model);
}

static Value bi_frustum(Interp *I, BiArgs *a)
{
    double r1 = bi_num(a, 0), r2 = bi_num(a, 1), h = pos_arg(I, a, 2, "height");
    char b[32];
    for (int i = 0; i < 2; i++) {
        double r = i ? r2 : r1;
        if (!(r >= 0 && isfinite(r)))
            bi_arg_error(I, a, i, "radius must be finite and not negative, got %s",
                         numtext(r, b, sizeof b));
    }
    if (r1 == 0 && r2 == 0)
        bi_arg_error(I, a, 1, "the two radii must not both be 0");
    int n = count_arg(I, a, 3, "segments", 3, M3_MAX_SEGMENTS);
    M3Mat4 model = solid_prologue(I, a, 4);
    return add_solid(I, a, m3_frustum(&I->rs, r1, r2, h, n), 4, &model);
}

static Value bi_cylinder(Interp *I, BiArgs *a)
{
    double r = pos_arg(I, a, 0, "radius"), h = pos_arg(I, a, 1, "height");
    int n = count_arg(I, a, 2, "segments", 3, M3_MAX_SEGMENTS);
    M3Mat4 model = solid_prologue(I, a, 3);
    return add_solid(I, a, m3_cylinder(&I->rs, r, h, n), 3, &model);
}

static Value bi_sphere(Interp *I, BiArgs *a)
{
    double r = pos_arg(I, a, 0, "radius");
    int n = count_arg(I, a, 1, "segments", 3, M3_MAX_SEGMENTS);
    int rings = count_arg(I, a, 2, "rings", 2, M3_MAX_SEGMENTS);
    M3Mat4 model = solid_prologue(I, a, 3);
    return add_solid(I, a, m3_sphere(&I->rs, r, n, rings), 3, &model);
}

static Value bi_pyramid(Interp *I, BiArgs *a)
{
    double r = pos_arg(I, a, 0, "radius"), h = pos_arg(I, a, 1, "height");
    int n = count_arg(I, a, 2, "sides", 3, M3_MAX_SEGMENTS);
    M3Mat4 model = solid_prologue(I, a, 3);
    return add_solid(I, a, m3_pyramid(&I->rs, n, r, h), 3, &model);
}

static Value bi_prism(Interp *I, BiArgs *a)
{
    double r = pos_arg(I, a, 0, "radius"), h = pos_arg(I, a, 1, "height");
    int n = count_arg(I, a, 2, "sides", 3, M3_MAX_SEGMENTS);
    M3Mat4 model = solid_prologue(I, a, 3);
    return add_solid(I, a, m3_prism(&I->rs, n, r, h), 3, &model);
}

static Value bi_torus(Interp *I, BiArgs *a)
{
    double r = pos_arg(I, a, 0, "radius"), tube = pos_arg(I, a, 1, "tube radius");
    char b[32], c[32];
    if (!(tube < r))
        bi_arg_error(I, a, 1, "tube radius must be less than the radius %s, got %s",
                     numtext(r, b, sizeof b), numtext(tube, c, sizeof c));
    int n = count_arg(I, a, 2, "segments", 3, M3_MAX_SEGMENTS);
    int rings = count_arg(I, a, 3, "rings", 3, M3_MAX_SEGMENTS);
    M3Mat4 model = solid_prologue(I, a, 4);
    return add_solid(I, a, m3_torus(&I->rs, r, tube, n, rings), 4, &model);
}

static Value bi_plane(Interp *I, BiArgs *a)
{
    double w = pos_arg(I, a, 0, "width"), dd = pos_arg(I, a, 1, "depth");
    M3Mat4 model = solid_prologue(I, a, 2);
    return add_solid(I, a, m3_plane(&I->rs, w, dd), 2, &model);
}

static Value bi_grid(Interp *I, BiArgs *a)
{
    double w = pos_arg(I, a, 0, "width"), dd = pos_arg(I, a, 1, "depth");
    int nx = count_arg(I, a, 2, "nx", 1, M3_MAX_SEGMENTS);
    int nz = count_arg(I, a, 3, "nz", 1, M3_MAX_SEGMENTS);
    M3Mat4 model = solid_prologue(I, a, 4);
    return add_solid(I, a, m3_grid(&I->rs, w, dd, nx, nz), 4, &model);
}

/* {====== Mesh values ======} */

static void mesh_free(Interp *I, void *data)
{
    m3_mesh_free(&I->rs, data);
}

static const NativeKind mesh_kind = {"mesh", mesh_free, NULL};

/* Bytes a mesh holds (charged to the value for the collector's pacing). */
static size_t mesh_bytes(const M3Mesh *m)
{
    size_t corners = (size_t)m->fstart[m->nfaces];
    return (size_t)m->nverts * 2 * sizeof(M3Vec3) + (size_t)m->nfaces * (sizeof(int) +
           sizeof(M3Vec3)) + corners * (sizeof(int) + (m->cn ? sizeof(M3Vec3) : 0));
}

/* Wrap m (one reference) as a value; the reference passes to it. */
static Value mesh_value(Interp *I, M3Mesh *m)
{
    interp_hold(I, m, mesh_free); /* freed by the error boundary if wrapping fails */
    Value v = val_native(I, &mesh_kind, m, mesh_bytes(m));
    interp_release(I);
    return v;
}

static M3Mesh *mesh_arg(Interp *I, BiArgs *a, int i)
{
    M3Mesh *m = val_native_data(a->v[i], &mesh_kind);
    if (!m)
        bi_arg_error(I, a, i, "mesh expected, got %s", val_type_name(a->v[i]));
    return m;
}

/* Vertices of mesh(): a list of (x, y, z), into the scratch doubles. */
static M3Vec3 *mesh_vertices(Interp *I, BiArgs *a, int *nv)
{
    ObjList *l = AS_LIST(a->v[0]);
    if (l->len == 0)
        bi_arg_error(I, a, 0, "the list of vertices is empty");
    if (l->len > 4 * M3_MAX_FACES)
        bi_arg_error(I, a, 0, "%d vertices exceed the limit of %d", l->len, 4 * M3_MAX_FACES);
    /* 3 doubles per vertex fit in the buffer's 2 per point of 1.5x as many */
    double *buf = bi_points_buffer(I, (size_t)l->len * 3 / 2 + 1);
    M3Vec3 *v = (M3Vec3 *)(void *)buf;
    for (int k = 0; k < l->len; k++)
        if (!point3_of(l->items[k], &v[k]))
            bi_arg_error(I, a, 0, "vertex %d is not a point of three finite numbers", k);
    *nv = l->len;
    return v;
}

/* The corners of face k of mesh() (a list or tuple, else an error). */
static const Value *face_items(Interp *I, BiArgs *a, int k, int *len)
{
    Value f = AS_LIST(a->v[1])->items[k];
    if (val_is(f, OBJ_LIST)) {
        *len = AS_LIST(f)->len;
        return AS_LIST(f)->items;
    }
    if (val_is(f, OBJ_TUPLE)) {
        *len = AS_TUPLE(f)->len;
        return AS_TUPLE(f)->items;
    }
    bi_arg_error(I, a, 1, "face %d is %s, not a list of vertex indices", k, val_type_name(f));
}

/* Faces of mesh(): a list of index lists, flattened into the scratch ints
 * as the indices followed by the per-face counts. */
static int *mesh_faces(Interp *I, BiArgs *a, int *nf, int *nidx)
{
    ObjList *l = AS_LIST(a->v[1]);
    if (l->len == 0)
        bi_arg_error(I, a, 1, "the list of faces is empty");
    if (l->len > M3_MAX_FACES)
        bi_arg_error(I, a, 1, "%d faces exceed the limit of %d", l->len, M3_MAX_FACES);
    size_t total = 0;
    int len;
    for (int k = 0; k < l->len; k++) {
        face_items(I, a, k, &len);
        total += (size_t)len;
        if (total > (size_t)16 * M3_MAX_FACES)
            bi_arg_error(I, a, 1, "too many face indices (more than %d)", 16 * M3_MAX_FACES);
    }
    int *out = bi_scratch_ints(I, total + (size_t)l->len);
    int *count = out + total, at = 0;
    for (int k = 0; k < l->len; k++) {
        const Value *it = face_items(I, a, k, &len);
        for (int j = 0; j < len; j++) {
            double x = it[j].type == VAL_NUM ? it[j].as.num : NAN;
            char num[32];
            if (!(x == floor(x) && fabs(x) < 1e9))
                bi_arg_error(I, a, 1, "face %d: corner %d is %s, not a vertex index", k, j,
                             it[j].type == VAL_NUM ? numtext(x, num, sizeof num)
                                                   : val_type_name(it[j]));
            out[at++] = (int)x;
        }
        count[k] = len;
    }
    *nf = l->len;
    *nidx = (int)total;
    return out;
}

/* mesh(vertices, faces): any polyhedron; indices start at 0 and run
 * counter-clockwise seen from outside. */
static Value bi_mesh(Interp *I, BiArgs *a)
{
    int nv, nf, nidx;
    M3Vec3 *v = mesh_vertices(I, a, &nv);
    int *idx = mesh_faces(I, a, &nf, &nidx);
    M3Mesh *m = m3_mesh_new(&I->rs, v, nv, idx, idx + nidx, nf, M3_MAX_FACES);
    if (!m) {
        /* "mesh: face 2 index 9 out of range ..." belongs to the faces */
        const char *msg = I->rs.err;
        if (strncmp(msg, "mesh: ", 6) == 0)
            msg += 6;
        if (I->rs.stopped || strcmp(msg, "out of memory") == 0)
            bi_3d_fail(I, RS_ERR);
        bi_arg_error(I, a, strncmp(msg, "face", 4) == 0 ? 1 : 0, "%s", msg);
    }
    return mesh_value(I, m);
}

/* The largest OBJ file read (as the runtime's own loader allows). */
#define OBJ_MAX_BYTES ((size_t)256 << 20)

/* A mesh that does not parse, named as the script wrote it. */
_Noreturn static void obj_fail(Interp *I, const char *path)
{
    const char *err = I->rs.err;
    if (I->rs.stopped)
        interp_rs_fail(I, RS_STOP);
    if (strncmp(err, "malformed OBJ: ", 15) == 0)
        bi_error(I, "malformed OBJ '%s': %s", path, err + 15);
    bi_error(I, "'%s': %s", path, err);
}

/* load_obj(path): a Wavefront OBJ file, polygons fan-triangulated by
 * default, normals computed when the file has none. */
static Value bi_load_obj(Interp *I, BiArgs *a)
{
    const char *path = bi_str(a, 0);
    M3ObjOpts o = {bi_bool(a, 1), 0, 0};
    if (a->given[2])
        o.max_faces = count_arg(I, a, 2, "max_faces", 1, M3_MAX_FACES);
    size_t n;
    unsigned char *text = bi_read_arg(I, a, 0, OBJ_MAX_BYTES, "read", &n);
    M3Mesh *m = m3_obj_parse(&I->rs, (const char *)text, n, &o);
    rs_free(&I->rs, text);
    if (!m)
        obj_fail(I, path);
    return mesh_value(I, m);
}

/* solid(mesh): add a mesh value to the scene like any solid. */
static Value bi_solid(Interp *I, BiArgs *a)
{
    M3Mesh *m = mesh_arg(I, a, 0);
    M3Mat4 model = solid_prologue(I, a, 1);
    return add_solid(I, a, m3_mesh_ref(m), 1, &model);
}

/* mesh_info(m): counts and the closedness check of a mesh. */
static Value bi_mesh_info(Interp *I, BiArgs *a)
{
    M3Mesh *m = mesh_arg(I, a, 0);
    long open = 0, bad = 0;
    if (m3_mesh_check_closed(&I->rs, m, &open, &bad) != RS_OK)
        bi_3d_fail(I, RS_ERR);
    static const char *const names[] = {"vertices", "faces", "open_edges", "inconsistent",
                                        "closed"};
    Value v[] = {val_num(m->nverts), val_num(m->nfaces), val_num((double)open),
                 val_num((double)bad), val_bool(open == 0 && bad == 0)};
    return val_record(I, 5, names, v);
}

/* {====== Style ======} */

static Value bi_style(Interp *I, BiArgs *a)
{
    static const struct {
        const char *name;
        SolidStyle style;
    } styles[] = {{"filled", SOLID_FILLED},
                  {"wireframe", SOLID_WIREFRAME},
                  {"outlined", SOLID_EDGES},
                  {"edges", SOLID_EDGES}};
    const char *s = bi_str(a, 0);
    for (size_t k = 0; k < sizeof styles / sizeof *styles; k++)
        if (strcmp(s, styles[k].name) == 0) {
            I->gs.solid_style = styles[k].style;
            return val_nil();
        }
    bi_arg_error(I, a, 0, "unknown style '%s' (use \"filled\", \"wireframe\" or \"outlined\")",
                 s);
}

/* outline(c): the colour of edges and wireframes; a filled style becomes
 * filled with outlined edges. */
static Value bi_outline(Interp *I, BiArgs *a)
{
    I->gs.solid_edge = bi_color(a, 0);
    if (I->gs.solid_style == SOLID_FILLED)
        I->gs.solid_style = SOLID_EDGES;
    return val_nil();
}

/* The shading named by argument i. */
static M3Shading shading_arg(Interp *I, BiArgs *a, int i)
{
    const char *s = bi_str(a, i);
    if (strcmp(s, "flat") == 0 || strcmp(s, "lambert") == 0)
        return M3_SHADE_FLAT;
    if (strcmp(s, "none") == 0)
        return M3_SHADE_NONE;
    if (strcmp(s, "gouraud") == 0)
        bi_arg_error(I, a, i, "Gouraud shading is not implemented: use \"flat\" or \"none\"");
    bi_arg_error(I, a, i, "unknown shading '%s' (use \"flat\" or \"none\")", s);
}

static Value bi_shading(Interp *I, BiArgs *a)
{
    M3Shading s = shading_arg(I, a, 0);
    bi_3d_state(I)->shading = s;
    return val_nil();
}

/* {====== Camera and projections ======} */

/* The bounding sphere of the scene's solids in world space; false if the
 * scene is empty. Centre: the middle of the bounding box. */
static bool scene_sphere(const M3Scene *sc, M3Vec3 *centre, double *radius)
{
    M3Vec3 lo = m3_vec3(INFINITY, INFINITY, INFINITY), hi = m3_mulv(lo, -1);
    for (int i = 0; i < sc->nsolids; i++)
        for (int k = 0; k < sc->solids[i].mesh->nverts; k++) {
            M3Vec3 p = m3_apply_point(&sc->solids[i].model, sc->solids[i].mesh->v[k]);
            lo = m3_vec3(fmin(lo.x, p.x), fmin(lo.y, p.y), fmin(lo.z, p.z));
            hi = m3_vec3(fmax(hi.x, p.x), fmax(hi.y, p.y), fmax(hi.z, p.z));
        }
    if (!(lo.x <= hi.x))
        return false;
    *centre = m3_mulv(m3_add(lo, hi), 0.5);
    *radius = 0;
    for (int i = 0; i < sc->nsolids; i++)
        for (int k = 0; k < sc->solids[i].mesh->nverts; k++) {
            M3Vec3 p = m3_apply_point(&sc->solids[i].model, sc->solids[i].mesh->v[k]);
            *radius = fmax(*radius, m3_length(m3_sub(p, *centre)));
        }
    if (*radius == 0)
        *radius = 1; /* a single point: frame a unit around it */
    return true;
}

/* camera(fit: true): look at the centre of the scene's solids from the
 * camera's direction, from the distance at which their bounding sphere
 * fills the view with a 10% margin (a parallel view gets the height). */
static void camera_fit(Interp *I, Bi3D *d, M3Vec3 *eye, M3Vec3 *at)
{
    M3Vec3 c;
    double r;
    if (!scene_sphere(d->sc, &c, &r))
        bi_error(I, "fit: true frames the solids of the scene, and it has none yet (add them "
                    "first, then call camera(fit: true) before render())");
    int vx, vy, vw, vh;
    bi_3d_viewport(I, d->sc, &vx, &vy, &vw, &vh);
    double aspect = (double)vw / vh, margin = 1.1;
    M3Vec3 dir = m3_normalize(m3_sub(*eye, *at));
    M3Projection p = d->sc->proj;
    if (p.kind == M3_PROJ_PERSPECTIVE) {
        double half = p.fov / 2 * M_PI / 180;
        double halfx = atan(tan(half) * aspect);
        double dist = margin * r / sin(fmin(half, halfx));
        *eye = m3_add(c, m3_mulv(dir, dist));
        if (dist + r > p.far && m3_scene_perspective(&I->rs, d->sc, p.fov, p.near,
                                                      2 * (dist + r)) != RS_OK)
            bi_3d_fail(I, RS_ERR);
    } else {
        double h = 2 * margin * r / (aspect < 1 ? aspect : 1);
        double dist = fmax(m3_length(m3_sub(*eye, *at)), 2 * r);
        *eye = m3_add(c, m3_mulv(dir, dist));
        int rc = p.kind == M3_PROJ_ORTHO
                     ? m3_scene_orthographic(&I->rs, d->sc, M3_VIEW_KEEP, h, p.near, p.far)
                     : m3_scene_oblique(&I->rs, d->sc, p.factor, p.angle, h, p.near, p.far);
        if (rc != RS_OK)
            bi_3d_fail(I, rc);
    }
    *at = c;
}

/* camera(eye:, at:, up:, fit:): what is not given stays as it was, except
 * up, which defaults to +y (or -z when looking straight down or up). */
static Value bi_camera(Interp *I, BiArgs *a)
{
    Bi3D *d = bi_3d_state(I);
    M3Vec3 eye = a->given[0] ? bi_3d_point(I, a, 0) : d->sc->cam.eye;
    M3Vec3 at = a->given[1] ? bi_3d_point(I, a, 1) : d->sc->cam.at;
    if (bi_bool(a, 3)) {
        if (a->given[1])
            bi_arg_error(I, a, 1, "fit: true chooses where the camera looks (the centre of the "
                                  "scene): give eye: for the direction, not at:");
        if (m3_length(m3_sub(at, eye)) == 0)
            bi_error(I, "the eye and the target are the same point (the camera would look nowhere)");
        camera_fit(I, d, &eye, &at);
    }
    M3Vec3 up = m3_vec3(0, 1, 0);
    if (a->given[2]) {
        up = bi_3d_point(I, a, 2);
    } else {
        M3Vec3 f = m3_sub(at, eye);
        if (f.x == 0 && f.z == 0)
            up = m3_vec3(0, 0, -1);
    }
    if (m3_length(m3_sub(at, eye)) == 0)
        bi_error(I, "the eye and the target are the same point (the camera would look nowhere)");
    if (m3_scene_camera(&I->rs, d->sc, eye, at, up) != RS_OK)
        bi_3d_fail(I, RS_ERR);
    return val_nil();
}

/* perspective(fov:, near:, far:): fov is the vertical angle in degrees. */
static Value bi_perspective(Interp *I, BiArgs *a)
{
    Bi3D *d = bi_3d_state(I);
    double fov = bi_num(a, 0), near = bi_num(a, 1), far = bi_num(a, 2);
    char b[32];
    if (!(fov > 0 && fov < 180))
        bi_arg_error(I, a, 0, "fov must be between 0 and 180 degrees, exclusive, got %s",
                     numtext(fov, b, sizeof b));
    if (!(near > 0 && isfinite(near)))
        bi_arg_error(I, a, 1, "near must be positive and finite, got %s",
                     numtext(near, b, sizeof b));
    if (!(far > near && isfinite(far)))
        bi_arg_error(I, a, 2, "far must be finite and greater than near, got %s",
                     numtext(far, b, sizeof b));
    if (m3_scene_perspective(&I->rs, d->sc, fov, near, far) != RS_OK)
        bi_3d_fail(I, RS_ERR);
    return val_nil();
}

/* The height of a parallel view: argument i, else the current parallel
 * height, else what the perspective view shows at the target's distance
 * (so switching projections keeps the size of the model). */
static double view_height(Interp *I, BiArgs *a, int i, const M3Scene *sc)
{
    if (a->given[i])
        return pos_arg(I, a, i, "height");
    if (sc->proj.kind != M3_PROJ_PERSPECTIVE)
        return sc->proj.height;
    double dist = m3_length(m3_sub(sc->cam.at, sc->cam.eye));
    return 2 * dist * m3_sin_deg(sc->proj.fov / 2) / m3_cos_deg(sc->proj.fov / 2);
}

/* near:/far: of a parallel view (arguments i and i + 1). */
static void near_far(Interp *I, BiArgs *a, int i, double *near, double *far)
{
    *near = fin_arg(I, a, i, "near");
    *far = fin_arg(I, a, i + 1, "far");
    char b[32];
    if (!(*far > *near))
        bi_arg_error(I, a, i + 1, "far must be greater than near, got %s",
                     numtext(*far, b, sizeof b));
}

static M3View view_arg(Interp *I, BiArgs *a, int i)
{
    static const struct {
        const char *name;
        M3View view;
    } views[] = {{"front", M3_VIEW_FRONT},         {"top", M3_VIEW_TOP},
                 {"side", M3_VIEW_SIDE},           {"isometric", M3_VIEW_ISOMETRIC},
                 {"camera", M3_VIEW_KEEP}};
    if (!a->given[i])
        return M3_VIEW_KEEP;
    const char *s = bi_str(a, i);
    for (size_t k = 0; k < sizeof views / sizeof *views; k++)
        if (strcmp(s, views[k].name) == 0)
            return views[k].view;
    bi_arg_error(I, a, i, "unknown view '%s' (use \"front\", \"top\", \"side\", \"isometric\" "
                 "or \"camera\")", s);
}

/* orthographic(view:, height:, near:, far:): a parallel projection, from a
 * named view around the target or from the camera as it is. */
static Value bi_orthographic(Interp *I, BiArgs *a)
{
    Bi3D *d = bi_3d_state(I);
    M3View view = view_arg(I, a, 0);
    double h = view_height(I, a, 1, d->sc), near, far;
    near_far(I, a, 2, &near, &far);
    if (m3_scene_orthographic(&I->rs, d->sc, view, h, near, far) != RS_OK)
        bi_3d_fail(I, RS_ERR);
    return val_nil();
}

static Value bi_isometric(Interp *I, BiArgs *a)
{
    Bi3D *d = bi_3d_state(I);
    double h = view_height(I, a, 0, d->sc), near, far;
    near_far(I, a, 1, &near, &far);
    if (m3_scene_orthographic(&I->rs, d->sc, M3_VIEW_ISOMETRIC, h, near, far) != RS_OK)
        bi_3d_fail(I, RS_ERR);
    return val_nil();
}

/* oblique(kind:, angle:, factor:): cavalier (receding lines full length)
 * or cabinet (half length), seen from the front. */
static Value bi_oblique(Interp *I, BiArgs *a)
{
    Bi3D *d = bi_3d_state(I);
    const char *kind = bi_str(a, 0);
    double factor;
    if (strcmp(kind, "cavalier") == 0)
        factor = 1;
    else if (strcmp(kind, "cabinet") == 0)
        factor = 0.5;
    else
        bi_arg_error(I, a, 0, "unknown kind '%s' (use \"cavalier\" or \"cabinet\")", kind);
    double angle = fin_arg(I, a, 1, "angle");
    char b[32];
    if (a->given[2]) {
        factor = bi_num(a, 2);
        if (!(factor > 0 && factor <= 10))
            bi_arg_error(I, a, 2, "factor must be above 0 and at most 10, got %s",
                         numtext(factor, b, sizeof b));
    }
    double h = view_height(I, a, 3, d->sc), near, far;
    near_far(I, a, 4, &near, &far);
    if (m3_scene_oblique(&I->rs, d->sc, factor, angle, h, near, far) != RS_OK)
        bi_3d_fail(I, RS_ERR);
    return val_nil();
}

/* viewport(x, y, w, h): draw renders into that rectangle of the canvas;
 * viewport() goes back to the whole canvas. */
static Value bi_viewport(Interp *I, BiArgs *a)
{
    Bi3D *d = bi_3d_state(I);
    int given = a->given[0] + a->given[1] + a->given[2] + a->given[3];
    if (given == 0) {
        m3_scene_viewport_reset(d->sc);
        return val_nil();
    }
    if (given != 4)
        bi_error(I, "give x, y, w and h (or nothing, for the whole canvas)");
    int x = bi_int(I, a, 0), y = bi_int(I, a, 1);
    int w = count_arg(I, a, 2, "width", 1, RS_MAX_SIDE);
    int h = count_arg(I, a, 3, "height", 1, RS_MAX_SIDE);
    for (int i = 0; i < 2; i++) {
        int v = i ? y : x;
        if (v < -RS_MAX_SIDE || v > RS_MAX_SIDE)
            bi_arg_error(I, a, i, "position must be between %d and %d, got %d", -RS_MAX_SIDE,
                         RS_MAX_SIDE, v);
    }
    if (m3_scene_viewport(&I->rs, d->sc, x, y, w, h) != RS_OK)
        bi_3d_fail(I, RS_ERR);
    return val_nil();
}

/* {====== Rendering ======} */

void bi_3d_viewport(Interp *I, const M3Scene *sc, int *x, int *y, int *w, int *h)
{
    if (sc->vw > 0) {
        *x = sc->vx, *y = sc->vy, *w = sc->vw, *h = sc->vh;
        return;
    }
    *x = *y = 0;
    interp_doc_size(I, w, h);
}

static Value bi_render(Interp *I, BiArgs *a)
{
    Bi3D *d = bi_3d_state(I);
    const char *name = bi_str(a, 0);
    M3RenderOpts o;
    memset(&o, 0, sizeof o);
    if (strlen(name) >= sizeof d->method || m3_parse_hsr(&I->rs, name, &o) != RS_OK)
        bi_arg_error(I, a, 0, "unknown hidden-surface method '%s' (use \"none\", \"backface\", "
                     "\"zbuffer\", \"scanline\", \"painter\", \"bsp\" or \"backface+METHOD\")",
                     name);
    o.shading = a->given[1] ? shading_arg(I, a, 1) : d->shading;
    RsCanvas cv;
    interp_canvas(I, &cv);
    int rc = m3_render(&I->rs, d->sc, &cv, &o);
    if (rc != RS_OK) {
        m3_scene_clear(&I->rs, d->sc); /* a scene that cannot render would fail again */
        bi_3d_fail(I, rc);
    }
    d->rendered = true;
    d->unrendered = 0;
    snprintf(d->method, sizeof d->method, "%s", name);
    bi_3d_viewport(I, d->sc, &d->rx, &d->ry, &d->rw, &d->rh);
    d->rproj = d->sc->proj;
    if (!bi_bool(a, 2))
        m3_scene_clear(&I->rs, d->sc);
    return val_nil();
}

void bi_3d_warn_unrendered(Interp *I)
{
    Bi3D *d = I->d3;
    if (!d || d->unrendered == 0 || !d->last_add || !d->last_src)
        return;
    diag_warning(stderr, d->last_src, d->last_add->loc,
                 "%d solid%s added and never drawn: solids wait in the scene until render() "
                 "draws them (call render() after adding them)",
                 d->unrendered, d->unrendered == 1 ? " was" : "s were");
    d->unrendered = 0;
}

static Value bi_clear_scene(Interp *I, BiArgs *a)
{
    (void)a;
    bi_3d_state(I)->unrendered = 0;
    m3_scene_clear(&I->rs, bi_3d_state(I)->sc);
    return val_nil();
}

/* stats(): the counts of the last render as a record. */
static Value bi_stats(Interp *I, BiArgs *a)
{
    (void)a;
    Bi3D *d = bi_3d_state(I);
    static const char *const names[] = {
        "method",     "faces_in",    "faces_culled", "faces_clipped", "faces_outside",
        "polygons",   "triangles",   "pixels_written", "depth_tests", "spans",
        "lines",      "sort_tests",  "reorders",     "unresolved",    "splits",
        "bsp_nodes"};
    const M3Stats *s = &d->sc->stats;
    const long long n[] = {s->faces_in,  s->faces_culled,   s->faces_clipped, s->faces_outside,
                           s->polygons,  s->triangles,      s->pixels_written, s->depth_tests,
                           s->spans,     s->lines,          s->sort_tests,    s->reorders,
                           s->unresolved, s->splits,        s->bsp_nodes};
    enum { NF = sizeof names / sizeof *names };
    Value v[NF];
    v[0] = d->rendered ? val_cstr(I, d->method) : val_nil();
    for (int k = 1; k < NF; k++)
        v[k] = val_num((double)n[k - 1]);
    return val_record(I, NF, names, v);
}

/* The distance along the view axis of window depth z (0 near .. 1 far)
 * under projection p: perspective depth is hyperbolic in the distance,
 * parallel depth linear. */
static double view_distance(const M3Projection *p, double z)
{
    if (p->kind != M3_PROJ_PERSPECTIVE)
        return z;
    double n = p->near, f = p->far;
    return 2 * f * n / ((f + n) - (2 * z - 1) * (f - n));
}

/* The part of the depth buffer the last render drew (its viewport, inside
 * the canvas): *x, *y its corner; false when nothing of it is on the canvas. */
static bool depth_rect(const Bi3D *d, int *x, int *y, int *w, int *h)
{
    int x0 = d->rx < 0 ? 0 : d->rx, y0 = d->ry < 0 ? 0 : d->ry;
    int x1 = d->rx + d->rw, y1 = d->ry + d->rh;
    x1 = x1 > d->sc->dw ? d->sc->dw : x1;
    y1 = y1 > d->sc->dh ? d->sc->dh : y1;
    *x = x0, *y = y0, *w = x1 - x0, *h = y1 - y0;
    return *w > 0 && *h > 0;
}

/* The last render's depth buffer over its viewport as a gray image: the
 * nearest distance in it white, the farthest gray 48, linear in the
 * distance from the eye (so a perspective scene is not all but white);
 * black where nothing was drawn. Fails before a render. */
static RsImage *depth_rgba(Interp *I, int *ox, int *oy)
{
    Bi3D *d = bi_3d_state(I);
    int x0, y0, w, h;
    if (!d->sc->depth || !d->rendered)
        bi_error(I, "nothing has been rendered yet (call render() first)");
    if (!depth_rect(d, &x0, &y0, &w, &h))
        bi_error(I, "the last render's viewport lies outside the canvas");
    double lo = INFINITY, hi = -INFINITY;
    for (int y = y0; y < y0 + h; y++)
        for (int x = x0; x < x0 + w; x++) {
            float z = d->sc->depth[(size_t)y * d->sc->dw + x];
            double v = isfinite(z) ? view_distance(&d->rproj, z) : NAN;
            lo = v < lo ? v : lo;
            hi = v > hi ? v : hi;
        }
    static const uint8_t black[4] = {0, 0, 0, 255};
    RsImage *im = rs_image_new(&I->rs, w, h, black);
    if (!im)
        bi_3d_fail(I, RS_ERR);
    double range = hi > lo ? hi - lo : 1.0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            float z = d->sc->depth[(size_t)(y0 + y) * d->sc->dw + x0 + x];
            if (!isfinite(z))
                continue;
            double g = 255 - (255 - 48) * (view_distance(&d->rproj, z) - lo) / range;
            uint8_t *p = rs_px(im, x, y);
            p[0] = p[1] = p[2] = (uint8_t)(g < 48 ? 48 : g > 255 ? 255 : floor(g + 0.5));
        }
    *ox = x0, *oy = y0;
    return im;
}

static Value bi_depth_image(Interp *I, BiArgs *a)
{
    (void)a;
    int x, y;
    return bi_image_from_rgba(I, depth_rgba(I, &x, &y));
}

/* show("depth"): the depth image drawn over the current layer where the
 * last render drew (called by the image domain's show(), which also shows
 * hidden layers). */
Value bi_3d_show_depth(Interp *I, BiArgs *a)
{
    (void)a;
    RsCanvas cv;
    interp_canvas(I, &cv);
    int ox, oy;
    RsImage *im = depth_rgba(I, &ox, &oy);
    int rc = RS_OK;
    for (int y = 0; y < im->h && rc == RS_OK; y++) {
        const uint8_t *row = im->px + (size_t)y * im->stride;
        for (int x = 0; x < im->w; x++) {
            RsPaint p = rs_paint_rgba(row + 4 * x, RS_OP_COPY);
            rs_plot(&cv, ox + x, oy + y, &p);
        }
        rc = rs_tick(&I->rs, (uint64_t)im->w);
    }
    rs_image_free(&I->rs, im);
    if (rc != RS_OK)
        bi_3d_fail(I, rc);
    return val_nil();
}

/* {====== Tables ======} */

#define COLORS "colors:list?"

const Builtin bi_3d_table[] = {
    /* solids */
    {"cube", bi_cube, "size:num=2, " COLORS,
     "Add a cube with edges of length size, centred at the origin (colors: a colour per face)."},
    {"box", bi_box, "w:num=2, h:num?, d:num?, " COLORS,
     "Add a box w x h x d (along x, y, z; h defaults to w, d to h) centred at the origin."},
    {"cone", bi_cone, "r:num=1, h:num=2, segments:int=32, " COLORS,
     "Add a cone along the y axis: base radius r at y = -h/2, apex at +h/2."},
    {"frustum", bi_frustum, "r1:num=1, r2:num=0.5, h:num=2, segments:int=32, " COLORS,
     "Add a cone frustum along y: bottom radius r1 at y = -h/2, top radius r2 at +h/2."},
    {"cylinder", bi_cylinder, "r:num=1, h:num=2, segments:int=32, " COLORS,
     "Add a cylinder of radius r along the y axis, from y = -h/2 to +h/2."},
    {"sphere", bi_sphere, "r:num=1, segments:int=24, rings:int=16, " COLORS,
     "Add a UV sphere: segments around the y axis, rings from pole to pole."},
    {"pyramid", bi_pyramid, "r:num=1, h:num=2, sides:int=4, " COLORS,
     "Add a pyramid: a regular sides-gon base of circumradius r at y = -h/2, apex at +h/2."},
    {"prism", bi_prism, "r:num=1, h:num=2, sides:int=6, " COLORS,
     "Add a regular prism of circumradius r along y, from y = -h/2 to +h/2."},
    {"torus", bi_torus, "r:num=1, tube:num=0.4, segments:int=32, rings:int=16, " COLORS,
     "Add a torus about the y axis: ring radius r, tube radius tube."},
    {"plane", bi_plane, "w:num=2, d:num=2, " COLORS,
     "Add a flat w x d rectangle in the xz plane facing +y (one face)."},
    {"grid", bi_grid, "w:num=2, d:num=2, nx:int=8, nz:int=8, " COLORS,
     "Add a flat w x d grid of nx by nz quads in the xz plane facing +y."},
    /* meshes */
    {"mesh", bi_mesh, "vertices:list, faces:list",
     "A mesh from a list of (x, y, z) and a list of faces (0-based indices, counter-clockwise "
     "seen from outside)."},
    {"load_obj", bi_load_obj, "path:str, triangulate:bool=true, max_faces:int?",
     "Load a Wavefront OBJ file as a mesh (polygons triangulated, normals computed)."},
    {"solid", bi_solid, "mesh:native, " COLORS,
     "Add a mesh to the scene with the current transform, fill and style."},
    {"mesh_info", bi_mesh_info, "mesh:native",
     "{vertices, faces, open_edges, inconsistent, closed} of a mesh."},
    /* style */
    {"style", bi_style, "style:str",
     "How solids draw: \"filled\", \"wireframe\" or \"outlined\" (filled, edges drawn)."},
    {"outline", bi_outline, "color:color",
     "Edge and wireframe colour of solids (a filled style becomes \"outlined\")."},
    {"shading", bi_shading, "mode:str",
     "\"flat\" (Lambert, light at the eye, plus ambient; the default) or \"none\" (exact fill "
     "colours)."},
    /* camera */
    {"camera", bi_camera, "eye:point3?, at:point3?, up:point3?, fit:bool=false",
     "Place the camera at eye, looking towards at (default the origin), with up (default +y); "
     "fit: true looks at the centre of the solids added so far, from eye's direction, close "
     "enough that they fill the view."},
    {"perspective", bi_perspective, "fov:num=45, near:num=0.1, far:num=100",
     "Perspective projection; fov is the vertical angle in degrees (as in OpenGL)."},
    {"orthographic", bi_orthographic,
     "view:str?, height:num?, near:num=-100, far:num=100",
     "Parallel projection from a view \"front\", \"top\", \"side\" or \"isometric\" (default: "
     "the camera as it is); height in world units."},
    {"isometric", bi_isometric, "height:num?, near:num=-100, far:num=100",
     "Isometric parallel projection (the camera along (1, 1, 1) from the target)."},
    {"oblique", bi_oblique,
     "kind:str=\"cavalier\", angle:num=45, factor:num?, height:num?, near:num=-100, "
     "far:num=100",
     "Oblique projection from the front: \"cavalier\" (depth at full length) or \"cabinet\" "
     "(half), receding at angle degrees counter-clockwise from +x."},
    {"viewport", bi_viewport, "x:int?, y:int?, w:int?, h:int?",
     "Render into the canvas rectangle x, y, w, h (viewport(): the whole canvas)."},
    /* rendering */
    {"render", bi_render, "hsr:str=\"zbuffer\", shading:str?, keep:bool=false",
     "Draw the scene into the current layer with a hidden-surface method (none, backface, "
     "zbuffer, scanline, painter, bsp, backface+METHOD); then empty it unless keep: true."},
    {"clear_scene", bi_clear_scene, "",
     "Remove every solid from the scene (camera, projection and viewport stay)."},
    {"stats", bi_stats, "",
     "The counts of the last render: {method, faces_in, faces_culled, pixels_written, "
     "depth_tests, spans, ...}."},
    {"depth_image", bi_depth_image, "",
     "The last render's depth buffer over its viewport as a gray image: white nearest, gray 48 "
     "farthest (linear in the distance from the eye), black where nothing was drawn."},
    {NULL, NULL, NULL, NULL},
};

const BiConst bi_3d_consts[] = {
    {NULL, {0}, NULL},
};
