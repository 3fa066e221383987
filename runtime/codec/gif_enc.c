/* gif_enc: streaming animated GIF encoder (see gif_enc.h and docs/gif.md).
 *
 * Vocabulary used below. A frame's *target* is what a decoder must show
 * after drawing it (the source, or the source remapped to the palette). The
 * *screen* is what a decoder shows before drawing it: the previous target
 * after that frame's disposal. Frame k is kept *pending* until frame k+1
 * arrives, because frame k's disposal (written before its pixels) is best
 * chosen knowing frame k+1. Pixels are handled as packed 32-bit RGBA values
 * (bytes R, G, B, A in memory); after normalization a transparent pixel is
 * exactly 0 and every other pixel has alpha 255. */
#include "gif_enc.h"

#include "gif_lzw.h"
#include "png_io.h"

#include <gif_lib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct GifRect {
    int x, y, w, h; /* w == 0 means empty */
} GifRect;

/* Colour -> palette index lookup (open addressing; key 0 = empty slot, so
 * only opaque colours are stored). */
#define GIF_LOOK_SLOTS 1024
typedef struct GifLook {
    uint32_t key[GIF_LOOK_SLOTS];
    uint8_t idx[GIF_LOOK_SLOTS];
} GifLook;

/* A local colour table: visible colours, then the transparent index nvis. */
typedef struct GifLocal {
    int nvis;             /* visible colours, 0..255 */
    uint8_t rgb[256][3];  /* their RGB */
    GifLook look;         /* colour -> index */
    bool forced;          /* unchanged pixels must be transparent (quantized frame) */
} GifLocal;

/* Resolved palette mode. */
enum { GIF_M_GLOBAL_EXACT, GIF_M_GLOBAL_QUANT, GIF_M_LOCAL, GIF_M_SHARED };

/* Disposal candidates, in order of preference. */
enum { GIF_D_NONE, GIF_D_BACKGROUND, GIF_D_PREVIOUS, GIF_ND };
static const int gif_disposal_code[GIF_ND] = {DISPOSE_DO_NOT, DISPOSE_BACKGROUND,
                                              DISPOSE_PREVIOUS};

/* Candidate encodings of a frame (see gif_pick). */
enum { GIF_V_OPAQUE, GIF_V_RUNS, GIF_V_ALL, GIF_V_BEST, GIF_V_BEST_LOW, GIF_NV };

struct GifEnc {
    RsCtx *ctx;
    char *path;           /* target file (owned copy) */
    char *tmp;            /* temporary file beside it (owned) */
    FILE *f;              /* the temporary file, NULL once closed */
    int w, h;             /* animation size */
    size_t npx;           /* w * h */
    GifEncOpts opts;      /* copy of the options */
    QzPalette spal;       /* GIF_PAL_SHARED: copy of the caller's palette */
    GifEncStats stats;    /* counters */
    bool failed;          /* an earlier call failed */
    int mode;             /* GIF_M_*, resolved */
    int colors;           /* colour budget 2..256 */
    /* pass 1 (two-pass modes): frames spilled to a temporary file */
    FILE *spill;          /* records: delay, rect, rect pixels */
    QzHist *hist;         /* colours of every frame */
    bool local_fits;      /* every changed rectangle has <= 255 visible colours */
    bool any_trans;       /* some frame has a transparent pixel */
    int spilled;          /* frames in the spill file */
    /* palette */
    QzPalette pal;        /* global palette (global and shared modes) */
    GifLook *glook;       /* GIF_M_GLOBAL_EXACT: colour -> index */
    int trans;            /* global transparent index, or -1 */
    /* giflib */
    GifFileType *gif;     /* the output */
    GifLzw *lzw;          /* the compressor */
    uint8_t *best;        /* the smallest candidate's compressed data */
    size_t best_cap;      /* its capacity */
    size_t best_len;      /* its length */
    int best_bits;        /* its minimum code size */
    /* full-frame buffers */
    uint32_t *src, *src_prev;       /* normalized source of this and the previous frame */
    uint32_t *cur, *after, *before; /* target of this frame, of the pending one, screen
                                       before the pending one */
    uint8_t *idx_cur, *idx_prev;    /* global indices of cur and after */
    uint8_t *keep;                  /* remap: pixel unchanged since the previous source */
    uint8_t *px, *fr;               /* rect-sized: indices and free flags of a frame */
    uint8_t *px2, *fr2;             /* rect-sized: a variant's indices and free flags */
    /* the pending frame */
    bool pending;         /* a frame waits for its disposal */
    GifRect prect;        /* its rectangle */
    int pdelay;           /* its delay */
    GifLocal *plocal;     /* its local table (local mode), else unused */
    GifLocal *clocal;     /* scratch table for the current frame */
    int nframes;          /* frames encoded (second pass or streaming) */
    int nadded;           /* frames added by the caller */
};

/* {====== Small helpers ======} */

static inline uint32_t gif_ld(const uint8_t *p)
{
    uint32_t v;
    memcpy(&v, p, 4);
    return v;
}

/* Alpha threshold: < 128 becomes 0 (all channels), else alpha 255. */
static inline uint32_t gif_norm(const uint8_t *p)
{
    if (p[3] < 128)
        return 0;
    uint8_t q[4] = {p[0], p[1], p[2], 255};
    return gif_ld(q);
}

static void gif_normalize(const RsImage *im, uint32_t *out)
{
    for (int y = 0; y < im->h; y++) {
        const uint8_t *p = rs_px(im, 0, y);
        for (int x = 0; x < im->w; x++)
            out[(size_t)y * im->w + x] = gif_norm(p + 4 * x);
    }
}

static inline size_t gif_look_slot(const GifLook *l, uint32_t key)
{
    uint32_t h = (key ^ (key >> 15)) * 0x9E3779B1u;
    size_t i = (h >> 22) & (GIF_LOOK_SLOTS - 1);
    while (l->key[i] && l->key[i] != key)
        i = (i + 1) & (GIF_LOOK_SLOTS - 1);
    return i;
}

static void gif_look_put(GifLook *l, uint32_t key, int idx)
{
    size_t i = gif_look_slot(l, key);
    l->key[i] = key;
    l->idx[i] = (uint8_t)idx;
}

/* Index of an opaque colour, or -1 if absent. */
static inline int gif_look_get(const GifLook *l, uint32_t key)
{
    size_t i = gif_look_slot(l, key);
    return l->key[i] ? l->idx[i] : -1;
}

static bool gif_rect_has(const GifRect *r, int x, int y)
{
    return x >= r->x && x < r->x + r->w && y >= r->y && y < r->y + r->h;
}

static void gif_rect_add(GifRect *r, int x, int y)
{
    if (r->w == 0) {
        *r = (GifRect){x, y, 1, 1};
        return;
    }
    int x1 = r->x + r->w > x + 1 ? r->x + r->w : x + 1;
    int y1 = r->y + r->h > y + 1 ? r->y + r->h : y + 1;
    r->x = x < r->x ? x : r->x;
    r->y = y < r->y ? y : r->y;
    r->w = x1 - r->x;
    r->h = y1 - r->y;
}

/* Bounding box of the pixels where a and b differ. */
static GifRect gif_diff_box(const uint32_t *a, const uint32_t *b, int w, int h)
{
    GifRect r = {0, 0, 0, 0};
    for (int y = 0; y < h; y++) {
        const uint32_t *pa = a + (size_t)y * w, *pb = b + (size_t)y * w;
        int x0 = 0, x1 = w - 1;
        while (x0 < w && pa[x0] == pb[x0])
            x0++;
        if (x0 == w)
            continue;
        while (pa[x1] == pb[x1])
            x1--;
        gif_rect_add(&r, x0, y);
        gif_rect_add(&r, x1, y);
    }
    return r;
}

/* A failure from giflib: name the file and the reason. */
static int gif_failed(GifEnc *e);

static int gif_fail_code(GifEnc *e, int code)
{
    const char *msg = GifErrorString(code);
    e->failed = true;
    if (e->ctx->stopped) /* the write was refused because a limit was reached */
        return gif_failed(e);
    return rs_fail(e->ctx, "cannot write '%s': %s", e->path,
                   msg && code ? msg : "GIF encoder error");
}

/* {====== giflib plumbing ======} */

static int gif_write_file(GifFileType *g, const GifByteType *buf, int len)
{
    GifEnc *e = g->UserData;
    if (!e->f) /* closing giflib after the file was abandoned: nothing to write */
        return len;
    size_t n = fwrite(buf, 1, (size_t)len, e->f);
    e->stats.bytes += (long)n;
    return (int)n;
}

/* A giflib colour map of n colours (col, step bytes apart), padded with black
 * to a power of two >= 2 (giflib accepts only powers of two: imaging.md
 * 2.4 #3). NULL when out of memory. */
static ColorMapObject *gif_map(const uint8_t *col, size_t step, int n)
{
    GifColorType c[256];
    memset(c, 0, sizeof c);
    int size = 2;
    while (size < n)
        size *= 2;
    for (int i = 0; i < n; i++) {
        c[i].Red = col[i * step];
        c[i].Green = col[i * step + 1];
        c[i].Blue = col[i * step + 2];
    }
    return GifMakeMapObject(size, c);
}

/* NETSCAPE2.0 application extension (imaging.md 2.4 #5): loop count 0 is
 * forever; N plays in all are N - 1 repeats after the first. */
static int gif_put_loop(GifFileType *g, int loop)
{
    if (loop < 0 || loop == 1)
        return GIF_OK;
    int n = loop == 0 ? 0 : loop - 1;
    unsigned char blk[3] = {1, (unsigned char)(n & 0xFF), (unsigned char)(n >> 8)};
    if (EGifPutExtensionLeader(g, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(g, 11, "NETSCAPE2.0") == GIF_ERROR ||
        EGifPutExtensionBlock(g, 3, blk) == GIF_ERROR || EGifPutExtensionTrailer(g) == GIF_ERROR)
        return GIF_ERROR;
    return GIF_OK;
}

/* Open one giflib writer and write the header and screen descriptor. */
static GifFileType *gif_open_writer(GifEnc *e, OutputFunc fn, const ColorMapObject *gmap,
                                    int *err)
{
    GifFileType *g = EGifOpen(e, fn, err);
    if (!g)
        return NULL;
    EGifSetGifVersion(g, true); /* before the screen descriptor, or it says GIF87a */
    int bg = e->trans >= 0 && gmap ? e->trans : 0;
    if (EGifPutScreenDesc(g, e->w, e->h, 8, bg, gmap) == GIF_ERROR) {
        *err = g->Error;
        EGifCloseFile(g, NULL);
        return NULL;
    }
    return g;
}

/* Write the file header (screen descriptor, global table, loop extension). */
static int gif_start(GifEnc *e)
{
    bool global = e->mode != GIF_M_LOCAL;
    ColorMapObject *gmap = global ? gif_map(e->pal.rgba[0], 4, e->pal.n) : NULL;
    if (global && !gmap)
        return gif_fail_code(e, E_GIF_ERR_NOT_ENOUGH_MEM);
    int err = 0;
    e->gif = gif_open_writer(e, gif_write_file, gmap, &err);
    GifFreeMapObject(gmap); /* the writer keeps its own copy */
    if (!e->gif)
        return gif_fail_code(e, err ? err : E_GIF_ERR_NOT_ENOUGH_MEM);
    if (gif_put_loop(e->gif, e->opts.loop) == GIF_ERROR)
        return gif_fail_code(e, e->gif->Error);
    e->stats.global_palette = global;
    return RS_OK;
}

/* Write one image: descriptor (and local table), then the compressed data
 * (sub-blocks as made by gif_lzw) and the empty end block. giflib writes
 * the minimum code size byte from the table's BitsPerPixel; with the global
 * table that is lowered for the image to the bits its largest index needs
 * (as gifsicle does), then restored. */
static int gif_put_image(GifFileType *g, const GifRect *r, const ColorMapObject *map,
                         const uint8_t *data, size_t len, int bits)
{
    int saved = g->SColorMap ? g->SColorMap->BitsPerPixel : 0;
    if (!map && g->SColorMap)
        g->SColorMap->BitsPerPixel = bits;
    int rc = EGifPutImageDesc(g, r->x, r->y, r->w, r->h, false, map);
    if (g->SColorMap)
        g->SColorMap->BitsPerPixel = saved;
    if (rc == GIF_ERROR)
        return GIF_ERROR;
    for (size_t at = 0; at < len; at += (size_t)data[at] + 1u)
        if ((at == 0 ? EGifPutCode(g, 0, data) : EGifPutCodeNext(g, data + at)) == GIF_ERROR)
            return GIF_ERROR;
    return EGifPutCodeNext(g, NULL);
}

static int gif_put_gcb(GifFileType *g, int disposal, int delay, int trans)
{
    GraphicsControlBlock gcb = {disposal, false, delay, trans};
    GifByteType ext[4];
    EGifGCBToExtension(&gcb, ext);
    return EGifPutExtension(g, GRAPHICS_EXT_FUNC_CODE, 4, ext);
}

/* {====== Writing the pending frame ======} */

/* Index of the pending frame's target at pixel i (an opaque pixel). */
static inline int gif_index(const GifEnc *e, size_t i)
{
    if (e->mode == GIF_M_LOCAL) {
        int k = gif_look_get(&e->plocal->look, e->after[i]);
        return k < 0 ? 0 : k;
    }
    return e->idx_prev[i];
}

/* The pending frame's pixels over r (which may extend past its rectangle;
 * those pixels must stay transparent): indices into px, and in fr whether a
 * pixel is free (its target equals the screen under it, so it may be the
 * transparent index tidx instead). Returns true if px holds tidx. */
static bool gif_pixels(GifEnc *e, const GifRect *r, int tidx)
{
    bool forced = e->mode == GIF_M_LOCAL && e->plocal->forced, used = false;
    for (int y = 0; y < r->h; y++) {
        size_t row = (size_t)(r->y + y) * e->w + r->x, o = (size_t)y * r->w;
        for (int x = 0; x < r->w; x++) {
            size_t i = row + x;
            bool in = gif_rect_has(&e->prect, r->x + x, r->y + y);
            bool same = e->after[i] == e->before[i];
            bool clear = tidx >= 0 && (e->after[i] == 0 || !in || (same && forced));
            e->px[o + x] = (uint8_t)(clear ? tidx : gif_index(e, i));
            e->fr[o + x] = !clear && same && tidx >= 0;
            used |= clear;
        }
    }
    return used;
}

/* GIF_V_RUNS: a stretch of free pixels turns transparent only if it holds
 * two or more colours (one colour is a single LZW-friendly run already), as
 * gifsicle's -O2 does (imaging.md 2.2). */
static void gif_runs(GifEnc *e, size_t n, int tidx)
{
    memcpy(e->px2, e->px, n);
    for (size_t x = 0; x < n;) {
        if (!e->fr[x]) {
            x++;
            continue;
        }
        size_t s = x;
        bool mixed = false;
        while (x < n && e->fr[x]) {
            mixed |= e->px[x] != e->px[s];
            x++;
        }
        if (mixed)
            memset(e->px2 + s, tidx, x - s);
    }
}

/* Minimum code size for a table of n entries (giflib: at least 2). */
static int gif_min_bits(int n)
{
    int b = 2;
    while ((1 << b) < n)
        b++;
    return b;
}

/* Keep out (len bytes, code size bits) in e->best if, with its table, it
 * is the smallest so far. */
static int gif_keep(GifEnc *e, const uint8_t *out, size_t len, int bits, long table, long *best)
{
    if (*best >= 0 && (long)len + table >= *best)
        return RS_OK;
    if (len > e->best_cap) {
        uint8_t *nb = rs_realloc(e->ctx, e->best, len);
        if (!nb)
            return e->failed = true, RS_ERR;
        e->best = nb;
        e->best_cap = len;
    }
    memcpy(e->best, out, len);
    e->best_len = len;
    e->best_bits = bits;
    *best = (long)len + table;
    return RS_OK;
}

/* Compress one candidate and keep it if it is the smallest so far. */
static int gif_try(GifEnc *e, const GifLzwIn *in, long table, long *best)
{
    const uint8_t *out;
    size_t len;
    if (gif_lzw_encode(e->ctx, e->lzw, in, &out, &len) != RS_OK)
        return e->failed = true, RS_ERR;
    return gif_keep(e, out, len, in->min_bits, table, best);
}

/* Largest index in px[0..n), counting only pixels that are not free when
 * fr is not NULL. */
static int gif_top(const uint8_t *px, const uint8_t *fr, size_t n)
{
    int top = 0;
    for (size_t i = 0; i < n; i++)
        if (!(fr && fr[i]) && px[i] > top)
            top = px[i];
    return top;
}

/* GIF_V_BEST_LOW: free pixels whose colour index is at least 1 << bits must
 * be transparent, so that the code size can be bits. */
static void gif_restrict(GifEnc *e, size_t n, int tidx, int bits)
{
    for (size_t i = 0; i < n; i++) {
        bool out = e->fr[i] && e->px[i] >= 1 << bits;
        e->px2[i] = out ? (uint8_t)tidx : e->px[i];
        e->fr2[i] = out ? 0 : e->fr[i];
    }
}

/* The pending frame's local table without (0) and with (1) the transparent
 * slot (local mode), or none (global modes). */
static int gif_local_maps(GifEnc *e, ColorMapObject *maps[2])
{
    maps[0] = maps[1] = NULL;
    if (e->mode != GIF_M_LOCAL)
        return RS_OK;
    GifLocal *l = e->plocal;
    maps[0] = gif_map(l->rgb[0], 3, l->nvis);
    maps[1] = gif_map(l->rgb[0], 3, l->nvis + 1);
    if (!maps[0] || !maps[1])
        return gif_fail_code(e, E_GIF_ERR_NOT_ENOUGH_MEM);
    return RS_OK;
}

/* Code size of a candidate: a local table fixes it; with the global table
 * it follows the largest index written (top, and tidx if it may appear). */
static int gif_bits(const GifEnc *e, int top, int tidx, bool with_t)
{
    if (e->mode == GIF_M_LOCAL)
        return gif_min_bits(e->plocal->nvis + with_t);
    return gif_min_bits((with_t && tidx > top ? tidx : top) + 1);
}

/* Compress the candidates over r and keep the smallest in e->best: the
 * colours as they are (OPAQUE); free stretches of two or more colours made
 * transparent (RUNS); every free pixel transparent (ALL); free pixels
 * chosen while compressing (BEST), also restricted to low indices for a
 * smaller code size (BEST_LOW). Returns the winner or -1; *with_t says
 * whether it may use the transparent index. */
static int gif_pick(GifEnc *e, const GifRect *r, int tidx, bool *with_t)
{
    bool local = e->mode == GIF_M_LOCAL;
    size_t n = (size_t)r->w * r->h;
    bool forced_t = gif_pixels(e, r, tidx);
    if (rs_tick(e->ctx, n) != RS_OK)
        return -1;
    bool any_free = tidx >= 0 && memchr(e->fr, 1, n) != NULL;
    int top_all = gif_top(e->px, NULL, n), top_req = gif_top(e->px, e->fr, n);
    long best = -1;
    int bv = -1;
    for (int v = 0; v < GIF_NV && (v == 0 || any_free); v++) {
        if (rs_tick(e->ctx, n) != RS_OK) /* each candidate: a pass or two */
            return -1;
        GifLzwIn in = {e->px, NULL, n, tidx, 0, GIF_LZW_COLOUR};
        bool t = v != GIF_V_OPAQUE || forced_t;
        int top = v == GIF_V_ALL || v == GIF_V_BEST_LOW ? top_req : top_all;
        if (v == GIF_V_RUNS) {
            gif_runs(e, n, tidx);
            in.px = e->px2;
            top = gif_top(e->px2, NULL, n);
        }
        in.min_bits = gif_bits(e, top, tidx, t);
        if (v == GIF_V_BEST_LOW) {
            if (local || in.min_bits >= gif_bits(e, top_all, tidx, true))
                continue; /* no smaller code size to win */
            gif_restrict(e, n, tidx, in.min_bits);
            in.px = e->px2;
        }
        in.free = v == GIF_V_ALL || v == GIF_V_BEST ? e->fr : v == GIF_V_BEST_LOW ? e->fr2 : NULL;
        in.mode = v == GIF_V_ALL ? GIF_LZW_ALT : v >= GIF_V_BEST ? GIF_LZW_BEST : GIF_LZW_COLOUR;
        long prev = best;
        if (gif_try(e, &in, local ? 3L << in.min_bits : 0, &best) != RS_OK)
            return -1;
        if (best != prev) {
            bv = v;
            *with_t = t;
        }
    }
    return bv;
}

/* Write the pending frame over r with the given disposal. */
static int gif_flush(GifEnc *e, int disp, const GifRect *r)
{
    int tidx = e->mode == GIF_M_LOCAL ? e->plocal->nvis : e->trans;
    ColorMapObject *maps[2];
    bool with_t = false;
    int rc = gif_local_maps(e, maps);
    if (rc == RS_OK && gif_pick(e, r, tidx, &with_t) < 0)
        rc = e->ctx->stopped ? RS_STOP : RS_ERR;
    if (rc == RS_OK) {
        if (gif_put_gcb(e->gif, gif_disposal_code[disp], e->pdelay, with_t ? tidx : -1) ==
                GIF_ERROR ||
            gif_put_image(e->gif, r, maps[with_t], e->best, e->best_len, e->best_bits) ==
                GIF_ERROR)
            rc = gif_fail_code(e, e->gif->Error);
    }
    GifFreeMapObject(maps[0]);
    GifFreeMapObject(maps[1]);
    if (rc == RS_OK) {
        e->stats.frames++;
        e->stats.disposal[gif_disposal_code[disp]]++;
        e->stats.transparent += with_t;
        e->stats.local_palettes += e->mode == GIF_M_LOCAL;
    }
    return rc;
}

/* {====== Choosing the pending frame's disposal ======} */

/* What the next frame costs on the screen a disposal leaves. */
typedef struct GifDisp {
    GifRect box;    /* pixels of the next target that differ from that screen */
    size_t changed; /* how many */
    bool ok;        /* no target-transparent pixel lies over an opaque one */
} GifDisp;

/* Evaluate the three disposals of the pending frame against cur. */
static void gif_eval(const GifEnc *e, GifDisp d[GIF_ND])
{
    memset(d, 0, sizeof(GifDisp) * GIF_ND);
    for (int j = 0; j < GIF_ND; j++)
        d[j].ok = true;
    for (int y = 0; y < e->h; y++) {
        size_t row = (size_t)y * e->w;
        for (int x = 0; x < e->w; x++) {
            uint32_t t = e->cur[row + x], a = e->after[row + x];
            uint32_t scr[GIF_ND] = {a, gif_rect_has(&e->prect, x, y) ? 0 : a,
                                    e->before[row + x]};
            for (int j = 0; j < GIF_ND; j++)
                if (t != scr[j]) {
                    gif_rect_add(&d[j].box, x, y);
                    d[j].changed++;
                    d[j].ok &= t != 0;
                }
        }
    }
}

/* Pick a disposal: "none" unless another one makes the next frame at least
 * 10% cheaper (cost: its rectangle's area plus 4 per changed pixel). If no
 * disposal works (pixels must turn transparent outside the pending
 * rectangle), use "background" over the rectangle grown to cover them;
 * *r receives the rectangle to write the pending frame over. */
static int gif_choose(const GifEnc *e, const GifDisp d[GIF_ND], GifRect *r)
{
    *r = e->prect;
    int best = -1;
    double best_cost = 0;
    for (int j = 0; j < GIF_ND; j++) {
        if (!d[j].ok)
            continue;
        double cost = (double)d[j].box.w * d[j].box.h + 4.0 * d[j].changed;
        if (best < 0 || cost < 0.9 * best_cost) {
            best = j;
            best_cost = cost;
        }
    }
    if (best >= 0)
        return best;
    for (int y = 0; y < e->h; y++)
        for (int x = 0; x < e->w; x++) {
            size_t i = (size_t)y * e->w + x;
            if (e->cur[i] == 0 && e->after[i] != 0)
                gif_rect_add(r, x, y);
        }
    return GIF_D_BACKGROUND;
}

static void gif_swap32(uint32_t **a, uint32_t **b)
{
    uint32_t *t = *a;
    *a = *b;
    *b = t;
}

/* After the pending frame was written with disposal disp over r, make
 * `before` the screen the next frame is drawn on. */
static void gif_dispose(GifEnc *e, int disp, const GifRect *r)
{
    if (disp == GIF_D_PREVIOUS)
        return;
    gif_swap32(&e->before, &e->after);
    if (disp == GIF_D_BACKGROUND)
        for (int y = r->y; y < r->y + r->h; y++)
            memset(e->before + (size_t)y * e->w + r->x, 0, (size_t)r->w * 4);
}

/* {====== Targets ======} */

/* An RsImage over a packed buffer region (no allocation). */
static RsImage gif_view(const GifEnc *e, uint32_t *buf, const GifRect *r)
{
    RsImage im = {r->w, r->h, (size_t)e->w * 4,
                  (uint8_t *)(buf + (size_t)r->y * e->w + r->x), false};
    return im;
}

/* Global palettes: indices of src into idx_cur, target into cur. Pixels
 * unchanged since the previous source keep their index. */
static int gif_target_global(GifEnc *e)
{
    if (e->mode == GIF_M_GLOBAL_EXACT) {
        for (size_t i = 0; i < e->npx; i++) {
            uint32_t v = e->src[i];
            e->idx_cur[i] = (uint8_t)(v ? gif_look_get(e->glook, v) : e->trans);
        }
    } else {
        bool keep = e->nframes > 0;
        if (keep) {
            for (size_t i = 0; i < e->npx; i++)
                e->keep[i] = e->src[i] == e->src_prev[i];
            memcpy(e->idx_cur, e->idx_prev, e->npx);
        }
        GifRect all = {0, 0, e->w, e->h};
        RsImage im = gif_view(e, e->src, &all);
        int rc = qz_remap_into(e->ctx, &im, &e->pal, e->opts.dither, 0, 0, e->idx_cur,
                               (size_t)e->w, keep ? e->keep : NULL, (size_t)e->w);
        if (rc != RS_OK)
            return e->failed = true, rc;
    }
    for (size_t i = 0; i < e->npx; i++)
        e->cur[i] = gif_ld(e->pal.rgba[e->idx_cur[i]]);
    return RS_OK;
}

/* Local table of the visible colours of cur over r; false if more than 255. */
static bool gif_local_exact(GifEnc *e, const GifRect *r, GifLocal *l)
{
    memset(l, 0, sizeof *l);
    for (int y = r->y; y < r->y + r->h; y++)
        for (int x = r->x; x < r->x + r->w; x++) {
            uint32_t v = e->cur[(size_t)y * e->w + x];
            if (v == 0 || gif_look_get(&l->look, v) >= 0)
                continue;
            if (l->nvis == 255)
                return false;
            memcpy(l->rgb[l->nvis], &v, 3);
            gif_look_put(&l->look, v, l->nvis++);
        }
    return true;
}

/* Quantize the changed pixels of cur over r to a local table of at most
 * colors - 1 visible colours (unchanged pixels stay as the screen shows
 * them, so they must be written transparent: l->forced). */
static int gif_local_quant(GifEnc *e, const GifRect *r, GifLocal *l)
{
    QzHist *h = qz_hist_new(e->ctx);
    int rc = h ? RS_OK : RS_ERR;
    for (int y = r->y; rc == RS_OK && y < r->y + r->h; y++)
        for (int x = r->x; rc == RS_OK && x < r->x + r->w; x++) {
            size_t i = (size_t)y * e->w + x;
            e->keep[i] = e->cur[i] == e->before[i] || e->cur[i] == 0;
            if (!e->keep[i])
                rc = qz_hist_add_pixels(e->ctx, h, (const uint8_t *)&e->cur[i], 1);
        }
    QzPalette p;
    if (rc == RS_OK)
        rc = qz_palette(e->ctx, h, e->colors - 1, &p);
    qz_hist_free(e->ctx, h);
    RsImage im = gif_view(e, e->cur, r);
    uint8_t *idx = e->px;
    memset(idx, 0, (size_t)r->w * r->h); /* kept pixels still pass FS error: keep in range */
    if (rc == RS_OK)
        rc = qz_remap_into(e->ctx, &im, &p, e->opts.dither, r->x, r->y, idx, (size_t)r->w,
                           e->keep + (size_t)r->y * e->w + r->x, (size_t)e->w);
    if (rc != RS_OK)
        return e->failed = true, rc;
    memset(l, 0, sizeof *l);
    for (int i = 0; i < p.n; i++) {
        memcpy(l->rgb[i], p.rgba[i], 3);
        gif_look_put(&l->look, gif_ld(p.rgba[i]), i);
    }
    l->nvis = p.n;
    l->forced = true;
    for (int y = 0; y < r->h; y++)
        for (int x = 0; x < r->w; x++) {
            size_t i = (size_t)(r->y + y) * e->w + r->x + x;
            if (!e->keep[i])
                e->cur[i] = gif_ld(p.rgba[idx[(size_t)y * r->w + x]]);
        }
    e->stats.quantized = true;
    return RS_OK;
}

/* {====== Encoding one frame ======} */

/* The target of the current frame before its rectangle is known. */
static int gif_target(GifEnc *e)
{
    if (e->mode == GIF_M_LOCAL) { /* unchanged source pixels keep what is shown */
        bool keep = e->nframes > 0;
        for (size_t i = 0; i < e->npx; i++)
            e->cur[i] = keep && e->src[i] == e->src_prev[i] ? e->after[i] : e->src[i];
        return RS_OK;
    }
    return gif_target_global(e);
}

/* Make the current frame (cur, drawn on before over r) the pending one. */
static void gif_make_pending(GifEnc *e, const GifRect *r, int delay)
{
    e->prect = *r;
    e->pdelay = delay;
    gif_swap32(&e->after, &e->cur);
    gif_swap32(&e->src_prev, &e->src);
    uint8_t *t = e->idx_prev;
    e->idx_prev = e->idx_cur;
    e->idx_cur = t;
    GifLocal *l = e->plocal;
    e->plocal = e->clocal;
    e->clocal = l;
    e->pending = true;
    e->nframes++;
}

/* One pass over the screen done: counted as work (rs_tick), so a limit of
 * the run stops a large frame between its passes. */
static int gif_pass(GifEnc *e)
{
    return rs_tick(e->ctx, e->npx) != RS_OK ? (e->failed = true, RS_STOP) : RS_OK;
}

/* Encode the normalized frame in e->src. */
static int gif_encode(GifEnc *e, int delay)
{
    int rc = gif_target(e);
    if (rc != RS_OK || (rc = gif_pass(e)) != RS_OK)
        return rc;
    GifRect r = {0, 0, e->w, e->h};
    if (e->pending) {
        GifDisp d[GIF_ND];
        GifRect wr;
        gif_eval(e, d);
        if ((rc = gif_pass(e)) != RS_OK)
            return rc;
        int disp = gif_choose(e, d, &wr);
        if (gif_flush(e, disp, &wr) != RS_OK || gif_pass(e) != RS_OK)
            return RS_ERR;
        gif_dispose(e, disp, &wr);
        r = gif_diff_box(e->cur, e->before, e->w, e->h);
        if (r.w == 0)
            r = (GifRect){0, 0, 1, 1}; /* nothing changed: one pixel keeps the delay */
    } else {
        memset(e->before, 0, e->npx * 4); /* the first frame covers the whole screen */
    }
    if (e->mode == GIF_M_LOCAL && !gif_local_exact(e, &r, e->clocal) &&
        (rc = gif_local_quant(e, &r, e->clocal)) != RS_OK)
        return rc;
    gif_make_pending(e, &r, delay);
    return rs_tick(e->ctx, e->npx);
}

/* {====== Two passes: spilling frames ======}
 * A record is: delay, x, y, w, h (int32 each), then the w*h changed-rectangle
 * pixels of the normalized frame, row by row. */

/* Whether the visible colours of src over r fit a local table. */
static bool gif_fits_local(GifEnc *e, const GifRect *r)
{
    GifLook *l = &e->clocal->look;
    memset(l, 0, sizeof *l);
    int n = 0;
    for (int y = r->y; y < r->y + r->h; y++)
        for (int x = r->x; x < r->x + r->w; x++) {
            uint32_t v = e->src[(size_t)y * e->w + x];
            if (v == 0 || gif_look_get(l, v) >= 0)
                continue;
            if (++n > 255)
                return false;
            gif_look_put(l, v, 0);
        }
    return true;
}

static int gif_spill_frame(GifEnc *e, int delay)
{
    GifRect r = {0, 0, e->w, e->h};
    if (e->spilled > 0)
        r = gif_diff_box(e->src, e->src_prev, e->w, e->h);
    int32_t hdr[5] = {delay, r.x, r.y, r.w, r.h};
    bool ok = fwrite(hdr, sizeof hdr, 1, e->spill) == 1;
    for (int y = r.y; ok && y < r.y + r.h; y++) {
        ok = fwrite(e->src + (size_t)y * e->w + r.x, 4, (size_t)r.w, e->spill) == (size_t)r.w;
        if (rs_tick(e->ctx, (uint64_t)r.w) != RS_OK)
            return e->failed = true, RS_STOP;
    }
    if (!ok) {
        e->failed = true;
        return rs_fail(e->ctx, "cannot write '%s': temporary file: write failed", e->path);
    }
    if (e->local_fits && !gif_fits_local(e, &r))
        e->local_fits = false;
    if (rs_tick(e->ctx, e->npx) != RS_OK)
        return e->failed = true, RS_STOP;
    for (size_t i = 0; i < e->npx && !e->any_trans; i++)
        e->any_trans = e->src[i] == 0;
    int rc = RS_OK;
    for (int y = 0; rc == RS_OK && y < e->h; y++) {
        rc = qz_hist_add_pixels(e->ctx, e->hist, (const uint8_t *)(e->src + (size_t)y * e->w),
                                (size_t)e->w);
        if (rc == RS_OK && rs_tick(e->ctx, (uint64_t)e->w) != RS_OK)
            rc = RS_STOP;
    }
    if (rc != RS_OK)
        return e->failed = true, rc;
    gif_swap32(&e->src, &e->src_prev);
    e->spilled++;
    return rs_tick(e->ctx, e->npx);
}

/* Read the next record onto e->src (which holds the previous frame). */
static int gif_spill_read(GifEnc *e, int *delay, GifRect *r)
{
    int32_t hdr[5];
    bool ok = fread(hdr, sizeof hdr, 1, e->spill) == 1 && hdr[1] >= 0 && hdr[2] >= 0 &&
              hdr[3] >= 0 && hdr[4] >= 0 && hdr[1] + hdr[3] <= e->w && hdr[2] + hdr[4] <= e->h;
    for (int y = 0; ok && y < hdr[4]; y++) {
        uint32_t *row = e->src + (size_t)(hdr[2] + y) * e->w + hdr[1];
        ok = fread(row, 4, (size_t)hdr[3], e->spill) == (size_t)hdr[3];
    }
    if (!ok) {
        e->failed = true;
        return rs_fail(e->ctx, "cannot write '%s': temporary file: read failed", e->path);
    }
    *delay = hdr[0];
    *r = (GifRect){hdr[1], hdr[2], hdr[3], hdr[4]};
    return RS_OK;
}

/* Start reading the spill file again from the first frame. */
static int gif_rewind(GifEnc *e)
{
    if (fseek(e->spill, 0, SEEK_SET) != 0) {
        e->failed = true;
        return rs_fail(e->ctx, "cannot write '%s': temporary file: seek failed", e->path);
    }
    memset(e->src_prev, 0, e->npx * 4);
    return RS_OK;
}

/* The global palette from the histogram: exact when it fits. */
static int gif_global_palette(GifEnc *e)
{
    size_t n = qz_hist_colors(e->hist);
    size_t vis = n - (e->any_trans ? 1 : 0);
    bool want_t = e->any_trans || e->spilled > 1; /* transparency helps frame differencing */
    int rc;
    if (qz_hist_exact(e->hist) && vis + want_t <= 256)
        rc = want_t ? qz_palette_reserve(e->ctx, e->hist, vis ? (int)vis + 1 : 2, &e->pal)
                    : qz_palette(e->ctx, e->hist, vis ? (int)vis : 1, &e->pal);
    else if (qz_hist_exact(e->hist) && vis <= 256 && !e->any_trans)
        rc = qz_palette(e->ctx, e->hist, 256, &e->pal); /* exact, no transparent slot */
    else {
        e->stats.quantized = true;
        rc = want_t ? qz_palette_reserve(e->ctx, e->hist, e->colors, &e->pal)
                    : qz_palette(e->ctx, e->hist, e->colors, &e->pal);
    }
    if (rc != RS_OK)
        return e->failed = true, rc;
    e->trans = e->pal.transparent;
    e->mode = e->stats.quantized ? GIF_M_GLOBAL_QUANT : GIF_M_GLOBAL_EXACT;
    return RS_OK;
}

/* Which palette entries the pixels of src over r that changed since
 * src_prev need (nearest entries, no dither): need[k] for k < pal.n. */
static int gif_frame_needs(GifEnc *e, const GifRect *r, uint8_t *need)
{
    for (int y = r->y; y < r->y + r->h; y++)
        for (int x = r->x; x < r->x + r->w; x++) {
            size_t i = (size_t)y * e->w + x;
            e->keep[i] = e->src[i] == e->src_prev[i];
        }
    RsImage im = gif_view(e, e->src, r);
    memset(e->px, 0, (size_t)r->w * r->h);
    int rc = qz_remap_into(e->ctx, &im, &e->pal, QZ_DITHER_NONE, r->x, r->y, e->px,
                           (size_t)r->w, e->keep + (size_t)r->y * e->w + r->x, (size_t)e->w);
    if (rc != RS_OK)
        return e->failed = true, rc;
    memset(need, 0, 256);
    for (int y = 0; y < r->h; y++)
        for (int x = 0; x < r->w; x++)
            if (!e->keep[(size_t)(r->y + y) * e->w + r->x + x])
                need[e->px[(size_t)y * r->w + x]] = 1;
    return RS_OK;
}

/* A record of the needs file: the entries one frame needs, and whether the
 * frame still counts in the ranking. */
typedef struct GifNeed {
    uint8_t need[256];
    uint8_t active;
} GifNeed;

/* Replay the spill file and write every frame's needs (after the first) to
 * f; pen[k] counts the frames needing entry k. */
static int gif_collect_needs(GifEnc *e, FILE *f, uint32_t *pen)
{
    if (gif_rewind(e) != RS_OK)
        return RS_ERR;
    for (int k = 0; k < e->spilled; k++) {
        int delay;
        GifRect r;
        GifNeed nd;
        memcpy(e->src, e->src_prev, e->npx * 4);
        if (gif_pass(e) != RS_OK || gif_spill_read(e, &delay, &r) != RS_OK || gif_pass(e) != RS_OK)
            return e->ctx->stopped ? RS_STOP : RS_ERR;
        if (k > 0) {
            int rc = gif_frame_needs(e, &r, nd.need);
            if (rc != RS_OK)
                return rc;
            nd.active = 1;
            for (int c = 0; c < 256; c++)
                pen[c] += nd.need[c];
            if (fwrite(&nd, sizeof nd, 1, f) != 1)
                return e->failed = true, rs_fail(e->ctx, "cannot write '%s': temporary file: "
                                                 "write failed", e->path);
        }
        gif_swap32(&e->src, &e->src_prev);
    }
    return RS_OK;
}

/* Entry c takes the highest free index: every frame still counted that
 * needs c now has a large index anyway, so it stops counting for others. */
static int gif_retire(GifEnc *e, FILE *f, int c, uint32_t *pen)
{
    if (pen[c] == 0)
        return RS_OK; /* no counted frame needs it */
    rewind(f);
    GifNeed nd;
    for (long at = 0; fread(&nd, sizeof nd, 1, f) == 1; at += (long)sizeof nd) {
        if (!nd.active || !nd.need[c])
            continue;
        for (int k = 0; k < 256; k++)
            pen[k] -= nd.need[k];
        nd.active = 0;
        if (fseek(f, at, SEEK_SET) != 0 || fwrite(&nd, sizeof nd, 1, f) != 1 ||
            fseek(f, at + (long)sizeof nd, SEEK_SET) != 0)
            return e->failed = true, rs_fail(e->ctx, "cannot write '%s': temporary file: "
                                             "write failed", e->path);
    }
    return RS_OK;
}

/* Order the global palette so that as many frames as possible use only low
 * indices, and so get a smaller LZW code size (gif_put_image): the
 * transparent entry is 0; the other indices are filled from the top, each
 * time with the entry needed by the fewest frames still counted (gifsicle
 * ranks its global map the same way, imaging.md 2.2). The frames' needs go
 * to a temporary file, so memory does not grow with the frame count. */
static int gif_order_palette(GifEnc *e)
{
    uint32_t pen[256] = {0};
    int n = e->pal.n, slot[256];
    bool placed[256] = {false};
    FILE *f = tmpfile();
    if (!f)
        return e->failed = true, rs_fail(e->ctx, "cannot write '%s': no temporary file",
                                        e->path);
    setvbuf(f, NULL, _IOFBF, (size_t)1 << 16); /* as the spill file's */
    int rc = gif_collect_needs(e, f, pen);
    if (e->trans >= 0) {
        placed[e->trans] = true;
        slot[0] = e->trans;
    }
    for (int s = n - 1; rc == RS_OK && s >= (e->trans >= 0 ? 1 : 0); s--) {
        int c = -1;
        for (int k = n - 1; k >= 0; k--) /* ties: the later (brighter) entry */
            if (!placed[k] && (c < 0 || pen[k] < pen[c]))
                c = k;
        placed[c] = true;
        slot[s] = c;
        rc = gif_retire(e, f, c, pen);
    }
    fclose(f);
    if (rc != RS_OK)
        return rc;
    QzPalette p = e->pal;
    for (int i = 0; i < n; i++)
        memcpy(p.rgba[i], e->pal.rgba[slot[i]], 4);
    p.transparent = e->trans >= 0 ? 0 : -1;
    e->pal = p;
    e->trans = p.transparent;
    return RS_OK;
}

/* Decide the palette after pass 1 (see GifPalMode). */
static int gif_resolve(GifEnc *e)
{
    bool fits = qz_hist_exact(e->hist) && qz_hist_colors(e->hist) <= 256;
    if (!fits && e->opts.palette == GIF_PAL_AUTO && e->local_fits) {
        e->mode = GIF_M_LOCAL;
        e->trans = -1;
        return RS_OK;
    }
    int rc = gif_global_palette(e);
    if (rc != RS_OK || (rc = gif_order_palette(e)) != RS_OK)
        return rc;
    if (e->mode == GIF_M_GLOBAL_EXACT) {
        e->glook = rs_calloc(e->ctx, 1, sizeof *e->glook);
        if (!e->glook)
            return e->failed = true, RS_ERR;
        for (int i = 0; i < e->pal.n; i++)
            if (i != e->trans)
                gif_look_put(e->glook, gif_ld(e->pal.rgba[i]), i);
    }
    return RS_OK;
}

/* Second pass: encode every spilled frame. */
static int gif_replay(GifEnc *e)
{
    int rc = gif_resolve(e);
    if (rc != RS_OK || (rc = gif_start(e)) != RS_OK || (rc = gif_rewind(e)) != RS_OK)
        return rc;
    for (int k = 0; k < e->spilled; k++) {
        int delay = 0;
        GifRect r;
        memcpy(e->src, e->src_prev, e->npx * 4);
        if (gif_pass(e) != RS_OK || gif_spill_read(e, &delay, &r) != RS_OK || gif_pass(e) != RS_OK)
            return e->ctx->stopped ? RS_STOP : RS_ERR;
        if ((rc = gif_encode(e, delay)) != RS_OK)
            return e->failed = true, rc;
    }
    return RS_OK;
}

/* {====== Public API ======} */

static int gif_check_opts(RsCtx *ctx, const GifEncOpts *o, int w, int h)
{
    if (w < 1 || h < 1 || w > 65535 || h > 65535)
        return rs_fail(ctx, "GIF size %dx%d is out of range (1..65535 per side)", w, h);
    if (rs_image_check_size(ctx, w, h, 0, 0) != RS_OK)
        return RS_ERR;
    if (o->loop < -1 || o->loop > 65536)
        return rs_fail(ctx, "loop must be 0 (forever), 1..65536 plays or -1, got %d", o->loop);
    if (o->colors != 0 && (o->colors < 2 || o->colors > 256))
        return rs_fail(ctx, "colors must be between 2 and 256 for a GIF, got %d", o->colors);
    if (o->palette < GIF_PAL_AUTO || o->palette > GIF_PAL_SHARED)
        return rs_fail(ctx, "unknown GIF palette mode %d", (int)o->palette);
    if (o->palette == GIF_PAL_SHARED && (!o->shared || o->shared->n < 1 || o->shared->n > 256))
        return rs_fail(ctx, "a shared GIF palette needs 1..256 colours");
    if (o->dither < QZ_DITHER_NONE || o->dither > QZ_DITHER_FS)
        return rs_fail(ctx, "unknown dither %d", (int)o->dither);
    return RS_OK;
}

/* Copy the caller's palette: alpha < 128 is the transparent entry, the rest
 * opaque; a transparent entry is added when there is room. */
static void gif_shared_palette(GifEnc *e, const QzPalette *in)
{
    QzPalette *p = &e->pal;
    memset(p, 0, sizeof *p);
    p->transparent = -1;
    for (int i = 0; i < in->n; i++) {
        bool t = in->rgba[i][3] < 128;
        if (t && p->transparent >= 0)
            continue;
        if (t)
            p->transparent = p->n;
        else
            memcpy(p->rgba[p->n], in->rgba[i], 3), p->rgba[p->n][3] = 255;
        p->n++;
    }
    if (p->transparent < 0 && p->n < 256)
        p->transparent = p->n++;
    e->trans = p->transparent;
    e->spal = *p;
}

/* Allocate the full-frame buffers. */
static int gif_alloc(GifEnc *e)
{
    size_t n4;
    if (!rs_mul2(e->npx, 4, &n4))
        return rs_fail(e->ctx, "out of memory");
    /* clearing a buffer is a pass over the screen: counted (a huge screen
     * may reach a limit before its first frame) */
    uint32_t **b32[] = {&e->src, &e->src_prev, &e->cur, &e->after, &e->before};
    for (size_t i = 0; i < sizeof b32 / sizeof b32[0]; i++)
        if (!(*b32[i] = rs_calloc(e->ctx, e->npx, 4)) || rs_tick(e->ctx, e->npx) != RS_OK)
            return e->ctx->stopped ? RS_STOP : RS_ERR;
    uint8_t **b8[] = {&e->idx_cur, &e->idx_prev, &e->keep, &e->px, &e->fr, &e->px2, &e->fr2};
    for (size_t i = 0; i < sizeof b8 / sizeof b8[0]; i++)
        if (!(*b8[i] = rs_calloc(e->ctx, e->npx, 1)) || rs_tick(e->ctx, e->npx / 4) != RS_OK)
            return e->ctx->stopped ? RS_STOP : RS_ERR;
    if (!(e->plocal = rs_calloc(e->ctx, 1, sizeof(GifLocal))) ||
        !(e->clocal = rs_calloc(e->ctx, 1, sizeof(GifLocal))) || !(e->lzw = gif_lzw_new(e->ctx, e->npx)))
        return RS_ERR;
    e->best_cap = e->npx * 2 + 1024; /* above the compressor's worst case: never grows */
    if (!(e->best = rs_malloc(e->ctx, e->best_cap)))
        return RS_ERR;
    return RS_OK;
}

/* Free everything but the struct's output state. */
static void gif_release(GifEnc *e)
{
    RsCtx *ctx = e->ctx;
    if (e->gif)
        EGifCloseFile(e->gif, NULL);
    e->gif = NULL;
    gif_lzw_free(ctx, e->lzw);
    if (e->spill)
        fclose(e->spill);
    e->spill = NULL;
    qz_hist_free(ctx, e->hist);
    void *bufs[] = {e->src, e->src_prev, e->cur, e->after, e->before, e->idx_cur, e->idx_prev,
                    e->keep, e->px, e->fr, e->px2, e->fr2, e->best, e->plocal, e->clocal,
                    e->glook, e->path};
    for (size_t i = 0; i < sizeof bufs / sizeof bufs[0]; i++)
        rs_free(ctx, bufs[i]);
    rs_free(ctx, e);
}

/* Set up the mode-dependent state: the spill file and histogram for the
 * two-pass modes, the palette for the streaming ones. */
static int gif_setup_mode(GifEnc *e, const GifEncOpts *o)
{
    e->trans = -1;
    if (o->palette == GIF_PAL_SHARED) {
        e->mode = GIF_M_SHARED;
        gif_shared_palette(e, o->shared);
        e->opts.shared = &e->spal;
    } else if (o->palette == GIF_PAL_LOCAL) {
        e->mode = GIF_M_LOCAL;
    } else {
        e->local_fits = true;
        e->hist = qz_hist_new(e->ctx);
        if (!e->hist)
            return RS_ERR;
        e->spill = tmpfile();
        if (!e->spill)
            return rs_fail(e->ctx, "cannot write '%s': no temporary file for the frames",
                           e->path);
        /* whole frames go through it: a large buffer saves system calls,
         * which cost most where files are memory (the browser build) */
        setvbuf(e->spill, NULL, _IOFBF, (size_t)1 << 16);
    }
    return RS_OK;
}

GifEnc *gif_enc_open(RsCtx *ctx, const char *path, int w, int h, const GifEncOpts *opts)
{
    GifEncOpts o = opts ? *opts : (GifEncOpts){0};
    if (gif_check_opts(ctx, &o, w, h) != RS_OK)
        return NULL;
    GifEnc *e = rs_calloc(ctx, 1, sizeof *e);
    if (!e)
        return NULL;
    e->ctx = ctx;
    e->w = w;
    e->h = h;
    e->npx = (size_t)w * (size_t)h;
    e->opts = o;
    e->colors = o.colors ? o.colors : 256;
    if (!(e->path = rs_strdup(ctx, path)) || gif_alloc(e) != RS_OK ||
        gif_setup_mode(e, &o) != RS_OK || !(e->f = rs_atomic_open(ctx, path, &e->tmp))) {
        gif_release(e);
        return NULL;
    }
    return e;
}

/* The answer to any call after a failure: stopped stays stopped. */
static int gif_failed(GifEnc *e)
{
    if (e->ctx->stopped) {
        snprintf(e->ctx->err, sizeof e->ctx->err, "stopped");
        return RS_STOP;
    }
    return rs_fail(e->ctx, "GIF encoder for '%s' already failed", e->path);
}

int gif_enc_add_frame(GifEnc *e, const RsImage *frame, int delay_cs)
{
    if (e->failed)
        return gif_failed(e);
    if (frame->w != e->w || frame->h != e->h)
        return rs_fail(e->ctx, "frame size %dx%d does not match the animation's %dx%d", frame->w,
                       frame->h, e->w, e->h);
    if (delay_cs < 0 || delay_cs > 65535)
        return rs_fail(e->ctx, "frame delay must be 0..65535 hundredths of a second, got %d",
                       delay_cs);
    gif_normalize(frame, e->src);
    e->nadded++;
    int rc = gif_pass(e);
    if (rc != RS_OK)
        return gif_failed(e);
    if (e->spill)
        rc = gif_spill_frame(e, delay_cs);
    else if ((rc = e->nadded == 1 ? gif_start(e) : RS_OK) == RS_OK)
        rc = gif_encode(e, delay_cs);
    if (rc != RS_OK)
        e->failed = true;
    return rc != RS_OK && e->ctx->stopped ? gif_failed(e) : rc;
}

/* Write everything still held and the trailer. */
static int gif_finish(GifEnc *e)
{
    if (e->failed)
        return gif_failed(e);
    if (e->nadded == 0)
        return rs_fail(e->ctx, "cannot write '%s': no frames", e->path);
    int rc = e->spill ? gif_replay(e) : RS_OK;
    if (rc != RS_OK)
        return rc;
    if (gif_flush(e, GIF_D_NONE, &e->prect) != RS_OK)
        return RS_ERR;
    int err = 0;
    rc = EGifCloseFile(e->gif, &err);
    e->gif = NULL;
    return rc == GIF_ERROR ? gif_fail_code(e, err) : RS_OK;
}

int gif_enc_close(GifEnc *e)
{
    int rc = gif_finish(e);
    int rc2 = rs_atomic_close(e->ctx, e->f, e->tmp, e->path, rc == RS_OK);
    e->f = NULL;
    if (rc == RS_OK && rc2 == RS_OK && e->opts.stats)
        *e->opts.stats = e->stats;
    gif_release(e);
    return rc != RS_OK ? rc : rc2;
}

void gif_enc_abort(GifEnc *e)
{
    if (!e)
        return;
    char err[sizeof e->ctx->err];
    memcpy(err, e->ctx->err, sizeof err); /* aborting is not a new failure */
    rs_atomic_close(e->ctx, e->f, e->tmp, e->path, false);
    e->f = NULL;
    memcpy(e->ctx->err, err, sizeof err);
    gif_release(e);
}

int gif_write_single(RsCtx *ctx, const char *path, const RsImage *im, const GifEncOpts *opts)
{
    GifEncOpts o = opts ? *opts : (GifEncOpts){0};
    o.loop = -1;
    GifEnc *e = gif_enc_open(ctx, path, im->w, im->h, &o);
    if (!e)
        return RS_ERR;
    int rc = gif_enc_add_frame(e, im, 0);
    if (rc != RS_OK) {
        gif_enc_abort(e);
        return rc;
    }
    return gif_enc_close(e);
}
