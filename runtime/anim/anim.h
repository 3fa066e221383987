#ifndef GFX_ANIM_H
#define GFX_ANIM_H
/*
 * anim: the maths of animation — easing curves, tweens, keyframes and motion
 * along a path. Nothing here draws; a timeline builtin evaluates these at its
 * frame time t and feeds the numbers to the drawing calls.
 *
 *   an_ease(e, t)          eased progress of t in [0, 1] (Penner's curves)
 *   an_tween(a, b, t, e)   a number between a and b
 *   an_tween_v / _rgba     points, colours (RGBA channels), matrices: element-wise
 *   an_keys / an_keys_v    a value from sorted keyframes (t_i, v_i), clamped outside
 *   AnPath                 a polyline or cubic Bezier path walked by arc length,
 *                          with the tangent for "orient along the path"
 *
 * Every curve is exact at its ends: an_ease(e, 0) == 0 and an_ease(e, 1) == 1
 * for every e, and t outside [0, 1] (or NaN, taken as 0) is clamped first.
 *
 * Ownership: an AnPath is created by an_path_new (it copies the points) and
 * freed by an_path_free; everything else works on caller-owned arrays.
 */
#include "core/rs.h"

#include <stddef.h>
#include <stdint.h>

/* The easing curves. Families follow Robert Penner's easing equations as
 * written out on easings.net; the CSS ones are the cubic-bezier timing
 * functions of CSS Easing Level 1. Names (an_ease_name) are "linear",
 * "quad-in", "quad-out", "quad-in-out", ..., "ease", "ease-in", ... */
typedef enum AnEase {
    AN_LINEAR = 0,
    AN_QUAD_IN, AN_QUAD_OUT, AN_QUAD_IN_OUT,
    AN_CUBIC_IN, AN_CUBIC_OUT, AN_CUBIC_IN_OUT,
    AN_QUART_IN, AN_QUART_OUT, AN_QUART_IN_OUT,
    AN_QUINT_IN, AN_QUINT_OUT, AN_QUINT_IN_OUT,
    AN_SINE_IN, AN_SINE_OUT, AN_SINE_IN_OUT,
    AN_EXPO_IN, AN_EXPO_OUT, AN_EXPO_IN_OUT,
    AN_CIRC_IN, AN_CIRC_OUT, AN_CIRC_IN_OUT,
    AN_BACK_IN, AN_BACK_OUT, AN_BACK_IN_OUT,
    AN_ELASTIC_IN, AN_ELASTIC_OUT, AN_ELASTIC_IN_OUT,
    AN_BOUNCE_IN, AN_BOUNCE_OUT, AN_BOUNCE_IN_OUT,
    AN_CSS_EASE,        /* cubic-bezier(0.25, 0.1, 0.25, 1) */
    AN_CSS_EASE_IN,     /* cubic-bezier(0.42, 0, 1, 1) */
    AN_CSS_EASE_OUT,    /* cubic-bezier(0, 0, 0.58, 1) */
    AN_CSS_EASE_IN_OUT, /* cubic-bezier(0.42, 0, 0.58, 1) */
    AN_SMOOTHSTEP,      /* 3t^2 - 2t^3 */
    AN_EASE_COUNT       /* number of curves (not a curve) */
} AnEase;

/* {====== Easing ======} */

/* Eased progress of t: t is clamped to [0, 1] (NaN counts as 0); the result
 * is exactly 0 at t = 0 and exactly 1 at t = 1, and may leave [0, 1] in
 * between for back and elastic. An out-of-range e behaves as AN_LINEAR. */
double an_ease(AnEase e, double t);

/* Canonical name of e ("quad-in-out"), or "linear" for an out-of-range e. */
const char *an_ease_name(AnEase e);

/* Look up a curve by name. Case, '-', '_' and spaces are ignored, and the
 * word order of easings.net/Penner names is accepted too: "quad-in-out",
 * "QuadInOut", "inOutQuad", "easeInOutQuad" and "in-out-quad" all name
 * AN_QUAD_IN_OUT; "in", "out" and "in-out" alone mean cubic. Returns RS_OK
 * and sets *out, or RS_ERR with a reason naming the bad string. */
int an_ease_parse(RsCtx *ctx, const char *name, AnEase *out);

/* The CSS cubic-bezier(x1, y1, x2, y2) timing function at t (x1, x2 are
 * clamped to [0, 1] so the curve is a function of t). Exact at 0 and 1. */
double an_cubic_bezier(double x1, double y1, double x2, double y2, double t);

/* {====== Tweens ======} */

/* a + (b - a) * an_ease(e, t); exactly a at t <= 0 and exactly b at t >= 1. */
double an_tween(double a, double b, double t, AnEase e);

/* Element-wise tween of n doubles (a point, RGBA as doubles, a matrix):
 * out[i] = an_tween(a[i], b[i], t, e). out may alias a or b. */
void an_tween_v(const double *a, const double *b, size_t n, double t, AnEase e, double *out);

/* Tween of two RGBA8 colours channel by channel (straight alpha), rounded to
 * nearest and clamped to 0..255 (back/elastic overshoot saturates). */
void an_tween_rgba(const uint8_t a[4], const uint8_t b[4], double t, AnEase e, uint8_t out[4]);

/* {====== Keyframes ======}
 * Keyframe i is at time times[i] with value values[i*dim .. i*dim+dim-1].
 * eases[i] (n-1 entries; NULL means all linear) shapes the segment from key i
 * to key i+1. Outside [times[0], times[n-1]] the first or last value holds.
 * Two keys at the same time make a jump: at exactly that time the later key's
 * value holds. */

/* Check keyframe times: n >= 1, all finite, non-decreasing. RS_OK, or RS_ERR
 * with a reason like "keyframe 3 (t=0.2) comes before keyframe 2 (t=0.5)"
 * (keys counted from 1). The eval functions assume a checked table. */
int an_keys_check(RsCtx *ctx, const double *times, size_t n);

/* Value at t of dim-dimensional keyframes into out[0..dim-1]. n >= 1. A NaN t
 * gives the first key's value. */
void an_keys_v(const double *times, const double *values, const AnEase *eases, size_t n,
               size_t dim, double t, double *out);

/* Scalar keyframes: an_keys_v with dim 1. */
double an_keys(const double *times, const double *values, const AnEase *eases, size_t n,
               double t);

/* {====== Paths ======} */

typedef enum AnPathKind {
    AN_PATH_POLYLINE = 0, /* straight segments through every point */
    AN_PATH_BEZIER = 1    /* cubic segments: p0 c1 c2 p1 c1 c2 p2 ... (3k+1 points) */
} AnPathKind;

/* A point on a path, for motion with optional orientation. */
typedef struct AnPathPoint {
    double x, y;   /* position */
    double tx, ty; /* unit tangent (direction of travel); (1, 0) on a path of length 0 */
    double angle;  /* the tangent as degrees counter-clockwise on screen (y down) from
                      the +x axis: atan2(-ty, tx), in (-180, 180] */
} AnPathPoint;

typedef struct AnPath AnPath; /* opaque: points and an arc-length table */

/* Longest path accepted, in points. */
#define AN_PATH_MAX_POINTS 100000

/* Build a path from npts points (xy[2i], xy[2i+1]), copied. A polyline needs
 * >= 1 point; a Bezier path 3k+1 points with k >= 1. Every coordinate must be
 * finite. NULL on failure with a reason ("a Bezier path needs 3k+1 points (4,
 * 7, 10, ...), got 5"). */
AnPath *an_path_new(RsCtx *ctx, AnPathKind kind, const double *xy, size_t npts);

/* Free a path; NULL is allowed. */
void an_path_free(RsCtx *ctx, AnPath *p);

/* Total arc length (for Bezier paths, of 64 chords per segment). */
double an_path_length(const AnPath *p);

/* The point at fraction t of the path's arc length (t clamped to [0, 1],
 * NaN as 0): equal steps of t are equal distances along the path. */
void an_path_at(const AnPath *p, double t, AnPathPoint *out);

#endif
