/* png_opt: smallest lossless PNG by colour-type analysis and a filter x zlib
 * search in memory; palette PNGs; colour-count search for a byte budget. */
#include "png_opt.h"

#include "png_io.h"

#include <stdint.h>
#include <errno.h>
#include <string.h>
#include <zlib.h>

/* {====== Analysis ======} */

#define HBITS 10
#define HSIZE (1 << HBITS) /* hash slots for up to 257 distinct colours */

/* What the pixels need. Colours are packed R | G<<8 | B<<16 | A<<24. */
typedef struct Stats {
    bool opaque;          /* every alpha is 255 */
    bool gray;            /* every pixel has R == G == B */
    bool keyable;         /* alpha is 0/255, every alpha-0 pixel has one RGB
                           * (the key) and no opaque pixel has it */
    uint8_t key[3];       /* that RGB */
    int gray_depth;       /* smallest depth 1/2/4/8 holding every gray value */
    int ncolors;          /* distinct RGBA colours; 257 means "more than 256" */
    uint32_t color[256];  /* the colours in order of first appearance */
    uint32_t count[256];  /* pixels of each */
    uint32_t hkey[HSIZE]; /* hash table colour -> index, hidx -1 = empty */
    int16_t hidx[HSIZE];
} Stats;

static uint32_t pack(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* The four bytes of a pixel as one word (equal words, equal pixels). */
static inline uint32_t pixel_word(const uint8_t *p)
{
    uint32_t w;
    memcpy(&w, p, 4);
    return w;
}

/* Smallest PNG gray depth that stores 8-bit value v exactly. */
static int gray_depth_of(int v)
{
    return v % 255 == 0 ? 1 : v % 85 == 0 ? 2 : v % 17 == 0 ? 4 : 8;
}

/* Index of colour c in the table, or -1 (inserting when asked and room). */
static int color_find(Stats *s, uint32_t c, bool insert)
{
    uint32_t h = (c * 2654435761u) >> (32 - HBITS);
    while (s->hidx[h] >= 0) {
        if (s->hkey[h] == c)
            return s->hidx[h];
        h = (h + 1) & (HSIZE - 1);
    }
    if (!insert)
        return -1;
    if (s->ncolors >= 256) {
        s->ncolors = 257;
        return -1;
    }
    s->hkey[h] = c;
    s->hidx[h] = (int16_t)s->ncolors;
    s->color[s->ncolors] = c;
    s->count[s->ncolors] = 0;
    return s->ncolors++;
}

/* Pass over the pixels: opacity, grayness, depth, colours, the key. */
static int stats_scan(RsCtx *ctx, Stats *s, const RsImage *im, bool *one_key)
{
    bool have_key = false;
    for (int y = 0; y < im->h; y++) {
        if (rs_tick(ctx, (uint64_t)im->w) != RS_OK)
            return RS_STOP;
        const uint8_t *p = rs_px(im, 0, y);
        uint32_t last = 0;
        int last_i = -1; /* a pixel equal to the one before changes nothing but its count */
        for (int x = 0; x < im->w; x++, p += 4) {
            uint32_t c = pack(p);
            if (last_i >= 0 && c == last) {
                uint32_t word = pixel_word(p);
                int x0 = x;
                while (x + 1 < im->w && pixel_word(p + 4) == word)
                    x++, p += 4;
                s->count[last_i] += (uint32_t)(x - x0 + 1);
                continue;
            }
            last_i = -1;
            if (p[3] != 255)
                s->opaque = false;
            if (p[3] != 0 && p[3] != 255)
                *one_key = false;
            if (s->gray && (p[0] != p[1] || p[1] != p[2]))
                s->gray = false;
            if (s->gray && s->gray_depth < 8 && gray_depth_of(p[0]) > s->gray_depth)
                s->gray_depth = gray_depth_of(p[0]);
            if (p[3] == 0 && !have_key) {
                memcpy(s->key, p, 3);
                have_key = true;
            } else if (p[3] == 0 && memcmp(s->key, p, 3) != 0) {
                *one_key = false;
            }
            if (s->ncolors <= 256) {
                int i = color_find(s, c, true);
                if (i >= 0) {
                    s->count[i]++;
                    last = c, last_i = i;
                }
            }
        }
    }
    return RS_OK;
}

static int stats_build(RsCtx *ctx, Stats *s, const RsImage *im)
{
    memset(s, 0, sizeof *s);
    memset(s->hidx, 0xFF, sizeof s->hidx);
    s->opaque = s->gray = true;
    s->gray_depth = 1;
    bool one_key = true;
    if (stats_scan(ctx, s, im, &one_key) != RS_OK)
        return RS_STOP;
    s->keyable = false;
    if (s->opaque || !one_key)
        return RS_OK;
    for (int y = 0; y < im->h; y++) {
        const uint8_t *p = rs_px(im, 0, y);
        for (int x = 0; x < im->w; x++, p += 4)
            if (p[3] == 255 && memcmp(p, s->key, 3) == 0)
                return RS_OK;
    }
    s->keyable = true;
    return RS_OK;
}

/* {====== Candidate encodings (unfiltered scanlines) ======} */

typedef struct Raw {
    int ctype, depth;     /* PNG colour type and bit depth */
    int w, h;
    size_t rowbytes;      /* bytes per scanline, without the filter byte */
    int bpp;              /* filter distance in bytes, >= 1 */
    uint8_t *rows;        /* h * rowbytes, owned; NULL when the rows are streamed */
    int npal;             /* PLTE entries, 0 if none */
    uint8_t plte[768];
    int ntrns;            /* tRNS payload bytes, 0 if none */
    uint8_t trns[256];
    int scale;            /* gray: 255 / (2^depth - 1) */
    int16_t inv[256];     /* palette: the index of each stats colour */
} Raw;

static void raw_free(RsCtx *ctx, Raw *r)
{
    rs_free(ctx, r->rows);
    r->rows = NULL;
}

/* Bytes of the file besides the IDAT payload. */
static size_t raw_overhead(const Raw *r)
{
    size_t n = 8 + 25 + 12 + 12;
    if (r->npal)
        n += 12 + 3 * (size_t)r->npal;
    if (r->ntrns)
        n += 12 + (size_t)r->ntrns;
    return n;
}

/* The shape of an encoding: colour type, depth, row size. */
static void raw_shape(Raw *r, const RsImage *im, int ctype, int depth)
{
    static const int chans[7] = {1, 0, 3, 1, 2, 0, 4};
    memset(r, 0, sizeof *r);
    r->ctype = ctype;
    r->depth = depth;
    r->w = im->w;
    r->h = im->h;
    int bits = chans[ctype] * depth;
    r->rowbytes = ((size_t)im->w * (size_t)bits + 7) / 8;
    r->bpp = bits >= 8 ? bits / 8 : 1;
}

/* Samples of `depth` bits packed from the most significant bit of each
 * byte, as PNG rows hold them; the last byte's unused bits are 0. */
typedef struct Bits {
    uint8_t *o;
    unsigned acc;
    int n, depth;
} Bits;

static inline void bits_put(Bits *b, unsigned v)
{
    b->acc = b->acc << b->depth | v;
    b->n += b->depth;
    if (b->n == 8)
        *b->o++ = (uint8_t)b->acc, b->acc = 0, b->n = 0;
}

/* n samples of value v: whole bytes of them at once. */
static inline void bits_run(Bits *b, unsigned v, int n)
{
    for (; n > 0 && b->n; n--)
        bits_put(b, v);
    int per = 8 / b->depth, bytes = n / per;
    if (bytes) {
        memset(b->o, (int)(v * (255u / ((1u << b->depth) - 1))), (size_t)bytes);
        b->o += bytes;
    }
    for (n -= bytes * per; n > 0; n--)
        bits_put(b, v);
}

static inline void bits_end(Bits *b)
{
    if (b->n)
        *b->o = (uint8_t)(b->acc << (8 - b->n));
}

/* One row of pixels p (RGBA) in encoding r, into o. */
static void pack_row(const Raw *r, Stats *s, const uint8_t *p, uint8_t *o)
{
    int w = r->w;
    Bits b = {o, 0, 0, r->depth};
    switch (r->ctype) {
    case 3: { /* a run of one colour is looked up once */
        for (int x = 0, n; x < w; x += n, p += 4 * n) {
            uint32_t c = pixel_word(p);
            unsigned v = (unsigned)r->inv[color_find(s, pack(p), false)];
            for (n = 1; x + n < w && pixel_word(p + 4 * n) == c; n++)
                ;
            bits_run(&b, v, n);
        }
        bits_end(&b);
        break;
    }
    case 0:
        for (int x = 0; x < w; x++, p += 4)
            bits_put(&b, (unsigned)(p[0] / r->scale));
        bits_end(&b);
        break;
    case 4:
        for (int x = 0; x < w; x++, p += 4, o += 2)
            o[0] = p[0], o[1] = p[3];
        break;
    case 2:
        for (int x = 0; x < w; x++, p += 4, o += 3)
            o[0] = p[0], o[1] = p[1], o[2] = p[2];
        break;
    default:
        memcpy(o, p, (size_t)w * 4);
        break;
    }
}

/* Pack every row into r->rows. */
static int raw_fill(RsCtx *ctx, Raw *r, const RsImage *im, Stats *s)
{
    size_t n;
    if (!rs_mul2(r->rowbytes, (size_t)im->h, &n))
        return rs_fail(ctx, "out of memory");
    r->rows = rs_malloc(ctx, n);
    if (!r->rows)
        return RS_ERR;
    for (int y = 0; y < im->h; y++) {
        if (rs_tick(ctx, (uint64_t)im->w) != RS_OK)
            return RS_STOP;
        pack_row(r, s, rs_px(im, 0, y), r->rows + (size_t)y * r->rowbytes);
    }
    return RS_OK;
}

/* Gray (ctype 0, depth d, optional key) or 8-bit GA / RGB / RGBA. */
static void raw_direct(Raw *r, const RsImage *im, const Stats *s)
{
    int ctype = s->gray ? (s->opaque || s->keyable ? 0 : 4) : (s->opaque || s->keyable ? 2 : 6);
    int depth = ctype == 0 ? s->gray_depth : 8;
    raw_shape(r, im, ctype, depth);
    r->scale = 255 / ((1 << depth) - 1);
    if (!s->opaque && s->keyable) {
        int nk = ctype == 0 ? 1 : 3;
        for (int c = 0; c < nk; c++) {
            r->trns[2 * c] = 0;
            r->trns[2 * c + 1] = (uint8_t)(s->key[c] / r->scale);
        }
        r->ntrns = 2 * nk;
    }
}

static int pal_depth(int n)
{
    return n <= 2 ? 1 : n <= 4 ? 2 : n <= 16 ? 4 : 8;
}

/* Palette orderings to try. Entries with alpha < 255 always come first.
 * ORD_CHAIN is a greedy nearest-neighbour path through the colours (from
 * the darkest), so similar colours get neighbouring indices — anti-aliased
 * edges then filter to small differences. */
enum { ORD_FREQ, ORD_FIRST, ORD_LUMA, ORD_GIVEN, ORD_CHAIN };

/* Sort key of stats entry i under an ordering (smaller first). */
static uint64_t ord_key(const Stats *s, int i, int ord, const int *rank)
{
    uint32_t c = s->color[i];
    uint64_t opaque = (c >> 24) == 255;
    uint64_t k;
    if (ord == ORD_FREQ)
        k = (uint64_t)(0xFFFFFFFFu - s->count[i]) << 9;
    else if (ord == ORD_LUMA)
        k = (uint64_t)(299 * (c & 255) + 587 * (c >> 8 & 255) + 114 * (c >> 16 & 255)) << 17 |
            (uint64_t)(c >> 24) << 9;
    else if (ord == ORD_GIVEN)
        k = (uint64_t)rank[i] << 9;
    else
        k = 0;
    return opaque << 50 | k | (uint64_t)i;
}

static int color_dist(uint32_t a, uint32_t b)
{
    int d = 0;
    for (int k = 0; k < 32; k += 8) {
        int x = (int)(a >> k & 255) - (int)(b >> k & 255);
        d += x * x;
    }
    return d;
}

static void ord_perm(const Stats *s, int ord, const int *rank, int *perm);

/* The nearest-neighbour chain: transparent entries first (by luma), then
 * from the darkest opaque colour always the closest unused one. */
static void chain_perm(const Stats *s, int *perm)
{
    bool used[256] = {false};
    int n = 0;
    ord_perm(s, ORD_FREQ, NULL, perm); /* gives the starting order */
    int start = 0;
    while (start < s->ncolors && (s->color[perm[start]] >> 24) != 255)
        used[perm[start++]] = true;
    n = start;
    if (n == s->ncolors)
        return;
    int cur = perm[start];
    int out[256];
    for (int i = 0; i < n; i++)
        out[i] = perm[i];
    while (n < s->ncolors) {
        out[n++] = cur;
        used[cur] = true;
        int best = -1, bd = 0;
        for (int i = 0; i < s->ncolors; i++)
            if (!used[i] && (best < 0 || color_dist(s->color[cur], s->color[i]) < bd)) {
                best = i;
                bd = color_dist(s->color[cur], s->color[i]);
            }
        if (best < 0)
            break;
        cur = best;
    }
    memcpy(perm, out, sizeof(int) * (size_t)s->ncolors);
}

/* perm[j] = stats index of the entry that gets palette index j. */
static void ord_perm(const Stats *s, int ord, const int *rank, int *perm)
{
    if (ord == ORD_CHAIN) {
        chain_perm(s, perm);
        return;
    }
    uint64_t key[256];
    for (int i = 0; i < s->ncolors; i++) {
        key[i] = ord_key(s, i, ord, rank);
        perm[i] = i;
    }
    for (int i = 1; i < s->ncolors; i++) /* insertion sort: n <= 256, keys unique */
        for (int j = i; j > 0 && key[perm[j - 1]] > key[perm[j]]; j--) {
            int t = perm[j];
            perm[j] = perm[j - 1];
            perm[j - 1] = t;
        }
}

/* Palette encoding under an ordering. */
static void raw_palette(Raw *r, const RsImage *im, const Stats *s, int ord, const int *rank)
{
    raw_shape(r, im, 3, pal_depth(s->ncolors));
    int perm[256];
    ord_perm(s, ord, rank, perm);
    r->npal = s->ncolors;
    for (int j = 0; j < s->ncolors; j++) {
        uint32_t c = s->color[perm[j]];
        r->inv[perm[j]] = (int16_t)j;
        r->plte[3 * j] = (uint8_t)c;
        r->plte[3 * j + 1] = (uint8_t)(c >> 8);
        r->plte[3 * j + 2] = (uint8_t)(c >> 16);
        if ((c >> 24) != 255) {
            r->trns[j] = (uint8_t)(c >> 24);
            r->ntrns = j + 1;
        }
    }
}

/* {====== Filtering ======} */

enum { F_MSAD = 5, F_ENTROPY = 6, F_COUNT = 7 };

static inline uint8_t paeth(int a, int b, int c)
{
    int p = a + b - c;
    int pa = p > a ? p - a : a - p, pb = p > b ? p - b : b - p, pc = p > c ? p - c : c - p;
    return (uint8_t)(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

/* Filter one row with type f (0..4). prev is the previous raw row or zeros. */
static void filter_row(int f, const uint8_t *cur, const uint8_t *prev, size_t n, int bpp,
                       uint8_t *out)
{
    size_t b = (size_t)bpp < n ? (size_t)bpp : n, i;
    switch (f) {
    case 0:
        memcpy(out, cur, n);
        break;
    case 1:
        memcpy(out, cur, b);
        for (i = b; i < n; i++)
            out[i] = (uint8_t)(cur[i] - cur[i - b]);
        break;
    case 2:
        for (i = 0; i < n; i++)
            out[i] = (uint8_t)(cur[i] - prev[i]);
        break;
    case 3:
        for (i = 0; i < b; i++)
            out[i] = (uint8_t)(cur[i] - prev[i] / 2);
        for (; i < n; i++)
            out[i] = (uint8_t)(cur[i] - (cur[i - b] + prev[i]) / 2);
        break;
    default:
        for (i = 0; i < b; i++)
            out[i] = (uint8_t)(cur[i] - prev[i]);
        for (; i < n; i++)
            out[i] = (uint8_t)(cur[i] - paeth(cur[i - b], prev[i], prev[i - b]));
        break;
    }
}

/* Minimum sum of absolute differences (bytes read as signed): lower wins. */
static uint64_t score_msad(const uint8_t *d, size_t n)
{
    uint64_t s = 0;
    for (size_t i = 0; i < n; i++)
        s += d[i] < 128 ? d[i] : 256 - d[i];
    return s;
}

/* log2(x) in 16.16 fixed point for x >= 1, integer-only (bit by bit
 * squaring), so choices never depend on the C library. */
static uint64_t log2_fix(uint32_t x)
{
    int ip = 31;
    while (!(x >> ip))
        ip--;
    uint64_t z = (uint64_t)x << (30 - ip); /* x / 2^ip in [1, 2), Q30 */
    uint64_t r = (uint64_t)ip << 16;
    for (int i = 15; i >= 0; i--) {
        z = (z * z) >> 30;
        if (z >= (2ull << 30)) {
            z >>= 1;
            r |= 1ull << i;
        }
    }
    return r;
}

/* Per-row filter choice. The entropy heuristic's cost of a row is its
 * Shannon cost n log n - sum c log c (16.16 bits; lower wins); clog[c] =
 * c log c for every count a row can have. tmp holds 5 filtered rows. */
typedef struct Chooser {
    size_t n;        /* bytes per row */
    int bpp;
    uint64_t *clog;  /* n + 1 entries */
    uint64_t nlogn;
    uint8_t *tmp;    /* 5 * n */
} Chooser;

static int chooser_init(RsCtx *ctx, Chooser *c, size_t n, int bpp)
{
    c->n = n;
    c->bpp = bpp;
    c->clog = rs_malloc(ctx, (n + 1) * sizeof *c->clog);
    c->tmp = rs_malloc(ctx, 5 * n);
    if (!c->clog || !c->tmp)
        return RS_ERR;
    c->clog[0] = 0;
    for (size_t k = 1; k <= n; k++)
        c->clog[k] = (uint64_t)k * log2_fix((uint32_t)k);
    c->nlogn = c->clog[n];
    return RS_OK;
}

static void chooser_free(RsCtx *ctx, Chooser *c)
{
    rs_free(ctx, c->clog);
    rs_free(ctx, c->tmp);
}

static uint64_t score_entropy(const Chooser *c, const uint8_t *d)
{
    uint32_t hist[256] = {0};
    for (size_t i = 0; i < c->n; i++)
        hist[d[i]]++;
    uint64_t s = 0;
    for (int v = 0; v < 256; v++)
        s += c->clog[hist[v]];
    return c->nlogn - s;
}

/* Filter row cur under strategy st (0..4 fixed, F_MSAD, F_ENTROPY); the
 * result goes to out[1..n] with its type in out[0]. Returns the type. */
static int choose_row(const Chooser *c, int st, const uint8_t *cur, const uint8_t *prev,
                      uint8_t *out)
{
    size_t n = c->n;
    int best = st < 5 ? st : 0;
    if (st < 5) {
        filter_row(best, cur, prev, n, c->bpp, out + 1);
    } else {
        uint64_t bs = UINT64_MAX;
        for (int f = 0; f < 5; f++) {
            uint8_t *t = c->tmp + (size_t)f * n;
            filter_row(f, cur, prev, n, c->bpp, t);
            uint64_t sc = st == F_MSAD ? score_msad(t, n) : score_entropy(c, t);
            if (sc < bs)
                bs = sc, best = f;
        }
        memcpy(out + 1, c->tmp + (size_t)best * n, n);
    }
    out[0] = (uint8_t)best;
    return best;
}

/* Build the filtered stream (filter byte + row) under strategy st, and the
 * per-row types. zero is one zero row. */
static int filter_image(RsCtx *ctx, const Raw *r, int st, uint8_t *out, uint8_t *types,
                        const Chooser *c, const uint8_t *zero)
{
    size_t n = r->rowbytes;
    for (int y = 0; y < r->h; y++) {
        if (rs_tick(ctx, n) != RS_OK)
            return RS_STOP;
        const uint8_t *cur = r->rows + (size_t)y * n, *prev = y ? cur - n : zero;
        types[y] = (uint8_t)choose_row(c, st, cur, prev, out + (size_t)y * (n + 1));
    }
    return RS_OK;
}

/* {====== zlib ======} */

typedef struct Zcfg {
    int level, mem, strat; /* strat PNG_ZSTRAT_LIBDEFLATE: libdeflate at level */
} Zcfg;

/* Bytes of input per deflate() call: a limit stops a trial between calls. */
#define Z_PIECE ((size_t)1 << 14)

static voidpf z_alloc(voidpf op, uInt items, uInt size)
{
    return rs_calloc(op, items, size);
}

static void z_free(voidpf op, voidpf p)
{
    rs_free(op, p);
}

/* A bounded memory sink for PngZ: full means the output passed cap. */
typedef struct MemCap {
    uint8_t *out;
    size_t n, cap;
    bool full;
} MemCap;

static int memcap_put(void *ud, const uint8_t *d, size_t n)
{
    MemCap *m = ud;
    if (n > m->cap - m->n) {
        m->full = true;
        return RS_ERR;
    }
    memcpy(m->out + m->n, d, n);
    m->n += n;
    return RS_OK;
}

/* The libdeflate trial: PngZ at level 9 (libdeflate's near-optimal parser). */
static int ld_run(RsCtx *ctx, const uint8_t *in, size_t n, uint8_t *out, size_t cap,
                  size_t *size)
{
    MemCap m = {out, 0, cap, false};
    PngZ *z = png_z_new(ctx, 9, false, memcap_put, &m);
    if (!z)
        return RS_ERR;
    int rc = png_z_put(z, in, n);
    if (rc == RS_OK)
        rc = png_z_finish(z);
    png_z_free(z);
    if (m.full)
        return RS_OK;
    if (rc == RS_OK)
        *size = m.n;
    return rc;
}

/* Deflate in[0..n) into out[0..cap): *size gets the size, or 0 if it does
 * not fit in cap (the trial is abandoned early). RS_OK, RS_ERR or RS_STOP. */
static int z_run(RsCtx *ctx, const uint8_t *in, size_t n, Zcfg c, uint8_t *out, size_t cap,
                 size_t *size)
{
    *size = 0;
    if (c.strat == PNG_ZSTRAT_LIBDEFLATE)
        return ld_run(ctx, in, n, out, cap, size);
    z_stream z;
    memset(&z, 0, sizeof z);
    z.zalloc = z_alloc;
    z.zfree = z_free;
    z.opaque = ctx;
    if (deflateInit2(&z, c.level, Z_DEFLATED, 15, c.mem, c.strat) != Z_OK)
        return rs_fail(ctx, "out of memory");
    int res = RS_OK;
    size_t pos = 0;
    z.next_out = out;
    while (res == RS_OK) {
        size_t k = n - pos < Z_PIECE ? n - pos : Z_PIECE;
        if (rs_tick(ctx, k) != RS_OK) {
            res = RS_STOP;
            break;
        }
        z.next_in = (Bytef *)in + pos;
        z.avail_in = (uInt)k;
        pos += k;
        int flush = pos == n ? Z_FINISH : Z_NO_FLUSH, zr = Z_OK;
        do {
            size_t room = cap - (size_t)(z.next_out - out);
            if (room == 0)
                break;
            z.avail_out = (uInt)(room > (1u << 30) ? (1u << 30) : room);
            zr = deflate(&z, flush);
        } while (zr == Z_OK && (z.avail_in > 0 || flush == Z_FINISH));
        if (cap == (size_t)(z.next_out - out) && zr != Z_STREAM_END)
            break; /* did not fit */
        if (zr == Z_STREAM_END) {
            *size = (size_t)(z.next_out - out);
            break;
        }
        if (zr != Z_OK)
            res = rs_fail(ctx, "PNG encoding failed (zlib)");
    }
    deflateEnd(&z);
    return res;
}

/* {====== The search ======} */

#define TOPK 3

typedef struct Top {
    size_t total;
    int raw, filter;
} Top;

typedef struct Search {
    RsCtx *ctx;
    Raw *raws;            /* candidate encodings */
    int nraws;
    uint8_t *filt;        /* filtered stream of the current (raw, filter) */
    uint8_t *types[F_COUNT]; /* per-row filter types of each strategy (dedup) */
    Chooser ch;           /* row filtering for raw ch_raw */
    int ch_raw;
    uint8_t *zero;        /* one zero row */
    uint8_t *zbest, *zwork; /* best IDAT payload; trial output */
    size_t zcap;
    size_t best;          /* best file size so far, SIZE_MAX none */
    size_t zbest_n;
    int braw, bfilter;
    Zcfg bcfg;
    Top top[TOPK];
    int ntop, k;          /* entries in top; how many to keep */
    int trials;
} Search;

/* Keep (raw, filter, total) in the top-k list, sorted by size (ties keep
 * the earlier trial first). */
static void top_add(Search *s, size_t total, int raw, int filter)
{
    int i;
    if (s->ntop < s->k)
        i = s->ntop++;
    else if (s->top[s->k - 1].total > total)
        i = s->k - 1;
    else
        return;
    s->top[i] = (Top){total, raw, filter};
    for (; i > 0 && s->top[i - 1].total > s->top[i].total; i--) {
        Top t = s->top[i];
        s->top[i] = s->top[i - 1];
        s->top[i - 1] = t;
    }
}

/* The abandon-above size for a trial of raw r: with a top list to fill, the
 * k-th best; otherwise the best. */
static size_t trial_cap(const Search *s, const Raw *r, bool ranking)
{
    size_t limit = s->best;
    if (ranking && s->ntop < s->k)
        limit = SIZE_MAX;
    else if (ranking)
        limit = s->top[s->ntop - 1].total;
    size_t over = raw_overhead(r);
    if (limit == SIZE_MAX)
        return s->zcap;
    if (limit <= over)
        return 0;
    size_t cap = limit - over;
    return cap < s->zcap ? cap : s->zcap;
}

/* Compress the current filtered stream of raw ri with cfg; record it. */
static int trial(Search *s, int ri, int filter, Zcfg cfg, bool ranking)
{
    const Raw *r = &s->raws[ri];
    size_t len = (size_t)r->h * (r->rowbytes + 1);
    if (s->ctx->stopped)
        return RS_STOP;   /* the stream may be half filtered */
    size_t cap = trial_cap(s, r, ranking);
    if (cap == 0)
        return RS_OK;
    s->trials++;
    size_t z;
    int rc = z_run(s->ctx, s->filt, len, cfg, s->zwork, cap, &z);
    if (rc != RS_OK || z == 0)
        return rc;
    size_t total = raw_overhead(r) + z;
    if (ranking)
        top_add(s, total, ri, filter);
    if (total < s->best) {
        uint8_t *t = s->zbest;
        s->zbest = s->zwork;
        s->zwork = t;
        s->zbest_n = z;
        s->best = total;
        s->braw = ri;
        s->bfilter = filter;
        s->bcfg = cfg;
    }
    return RS_OK;
}

/* Filter raw ri with strategy f; returns 0 if an earlier strategy already
 * gave the same per-row choice (nothing new to try). */
static int prepare(Search *s, int ri, int f, bool dedup)
{
    const Raw *r = &s->raws[ri];
    if (s->ch_raw != ri) {
        chooser_free(s->ctx, &s->ch);
        s->ch_raw = -1;
        if (chooser_init(s->ctx, &s->ch, r->rowbytes, r->bpp) != RS_OK)
            return RS_ERR;
        s->ch_raw = ri;
    }
    int rc = filter_image(s->ctx, r, f, s->filt, s->types[f], &s->ch, s->zero);
    if (rc != RS_OK)
        return rc;
    if (!dedup)
        return 1;
    for (int g = 0; g < f; g++)
        if (s->types[g] && memcmp(s->types[g], s->types[f], (size_t)s->raws[ri].h) == 0)
            return 0;
    return 1;
}

/* The one filter strategy of the quick encoding: per-row minimum entropy
 * for 8-bit samples, none for palette indices and packed gray. */
static int quick_filter(const Raw *r)
{
    return r->ctype == 3 || r->depth < 8 ? 0 : F_ENTROPY;
}

/* Which filter strategies an effort level (1..3) tries. */
static int filters_for(int effort, int *list)
{
    int n = 0;
    list[n++] = 0;
    if (effort >= 2)
        for (int f = 1; f <= 4; f++)
            list[n++] = f;
    list[n++] = F_MSAD;
    list[n++] = F_ENTROPY;
    return n;
}

/* Stage 1: every raw x filter strategy at zlib level 9, memLevel 9. */
static int stage1(Search *s, int effort)
{
    for (int ri = 0; ri < s->nraws; ri++) {
        Zcfg c9 = {9, 9, Z_DEFAULT_STRATEGY};
        int list[F_COUNT], nf = filters_for(effort, list);
        for (int i = 0; i < F_COUNT; i++)
            if (s->types[i])
                memset(s->types[i], 0xFF, (size_t)s->raws[ri].h);
        for (int i = 0; i < nf; i++) {
            int p = prepare(s, ri, list[i], true);
            if (p < 0)
                return p;
            if (p == 0)
                continue;
            int rc = trial(s, ri, list[i], c9, true);
            if (rc != RS_OK)
                return rc;
        }
    }
    return RS_OK;
}

/* The zlib settings stage 2 tries on the best few of stage 1. */
static int zcfgs_for(int effort, Zcfg *list)
{
    int n = 0;
    list[n++] = (Zcfg){12, 0, PNG_ZSTRAT_LIBDEFLATE};
    if (effort == 1) {
        list[n++] = (Zcfg){9, 9, Z_FILTERED};
    } else if (effort == 2) {
        list[n++] = (Zcfg){9, 8, Z_DEFAULT_STRATEGY};
        list[n++] = (Zcfg){9, 9, Z_FILTERED};
        list[n++] = (Zcfg){9, 8, Z_FILTERED};
        list[n++] = (Zcfg){9, 9, Z_RLE};
    } else if (effort >= 3) {
        for (int lv = 1; lv <= 9; lv++)
            for (int mem = 7; mem <= 9; mem++)
                for (int st = 0; st <= 1; st++)
                    if (!(lv == 9 && mem == 9 && st == 0))
                        list[n++] = (Zcfg){lv, mem, st ? Z_FILTERED : Z_DEFAULT_STRATEGY};
        list[n++] = (Zcfg){9, 9, Z_RLE};
        list[n++] = (Zcfg){9, 9, Z_HUFFMAN_ONLY};
    }
    return n;
}

static int stage2(Search *s, int effort)
{
    Zcfg list[64];
    int nc = zcfgs_for(effort, list);
    Top top[TOPK];
    int ntop = s->ntop;
    memcpy(top, s->top, sizeof top);
    for (int t = 0; t < ntop && nc > 0; t++) {
        int p = prepare(s, top[t].raw, top[t].filter, false);
        if (p < 0)
            return p;
        for (int i = 0; i < nc; i++) {
            int rc = trial(s, top[t].raw, top[t].filter, list[i], false);
            if (rc != RS_OK)
                return rc;
        }
    }
    return RS_OK;
}

/* {====== Output ======} */

static uint8_t *put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
    return p + 4;
}

/* Write a chunk (length, type, data, CRC of type + data) at p. */
static uint8_t *put_chunk(uint8_t *p, const char *type, const uint8_t *data, size_t n)
{
    p = put32(p, (uint32_t)n);
    memcpy(p, type, 4);
    if (n)
        memcpy(p + 4, data, n);
    uLong crc = crc32(0, p, (uInt)(n + 4));
    return put32(p + 4 + n, (uint32_t)crc);
}

/* Assemble the PNG file of the best trial. */
static int assemble(Search *s, uint8_t **out, size_t *n)
{
    static const uint8_t sig[8] = {0x89, 'P', 'N', 'G', 13, 10, 26, 10};
    const Raw *r = &s->raws[s->braw];
    uint8_t *f = rs_malloc(s->ctx, s->best);
    if (!f)
        return RS_ERR;
    uint8_t ihdr[13], *p = f;
    put32(ihdr, (uint32_t)r->w);
    put32(ihdr + 4, (uint32_t)r->h);
    ihdr[8] = (uint8_t)r->depth;
    ihdr[9] = (uint8_t)r->ctype;
    ihdr[10] = ihdr[11] = ihdr[12] = 0;
    memcpy(p, sig, 8);
    p = put_chunk(p + 8, "IHDR", ihdr, 13);
    if (r->npal)
        p = put_chunk(p, "PLTE", r->plte, 3 * (size_t)r->npal);
    if (r->ntrns)
        p = put_chunk(p, "tRNS", r->trns, (size_t)r->ntrns);
    p = put_chunk(p, "IDAT", s->zbest, s->zbest_n);
    p = put_chunk(p, "IEND", NULL, 0);
    *out = f;
    *n = (size_t)(p - f);
    return RS_OK;
}

static void fill_info(const Search *s, PngOptInfo *info)
{
    if (!info)
        return;
    const Raw *r = &s->raws[s->braw];
    info->color_type = r->ctype;
    info->bit_depth = r->depth;
    info->ncolors = r->npal;
    info->trns = r->ntrns > 0;
    info->filter = s->bfilter;
    info->zlevel = s->bcfg.level;
    info->zmem = s->bcfg.mem;
    info->zstrategy = s->bcfg.strat;
    info->trials = s->trials;
    info->bytes = s->best;
}

/* Scratch buffers sized for the largest raw. */
static int search_alloc(Search *s)
{
    size_t maxrow = 0, maxlen = 0;
    int maxh = 0;
    for (int i = 0; i < s->nraws; i++) {
        const Raw *r = &s->raws[i];
        size_t len = (size_t)r->h * (r->rowbytes + 1);
        maxrow = r->rowbytes > maxrow ? r->rowbytes : maxrow;
        maxlen = len > maxlen ? len : maxlen;
        maxh = r->h > maxh ? r->h : maxh;
    }
    /* zlib's bound for any level/memLevel/strategy: stored-block expansion */
    s->zcap = maxlen + (maxlen + 7) / 8 + (maxlen + 63) / 64 + 64;
    s->filt = rs_malloc(s->ctx, maxlen);
    s->ch_raw = -1;
    s->zero = rs_calloc(s->ctx, maxrow, 1);
    s->zbest = rs_malloc(s->ctx, s->zcap);
    s->zwork = rs_malloc(s->ctx, s->zcap);
    for (int f = 0; f < F_COUNT; f++)
        s->types[f] = rs_malloc(s->ctx, (size_t)maxh);
    bool ok = s->filt && s->zero && s->zbest && s->zwork;
    for (int f = 0; f < F_COUNT; f++)
        ok = ok && s->types[f];
    return ok ? RS_OK : RS_ERR;
}

static void search_free(Search *s)
{
    rs_free(s->ctx, s->filt);
    chooser_free(s->ctx, &s->ch);
    rs_free(s->ctx, s->zero);
    rs_free(s->ctx, s->zbest);
    rs_free(s->ctx, s->zwork);
    for (int f = 0; f < F_COUNT; f++)
        rs_free(s->ctx, s->types[f]);
    for (int i = 0; i < s->nraws; i++)
        raw_free(s->ctx, &s->raws[i]);
}

/* Run the search over the prepared raws and build the file. */
static int search_run(Search *s, int effort, uint8_t **out, size_t *n, PngOptInfo *info)
{
    s->best = SIZE_MAX;
    s->k = effort <= 1 ? 1 : effort == 2 ? 2 : 3;
    int rc = search_alloc(s);
    if (rc == RS_OK)
        rc = stage1(s, effort);
    if (rc == RS_OK)
        rc = stage2(s, effort);
    if (rc == RS_OK && s->ctx->stopped)
        rc = RS_STOP;   /* stopped in a step that does not say so (filter_image) */
    if (rc == RS_OK && s->best == SIZE_MAX)
        rc = rs_fail(s->ctx, "PNG encoding failed");
    if (rc == RS_OK)
        rc = assemble(s, out, n);
    if (rc == RS_OK)
        fill_info(s, info);
    return rc;
}

/* {====== Entry points ======} */

static int effort_of(const PngOptOpts *o)
{
    int e = o ? o->effort : PNG_OPT_DEFAULT;
    return e < 0 ? 0 : e > 3 ? 3 : e;
}

/* Bits per pixel of the direct (non-palette) encoding. */
static int direct_bits(const Stats *st)
{
    if (st->gray)
        return st->opaque || st->keyable ? st->gray_depth : 16;
    return st->opaque || st->keyable ? 24 : 32;
}

/* Which candidates the search (effort 1..3) builds: the palette when the
 * colours fit (for gray content only when it is narrower, except at 3) and
 * the direct encoding, with more palette orders from effort 2. With rank
 * (indexed input) only palettes and, for opaque or keyable gray content,
 * gray. Returns the count, or -1 out of memory. */
static int plan_raws(RsCtx *ctx, Raw *raws, const RsImage *im, Stats *st, int effort,
                     const int *rank)
{
    bool pal = st->ncolors <= 256;
    bool narrower = pal && pal_depth(st->ncolors) < direct_bits(st);
    bool want_pal = pal && (narrower || !st->gray || effort >= 3);
    bool want_direct = true;
    if (rank) { /* indexed input stays a palette image, or gray (an implicit palette) */
        want_pal = true;
        want_direct = st->gray && (st->opaque || st->keyable);
    }
    int n = 0;
    if (want_pal) {
        int ords[5], no = 0;
        ords[no++] = rank ? ORD_GIVEN : ORD_FREQ;
        if (effort >= 2) {
            if (rank)
                ords[no++] = ORD_FREQ;
            ords[no++] = ORD_FIRST;
            ords[no++] = ORD_LUMA;
            ords[no++] = ORD_CHAIN;
        }
        for (int i = 0; i < no; i++) {
            raw_palette(&raws[n], im, st, ords[i], rank);
            if (raw_fill(ctx, &raws[n++], im, st) != RS_OK)
                return -1;
        }
    }
    /* the direct encoding last: the palettes usually win, and their sizes
     * let its trials stop early */
    if (want_direct) {
        raw_direct(&raws[n], im, st);
        if (raw_fill(ctx, &raws[n++], im, st) != RS_OK)
            return -1;
    }
    return n;
}

/* The one encoding of the quick path: the palette when it has fewer bits
 * per pixel than the direct encoding, else the direct one; indexed input
 * stays a palette unless a gray depth holds it as compactly. */
static void quick_plan(Raw *r, const RsImage *im, const Stats *st, const int *rank)
{
    bool pal = st->ncolors <= 256;
    bool narrower = pal && pal_depth(st->ncolors) < direct_bits(st);
    bool use_pal = rank ? !(st->gray && (st->opaque || st->keyable) && !narrower) : narrower;
    if (use_pal)
        raw_palette(r, im, st, rank ? ORD_GIVEN : ORD_FREQ, rank);
    else
        raw_direct(r, im, st);
}

/* Where the quick encoding goes: a file or a growing buffer; IDAT bytes are
 * gathered into chunks of IDAT_MAX bytes. */
#define IDAT_MAX ((size_t)1 << 18)

typedef struct Out {
    RsCtx *ctx;
    FILE *f;          /* the file, or NULL: memory */
    uint8_t *mem;     /* memory output (owned) */
    size_t n, cap;
    uint8_t *idat;    /* IDAT_MAX bytes being gathered */
    size_t nidat;
} Out;

static int out_put(void *ud, const uint8_t *d, size_t n)
{
    Out *o = ud;
    if (o->f) { /* a failed write may be a limit reached by the file's stream */
        if (fwrite(d, 1, n, o->f) == n)
            return RS_OK;
        return o->ctx->stopped ? RS_STOP : rs_fail(o->ctx, "%s", strerror(errno));
    }
    if (rs_grow(o->ctx, (void **)&o->mem, &o->cap, o->n + n, 1) != RS_OK)
        return RS_ERR;
    memcpy(o->mem + o->n, d, n);
    o->n += n;
    return RS_OK;
}

static int idat_put(void *ud, const uint8_t *d, size_t n)
{
    Out *o = ud;
    while (n > 0) {
        size_t k = IDAT_MAX - o->nidat < n ? IDAT_MAX - o->nidat : n;
        memcpy(o->idat + o->nidat, d, k);
        o->nidat += k;
        d += k;
        n -= k;
        if (o->nidat == IDAT_MAX) {
            int rc = png_put_chunk(out_put, o, "IDAT", o->idat, IDAT_MAX);
            if (rc != RS_OK)
                return rc;
            o->nidat = 0;
        }
    }
    return RS_OK;
}

/* Signature, IHDR, PLTE and tRNS of encoding r. */
static int put_header(Out *o, const Raw *r)
{
    static const uint8_t sig[8] = {0x89, 'P', 'N', 'G', 13, 10, 26, 10};
    uint8_t ihdr[13];
    put32(ihdr, (uint32_t)r->w);
    put32(ihdr + 4, (uint32_t)r->h);
    ihdr[8] = (uint8_t)r->depth;
    ihdr[9] = (uint8_t)r->ctype;
    ihdr[10] = ihdr[11] = ihdr[12] = 0;
    int rc = out_put(o, sig, 8);
    if (rc == RS_OK)
        rc = png_put_chunk(out_put, o, "IHDR", ihdr, 13);
    if (rc == RS_OK && r->npal)
        rc = png_put_chunk(out_put, o, "PLTE", r->plte, 3 * (size_t)r->npal);
    if (rc == RS_OK && r->ntrns)
        rc = png_put_chunk(out_put, o, "tRNS", r->trns, (size_t)r->ntrns);
    return rc;
}

/* Pack, filter and compress the rows one by one into o's IDAT. */
static int quick_rows(RsCtx *ctx, const RsImage *im, Stats *st, const Raw *r, int level,
                      Out *o)
{
    size_t n = r->rowbytes;
    Chooser ch = {0};
    uint8_t *rows = rs_calloc(ctx, 3 * n + 1, 1); /* previous, current, filtered */
    PngZ *z = rows && chooser_init(ctx, &ch, n, r->bpp) == RS_OK
                  ? png_z_new(ctx, level, r->ctype == 3 || r->depth < 8, idat_put, o) : NULL;
    int rc = z ? RS_OK : RS_ERR, f = level == 0 ? 0 : quick_filter(r);
    uint8_t *prev = rows, *cur = rows ? rows + n : NULL, *filt = rows ? rows + 2 * n : NULL;
    for (int y = 0; rc == RS_OK && y < im->h; y++) {
        if (rs_tick(ctx, (uint64_t)im->w) != RS_OK) {
            rc = RS_STOP;
            break;
        }
        pack_row(r, st, rs_px(im, 0, y), cur);
        choose_row(&ch, f, cur, prev, filt);
        rc = png_z_put(z, filt, n + 1);
        uint8_t *t = prev;
        prev = cur;
        cur = t;
    }
    if (rc == RS_OK)
        rc = png_z_finish(z);
    png_z_free(z);
    chooser_free(ctx, &ch);
    rs_free(ctx, rows);
    return rc;
}

/* The quick encoding of im into o (effort 0): one plan, streamed. */
static int quick_encode(RsCtx *ctx, const RsImage *im, Stats *st, const int *rank, int level,
                        Out *o, PngOptInfo *info)
{
    Raw r;
    quick_plan(&r, im, st, rank);
    o->ctx = ctx;
    o->idat = rs_malloc(ctx, IDAT_MAX);
    int rc = o->idat ? put_header(o, &r) : RS_ERR;
    if (rc == RS_OK)
        rc = quick_rows(ctx, im, st, &r, level, o);
    if (rc == RS_OK && o->nidat)
        rc = png_put_chunk(out_put, o, "IDAT", o->idat, o->nidat);
    if (rc == RS_OK)
        rc = png_put_chunk(out_put, o, "IEND", NULL, 0);
    rs_free(ctx, o->idat);
    o->idat = NULL;
    if (rc == RS_OK && info) {
        *info = (PngOptInfo){r.ctype, r.depth, r.npal, r.ntrns > 0, level == 0 ? 0 : quick_filter(&r),
                             level, 0, PNG_ZSTRAT_LIBDEFLATE, 1, 0};
        info->bytes = o->f ? (size_t)ftell(o->f) : o->n;
    }
    return rc;
}

static int level_of(const PngOptOpts *o)
{
    int l = o && o->level_set ? o->level : PNG_LEVEL_DEFAULT;
    return l < 0 ? 0 : l > 9 ? 9 : l;
}

/* Lossless encoding of im; rank (or NULL) is a preferred palette order. */
static int encode_image(RsCtx *ctx, const RsImage *im, const PngOptOpts *opts, const int *rank,
                        Stats *st, uint8_t **out, size_t *n, PngOptInfo *info)
{
    int effort = effort_of(opts);
    if (effort == 0) {
        Out o = {0};
        int rc = quick_encode(ctx, im, st, rank, level_of(opts), &o, info);
        if (rc != RS_OK) {
            rs_free(ctx, o.mem);
            return rc;
        }
        *out = o.mem;
        *n = o.n;
        return RS_OK;
    }
    Search s;
    Raw raws[6];
    memset(&s, 0, sizeof s);
    memset(raws, 0, sizeof raws);
    s.ctx = ctx;
    s.raws = raws;
    s.nraws = plan_raws(ctx, raws, im, st, effort, rank);
    int rc = s.nraws < 0 ? (ctx->stopped ? RS_STOP : RS_ERR) : search_run(&s, effort, out, n, info);
    if (s.nraws < 0)
        s.nraws = 6;
    search_free(&s);
    return rc;
}

int png_opt_encode(RsCtx *ctx, const RsImage *im, const PngOptOpts *opts, uint8_t **out,
                   size_t *n, PngOptInfo *info)
{
    Stats *st = rs_malloc(ctx, sizeof *st);
    if (!st)
        return RS_ERR;
    int rc = stats_build(ctx, st, im);
    if (rc == RS_OK)
        rc = encode_image(ctx, im, opts, NULL, st, out, n, info);
    rs_free(ctx, st);
    return rc;
}

/* Write a finished buffer atomically; errors name the file. */
static int write_bytes(RsCtx *ctx, const char *path, const uint8_t *d, size_t n)
{
    char *tmp;
    FILE *f = rs_atomic_open(ctx, path, &tmp);
    if (!f)
        return RS_ERR;
    bool ok = fwrite(d, 1, n, f) == n;
    return rs_atomic_close(ctx, f, tmp, path, ok);
}

/* Prefix the current reason with "cannot write 'path': ". */
static int write_fail(RsCtx *ctx, const char *path, int rc)
{
    if (rc == RS_STOP || strncmp(ctx->err, "cannot ", 7) == 0)
        return rc;
    char reason[sizeof ctx->err];
    memcpy(reason, ctx->err, sizeof reason);
    rs_fail(ctx, "cannot write '%s': %s", path, reason);
    return rc;
}

/* The quick encoding straight into the file: only a few rows in memory. */
static int quick_save(RsCtx *ctx, const char *path, const RsImage *im, const PngOptOpts *opts,
                      PngOptInfo *info)
{
    Stats *st = rs_malloc(ctx, sizeof *st);
    if (!st)
        return write_fail(ctx, path, RS_ERR);
    int rc = stats_build(ctx, st, im);
    char *tmp = NULL;
    Out o = {0};
    if (rc == RS_OK && !(o.f = rs_atomic_open(ctx, path, &tmp))) {
        rs_free(ctx, st); /* the file policy's reason names the file already */
        return ctx->stopped ? RS_STOP : RS_ERR;
    }
    if (rc == RS_OK)
        rc = quick_encode(ctx, im, st, NULL, level_of(opts), &o, info);
    rs_free(ctx, st);
    if (o.f) {
        int rc2 = rs_atomic_close(ctx, o.f, tmp, path, rc == RS_OK);
        rc = rc == RS_OK ? rc2 : rc;
    }
    return rc == RS_OK ? rc : write_fail(ctx, path, rc);
}

int png_opt_save(RsCtx *ctx, const char *path, const RsImage *im, const PngOptOpts *opts,
                 PngOptInfo *info)
{
    if (effort_of(opts) == 0)
        return quick_save(ctx, path, im, opts, info);
    uint8_t *d;
    size_t n;
    int rc = png_opt_encode(ctx, im, opts, &d, &n, info);
    if (rc != RS_OK)
        return write_fail(ctx, path, rc);
    rc = write_bytes(ctx, path, d, n);
    rs_free(ctx, d);
    return rc;
}

/* {====== Palette images ======} */

/* Check an indexed image: palette size and every index. */
static int indexed_check(RsCtx *ctx, const RsIndexed *ix)
{
    if (ix->ncolors < 1 || ix->ncolors > 256)
        return rs_fail(ctx, "a palette of %d colours: the count must be 1..256", ix->ncolors);
    if (rs_image_check_size(ctx, ix->w, ix->h, 0, 0) != RS_OK)
        return RS_ERR;
    size_t n = (size_t)ix->w * (size_t)ix->h;
    for (size_t i = 0; i < n; i++)
        if (ix->px[i] >= ix->ncolors)
            return rs_fail(ctx, "pixel index %d is outside the %d-colour palette", ix->px[i],
                           ix->ncolors);
    return RS_OK;
}

/* Expand to RGBA (for the analysis) and rank colours by palette position. */
static RsImage *indexed_expand(RsCtx *ctx, const RsIndexed *ix)
{
    RsImage *im = rs_image_new(ctx, ix->w, ix->h, NULL);
    if (!im)
        return NULL;
    for (int y = 0; y < ix->h; y++) {
        const uint8_t *s = ix->px + (size_t)y * (size_t)ix->w;
        uint8_t *d = rs_px(im, 0, y);
        for (int x = 0; x < ix->w; x++)
            memcpy(d + 4 * x, ix->pal[s[x]], 4);
    }
    return im;
}

/* rank[i] for each stats colour: its first position in the given palette. */
static void indexed_rank(const RsIndexed *ix, Stats *st, int *rank)
{
    for (int i = 0; i < st->ncolors; i++)
        rank[i] = 256;
    for (int j = ix->ncolors - 1; j >= 0; j--) {
        int i = color_find(st, pack(ix->pal[j]), false);
        if (i >= 0)
            rank[i] = j;
    }
}

int png_opt_encode_indexed(RsCtx *ctx, const RsIndexed *ix, const PngOptOpts *opts,
                           uint8_t **out, size_t *n, PngOptInfo *info)
{
    if (indexed_check(ctx, ix) != RS_OK)
        return RS_ERR;
    RsImage *im = indexed_expand(ctx, ix);
    Stats *st = im ? rs_malloc(ctx, sizeof *st) : NULL;
    int rc = RS_ERR;
    if (st) {
        int rank[256];
        rc = stats_build(ctx, st, im);
        indexed_rank(ix, st, rank);
        if (rc == RS_OK)
            rc = encode_image(ctx, im, opts, rank, st, out, n, info);
    }
    rs_free(ctx, st);
    rs_image_free(ctx, im);
    return rc;
}

int png_opt_save_indexed(RsCtx *ctx, const char *path, const RsIndexed *ix,
                         const PngOptOpts *opts, PngOptInfo *info)
{
    uint8_t *d;
    size_t n;
    int rc = png_opt_encode_indexed(ctx, ix, opts, &d, &n, info);
    if (rc != RS_OK)
        return write_fail(ctx, path, rc);
    rc = write_bytes(ctx, path, d, n);
    rs_free(ctx, d);
    return rc;
}

/* Quantize to c colours and encode; *d owned by the caller on success. */
static int quantized(RsCtx *ctx, const RsImage *im, int c, PngQuantizeFn q, void *ud,
                     int effort, const PngOptOpts *opts, uint8_t **d, size_t *n,
                     PngOptInfo *info)
{
    RsIndexed *ix = q(ctx, ud, im, c);
    if (!ix)
        return ctx->stopped ? RS_STOP : RS_ERR;
    PngOptOpts o = opts ? *opts : (PngOptOpts){0};
    o.effort = effort;
    int rc = png_opt_encode_indexed(ctx, ix, &o, d, n, info);
    rs_indexed_free(ctx, ix);
    return rc;
}

int png_opt_save_colors(RsCtx *ctx, const char *path, const RsImage *im, int ncolors,
                        PngQuantizeFn q, void *q_ud, const PngOptOpts *opts, PngOptInfo *info)
{
    if (ncolors < 1 || ncolors > 256)
        return rs_fail(ctx, "cannot write '%s': a palette of %d colours: the count must be "
                            "1..256", path, ncolors);
    uint8_t *d;
    size_t n;
    int rc = quantized(ctx, im, ncolors, q, q_ud, effort_of(opts), opts, &d, &n, info);
    if (rc != RS_OK)
        return write_fail(ctx, path, rc);
    rc = write_bytes(ctx, path, d, n);
    rs_free(ctx, d);
    return rc;
}

/* The best fitting palette PNG so far. */
typedef struct Fit {
    uint8_t *d;       /* owned bytes, or NULL */
    size_t n;
    int colors;
    PngOptInfo info;
} Fit;

/* Try c colours at effort e; keep the result in f if it fits and is the
 * first fit or smaller. Returns RS_OK with *fits set, or an error. */
static int fit_try(RsCtx *ctx, const RsImage *im, int c, PngQuantizeFn q, void *ud, int e,
                   const PngOptOpts *opts,
                   size_t max, Fit *f, bool *fits, size_t *size)
{
    uint8_t *d;
    size_t n;
    PngOptInfo info;
    int rc = quantized(ctx, im, c, q, ud, e, opts, &d, &n, &info);
    if (rc != RS_OK)
        return rc;
    *fits = n <= max;
    *size = n;
    if (*fits && (!f->d || f->colors != c || n < f->n)) {
        rs_free(ctx, f->d);
        *f = (Fit){d, n, c, info};
    } else {
        rs_free(ctx, d);
    }
    return RS_OK;
}

/* Largest colour count in 2..256 whose PNG fits in max (binary search at
 * effort <= 1, then the winner re-encoded at full effort if smaller). */
static int fit_colors(RsCtx *ctx, const char *path, const RsImage *im, size_t max,
                      PngQuantizeFn q, void *ud, const PngOptOpts *opts, Fit *f)
{
    int effort = effort_of(opts), se = effort < 1 ? effort : 1, lo = 2, hi = 257;
    bool fits = false;
    size_t n;
    int rc = fit_try(ctx, im, 2, q, ud, se, opts, max, f, &fits, &n);
    if (rc == RS_OK && !fits)
        return rs_fail(ctx, "cannot fit '%s' in %zu bytes: 2 colours already take %zu bytes",
                       path, max, n);
    while (rc == RS_OK && hi - lo > 1) {
        int mid = hi == 257 ? 256 : (lo + hi) / 2;
        rc = fit_try(ctx, im, mid, q, ud, se, opts, max, f, &fits, &n);
        if (fits)
            lo = mid;
        else
            hi = mid;
    }
    if (rc == RS_OK && effort > se)
        rc = fit_try(ctx, im, lo, q, ud, effort, opts, max, f, &fits, &n);
    return rc;
}

int png_opt_save_max_bytes(RsCtx *ctx, const char *path, const RsImage *im, size_t max_bytes,
                           PngQuantizeFn q, void *q_ud, const PngOptOpts *opts,
                           int *ncolors_out, PngOptInfo *info)
{
    Fit f = {NULL, 0, 0, {0}};
    int rc = png_opt_encode(ctx, im, opts, &f.d, &f.n, &f.info);
    if (rc == RS_OK && f.n > max_bytes) {
        size_t lossless = f.n;
        rs_free(ctx, f.d);
        f.d = NULL;
        if (!q)
            rc = rs_fail(ctx, "cannot fit '%s' in %zu bytes: the lossless PNG takes %zu bytes",
                         path, max_bytes, lossless);
        else
            rc = fit_colors(ctx, path, im, max_bytes, q, q_ud, opts, &f);
    }
    if (rc != RS_OK) {
        rs_free(ctx, f.d);
        return write_fail(ctx, path, rc);
    }
    if (ncolors_out)
        *ncolors_out = f.colors;
    if (info)
        *info = f.info;
    rc = write_bytes(ctx, path, f.d, f.n);
    rs_free(ctx, f.d);
    return rc;
}
