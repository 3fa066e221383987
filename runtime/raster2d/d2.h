#ifndef GFX_D2_H
#define GFX_D2_H
/*
 * d2: the 2D rasterizers — lines, circles, ellipses, arcs, polygons, seed
 * fills and the clipping algorithms of the computer-graphics course.
 *
 * Every function is stateless: it draws into an RsCanvas (clipped to the
 * canvas clip rectangle) with an RsPaint, a D2Pen (paint + 16-bit line style
 * + thickness) or a D2Fill (8x8 pattern with a paint for 1 bits and one for
 * 0 bits). Nothing here knows about BGI state; bgi.h builds on it.
 *
 * Conventions:
 *   - pixel (x, y) is the unit square whose centre is the point (x, y);
 *     y grows downwards; integer functions draw both endpoints of a line;
 *   - angles are integer degrees counter-clockwise from 3 o'clock, a point at
 *     angle a on an ellipse is (cx + rx cos a, cy - ry sin a) (parametric);
 *     when end < start, end is raised by 360 until end >= start (the arc
 *     wraps through 0 degrees); end - start >= 360 is the full figure;
 *   - float polygon fills include a pixel when its centre is inside (a centre
 *     exactly on a left or top edge is inside, on a right or bottom edge
 *     outside), so shapes sharing an edge never overlap;
 *   - patterns are anchored to canvas pixel (0, 0): bit (7 - x % 8) of row
 *     y % 8, 1 bits in fill->fg and 0 bits in fill->bg;
 *   - huge coordinates are clipped in floating point before any integer
 *     stepping, so 1e9 costs no more than the visible part; NaN or infinite
 *     coordinates are rejected with RS_ERR ("non-finite coordinate").
 *
 * Ownership: functions that return geometry (d2_clip_sutherland_hodgman)
 * hand back a block the caller frees with rs_free. Temporary memory (edge
 * tables, span stacks) comes from the RsCtx and is freed before returning.
 */
#include "core/canvas.h"
#include "core/rs.h"

#include <stdbool.h>
#include <stdint.h>

#define D2_MAX_THICKNESS 1024      /* thicker pens are clamped to this */
#define D2_EXACT_RADIUS 16384      /* larger radii are drawn as float polygons */
#define D2_MAX_COORD 1e15          /* |float coordinate| above this is an error */
#define D2_MAX_POINTS (1 << 22)    /* vertices per polygon or polyline */

/* BGI line styles as 16-bit patterns, bit 15 plotted first (FPC values). */
#define D2_STYLE_SOLID 0xFFFFu
#define D2_STYLE_DOTTED 0xCCCCu
#define D2_STYLE_CENTER 0xFC78u
#define D2_STYLE_DASHED 0xF8F8u

/* How lines are drawn. */
typedef struct D2Pen {
    RsPaint paint;     /* colour and write op of every pixel */
    uint16_t pattern;  /* line style: bit 15 for the first pixel, then 14, ... cyclic */
    int thickness;     /* pixels across the minor axis, 1..D2_MAX_THICKNESS */
} D2Pen;

/* How areas are filled. */
typedef struct D2Fill {
    RsPaint fg;        /* paint of the pattern's 1 bits */
    RsPaint bg;        /* paint of the pattern's 0 bits */
    uint8_t pat[8];    /* 8x8 tile, row 0 at the top, MSB = leftmost pixel */
} D2Fill;

/* Polygon fill rules. */
typedef enum D2Rule {
    D2_EVENODD = 0,    /* inside when a ray crosses the outline an odd number of times */
    D2_NONZERO = 1     /* inside when the winding number is not zero */
} D2Rule;

/* An axis-aligned clip window: x0 <= x <= x1, y0 <= y <= y1. */
typedef struct D2Window {
    double x0, y0;     /* minimum corner */
    double x1, y1;     /* maximum corner */
} D2Window;

/* Cohen-Sutherland outcode bits. */
enum { D2_LEFT = 1, D2_RIGHT = 2, D2_BOTTOM = 4, D2_TOP = 8 };

/* {====== Pens and fills ======} */

/* A solid, 1-pixel pen of paint p. */
D2Pen d2_pen(const RsPaint *p);

/* A solid fill (every bit set) of paint p. */
D2Fill d2_fill_solid(const RsPaint *p);

/* Paint pixels x0..x1 (any order) of row y with the fill's pattern, clipped. */
void d2_fill_span(RsCanvas *c, int x0, int x1, int y, const D2Fill *f);

/* Fill the inclusive rectangle (corners in any order) with the pattern. */
void d2_fill_rect(RsCanvas *c, int x0, int y0, int x1, int y1, const D2Fill *f);

/* {====== Lines (d2_line.c) ======} */

/* Bresenham line from (x0, y0) to (x1, y1), both endpoints drawn, with the
 * pen's style and thickness. Pixels are those of the line walked left to
 * right (x-major) or top to bottom (y-major), so both directions give the
 * same pixels; the style pattern starts at (x0, y0). Thick pens add pixels
 * across the minor axis: offsets -(t-1)/2 .. t/2 (BGI THICK_WIDTH = 3 gives
 * -1..1). Exact for |coordinates| <= 2^29; beyond that the line is first
 * clipped in floating point. */
void d2_line(RsCanvas *c, int x0, int y0, int x1, int y1, const D2Pen *pen);

/* The course's Bresenham line: solid, 1 pixel, same pixels as d2_line. */
void d2_line_bresenham(RsCanvas *c, int x0, int y0, int x1, int y1, const RsPaint *p);

/* The course's DDA line: steps = max(|dx|, |dy|) + 1 points, point i is
 * (x0 + i*dx/steps, y0 + i*dy/steps) rounded half up (floor(v + 0.5)),
 * computed from i rather than accumulated so clipping cannot change it. */
void d2_line_dda(RsCanvas *c, int x0, int y0, int x1, int y1, const RsPaint *p);

/* A line between float endpoints: clipped in floating point, rounded to the
 * nearest pixels and drawn as d2_line. Returns RS_ERR for NaN/inf. */
int d2_line_f(RsCtx *ctx, RsCanvas *c, double x0, double y0, double x1, double y1,
              const D2Pen *pen);

/* Xiaolin Wu's anti-aliased line (1 pixel wide) between float endpoints,
 * written with rs_plot_cov. Returns RS_ERR for NaN/inf. */
int d2_line_wu(RsCtx *ctx, RsCanvas *c, double x0, double y0, double x1, double y1,
               const RsPaint *p);

/* Open (closed = false) or closed polyline through n points xy[2n], each
 * segment a d2_line_f; a style pattern restarts at every vertex, as BGI
 * drawpoly does. n >= 1 (one point plots that pixel). */
int d2_polyline(RsCtx *ctx, RsCanvas *c, const double *xy, int n, bool closed, const D2Pen *pen);

/* {====== Circles, ellipses, arcs (d2_curve.c) ======} */

/* The course's midpoint circle (d = 1 - r, dE = 2x + 3, dSE = 2(x - y) + 5),
 * 8-way symmetric, each pixel written once. r = 0 plots the centre; r < 0
 * is an error ("radius must not be negative"). Radii above D2_EXACT_RADIUS
 * are drawn as a polygon. */
int d2_circle(RsCtx *ctx, RsCanvas *c, int cx, int cy, int r, const RsPaint *p);

/* The course's two-region midpoint ellipse (Hearn & Baker, decision
 * variables kept exactly as 4x their value), 4-way symmetric, each pixel
 * written once. rx or ry = 0 draws the degenerate line; negative radii are
 * an error. */
int d2_ellipse(RsCtx *ctx, RsCanvas *c, int cx, int cy, int rx, int ry, const RsPaint *p);

/* Arc of the ellipse (rx, ry) from angle st to end (see the wrap rule above)
 * with a pen thickness (no style, as in BGI). rx == ry uses the midpoint
 * circle's pixels, otherwise the midpoint ellipse's; a pixel belongs to the
 * arc when its parametric angle lies in the range. Thickness t > 1 draws the
 * ring between the outlines of radii r + t/2 and r - (t-1)/2 (filled rows
 * of the larger minus those of r - (t-1)/2 - 1). Radii above D2_EXACT_RADIUS
 * are drawn as polylines. Returns RS_ERR (with a reason) for a negative
 * radius or out of memory. */
int d2_arc(RsCtx *ctx, RsCanvas *c, int cx, int cy, int rx, int ry, int st, int end,
           int thickness, const RsPaint *p);

/* Filled ellipse (circle when rx == ry): every row between the outermost
 * outline pixels of that row, inclusive, so the outline drawn afterwards
 * leaves no gap. Negative radii are an error. */
int d2_fill_ellipse(RsCtx *ctx, RsCanvas *c, int cx, int cy, int rx, int ry, const D2Fill *f);

/* Filled elliptic sector (pie slice): the pixels of d2_fill_ellipse whose
 * parametric angle is in the range (the centre always). */
int d2_fill_pie(RsCtx *ctx, RsCanvas *c, int cx, int cy, int rx, int ry, int st, int end,
                const D2Fill *f);

/* The pixel at angle a on the ellipse, as BGI reports it in getarccoords:
 * (cx + round(rx cos a), cy - round(ry sin a)), halves away from zero. */
void d2_arc_point(int cx, int cy, int rx, int ry, int a, int *x, int *y);

/* Normalise an angle range by the wrap rule: *st into 0..359 and the span
 * (0..360, 360 = full figure) returned. */
int d2_arc_span(int *st, int end);

/* Points of the ellipse (cx, cy, rx, ry) (float) from angle a0 to a1
 * degrees in floats, enough that chords stay within 0.1 pixel, at most
 * max_pts; written to xy (2 doubles each). Returns the count (>= 2). */
int d2_ellipse_points(double cx, double cy, double rx, double ry, double a0, double a1,
                      double *xy, int max_pts);

/* {====== Polygons (d2_poly.c) ======} */

/* Scan-line fill of one contour of n float vertices (implicitly closed)
 * with the rule and pattern. Returns RS_OK, RS_ERR (NaN/inf, n < 3, out of
 * memory) or RS_STOP. */
int d2_fill_poly(RsCtx *ctx, RsCanvas *c, const double *xy, int n, D2Rule rule,
                 const D2Fill *f);

/* Scan-line fill of several contours together (holes by the rule):
 * counts[k] vertices each, xy packed one contour after another. */
int d2_fill_polys(RsCtx *ctx, RsCanvas *c, const double *xy, const int *counts, int ncont,
                  D2Rule rule, const D2Fill *f);

/* Anti-aliased fill of several contours: 16 sub-scanlines per row with exact
 * horizontal coverage, written with rs_plot_cov. */
int d2_fill_polys_aa(RsCtx *ctx, RsCanvas *c, const double *xy, const int *counts,
                     int ncont, D2Rule rule, const RsPaint *p);

/* Anti-aliased stroke of a polyline of n points with a float width: the
 * union of one rectangle per segment and a disc at every vertex (round
 * joins and caps), filled once (non-zero) so overlaps are not darker. */
int d2_stroke_aa(RsCtx *ctx, RsCanvas *c, const double *xy, int n, bool closed, double width,
                 const RsPaint *p);

/* {====== Seed fills (d2_seed.c) ======} */

/* Boundary fill: paint every pixel 4- or 8-connected (conn = 4 or 8) to the
 * seed that is not of the border colour (same palette index when both have
 * one, otherwise same RGBA), within the clip rectangle. A seed on the border
 * or outside the clip does nothing. Iterative with a span stack from ctx and
 * a visited bitmap, so any region size works and a fill colour equal to the
 * border (or a pattern) still terminates. RS_ERR on out of memory (the
 * region is then partly filled), RS_STOP when rs_tick says so. */
int d2_boundary_fill(RsCtx *ctx, RsCanvas *c, int x, int y, const RsPaint *border,
                     const D2Fill *f, int conn);

/* Flood fill: paint the 4-/8-connected region of pixels equal to the seed
 * pixel (index, or RGBA for pixels without index). Same guarantees. */
int d2_flood_fill(RsCtx *ctx, RsCanvas *c, int x, int y, const D2Fill *f, int conn);

/* {====== Clipping algorithms (d2_clip.c): pure functions ======} */

/* Cohen-Sutherland outcode of a point against the window (D2_* bits; TOP is
 * y < y0, i.e. above on screen). */
int d2_outcode(const D2Window *w, double x, double y);

/* Cohen-Sutherland line clipping: clip the segment in place. Returns 1 if a
 * part is visible (endpoints updated), 0 if rejected. *iters (may be NULL)
 * receives the number of clipping iterations, for comparisons in a lab. */
int d2_clip_cohen_sutherland(const D2Window *w, double *x0, double *y0, double *x1,
                             double *y1, int *iters);

/* Liang-Barsky line clipping: same contract; *t0, *t1 (may be NULL) receive
 * the parameter range kept (0 <= t0 <= t1 <= 1). */
int d2_clip_liang_barsky(const D2Window *w, double *x0, double *y0, double *x1, double *y1,
                         double *t0, double *t1);

/* Sutherland-Hodgman: clip the polygon of n vertices against the window
 * (left, right, top, bottom edges in that order). *out receives a new
 * array (rs_free it; NULL when *nout is 0) of *nout vertices. RS_ERR on
 * NaN/inf or out of memory. */
int d2_clip_sutherland_hodgman(RsCtx *ctx, const D2Window *w, const double *xy, int n,
                               double **out, int *nout);

/* {====== Shared helpers ======} */

/* RS_OK if all 2n coordinates are finite and within D2_MAX_COORD, else
 * RS_ERR with "non-finite coordinate" or "coordinate out of range". */
int d2_check_coords(RsCtx *ctx, const double *xy, int n);

#endif
