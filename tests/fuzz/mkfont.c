/*
 * mkfont: writes tests/fuzz/seeds/font/tiny.ttf, a TrueType font of a few
 * hundred bytes for the font fuzz target (a real font is hundreds of KB,
 * which makes every execution slow and most mutations land in glyphs that
 * are never drawn). Run by hand after a change; the output is committed:
 *
 *   cc -O2 -o /tmp/mkfont tests/fuzz/mkfont.c && /tmp/mkfont tests/fuzz/seeds/font/tiny.ttf
 *
 * Tables: head, hhea, maxp, cmap (format 4: 'A' 'B' 'C' 'H' 'g'), loca,
 * glyf (an empty .notdef, a square, a triangle with a quadratic control
 * point, a composite of both), hmtx, kern (one pair) and name (family
 * "Tiny"). Units per em 1000.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct Buf {
    uint8_t d[4096];
    size_t n;
} Buf;

static void u8(Buf *b, unsigned v) { b->d[b->n++] = (uint8_t)v; }
static void u16(Buf *b, unsigned v) { u8(b, (v >> 8) & 0xFF); u8(b, v & 0xFF); }
static void u32(Buf *b, uint32_t v) { u16(b, v >> 16); u16(b, v & 0xFFFF); }
static void pad4(Buf *b) { while (b->n % 4) u8(b, 0); }

enum { NGLYPHS = 4, UPEM = 1000 };

static void head(Buf *b)
{
    u32(b, 0x00010000);         /* version */
    u32(b, 0x00010000);         /* fontRevision */
    u32(b, 0);                  /* checkSumAdjustment (FreeType does not check it) */
    u32(b, 0x5F0F3CF5);         /* magic */
    u16(b, 0x000B);             /* flags */
    u16(b, UPEM);
    for (int i = 0; i < 4; i++) /* created, modified */
        u32(b, 0);
    u16(b, 0); u16(b, (unsigned)-200 & 0xFFFF); u16(b, 900); u16(b, 800); /* bbox */
    u16(b, 0);                  /* macStyle */
    u16(b, 8);                  /* lowestRecPPEM */
    u16(b, 2);                  /* fontDirectionHint */
    u16(b, 0);                  /* indexToLocFormat: short offsets */
    u16(b, 0);                  /* glyphDataFormat */
}

static void hhea(Buf *b)
{
    u32(b, 0x00010000);
    u16(b, 800);                       /* ascender */
    u16(b, (unsigned)-200 & 0xFFFF);   /* descender */
    u16(b, 90);                        /* lineGap */
    u16(b, 1000);                      /* advanceWidthMax */
    u16(b, 0); u16(b, 0); u16(b, 900); /* minLSB, minRSB, xMaxExtent */
    u16(b, 1); u16(b, 0); u16(b, 0);   /* caret slope rise, run, offset */
    for (int i = 0; i < 4; i++)
        u16(b, 0);
    u16(b, 0);                         /* metricDataFormat */
    u16(b, NGLYPHS);                   /* numberOfHMetrics */
}

static void maxp(Buf *b)
{
    u32(b, 0x00010000);
    u16(b, NGLYPHS);
    u16(b, 8); u16(b, 2);   /* max points, contours */
    u16(b, 8); u16(b, 2);   /* max composite points, contours */
    u16(b, 2);              /* maxZones */
    for (int i = 0; i < 6; i++)
        u16(b, 0);          /* twilight, storage, fdefs, idefs, stack, instructions */
    u16(b, 2); u16(b, 1);   /* max component elements, depth */
}

/* Segments: 'A'-'C' -> 1..3, 'H' -> 1, 'g' -> 2, and the final 0xFFFF. */
static void cmap(Buf *b)
{
    static const unsigned start[] = {'A', 'H', 'g', 0xFFFF}, end[] = {'C', 'H', 'g', 0xFFFF};
    static const int delta[] = {1 - 'A', 1 - 'H', 2 - 'g', 1};
    const unsigned seg = 4;
    u16(b, 0);             /* version */
    u16(b, 1);             /* one encoding table */
    u16(b, 3); u16(b, 1);  /* Windows, Unicode BMP */
    u32(b, 12);
    u16(b, 4);             /* format 4 */
    u16(b, 16 + seg * 8);  /* length */
    u16(b, 0);             /* language */
    u16(b, seg * 2);
    u16(b, 8); u16(b, 2); u16(b, 0); /* searchRange, entrySelector, rangeShift */
    for (unsigned i = 0; i < seg; i++)
        u16(b, end[i]);
    u16(b, 0);
    for (unsigned i = 0; i < seg; i++)
        u16(b, start[i]);
    for (unsigned i = 0; i < seg; i++)
        u16(b, (unsigned)delta[i] & 0xFFFF);
    for (unsigned i = 0; i < seg; i++)
        u16(b, 0);
}

/* A simple glyph: one contour of n points (x, y absolute; on-curve flags). */
static void simple(Buf *b, int n, const int *x, const int *y, const int *on)
{
    int x0 = x[0], y0 = y[0], x1 = x[0], y1 = y[0];
    for (int i = 1; i < n; i++) {
        x0 = x[i] < x0 ? x[i] : x0;
        y0 = y[i] < y0 ? y[i] : y0;
        x1 = x[i] > x1 ? x[i] : x1;
        y1 = y[i] > y1 ? y[i] : y1;
    }
    u16(b, 1);
    u16(b, (unsigned)x0 & 0xFFFF); u16(b, (unsigned)y0 & 0xFFFF);
    u16(b, (unsigned)x1 & 0xFFFF); u16(b, (unsigned)y1 & 0xFFFF);
    u16(b, (unsigned)n - 1); /* endPtsOfContours */
    u16(b, 0);               /* no instructions */
    for (int i = 0; i < n; i++)
        u8(b, on[i] ? 1 : 0); /* coordinates as 16-bit deltas */
    for (int i = 0; i < n; i++)
        u16(b, (unsigned)(x[i] - (i ? x[i - 1] : 0)) & 0xFFFF);
    for (int i = 0; i < n; i++)
        u16(b, (unsigned)(y[i] - (i ? y[i - 1] : 0)) & 0xFFFF);
}

static void glyf(Buf *b, unsigned loca[NGLYPHS + 1])
{
    loca[0] = loca[1] = 0; /* .notdef: empty */
    static const int sx[4] = {100, 100, 700, 700}, sy[4] = {0, 700, 700, 0}, son[4] = {1, 1, 1, 1};
    simple(b, 4, sx, sy, son);
    pad4(b);
    loca[2] = (unsigned)b->n;
    static const int tx[4] = {50, 450, 850, 450}, ty[4] = {-200, 800, -200, 100},
                     ton[4] = {1, 1, 1, 0};
    simple(b, 4, tx, ty, ton);
    pad4(b);
    loca[3] = (unsigned)b->n;
    u16(b, 0xFFFF);                      /* composite */
    u16(b, 0); u16(b, (unsigned)-200 & 0xFFFF); u16(b, 900); u16(b, 800);
    u16(b, 0x0001 | 0x0002 | 0x0020);    /* word args, xy values, more */
    u16(b, 1); u16(b, 0); u16(b, 0);
    u16(b, 0x0001 | 0x0002);
    u16(b, 2); u16(b, 50); u16(b, 0);
    pad4(b);
    loca[4] = (unsigned)b->n;
}

static void hmtx(Buf *b)
{
    static const unsigned adv[NGLYPHS] = {500, 800, 900, 1000};
    for (int i = 0; i < NGLYPHS; i++) {
        u16(b, adv[i]);
        u16(b, i ? 50 : 0);
    }
}

static void kern(Buf *b)
{
    u16(b, 0); u16(b, 1);        /* version 0, one subtable */
    u16(b, 0); u16(b, 6 + 8 + 6); u16(b, 1); /* subtable version, length, coverage */
    u16(b, 1); u16(b, 6); u16(b, 0); u16(b, 0); /* one pair, search fields */
    u16(b, 1); u16(b, 2); u16(b, (unsigned)-120 & 0xFFFF); /* glyph 1, glyph 2: -120 */
}

static void name(Buf *b)
{
    static const char fam[] = "Tiny", sty[] = "Regular";
    u16(b, 0); u16(b, 2); u16(b, 6 + 2 * 12);
    u16(b, 1); u16(b, 0); u16(b, 0); u16(b, 1); u16(b, 4); u16(b, 0);   /* Mac Roman family */
    u16(b, 1); u16(b, 0); u16(b, 0); u16(b, 2); u16(b, 7); u16(b, 4);   /* style */
    for (const char *p = fam; *p; p++)
        u8(b, (unsigned char)*p);
    for (const char *p = sty; *p; p++)
        u8(b, (unsigned char)*p);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: mkfont OUT.ttf\n");
        return 64;
    }
    static Buf t[9];
    static const char *const tags[9] = {"cmap", "glyf", "head", "hhea", "hmtx",
                                        "kern", "loca", "maxp", "name"}; /* sorted */
    unsigned loca[NGLYPHS + 1];
    cmap(&t[0]);
    glyf(&t[1], loca);
    head(&t[2]);
    hhea(&t[3]);
    hmtx(&t[4]);
    kern(&t[5]);
    for (int i = 0; i <= NGLYPHS; i++)
        u16(&t[6], loca[i] / 2);
    maxp(&t[7]);
    name(&t[8]);
    static Buf out;
    u32(&out, 0x00010000);
    u16(&out, 9); u16(&out, 128); u16(&out, 3); u16(&out, 9 * 16 - 128);
    size_t off = 12 + 9 * 16;
    for (int i = 0; i < 9; i++) {
        uint32_t sum = 0;
        Buf p = t[i];
        pad4(&p);
        for (size_t k = 0; k < p.n; k += 4)
            sum += (uint32_t)p.d[k] << 24 | (uint32_t)p.d[k + 1] << 16 |
                   (uint32_t)p.d[k + 2] << 8 | p.d[k + 3];
        out.d[out.n++] = (uint8_t)tags[i][0];
        out.d[out.n++] = (uint8_t)tags[i][1];
        out.d[out.n++] = (uint8_t)tags[i][2];
        out.d[out.n++] = (uint8_t)tags[i][3];
        u32(&out, sum);
        u32(&out, (uint32_t)off);
        u32(&out, (uint32_t)t[i].n);
        off += (t[i].n + 3) & ~(size_t)3;
    }
    for (int i = 0; i < 9; i++) {
        memcpy(out.d + out.n, t[i].d, t[i].n);
        out.n += t[i].n;
        pad4(&out);
    }
    FILE *f = fopen(argv[1], "wb");
    if (!f || fwrite(out.d, 1, out.n, f) != out.n || fclose(f) != 0) {
        fprintf(stderr, "mkfont: cannot write %s\n", argv[1]);
        return 1;
    }
    return 0;
}
