/* window: the picture in an SDL2 window, run by a thread of its own (see
 * window.h). Without SDL2 in the build, win_open says so. */
#include "window.h"

#include <stdio.h>

#ifndef GFX_HAVE_SDL2

bool win_supported(void)
{
    return false;
}

GfxWindow *win_open(const char *name, const char *save_dir, char *err, size_t cap)
{
    (void)name;
    (void)save_dir;
    snprintf(err, cap, "this gfxlab was built without SDL2, so it has no window "
             "(install libsdl2-dev and build again)");
    return NULL;
}

void win_show(GfxWindow *w, RsImage **frames, const int *delays, int n)
{
    (void)w;
    (void)delays;
    RsCtx ctx;
    rs_ctx_init(&ctx);
    for (int i = 0; i < n; i++)
        rs_image_free(&ctx, frames[i]);
}

bool win_is_open(GfxWindow *w)
{
    (void)w;
    return false;
}

bool win_sdl_version(int version[3])
{
    (void)version;
    return false;
}

void win_wait(GfxWindow *w)
{
    (void)w;
}

void win_free(GfxWindow *w)
{
    (void)w;
}

#else

#include "codec/png_io.h"
#include "preview.h"

#include <SDL.h>
#include <dlfcn.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* {====== SDL2, loaded when a window is first asked for ======}
 * Linked in, SDL2 and the 40-odd libraries it needs (X11, Wayland, sound)
 * were loaded by every run of gfxlab, also the many short sandboxed runs of
 * a grading, which then spent about 8 ms of CPU each on them. So it is
 * opened with dlopen by win_open (and by --version, which names the loaded
 * SDL2's version), and each function used here is called through this
 * table (the macros below keep the SDL names at the calls). */
#define SDL_FUNCS(X)                                                                         \
    X(CreateRenderer) X(CreateTexture) X(CreateWindow) X(DestroyRenderer) X(DestroyTexture)  \
    X(DestroyWindow) X(GetCurrentVideoDriver) X(GetDisplayUsableBounds) X(GetError)          \
    X(GetTicks64) X(GetWindowDisplayIndex) X(Init) X(PollEvent) X(PushEvent) X(Quit)         \
    X(RegisterEvents) X(RenderClear) X(RenderCopy) X(RenderPresent) X(RenderSetIntegerScale) \
    X(RenderSetLogicalSize) X(SetHint) X(SetRenderDrawColor) X(SetTextureBlendMode)          \
    X(SetWindowPosition) X(SetWindowSize) X(SetWindowTitle) X(ShowWindow) X(UpdateTexture)   \
    X(WaitEventTimeout) X(GetVersion)

static struct {
#define SDL_FIELD(f) __typeof__(&SDL_##f) f;
    SDL_FUNCS(SDL_FIELD)
#undef SDL_FIELD
} sdl;

/* Open SDL2 once (win_open is called by the main thread only). */
static bool sdl_load(char *err, size_t cap)
{
    static bool loaded;
    if (loaded)
        return true;
    void *h = dlopen(GFX_SDL2_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        snprintf(err, cap, "cannot open a window: %s", dlerror());
        return false;
    }
#define SDL_BIND(f)                                                                        \
    if (!(*(void **)&sdl.f = dlsym(h, "SDL_" #f))) {                                       \
        snprintf(err, cap, "cannot open a window: %s has no SDL_%s", GFX_SDL2_SONAME, #f); \
        dlclose(h);                                                                        \
        return false;                                                                      \
    }
    SDL_FUNCS(SDL_BIND)
#undef SDL_BIND
    loaded = true;
    return true;
}

#define SDL_CreateRenderer sdl.CreateRenderer
#define SDL_CreateTexture sdl.CreateTexture
#define SDL_CreateWindow sdl.CreateWindow
#define SDL_DestroyRenderer sdl.DestroyRenderer
#define SDL_DestroyTexture sdl.DestroyTexture
#define SDL_DestroyWindow sdl.DestroyWindow
#define SDL_GetCurrentVideoDriver sdl.GetCurrentVideoDriver
#define SDL_GetDisplayUsableBounds sdl.GetDisplayUsableBounds
#define SDL_GetError sdl.GetError
#define SDL_GetTicks64 sdl.GetTicks64
#define SDL_GetWindowDisplayIndex sdl.GetWindowDisplayIndex
#define SDL_Init sdl.Init
#define SDL_PollEvent sdl.PollEvent
#define SDL_PushEvent sdl.PushEvent
#define SDL_Quit sdl.Quit
#define SDL_RegisterEvents sdl.RegisterEvents
#define SDL_RenderClear sdl.RenderClear
#define SDL_RenderCopy sdl.RenderCopy
#define SDL_RenderPresent sdl.RenderPresent
#define SDL_RenderSetIntegerScale sdl.RenderSetIntegerScale
#define SDL_RenderSetLogicalSize sdl.RenderSetLogicalSize
#define SDL_SetHint sdl.SetHint
#define SDL_SetRenderDrawColor sdl.SetRenderDrawColor
#define SDL_SetTextureBlendMode sdl.SetTextureBlendMode
#define SDL_SetWindowPosition sdl.SetWindowPosition
#define SDL_SetWindowSize sdl.SetWindowSize
#define SDL_SetWindowTitle sdl.SetWindowTitle
#define SDL_ShowWindow sdl.ShowWindow
#define SDL_UpdateTexture sdl.UpdateTexture
#define SDL_WaitEventTimeout sdl.WaitEventTimeout
#define SDL_GetVersion sdl.GetVersion

/* Frames handed over by win_show, waiting for the window's thread. */
typedef struct Mailbox {
    RsImage **frames;
    int *delays;
    int n;
    bool full;
} Mailbox;

struct GfxWindow {
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t changed;    /* ready, closed */
    bool ready;                /* the thread has tried to start SDL */
    bool open;                 /* SDL is up and the user has not closed the window */
    bool quit;                 /* win_free asks the thread to end */
    char err[256];             /* why it could not open */
    Uint32 wake;               /* the event that says "mail" or "quit" */
    Mailbox mail;
    char name[128];
    char save_dir[4096];
    /* the thread's own (no lock needed) */
    RsCtx ctx;
    SDL_Window *win;
    SDL_Renderer *ren;
    SDL_Texture *tex;
    Mailbox cur;               /* what is shown */
    int k;                     /* frame shown */
    int scale;
    bool paused;
    Uint64 next_at;            /* when the next frame is due (ms) */
    int mouse_x, mouse_y;      /* canvas coordinates, or -1 when outside */
    char note[300];            /* "saved ..." */
    int tex_w, tex_h;
};

bool win_supported(void)
{
    return true;
}

static void mail_free(GfxWindow *w, Mailbox *m)
{
    for (int i = 0; i < m->n; i++)
        rs_image_free(&w->ctx, m->frames[i]);
    free(m->frames);
    free(m->delays);
    memset(m, 0, sizeof *m);
}

/* {====== The window's thread ======} */

static void set_title(GfxWindow *w)
{
    char t[600];
    int n = snprintf(t, sizeof t, "gfxlab: %s", w->name);
    if (w->cur.n) {
        const RsImage *im = w->cur.frames[w->k];
        n += snprintf(t + n, sizeof t - (size_t)n, " - %dx%d at %dx", im->w, im->h, w->scale);
        if (w->cur.n > 1)
            n += snprintf(t + n, sizeof t - (size_t)n, " - frame %d/%d%s", w->k + 1, w->cur.n,
                          w->paused ? " (paused)" : "");
    }
    if (w->mouse_x >= 0)
        n += snprintf(t + n, sizeof t - (size_t)n, " - (%d, %d)", w->mouse_x, w->mouse_y);
    if (w->note[0])
        snprintf(t + n, sizeof t - (size_t)n, " - %s", w->note);
    SDL_SetWindowTitle(w->win, t);
}

/* The largest whole factor (1..8) at which w x h fits 90% of the screen. */
static int best_scale(GfxWindow *w, int iw, int ih)
{
    SDL_Rect r;
    int k = 1;
    if (SDL_GetDisplayUsableBounds(SDL_GetWindowDisplayIndex(w->win), &r) != 0)
        r.w = 1024, r.h = 768;
    while (k < 8 && (k + 1) * iw <= r.w * 9 / 10 && (k + 1) * ih <= r.h * 9 / 10)
        k++;
    return k;
}

static void draw(GfxWindow *w)
{
    SDL_SetRenderDrawColor(w->ren, 0, 0, 0, 255);
    SDL_RenderClear(w->ren);
    if (w->cur.n && w->tex) {
        const RsImage *im = w->cur.frames[w->k];
        SDL_UpdateTexture(w->tex, NULL, im->px, (int)im->stride);
        SDL_RenderCopy(w->ren, w->tex, NULL, NULL);
    }
    SDL_RenderPresent(w->ren);
}

/* Size the window for pictures of a new size. */
static void fit_window(GfxWindow *w, int iw, int ih)
{
    if (w->tex && iw == w->tex_w && ih == w->tex_h)
        return;
    if (w->tex)
        SDL_DestroyTexture(w->tex);
    w->tex = SDL_CreateTexture(w->ren, SDL_PIXELFORMAT_RGBA32, SDL_TEXTUREACCESS_STREAMING, iw, ih);
    SDL_SetTextureBlendMode(w->tex, SDL_BLENDMODE_BLEND);
    w->tex_w = iw, w->tex_h = ih;
    w->scale = best_scale(w, iw, ih);
    SDL_RenderSetLogicalSize(w->ren, iw, ih);
    SDL_RenderSetIntegerScale(w->ren, SDL_TRUE);
    SDL_SetWindowSize(w->win, iw * w->scale, ih * w->scale);
    SDL_SetWindowPosition(w->win, SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED);
    SDL_ShowWindow(w->win);
}

/* Take what win_show left in the mailbox; false when win_free asks the
 * window to close. */
static bool take_mail(GfxWindow *w)
{
    pthread_mutex_lock(&w->lock);
    bool quit = w->quit;
    if (w->mail.full) {
        mail_free(w, &w->cur);
        w->cur = w->mail;
        memset(&w->mail, 0, sizeof w->mail);
        w->k = 0;
        w->next_at = SDL_GetTicks64() + (Uint64)pv_delay_ms(w->cur.delays[0]);
    }
    pthread_mutex_unlock(&w->lock);
    if (w->cur.n) {
        fit_window(w, w->cur.frames[0]->w, w->cur.frames[0]->h);
        w->note[0] = 0;
        set_title(w);
        draw(w);
    }
    return !quit;
}

/* s: the picture shown, as NAME-window-N.png. */
static void save_shown(GfxWindow *w)
{
    if (!w->cur.n)
        return;
    char path[4400];
    for (int i = 1; i < 100000; i++) {
        snprintf(path, sizeof path, "%s%s%s-window-%d.png", w->save_dir,
                 w->save_dir[0] ? "/" : "", w->name, i);
        if (access(path, F_OK) != 0)
            break;
    }
    if (png_save(&w->ctx, path, w->cur.frames[w->k], NULL) == RS_OK)
        snprintf(w->note, sizeof w->note, "saved %.280s", path);
    else
        snprintf(w->note, sizeof w->note, "%s", w->ctx.err);
    set_title(w);
}

static void step(GfxWindow *w, int by)
{
    if (w->cur.n > 1) {
        w->k = (w->k + by + w->cur.n) % w->cur.n;
        w->next_at = SDL_GetTicks64() + (Uint64)pv_delay_ms(w->cur.delays[w->k]);
        draw(w);
        set_title(w);
    }
}

/* A key; false when it closes the window. */
static bool on_key(GfxWindow *w, SDL_Keycode key)
{
    if (key == SDLK_q || key == SDLK_ESCAPE)
        return false;
    if (key == SDLK_s)
        save_shown(w);
    else if (key == SDLK_SPACE) {
        w->paused = !w->paused;
        step(w, 0);
    } else if (key == SDLK_LEFT || key == SDLK_RIGHT)
        step(w, key == SDLK_LEFT ? -1 : 1);
    else if (key >= SDLK_1 && key <= SDLK_8 && w->cur.n) {
        w->scale = (int)(key - SDLK_0);
        SDL_SetWindowSize(w->win, w->tex_w * w->scale, w->tex_h * w->scale);
        set_title(w);
    }
    return true;
}

static void on_mouse(GfxWindow *w, int x, int y, bool inside)
{
    bool in = inside && x >= 0 && y >= 0 && x < w->tex_w && y < w->tex_h;
    w->mouse_x = in ? x : -1;
    w->mouse_y = in ? y : -1;
    set_title(w);
}

/* One event; false when the window is to close. */
static bool on_event(GfxWindow *w, const SDL_Event *e)
{
    if (e->type == SDL_QUIT)
        return false;
    if (e->type == w->wake)
        return take_mail(w);
    if (e->type == SDL_KEYDOWN)
        return on_key(w, e->key.keysym.sym);
    if (e->type == SDL_MOUSEMOTION)
        on_mouse(w, e->motion.x, e->motion.y, true);
    if (e->type == SDL_WINDOWEVENT) {
        if (e->window.event == SDL_WINDOWEVENT_CLOSE)
            return false;
        if (e->window.event == SDL_WINDOWEVENT_LEAVE)
            on_mouse(w, -1, -1, false);
        if (e->window.event == SDL_WINDOWEVENT_EXPOSED ||
            e->window.event == SDL_WINDOWEVENT_SIZE_CHANGED)
            draw(w);
    }
    return true;
}

/* Wait for an event or the next frame; false when the window is to close. */
static bool run_once(GfxWindow *w)
{
    int wait = 500;
    bool animated = w->cur.n > 1 && !w->paused;
    if (animated) {
        Uint64 now = SDL_GetTicks64();
        if (now >= w->next_at) {
            w->k = (w->k + 1) % w->cur.n;
            w->next_at = now + (Uint64)pv_delay_ms(w->cur.delays[w->k]);
            draw(w);
        }
        wait = (int)(w->next_at - SDL_GetTicks64());
        wait = wait < 1 ? 1 : wait;
    }
    SDL_Event e;
    if (!SDL_WaitEventTimeout(&e, wait))
        return true;
    do {
        if (!on_event(w, &e))
            return false;
    } while (SDL_PollEvent(&e));
    return true;
}

static bool start_sdl(GfxWindow *w)
{
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
    SDL_SetHint(SDL_HINT_RENDER_SCALE_QUALITY, "nearest");
    SDL_SetHint(SDL_HINT_VIDEO_ALLOW_SCREENSAVER, "1");
    static const char no_display[] = "cannot open a window: no display (DISPLAY and "
                                     "WAYLAND_DISPLAY are not set, or do not work)";
    bool chosen = getenv("SDL_VIDEODRIVER") != NULL;
    if (!chosen && !getenv("DISPLAY") && !getenv("WAYLAND_DISPLAY")) {
        snprintf(w->err, sizeof w->err, "%s", no_display);
        return false;
    }
    /* When the display does not work, SDL falls back to drivers that show
     * nothing. A busy X server also refuses connections for a moment (its
     * queue of clients waiting to be accepted is full): try again for a
     * second before saying there is no display. */
    for (int attempt = 0;; attempt++) {
        if (SDL_Init(SDL_INIT_VIDEO) != 0)
            return false;
        const char *drv = SDL_GetCurrentVideoDriver();
        if (chosen || !drv || (strcmp(drv, "offscreen") != 0 && strcmp(drv, "dummy") != 0))
            break;
        SDL_Quit();
        if (attempt == 10) {
            snprintf(w->err, sizeof w->err, "%s", no_display);
            return false;
        }
        nanosleep(&(struct timespec){0, 100 * 1000 * 1000}, NULL);
    }
    w->wake = SDL_RegisterEvents(1);
    w->win = SDL_CreateWindow("gfxlab", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, 320,
                              240, SDL_WINDOW_HIDDEN | SDL_WINDOW_RESIZABLE);
    w->ren = w->win ? SDL_CreateRenderer(w->win, -1, SDL_RENDERER_SOFTWARE) : NULL;
    if (!w->ren || w->wake == (Uint32)-1) {
        snprintf(w->err, sizeof w->err, "cannot open a window: %s", SDL_GetError());
        if (w->win)
            SDL_DestroyWindow(w->win);
        SDL_Quit();
        return false;
    }
    return true;
}

static void stop_sdl(GfxWindow *w)
{
    mail_free(w, &w->cur);
    if (w->tex)
        SDL_DestroyTexture(w->tex);
    SDL_DestroyRenderer(w->ren);
    SDL_DestroyWindow(w->win);
    SDL_Quit();
}

static void *window_main(void *ud)
{
    GfxWindow *w = ud;
    bool ok = start_sdl(w);
    if (!ok && !w->err[0])
        snprintf(w->err, sizeof w->err, "cannot open a window: %s", SDL_GetError());
    pthread_mutex_lock(&w->lock);
    w->ready = true;
    w->open = ok;
    pthread_cond_broadcast(&w->changed);
    pthread_mutex_unlock(&w->lock);
    if (!ok)
        return NULL;
    w->mouse_x = w->mouse_y = -1;
    take_mail(w);
    while (run_once(w))
        ;
    pthread_mutex_lock(&w->lock);
    w->open = false;
    pthread_cond_broadcast(&w->changed);
    pthread_mutex_unlock(&w->lock);
    stop_sdl(w);
    return NULL;
}

/* {====== The caller's side ======} */

bool win_sdl_version(int version[3])
{
    char err[300];
    if (!sdl_load(err, sizeof err))
        return false;
    SDL_version v;
    SDL_GetVersion(&v);
    version[0] = v.major, version[1] = v.minor, version[2] = v.patch;
    return true;
}

GfxWindow *win_open(const char *name, const char *save_dir, char *err, size_t cap)
{
    if (!sdl_load(err, cap))
        return NULL;
    GfxWindow *w = calloc(1, sizeof *w);
    if (!w) {
        snprintf(err, cap, "out of memory");
        return NULL;
    }
    rs_ctx_init(&w->ctx);
    snprintf(w->name, sizeof w->name, "%s", name);
    snprintf(w->save_dir, sizeof w->save_dir, "%s", save_dir ? save_dir : "");
    pthread_mutex_init(&w->lock, NULL);
    pthread_cond_init(&w->changed, NULL);
    if (pthread_create(&w->thread, NULL, window_main, w) != 0) {
        snprintf(err, cap, "cannot start the window's thread");
        free(w);
        return NULL;
    }
    pthread_mutex_lock(&w->lock);
    while (!w->ready)
        pthread_cond_wait(&w->changed, &w->lock);
    bool ok = w->open;
    pthread_mutex_unlock(&w->lock);
    if (!ok) {
        snprintf(err, cap, "%s", w->err);
        pthread_join(w->thread, NULL);
        free(w);
        return NULL;
    }
    return w;
}

static void wake(GfxWindow *w)
{
    SDL_Event e;
    memset(&e, 0, sizeof e);
    e.type = w->wake;
    SDL_PushEvent(&e);
}

void win_show(GfxWindow *w, RsImage **frames, const int *delays, int n)
{
    Mailbox m = {malloc(sizeof *frames * (size_t)n), malloc(sizeof *delays * (size_t)n), n, true};
    if (!m.frames || !m.delays || !win_is_open(w)) {
        free(m.frames);
        free(m.delays);
        for (int i = 0; i < n; i++)
            rs_image_free(&w->ctx, frames[i]);
        return;
    }
    memcpy(m.frames, frames, sizeof *frames * (size_t)n);
    memcpy(m.delays, delays, sizeof *delays * (size_t)n);
    pthread_mutex_lock(&w->lock);
    mail_free(w, &w->mail);
    w->mail = m;
    pthread_mutex_unlock(&w->lock);
    wake(w);
}

bool win_is_open(GfxWindow *w)
{
    pthread_mutex_lock(&w->lock);
    bool open = w->open;
    pthread_mutex_unlock(&w->lock);
    return open;
}

void win_wait(GfxWindow *w)
{
    pthread_mutex_lock(&w->lock);
    while (w->open)
        pthread_cond_wait(&w->changed, &w->lock);
    pthread_mutex_unlock(&w->lock);
}

void win_free(GfxWindow *w)
{
    if (!w)
        return;
    pthread_mutex_lock(&w->lock);
    w->quit = true;
    bool open = w->open;
    pthread_mutex_unlock(&w->lock);
    if (open)
        wake(w);
    pthread_join(w->thread, NULL);
    mail_free(w, &w->mail);
    pthread_mutex_destroy(&w->lock);
    pthread_cond_destroy(&w->changed);
    free(w);
}

#endif
