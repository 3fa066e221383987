/* watch: gfxlab --watch FILE runs the script, and again each time it is
 * saved, showing the picture (or the frames, playing) with what the run
 * printed and its error, if any, with the caret; and --window for a plain
 * run. See docs/repl.md.
 *
 * Saving is seen with inotify on the script's folder, so editors that save
 * by writing a new file and renaming it over the old one (vim, most IDEs)
 * are seen as well as those that write in place: a close after writing, a
 * rename onto the name or a new file of that name all count, and a burst
 * of them (one save) runs the script once, WATCH_SETTLE_MS after the last.
 *
 * On a terminal the screen is redrawn in place each time (the alternate
 * screen, cursor home, every line overwritten and cleared to its end,
 * inside a synchronized update), so nothing flickers; elsewhere each run
 * is reported as text. Each run gets a fresh interpreter, so a run never
 * sees the previous one's variables or canvas. */
#include "cli.h"

#include "diag.h"
#include "view.h"
#include "window.h"

#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/inotify.h>
#include <time.h>
#include <unistd.h>

enum { WATCH_SETTLE_MS = 60, WATCH_TEXT_MAX = 1 << 16 };

typedef struct Watch {
    const Options *o;
    View view;
    int ino;                /* the inotify descriptor */
    char dir[4096];         /* the script's folder */
    const char *base;       /* the script's name in it */
    bool screen;            /* drawing full-screen on a terminal */
    int runs;
    int rc;                 /* the last run's exit status */
    char when[16];          /* the last run's time, HH:MM:SS */
    char *out, *err;        /* what the last run printed, and its diagnostics */
    ViewPic pic;            /* the last run's frames, when it recorded some */
    int frame;              /* the frame shown */
    double due;             /* when the next frame is due (ms) */
    int pic_lines;          /* lines the picture took on the screen */
} Watch;

static int sig_pipe[2] = {-1, -1};

static void on_signal(int sig)
{
    char c = sig == SIGWINCH ? 'w' : 'q';
    int saved = errno;
    if (write(sig_pipe[1], &c, 1) < 0) {
        /* nothing to do: the pipe is full, a byte is already waiting */
    }
    errno = saved;
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1000.0 + (double)ts.tv_nsec / 1e6;
}

/* {====== One run ======} */

/* The text of a temporary file (at most WATCH_TEXT_MAX bytes), closed. */
static char *slurp(FILE *f)
{
    char *s = calloc(1, WATCH_TEXT_MAX + 1);
    if (f && s) {
        rewind(f);
        size_t n = fread(s, 1, WATCH_TEXT_MAX, f);
        s[n] = 0;
    }
    if (f)
        fclose(f);
    return s;
}

/* Run the script in a fresh interpreter, its printing and diagnostics
 * caught in files; collect the picture. */
static void run_script(Watch *w)
{
    FILE *out = tmpfile(), *err = tmpfile();
    fflush(stdout);
    fflush(stderr);
    int saved = dup(2);
    if (err && saved >= 0)
        dup2(fileno(err), 2);
    Interp *I = interp_new(&w->o->lim);
    w->rc = I ? cli_setup(I, w->o) : EXIT_RUNTIME;
    if (!I)
        diag_plain(stderr, "out of memory");
    if (I && w->rc == 0) {
        I->out = out ? out : stdout;
        ViewMark mark = view_mark(I);
        w->rc = cli_run_script(I, w->o);
        fflush(I->out);
        view_pic_free(&w->view, &w->pic);
        if (!interp_doc_peek(I))
            view_forget(&w->view);
        else if (view_collect(&w->view, I, &mark, &w->pic))
            view_publish(&w->view, &w->pic);
    }
    fflush(stderr);
    if (saved >= 0) {
        dup2(saved, 2);
        close(saved);
    }
    interp_free(I);
    free(w->out);
    free(w->err);
    w->out = slurp(out);
    w->err = slurp(err);
    w->runs++;
    time_t now = time(NULL);
    struct tm tm;
    strftime(w->when, sizeof w->when, "%H:%M:%S", localtime_r(&now, &tm));
    w->frame = w->pic.n > 1 ? 0 : -1;
    w->due = now_ms();
}

/* {====== Showing it ======} */

static void status_text(const Watch *w, char *buf, size_t cap)
{
    snprintf(buf, cap, "gfxlab --watch %s - run %d at %s - %s", w->o->script, w->runs, w->when,
             w->rc == 0 ? "ok" : w->rc == EXIT_SYNTAX ? "syntax error"
                               : w->rc == EXIT_IO ? "input/output error" : "error");
}

/* Lines of text s would take, at most max. */
static int text_lines(const char *s, int max)
{
    int n = 0;
    for (; s && *s && n < max; s++)
        if (*s == '\n')
            n++;
    return n;
}

/* Append s, every line cleared to its end, at most max lines. */
static int add_text(RsCtx *ctx, TermBuf *b, const char *s, int max)
{
    int n = 0;
    while (s && *s && n < max) {
        size_t len = strcspn(s, "\n");
        if (term_buf_add(ctx, b, s, len) != RS_OK || term_buf_str(ctx, b, "\033[K\n") != RS_OK)
            return n;
        n++;
        s += len + (s[len] == '\n');
    }
    return n;
}

/* The picture to draw: the frame playing, or the last run's picture. */
static const RsImage *current_picture(const Watch *w)
{
    if (w->frame >= 0 && w->frame < w->pic.n)
        return w->pic.frames[w->frame];
    return w->view.shown;
}

/* The bytes of the picture at the cursor (line 2), the cursor left below it. */
static void add_picture(Watch *w, TermBuf *b, int rows)
{
    PvTerm *t = &w->view.term;
    const RsImage *im = current_picture(w);
    int lines = 0;
    if (!im || rows < 1 || t->proto == PV_NONE)
        return;
    if (pv_encode(&w->view.ctx, t, im, t->cols, rows, 1, true, b, &lines) == RS_OK)
        term_buf_fmt(&w->view.ctx, b, "\033[%dB\r", lines);
    w->pic_lines = lines;
}

/* Redraw the whole screen in place. */
static void draw_screen(Watch *w)
{
    RsCtx *ctx = &w->view.ctx;
    PvTerm *t = &w->view.term;
    TermBuf b = {0};
    char status[4400];
    status_text(w, status, sizeof status);
    int text = text_lines(w->out, 8) + text_lines(w->err, 12);
    int rows = t->rows - 2 - text;
    term_buf_fmt(ctx, &b, "\033[?2026h\033[H%.*s\033[K\n", t->cols, status);
    if (t->proto != PV_BLOCKS)
        term_buf_str(ctx, &b, "\033[J"); /* pixels of an older, larger picture go */
    add_picture(w, &b, rows);
    add_text(ctx, &b, w->out, 8);
    add_text(ctx, &b, w->err, 12);
    term_buf_str(ctx, &b, "\033[J\033[?2026l");
    pv_write(t->out, b.s, b.len);
    term_buf_free(ctx, &b);
}

/* The next frame of an animation, in place. */
static void draw_frame(Watch *w)
{
    RsCtx *ctx = &w->view.ctx;
    PvTerm *t = &w->view.term;
    TermBuf b = {0};
    int text = text_lines(w->out, 8) + text_lines(w->err, 12);
    term_buf_str(ctx, &b, "\033[?2026h\033[2;1H");
    add_picture(w, &b, t->rows - 2 - text);
    term_buf_str(ctx, &b, "\033[?2026l");
    pv_write(t->out, b.s, b.len);
    term_buf_free(ctx, &b);
}

/* Not a terminal: each run as text. */
static void report_run(Watch *w)
{
    char status[4400];
    status_text(w, status, sizeof status);
    printf("== %s\n%s", status, w->out ? w->out : "");
    fflush(stdout);
    fputs(w->err ? w->err : "", stderr);
}

static void show(Watch *w)
{
    if (w->screen)
        draw_screen(w);
    else
        report_run(w);
}

/* {====== Waiting for saves ======} */

/* Read the pending events; true if one is about the script. */
static bool read_events(Watch *w)
{
    char buf[8192] __attribute__((aligned(__alignof__(struct inotify_event))));
    bool ours = false;
    for (;;) {
        ssize_t n = read(w->ino, buf, sizeof buf);
        if (n <= 0)
            return ours;
        for (char *p = buf; p < buf + n;) {
            const struct inotify_event *e = (const struct inotify_event *)p;
            if (e->len && strcmp(e->name, w->base) == 0)
                ours = true;
            p += sizeof *e + e->len;
        }
    }
}

/* After an event about the script, wait until the burst of events of one
 * save is over (and the file is there again). */
static void settle(Watch *w)
{
    for (int tries = 0; tries < 50; tries++) {
        struct pollfd p = {w->ino, POLLIN, 0};
        if (poll(&p, 1, WATCH_SETTLE_MS) > 0) {
            read_events(w);
            continue;
        }
        if (access(w->o->script, R_OK) == 0)
            return;
    }
}

static bool open_watch(Watch *w)
{
    const char *slash = strrchr(w->o->script, '/');
    w->base = slash ? slash + 1 : w->o->script;
    if (slash)
        snprintf(w->dir, sizeof w->dir, "%.*s", (int)(slash - w->o->script + (slash == w->o->script)),
                 w->o->script);
    else
        snprintf(w->dir, sizeof w->dir, ".");
    w->ino = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (w->ino < 0 || inotify_add_watch(w->ino, w->dir, IN_CLOSE_WRITE | IN_MOVED_TO |
                                        IN_CREATE) < 0) {
        diag_plain(stderr, "--watch: cannot watch '%s': %s", w->dir, strerror(errno));
        return false;
    }
    return true;
}

static void catch_signals(void)
{
    if (pipe(sig_pipe) != 0)
        return;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sa.sa_flags = SA_RESTART;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGWINCH, &sa, NULL);
}

/* Milliseconds until the next frame is due, -1 without frames. */
static int frame_wait(const Watch *w)
{
    if (w->frame < 0 || !w->screen)
        return w->view.win ? 200 : -1; /* with a window: notice when it is closed */
    double left = w->due + pv_delay_ms(w->pic.delays[w->frame]) - now_ms();
    return left < 1 ? 1 : (int)left;
}

static void next_frame(Watch *w)
{
    if (w->frame < 0 || !w->screen || now_ms() < w->due + pv_delay_ms(w->pic.delays[w->frame]))
        return;
    w->due += pv_delay_ms(w->pic.delays[w->frame]);
    w->frame = (w->frame + 1) % w->pic.n;
    draw_frame(w);
}

/* Wait for a save, a signal or the window; false to stop watching. */
static bool wait_once(Watch *w)
{
    struct pollfd p[2] = {{w->ino, POLLIN, 0}, {sig_pipe[0], POLLIN, 0}};
    int r = poll(p, sig_pipe[0] >= 0 ? 2 : 1, frame_wait(w));
    if (w->view.win && !view_window_open(&w->view))
        return false;
    if (r < 0 && errno != EINTR)
        return false;
    if (r > 0 && (p[1].revents & POLLIN)) {
        char c = 0;
        if (read(sig_pipe[0], &c, 1) == 1 && c == 'q')
            return false;
        pv_resize(&w->view.term);
        show(w);
    }
    if (r > 0 && (p[0].revents & POLLIN) && read_events(w)) {
        settle(w);
        run_script(w);
        show(w);
    }
    next_frame(w);
    return true;
}

int cli_watch(const Options *o)
{
    Watch w;
    memset(&w, 0, sizeof w);
    w.o = o;
    w.ino = -1;
    view_init(&w.view, !o->no_preview && !o->preview, o->preview, o->script,
              o->out_dir ? o->out_dir : "");
    char err[300];
    if (o->window && !view_window(&w.view, false, err, sizeof err)) {
        diag_plain(stderr, "%s", err);
        view_free(&w.view);
        return EXIT_IO;
    }
    if (!open_watch(&w)) {
        view_free(&w.view);
        return EXIT_IO;
    }
    catch_signals();
    w.screen = isatty(1) && getenv("TERM") && strcmp(getenv("TERM"), "dumb") != 0;
    if (w.screen)
        pv_write(1, "\033[?1049h\033[?25l", 14);
    else if (!o->quiet)
        fprintf(stderr, "gfxlab: watching %s (Ctrl-C stops)\n", o->script);
    run_script(&w);
    show(&w);
    while (wait_once(&w))
        ;
    if (w.screen)
        pv_write(1, "\033[?25h\033[?1049l", 14);
    view_pic_free(&w.view, &w.pic);
    view_free(&w.view);
    free(w.out);
    free(w.err);
    close(w.ino);
    return EXIT_OK;
}

/* {====== A plain run with --window ======} */

int cli_run_window(Interp *I, const Options *o)
{
    const char *name = o->code || strcmp(o->script, "-") == 0 ? "out" : o->script;
    View v;
    view_init(&v, false, o->preview, name, I->out_dir);
    char err[300];
    if (!view_window(&v, false, err, sizeof err)) {
        diag_plain(stderr, "%s", err);
        view_free(&v);
        return EXIT_IO;
    }
    ViewMark mark = view_mark(I);
    int rc = cli_run_script(I, o);
    ViewPic pic;
    if (view_collect(&v, I, &mark, &pic)) {
        view_publish(&v, &pic);
        view_pic_free(&v, &pic);
        if (!o->quiet)
            fprintf(stderr, "gfxlab: the picture is in a window; close it (or press q) to end\n");
        view_window_wait(&v);
    } else if (!o->quiet) {
        fprintf(stderr, "gfxlab: nothing was drawn, so there is no window to show\n");
    }
    view_free(&v);
    return rc;
}
