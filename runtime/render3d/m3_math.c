/* m3_math: vectors, 4x4 transforms, exact degree trig, view and projection
 * matrices (see m3.h for the conventions). */
#include "m3.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define M3_PI 3.14159265358979323846

M3Vec3 m3_vec3(double x, double y, double z)
{
    M3Vec3 v = {x, y, z};
    return v;
}

M3Vec3 m3_add(M3Vec3 a, M3Vec3 b) { return m3_vec3(a.x + b.x, a.y + b.y, a.z + b.z); }
M3Vec3 m3_sub(M3Vec3 a, M3Vec3 b) { return m3_vec3(a.x - b.x, a.y - b.y, a.z - b.z); }
M3Vec3 m3_mulv(M3Vec3 a, double s) { return m3_vec3(a.x * s, a.y * s, a.z * s); }
double m3_dot(M3Vec3 a, M3Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

M3Vec3 m3_cross(M3Vec3 a, M3Vec3 b)
{
    return m3_vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

double m3_length(M3Vec3 a) { return sqrt(m3_dot(a, a)); }

M3Vec3 m3_normalize(M3Vec3 a)
{
    double l = m3_length(a);
    return l > 0 && isfinite(l) ? m3_mulv(a, 1.0 / l) : m3_vec3(0, 0, 0);
}

bool m3_vec3_finite(M3Vec3 a) { return isfinite(a.x) && isfinite(a.y) && isfinite(a.z); }

/* sin of r degrees for r in [0, 90]: exact where the answer is known. */
static double sin_first_quadrant(double r)
{
    if (r == 0)
        return 0.0;
    if (r == 30)
        return 0.5;
    if (r == 45)
        return sqrt(0.5);
    if (r == 60)
        return sqrt(3.0) / 2;
    if (r == 90)
        return 1.0;
    if (r > 45) /* cos of the complement is better conditioned near 90 */
        return cos((90 - r) * (M3_PI / 180));
    return sin(r * (M3_PI / 180));
}

double m3_sin_deg(double deg)
{
    if (!isfinite(deg))
        return NAN;
    /* reduce to [0, 360) exactly (fmod is exact), then by quadrant; each
     * subtraction below is exact by Sterbenz's lemma */
    double r = fmod(deg, 360.0);
    if (r < 0)
        r += 360.0;
    if (r >= 360.0)
        r = 0;
    if (r <= 90)
        return sin_first_quadrant(r);
    if (r <= 180)
        return sin_first_quadrant(180 - r);
    if (r <= 270)
        return -sin_first_quadrant(r - 180);
    return -sin_first_quadrant(360 - r);
}

double m3_cos_deg(double deg)
{
    if (!isfinite(deg))
        return NAN;
    double r = fmod(deg, 360.0);
    if (r < 0)
        r += 360.0;
    if (r >= 360.0)
        r = 0;
    /* cos r = sin(90 - r), folded by quadrant */
    if (r <= 90)
        return sin_first_quadrant(90 - r);
    if (r <= 180)
        return -sin_first_quadrant(r - 90);
    if (r <= 270)
        return -sin_first_quadrant(270 - r);
    return sin_first_quadrant(r - 270);
}

M3Mat4 m3_identity(void)
{
    M3Mat4 m;
    memset(&m, 0, sizeof m);
    for (int i = 0; i < 4; i++)
        m.m[i][i] = 1.0;
    return m;
}

M3Mat4 m3_translate(double dx, double dy, double dz)
{
    M3Mat4 m = m3_identity();
    m.m[0][3] = dx;
    m.m[1][3] = dy;
    m.m[2][3] = dz;
    return m;
}

M3Mat4 m3_scale(double sx, double sy, double sz)
{
    M3Mat4 m = m3_identity();
    m.m[0][0] = sx;
    m.m[1][1] = sy;
    m.m[2][2] = sz;
    return m;
}

M3Mat4 m3_scale_about(double sx, double sy, double sz, M3Vec3 c)
{
    /* T(c) S T(-c): x' = sx*x + (1-sx)*cx */
    M3Mat4 m = m3_scale(sx, sy, sz);
    m.m[0][3] = c.x - sx * c.x;
    m.m[1][3] = c.y - sy * c.y;
    m.m[2][3] = c.z - sz * c.z;
    return m;
}

/* Rotation in the plane of axes i -> j (i to j is counter-clockwise). */
static M3Mat4 rotate_plane(int i, int j, double deg)
{
    M3Mat4 m = m3_identity();
    double c = m3_cos_deg(deg), s = m3_sin_deg(deg);
    m.m[i][i] = c;
    m.m[i][j] = -s;
    m.m[j][i] = s;
    m.m[j][j] = c;
    return m;
}

M3Mat4 m3_rotate_x(double deg) { return rotate_plane(1, 2, deg); } /* y -> z */
M3Mat4 m3_rotate_y(double deg) { return rotate_plane(2, 0, deg); } /* z -> x */
M3Mat4 m3_rotate_z(double deg) { return rotate_plane(0, 1, deg); } /* x -> y */

int m3_rotate_axis(RsCtx *ctx, M3Mat4 *out, double deg, M3Vec3 axis, M3Vec3 through)
{
    double l = m3_length(axis);
    if (!(l > 0) || !isfinite(l) || !m3_vec3_finite(through) || !isfinite(deg))
        return rs_fail(ctx, "rotate: the axis must be a nonzero vector");
    M3Vec3 u = m3_mulv(axis, 1.0 / l);
    double c = m3_cos_deg(deg), s = m3_sin_deg(deg), t = 1 - c;
    /* Rodrigues: R = c I + s [u]x + t u u^T */
    M3Mat4 r = m3_identity();
    double uu[3] = {u.x, u.y, u.z};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            r.m[i][j] = t * uu[i] * uu[j] + (i == j ? c : 0.0);
    r.m[0][1] -= s * u.z;
    r.m[0][2] += s * u.y;
    r.m[1][0] += s * u.z;
    r.m[1][2] -= s * u.x;
    r.m[2][0] -= s * u.y;
    r.m[2][1] += s * u.x;
    /* about the line through p: T(p) R T(-p), translation p - R p */
    M3Vec3 rp = m3_apply_dir(&r, through);
    r.m[0][3] = through.x - rp.x;
    r.m[1][3] = through.y - rp.y;
    r.m[2][3] = through.z - rp.z;
    *out = r;
    return RS_OK;
}

M3Mat4 m3_reflect(M3Plane plane)
{
    M3Mat4 m = m3_identity();
    int axis = plane == M3_PLANE_XY ? 2 : plane == M3_PLANE_YZ ? 0 : 1;
    m.m[axis][axis] = -1.0;
    return m;
}

M3Mat4 m3_shear(M3Shear which, double k)
{
    /* row = coordinate that changes, column = the one it follows */
    static const int rc[6][2] = {{0, 1}, {0, 2}, {1, 0}, {1, 2}, {2, 0}, {2, 1}};
    M3Mat4 m = m3_identity();
    if ((int)which >= 0 && (int)which < 6)
        m.m[rc[which][0]][rc[which][1]] = k;
    return m;
}

M3Mat4 m3_mul(const M3Mat4 *a, const M3Mat4 *b)
{
    M3Mat4 r;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double s = 0;
            for (int k = 0; k < 4; k++)
                s += a->m[i][k] * b->m[k][j];
            r.m[i][j] = s;
        }
    return r;
}

/* Determinant of the 3x3 minor without row skip_r and column skip_c. */
static double minor3(const M3Mat4 *m, int skip_r, int skip_c)
{
    double a[3][3];
    for (int i = 0, r = 0; i < 4; i++) {
        if (i == skip_r)
            continue;
        for (int j = 0, c = 0; j < 4; j++)
            if (j != skip_c)
                a[r][c++] = m->m[i][j];
        r++;
    }
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

double m3_det(const M3Mat4 *m)
{
    double d = 0;
    for (int j = 0; j < 4; j++)
        d += (j & 1 ? -1.0 : 1.0) * m->m[0][j] * minor3(m, 0, j);
    return d;
}

bool m3_mat_finite(const M3Mat4 *m)
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            if (!isfinite(m->m[i][j]))
                return false;
    return true;
}

/* Swap rows i and j of both halves of the elimination. */
static void swap_rows(double a[4][8], int i, int j)
{
    for (int k = 0; k < 8; k++) {
        double t = a[i][k];
        a[i][k] = a[j][k];
        a[j][k] = t;
    }
}

int m3_inverse(RsCtx *ctx, const M3Mat4 *m, M3Mat4 *out)
{
    if (!m3_mat_finite(m))
        return rs_fail(ctx, "matrix is singular");
    double a[4][8], big = 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            a[i][j] = m->m[i][j];
            a[i][j + 4] = i == j ? 1.0 : 0.0;
            big = fmax(big, fabs(a[i][j]));
        }
    for (int c = 0; c < 4; c++) {
        int p = c;
        for (int r = c + 1; r < 4; r++)
            if (fabs(a[r][c]) > fabs(a[p][c]))
                p = r;
        if (!(fabs(a[p][c]) > 1e-12 * big))
            return rs_fail(ctx, "matrix is singular");
        swap_rows(a, c, p);
        double inv = 1.0 / a[c][c];
        for (int k = 0; k < 8; k++)
            a[c][k] *= inv;
        for (int r = 0; r < 4; r++) {
            double f = a[r][c];
            if (r == c || f == 0)
                continue;
            for (int k = 0; k < 8; k++)
                a[r][k] -= f * a[c][k];
        }
    }
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            out->m[i][j] = a[i][j + 4];
    return RS_OK;
}

M3Vec4 m3_apply4(const M3Mat4 *m, M3Vec4 v)
{
    double in[4] = {v.x, v.y, v.z, v.w}, o[4];
    for (int i = 0; i < 4; i++)
        o[i] = m->m[i][0] * in[0] + m->m[i][1] * in[1] + m->m[i][2] * in[2] + m->m[i][3] * in[3];
    M3Vec4 r = {o[0], o[1], o[2], o[3]};
    return r;
}

M3Vec3 m3_apply_point(const M3Mat4 *m, M3Vec3 p)
{
    M3Vec4 q = {p.x, p.y, p.z, 1.0};
    M3Vec4 r = m3_apply4(m, q);
    if (r.w != 1.0 && r.w != 0.0)
        return m3_vec3(r.x / r.w, r.y / r.w, r.z / r.w);
    return m3_vec3(r.x, r.y, r.z);
}

M3Vec3 m3_apply_dir(const M3Mat4 *m, M3Vec3 v)
{
    return m3_vec3(m->m[0][0] * v.x + m->m[0][1] * v.y + m->m[0][2] * v.z,
                   m->m[1][0] * v.x + m->m[1][1] * v.y + m->m[1][2] * v.z,
                   m->m[2][0] * v.x + m->m[2][1] * v.y + m->m[2][2] * v.z);
}

M3Vec3 m3_apply_normal(const M3Mat4 *m, M3Vec3 n)
{
    /* the cofactor matrix of A is det(A) * inverse(A)^T: the inverse
     * transpose up to a positive factor once the sign of det(A) is applied
     * (a mirror maps an outward normal to the mirrored outward normal) */
    M3Vec3 c0 = m3_vec3(m->m[0][0], m->m[1][0], m->m[2][0]); /* columns of A */
    M3Vec3 c1 = m3_vec3(m->m[0][1], m->m[1][1], m->m[2][1]);
    M3Vec3 c2 = m3_vec3(m->m[0][2], m->m[1][2], m->m[2][2]);
    M3Vec3 r = m3_add(m3_add(m3_mulv(m3_cross(c1, c2), n.x), m3_mulv(m3_cross(c2, c0), n.y)),
                      m3_mulv(m3_cross(c0, c1), n.z));
    double det = m3_dot(c0, m3_cross(c1, c2));
    return m3_normalize(det < 0 ? m3_mulv(r, -1.0) : r);
}

int m3_mat_format(const M3Mat4 *m, char *buf, size_t n)
{
    char cell[4][4][32];
    int width = 1;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double v = m->m[i][j];
            int l = snprintf(cell[i][j], sizeof cell[i][j], "%g", v == 0 ? 0.0 : v);
            if (l > width)
                width = l;
        }
    char text[4 * (4 * 33 + 8)];
    size_t used = 0;
    for (int i = 0; i < 4; i++)
        used += (size_t)snprintf(text + used, sizeof text - used, "[ %*s %*s %*s %*s ]%s", width,
                                 cell[i][0], width, cell[i][1], width, cell[i][2], width,
                                 cell[i][3], i < 3 ? "\n" : "");
    return snprintf(buf, n, "%s", text);
}

int m3_look_at(RsCtx *ctx, M3Vec3 eye, M3Vec3 at, M3Vec3 up, M3Mat4 *out)
{
    if (!m3_vec3_finite(eye) || !m3_vec3_finite(at) || !m3_vec3_finite(up))
        return rs_fail(ctx, "camera: eye, target and up must be finite");
    M3Vec3 f = m3_sub(at, eye);
    if (f.x == 0 && f.y == 0 && f.z == 0)
        return rs_fail(ctx, "camera: eye and target are the same point");
    f = m3_normalize(f);
    M3Vec3 u0 = m3_normalize(up);
    M3Vec3 s = m3_cross(f, u0);
    if (!(m3_length(u0) > 0) || !(m3_length(s) > 1e-9))
        return rs_fail(ctx, "camera: up must be a nonzero vector not parallel to the view "
                            "direction");
    s = m3_normalize(s);
    M3Vec3 u = m3_cross(s, f);
    M3Mat4 m = m3_identity();
    M3Vec3 rows[3] = {s, u, m3_mulv(f, -1.0)};
    for (int i = 0; i < 3; i++) {
        m.m[i][0] = rows[i].x + 0.0; /* + 0.0 turns -0 into 0 */
        m.m[i][1] = rows[i].y + 0.0;
        m.m[i][2] = rows[i].z + 0.0;
        m.m[i][3] = 0.0 - m3_dot(rows[i], eye); /* no -0 */
    }
    *out = m;
    return RS_OK;
}

M3Mat4 m3_perspective(double fov, double aspect, double near, double far)
{
    M3Mat4 m;
    memset(&m, 0, sizeof m);
    double f = m3_cos_deg(fov / 2) / m3_sin_deg(fov / 2); /* cot(fov/2) */
    m.m[0][0] = f / aspect;
    m.m[1][1] = f;
    m.m[2][2] = (far + near) / (near - far);
    m.m[2][3] = 2 * far * near / (near - far);
    m.m[3][2] = -1.0;
    return m;
}

M3Mat4 m3_ortho(double l, double r, double b, double t, double near, double far)
{
    M3Mat4 m = m3_identity();
    m.m[0][0] = 2 / (r - l);
    m.m[1][1] = 2 / (t - b);
    m.m[2][2] = -2 / (far - near);
    m.m[0][3] = -(r + l) / (r - l);
    m.m[1][3] = -(t + b) / (t - b);
    m.m[2][3] = -(far + near) / (far - near);
    return m;
}
