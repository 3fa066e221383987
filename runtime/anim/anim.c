/* anim: easing curves, tweens, keyframes and arc-length paths. */
#include "anim.h"

#include <ctype.h>
#include <math.h>
#include <string.h>

#define AN_PI 3.14159265358979323846

/* {====== Easing curves ======}
 * Formulas: Robert Penner's easing equations (2001) in the form given on
 * easings.net; t is already in the open interval (0, 1) here. */

enum { MODE_IN = 0, MODE_OUT = 1, MODE_IN_OUT = 2 };

static double ipow(double x, int p)
{
    double r = 1.0;
    for (int i = 0; i < p; i++)
        r *= x;
    return r;
}

/* quad (p=2), cubic (3), quart (4), quint (5) */
static double ease_poly(int p, int mode, double t)
{
    switch (mode) {
    case MODE_IN: return ipow(t, p);
    case MODE_OUT: return 1.0 - ipow(1.0 - t, p);
    default:
        /* t < 1/2: 2^(p-1) t^p; else 1 - (-2t + 2)^p / 2 */
        return t < 0.5 ? ipow(2.0, p - 1) * ipow(t, p) : 1.0 - ipow(-2.0 * t + 2.0, p) / 2.0;
    }
}

static double ease_sine(int mode, double t)
{
    switch (mode) {
    case MODE_IN: return 1.0 - cos(t * AN_PI / 2.0);
    case MODE_OUT: return sin(t * AN_PI / 2.0);
    default: return -(cos(AN_PI * t) - 1.0) / 2.0;
    }
}

static double ease_expo(int mode, double t)
{
    switch (mode) {
    case MODE_IN: return exp2(10.0 * t - 10.0);
    case MODE_OUT: return 1.0 - exp2(-10.0 * t);
    default:
        return t < 0.5 ? exp2(20.0 * t - 10.0) / 2.0 : (2.0 - exp2(-20.0 * t + 10.0)) / 2.0;
    }
}

static double ease_circ(int mode, double t)
{
    switch (mode) {
    case MODE_IN: return 1.0 - sqrt(1.0 - t * t);
    case MODE_OUT: return sqrt(1.0 - (t - 1.0) * (t - 1.0));
    default:
        if (t < 0.5)
            return (1.0 - sqrt(1.0 - (2.0 * t) * (2.0 * t))) / 2.0;
        return (sqrt(1.0 - (-2.0 * t + 2.0) * (-2.0 * t + 2.0)) + 1.0) / 2.0;
    }
}

/* back: overshoot c1 = 1.70158 (10% overshoot), c3 = c1 + 1, c2 = c1 * 1.525 */
static double ease_back(int mode, double t)
{
    const double c1 = 1.70158, c2 = c1 * 1.525, c3 = c1 + 1.0;
    switch (mode) {
    case MODE_IN: return c3 * t * t * t - c1 * t * t;
    case MODE_OUT: return 1.0 + c3 * ipow(t - 1.0, 3) + c1 * ipow(t - 1.0, 2);
    default:
        if (t < 0.5)
            return (ipow(2.0 * t, 2) * ((c2 + 1.0) * 2.0 * t - c2)) / 2.0;
        return (ipow(2.0 * t - 2.0, 2) * ((c2 + 1.0) * (t * 2.0 - 2.0) + c2) + 2.0) / 2.0;
    }
}

/* elastic: period 1/3 (c4 = 2pi/3), in-out period 0.45 (c5 = 2pi/4.5) */
static double ease_elastic(int mode, double t)
{
    const double c4 = (2.0 * AN_PI) / 3.0, c5 = (2.0 * AN_PI) / 4.5;
    switch (mode) {
    case MODE_IN: return -exp2(10.0 * t - 10.0) * sin((t * 10.0 - 10.75) * c4);
    case MODE_OUT: return exp2(-10.0 * t) * sin((t * 10.0 - 0.75) * c4) + 1.0;
    default:
        if (t < 0.5)
            return -(exp2(20.0 * t - 10.0) * sin((20.0 * t - 11.125) * c5)) / 2.0;
        return (exp2(-20.0 * t + 10.0) * sin((20.0 * t - 11.125) * c5)) / 2.0 + 1.0;
    }
}

/* bounce-out: four parabolic arcs with n1 = 7.5625, d1 = 2.75 */
static double bounce_out(double t)
{
    const double n1 = 7.5625, d1 = 2.75;
    if (t < 1.0 / d1)
        return n1 * t * t;
    if (t < 2.0 / d1) {
        t -= 1.5 / d1;
        return n1 * t * t + 0.75;
    }
    if (t < 2.5 / d1) {
        t -= 2.25 / d1;
        return n1 * t * t + 0.9375;
    }
    t -= 2.625 / d1;
    return n1 * t * t + 0.984375;
}

static double ease_bounce(int mode, double t)
{
    switch (mode) {
    case MODE_IN: return 1.0 - bounce_out(1.0 - t);
    case MODE_OUT: return bounce_out(t);
    default:
        return t < 0.5 ? (1.0 - bounce_out(1.0 - 2.0 * t)) / 2.0
                       : (1.0 + bounce_out(2.0 * t - 1.0)) / 2.0;
    }
}

/* Bezier coordinate of a CSS timing curve: 3(1-u)^2 u p1 + 3(1-u) u^2 p2 + u^3. */
static double css_coord(double p1, double p2, double u)
{
    double v = 1.0 - u;
    return 3.0 * v * v * u * p1 + 3.0 * v * u * u * p2 + u * u * u;
}

static double css_slope(double p1, double p2, double u)
{
    double v = 1.0 - u;
    return 3.0 * v * v * p1 + 6.0 * v * u * (p2 - p1) + 3.0 * u * u * (1.0 - p2);
}

double an_cubic_bezier(double x1, double y1, double x2, double y2, double t)
{
    if (!(t > 0.0))
        return 0.0;
    if (t >= 1.0)
        return 1.0;
    x1 = x1 < 0.0 ? 0.0 : x1 > 1.0 ? 1.0 : x1;
    x2 = x2 < 0.0 ? 0.0 : x2 > 1.0 ? 1.0 : x2;
    /* solve x(u) = t: Newton from u = t, then bisection if it did not settle */
    double u = t;
    for (int i = 0; i < 8; i++) {
        double err = css_coord(x1, x2, u) - t, d = css_slope(x1, x2, u);
        if (fabs(err) < 1e-12)
            return css_coord(y1, y2, u);
        if (fabs(d) < 1e-9)
            break;
        u -= err / d;
        if (u < 0.0 || u > 1.0)
            break;
    }
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 64; i++) {
        u = (lo + hi) / 2.0;
        if (css_coord(x1, x2, u) < t)
            lo = u;
        else
            hi = u;
    }
    return css_coord(y1, y2, (lo + hi) / 2.0);
}

static double ease_css(AnEase e, double t)
{
    switch (e) {
    case AN_CSS_EASE: return an_cubic_bezier(0.25, 0.1, 0.25, 1.0, t);
    case AN_CSS_EASE_IN: return an_cubic_bezier(0.42, 0.0, 1.0, 1.0, t);
    case AN_CSS_EASE_OUT: return an_cubic_bezier(0.0, 0.0, 0.58, 1.0, t);
    default: return an_cubic_bezier(0.42, 0.0, 0.58, 1.0, t);
    }
}

double an_ease(AnEase e, double t)
{
    if (!(t > 0.0)) /* also NaN */
        return 0.0;
    if (t >= 1.0)
        return 1.0;
    if ((int)e <= AN_LINEAR || (int)e >= AN_EASE_COUNT)
        return t;
    if (e >= AN_CSS_EASE && e <= AN_CSS_EASE_IN_OUT)
        return ease_css(e, t);
    if (e == AN_SMOOTHSTEP)
        return t * t * (3.0 - 2.0 * t);
    int family = ((int)e - 1) / 3, mode = ((int)e - 1) % 3;
    switch (family) {
    case 0: case 1: case 2: case 3: return ease_poly(family + 2, mode, t);
    case 4: return ease_sine(mode, t);
    case 5: return ease_expo(mode, t);
    case 6: return ease_circ(mode, t);
    case 7: return ease_back(mode, t);
    case 8: return ease_elastic(mode, t);
    default: return ease_bounce(mode, t);
    }
}

/* {====== Names ======} */

static const char *const ease_names[AN_EASE_COUNT] = {
    "linear",
    "quad-in", "quad-out", "quad-in-out",
    "cubic-in", "cubic-out", "cubic-in-out",
    "quart-in", "quart-out", "quart-in-out",
    "quint-in", "quint-out", "quint-in-out",
    "sine-in", "sine-out", "sine-in-out",
    "expo-in", "expo-out", "expo-in-out",
    "circ-in", "circ-out", "circ-in-out",
    "back-in", "back-out", "back-in-out",
    "elastic-in", "elastic-out", "elastic-in-out",
    "bounce-in", "bounce-out", "bounce-in-out",
    "ease", "ease-in", "ease-out", "ease-in-out",
    "smoothstep",
};

static const char *const family_names[10] = {"quad", "cubic", "quart", "quint", "sine",
                                             "expo", "circ",  "back",  "elastic", "bounce"};

const char *an_ease_name(AnEase e)
{
    if ((int)e < 0 || (int)e >= AN_EASE_COUNT)
        return ease_names[0];
    return ease_names[e];
}

/* Lower-case s without '-', '_' and spaces into buf; 0 if it does not fit. */
static int squash(const char *s, char *buf, size_t cap)
{
    size_t n = 0;
    for (; *s; s++) {
        if (*s == '-' || *s == '_' || *s == ' ')
            continue;
        if (n + 1 >= cap)
            return 0;
        buf[n++] = (char)tolower((unsigned char)*s);
    }
    buf[n] = 0;
    return 1;
}

/* Does key equal a + b (a prefix and the rest)? */
static int is_pair(const char *key, const char *a, const char *b)
{
    size_t la = strlen(a);
    return strncmp(key, a, la) == 0 && strcmp(key + la, b) == 0;
}

/* Match FAMILY+MODE, MODE+FAMILY and "ease"+MODE+FAMILY forms. */
static int match_family(const char *key, AnEase *out)
{
    static const char *const modes[3] = {"in", "out", "inout"};
    if (strncmp(key, "ease", 4) == 0 && strlen(key) > 4 && match_family(key + 4, out))
        return 1;
    for (int f = 0; f < 10; f++)
        for (int m = 0; m < 3; m++)
            if (is_pair(key, family_names[f], modes[m]) ||
                is_pair(key, modes[m], family_names[f])) {
                *out = (AnEase)(1 + 3 * f + m);
                return 1;
            }
    return 0;
}

int an_ease_parse(RsCtx *ctx, const char *name, AnEase *out)
{
    char key[40];
    if (name && squash(name, key, sizeof key)) {
        for (int e = 0; e < AN_EASE_COUNT; e++) {
            char canon[40];
            squash(ease_names[e], canon, sizeof canon);
            if (strcmp(key, canon) == 0) {
                *out = (AnEase)e;
                return RS_OK;
            }
        }
        if (match_family(key, out))
            return RS_OK;
        static const char *const bare[3] = {"in", "out", "inout"};
        for (int m = 0; m < 3; m++)
            if (strcmp(key, bare[m]) == 0) {
                *out = (AnEase)(AN_CUBIC_IN + m);
                return RS_OK;
            }
    }
    return rs_fail(ctx,
                   "unknown easing '%.40s' (use linear, ease, ease-in, ease-out, ease-in-out, "
                   "smoothstep, or quad, cubic, quart, quint, sine, expo, circ, back, elastic, "
                   "bounce with -in, -out or -in-out)",
                   name ? name : "(null)");
}

/* {====== Tweens ======} */

double an_tween(double a, double b, double t, AnEase e)
{
    double k = an_ease(e, t);
    if (k == 0.0)
        return a;
    if (k == 1.0)
        return b;
    return a + (b - a) * k;
}

void an_tween_v(const double *a, const double *b, size_t n, double t, AnEase e, double *out)
{
    double k = an_ease(e, t);
    for (size_t i = 0; i < n; i++) {
        double ai = a[i], bi = b[i];
        out[i] = k == 0.0 ? ai : k == 1.0 ? bi : ai + (bi - ai) * k;
    }
}

void an_tween_rgba(const uint8_t a[4], const uint8_t b[4], double t, AnEase e, uint8_t out[4])
{
    double k = an_ease(e, t);
    for (int i = 0; i < 4; i++) {
        double v = a[i] + (double)(b[i] - a[i]) * k;
        v = floor(v + 0.5);
        out[i] = (uint8_t)(v < 0.0 ? 0 : v > 255.0 ? 255 : v);
    }
}

/* {====== Keyframes ======} */

int an_keys_check(RsCtx *ctx, const double *times, size_t n)
{
    if (n == 0)
        return rs_fail(ctx, "keyframes need at least one key");
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(times[i]))
            return rs_fail(ctx, "keyframe %zu has a time that is not a finite number", i + 1);
        if (i > 0 && times[i] < times[i - 1])
            return rs_fail(ctx, "keyframe %zu (t=%g) comes before keyframe %zu (t=%g)", i + 1,
                           times[i], i, times[i - 1]);
    }
    return RS_OK;
}

/* Largest i in [0, n-2] with times[i] <= t (t inside the key range). */
static size_t key_segment(const double *times, size_t n, double t)
{
    size_t lo = 0, hi = n - 1; /* times[lo] <= t < times[hi] */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (times[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

void an_keys_v(const double *times, const double *values, const AnEase *eases, size_t n,
               size_t dim, double t, double *out)
{
    if (n == 1 || isnan(t) || t < times[0]) {
        memcpy(out, values, dim * sizeof *out);
        return;
    }
    if (t >= times[n - 1]) {
        memcpy(out, values + (n - 1) * dim, dim * sizeof *out);
        return;
    }
    size_t i = key_segment(times, n, t);
    double u = (t - times[i]) / (times[i + 1] - times[i]);
    an_tween_v(values + i * dim, values + (i + 1) * dim, dim, u, eases ? eases[i] : AN_LINEAR,
               out);
}

double an_keys(const double *times, const double *values, const AnEase *eases, size_t n,
               double t)
{
    double v;
    an_keys_v(times, values, eases, n, 1, t, &v);
    return v;
}

/* {====== Paths ======}
 * A polyline's table holds the cumulative length at every point. A Bezier
 * path samples each cubic at PATH_STEPS equal parameter steps; the table
 * holds the cumulative chord length at every sample, and a position between
 * two samples takes the parameter proportionally (arc-length
 * parameterisation by chord table lookup). */

#define PATH_STEPS 64

struct AnPath {
    AnPathKind kind; /* polyline or Bezier */
    size_t npts;     /* number of points in xy */
    double *xy;      /* owned copy of the points */
    size_t nlen;     /* entries in len: npts (polyline) or nseg*PATH_STEPS+1 */
    double *len;     /* owned cumulative arc length table, len[0] = 0 */
};

/* Point and derivative of Bezier segment seg at parameter u. */
static void bez_eval(const double *xy, size_t seg, double u, double p[2], double d[2])
{
    const double *c = xy + seg * 6; /* p0 c1 c2 p1 */
    double v = 1.0 - u;
    for (int k = 0; k < 2; k++) {
        double p0 = c[k], p1 = c[2 + k], p2 = c[4 + k], p3 = c[6 + k];
        p[k] = v * v * v * p0 + 3.0 * v * v * u * p1 + 3.0 * v * u * u * p2 + u * u * u * p3;
        d[k] = 3.0 * v * v * (p1 - p0) + 6.0 * v * u * (p2 - p1) + 3.0 * u * u * (p3 - p2);
    }
}

/* Fill the length table; RS_OK or RS_STOP. */
static int path_table(RsCtx *ctx, AnPath *p)
{
    p->len[0] = 0.0;
    if (p->kind == AN_PATH_POLYLINE) {
        for (size_t i = 1; i < p->npts; i++)
            p->len[i] = p->len[i - 1] + hypot(p->xy[2 * i] - p->xy[2 * i - 2],
                                              p->xy[2 * i + 1] - p->xy[2 * i - 1]);
        return rs_tick(ctx, p->npts);
    }
    size_t nseg = (p->npts - 1) / 3;
    double prev[2] = {p->xy[0], p->xy[1]}, cur[2], d[2];
    for (size_t s = 0; s < nseg; s++) {
        for (int j = 1; j <= PATH_STEPS; j++) {
            bez_eval(p->xy, s, (double)j / PATH_STEPS, cur, d);
            size_t k = s * PATH_STEPS + (size_t)j;
            p->len[k] = p->len[k - 1] + hypot(cur[0] - prev[0], cur[1] - prev[1]);
            prev[0] = cur[0];
            prev[1] = cur[1];
        }
        if (rs_tick(ctx, PATH_STEPS) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

static int path_check(RsCtx *ctx, AnPathKind kind, const double *xy, size_t npts)
{
    if (kind != AN_PATH_POLYLINE && kind != AN_PATH_BEZIER)
        return rs_fail(ctx, "unknown path kind %d", (int)kind);
    if (npts == 0)
        return rs_fail(ctx, "a path needs at least one point");
    if (npts > AN_PATH_MAX_POINTS)
        return rs_fail(ctx, "a path may have at most %d points, got %zu", AN_PATH_MAX_POINTS,
                       npts);
    if (kind == AN_PATH_BEZIER && (npts < 4 || (npts - 1) % 3 != 0))
        return rs_fail(ctx, "a Bezier path needs 3k+1 points (4, 7, 10, ...), got %zu", npts);
    for (size_t i = 0; i < 2 * npts; i++)
        if (!isfinite(xy[i]))
            return rs_fail(ctx, "path point %zu is not finite", i / 2 + 1);
    return RS_OK;
}

AnPath *an_path_new(RsCtx *ctx, AnPathKind kind, const double *xy, size_t npts)
{
    if (path_check(ctx, kind, xy, npts) != RS_OK)
        return NULL;
    AnPath *p = rs_calloc(ctx, 1, sizeof *p);
    if (!p)
        return NULL;
    p->kind = kind;
    p->npts = npts;
    p->nlen = kind == AN_PATH_POLYLINE ? npts : (npts - 1) / 3 * PATH_STEPS + 1;
    p->xy = rs_calloc(ctx, 2 * npts, sizeof *p->xy);
    p->len = p->xy ? rs_calloc(ctx, p->nlen, sizeof *p->len) : NULL;
    if (!p->len) {
        an_path_free(ctx, p);
        return NULL;
    }
    memcpy(p->xy, xy, 2 * npts * sizeof *xy);
    if (path_table(ctx, p) != RS_OK) {
        an_path_free(ctx, p);
        return NULL;
    }
    return p;
}

void an_path_free(RsCtx *ctx, AnPath *p)
{
    if (!p)
        return;
    rs_free(ctx, p->xy);
    rs_free(ctx, p->len);
    rs_free(ctx, p);
}

double an_path_length(const AnPath *p)
{
    return p->len[p->nlen - 1];
}

/* Table interval i (len[i] <= s <= len[i+1]) of positive length holding
 * arc length s; at a vertex the interval after it wins, at the very end the
 * last interval of positive length. Needs total length > 0. */
static size_t path_interval(const AnPath *p, double s)
{
    size_t lo = 0, hi = p->nlen - 1; /* len[lo] <= s, answer in [lo, hi) */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (p->len[mid] <= s)
            lo = mid;
        else
            hi = mid;
    }
    while (lo > 0 && p->len[lo + 1] <= p->len[lo])
        lo--;
    return lo;
}

static void set_tangent(AnPathPoint *out, double dx, double dy)
{
    double n = hypot(dx, dy);
    if (!(n > 0.0)) {
        dx = 1.0;
        dy = 0.0;
        n = 1.0;
    }
    out->tx = dx / n;
    out->ty = dy / n;
    out->angle = atan2(-out->ty, out->tx) * (180.0 / AN_PI);
    if (out->angle == -180.0)
        out->angle = 180.0;
}

void an_path_at(const AnPath *p, double t, AnPathPoint *out)
{
    double total = an_path_length(p);
    t = t > 0.0 ? (t < 1.0 ? t : 1.0) : 0.0;
    if (!(total > 0.0)) {
        out->x = p->xy[0];
        out->y = p->xy[1];
        set_tangent(out, 0.0, 0.0);
        return;
    }
    double s = t >= 1.0 ? total : t * total;
    size_t i = path_interval(p, s);
    double f = (s - p->len[i]) / (p->len[i + 1] - p->len[i]);
    f = f < 0.0 ? 0.0 : f > 1.0 ? 1.0 : f;
    if (p->kind == AN_PATH_POLYLINE) {
        const double *a = p->xy + 2 * i, *b = a + 2;
        out->x = f >= 1.0 ? b[0] : a[0] + (b[0] - a[0]) * f;
        out->y = f >= 1.0 ? b[1] : a[1] + (b[1] - a[1]) * f;
        set_tangent(out, b[0] - a[0], b[1] - a[1]);
        return;
    }
    size_t seg = i / PATH_STEPS;
    double u = ((double)(i % PATH_STEPS) + f) / PATH_STEPS, pt[2], d[2];
    bez_eval(p->xy, seg, u, pt, d);
    out->x = pt[0];
    out->y = pt[1];
    if (hypot(d[0], d[1]) < 1e-12 * (1.0 + total)) {
        /* a cusp or coincident control points: use the chord of the interval */
        double a[2], b[2], dd[2];
        bez_eval(p->xy, seg, (double)(i % PATH_STEPS) / PATH_STEPS, a, dd);
        bez_eval(p->xy, seg, (double)(i % PATH_STEPS + 1) / PATH_STEPS, b, dd);
        d[0] = b[0] - a[0];
        d[1] = b[1] - a[1];
    }
    set_tangent(out, d[0], d[1]);
}
