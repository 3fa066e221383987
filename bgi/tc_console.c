/* tc_console: the text a Turbo C program writes, shown as DOS shows it on
 * the graphics screen.
 *
 * stdout is replaced by a stream whose bytes go to the real standard
 * output, to NAME.txt, and, while a screen is open, onto the screen with
 * the BIOS font at the text cursor, in the cells the BIOS uses for the
 * screen's height (cell_h: 8x16 on VGA's 480 lines, so 80 x 30 cells as in
 * mode 12h; 8x14 on EGA's 350; 8x8 below), the 8x8 glyphs stretched to the
 * cell's height: stdio text
 * LIGHTGRAY on black as the BIOS writes it, conio text (cprintf, cputs,
 * putch) in textcolor on textbackground. '\n' starts the next line, '\r'
 * goes to the line's start, '\b' back one cell, '\t' to the next multiple
 * of 8; past the last line the text window scrolls up. stdin is replaced by
 * a stream that reads one line at a time and echoes it (on the screen and
 * in NAME.txt, not on the real stdout), as DOS echoes what is typed.
 */
#define _GNU_SOURCE /* fopencookie */
#include "tc.h"

#include "bgi/font8x8.h"
#include "codec/png_io.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define TXT_MAX (4u << 20) /* NAME.txt keeps at most this much */

static struct {
    bool started;
    char out[8192];    /* pending bytes for the real stdout */
    size_t nout;
    char *txt;         /* NAME.txt */
    size_t ntxt, captxt;
    bool txt_cut;
    int col, row;      /* cursor in the window, 0-based */
    int wl, wt, wr, wb;/* text window, 1-based cells, inclusive; 0 = whole screen */
    int fg, bg;        /* conio attribute */
} con = {.fg = 7, .bg = 0};

/* {====== The real stdout and NAME.txt ======} */

static void write_all(int fd, const char *p, size_t n)
{
    while (n > 0) {
        ssize_t w = write(fd, p, n);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            return;
        p += w;
        n -= (size_t)w;
    }
}

void tc_console_flush(void)
{
    write_all(1, con.out, con.nout);
    con.nout = 0;
}

static void to_stdout(const char *s, size_t n)
{
    if (con.nout + n > sizeof con.out)
        tc_console_flush();
    if (n > sizeof con.out)
        write_all(1, s, n);
    else {
        memcpy(con.out + con.nout, s, n);
        con.nout += n;
    }
}

static void to_txt(const char *s, size_t n)
{
    if (con.ntxt + n > TXT_MAX) {
        con.txt_cut = true;
        n = TXT_MAX - con.ntxt;
    }
    if (con.ntxt + n > con.captxt) {
        size_t cap = con.captxt ? con.captxt : 4096;
        while (cap < con.ntxt + n)
            cap *= 2;
        char *t = realloc(con.txt, cap);
        if (!t)
            return;
        con.txt = t;
        con.captxt = cap;
    }
    memcpy(con.txt + con.ntxt, s, n);
    con.ntxt += n;
}

void tc_console_save(void)
{
    if (con.ntxt == 0)
        return;
    char path[4400];
    tc_out_path(".txt", path, sizeof path);
    RsCtx ctx;
    rs_ctx_init(&ctx);
    char *tmp;
    FILE *f = rs_atomic_open(&ctx, path, &tmp);
    if (!f) {
        fprintf(stderr, "%s\n", ctx.err);
        return;
    }
    bool ok = fwrite(con.txt, 1, con.ntxt, f) == con.ntxt;
    if (rs_atomic_close(&ctx, f, tmp, path, ok) == RS_OK)
        tc_note_output(strrchr(path, '/') + 1);
    else
        fprintf(stderr, "%s\n", ctx.err);
}

/* {====== The text screen ======} */

/* Height of a text cell on a screen of d's height, as the BIOS font of the
 * matching video mode: 16 lines on VGA (480), 14 on EGA (350), else 8. */
static int cell_h(const ImgDoc *d)
{
    return d->h >= 480 ? 16 : d->h >= 350 ? 14 : 8;
}

/* The window in cells: columns l..r, rows t..b, 0-based inclusive. */
static void window_cells(const ImgDoc *d, int *l, int *t, int *r, int *b)
{
    int cols = d->w / 8, rows = d->h / cell_h(d);
    *l = con.wl ? con.wl - 1 : 0;
    *t = con.wt ? con.wt - 1 : 0;
    *r = con.wr ? con.wr - 1 : cols - 1;
    *b = con.wb ? con.wb - 1 : rows - 1;
    if (*r > cols - 1)
        *r = cols - 1;
    if (*b > rows - 1)
        *b = rows - 1;
}

/* Paint cells [c0, c1] x [r0, r1] (absolute, 0-based) with colour bg. */
static void fill_cells(ImgDoc *d, int c0, int r0, int c1, int r1, int bg)
{
    RsCanvas c;
    img_doc_canvas(d, &c);
    RsPaint p = rs_paint_index(&d->pal, bg & 15, RS_OP_COPY);
    int ch = cell_h(d);
    for (int y = r0 * ch; y < (r1 + 1) * ch; y++)
        rs_span(&c, c0 * 8, (c1 + 1) * 8 - 1, y, &p);
}

/* Move the window's pixels up (insert = 0) or down by one text row from
 * row `from` (window-relative) on, blanking the row that opens. */
static void shift_rows(ImgDoc *d, int from, int down)
{
    int l, t, r, b;
    window_cells(d, &l, &t, &r, &b);
    ImgLayer *ly = d->layers[d->current];
    int ch = cell_h(d);
    int x0 = l * 8, nx = (r - l + 1) * 8, top = (t + from) * ch, bot = (b + 1) * ch;
    if (x0 + nx > d->w)
        nx = d->w - x0;
    for (int k = 0; k < bot - top - ch; k++) {
        int dst = down ? bot - 1 - k : top + k, src = down ? dst - ch : dst + ch;
        memmove(rs_px(ly->img, x0, dst), rs_px(ly->img, x0, src), (size_t)nx * 4);
        if (ly->index) /* without a plane every pixel has the same index: nothing moves */
            memmove(ly->index + (size_t)dst * d->w + x0, ly->index + (size_t)src * d->w + x0,
                    (size_t)nx);
    }
    int open = down ? t + from : b;
    fill_cells(d, l, open, r, open, 0);
}

/* Next line; 1 if the window scrolled (the screen changed). */
static int newline(ImgDoc *d)
{
    int l, t, r, b;
    con.col = 0;
    if (!d) {
        con.row++;
        return 0;
    }
    window_cells(d, &l, &t, &r, &b);
    if (t + con.row < b) {
        con.row++;
        return 0;
    }
    shift_rows(d, 0, 0);
    return 1;
}

static void put_cell(ImgDoc *d, unsigned char ch, int fg, int bg)
{
    int l, t, r, b;
    window_cells(d, &l, &t, &r, &b);
    if (l + con.col > r)
        newline(d);
    int cx = l + con.col, cy = t + con.row;
    fill_cells(d, cx, cy, cx, cy, bg);
    RsCanvas c;
    img_doc_canvas(d, &c);
    RsPaint p = rs_paint_index(&d->pal, fg & 15, RS_OP_COPY);
    char one[2] = {(char)ch, 0};
    int h = cell_h(d);
    font8x8_draw(&c, &p, (long long)cx * 8, (long long)cy * h, one, 8, h, false);
    con.col++;
}

/* Cursor movements alone leave the screen as it was (not a new screen). */
static void draw_bytes(const char *s, size_t n, int fg, int bg)
{
    ImgDoc *d = tc_screen();
    int drew = 0;
    for (size_t i = 0; i < n; i++) {
        unsigned char ch = (unsigned char)s[i];
        if (ch == '\n')
            drew |= newline(d);
        else if (ch == '\r')
            con.col = 0;
        else if (ch == '\b')
            con.col -= con.col > 0;
        else if (ch == '\t') {
            do
                if (d)
                    put_cell(d, ' ', fg, bg), drew = 1;
                else
                    con.col++;
            while (con.col % 8);
        } else if (ch == '\a')
            continue;
        else if (d)
            put_cell(d, ch, fg, bg), drew = 1;
        else
            con.col++;
    }
    if (d && drew)
        tc_touch();
}

void tc_console_write(const char *s, size_t n, bool conio, bool stdout_too)
{
    if (stdout_too)
        to_stdout(s, n);
    to_txt(s, n);
    draw_bytes(s, n, conio ? con.fg : 7, conio ? con.bg : 0);
}

void tc_console_echo(const char *s, size_t n)
{
    to_txt(s, n);
    draw_bytes(s, n, 7, 0);
}

void tc_console_clear(void)
{
    ImgDoc *d = tc_screen();
    if (d) {
        int l, t, r, b;
        window_cells(d, &l, &t, &r, &b);
        tc_clearing();
        fill_cells(d, l, t, r, b, con.wl || con.wt || con.wr || con.wb ? con.bg : 0);
    }
    con.col = con.row = 0;
}

void tc_console_gotoxy(int x, int y)
{
    ImgDoc *d = tc_screen();
    int l = 0, t = 0, r = 79, b = 24;
    if (d)
        window_cells(d, &l, &t, &r, &b);
    if (x < 1 || y < 1 || x - 1 > r - l || y - 1 > b - t)
        return; /* Turbo C ignores positions outside the window */
    con.col = x - 1;
    con.row = y - 1;
}

int tc_console_wherex(void)
{
    return con.col + 1;
}

int tc_console_wherey(void)
{
    return con.row + 1;
}

void tc_console_window(int l, int t, int r, int b)
{
    if (l < 1 || t < 1 || r < l || b < t)
        return;
    con.wl = l, con.wt = t, con.wr = r, con.wb = b;
    con.col = con.row = 0;
}

void tc_console_attr(int fg, int bg)
{
    con.fg = fg & 15;
    con.bg = bg & 7;
}

void tc_console_get_attr(int *fg, int *bg)
{
    *fg = con.fg;
    *bg = con.bg;
}

void tc_console_clreol(void)
{
    ImgDoc *d = tc_screen();
    if (!d)
        return;
    int l, t, r, b;
    window_cells(d, &l, &t, &r, &b);
    fill_cells(d, l + con.col, t + con.row, r, t + con.row, con.bg);
    tc_touch();
}

void tc_console_lines(int insert)
{
    ImgDoc *d = tc_screen();
    if (!d)
        return;
    shift_rows(d, con.row, insert);
    tc_touch();
}

/* {====== The streams ======} */

static ssize_t out_write(void *cookie, const char *buf, size_t n)
{
    (void)cookie;
    tc_console_write(buf, n, false, true);
    return (ssize_t)n;
}

size_t tc_console_read_line(char *buf, size_t n)
{
    tc_console_flush();
    size_t got = 0;
    while (got < n) {
        ssize_t r = read(0, buf + got, 1);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            break;
        if (buf[got++] == '\n')
            break;
    }
    tc_console_echo(buf, got);
    return got;
}

static ssize_t in_read(void *cookie, char *buf, size_t n)
{
    (void)cookie;
    return (ssize_t)tc_console_read_line(buf, n);
}

void tc_console_start(void)
{
    if (con.started)
        return;
    con.started = true;
    fflush(stdout);
    cookie_io_functions_t out_fns = {NULL, out_write, NULL, NULL};
    cookie_io_functions_t in_fns = {in_read, NULL, NULL, NULL};
    FILE *o = fopencookie(NULL, "w", out_fns), *i = fopencookie(NULL, "r", in_fns);
    if (o) {
        setvbuf(o, NULL, _IONBF, 0);
        stdout = o;
    }
    if (i)
        stdin = i;
}
