/* distort: wave, ripple, twirl, pinch and spherize (see filter.h). Each maps
 * an output pixel centre to a source point of a copy of the original and
 * samples it bilinearly (premultiplied). */
#include "filter.h"

#include "flt_priv.h"

#include <math.h>
#include <string.h>

/* Source point for output point (px, py). */
typedef void (*MapFn)(const void *p, double px, double py, double *sx, double *sy);

typedef struct Geo {
    double cx, cy;   /* centre in pixels (w/2, h/2) */
    double R;        /* effect radius in pixels */
    double a, b;     /* parameters of the mapping */
    double c, d;
} Geo;

static int distort_run(RsCtx *ctx, RsImage *img, const RsImage *sel, MapFn fn, const void *p,
                       FltEdge edge)
{
    RsImage *src = rs_image_clone(ctx, img);
    if (!src)
        return RS_ERR;
    int rc = RS_OK;
    for (int y = 0; y < img->h && rc == RS_OK; y++) {
        uint8_t *d = rs_px(img, 0, y);
        for (int x = 0; x < img->w; x++, d += 4) {
            double sx, sy, v[4];
            fn(p, x + 0.5, y + 0.5, &sx, &sy);
            fltp_sample(src, sx, sy, edge, v);
            fltp_store_premul(v, d);
        }
        if (sel)
            fltp_mix_row(rs_px(img, 0, y), rs_px(src, 0, y), rs_px(sel, 0, y), img->w);
        rc = rs_tick(ctx, (uint64_t)img->w * 8);
    }
    rs_image_free(ctx, src);
    return rc;
}

static void geo_init(Geo *g, const RsImage *img, double radius)
{
    memset(g, 0, sizeof *g);
    g->cx = img->w / 2.0;
    g->cy = img->h / 2.0;
    g->R = radius * (img->w < img->h ? img->w : img->h) / 2.0;
}

/* {====== Wave ======} */

void flt_wave_defaults(FltWave *p)
{
    p->amplitude = 10;
    p->wavelength = 60;
    p->phase = 0;
    p->vertical = false;
}

static void wave_map(const void *pp, double px, double py, double *sx, double *sy)
{
    const FltWave *p = pp;
    double ph = p->phase * M_PI / 180;
    *sx = px;
    *sy = py;
    if (p->vertical)
        *sx = px - p->amplitude * sin(2 * M_PI * py / p->wavelength + ph);
    else
        *sy = py - p->amplitude * sin(2 * M_PI * px / p->wavelength + ph);
}

int flt_wave(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltWave *p, FltEdge edge)
{
    const char *op = "wave";
    if (fltp_check(ctx, op, img, sel) || fltp_range(ctx, op, "amplitude", p->amplitude, 0, 1000) ||
        fltp_range(ctx, op, "wavelength", p->wavelength, 1, 100000) ||
        fltp_range(ctx, op, "phase", p->phase, -3600, 3600) || fltp_edge_ok(ctx, op, edge))
        return RS_ERR;
    return distort_run(ctx, img, sel, wave_map, p, edge);
}

/* {====== Ripple ======} */

void flt_ripple_defaults(FltRipple *p)
{
    p->amplitude = 4;
    p->wavelength = 20;
    p->phase = 0;
}

typedef struct RippleJob {
    Geo g;
    const FltRipple *p;
} RippleJob;

static void ripple_map(const void *pp, double px, double py, double *sx, double *sy)
{
    const RippleJob *j = pp;
    double dx = px - j->g.cx, dy = py - j->g.cy, r = sqrt(dx * dx + dy * dy);
    *sx = px;
    *sy = py;
    if (r <= 0)
        return;
    double L = j->p->wavelength, fade = r < L ? r / L : 1;
    double disp = j->p->amplitude * sin(2 * M_PI * r / L + j->p->phase * M_PI / 180) * fade;
    *sx = px + dx / r * disp;
    *sy = py + dy / r * disp;
}

int flt_ripple(RsCtx *ctx, RsImage *img, const RsImage *sel, const FltRipple *p, FltEdge edge)
{
    const char *op = "ripple";
    if (fltp_check(ctx, op, img, sel) || fltp_range(ctx, op, "amplitude", p->amplitude, 0, 1000) ||
        fltp_range(ctx, op, "wavelength", p->wavelength, 1, 100000) ||
        fltp_range(ctx, op, "phase", p->phase, -3600, 3600) || fltp_edge_ok(ctx, op, edge))
        return RS_ERR;
    RippleJob j;
    geo_init(&j.g, img, 1);
    j.p = p;
    return distort_run(ctx, img, sel, ripple_map, &j, edge);
}

/* {====== Twirl, pinch, spherize ======} */

static void twirl_map(const void *pp, double px, double py, double *sx, double *sy)
{
    const Geo *g = pp;
    double dx = px - g->cx, dy = py - g->cy, r = sqrt(dx * dx + dy * dy);
    *sx = px;
    *sy = py;
    if (r >= g->R)
        return;
    double t = 1 - r / g->R, th = g->a * t * t;
    /* the content turns counter-clockwise on screen (y down) by th */
    *sx = g->cx + dx * cos(th) - dy * sin(th);
    *sy = g->cy + dx * sin(th) + dy * cos(th);
}

static void pinch_map(const void *pp, double px, double py, double *sx, double *sy)
{
    const Geo *g = pp;
    double dx = px - g->cx, dy = py - g->cy, r = sqrt(dx * dx + dy * dy);
    *sx = px;
    *sy = py;
    if (r >= g->R || r <= 0)
        return;
    double f = pow(sin(M_PI / 2 * r / g->R), -g->a);
    *sx = g->cx + dx * f;
    *sy = g->cy + dy * f;
}

static void spherize_map(const void *pp, double px, double py, double *sx, double *sy)
{
    const Geo *g = pp;
    double dx = px - g->cx, dy = py - g->cy, r = sqrt(dx * dx + dy * dy);
    *sx = px;
    *sy = py;
    if (r >= g->R || r <= 0)
        return;
    double d = r / g->R, ds;
    if (g->a >= 0)
        ds = d + (2 / M_PI * asin(d) - d) * g->a;
    else
        ds = d + (sin(M_PI / 2 * d) - d) * -g->a;
    *sx = g->cx + dx * ds / d;
    *sy = g->cy + dy * ds / d;
}

static int radial(RsCtx *ctx, RsImage *img, const RsImage *sel, const char *op, double a,
                  double lo, double hi, double radius, FltEdge edge, MapFn fn)
{
    if (fltp_check(ctx, op, img, sel) ||
        fltp_range(ctx, op, fn == twirl_map ? "angle" : "amount", a, lo, hi) ||
        fltp_range(ctx, op, "radius", radius, 0.01, 4) || fltp_edge_ok(ctx, op, edge))
        return RS_ERR;
    Geo g;
    geo_init(&g, img, radius);
    g.a = fn == twirl_map ? a * M_PI / 180 : a;
    return distort_run(ctx, img, sel, fn, &g, edge);
}

int flt_twirl(RsCtx *ctx, RsImage *img, const RsImage *sel, double angle, double radius,
              FltEdge edge)
{
    return radial(ctx, img, sel, "twirl", angle, -3600, 3600, radius, edge, twirl_map);
}

int flt_pinch(RsCtx *ctx, RsImage *img, const RsImage *sel, double amount, double radius,
              FltEdge edge)
{
    return radial(ctx, img, sel, "pinch", amount, -1, 1, radius, edge, pinch_map);
}

int flt_spherize(RsCtx *ctx, RsImage *img, const RsImage *sel, double amount, double radius,
                 FltEdge edge)
{
    return radial(ctx, img, sel, "spherize", amount, -1, 1, radius, edge, spherize_map);
}
