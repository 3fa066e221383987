/* gfx_web: the playground's entry points into gfxlab (see gfx_web.h). */
#include "gfx_web.h"

#include "cli.h"
#include "codec/load.h"
#include "codec/png_io.h"
#include "core/rs.h"

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#ifdef __EMSCRIPTEN__
#include <emscripten.h>
#define WEB_EXPORT EMSCRIPTEN_KEEPALIVE
#else
#define WEB_EXPORT
#endif

/* The decoded frames of one file, with the context that owns them. */
struct WebPicture {
    RsCtx ctx;
    ImgAnim *anim;   /* NULL when decoding failed (the reason in ctx.err) */
};

WEB_EXPORT int gfx_web_main(int argc, char **argv)
{
    /* the usual umask of a shell: emscripten's starts at 0777, which would
     * leave every file the run writes unreadable in the in-memory file
     * system */
    umask(022);
    int rc = gfx_main(argc, argv);
    fflush(stdout);
    fflush(stderr);
    return rc;
}

WEB_EXPORT WebPicture *gfx_web_open(const char *path)
{
    WebPicture *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    rs_ctx_init(&p->ctx);
    p->anim = img_load_anim_file(&p->ctx, path, NULL);
    return p;
}

WEB_EXPORT const char *gfx_web_error(const WebPicture *p)
{
    return p->anim ? NULL : p->ctx.err;
}

WEB_EXPORT int gfx_web_width(const WebPicture *p) { return p->anim->w; }
WEB_EXPORT int gfx_web_height(const WebPicture *p) { return p->anim->h; }
WEB_EXPORT int gfx_web_frames(const WebPicture *p) { return p->anim->nframes; }
WEB_EXPORT int gfx_web_loop(const WebPicture *p) { return p->anim->loop; }

WEB_EXPORT int gfx_web_delay(const WebPicture *p, int k)
{
    return k >= 0 && k < p->anim->nframes ? p->anim->delays[k] : 0;
}

WEB_EXPORT const uint8_t *gfx_web_pixels(const WebPicture *p, int k)
{
    if (k < 0 || k >= p->anim->nframes)
        return NULL;
    const RsImage *im = p->anim->frames[k];
    /* the decoders make tightly packed images; a view would need a copy */
    return im->stride == (size_t)im->w * 4 ? im->px : NULL;
}

WEB_EXPORT void gfx_web_close(WebPicture *p)
{
    if (!p)
        return;
    img_anim_free(&p->ctx, p->anim);
    free(p);
}

/* A GIF read frame by frame, with the context and the file's bytes. */
struct WebGif {
    RsCtx ctx;
    char *name;            /* the file's name, for messages */
    uint8_t *data;
    ImgGifReader *r;       /* NULL when opening failed */
    const RsImage *screen; /* the last decoded frame, owned by r */
    int delay;             /* its delay */
    bool failed;           /* an error is in ctx.err */
};

WEB_EXPORT WebGif *gfx_web_gif_open(const char *name, uint8_t *data, int n)
{
    WebGif *g = calloc(1, sizeof *g);
    char *nm = strdup(name);
    if (!g || !nm) {
        free(g);
        free(nm);
        free(data);
        return NULL;
    }
    rs_ctx_init(&g->ctx);
    g->name = nm;
    g->data = data;
    g->r = img_gif_open(&g->ctx, data, n > 0 ? (size_t)n : 0, nm, NULL);
    g->failed = !g->r;
    return g;
}

WEB_EXPORT int gfx_web_gif_next(WebGif *g)
{
    if (g->failed)
        return -1;
    int rc = img_gif_next(&g->ctx, g->r, &g->screen, &g->delay);
    if (rc == 1 && g->screen->stride != (size_t)g->screen->w * 4) /* not from this reader */
        rc = rs_fail(&g->ctx, "the GIF reader's screen is not packed");
    if (rc < 0)
        g->failed = true;
    return rc == 1 ? 1 : rc == 0 ? 0 : -1;
}

WEB_EXPORT const char *gfx_web_gif_error(const WebGif *g)
{
    return g->failed ? g->ctx.err : NULL;
}

WEB_EXPORT int gfx_web_gif_width(const WebGif *g) { return g->screen ? g->screen->w : 0; }
WEB_EXPORT int gfx_web_gif_height(const WebGif *g) { return g->screen ? g->screen->h : 0; }
WEB_EXPORT const uint8_t *gfx_web_gif_pixels(const WebGif *g) { return g->screen->px; }
WEB_EXPORT int gfx_web_gif_delay(const WebGif *g) { return g->delay; }

WEB_EXPORT int gfx_web_gif_loop(const WebGif *g)
{
    int w, h, loop = -1;
    if (g->r)
        img_gif_info(g->r, &w, &h, &loop);
    return loop;
}

WEB_EXPORT void gfx_web_gif_close(WebGif *g)
{
    if (!g)
        return;
    img_gif_close(&g->ctx, g->r);
    free(g->data);
    free(g->name);
    free(g);
}

WEB_EXPORT int gfx_web_write_png(const char *path, uint8_t *rgba, int w, int h, char *err,
                                 int cap)
{
    RsCtx ctx;
    rs_ctx_init(&ctx);
    RsImage im = {w, h, (size_t)w * 4, rgba, false};
    if (rs_image_check_size(&ctx, w, h, 0, 0) != RS_OK ||
        png_save(&ctx, path, &im, NULL) != RS_OK) {
        snprintf(err, (size_t)cap, "%s", ctx.err);
        return -1;
    }
    return 0;
}
