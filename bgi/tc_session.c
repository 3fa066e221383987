/* tc_session: one run of a Turbo C program (see tc.h and docs/turboc.md).
 *
 * Settings come from the environment (gfxcc --run sets it; a program run by
 * hand gets the defaults): GFX_TC_OUT (output folder, "."), GFX_TC_NAME
 * (base name of the files, default the program's), GFX_TC_KEYS or
 * GFX_TC_KEYS_FILE (the key script), GFX_TC_REALTIME=1 (delays sleep),
 * GFX_TC_KEY_IDLE (ms, 3000), GFX_TC_MAX_FRAMES (1000), GFX_TC_MAX_VTIME
 * (seconds of virtual time, 600), GFX_TC_MAX_FILES (1000), GFX_TC_MAX_CPU
 * (seconds, for the message; the limit itself is the process's RLIMIT_CPU),
 * GFX_TC_STATUS_FD (a descriptor that gets one line per file written and
 * per limit reached, for gfxcc's report), and GFX_BGI_OUT (the path of the
 * final PNG, as older versions of this library had it).
 *
 * Screens: a screen is kept as NAME-k.png when the program waits for a key
 * on it, clears it after drawing (unless it is animating: a delay came
 * since the last screen kept), pauses on it with delay(500 ms or more),
 * closes the graphics, or ends. NAME.png is the last screen kept. A delay
 * is a frame of the animation; a program with two or more different frames
 * gets NAME.gif, each frame shown for the virtual time that passed on it.
 */
#include "tc.h"

#include "codec/gif_enc.h"
#include "codec/png_io.h"

#include <errno.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#define LONG_PAUSE_MS 500

static struct {
    bool started, finishing, finished;
    char dir[4096], name[256];
    bool real_time;
    unsigned idle_ms;
    long max_frames, max_files;
    double max_vtime_s, max_cpu_s;
    int status_fd;
    uint64_t now;             /* virtual ms */
    /* screens */
    bool opened;              /* a screen was opened at some point */
    bool dirty;               /* drawn on since the last screen kept */
    bool delayed;             /* a delay came since the last screen kept */
    int nscreens;
    RsImage *last;            /* the last screen kept (NAME.png) */
    long nfiles;
    /* the animation */
    GifEnc *gif;
    RsImage *pending;         /* the frame being shown, not yet encoded */
    uint64_t pending_ms;      /* how long it has been shown */
    uint64_t gif_ms;          /* virtual ms encoded so far */
    long gif_cs;              /* hundredths encoded so far */
    bool gif_dirty;           /* drawn on since the pending frame was taken */
    long nframes;
    long delay_frames;        /* frames that began at a delay */
    RsCtx ctx;                /* for encoding (the screen has its own) */
} s;

/* {====== Settings ======} */

static long env_long(const char *name, long def, long lo, long hi)
{
    const char *v = getenv(name);
    if (!v || !*v)
        return def;
    char *end;
    long n = strtol(v, &end, 10);
    return *end || n < lo || n > hi ? def : n;
}

static double env_double(const char *name, double def)
{
    const char *v = getenv(name);
    if (!v || !*v)
        return def;
    char *end;
    double d = strtod(v, &end);
    return *end || !(d > 0) ? def : d;
}

/* The base name of a path without its extension. */
static void base_name(const char *path, char *out, size_t cap)
{
    const char *b = strrchr(path, '/');
    b = b ? b + 1 : path;
    snprintf(out, cap, "%s", *b ? b : "graphics");
    char *dot = strrchr(out, '.');
    if (dot && dot != out)
        *dot = 0;
}

static void read_settings(const char *argv0)
{
    extern char *program_invocation_short_name;
    const char *out = getenv("GFX_TC_OUT"), *name = getenv("GFX_TC_NAME");
    const char *legacy = getenv("GFX_BGI_OUT");
    snprintf(s.dir, sizeof s.dir, "%s", out && *out ? out : ".");
    if (name && *name)
        snprintf(s.name, sizeof s.name, "%s", name);
    else if (legacy && *legacy) {
        base_name(legacy, s.name, sizeof s.name);
        const char *slash = strrchr(legacy, '/');
        if (!(out && *out) && slash)
            snprintf(s.dir, sizeof s.dir, "%.*s", (int)(slash - legacy), legacy);
    } else
        base_name(argv0 ? argv0 : program_invocation_short_name, s.name, sizeof s.name);
    const char *rt = getenv("GFX_TC_REALTIME");
    s.real_time = rt && strcmp(rt, "1") == 0;
    s.idle_ms = (unsigned)env_long("GFX_TC_KEY_IDLE", 3000, 0, 86400000);
    s.max_frames = env_long("GFX_TC_MAX_FRAMES", 1000, 1, 1000000000);
    s.max_files = env_long("GFX_TC_MAX_FILES", 1000, 1, 1000000000);
    s.max_vtime_s = env_double("GFX_TC_MAX_VTIME", 600);
    s.max_cpu_s = env_double("GFX_TC_MAX_CPU", 0);
    s.status_fd = (int)env_long("GFX_TC_STATUS_FD", -1, 0, 1 << 20);
}

static void status_line(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

static void load_keys(void)
{
    const char *text = getenv("GFX_TC_KEYS"), *file = getenv("GFX_TC_KEYS_FILE");
    char *buf = NULL, err[300];
    if (file && *file) {
        FILE *f = fopen(file, "r");
        long n = -1;
        if (f && fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 &&
            (buf = malloc((size_t)n + 1)) && fread(buf, 1, (size_t)n, f) == (size_t)n)
            buf[n] = 0;
        else {
            fprintf(stderr, "gfxcc: cannot read the key file '%s': %s\n", file, strerror(errno));
            _exit(64);
        }
        fclose(f);
        text = buf;
    }
    if (tc_keys_load(text, err, sizeof err) != 0) {
        fprintf(stderr, "gfxcc: %s\n", err);
        status_line("usage\t%s", err);
        _exit(64);
    }
    free(buf);
}

/* {====== The status channel ======} */

static void status_line(const char *fmt, ...)
{
    if (s.status_fd < 0)
        return;
    char line[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(line, sizeof line - 1, fmt, ap);
    va_end(ap);
    if (n < 0)
        return;
    if (n > (int)sizeof line - 2)
        n = (int)sizeof line - 2;
    line[n++] = '\n';
    ssize_t w = write(s.status_fd, line, (size_t)n);
    (void)w;
}

void tc_note_output(const char *file)
{
    status_line("output\t%s", file);
}

void tc_out_path(const char *suffix, char *buf, size_t cap)
{
    snprintf(buf, cap, "%s/%s%s", s.dir, s.name, suffix);
}

bool tc_real_time(void)
{
    return s.real_time;
}

unsigned tc_key_idle(void)
{
    return s.idle_ms;
}

uint64_t tc_now(void)
{
    return s.now;
}

/* {====== Limits ======} */

void tc_limit(const char *limit, double value, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    tc_console_flush();
    fprintf(stderr, "%s: %s\n", s.name, msg);
    status_line("limit\t%s\t%.17g\t%s", limit, value, msg);
    tc_finish();
    _exit(TC_EXIT_LIMIT);
}

static void count_file(void)
{
    if (++s.nfiles > s.max_files)
        tc_limit("output_files", (double)s.max_files, "output file limit reached (%ld files)",
                 s.max_files);
}

static void advance(uint64_t ms)
{
    s.now += ms;
    if ((double)s.now > s.max_vtime_s * 1000)
        tc_limit("wall_time", s.max_vtime_s, "virtual time limit reached (%g s)", s.max_vtime_s);
}

/* {====== Screens ======} */

/* Is the screen one plain opaque layer (what graphics.h makes)? Then its
 * pixels are the picture and need no compositing. */
static bool plain_screen(const ImgDoc *d)
{
    if (d->nlayers != 1 || d->mode.kind != CS_MODE_RGB)
        return false;
    const ImgLayer *l = d->layers[0];
    if (!l->img || !l->visible || l->mask || l->opacity != 1.0f || l->blend != IMG_BLEND_NORMAL)
        return false;
    for (int k = 0; k < IMG_STYLE_COUNT; k++)
        if (l->styles[k].on)
            return false;
    return true;
}

/* The screen as an image (caller frees), or NULL. */
static RsImage *snapshot(void)
{
    ImgDoc *d = tc_screen();
    if (!d)
        return NULL;
    return plain_screen(d) ? rs_image_clone(tc_ctx(), d->layers[0]->img)
                           : img_doc_composite(tc_ctx(), d);
}

static int save_png(const char *suffix, const RsImage *im)
{
    char path[4400];
    tc_out_path(suffix, path, sizeof path);
    strcat(path, ".png");
    if (png_save(&s.ctx, path, im, NULL) != RS_OK) {
        fprintf(stderr, "%s: %s\n", s.name, s.ctx.err);
        return -1;
    }
    tc_note_output(strrchr(path, '/') + 1);
    return 0;
}

/* Keep the screen as NAME-k.png if it was drawn on since the last one.
 * 0, or -1 when it could not be written. */
static int keep_screen(void)
{
    if (!tc_screen() || !s.dirty)
        return 0;
    RsImage *im = snapshot();
    if (!im)
        return -1;
    count_file();
    char suffix[32];
    snprintf(suffix, sizeof suffix, "-%d", ++s.nscreens);
    int r = save_png(suffix, im);
    rs_image_free(&s.ctx, s.last);
    s.last = im;
    s.dirty = s.delayed = false;
    return r;
}

static void final_frame(void);

void tc_touch(void)
{
    s.dirty = s.gif_dirty = true;
}

void tc_screen_opened(void)
{
    s.opened = true;
    s.dirty = false;
    s.gif_dirty = true;
}

int tc_screen_closing(void)
{
    final_frame();
    return keep_screen();
}

void tc_clearing(void)
{
    if (!s.delayed)
        keep_screen();
    s.dirty = false;
    s.gif_dirty = true;
}

/* {====== The animation ======} */

/* Encode the pending frame, shown for pending_ms (rounded so that the sum
 * of the delays follows the virtual clock). */
static void flush_pending(void)
{
    static int gif_w, gif_h; /* frames of another size (a new initgraph) are left out */
    if (!s.pending)
        return;
    if (!s.gif) {
        char path[4400];
        tc_out_path(".gif", path, sizeof path);
        count_file();
        s.gif = gif_enc_open(&s.ctx, path, s.pending->w, s.pending->h, NULL);
        gif_w = s.pending->w, gif_h = s.pending->h;
        if (!s.gif)
            fprintf(stderr, "%s: %s\n", s.name, s.ctx.err);
    }
    s.gif_ms += s.pending_ms;
    long cs = (long)((s.gif_ms + 5) / 10) - s.gif_cs;
    if (cs > 65535)
        cs = 65535;
    s.gif_cs += cs;
    if (s.gif && s.pending->w == gif_w && s.pending->h == gif_h &&
        gif_enc_add_frame(s.gif, s.pending, (int)cs) != RS_OK) {
        fprintf(stderr, "%s: %s\n", s.name, s.ctx.err);
        gif_enc_abort(s.gif);
        s.gif = NULL;
    }
    rs_image_free(&s.ctx, s.pending);
    s.pending = NULL;
}

/* ms of virtual time pass with the screen as it is now. */
static void frame(uint64_t ms)
{
    if (!tc_screen())
        return;
    if (s.pending && !s.gif_dirty) {
        s.pending_ms += ms;
        return;
    }
    flush_pending();
    if (++s.nframes > s.max_frames)
        tc_limit("frames", (double)s.max_frames, "frame limit reached (%ld frames)",
                 s.max_frames);
    s.pending = snapshot();
    s.pending_ms = ms;
    s.gif_dirty = false;
}

void tc_delay(unsigned ms)
{
    bool fresh = !s.pending || s.gif_dirty;
    if (ms == 0)
        return;
    if (s.real_time) {
        tc_console_flush();
        struct timespec ts = {ms / 1000, (long)(ms % 1000) * 1000000L};
        while (nanosleep(&ts, &ts) != 0 && errno == EINTR) {
        }
    }
    if (ms >= LONG_PAUSE_MS)
        keep_screen();
    frame(ms);
    s.delay_frames += fresh && tc_screen();
    s.delayed = true;
    advance(ms);
}

void tc_keep_screen(void)
{
    keep_screen();
}

void tc_wait_key(uint64_t until, bool keep)
{
    tc_console_flush();
    if (keep)
        keep_screen();
    if (until <= s.now)
        return;
    if (s.pending)
        frame(until - s.now);
    advance(until - s.now);
}

void tc_poll(void)
{
    advance(1);
    if (s.pending && !s.gif_dirty)
        s.pending_ms += 1;
}

/* {====== The end ======} */

/* The screen the animation ended on, shown for a second (closegraph or
 * the end of the program). */
static void final_frame(void)
{
    if (s.pending && s.gif_dirty && tc_screen() && s.delay_frames >= 2 &&
        s.nframes < s.max_frames)
        frame(1000);
}

/* An animation is two different screens shown by delay or more; a single
 * delay (a pause) makes none. */
static void finish_gif(void)
{
    final_frame();
    if (s.gif && s.delay_frames >= 2) {
        flush_pending();
        if (gif_enc_close(s.gif) == RS_OK) {
            char path[4400];
            tc_out_path(".gif", path, sizeof path);
            tc_note_output(strrchr(path, '/') + 1);
        } else
            fprintf(stderr, "%s: %s\n", s.name, s.ctx.err);
    } else
        gif_enc_abort(s.gif);
    s.gif = NULL;
    rs_image_free(&s.ctx, s.pending);
    s.pending = NULL;
}

static void finish_screens(void)
{
    keep_screen();
    if (s.opened && !s.last) {
        s.last = snapshot(); /* never drawn on: the blank screen */
        if (s.last)
            count_file();
    }
    if (!s.last)
        return;
    char one[4400], path[4400];
    tc_out_path("-1", one, sizeof one);
    strcat(one, ".png");
    tc_out_path(".png", path, sizeof path);
    if (s.nscreens == 1 && rename(one, path) == 0) {
        status_line("renamed\t%s-1.png", s.name);
        tc_note_output(strrchr(path, '/') + 1);
        return;
    }
    save_png("", s.last);
}

void tc_finish(void)
{
    if (!s.started || s.finished || s.finishing)
        return;
    s.finishing = true;
    tc_console_flush();
    finish_gif();
    finish_screens();
    tc_console_save();
    struct rusage ru;
    if (getrusage(RUSAGE_SELF, &ru) == 0)
        status_line("rusage\t%.6f\t%ld",
                    (double)ru.ru_utime.tv_sec + (double)ru.ru_utime.tv_usec / 1e6 +
                        (double)ru.ru_stime.tv_sec + (double)ru.ru_stime.tv_usec / 1e6,
                    ru.ru_maxrss);
    rs_image_free(&s.ctx, s.last);
    s.last = NULL;
    s.finished = true;
}

static void on_exit_handler(void)
{
    tc_finish();
}

/* A fatal signal: save what can be saved, then die of it. */
static void on_signal(int sig)
{
    if (sig == SIGXCPU && !s.finishing)
        tc_limit("cpu_time", s.max_cpu_s, "CPU time limit reached (%g s)", s.max_cpu_s);
    if (!s.finishing) {
        tc_console_flush();
        tc_finish();
    }
    /* in bwrap's sandbox the supervisor sees only bwrap's exit status
     * 128 + sig: the status channel says that it was a signal */
    status_line("signal\t%d", sig);
    signal(sig, SIG_DFL);
    raise(sig);
}

static void install_handlers(void)
{
    static char *alt;
    size_t altsize = 1 << 20;
    alt = malloc(altsize);
    if (alt) {
        stack_t ss = {.ss_sp = alt, .ss_size = altsize, .ss_flags = 0};
        sigaltstack(&ss, NULL);
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sa.sa_flags = SA_ONSTACK;
    sigemptyset(&sa.sa_mask);
    const int sigs[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTERM, SIGINT, SIGXCPU,
                        SIGHUP};
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        sigaction(sigs[i], &sa, NULL);
    signal(SIGXFSZ, SIG_IGN); /* an over-large file fails to write instead */
    atexit(on_exit_handler);
}

void tc_session_start(const char *argv0)
{
    if (s.started)
        return;
    s.started = true;
    rs_ctx_init(&s.ctx);
    read_settings(argv0);
    load_keys();
    if (s.max_cpu_s > 0) {
        struct rlimit rl;
        if (getrlimit(RLIMIT_CPU, &rl) == 0 && rl.rlim_cur == RLIM_INFINITY) {
            rl.rlim_cur = (rlim_t)s.max_cpu_s;
            rl.rlim_max = rl.rlim_cur + 2;
            setrlimit(RLIMIT_CPU, &rl);
        }
    }
    install_handlers();
    tc_console_start();
}
