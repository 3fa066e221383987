#ifndef GFX_WEB_H
#define GFX_WEB_H
/*
 * gfx_web: the playground's entry points into gfxlab, for the WebAssembly
 * build (web/). The page's worker (web/src/worker.js) calls them through
 * the module's exports.
 *
 * A run is the command line itself: gfx_web_main is gfxlab's main (the same
 * options, limits, implicit output file and diagnostics; not --report,
 * whose supervised run forks, nor --watch or --window), with
 * the script and its folder in the module's in-memory file system. The
 * picture functions decode the files a run wrote with the runtime's own
 * decoders, so the page shows exactly the pixels of the files the CLI
 * writes; gfx_web_write_png encodes a photo the browser decoded (a format
 * the runtime does not read) for load().
 *
 * Ownership: gfx_web_open returns a picture owned by the caller, freed with
 * gfx_web_close; the pixel pointers it hands out live until then.
 */
#include <stdint.h>

typedef struct WebPicture WebPicture;

/* Run gfxlab with a command line (argv[0] is the program name); returns
 * its exit status. Printed output is flushed before it returns. */
int gfx_web_main(int argc, char **argv);

/* Decode the PNG, GIF or JPEG file at path, every frame composited. NULL
 * only when out of memory; check gfx_web_error before using it. */
WebPicture *gfx_web_open(const char *path);

/* Why gfx_web_open failed ("cannot load 'x': ..."), or NULL if it did not. */
const char *gfx_web_error(const WebPicture *p);

/* The size, frame count and GIF loop count (-1: no loop block, 0: forever)
 * of a decoded file. */
int gfx_web_width(const WebPicture *p);
int gfx_web_height(const WebPicture *p);
int gfx_web_frames(const WebPicture *p);
int gfx_web_loop(const WebPicture *p);

/* Delay of frame k in 1/100 s (0 for a still or a frame out of range). */
int gfx_web_delay(const WebPicture *p, int k);

/* The straight-alpha RGBA of frame k, w*h*4 bytes with no row padding, or
 * NULL when k is out of range. */
const uint8_t *gfx_web_pixels(const WebPicture *p, int k);

/* Free a picture; NULL is allowed. */
void gfx_web_close(WebPicture *p);

/* A GIF decoded frame by frame: each frame's screen is read out before the
 * next one is decoded, so no frame is kept or copied inside the module (the
 * page keeps its own copy of every frame). The pixels are those of
 * gfx_web_open's frames, and its messages name the file as name.
 * gfx_web_gif_open takes ownership of data (n bytes from malloc), freed by
 * gfx_web_gif_close with the reader; name is copied. */
typedef struct WebGif WebGif;

/* Start reading; NULL only when out of memory (check gfx_web_gif_error). */
WebGif *gfx_web_gif_open(const char *name, uint8_t *data, int n);

/* Decode the next frame: 1 (its pixels and delay below), 0 after the last
 * one, -1 on failure (the reason from gfx_web_gif_error). */
int gfx_web_gif_next(WebGif *g);

/* Why opening or decoding failed, or NULL. */
const char *gfx_web_gif_error(const WebGif *g);

/* The screen size and the loop count (valid once a frame is decoded). */
int gfx_web_gif_width(const WebGif *g);
int gfx_web_gif_height(const WebGif *g);
int gfx_web_gif_loop(const WebGif *g);

/* The last decoded frame: w*h*4 bytes of straight-alpha RGBA, valid until
 * the next gfx_web_gif_next, and its delay in 1/100 s. */
const uint8_t *gfx_web_gif_pixels(const WebGif *g);
int gfx_web_gif_delay(const WebGif *g);

/* Free a reader and its data; NULL is allowed. */
void gfx_web_gif_close(WebGif *g);

/* Write w x h straight-alpha RGBA as a PNG at path. 0, or -1 with the
 * reason in err (cap bytes). */
int gfx_web_write_png(const char *path, uint8_t *rgba, int w, int h, char *err, int cap);

#endif
