/* bi_xform: 2D (3x3) and 3D (4x4) transforms as values.
 *
 * Matrices are textbook ones acting on column vectors, stored row-major;
 * a * b applies b first. 2D transforms act on the y-down screen, so the
 * textbook rotate(a) turns clockwise there for positive a (as in
 * Processing). A uniform scale(k) applies to 2D drawing and 3D solids alike;
 * every other transform is 2D or 3D by its arguments. */
#include "builtins/image/bi_img.h"
#include "builtins.h"
#include "eval.h"
#include "render3d/m3.h"
#include "xmath.h"

#include <math.h>
#include <string.h>

/* {====== Building values ======} */

static Value xf2(Interp *I, const double m[9])
{
    return val_xform(I, 2, m);
}

static Value xf3(Interp *I, const M3Mat4 *m)
{
    return val_xform(I, 3, &m->m[0][0]);
}

static void ident2(double m[9])
{
    static const double id[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    memcpy(m, id, sizeof id);
}

/* out = T(px, py) * m * T(-px, -py): m about the pivot. */
static void about_pivot(double m[9], double px, double py)
{
    double t[9], ti[9], tmp[9], out[9];
    ident2(t);
    ident2(ti);
    t[2] = px, t[5] = py, ti[2] = -px, ti[5] = -py;
    ev_mat_mul(3, m, ti, tmp);
    ev_mat_mul(3, t, tmp, out);
    memcpy(m, out, sizeof out);
}

/* The point argument i as (x, y) or (x, y, z); returns its dimension. */
static int point_arg(BiArgs *a, int i, double v[3])
{
    Value p = a->v[i];
    const Value *it = val_is(p, OBJ_TUPLE) ? AS_TUPLE(p)->items : AS_LIST(p)->items;
    int n = val_is(p, OBJ_TUPLE) ? AS_TUPLE(p)->len : AS_LIST(p)->len;
    v[2] = 0;
    for (int k = 0; k < n && k < 3; k++)
        v[k] = it[k].as.num;
    return n;
}

static void need_finite(Interp *I, BiArgs *a, int i)
{
    if (a->given[i] && a->v[i].type == VAL_NUM && !isfinite(a->v[i].as.num)) {
        char num[32];
        val_format_num(num, sizeof num, a->v[i].as.num);
        bi_arg_error(I, a, i, "finite number expected, got %s", num);
    }
}

static void check_all_finite(Interp *I, BiArgs *a)
{
    for (int i = 0; i < a->n; i++)
        need_finite(I, a, i);
}

/* {====== 2D and 3D constructors ======} */

/* translate(x, y) / translate((x, y)) in 2D; translate(x, y, z) or a 3D
 * point in 3D. */
static Value bi_translate(Interp *I, BiArgs *a)
{
    check_all_finite(I, a);
    double v[3] = {0, 0, 0};
    int dim;
    if (a->v[0].type == VAL_NUM) {
        if (!a->given[1])
            bi_arg_error(I, a, 1, "number expected, got no value (translate(x, y) or translate((x, y)))");
        v[0] = bi_num(a, 0);
        v[1] = bi_num(a, 1);
        dim = a->given[2] ? 3 : 2;
        v[2] = a->given[2] ? bi_num(a, 2) : 0;
    } else {
        if (a->given[1])
            bi_arg_error(I, a, 1, "give a point or numbers, not both");
        dim = point_arg(a, 0, v);
    }
    if (dim == 3) {
        M3Mat4 m = m3_translate(v[0], v[1], v[2]);
        return xf3(I, &m);
    }
    double m[9];
    ident2(m);
    m[2] = v[0];
    m[5] = v[1];
    return xf2(I, m);
}

/* scale(k) uniform (2D and 3D), scale(sx, sy) 2D, scale(sx, sy, sz) 3D,
 * optionally about a point. */
static Value bi_scale(Interp *I, BiArgs *a)
{
    check_all_finite(I, a);
    double c[3] = {0, 0, 0};
    int cdim = a->given[3] ? point_arg(a, 3, c) : 0;
    double sx = bi_num(a, 0), sy = a->given[1] ? bi_num(a, 1) : sx;
    bool three = a->given[2] || cdim == 3;
    if (three) {
        double sz = a->given[2] ? bi_num(a, 2) : (a->given[1] ? 1 : sx);
        M3Mat4 m = m3_scale_about(sx, sy, sz, m3_vec3(c[0], c[1], c[2]));
        return xf3(I, &m);
    }
    double m[9];
    ident2(m);
    m[0] = sx;
    m[4] = sy;
    if (cdim)
        about_pivot(m, c[0], c[1]);
    Value v = xf2(I, m);
    AS_XFORM(v)->uniform = !a->given[1] && !cdim;
    return v;
}

static void rotation2(double m[9], double deg)
{
    double c = xm_cosd(deg), s = xm_sind(deg);
    ident2(m);
    m[0] = c, m[1] = -s, m[3] = s, m[4] = c;
}

/* rotate(deg) about the origin, rotate(deg, around: (x, y)); with axis: a
 * 3D rotation about that axis (through around:, default the origin). */
static Value bi_rotate(Interp *I, BiArgs *a)
{
    check_all_finite(I, a);
    double p[3] = {0, 0, 0}, ax[3];
    int pdim = a->given[1] ? point_arg(a, 1, p) : 0;
    if (a->given[2] || pdim == 3) {
        if (!a->given[2])
            bi_arg_error(I, a, 1, "a 3D rotation needs axis: (x, y, z)");
        point_arg(a, 2, ax);
        M3Mat4 m;
        if (m3_rotate_axis(&I->rs, &m, bi_num(a, 0), m3_vec3(ax[0], ax[1], ax[2]),
                           m3_vec3(p[0], p[1], p[2])) != RS_OK)
            bi_arg_error(I, a, 2, "the axis must be a nonzero vector");
        return xf3(I, &m);
    }
    double m[9];
    rotation2(m, bi_num(a, 0));
    if (pdim)
        about_pivot(m, p[0], p[1]);
    return xf2(I, m);
}

static Value rotate_axis(Interp *I, BiArgs *a, M3Mat4 (*fn)(double))
{
    check_all_finite(I, a);
    M3Mat4 m = fn(bi_num(a, 0));
    if (a->given[1]) {
        double p[3];
        point_arg(a, 1, p);
        M3Mat4 t = m3_translate(p[0], p[1], p[2]), ti = m3_translate(-p[0], -p[1], -p[2]);
        M3Mat4 tmp = m3_mul(&m, &ti);
        m = m3_mul(&t, &tmp);
    }
    return xf3(I, &m);
}

static Value bi_rotate_x(Interp *I, BiArgs *a) { return rotate_axis(I, a, m3_rotate_x); }
static Value bi_rotate_y(Interp *I, BiArgs *a) { return rotate_axis(I, a, m3_rotate_y); }
static Value bi_rotate_z(Interp *I, BiArgs *a) { return rotate_axis(I, a, m3_rotate_z); }

/* Reflection about the line through p with unit direction (ux, uy). */
static void reflect_line(double m[9], double px, double py, double ux, double uy)
{
    ident2(m);
    m[0] = ux * ux - uy * uy;
    m[1] = 2 * ux * uy;
    m[3] = 2 * ux * uy;
    m[4] = uy * uy - ux * ux;
    about_pivot(m, px, py);
}

static bool reflect_named(const char *axis, double m[9])
{
    static const struct {
        const char *name;
        double m[4];
    } axes[] = {{"x", {1, 0, 0, -1}},  {"y", {-1, 0, 0, 1}},   {"origin", {-1, 0, 0, -1}},
                {"y=x", {0, 1, 1, 0}}, {"y=-x", {0, -1, -1, 0}}};
    for (size_t i = 0; i < sizeof axes / sizeof *axes; i++)
        if (strcmp(axis, axes[i].name) == 0) {
            ident2(m);
            m[0] = axes[i].m[0], m[1] = axes[i].m[1], m[3] = axes[i].m[2], m[4] = axes[i].m[3];
            return true;
        }
    return false;
}

static Value reflect_plane(Interp *I, BiArgs *a, const char *plane)
{
    static const char *const names[] = {"xy", "yz", "zx"};
    for (int k = 0; k < 3; k++)
        if (strcmp(plane, names[k]) == 0 || (k == 2 && strcmp(plane, "xz") == 0)) {
            M3Mat4 m = m3_reflect((M3Plane)k);
            return xf3(I, &m);
        }
    bi_arg_error(I, a, 3, "unknown plane '%s' (use \"xy\", \"yz\" or \"zx\")", plane);
}

/* reflect("x") / reflect(axis: "y=x"), reflect(p1, p2) about the line
 * through two points, reflect(plane: "xy") in 3D. */
static Value bi_reflect(Interp *I, BiArgs *a)
{
    if (a->given[3])
        return reflect_plane(I, a, bi_str(a, 3));
    double m[9];
    if (val_is(a->v[0], OBJ_STR) || a->given[2]) {
        const char *axis = a->given[2] ? bi_str(a, 2) : bi_str(a, 0);
        if (!reflect_named(axis, m))
            bi_arg_error(I, a, a->given[2] ? 2 : 0,
                         "unknown axis '%s' (use \"x\", \"y\", \"origin\", \"y=x\" or \"y=-x\")",
                         axis);
        return xf2(I, m);
    }
    if (!a->given[0] || !a->given[1])
        bi_error(I, "give an axis (\"x\", \"y\", \"origin\", \"y=x\", \"y=-x\") or two points on the line");
    double p[3], q[3];
    point_arg(a, 0, p);
    point_arg(a, 1, q);
    double dx = q[0] - p[0], dy = q[1] - p[1], len = hypot(dx, dy);
    if (!(len > 0) || !isfinite(len))
        bi_arg_error(I, a, 1, "the two points must be different (they define the line)");
    reflect_line(m, p[0], p[1], dx / len, dy / len);
    return xf2(I, m);
}

/* shear(shx, shy): x' = x + shx * (y - yref), y' = y + shy * (x - xref),
 * with the reference line through ref: (xref, yref) (default the origin). */
static Value bi_shear(Interp *I, BiArgs *a)
{
    check_all_finite(I, a);
    double r[3] = {0, 0, 0};
    if (a->given[2])
        point_arg(a, 2, r);
    double shx = bi_num(a, 0), shy = bi_num(a, 1);
    double m[9] = {1, shx, -shx * r[1], shy, 1, -shy * r[0], 0, 0, 1};
    return xf2(I, m);
}

/* shear3(xy:, xz:, yx:, yz:, zx:, zy:): x' = x + xy*y + xz*z, ... */
static Value bi_shear3(Interp *I, BiArgs *a)
{
    check_all_finite(I, a);
    M3Mat4 m = m3_identity();
    static const int rc[6][2] = {{0, 1}, {0, 2}, {1, 0}, {1, 2}, {2, 0}, {2, 1}};
    for (int k = 0; k < 6; k++)
        m.m[rc[k][0]][rc[k][1]] = bi_num(a, k);
    return xf3(I, &m);
}

/* {====== General matrices ======} */

static Value bi_identity(Interp *I, BiArgs *a)
{
    int dim = a->given[0] ? bi_int(I, a, 0) : 2;
    if (dim != 2 && dim != 3)
        bi_arg_error(I, a, 0, "dimension must be 2 or 3, got %d", dim);
    if (dim == 3) {
        M3Mat4 m = m3_identity();
        return xf3(I, &m);
    }
    double m[9];
    ident2(m);
    return xf2(I, m);
}

/* matrix([a, b, c], [d, e, f]) (the last row 0 0 1 implied) or all rows. */
static Value bi_matrix(Interp *I, BiArgs *a)
{
    int rows = a->nrest;
    if (rows < 2 || rows > 4)
        bi_error(I, "give 2 or 3 rows for a 2D matrix, 3 or 4 for a 3D one (got %d)", rows);
    int n = 0;
    for (int r = 0; r < rows; r++) {
        Value row = a->rest[r];
        if (!val_is(row, OBJ_LIST) && !val_is(row, OBJ_TUPLE))
            bi_error(I, "row %d must be a list of numbers, got %s", r + 1, val_type_name(row));
        int len = val_is(row, OBJ_LIST) ? AS_LIST(row)->len : AS_TUPLE(row)->len;
        if (r == 0)
            n = len;
        else if (len != n)
            bi_error(I, "row %d has %d numbers, row 1 has %d", r + 1, len, n);
    }
    int dim = n - 1;
    if ((dim != 2 && dim != 3) || rows < dim || rows > n)
        bi_error(I, "a %dx%d matrix is not a 2D (3x3) or 3D (4x4) transform", rows, n);
    double m[16] = {0};
    m[n * n - 1] = 1;
    for (int r = 0; r < rows; r++) {
        Value row = a->rest[r];
        const Value *it = val_is(row, OBJ_LIST) ? AS_LIST(row)->items : AS_TUPLE(row)->items;
        for (int c = 0; c < n; c++) {
            if (it[c].type != VAL_NUM || !isfinite(it[c].as.num))
                bi_error(I, "row %d, column %d must be a finite number", r + 1, c + 1);
            m[r * n + c] = it[c].as.num;
        }
    }
    return val_xform(I, dim, m);
}

static bool invert3(const double m[9], double out[9])
{
    double c0 = m[4] * m[8] - m[5] * m[7];
    double c1 = m[5] * m[6] - m[3] * m[8];
    double c2 = m[3] * m[7] - m[4] * m[6];
    double det = m[0] * c0 + m[1] * c1 + m[2] * c2;
    double scale = 0;
    for (int i = 0; i < 9; i++)
        scale = fmax(scale, fabs(m[i]));
    if (!(fabs(det) > 1e-12 * scale * scale * scale))
        return false;
    double adj[9] = {c0, m[2] * m[7] - m[1] * m[8], m[1] * m[5] - m[2] * m[4],
                     c1, m[0] * m[8] - m[2] * m[6], m[2] * m[3] - m[0] * m[5],
                     c2, m[1] * m[6] - m[0] * m[7], m[0] * m[4] - m[1] * m[3]};
    for (int i = 0; i < 9; i++)
        out[i] = adj[i] / det + 0.0;
    return true;
}

/* invert(m): the inverse transform; invert() with no argument inverts the
 * colours of the current layer (Photoshop's Image > Adjustments > Invert). */
static Value bi_invert(Interp *I, BiArgs *a)
{
    if (!a->given[0])
        return bi_img_invert(I, a);
    ObjXform *x = AS_XFORM(a->v[0]);
    if (x->dim == 2) {
        double m[9];
        if (!invert3(x->m, m))
            bi_arg_error(I, a, 0, "the transform cannot be inverted (its determinant is 0)");
        return xf2(I, m);
    }
    M3Mat4 in, out;
    memcpy(&in.m[0][0], x->m, sizeof in.m);
    if (m3_inverse(&I->rs, &in, &out) != RS_OK)
        bi_arg_error(I, a, 0, "the transform cannot be inverted (its determinant is 0)");
    return xf3(I, &out);
}

static Value bi_determinant(Interp *I, BiArgs *a)
{
    (void)I;
    ObjXform *x = AS_XFORM(a->v[0]);
    if (x->dim == 2) {
        const double *m = x->m;
        return val_num(m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                       m[2] * (m[3] * m[7] - m[4] * m[6]) + 0.0);
    }
    M3Mat4 in;
    memcpy(&in.m[0][0], x->m, sizeof in.m);
    return val_num(m3_det(&in) + 0.0);
}

/* apply(m, p) == m * p, for a point or a list of points. */
static Value bi_apply(Interp *I, BiArgs *a)
{
    return ev_binop(I, a->call, '*', a->v[0], a->v[1]);
}

/* The current 2D transform (transform()) or 3D model transform (transform(3)). */
static Value bi_transform(Interp *I, BiArgs *a)
{
    int dim = a->given[0] ? bi_int(I, a, 0) : 2;
    if (dim == 3)
        return val_xform(I, 3, I->gs.xf3);
    if (dim != 2)
        bi_arg_error(I, a, 0, "dimension must be 2 or 3, got %d", dim);
    return val_xform(I, 2, I->gs.xf);
}

/* The matrix entries as a list of rows. */
static Value bi_rows(Interp *I, BiArgs *a)
{
    ObjXform *x = AS_XFORM(a->v[0]);
    int n = x->dim + 1;
    Value out = val_list(I, n);
    interp_push(I, out);
    for (int r = 0; r < n; r++) {
        Value row = val_list(I, n);
        for (int c = 0; c < n; c++)
            AS_LIST(row)->items[c] = val_num(x->m[r * n + c]);
        AS_LIST(row)->len = n;
        AS_LIST(out)->items[r] = row;
        AS_LIST(out)->len = r + 1;
    }
    interp_popn(I, 1);
    return out;
}

/* {====== Transforms in effect ======} */

bool bi_makes_xform(const Builtin *b)
{
    static const char *const makers[] = {"translate", "scale", "rotate", "rotate_x", "rotate_y",
                                         "rotate_z", "reflect", "shear", "shear3", "matrix",
                                         "along", NULL};
    for (int i = 0; makers[i]; i++)
        if (strcmp(b->name, makers[i]) == 0)
            return true;
    return false;
}

/* "rotate_y(...) (line 3)": what set the transform, for messages. */
static void xform_source(const Ast *at, char *buf, size_t cap)
{
    const Ast *callee = at && at->kind == AST_CALL ? at->a : NULL;
    if (callee && callee->kind == AST_IDENT)
        snprintf(buf, cap, "%s(...) (line %d)", callee->str, at->loc.first_line);
    else if (at && at->kind == AST_IDENT)
        snprintf(buf, cap, "'%s' (line %d)", at->str, at->loc.first_line);
    else if (at)
        snprintf(buf, cap, "of line %d", at->loc.first_line);
    else
        snprintf(buf, cap, "in effect");
}

void bi_mixed_dims(Interp *I, bool solid)
{
    char src[160];
    if (solid) {
        xform_source(I->gs.xf2_at, src, sizeof src);
        bi_error(I, "the 2D transform %s does not apply to 3D: solids take 3D transforms "
                    "(rotate_z(deg) turns about z, translate(x, y, z), scale(sx, sy, sz)); end "
                    "the 2D transform first (a with block, or push() and pop())", src);
    }
    xform_source(I->gs.xf3_at, src, sizeof src);
    bi_error(I, "the 3D transform %s does not apply to 2D drawing, which takes 2D transforms "
                "(rotate(deg), translate(x, y), scale(sx, sy)); draw in 3D with solids and "
                "line3d(), or end the 3D transform first (a with block, or push() and pop())",
             src);
}

const Builtin bi_xform_table[] = {
    {"translate", bi_translate, "x:num|point|point3, y:num?, z:num?",
     "Translation by (x, y) in 2D, or (x, y, z) in 3D."},
    {"scale", bi_scale, "sx:num, sy:num?, sz:num?, around:point|point3?",
     "Scale: scale(k) uniformly (2D and 3D), scale(sx, sy) in 2D, scale(sx, sy, sz) in 3D; "
     "around: the fixed point."},
    {"rotate", bi_rotate, "deg:num, around:point|point3?, axis:point3?",
     "2D rotation by deg about the origin or around: a pivot (clockwise on the y-down screen: +x "
     "turns towards +y); with axis: a 3D rotation about that axis (right-hand rule)."},
    {"rotate_x", bi_rotate_x, "deg:num, around:point3?", "3D rotation about the x axis: counter-clockwise seen from +x (right-hand rule; +y turns "
     "towards +z)."},
    {"rotate_y", bi_rotate_y, "deg:num, around:point3?", "3D rotation about the y axis: counter-clockwise seen from +y (right-hand rule; +z turns "
     "towards +x)."},
    {"rotate_z", bi_rotate_z, "deg:num, around:point3?", "3D rotation about the z axis: counter-clockwise seen from +z (right-hand rule; +x turns "
     "towards +y)."},
    {"reflect", bi_reflect, "a:str|point?, b:point?, axis:str?, plane:str?",
     "Reflection about an axis (\"x\", \"y\", \"origin\", \"y=x\", \"y=-x\"), the line "
     "through two points, or (3D) a plane \"xy\", \"yz\", \"zx\"."},
    {"shear", bi_shear, "shx:num, shy:num=0, ref:point?",
     "2D shear x' = x + shx*(y - yref), y' = y + shy*(x - xref), reference line through ref."},
    {"shear3", bi_shear3, "xy:num=0, xz:num=0, yx:num=0, yz:num=0, zx:num=0, zy:num=0",
     "3D shear: x' = x + xy*y + xz*z, y' = y + yx*x + yz*z, z' = z + zx*x + zy*y."},
    {"identity", bi_identity, "dim:int=2", "The identity transform (2D or 3D)."},
    {"matrix", bi_matrix, "...", "A transform from its rows: matrix([a, b, c], [d, e, f]) in 2D."},
    {"invert", bi_invert, "m:xform?",
     "invert(m): the inverse transform (an error if it has none); invert(): invert the current layer's colours."},
    {"inverse", bi_invert, "m:xform", "Same as invert."},
    {"determinant", bi_determinant, "m:xform", "The determinant of the matrix."},
    {"apply", bi_apply, "m:xform, p:point|point3|list", "m * p: transform a point or a list of points."},
    {"transform", bi_transform, "dim:int=2", "The current 2D transform (or 3D model transform)."},
    {"rows", bi_rows, "m:xform", "The matrix as a list of rows of numbers."},
    {NULL, NULL, NULL, NULL},
};
