/* text_bgi: the BgiOutlineFont hook over txt_bgi_draw_m / width / height. */
#include "text_bgi.h"

TxtBgiText txt_bgi_from_style(const BgiTextStyle *ts, bool aa)
{
    TxtBgiText t;
    t.font = ts->font;
    t.direction = ts->direction;
    t.charsize = ts->charsize;
    t.mx = ts->mx;
    t.dx = ts->dx;
    t.my = ts->my;
    t.dy = ts->dy;
    t.horiz = ts->horiz;
    t.vert = ts->vert;
    t.antialias = aa;
    return t;
}

static int hook_draw(void *ud, RsCtx *ctx, RsCanvas *c, const RsPaint *p, const BgiTextStyle *ts,
                     const double m[6], double x, double y, const char *s, bool aa)
{
    TxtBgiHook *h = ud;
    TxtBgiText t = txt_bgi_from_style(ts, aa);
    return txt_bgi_draw_m(ctx, h->fonts, c, m, x, y, s, &t, p);
}

static void hook_measure(void *ud, const BgiTextStyle *ts, const char *s, int *w, int *h)
{
    TxtBgiHook *hk = ud;
    TxtBgiText t = txt_bgi_from_style(ts, false);
    int tw = txt_bgi_width(hk->ctx, hk->fonts, s, &t);
    int th = tw < 0 ? 0 : txt_bgi_height(hk->ctx, hk->fonts, s, &t);
    *w = tw < 0 ? 0 : tw;
    *h = th < 0 ? 0 : th;
}

void txt_bgi_hook_init(TxtBgiHook *h, RsCtx *ctx, TxtFonts *fonts)
{
    h->hook.draw = hook_draw;
    h->hook.measure = hook_measure;
    h->hook.ud = h;
    h->fonts = fonts;
    h->ctx = ctx;
}
