/*
 * grain IN.png OUT.png [SIGMA4]: add deterministic film grain to an RGB(A)
 * PNG, so that an upscaled photo gets the pixel-level detail of a camera
 * photo (an upscale alone is smooth and compresses far better than a real
 * photo). Each channel gets an independent approximately Gaussian offset:
 * the sum of four uniform integers, centred, times SIGMA4/4 (default 4,
 * sigma about 2.3 levels); splitmix64 seeded with 1, so every run writes
 * the same pixels. Written RGB at zlib level 1 (the bench re-encodes it).
 */
#include <png.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

static uint64_t state = 1;
static uint64_t next(void)
{
    uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

int main(int argc, char **argv)
{
    if (argc < 3)
        return fprintf(stderr, "usage: grain IN.png OUT.png [SIGMA4]\n"), 2;
    int s4 = argc > 3 ? atoi(argv[3]) : 4;
    png_image in = {.version = PNG_IMAGE_VERSION};
    if (!png_image_begin_read_from_file(&in, argv[1]))
        return fprintf(stderr, "grain: %s: %s\n", argv[1], in.message), 1;
    in.format = PNG_FORMAT_RGB;
    size_t n = PNG_IMAGE_SIZE(in);
    uint8_t *px = malloc(n);
    if (!px || !png_image_finish_read(&in, NULL, px, 0, NULL))
        return fprintf(stderr, "grain: %s: %s\n", argv[1], in.message), 1;
    for (size_t i = 0; i < n; i++) {
        uint64_t r = next();
        int sum = (int)(r & 7) + (int)(r >> 3 & 7) + (int)(r >> 6 & 7) + (int)(r >> 9 & 7) - 14;
        int v = px[i] + (sum * s4 + (sum >= 0 ? 4 : -4)) / 8;
        px[i] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
    }
    FILE *f = fopen(argv[2], "wb");
    if (!f)
        return perror(argv[2]), 1;
    png_structp p = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(p);
    if (setjmp(png_jmpbuf(p)))
        return fprintf(stderr, "grain: cannot write %s\n", argv[2]), 1;
    png_init_io(p, f);
    png_set_compression_level(p, 1);
    png_set_IHDR(p, info, in.width, in.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(p, info);
    for (png_uint_32 y = 0; y < in.height; y++)
        png_write_row(p, px + (size_t)y * in.width * 3);
    png_write_end(p, NULL);
    png_destroy_write_struct(&p, &info);
    fclose(f);
    free(px);
    return 0;
}
