/* preview: the terminal's protocol, fitting and sending pictures (see
 * preview.h). */
#include "preview.h"

#include "image/resample.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

static const uint8_t black[3] = {0, 0, 0};

const char *pv_proto_name(PvProto p)
{
    static const char *const names[] = {"none", "blocks", "sixel", "kitty", "iterm"};
    return names[p];
}

/* {====== Choosing the protocol ======} */

static bool env_is(const char *name, const char *value)
{
    const char *v = getenv(name);
    return v && strcmp(v, value) == 0;
}

static bool env_forced(PvTerm *t)
{
    const char *v = getenv("GFXLAB_PREVIEW");
    if (!v || !*v)
        return false;
    for (int p = PV_NONE; p <= PV_ITERM; p++)
        if (strcmp(v, pv_proto_name((PvProto)p)) == 0) {
            t->proto = (PvProto)p;
            t->how = "GFXLAB_PREVIEW";
            return true;
        }
    return false;
}

/* The terminal says who it is (not trusted inside tmux or screen, whose
 * environment comes from the terminal they were started in). */
static bool env_known(PvTerm *t)
{
    const char *term = getenv("TERM");
    if (getenv("TMUX") || getenv("STY") || (term && strncmp(term, "screen", 6) == 0) ||
        (term && strncmp(term, "tmux", 4) == 0))
        return false;
    t->how = "environment";
    if (getenv("KITTY_WINDOW_ID") || env_is("TERM", "xterm-kitty") ||
        env_is("TERM", "xterm-ghostty") || env_is("TERM_PROGRAM", "ghostty"))
        t->proto = PV_KITTY;
    else if (env_is("TERM_PROGRAM", "iTerm.app") || env_is("TERM_PROGRAM", "WezTerm") ||
             env_is("LC_TERMINAL", "iTerm2"))
        t->proto = PV_ITERM;
    else
        return false;
    return true;
}

/* Read the answers to the queries until the device attributes (ESC [ ? ...
 * c) arrive or the time is up. Returns the bytes read. */
static size_t read_answers(int fd, char *buf, size_t cap)
{
    size_t n = 0;
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (;;) {
        struct timespec now;
        clock_gettime(CLOCK_MONOTONIC, &now);
        long spent = (now.tv_sec - t0.tv_sec) * 1000 + (now.tv_nsec - t0.tv_nsec) / 1000000;
        struct pollfd p = {fd, POLLIN, 0};
        if (spent >= PV_QUERY_MS || poll(&p, 1, (int)(PV_QUERY_MS - spent)) <= 0)
            return n;
        ssize_t got = read(fd, buf + n, cap - 1 - n);
        if (got <= 0)
            return n;
        n += (size_t)got;
        buf[n] = 0;
        const char *da = strstr(buf, "\033[?");
        if ((da && strchr(da, 'c')) || n + 1 >= cap)
            return n;
    }
}

/* Parse the answers: kitty's OK, the cell size, sixel in the attributes. */
static void parse_answers(PvTerm *t, const char *a)
{
    int h, w;
    const char *cell = strstr(a, "\033[6;");
    if (cell && sscanf(cell, "\033[6;%d;%dt", &h, &w) == 2 && h > 0 && w > 0 && h < 1000 &&
        w < 1000)
        t->cell_w = w, t->cell_h = h;
    t->how = "the terminal's answer";
    if (strstr(a, "\033_Gi=31;OK")) {
        t->proto = PV_KITTY;
        return;
    }
    const char *da = strstr(a, "\033[?");
    for (const char *p = da ? da + 3 : NULL; p && *p && *p != 'c';) {
        char *end;
        long v = strtol(p, &end, 10);
        if (end == p)
            break;
        if (v == 4)
            t->proto = PV_SIXEL;
        p = *end == ';' ? end + 1 : end;
    }
    if (!da)
        t->how = "no answer from the terminal";
}

/* Ask the terminal on /dev/tty (in raw mode for the moment). */
static void ask_terminal(PvTerm *t)
{
    int fd = open("/dev/tty", O_RDWR | O_NOCTTY | O_CLOEXEC);
    struct termios old, raw;
    if (fd < 0 || tcgetattr(fd, &old) != 0) {
        if (fd >= 0)
            close(fd);
        return;
    }
    raw = old;
    raw.c_lflag &= ~(tcflag_t)(ICANON | ECHO);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    tcsetattr(fd, TCSANOW, &raw);
    static const char q[] = "\033_Gi=31,s=1,v=1,a=q,t=d,f=24;AAAA\033\\\033[16t\033[c";
    pv_write(fd, q, sizeof q - 1);
    char buf[512];
    size_t n = read_answers(fd, buf, sizeof buf);
    buf[n] = 0;
    if (!strstr(buf, "\033[?"))
        tcflush(fd, TCIFLUSH); /* a late answer must not reach the prompt */
    tcsetattr(fd, TCSANOW, &old);
    close(fd);
    parse_answers(t, buf);
}

void pv_resize(PvTerm *t)
{
    struct winsize ws;
    t->cols = 80, t->rows = 24;
    if (ioctl(t->out, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0 && ws.ws_row > 0) {
        t->cols = ws.ws_col, t->rows = ws.ws_row;
        if (ws.ws_xpixel >= ws.ws_col && ws.ws_ypixel >= ws.ws_row)
            t->cell_w = ws.ws_xpixel / ws.ws_col, t->cell_h = ws.ws_ypixel / ws.ws_row;
    }
}

void pv_open(PvTerm *t, int out)
{
    memset(t, 0, sizeof *t);
    t->out = out;
    t->cell_w = 8, t->cell_h = 16;
    t->next_id = 1;
    t->how = "output is not a terminal";
    pv_resize(t);
    if (env_forced(t))
        return;
    if (!isatty(out))
        return;
    const char *term = getenv("TERM");
    if (term && strcmp(term, "dumb") == 0) {
        t->how = "TERM=dumb";
        return;
    }
    t->proto = PV_BLOCKS;
    if (!env_known(t))
        ask_terminal(t);
    pv_resize(t); /* the pixel size may be known only now */
}

/* {====== Fitting ======} */

void pv_fit(const PvTerm *t, int w, int h, int cols, int rows, int *fw, int *fh)
{
    bool blocks = t->proto == PV_BLOCKS;
    double bw = blocks ? cols : (double)cols * t->cell_w;
    double bh = blocks ? 2.0 * rows : (double)rows * t->cell_h;
    if (bw < 1)
        bw = 1;
    if (bh < 1)
        bh = 1;
    *fw = w, *fh = h;
    if (w > bw || h > bh) {
        double s = bw / w < bh / h ? bw / w : bh / h;
        *fw = (int)(w * s), *fh = (int)(h * s);
        *fw = *fw < 1 ? 1 : *fw, *fh = *fh < 1 ? 1 : *fh;
        return;
    }
    if (blocks)
        return;
    int k = 1;
    while ((k + 1) * w <= bw && (k + 1) * h <= bh && (k + 1) * (w > h ? w : h) <= PV_ENLARGE_TO)
        k++;
    *fw = k * w, *fh = k * h;
}

int pv_lines(const PvTerm *t, int fh)
{
    if (t->proto == PV_BLOCKS)
        return (fh + 1) / 2;
    return (fh + t->cell_h - 1) / t->cell_h;
}

/* im at fw x fh: itself, or a new resampled image (whole factors up are
 * pixel copies; shrinking averages). */
static RsImage *scaled(RsCtx *ctx, const RsImage *im, int fw, int fh, bool *owned)
{
    *owned = fw != im->w || fh != im->h;
    if (!*owned)
        return (RsImage *)im;
    return img_resize(ctx, im, fw, fh, fw > im->w ? IMG_RS_NEAREST : IMG_RS_BILINEAR);
}

int pv_encode(RsCtx *ctx, PvTerm *t, const RsImage *im, int cols, int rows, unsigned id,
              bool erase_eol, TermBuf *out, int *lines)
{
    int fw, fh;
    pv_fit(t, im->w, im->h, cols, rows, &fw, &fh);
    bool owned;
    RsImage *s = scaled(ctx, im, fw, fh, &owned);
    if (!s)
        return RS_ERR;
    *lines = pv_lines(t, fh);
    int c = (fw + t->cell_w - 1) / t->cell_w, rc = RS_OK;
    switch (t->proto) {
    case PV_BLOCKS:
        rc = term_blocks(ctx, out, s, black, erase_eol);
        if (rc == RS_OK)
            rc = term_buf_fmt(ctx, out, "\033[%dA", *lines); /* back to where it started */
        break;
    case PV_SIXEL:
        rc = term_buf_str(ctx, out, "\0337");
        if (rc == RS_OK)
            rc = term_sixel(ctx, out, s, black);
        if (rc == RS_OK)
            rc = term_buf_str(ctx, out, "\0338");
        break;
    case PV_KITTY:
        /* a numbered picture replaces the one shown under that number */
        if (id)
            rc = term_buf_fmt(ctx, out, "\033_Ga=d,d=I,i=%u,q=2\033\\", id);
        if (rc == RS_OK)
            rc = term_kitty(ctx, out, s, id ? id : t->next_id++, c, *lines);
        break;
    case PV_ITERM:
        rc = term_buf_str(ctx, out, "\0337");
        if (rc == RS_OK)
            rc = term_iterm(ctx, out, s, c, *lines);
        if (rc == RS_OK)
            rc = term_buf_str(ctx, out, "\0338");
        break;
    case PV_NONE: break;
    }
    if (owned)
        rs_image_free(ctx, s);
    return rc;
}

/* {====== Sending ======} */

void pv_write(int fd, const void *p, size_t n)
{
    const char *s = p;
    while (n > 0) {
        ssize_t w = write(fd, s, n);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            return;
        s += w;
        n -= (size_t)w;
    }
}

/* Make room for `lines` lines below the cursor (scrolling if need be) and
 * put the cursor at the first of them, column 1. */
static int make_room(RsCtx *ctx, TermBuf *b, int lines)
{
    for (int i = 0; i < lines; i++)
        if (term_buf_str(ctx, b, "\n") != RS_OK)
            return RS_ERR;
    return lines ? term_buf_fmt(ctx, b, "\033[%dA\r", lines) : RS_OK;
}

void pv_show(RsCtx *ctx, PvTerm *t, const RsImage *im, int reserve)
{
    if (t->proto == PV_NONE)
        return;
    pv_resize(t);
    int fw, fh, lines;
    int rows = t->rows - reserve > 1 ? t->rows - reserve : 1;
    pv_fit(t, im->w, im->h, t->cols, rows, &fw, &fh);
    TermBuf b = {0};
    if (make_room(ctx, &b, pv_lines(t, fh)) == RS_OK &&
        pv_encode(ctx, t, im, t->cols, rows, 0, false, &b, &lines) == RS_OK &&
        term_buf_fmt(ctx, &b, "\033[%dB\r", lines) == RS_OK)
        pv_write(t->out, b.s, b.len);
    term_buf_free(ctx, &b);
}

int pv_delay_ms(int delay_cs)
{
    return (delay_cs < 2 ? 10 : delay_cs) * 10;
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1000.0 + (double)ts.tv_nsec / 1e6;
}

/* Wait until `until` (monotonic ms); true if a line was typed meanwhile. */
static bool wait_or_input(double until)
{
    for (;;) {
        double left = until - now_ms();
        if (left <= 0)
            return false;
        struct pollfd p = {0, POLLIN, 0};
        int r = poll(&p, isatty(0) ? 1 : 0, (int)left + 1);
        if (r > 0)
            return true;
        if (r < 0 && errno != EINTR)
            return false;
    }
}

void pv_play(RsCtx *ctx, PvTerm *t, RsImage *const *frames, const int *delays, int n,
             int reserve)
{
    if (t->proto == PV_NONE || n <= 0)
        return;
    pv_resize(t);
    int fw, fh, lines = 0;
    int rows = t->rows - reserve > 1 ? t->rows - reserve : 1;
    pv_fit(t, frames[0]->w, frames[0]->h, t->cols, rows, &fw, &fh);
    unsigned id = t->next_id++;
    TermBuf b = {0};
    if (make_room(ctx, &b, pv_lines(t, fh)) != RS_OK)
        n = 0;
    double due = now_ms(), stop = due + PV_PLAY_SECONDS * 1000.0;
    for (int k = 0; k < n; k++) {
        bool jump = due > stop; /* played long enough: on to the last frame */
        if (k > 0 && !jump && wait_or_input(due))
            jump = true;
        int at = jump ? n - 1 : k;
        if (term_buf_str(ctx, &b, "\033[?2026h") != RS_OK ||
            pv_encode(ctx, t, frames[at], t->cols, rows, id, false, &b, &lines) != RS_OK ||
            term_buf_str(ctx, &b, "\033[?2026l") != RS_OK)
            break;
        pv_write(t->out, b.s, b.len);
        b.len = 0;
        if (at == n - 1)
            break;
        due += pv_delay_ms(delays[at]);
    }
    b.len = 0;
    if (term_buf_fmt(ctx, &b, "\033[%dB\r", lines) == RS_OK)
        pv_write(t->out, b.s, b.len);
    term_buf_free(ctx, &b);
}
