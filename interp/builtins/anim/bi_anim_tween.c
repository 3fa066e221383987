/* bi_anim_tween: easing, tweens, keyframes and motion paths on
 * runtime/anim/anim.h. Tweens work on numbers, colours (RGBA channels), points
 * and lists (element by element: a polygon morphs into another) and
 * transforms, which are decomposed into translation, rotation, scale and
 * shear so that a turning shape keeps its size half-way (a matrix tweened
 * entry by entry shrinks). */
#include "bi_anim.h"

#include "anim/anim.h"
#include "eval.h"
#include "xmath.h"

#include <math.h>
#include <string.h>

/* {====== Easing ======} */

typedef enum { EZ_CURVE, EZ_BEZIER, EZ_FN } EasingKind;

typedef struct Easing {
    EasingKind kind;
    AnEase curve;
    double bz[4];      /* cubic-bezier(x1, y1, x2, y2) */
    Value fn;          /* a function of t (on the caller's stack: an argument) */
} Easing;

/* A curve by name; a family alone ("bounce") means its -out form, as in
 * GSAP. Returns RS_OK or RS_ERR with the runtime's reason. */
static int parse_curve(Interp *I, const char *name, AnEase *out)
{
    static const char *const families[] = {"quad", "cubic", "quart", "quint", "sine",
                                           "expo", "circ", "back", "elastic", "bounce"};
    if (an_ease_parse(&I->rs, name, out) == RS_OK)
        return RS_OK;
    for (size_t i = 0; i < sizeof families / sizeof *families; i++)
        if (strcmp(name, families[i]) == 0) {
            char full[32];
            snprintf(full, sizeof full, "%s-out", name);
            return an_ease_parse(&I->rs, full, out);
        }
    return RS_ERR;
}

static bool bezier_of(Value v, double bz[4])
{
    const Value *it = val_is(v, OBJ_TUPLE) ? AS_TUPLE(v)->items
                      : val_is(v, OBJ_LIST) ? AS_LIST(v)->items : NULL;
    int n = val_is(v, OBJ_TUPLE) ? AS_TUPLE(v)->len : val_is(v, OBJ_LIST) ? AS_LIST(v)->len : 0;
    if (!it || n != 4)
        return false;
    for (int i = 0; i < 4; i++) {
        if (it[i].type != VAL_NUM || !isfinite(it[i].as.num))
            return false;
        bz[i] = it[i].as.num;
    }
    return true;
}

/* The easing named by v (argument i of the call, for messages). */
static void easing_of(Interp *I, BiArgs *a, int i, Value v, Easing *e)
{
    memset(e, 0, sizeof *e);
    if (val_is(v, OBJ_STR)) {
        if (parse_curve(I, AS_STR(v)->chars, &e->curve) != RS_OK)
            bi_arg_error(I, a, i, "%s", I->rs.err);
        e->kind = EZ_CURVE;
    } else if (val_is(v, OBJ_FN) || val_is(v, OBJ_BUILTIN)) {
        e->kind = EZ_FN;
        e->fn = v;
    } else if (bezier_of(v, e->bz)) {
        e->kind = EZ_BEZIER;
    } else {
        bi_arg_error(I, a, i, "easing must be a name such as \"quad-in-out\", a cubic-bezier "
                     "(x1, y1, x2, y2) or a function, got %s", val_type_name(v));
    }
}

/* Eased progress of t, clamped to [0, 1] first (NaN as 0). A function may
 * run user code (and so a collection): call this before building values. */
static double easing_apply(Interp *I, const Easing *e, double t)
{
    t = isnan(t) ? 0 : t < 0 ? 0 : t > 1 ? 1 : t;
    if (e->kind == EZ_CURVE)
        return an_ease(e->curve, t);
    if (e->kind == EZ_BEZIER)
        return an_cubic_bezier(e->bz[0], e->bz[1], e->bz[2], e->bz[3], t);
    Value tv = val_num(t);
    Value r = ev_call_value(I, e->fn, &tv, 1, I->cur_call);
    if (r.type != VAL_NUM || !isfinite(r.as.num))
        bi_error(I, "the easing function must return a finite number, got %s", val_type_name(r));
    return r.as.num;
}

Value bi_anim_ease(Interp *I, BiArgs *a)
{
    Easing e;
    easing_of(I, a, 1, a->v[1], &e);
    return val_num(easing_apply(I, &e, bi_num(a, 0)));
}

/* {====== Transforms: decompose, tween, recompose ======} */

/* 2D affine: M = T(tx, ty) * R(rot) * [[sx, sh], [0, sy]] (rot in degrees). */
typedef struct Dec2 {
    double tx, ty, rot, sx, sy, sh;
} Dec2;

static void dec2(const double *m, Dec2 *d)
{
    d->tx = m[2], d->ty = m[5];
    d->sx = hypot(m[0], m[3]);
    d->rot = d->sx > 0 ? xm_deg(atan2(m[3], m[0])) : 0;
    double c = xm_cosd(d->rot), s = xm_sind(d->rot);
    d->sh = c * m[1] + s * m[4];
    d->sy = -s * m[1] + c * m[4];
}

static void rec2(const Dec2 *d, double *m)
{
    double c = xm_cosd(d->rot), s = xm_sind(d->rot);
    double out[9] = {c * d->sx, c * d->sh - s * d->sy, d->tx, s * d->sx, s * d->sh + c * d->sy,
                     d->ty, 0, 0, 1};
    memcpy(m, out, sizeof out);
}

static double lerp(double a, double b, double k)
{
    return k == 0 ? a : k == 1 ? b : a + (b - a) * k;
}

/* The rotation goes the short way round (at most 180 degrees). */
static void tween2(const double *a, const double *b, double k, double *out)
{
    Dec2 da, db, d;
    dec2(a, &da);
    dec2(b, &db);
    double turn = fmod(db.rot - da.rot, 360);
    turn = turn > 180 ? turn - 360 : turn <= -180 ? turn + 360 : turn;
    d.rot = da.rot + turn * k;
    d.tx = lerp(da.tx, db.tx, k), d.ty = lerp(da.ty, db.ty, k);
    d.sx = lerp(da.sx, db.sx, k), d.sy = lerp(da.sy, db.sy, k), d.sh = lerp(da.sh, db.sh, k);
    rec2(&d, out);
}

/* 3D affine: M = T * Q * U, Q a rotation (as a unit quaternion), U upper
 * triangular (scales on the diagonal, shears above). False when the
 * matrix is singular or projective. */
typedef struct Dec3 {
    double t[3], q[4], u[6]; /* u: u00 u01 u02 u11 u12 u22 */
} Dec3;

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Quaternion (w, x, y, z) of a rotation matrix given by its columns. */
static void quat_of(const double c[3][3], double q[4])
{
    double m00 = c[0][0], m11 = c[1][1], m22 = c[2][2];
    double tr = m00 + m11 + m22;
    /* R[i][j] = c[j][i] */
    if (tr > 0) {
        double s = sqrt(tr + 1) * 2;
        q[0] = s / 4, q[1] = (c[1][2] - c[2][1]) / s, q[2] = (c[2][0] - c[0][2]) / s,
        q[3] = (c[0][1] - c[1][0]) / s;
    } else if (m00 > m11 && m00 > m22) {
        double s = sqrt(1 + m00 - m11 - m22) * 2;
        q[0] = (c[1][2] - c[2][1]) / s, q[1] = s / 4, q[2] = (c[1][0] + c[0][1]) / s,
        q[3] = (c[2][0] + c[0][2]) / s;
    } else if (m11 > m22) {
        double s = sqrt(1 + m11 - m00 - m22) * 2;
        q[0] = (c[2][0] - c[0][2]) / s, q[1] = (c[1][0] + c[0][1]) / s, q[2] = s / 4,
        q[3] = (c[2][1] + c[1][2]) / s;
    } else {
        double s = sqrt(1 + m22 - m00 - m11) * 2;
        q[0] = (c[0][1] - c[1][0]) / s, q[1] = (c[2][0] + c[0][2]) / s,
        q[2] = (c[2][1] + c[1][2]) / s, q[3] = s / 4;
    }
}

static bool dec3(const double *m, Dec3 *d)
{
    if (m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1)
        return false;
    double c[3][3];
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 3; i++)
            c[j][i] = m[4 * i + j];
    /* Gram-Schmidt on the columns: c = Q U */
    double *u = d->u;
    u[0] = sqrt(dot3(c[0], c[0]));
    if (!(u[0] > 1e-12))
        return false;
    for (int i = 0; i < 3; i++)
        c[0][i] /= u[0];
    u[1] = dot3(c[0], c[1]);
    for (int i = 0; i < 3; i++)
        c[1][i] -= u[1] * c[0][i];
    u[3] = sqrt(dot3(c[1], c[1]));
    if (!(u[3] > 1e-12))
        return false;
    for (int i = 0; i < 3; i++)
        c[1][i] /= u[3];
    u[2] = dot3(c[0], c[2]);
    u[4] = dot3(c[1], c[2]);
    for (int i = 0; i < 3; i++)
        c[2][i] -= u[2] * c[0][i] + u[4] * c[1][i];
    u[5] = sqrt(dot3(c[2], c[2]));
    if (!(u[5] > 1e-12))
        return false;
    for (int i = 0; i < 3; i++)
        c[2][i] /= u[5];
    double cross[3] = {c[1][1] * c[2][2] - c[1][2] * c[2][1], c[1][2] * c[2][0] - c[1][0] * c[2][2],
                       c[1][0] * c[2][1] - c[1][1] * c[2][0]};
    if (dot3(c[0], cross) < 0) { /* a reflection: keep Q a rotation, flip the last scale */
        for (int i = 0; i < 3; i++)
            c[2][i] = -c[2][i];
        u[5] = -u[5];
    }
    quat_of(c, d->q);
    d->t[0] = m[3], d->t[1] = m[7], d->t[2] = m[11];
    return true;
}

/* Spherical interpolation of unit quaternions, the short way. */
static void slerp(const double *a, const double *b0, double k, double *out)
{
    double b[4] = {b0[0], b0[1], b0[2], b0[3]};
    double cosw = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (cosw < 0) {
        for (int i = 0; i < 4; i++)
            b[i] = -b[i];
        cosw = -cosw;
    }
    double ka = 1 - k, kb = k;
    if (cosw < 0.9995) {
        double w = acos(cosw), s = sin(w);
        ka = sin((1 - k) * w) / s;
        kb = sin(k * w) / s;
    }
    double len = 0;
    for (int i = 0; i < 4; i++) {
        out[i] = ka * a[i] + kb * b[i];
        len += out[i] * out[i];
    }
    len = sqrt(len);
    for (int i = 0; i < 4; i++)
        out[i] /= len;
}

static void rec3(const Dec3 *d, double *m)
{
    double w = d->q[0], x = d->q[1], y = d->q[2], z = d->q[3];
    double r[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                   2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                   2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)};
    const double *u = d->u;
    double uu[9] = {u[0], u[1], u[2], 0, u[3], u[4], 0, 0, u[5]}, l[9];
    ev_mat_mul(3, r, uu, l);
    double out[16] = {l[0], l[1], l[2], d->t[0], l[3], l[4], l[5], d->t[1],
                      l[6], l[7], l[8], d->t[2], 0,    0,    0,    1};
    memcpy(m, out, sizeof out);
}

static void tween3(const double *a, const double *b, double k, double *out)
{
    Dec3 da, db, d;
    if (!dec3(a, &da) || !dec3(b, &db)) { /* singular or projective: entry by entry */
        for (int i = 0; i < 16; i++)
            out[i] = lerp(a[i], b[i], k);
        return;
    }
    for (int i = 0; i < 3; i++)
        d.t[i] = lerp(da.t[i], db.t[i], k);
    for (int i = 0; i < 6; i++)
        d.u[i] = lerp(da.u[i], db.u[i], k);
    slerp(da.q, db.q, k, d.q);
    rec3(&d, out);
}

static Value tween_xform(Interp *I, ObjXform *a, ObjXform *b, double k)
{
    if (a->dim != b->dim)
        bi_error(I, "cannot tween a %dD transform and a %dD transform", a->dim, b->dim);
    if (k == 0 || k == 1) {
        ObjXform *src = k == 0 ? a : b;
        Value v = val_xform(I, src->dim, src->m);
        AS_XFORM(v)->uniform = src->uniform;
        return v;
    }
    double m[16];
    bool projective = a->dim == 2 && (a->m[6] != 0 || a->m[7] != 0 || a->m[8] != 1 ||
                                      b->m[6] != 0 || b->m[7] != 0 || b->m[8] != 1);
    if (projective)
        for (int i = 0; i < 9; i++)
            m[i] = lerp(a->m[i], b->m[i], k);
    else if (a->dim == 2)
        tween2(a->m, b->m, k, m);
    else
        tween3(a->m, b->m, k, m);
    Value v = val_xform(I, a->dim, m);
    AS_XFORM(v)->uniform = a->uniform && b->uniform;
    return v;
}

/* {====== Tweening values ======} */

static Color tween_color(Color a, Color b, double k)
{
    if (k == 0)
        return a;
    if (k == 1)
        return b;
    uint8_t ca[4] = {a.r, a.g, a.b, a.a}, cb[4] = {b.r, b.g, b.b, b.a}, o[4];
    for (int i = 0; i < 4; i++) {
        double v = floor(ca[i] + (double)(cb[i] - ca[i]) * k + 0.5);
        o[i] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
    }
    bool same = memcmp(ca, cb, 4) == 0 && a.index == b.index;
    Color c = {o[0], o[1], o[2], o[3], same ? a.index : COLOR_RGB};
    return c;
}

static Value tween_value(Interp *I, Value a, Value b, double k, int depth);

/* "a number", "an image": a type name with its article. */
static const char *a_type(Value v, char *buf, size_t cap)
{
    const char *n = val_type_name(v);
    snprintf(buf, cap, "%s %s", strchr("aeiou", n[0]) ? "an" : "a", n);
    return buf;
}

/* Lists and tuples item by item (the result has a's kind). */
static Value tween_seq(Interp *I, Value a, Value b, double k, int depth)
{
    bool tuple = val_is(a, OBJ_TUPLE);
    int na = tuple ? AS_TUPLE(a)->len : AS_LIST(a)->len;
    int nb = val_is(b, OBJ_TUPLE) ? AS_TUPLE(b)->len : AS_LIST(b)->len;
    char ta[32], tb[32];
    if (na != nb)
        bi_error(I, "cannot tween %s of %d items and %s of %d", a_type(a, ta, sizeof ta), na,
                 a_type(b, tb, sizeof tb), nb);
    Value out = tuple ? val_tuple(I, na) : val_list(I, na);
    interp_push(I, out);
    for (int i = 0; i < na; i++) {
        Value ai = tuple ? AS_TUPLE(a)->items[i] : AS_LIST(a)->items[i];
        Value bi = val_is(b, OBJ_TUPLE) ? AS_TUPLE(b)->items[i] : AS_LIST(b)->items[i];
        interp_tick(I, 1); /* shared sublists make the work grow faster than the depth */
        Value v = tween_value(I, ai, bi, k, depth + 1);
        if (tuple)
            AS_TUPLE(out)->items[i] = v;
        else
            val_list_push(I, AS_LIST(out), v);
    }
    interp_popn(I, 1);
    return out;
}

static bool is_seq(Value v)
{
    return val_is(v, OBJ_TUPLE) || val_is(v, OBJ_LIST);
}

static Value tween_value(Interp *I, Value a, Value b, double k, int depth)
{
    if (depth > 64)
        bi_error(I, "values nested too deeply to tween");
    if (a.type == VAL_NUM && b.type == VAL_NUM)
        return val_num(lerp(a.as.num, b.as.num, k));
    if (a.type == VAL_COLOR && b.type == VAL_COLOR)
        return val_color(tween_color(a.as.color, b.as.color, k));
    if (val_is(a, OBJ_XFORM) && val_is(b, OBJ_XFORM))
        return tween_xform(I, AS_XFORM(a), AS_XFORM(b), k);
    if (is_seq(a) && is_seq(b))
        return tween_seq(I, a, b, k, depth);
    char ta[32], tb[32];
    bi_error(I, "cannot tween %s and %s (both must be numbers, colors, points, lists or "
             "transforms)", a_type(a, ta, sizeof ta), a_type(b, tb, sizeof tb));
}

Value bi_anim_tween(Interp *I, BiArgs *a)
{
    Easing e;
    easing_of(I, a, 3, a->v[3], &e);
    double k = easing_apply(I, &e, bi_num(a, 2));
    return tween_value(I, a->v[0], a->v[1], k, 0);
}

/* {====== Keyframes ======} */

/* Item i of the keys list as (time, value, ease or nil). */
static void key_item(Interp *I, BiArgs *a, int i, double *time, Value *v, Value *ease)
{
    Value it = AS_LIST(a->v[1])->items[i];
    const Value *p = val_is(it, OBJ_TUPLE) ? AS_TUPLE(it)->items
                     : val_is(it, OBJ_LIST) ? AS_LIST(it)->items : NULL;
    int n = val_is(it, OBJ_TUPLE) ? AS_TUPLE(it)->len : val_is(it, OBJ_LIST) ? AS_LIST(it)->len : 0;
    if (!p || n < 2 || n > 3 || p[0].type != VAL_NUM)
        bi_arg_error(I, a, 1, "key %d must be (time, value) or (time, value, easing), got %s",
                     i + 1, val_type_name(it));
    *time = p[0].as.num;
    *v = p[1];
    *ease = n == 3 ? p[2] : val_nil();
}

Value bi_anim_keys(Interp *I, BiArgs *a)
{
    ObjList *l = AS_LIST(a->v[1]);
    int n = l->len;
    if (n == 0)
        bi_arg_error(I, a, 1, "at least one key expected, got an empty list");
    double *times = bi_points_buffer(I, (size_t)n);
    Value v, ease;
    for (int i = 0; i < n; i++)
        key_item(I, a, i, &times[i], &v, &ease);
    if (an_keys_check(&I->rs, times, (size_t)n) != RS_OK)
        bi_arg_error(I, a, 1, "%s", I->rs.err);
    double t = bi_num(a, 0);
    int seg = -1; /* the last key at or before t */
    for (int i = 0; i < n && t >= times[i]; i++)
        seg = i;
    double t0, t1;
    Value v1;
    if (seg < 0 || seg == n - 1) {
        key_item(I, a, seg < 0 ? 0 : n - 1, &t0, &v, &ease);
        return v;
    }
    key_item(I, a, seg + 1, &t1, &v1, &ease);
    key_item(I, a, seg, &t0, &v, &ease);
    Easing e;
    easing_of(I, a, ease.type == VAL_NIL ? 2 : 1, ease.type == VAL_NIL ? a->v[2] : ease, &e);
    double k = easing_apply(I, &e, (t - t0) / (t1 - t0));
    /* the easing may have run user code: read the keys again */
    if (l->len != n)
        bi_error(I, "the keys list changed while the easing function ran");
    key_item(I, a, seg + 1, &t1, &v1, &ease);
    key_item(I, a, seg, &t0, &v, &ease);
    return tween_value(I, v, v1, k, 0);
}

/* {====== Motion paths ======} */

static void path_free(Interp *I, void *p)
{
    an_path_free(&I->rs, p);
}

static const NativeKind path_kind = {"motion path", path_free, NULL};

static AnPath *new_path(Interp *I, BiArgs *a, int i, bool bezier)
{
    int n;
    double *xy = bi_points(I, a, i, &n);
    AnPath *p = an_path_new(&I->rs, bezier ? AN_PATH_BEZIER : AN_PATH_POLYLINE, xy, (size_t)n);
    if (!p)
        bi_arg_error(I, a, i, "%s", I->rs.err);
    return p;
}

Value bi_anim_motion_path(Interp *I, BiArgs *a)
{
    AnPath *p = new_path(I, a, 0, bi_bool(a, 1));
    int n = val_is(a->v[0], OBJ_LIST) ? AS_LIST(a->v[0])->len : 1;
    interp_hold(I, p, path_free);
    Value v = val_native(I, &path_kind, p, (size_t)n * 24 + 64);
    interp_release(I);
    return v;
}

/* The point of argument 0 (a motion path or a list of points, taken as a
 * polyline) at fraction t. */
static void point_on(Interp *I, BiArgs *a, double t, AnPathPoint *pt)
{
    AnPath *p = val_native_data(a->v[0], &path_kind);
    if (p) {
        an_path_at(p, t, pt);
        return;
    }
    if (!val_is(a->v[0], OBJ_LIST))
        bi_arg_error(I, a, 0, "motion path or list of points expected, got %s",
                     val_type_name(a->v[0]));
    p = new_path(I, a, 0, false);
    an_path_at(p, t, pt);
    an_path_free(&I->rs, p);
}

Value bi_anim_path_point(Interp *I, BiArgs *a)
{
    AnPathPoint pt;
    point_on(I, a, bi_num(a, 1), &pt);
    return val_point(I, pt.x, pt.y);
}

Value bi_anim_path_angle(Interp *I, BiArgs *a)
{
    AnPathPoint pt;
    point_on(I, a, bi_num(a, 1), &pt);
    return val_num(xm_deg(atan2(pt.ty, pt.tx)));
}

Value bi_anim_path_length(Interp *I, BiArgs *a)
{
    AnPath *p = val_native_data(a->v[0], &path_kind);
    if (p)
        return val_num(an_path_length(p));
    if (!val_is(a->v[0], OBJ_LIST))
        bi_arg_error(I, a, 0, "motion path or list of points expected, got %s",
                     val_type_name(a->v[0]));
    p = new_path(I, a, 0, false);
    double len = an_path_length(p);
    an_path_free(&I->rs, p);
    return val_num(len);
}

Value bi_anim_along(Interp *I, BiArgs *a)
{
    AnPathPoint pt;
    point_on(I, a, bi_num(a, 1), &pt);
    double c = 1, s = 0;
    if (bi_bool(a, 2))
        c = pt.tx, s = pt.ty;
    double m[9] = {c, -s, pt.x, s, c, pt.y, 0, 0, 1};
    return val_xform(I, 2, m);
}
