/* tc_keys: the scripted keyboard. A script is whitespace-separated tokens:
 * a single character types it; a key name (ESC, ENTER, SPACE, TAB,
 * BACKSPACE, UP, DOWN, LEFT, RIGHT, HOME, END, PGUP, PGDN, INS, DEL,
 * F1..F10, any case) types that key (the arrows and function keys as DOS
 * does: 0, then the scan code); a number with "ms" or "s" (500ms, 2s) lets
 * that much virtual time pass before the next key arrives; any other word
 * types its characters one by one. Keys before any pause are typed ahead:
 * they are there from the start. */
#include "tc.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

typedef struct Key {
    int code;          /* byte getch returns */
    uint64_t arrival;  /* virtual ms it is there */
} Key;

static struct {
    Key *keys;
    size_t n, cap, next;
    uint64_t out_base;  /* after the script: Esc comes idle ms after this */
} k;

static const struct {
    const char *name;
    int code, scan;    /* scan != 0: an extended key, 0 then scan */
} names[] = {
    {"ESC", 27, 0}, {"ESCAPE", 27, 0}, {"ENTER", 13, 0}, {"RETURN", 13, 0},
    {"SPACE", ' ', 0}, {"TAB", 9, 0}, {"BACKSPACE", 8, 0}, {"BS", 8, 0},
    {"UP", 0, 72}, {"DOWN", 0, 80}, {"LEFT", 0, 75}, {"RIGHT", 0, 77},
    {"HOME", 0, 71}, {"END", 0, 79}, {"PGUP", 0, 73}, {"PGDN", 0, 81},
    {"INS", 0, 82}, {"DEL", 0, 83}, {"F1", 0, 59}, {"F2", 0, 60}, {"F3", 0, 61},
    {"F4", 0, 62}, {"F5", 0, 63}, {"F6", 0, 64}, {"F7", 0, 65}, {"F8", 0, 66},
    {"F9", 0, 67}, {"F10", 0, 68},
};

static int push(int code, uint64_t at)
{
    if (k.n == k.cap) {
        size_t cap = k.cap ? 2 * k.cap : 64;
        Key *nk = realloc(k.keys, cap * sizeof *nk);
        if (!nk)
            return -1;
        k.keys = nk;
        k.cap = cap;
    }
    k.keys[k.n++] = (Key){code, at};
    return 0;
}

/* A pause token ("500ms", "2s", "1.5s"): its length in ms, or -1. */
static double pause_ms(const char *tok)
{
    char *end;
    double v = strtod(tok, &end);
    if (end == tok || v < 0 || !isdigit((unsigned char)tok[0]))
        return -1;
    if (strcmp(end, "ms") == 0)
        return v;
    if (strcmp(end, "s") == 0)
        return v * 1000;
    return -1;
}

static int add_token(const char *tok, uint64_t *at)
{
    double ms = strlen(tok) > 1 ? pause_ms(tok) : -1;
    if (ms >= 0) {
        if (ms > 1e12)
            return -1;
        *at += (uint64_t)ms;
        return 0;
    }
    for (size_t i = 0; strlen(tok) > 1 && i < sizeof names / sizeof names[0]; i++)
        if (strcasecmp(tok, names[i].name) == 0) {
            if (push(names[i].code, *at) != 0)
                return -1;
            return names[i].scan ? push(names[i].scan, *at) : 0;
        }
    for (const char *c = tok; *c; c++)
        if (push((unsigned char)*c, *at) != 0)
            return -1;
    return 0;
}

int tc_keys_load(const char *text, char *err, size_t cap)
{
    uint64_t at = 0;
    char tok[256];
    const char *p = text ? text : "";
    while (*p) {
        while (isspace((unsigned char)*p))
            p++;
        size_t n = 0;
        while (*p && !isspace((unsigned char)*p))
            if (n + 1 < sizeof tok)
                tok[n++] = *p++;
            else {
                snprintf(err, cap, "key script: a word longer than %zu characters",
                         sizeof tok - 1);
                return -1;
            }
        tok[n] = 0;
        if (n && add_token(tok, &at) != 0) {
            snprintf(err, cap, "key script: cannot take '%s'", tok);
            return -1;
        }
    }
    k.out_base = at; /* trailing pauses delay the first Esc */
    return 0;
}

int tc_keys_peek(uint64_t *arrival)
{
    if (k.next < k.n) {
        *arrival = k.keys[k.next].arrival;
        return k.keys[k.next].code;
    }
    *arrival = k.out_base + tc_key_idle();
    return 27;
}

int tc_keys_take(void)
{
    uint64_t at, now = tc_now();
    int c = tc_keys_peek(&at);
    if (k.next < k.n)
        k.next++;
    /* the idle wait for the next Esc starts when this key is read */
    if (k.next == k.n)
        k.out_base = at > now ? at : now;
    return c;
}
