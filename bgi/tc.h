#ifndef GFX_TC_H
#define GFX_TC_H
/*
 * tc: what makes a Turbo C program behave under gfxlab as it did under DOS,
 * shared by the parts of the gfxbgi library (not a header for programs):
 *
 *   graphics.c    the BGI calls over one global screen;
 *   tc_session.c  one run: its settings (from the environment gfxcc sets),
 *                 the virtual clock, keeping every screen (NAME-1.png ...),
 *                 the animated GIF, the limits, and saving everything
 *                 whenever the program ends (return, exit, a signal);
 *   tc_console.c  text on the graphics screen (stdout, conio), NAME.txt,
 *                 stdin echoed as DOS echoes typed lines;
 *   tc_keys.c     the scripted keyboard behind getch/getche/kbhit;
 *   tc_conio.c    conio.h, dos.h and bios.h calls;
 *   tc_main.c     the main() gfxcc links in front of the program's own.
 *
 * The state of each part is one static struct: a Turbo C program has one
 * screen, one console and one keyboard. Nothing here is thread-safe.
 */
#include "image/doc.h"
#include "core/rs.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* {====== graphics.c ======} */

/* The screen (NULL outside graphics mode) and the context it lives in. */
ImgDoc *tc_screen(void);
RsCtx *tc_ctx(void);

/* {====== tc_session.c ======} */

/* Exit statuses, as gfxlab's. */
enum { TC_EXIT_LIMIT = 70, TC_EXIT_IO = 74 };

/* Start the session once (settings, stdout/stdin console, exit and signal
 * handlers); every entry point may call it. argv0 names the program when
 * GFX_TC_NAME is not set (NULL: the executable's name). */
void tc_session_start(const char *argv0);

/* The screen changed (drawing, text, palette). */
void tc_touch(void);
/* initgraph opened a screen; closegraph is about to close it (the screen
 * is kept: 0, or -1 when it could not be written). */
void tc_screen_opened(void);
int tc_screen_closing(void);
/* The whole screen is about to be cleared (cleardevice, clrscr): keep it if
 * it was drawn on and the program is not animating. */
void tc_clearing(void);

/* The virtual clock in milliseconds since the start. */
uint64_t tc_now(void);
/* delay(ms): time passes (a frame of the animation). */
void tc_delay(unsigned ms);
/* The program waits for a key until time `until`: the clock moves on and,
 * if keep, the screen is kept. */
void tc_wait_key(uint64_t until, bool keep);
/* Keep the screen now if it was drawn on (getche: after the echo). */
void tc_keep_screen(void);
/* A kbhit poll: 1 ms passes, so busy-waiting loops see time go by. */
void tc_poll(void);

/* Write everything (screens, GIF, NAME.txt) and the status; once. */
void tc_finish(void);
/* Stop the program at a limit: message on stderr, everything written,
 * exit 70. limit is a report limit name ("frames", "wall_time", ...). */
void tc_limit(const char *limit, double value, const char *fmt, ...)
    __attribute__((format(printf, 3, 4), noreturn));
/* Record an output file the library wrote (relative to the output folder). */
void tc_note_output(const char *file);
/* Path of an output file in the output folder: DIR/NAME<suffix>. */
void tc_out_path(const char *suffix, char *buf, size_t cap);
/* Real-time mode (--real-time): delays sleep. */
bool tc_real_time(void);
/* Milliseconds a program waits at a key read once the keys have run out. */
unsigned tc_key_idle(void);

/* {====== tc_console.c ======} */

/* Route stdout and stdin through the console (once). */
void tc_console_start(void);
/* Write n bytes as console output: to the real stdout (if to_stdout), to
 * NAME.txt, and drawn at the text cursor when a screen is open. conio
 * output uses textcolor/textbackground, stdio LIGHTGRAY on black. */
void tc_console_write(const char *s, size_t n, bool conio, bool to_stdout);
/* Read one line (at most n bytes) from the real stdin and echo it; the
 * number of bytes, 0 at the end of input. */
size_t tc_console_read_line(char *buf, size_t n);
/* Text typed at the keyboard and echoed (scanf input, getche). */
void tc_console_echo(const char *s, size_t n);
/* Clear the text screen and home the cursor (clrscr). */
void tc_console_clear(void);
/* Write NAME.txt (at the end). */
void tc_console_save(void);
/* The text cursor (1-based) and the text window. */
void tc_console_gotoxy(int x, int y);
int tc_console_wherex(void);
int tc_console_wherey(void);
void tc_console_window(int l, int t, int r, int b);
void tc_console_attr(int fg, int bg);
void tc_console_get_attr(int *fg, int *bg);
void tc_console_clreol(void);
void tc_console_lines(int insert);
/* Flush the real stdout (before the program ends or waits). */
void tc_console_flush(void);

/* {====== tc_keys.c ======} */

/* Load the key script (GFX_TC_KEYS text, or GFX_TC_KEYS_FILE). Returns 0,
 * or -1 with a message in err. */
int tc_keys_load(const char *text, char *err, size_t cap);
/* The next key's code and the virtual time it arrives; once the script is
 * used up, Esc at the last key's time + idle (then again each time). */
int tc_keys_peek(uint64_t *arrival);
/* Take the next key. */
int tc_keys_take(void);

#endif
