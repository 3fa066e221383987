/*
 * make_fixtures: writes the small image files the image tests load (run
 * once by hand; the files are committed). Each file is described in
 * README.md beside it, with the pixel values the tests expect.
 *
 *   cc -O2 -o /tmp/make_fixtures make_fixtures.c -lpng -lgif -ljpeg && \
 *     (cd tests/lang/image/data && /tmp/make_fixtures)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gif_lib.h>
#include <jpeglib.h>
#include <png.h>
#include <zlib.h>

/* Write a PNG: w x h, colour type, depth, rows packed as PNG stores them. */
static void png(const char *name, int w, int h, int ctype, int depth, int interlace,
                const unsigned char *rows, size_t rowbytes, const png_color *pal, int npal,
                const unsigned char *trans, int ntrans, const png_color_16 *key, double gamma)
{
    FILE *f = fopen(name, "wb");
    png_structp p = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(p);
    if (!f || setjmp(png_jmpbuf(p))) {
        fprintf(stderr, "cannot write %s\n", name);
        exit(1);
    }
    png_init_io(p, f);
    png_set_IHDR(p, info, (png_uint_32)w, (png_uint_32)h, depth, ctype,
                 interlace ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (pal)
        png_set_PLTE(p, info, pal, npal);
    if (trans || key)
        png_set_tRNS(p, info, trans, ntrans, key);
    if (gamma > 0)
        png_set_gAMA(p, info, gamma);
    png_write_info(p, info);
    png_bytep *rp = malloc(sizeof *rp * (size_t)h);
    for (int y = 0; y < h; y++)
        rp[y] = (png_bytep)rows + (size_t)y * rowbytes;
    png_write_image(p, rp);
    png_write_end(p, NULL);
    png_destroy_write_struct(&p, &info);
    free(rp);
    fclose(f);
}

static void pngs(void)
{
    static const unsigned char g1[] = {0xAA};                 /* 8x1: 1 0 1 0 1 0 1 0 */
    png("gray1.png", 8, 1, PNG_COLOR_TYPE_GRAY, 1, 0, g1, 1, NULL, 0, NULL, 0, NULL, 0);
    static const unsigned char g2[] = {0x1B};                 /* 4x1: 0 1 2 3 */
    png("gray2.png", 4, 1, PNG_COLOR_TYPE_GRAY, 2, 0, g2, 1, NULL, 0, NULL, 0, NULL, 0);
    static const unsigned char g4[] = {0x05, 0xAF};           /* 4x1: 0 5 10 15 */
    png("gray4.png", 4, 1, PNG_COLOR_TYPE_GRAY, 4, 0, g4, 2, NULL, 0, NULL, 0, NULL, 0);
    static const unsigned char g16[] = {0, 0, 0x80, 0};       /* 2x1: 0, 32768 */
    png("gray16.png", 2, 1, PNG_COLOR_TYPE_GRAY, 16, 0, g16, 4, NULL, 0, NULL, 0, NULL, 0);
    static const unsigned char ga[] = {100, 50, 200, 255};
    png("graya.png", 2, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8, 0, ga, 4, NULL, 0, NULL, 0, NULL, 0);
    static const unsigned char c16[] = {0xFF, 0xFF, 0x01, 0x01, 0x80, 0x80};
    png("rgb16.png", 1, 1, PNG_COLOR_TYPE_RGB, 16, 0, c16, 6, NULL, 0, NULL, 0, NULL, 0);
    static const unsigned char ca[] = {255, 0, 0, 128, 0, 255, 0, 0};
    png("rgba.png", 2, 1, PNG_COLOR_TYPE_RGBA, 8, 0, ca, 8, NULL, 0, NULL, 0, NULL, 0);
    static const png_color pal[] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    static const unsigned char ta[] = {255, 128, 0};
    static const unsigned char p8[] = {0, 1, 2};
    png("pal8.png", 3, 1, PNG_COLOR_TYPE_PALETTE, 8, 0, p8, 3, pal, 3, ta, 3, NULL, 0);
    static const unsigned char p2[] = {0x24};                 /* 3x1 at 2 bits: 0 2 1 */
    png("pal2.png", 3, 1, PNG_COLOR_TYPE_PALETTE, 2, 0, p2, 1, pal, 3, NULL, 0, NULL, 0);
    static const unsigned char gk[] = {50, 60};
    png_color_16 key = {0};
    key.gray = 50;
    png("graykey.png", 2, 1, PNG_COLOR_TYPE_GRAY, 8, 0, gk, 2, NULL, 0, NULL, 1, &key, 0);
    unsigned char grad[8 * 8 * 3];                            /* pixel (x, y) = (32x, 32y, 99) */
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            grad[(y * 8 + x) * 3] = (unsigned char)(32 * x);
            grad[(y * 8 + x) * 3 + 1] = (unsigned char)(32 * y);
            grad[(y * 8 + x) * 3 + 2] = 99;
        }
    png("interlaced.png", 8, 8, PNG_COLOR_TYPE_RGB, 8, 1, grad, 24, NULL, 0, NULL, 0, NULL, 0);
    static const unsigned char gm[] = {128};
    png("gamma.png", 1, 1, PNG_COLOR_TYPE_GRAY, 8, 0, gm, 1, NULL, 0, NULL, 0, NULL, 1.0);
    static const unsigned char bp[] = {0, 7};                 /* index 7 of a 3-entry palette */
    png("badindex.png", 2, 1, PNG_COLOR_TYPE_PALETTE, 8, 0, bp, 2, pal, 3, NULL, 0, NULL, 0);
}

/* Two frames on a 3x2 screen: all red, then a blue pixel at (1, 0) with the
 * rest transparent (so the red shows through). */
static void gif(void)
{
    int err;
    GifFileType *g = EGifOpenFileName("anim.gif", false, &err);
    GifColorType cols[4] = {{255, 0, 0}, {0, 0, 255}, {0, 0, 0}, {255, 255, 255}};
    ColorMapObject *cm = GifMakeMapObject(4, cols);
    EGifSetGifVersion(g, true);
    EGifPutScreenDesc(g, 3, 2, 2, 0, cm);
    unsigned char loop[] = {1, 0, 0};
    EGifPutExtensionLeader(g, APPLICATION_EXT_FUNC_CODE);
    EGifPutExtensionBlock(g, 11, "NETSCAPE2.0");
    EGifPutExtensionBlock(g, 3, loop);
    EGifPutExtensionTrailer(g);
    unsigned char gce1[] = {0x04, 10, 0, 0};                  /* disposal 1, 10 cs */
    EGifPutExtension(g, GRAPHICS_EXT_FUNC_CODE, 4, gce1);
    EGifPutImageDesc(g, 0, 0, 3, 2, false, NULL);
    GifPixelType red[3] = {0, 0, 0};
    EGifPutLine(g, red, 3);
    EGifPutLine(g, red, 3);
    unsigned char gce2[] = {0x05, 20, 0, 2};                  /* transparent index 2, 20 cs */
    EGifPutExtension(g, GRAPHICS_EXT_FUNC_CODE, 4, gce2);
    EGifPutImageDesc(g, 0, 0, 3, 2, false, NULL);
    GifPixelType l0[3] = {2, 1, 2}, l1[3] = {2, 2, 2};
    EGifPutLine(g, l0, 3);
    EGifPutLine(g, l1, 3);
    EGifCloseFile(g, &err);
    GifFreeMapObject(cm);
}

static void jpeg(const char *name, int comps, J_COLOR_SPACE cs, const unsigned char *px)
{
    struct jpeg_compress_struct c;
    struct jpeg_error_mgr e;
    c.err = jpeg_std_error(&e);
    jpeg_create_compress(&c);
    FILE *f = fopen(name, "wb");
    jpeg_stdio_dest(&c, f);
    c.image_width = 8;
    c.image_height = 8;
    c.input_components = comps;
    c.in_color_space = cs;
    jpeg_set_defaults(&c);
    jpeg_set_quality(&c, 100, TRUE);
    jpeg_start_compress(&c, TRUE);
    while (c.next_scanline < 8) {
        JSAMPROW row = (JSAMPROW)px + (size_t)c.next_scanline * 8 * (size_t)comps;
        jpeg_write_scanlines(&c, &row, 1);
    }
    jpeg_finish_compress(&c);
    jpeg_destroy_compress(&c);
    fclose(f);
}

static void jpegs(void)
{
    unsigned char rgb[8 * 8 * 3], gray[64];
    for (int i = 0; i < 64; i++) {
        rgb[3 * i] = 200, rgb[3 * i + 1] = 100, rgb[3 * i + 2] = 50;
        gray[i] = 77;
    }
    jpeg("photo.jpg", 3, JCS_RGB, rgb);
    jpeg("gray.jpg", 1, JCS_GRAYSCALE, gray);
}

/* Broken files made from good ones. */
static void copy_part(const char *from, const char *to, long n, long flip)
{
    FILE *f = fopen(from, "rb");
    unsigned char buf[4096];
    size_t len = fread(buf, 1, sizeof buf, f);
    fclose(f);
    if (n >= 0 && (size_t)n < len)
        len = (size_t)n;
    if (flip >= 0)
        buf[flip] ^= 0x55;
    f = fopen(to, "wb");
    fwrite(buf, 1, len, f);
    fclose(f);
}

/* A PNG signature and an IHDR claiming 70000 x 70000 RGBA, nothing more. */
static void huge(void)
{
    unsigned char ihdr[17] = {'I', 'H', 'D', 'R', 0, 1, 0x11, 0x70, 0, 1, 0x11, 0x70, 8, 6, 0, 0, 0};
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    unsigned long crc = crc32(0, ihdr, 17);
    unsigned char len[4] = {0, 0, 0, 13}, c[4] = {(unsigned char)(crc >> 24), (unsigned char)(crc >> 16),
                                                  (unsigned char)(crc >> 8), (unsigned char)crc};
    FILE *f = fopen("huge.png", "wb");
    fwrite(sig, 1, 8, f);
    fwrite(len, 1, 4, f);
    fwrite(ihdr, 1, 17, f);
    fwrite(c, 1, 4, f);
    fclose(f);
}

int main(void)
{
    pngs();
    gif();
    jpegs();
    copy_part("interlaced.png", "truncated.png", 60, -1);
    copy_part("interlaced.png", "corrupt.png", -1, 45);
    copy_part("anim.gif", "truncated.gif", 40, -1);
    copy_part("photo.jpg", "truncated.jpg", 300, -1);
    FILE *f = fopen("notimage.png", "wb");
    fputs("this is not an image\n", f);
    fclose(f);
    f = fopen("empty.png", "wb");
    fclose(f);
    huge();
    return 0;
}
