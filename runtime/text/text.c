/* text: FreeType fonts, layout, coverage masks, outline, shadow, BGI adapter. */
#include "text.h"

#include "core/confine.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_ADVANCES_H
#include FT_BBOX_H
#include FT_GLYPH_H
#include FT_MODULE_H
#include FT_OUTLINE_H
#include FT_STROKER_H

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#ifndef GFX_DEFAULT_FONT_DIR
#define GFX_DEFAULT_FONT_DIR "/usr/share/fonts/truetype/dejavu"
#endif

#define TXT_PI 3.14159265358979323846
#define ITALIC_SLANT 0.2 /* synthetic oblique: x += 0.2 y (about 11.3 degrees) */

/* One font file, loaded once per path. */
typedef struct TxtFile {
    char *path;          /* owned */
    unsigned char *data; /* owned file bytes (FreeType reads the face from them) */
    FT_Face face;        /* owned */
    long cap;            /* cap height in font units (top of 'H') */
} TxtFile;

struct TxtFace {
    TxtFonts *fonts; /* owner */
    char *key;       /* owned: normalised family name or the path as given */
    TxtFile *file;   /* borrowed from fonts->files */
    double slant;    /* synthetic shear x += slant * y (font units, y up) */
};

struct TxtFonts {
    RsCtx *ctx;                  /* context of the call in progress (FreeType memory) */
    bool oom;                    /* an allocation for FreeType failed in this call */
    struct FT_MemoryRec_ mem;    /* FreeType's allocator, routed to ctx */
    FT_Library lib;              /* owned */
    char *dir;                   /* owned: where family files live */
    TxtFile *files[TXT_MAX_FACES];
    int nfiles;
    TxtFace *faces[TXT_MAX_NAMES];
    int nfaces;
};

/* {====== FreeType memory through the RsCtx funnel ======} */

static void *ft_alloc(FT_Memory m, long size)
{
    TxtFonts *f = m->user;
    void *p = rs_malloc(f->ctx, (size_t)size);
    f->oom |= p == NULL;
    return p;
}

static void ft_free(FT_Memory m, void *block)
{
    TxtFonts *f = m->user;
    rs_free(f->ctx, block);
}

static void *ft_realloc(FT_Memory m, long cur_size, long new_size, void *block)
{
    TxtFonts *f = m->user;
    (void)cur_size;
    void *p = rs_realloc(f->ctx, block, (size_t)new_size);
    f->oom |= p == NULL;
    return p;
}

/* Turn a FreeType error into a reason. */
static int ft_fail(RsCtx *ctx, FT_Error err, const char *what)
{
    if (err == FT_Err_Out_Of_Memory)
        return rs_fail(ctx, "out of memory");
    return rs_fail(ctx, "%s (FreeType error %d)", what, (int)err);
}

TxtFonts *txt_fonts_new(RsCtx *ctx, const char *font_dir)
{
    TxtFonts *f = rs_calloc(ctx, 1, sizeof *f);
    if (!f)
        return NULL;
    f->ctx = ctx;
    f->mem.user = f;
    f->mem.alloc = ft_alloc;
    f->mem.free = ft_free;
    f->mem.realloc = ft_realloc;
    f->dir = rs_strdup(ctx, font_dir ? font_dir : GFX_DEFAULT_FONT_DIR);
    if (!f->dir) {
        rs_free(ctx, f);
        return NULL;
    }
    /* FT_New_Library + default modules: unlike FT_Init_FreeType this does not
     * read FREETYPE_PROPERTIES, so the environment cannot change the output */
    FT_Error err = FT_New_Library(&f->mem, &f->lib);
    if (err) {
        ft_fail(ctx, err, "cannot start FreeType");
        rs_free(ctx, f->dir);
        rs_free(ctx, f);
        return NULL;
    }
    FT_Add_Default_Modules(f->lib);
    if (f->oom || !FT_Get_Module(f->lib, "truetype") || !FT_Get_Module(f->lib, "smooth")) {
        /* FT_Add_Default_Modules reports nothing: an allocation that failed
         * meanwhile lost some module (say sfnt, which truetype needs to read
         * a face), and a missing driver means the same (or a FreeType built
         * without them) */
        rs_fail(ctx, f->oom ? "out of memory" : "FreeType lacks its TrueType or smooth module");
        txt_fonts_free(ctx, f);
        return NULL;
    }
    return f;
}

void txt_fonts_free(RsCtx *ctx, TxtFonts *fonts)
{
    if (!fonts)
        return;
    fonts->ctx = ctx;
    for (int i = 0; i < fonts->nfaces; i++) {
        rs_free(ctx, fonts->faces[i]->key);
        rs_free(ctx, fonts->faces[i]);
    }
    for (int i = 0; i < fonts->nfiles; i++) {
        FT_Done_Face(fonts->files[i]->face);
        rs_free(ctx, fonts->files[i]->data);
        rs_free(ctx, fonts->files[i]->path);
        rs_free(ctx, fonts->files[i]);
    }
    FT_Done_Library(fonts->lib);
    rs_free(ctx, fonts->dir);
    rs_free(ctx, fonts);
}

/* {====== Font files ======} */

/* Read a whole regular file into an rs_malloc'd buffer. A font file the
 * caller named (user) is read through the context's file policy
 * (core/confine.h: looked up, confined); the fonts behind the family names
 * are the system's and are read where they are. */
static unsigned char *read_file(RsCtx *ctx, const char *path, long *size, bool user)
{
    if (user) {
        size_t n = 0;
        unsigned char *buf = rs_read_file(ctx, path, (size_t)TXT_MAX_FILE, "read font file", &n);
        *size = (long)n;
        return buf;
    }
    /* only regular files: opening a FIFO could block, a device never end */
    struct stat sb;
    if (stat(path, &sb) != 0) {
        rs_fail(ctx, "cannot open font file '%s': %s", path, strerror(errno));
        return NULL;
    }
    if (!S_ISREG(sb.st_mode)) {
        rs_fail(ctx, "cannot read font file '%s': %s", path,
                S_ISDIR(sb.st_mode) ? strerror(EISDIR) : "not a regular file");
        return NULL;
    }
    if (sb.st_size > TXT_MAX_FILE) {
        rs_fail(ctx, "font file '%s' is larger than %ld MiB", path, TXT_MAX_FILE >> 20);
        return NULL;
    }
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        rs_fail(ctx, "cannot open font file '%s': %s", path, strerror(errno));
        return NULL;
    }
    long n = (long)sb.st_size;
    unsigned char *buf = rs_malloc(ctx, n > 0 ? (size_t)n : 1);
    if (buf && n > 0 && fread(buf, 1, (size_t)n, fp) != (size_t)n) {
        rs_fail(ctx, "cannot read font file '%s': %s", path,
                ferror(fp) ? strerror(errno) : "it changed while being read");
        rs_free(ctx, buf);
        buf = NULL;
    }
    fclose(fp);
    *size = n;
    return buf;
}

/* Cap height in font units: the top of 'H', else 70% of the em. */
static long measure_cap(FT_Face face)
{
    FT_UInt gi = FT_Get_Char_Index(face, 'H');
    FT_BBox bb;
    if (gi && FT_Load_Glyph(face, gi, FT_LOAD_NO_SCALE) == 0 &&
        face->glyph->format == FT_GLYPH_FORMAT_OUTLINE &&
        FT_Outline_Get_BBox(&face->glyph->outline, &bb) == 0 && bb.yMax > 0)
        return bb.yMax;
    return face->units_per_EM * 7 / 10;
}

/* Open a face from file bytes; RS_OK or RS_ERR naming the file. */
static int open_face(RsCtx *ctx, TxtFonts *fonts, TxtFile *tf, long size)
{
    FT_Error err = FT_New_Memory_Face(fonts->lib, tf->data, size, 0, &tf->face);
    if (err && fonts->oom) {
        tf->face = NULL;
        return rs_fail(ctx, "out of memory");
    }
    if (err == FT_Err_Unknown_File_Format) {
        tf->face = NULL;
        return rs_fail(ctx, "'%s' is not a font file FreeType can read", tf->path);
    }
    if (err) {
        /* a short or damaged file: some driver read past its end or a bad table */
        tf->face = NULL;
        return rs_fail(ctx, "'%s' is not a font file FreeType can read (FreeType error %d)",
                       tf->path, (int)err);
    }
    if (!FT_IS_SCALABLE(tf->face) || tf->face->units_per_EM == 0)
        return rs_fail(ctx, "font file '%s' has no scalable outlines", tf->path);
    tf->cap = measure_cap(tf->face);
    return RS_OK;
}

static void file_free(RsCtx *ctx, TxtFile *tf)
{
    if (!tf)
        return;
    if (tf->face)
        FT_Done_Face(tf->face);
    rs_free(ctx, tf->data);
    rs_free(ctx, tf->path);
    rs_free(ctx, tf);
}

/* The loaded file for path, loading it if needed. */
static TxtFile *get_file(RsCtx *ctx, TxtFonts *fonts, const char *path, bool user)
{
    for (int i = 0; i < fonts->nfiles; i++)
        if (strcmp(fonts->files[i]->path, path) == 0)
            return fonts->files[i];
    if (fonts->nfiles >= TXT_MAX_FACES) {
        rs_fail(ctx, "too many fonts loaded (at most %d files)", TXT_MAX_FACES);
        return NULL;
    }
    TxtFile *tf = rs_calloc(ctx, 1, sizeof *tf);
    if (!tf)
        return NULL;
    long size = 0;
    tf->path = rs_strdup(ctx, path);
    tf->data = tf->path ? read_file(ctx, path, &size, user) : NULL;
    if (!tf->data || open_face(ctx, fonts, tf, size) != RS_OK) {
        file_free(ctx, tf);
        return NULL;
    }
    fonts->files[fonts->nfiles++] = tf;
    return tf;
}

/* {====== Family names ======} */

typedef struct Family {
    const char *name; /* normalised */
    const char *file; /* in the font directory */
    double slant;
} Family;

static const Family families[] = {
    {"sans", "DejaVuSans.ttf", 0},          {"sans-serif", "DejaVuSans.ttf", 0},
    {"default", "DejaVuSans.ttf", 0},       {"sans-bold", "DejaVuSans-Bold.ttf", 0},
    {"bold", "DejaVuSans-Bold.ttf", 0},     {"serif", "DejaVuSerif.ttf", 0},
    {"serif-bold", "DejaVuSerif-Bold.ttf", 0}, {"mono", "DejaVuSansMono.ttf", 0},
    {"monospace", "DejaVuSansMono.ttf", 0}, {"mono-bold", "DejaVuSansMono-Bold.ttf", 0},
    {"monospace-bold", "DejaVuSansMono-Bold.ttf", 0},
    /* Borland's stroked fonts, by look */
    {"triplex", "DejaVuSerif.ttf", 0},      {"small", "DejaVuSans.ttf", 0},
    {"gothic", "DejaVuSerif-Bold.ttf", 0},  {"script", "DejaVuSerif.ttf", 0.3},
    {"simplex", "DejaVuSans.ttf", 0},       {"triplex-scr", "DejaVuSerif.ttf", ITALIC_SLANT},
    {"complex", "DejaVuSerif.ttf", 0},      {"european", "DejaVuSans-Bold.ttf", 0},
};

/* BGI font numbers 1..10 to family names. */
static const char *const bgi_families[11] = {
    NULL,     "triplex", "small",       "sans-serif", "gothic", "script",
    "simplex", "triplex-scr", "complex", "european",   "bold",
};

/* Normalise a family name: lower case, '_' and ' ' to '-', no "-font". */
static int normalise(const char *name, char *buf, size_t cap)
{
    size_t n = 0;
    for (const char *p = name; *p; p++) {
        if (n + 1 >= cap)
            return 0;
        char ch = (char)tolower((unsigned char)*p);
        buf[n++] = ch == '_' || ch == ' ' ? '-' : ch;
    }
    buf[n] = 0;
    if (n > 5 && strcmp(buf + n - 5, "-font") == 0)
        buf[n - 5] = 0;
    return 1;
}

/* Strip "-italic"/"-oblique" from key; returns 1 if it was there. */
static int strip_italic(char *key)
{
    static const char *const sfx[2] = {"-italic", "-oblique"};
    size_t n = strlen(key);
    for (int i = 0; i < 2; i++) {
        size_t k = strlen(sfx[i]);
        if (n > k && strcmp(key + n - k, sfx[i]) == 0) {
            key[n - k] = 0;
            return 1;
        }
    }
    return 0;
}

static const Family *find_family(const char *key)
{
    for (size_t i = 0; i < sizeof families / sizeof *families; i++)
        if (strcmp(families[i].name, key) == 0)
            return &families[i];
    return NULL;
}

static int is_path(const char *name)
{
    return strchr(name, '/') != NULL || strchr(name, '.') != NULL;
}

/* Make and register a face for key over file tf. */
static TxtFace *add_face(RsCtx *ctx, TxtFonts *fonts, const char *key, TxtFile *tf, double slant)
{
    if (fonts->nfaces >= TXT_MAX_NAMES) {
        rs_fail(ctx, "too many font names in use (at most %d)", TXT_MAX_NAMES);
        return NULL;
    }
    TxtFace *fc = rs_calloc(ctx, 1, sizeof *fc);
    if (!fc)
        return NULL;
    fc->key = rs_strdup(ctx, key);
    if (!fc->key) {
        rs_free(ctx, fc);
        return NULL;
    }
    fc->fonts = fonts;
    fc->file = tf;
    fc->slant = slant;
    fonts->faces[fonts->nfaces++] = fc;
    return fc;
}

/* Resolve a family key to a path and slant; RS_ERR for unknown names. */
static int family_path(RsCtx *ctx, TxtFonts *fonts, const char *name, const char *key,
                       char *path, size_t cap, double *slant)
{
    char base[64];
    snprintf(base, sizeof base, "%s", key);
    int italic = strip_italic(base);
    const Family *fam = find_family(base);
    if (!fam)
        return rs_fail(ctx,
                       "unknown font family '%.60s' (use sans, serif, mono, sans-bold, "
                       "serif-bold, mono-bold, an -italic of these, a BGI font name, or a "
                       "font file path)",
                       name);
    if ((size_t)snprintf(path, cap, "%s/%s", fonts->dir, fam->file) >= cap)
        return rs_fail(ctx, "font directory name is too long");
    *slant = fam->slant + (italic ? ITALIC_SLANT : 0.0);
    return RS_OK;
}

TxtFace *txt_font(RsCtx *ctx, TxtFonts *fonts, const char *name)
{
    fonts->ctx = ctx;
    fonts->oom = false;
    char key[64], path[4096];
    double slant = 0.0;
    if (!name || !*name) {
        rs_fail(ctx, "empty font name");
        return NULL;
    }
    if (is_path(name)) {
        if (strlen(name) >= sizeof path) {
            rs_fail(ctx, "font file name is too long");
            return NULL;
        }
        snprintf(path, sizeof path, "%s", name);
    } else if (!normalise(name, key, sizeof key)) {
        rs_fail(ctx, "unknown font family '%.60s'", name);
        return NULL;
    }
    const char *k = is_path(name) ? path : key;
    for (int i = 0; i < fonts->nfaces; i++)
        if (strcmp(fonts->faces[i]->key, k) == 0)
            return fonts->faces[i];
    if (!is_path(name) && family_path(ctx, fonts, name, key, path, sizeof path, &slant) != RS_OK)
        return NULL;
    TxtFile *tf = get_file(ctx, fonts, path, is_path(name));
    return tf ? add_face(ctx, fonts, k, tf, slant) : NULL;
}

TxtFace *txt_font_bgi(RsCtx *ctx, TxtFonts *fonts, int bgi_font)
{
    if (bgi_font < 1 || bgi_font > 10) {
        rs_fail(ctx, "BGI font %d has no outline font (1..10 are the stroked fonts)", bgi_font);
        return NULL;
    }
    return txt_font(ctx, fonts, bgi_families[bgi_font]);
}

const char *txt_face_family(const TxtFace *face)
{
    const char *s = face->file->face->family_name;
    return s ? s : "";
}

const char *txt_face_style(const TxtFace *face)
{
    const char *s = face->file->face->style_name;
    return s ? s : "";
}

/* {====== Styles ======} */

void txt_style_init(TxtStyle *st, TxtFace *face, double size, RsPaint paint)
{
    static const uint8_t black[4] = {0, 0, 0, 255};
    memset(st, 0, sizeof *st);
    st->face = face;
    st->size = size;
    st->paint = paint;
    st->halign = TXT_LEFT;
    st->valign = TXT_BASELINE;
    st->line_spacing = 1.0;
    st->xscale = 1.0;
    st->xform[0] = st->xform[3] = 1.0;
    st->kerning = true;
    st->antialias = true;
    st->outline_paint = rs_paint_rgba(black, RS_OP_COPY);
    st->shadow_dx = 2.0;
    st->shadow_dy = 2.0;
    st->shadow_paint = st->outline_paint;
}

/* Is v finite and within [lo, hi]? */
static int in_range(double v, double lo, double hi)
{
    return isfinite(v) && v >= lo && v <= hi;
}

int txt_style_check(RsCtx *ctx, const TxtStyle *st)
{
    if (!st->face)
        return rs_fail(ctx, "text style has no font");
    if (!in_range(st->size, 0.0, TXT_MAX_SIZE) || st->size == 0.0)
        return rs_fail(ctx, "text size must be more than 0 and at most %g pixels (got %g)",
                       TXT_MAX_SIZE, st->size);
    if ((unsigned)st->halign > TXT_RIGHT || (unsigned)st->valign > TXT_BOTTOM)
        return rs_fail(ctx, "bad text alignment (%d, %d)", (int)st->halign, (int)st->valign);
    if (!in_range(st->angle, -1e9, 1e9))
        return rs_fail(ctx, "text angle must be a finite number (got %g)", st->angle);
    if (!in_range(st->spacing, -TXT_MAX_SIZE, TXT_MAX_SIZE))
        return rs_fail(ctx, "letter spacing must be within +-%g pixels (got %g)", TXT_MAX_SIZE,
                       st->spacing);
    if (!in_range(st->line_spacing, 0.0, 100.0))
        return rs_fail(ctx, "line spacing must be between 0 and 100 (got %g)", st->line_spacing);
    if (!in_range(st->xscale, 0.0, 16.0) || st->xscale == 0.0)
        return rs_fail(ctx, "text xscale must be more than 0 and at most 16 (got %g)",
                       st->xscale);
    for (int i = 0; i < 4; i++)
        if (!in_range(st->xform[i], -16.0, 16.0))
            return rs_fail(ctx, "text transform entries must be within +-16 (got %g)",
                           st->xform[i]);
    if (!in_range(st->outline, 0.0, 256.0))
        return rs_fail(ctx, "outline width must be between 0 and 256 pixels (got %g)",
                       st->outline);
    if (st->shadow && (!in_range(st->shadow_dx, -16384, 16384) ||
                       !in_range(st->shadow_dy, -16384, 16384)))
        return rs_fail(ctx, "shadow offset must be within +-16384 pixels (got %g, %g)",
                       st->shadow_dx, st->shadow_dy);
    if (st->shadow && !in_range(st->shadow_blur, 0.0, 256.0))
        return rs_fail(ctx, "shadow blur must be between 0 and 256 pixels (got %g)",
                       st->shadow_blur);
    return RS_OK;
}

/* {====== UTF-8 ======} */

/* Decode one code point at *ps and advance; a malformed sequence (overlong,
 * surrogate, beyond U+10FFFF, truncated, stray continuation byte) yields
 * U+FFFD and consumes one byte. */
static uint32_t utf8_next(const unsigned char **ps)
{
    const unsigned char *s = *ps;
    uint32_t c = s[0];
    int n;
    uint32_t lo = 0x80, hi = 0xBF; /* allowed range of the second byte */
    if (c < 0x80) {
        *ps = s + 1;
        return c;
    }
    if (c >= 0xC2 && c <= 0xDF)
        n = 1, c &= 0x1F;
    else if (c >= 0xE0 && c <= 0xEF)
        n = 2, c &= 0x0F, lo = c == 0 ? 0xA0 : 0x80, hi = c == 0x0D ? 0x9F : 0xBF;
    else if (c >= 0xF0 && c <= 0xF4)
        n = 3, c &= 0x07, lo = c == 0 ? 0x90 : 0x80, hi = c == 4 ? 0x8F : 0xBF;
    else {
        *ps = s + 1;
        return 0xFFFD;
    }
    for (int i = 1; i <= n; i++) {
        uint32_t b = s[i];
        if (b < (i == 1 ? lo : 0x80) || b > (i == 1 ? hi : 0xBF)) {
            *ps = s + 1;
            return 0xFFFD;
        }
        c = (c << 6) | (b & 0x3F);
    }
    *ps = s + n + 1;
    return c;
}

/* {====== Layout ======}
 * Text space: pixels, x along the line, y down, origin at the anchor before
 * rotation. Glyph i sits at (line_x[line] + x, base_y + line * line_height).
 * Pen positions are exact: x = sx * U + k * spacing, with U the integer sum
 * of advances and kerning in font units and k the character's index. */

typedef struct LGlyph {
    FT_UInt gi; /* glyph index */
    int line;   /* line number from 0 */
    double x;   /* pen x within the line */
} LGlyph;

typedef struct Layout {
    LGlyph *g;        /* owned, n entries */
    size_t n;         /* glyphs placed (control characters excluded) */
    double *lw;       /* owned: advance width of each line */
    int nlines;       /* number of lines */
    double sx, sy;    /* font units to pixels, horizontally (with xscale) and vertically */
    double asc, desc; /* ascent and descent in pixels */
    double lh;        /* line height in pixels (with line_spacing) */
    double last_adv;  /* pen advance of the last line */
    double base_y;    /* baseline of line 0 relative to the anchor */
    double m[4];      /* text space to screen offsets: xform times the rotation,
                         x' = m[0] x + m[2] y, y' = m[1] x + m[3] y */
} Layout;

static void layout_free(RsCtx *ctx, Layout *L)
{
    rs_free(ctx, L->g);
    rs_free(ctx, L->lw);
}

/* cos and sin of an angle in degrees, exact at multiples of 90. */
static void rot(double deg, double *c, double *s)
{
    double a = fmod(deg, 360.0);
    if (a < 0)
        a += 360.0;
    if (a == 0.0 || a == 90.0 || a == 180.0 || a == 270.0) {
        static const double cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
        *c = cs[(int)(a / 90.0)][0];
        *s = cs[(int)(a / 90.0)][1];
        return;
    }
    *c = cos(a * TXT_PI / 180.0);
    *s = sin(a * TXT_PI / 180.0);
}

/* Advance of glyph gi in font units. */
static int glyph_advance(RsCtx *ctx, FT_Face face, FT_UInt gi, long *adv)
{
    FT_Fixed a = 0;
    FT_Error err = FT_Get_Advance(face, gi, FT_LOAD_NO_SCALE, &a);
    if (err)
        return ft_fail(ctx, err, "cannot read a glyph advance");
    *adv = (long)a;
    return RS_OK;
}

/* State of the line being laid out. */
typedef struct LineState {
    long long units; /* advances and kerning so far, font units */
    int count;       /* characters placed on the line */
    FT_UInt prev;    /* previous glyph for kerning, 0 = none */
} LineState;

static void end_line(Layout *L, const TxtStyle *st, LineState *ls, int line)
{
    double w = L->sx * (double)ls->units;
    L->lw[line] = ls->count > 0 ? w + (ls->count - 1) * st->spacing : 0.0;
    L->last_adv = ls->count > 0 ? w + ls->count * st->spacing : 0.0;
    memset(ls, 0, sizeof *ls);
}

/* Place one code point on the current line. */
static int place(RsCtx *ctx, Layout *L, const TxtStyle *st, LineState *ls, uint32_t cp, int line)
{
    FT_Face face = st->face->file->face;
    int tab = cp == '\t';
    FT_UInt gi = FT_Get_Char_Index(face, tab ? ' ' : cp);
    long adv = 0;
    if (glyph_advance(ctx, face, gi, &adv) != RS_OK)
        return RS_ERR;
    if (tab)
        adv *= 4;
    if (st->kerning && ls->prev && gi && FT_HAS_KERNING(face)) {
        FT_Vector kv = {0, 0};
        if (FT_Get_Kerning(face, ls->prev, gi, FT_KERNING_UNSCALED, &kv) == 0)
            ls->units += kv.x;
    }
    LGlyph *g = &L->g[L->n++];
    g->gi = gi; /* a tab is a wide space */
    g->line = line;
    g->x = L->sx * (double)ls->units + ls->count * st->spacing;
    ls->units += adv;
    ls->count++;
    ls->prev = gi;
    return RS_OK;
}

/* Font metrics, alignment of line 0, and rotation. */
static void layout_frame(Layout *L, const TxtStyle *st)
{
    FT_Face face = st->face->file->face;
    double scale = st->size / face->units_per_EM;
    L->sx = scale * st->xscale;
    L->sy = scale;
    L->asc = face->ascender * scale;
    L->desc = -face->descender * scale;
    L->lh = face->height * scale * st->line_spacing;
    double h = L->asc + L->desc + (L->nlines - 1) * L->lh;
    switch (st->valign) {
    case TXT_TOP: L->base_y = L->asc; break;
    case TXT_MIDDLE: L->base_y = L->asc - h / 2.0; break;
    case TXT_BOTTOM: L->base_y = L->asc - h; break;
    default: L->base_y = 0.0; break;
    }
    /* rotation CCW on screen (y down): x' = c x + s y, y' = -s x + c y */
    double c, s;
    rot(st->angle, &c, &s);
    const double *a = st->xform;
    L->m[0] = a[0] * c - a[2] * s;
    L->m[1] = a[1] * c - a[3] * s;
    L->m[2] = a[0] * s + a[2] * c;
    L->m[3] = a[1] * s + a[3] * c;
}

/* Lay s out; RS_OK or RS_ERR/RS_STOP (L is then freed). */
static int layout(RsCtx *ctx, const char *s, const TxtStyle *st, Layout *L)
{
    memset(L, 0, sizeof *L);
    if (txt_style_check(ctx, st) != RS_OK)
        return RS_ERR;
    size_t len = strlen(s);
    L->nlines = 1;
    for (size_t i = 0; i < len; i++)
        if (s[i] == '\n' && L->nlines < INT32_MAX)
            L->nlines++;
    L->g = rs_calloc(ctx, len ? len : 1, sizeof *L->g);
    L->lw = L->g ? rs_calloc(ctx, (size_t)L->nlines, sizeof *L->lw) : NULL;
    if (!L->lw) {
        layout_free(ctx, L);
        return RS_ERR;
    }
    layout_frame(L, st);
    LineState ls = {0, 0, 0};
    int line = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p;) {
        uint32_t cp = utf8_next(&p);
        if (cp == '\n')
            end_line(L, st, &ls, line++);
        else if ((cp >= 0x20 && cp != 0x7F) || cp == '\t') {
            int rc = place(ctx, L, st, &ls, cp, line);
            if (rc == RS_OK)
                rc = rs_tick(ctx, 16);
            if (rc != RS_OK) {
                layout_free(ctx, L);
                return rc;
            }
        }
    }
    end_line(L, st, &ls, line);
    return RS_OK;
}

/* Screen position of glyph i's origin for anchor (ax, ay). */
static void glyph_origin(const Layout *L, const TxtStyle *st, size_t i, double ax, double ay,
                         double *ox, double *oy)
{
    const LGlyph *g = &L->g[i];
    double w = L->lw[g->line];
    double lx = st->halign == TXT_CENTER ? -w / 2.0 : st->halign == TXT_RIGHT ? -w : 0.0;
    double tx = lx + g->x, ty = L->base_y + g->line * L->lh;
    *ox = ax + L->m[0] * tx + L->m[2] * ty;
    *oy = ay + L->m[1] * tx + L->m[3] * ty;
}

/* {====== Glyph outlines ======} */

/* Load glyph gi unscaled and place it with its origin at screen (ox, oy):
 * a point p of the outline (font units, y up) goes to text-space offset
 * (sx (p.x + slant p.y), -sy p.y), rotated, and is stored in 26.6 relative
 * to the pixel corner (fx0, fy0) with y up: X = (x - fx0) 64, Y = (fy0 - y) 64.
 * *out is NULL for a glyph without an outline. */
static int glyph_outline(RsCtx *ctx, const Layout *L, const TxtStyle *st, FT_UInt gi, double ox,
                         double oy, double fx0, double fy0, FT_Glyph *out)
{
    FT_Face face = st->face->file->face;
    *out = NULL;
    FT_Error err = FT_Load_Glyph(face, gi, FT_LOAD_NO_SCALE);
    if (!err && (face->glyph->format != FT_GLYPH_FORMAT_OUTLINE ||
                 face->glyph->outline.n_points == 0))
        return RS_OK;
    if (!err)
        err = FT_Get_Glyph(face->glyph, out);
    if (err) {
        *out = NULL;
        return ft_fail(ctx, err, "cannot load a glyph");
    }
    FT_Outline *o = &((FT_OutlineGlyph)*out)->outline;
    double sl = st->face->slant;
    for (int k = 0; k < o->n_points; k++) {
        double px = (double)o->points[k].x, py = (double)o->points[k].y;
        double dx = L->sx * (px + sl * py), dy = -L->sy * py;
        double x = ox + L->m[0] * dx + L->m[2] * dy, y = oy + L->m[1] * dx + L->m[3] * dy;
        o->points[k].x = (FT_Pos)floor((x - fx0) * 64.0 + 0.5);
        o->points[k].y = (FT_Pos)floor((fy0 - y) * 64.0 + 0.5);
    }
    return RS_OK;
}

/* Screen bounding box of one glyph's outline. */
typedef struct Box {
    double x0, y0, x1, y1; /* extent in pixels */
    bool ink;              /* false: nothing to draw */
} Box;

/* Box of every glyph for anchor (ax, ay). */
static int glyph_boxes(RsCtx *ctx, const Layout *L, const TxtStyle *st, double ax, double ay,
                       Box *boxes)
{
    for (size_t i = 0; i < L->n; i++) {
        double ox, oy;
        glyph_origin(L, st, i, ax, ay, &ox, &oy);
        double fx0 = floor(ox), fy0 = floor(oy);
        FT_Glyph g;
        memset(&boxes[i], 0, sizeof boxes[i]);
        if (glyph_outline(ctx, L, st, L->g[i].gi, ox, oy, fx0, fy0, &g) != RS_OK)
            return RS_ERR;
        if (!g)
            continue;
        FT_BBox bb;
        FT_Outline_Get_BBox(&((FT_OutlineGlyph)g)->outline, &bb);
        FT_Done_Glyph(g);
        boxes[i].x0 = fx0 + bb.xMin / 64.0;
        boxes[i].x1 = fx0 + bb.xMax / 64.0;
        boxes[i].y0 = fy0 - bb.yMax / 64.0;
        boxes[i].y1 = fy0 - bb.yMin / 64.0;
        boxes[i].ink = true;
        if (rs_tick(ctx, 64) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

/* Layout and boxes together, freed together. */
typedef struct Placed {
    Layout L;   /* the layout */
    Box *boxes; /* owned, L.n entries */
} Placed;

static void placed_free(RsCtx *ctx, Placed *P)
{
    layout_free(ctx, &P->L);
    rs_free(ctx, P->boxes);
}

static int place_text(RsCtx *ctx, const char *s, const TxtStyle *st, double ax, double ay,
                      Placed *P)
{
    P->boxes = NULL;
    if (!s)
        return rs_fail(ctx, "no text string");
    if (st->face) {
        st->face->fonts->ctx = ctx;
        st->face->fonts->oom = false;
    }
    int rc = layout(ctx, s, st, &P->L);
    if (rc != RS_OK)
        return rc;
    P->boxes = rs_calloc(ctx, P->L.n ? P->L.n : 1, sizeof *P->boxes);
    rc = P->boxes ? glyph_boxes(ctx, &P->L, st, ax, ay, P->boxes) : RS_ERR;
    if (rc != RS_OK)
        placed_free(ctx, P);
    return rc;
}

/* Union of the glyph boxes grown by pad; false if there is no ink. */
static bool ink_union(const Placed *P, double pad, Box *u)
{
    memset(u, 0, sizeof *u);
    for (size_t i = 0; i < P->L.n; i++) {
        const Box *b = &P->boxes[i];
        if (!b->ink)
            continue;
        if (!u->ink) {
            *u = *b;
            continue;
        }
        u->x0 = fmin(u->x0, b->x0);
        u->y0 = fmin(u->y0, b->y0);
        u->x1 = fmax(u->x1, b->x1);
        u->y1 = fmax(u->y1, b->y1);
    }
    if (u->ink) {
        u->x0 -= pad;
        u->y0 -= pad;
        u->x1 += pad;
        u->y1 += pad;
    }
    return u->ink;
}

int txt_measure(RsCtx *ctx, const char *s, const TxtStyle *st, TxtMetrics *m)
{
    Placed P;
    memset(m, 0, sizeof *m);
    int rc = place_text(ctx, s, st, 0.0, 0.0, &P);
    if (rc != RS_OK)
        return rc;
    const Layout *L = &P.L;
    for (int i = 0; i < L->nlines; i++)
        m->width = fmax(m->width, L->lw[i]);
    m->ascent = L->asc;
    m->descent = L->desc;
    m->line_height = L->lh;
    m->height = L->asc + L->desc + (L->nlines - 1) * L->lh;
    m->advance = L->last_adv;
    m->lines = L->nlines;
    Box u;
    if (ink_union(&P, st->outline, &u)) {
        m->ink = true;
        m->x0 = u.x0;
        m->y0 = u.y0;
        m->x1 = u.x1;
        m->y1 = u.y1;
    }
    placed_free(ctx, &P);
    return RS_OK;
}

/* {====== Coverage masks ======} */

/* 8-bit coverage over the pixel rectangle (x0, y0, w, h). */
typedef struct Mask {
    int x0, y0, w, h; /* where it lies on the canvas */
    uint8_t *cov;     /* owned, w*h, row-major */
} Mask;

static int mask_new(RsCtx *ctx, Mask *m, int x0, int y0, int w, int h)
{
    size_t n;
    m->x0 = x0;
    m->y0 = y0;
    m->w = w;
    m->h = h;
    m->cov = NULL;
    if (!rs_mul2((size_t)w, (size_t)h, &n) || n > RS_MAX_BYTES)
        return rs_fail(ctx, "text area %dx%d is too large", w, h);
    m->cov = rs_calloc(ctx, n, 1);
    return m->cov ? RS_OK : RS_ERR;
}

/* FreeType span callback: merge coverage into the mask (union a + b - ab). */
static void mask_spans(int y, int count, const FT_Span *spans, void *user)
{
    Mask *m = user;
    int row = m->h - 1 - y; /* FreeType rows count upwards from the mask's bottom */
    if (row < 0 || row >= m->h)
        return;
    uint8_t *r = m->cov + (size_t)row * (size_t)m->w;
    for (int i = 0; i < count; i++) {
        int x = spans[i].x, end = x + spans[i].len, b = spans[i].coverage;
        for (x = x < 0 ? 0 : x; x < end && x < m->w; x++)
            r[x] = (uint8_t)(r[x] + b - (r[x] * b + 127) / 255);
    }
}

/* Rasterise an outline placed relative to the mask's bottom-left corner. */
static int mask_render(RsCtx *ctx, FT_Library lib, Mask *m, FT_Outline *o)
{
    FT_Raster_Params rp;
    memset(&rp, 0, sizeof rp);
    rp.source = o;
    rp.flags = FT_RASTER_FLAG_AA | FT_RASTER_FLAG_DIRECT | FT_RASTER_FLAG_CLIP;
    rp.gray_spans = mask_spans;
    rp.user = m;
    rp.clip_box.xMin = 0;
    rp.clip_box.yMin = 0;
    rp.clip_box.xMax = m->w;
    rp.clip_box.yMax = m->h;
    FT_Error err = FT_Outline_Render(lib, o, &rp);
    return err ? ft_fail(ctx, err, "cannot rasterise a glyph") : RS_OK;
}

/* One pass of a box filter of radius k along a line of n samples. */
static void box_line(uint8_t *p, size_t step, int n, int k, uint8_t *tmp)
{
    for (int i = 0; i < n; i++)
        tmp[i] = p[(size_t)i * step];
    int wsize = 2 * k + 1;
    long sum = 0;
    for (int i = 0; i < k && i < n; i++)
        sum += tmp[i];
    for (int i = 0; i < n; i++) {
        if (i + k < n)
            sum += tmp[i + k];
        if (i - k - 1 >= 0)
            sum -= tmp[i - k - 1];
        p[(size_t)i * step] = (uint8_t)((sum + wsize / 2) / wsize);
    }
}

/* Three box passes of radius k each way approximate a Gaussian blur: each
 * pass adds variance ((2k+1)^2 - 1) / 12, so sigma^2 = k (k + 1). */
static int mask_blur(RsCtx *ctx, Mask *m, int k)
{
    if (k <= 0)
        return RS_OK;
    uint8_t *tmp = rs_malloc(ctx, (size_t)(m->w > m->h ? m->w : m->h));
    if (!tmp)
        return RS_ERR;
    int rc = RS_OK;
    for (int pass = 0; pass < 3 && rc == RS_OK; pass++) {
        for (int y = 0; y < m->h; y++)
            box_line(m->cov + (size_t)y * m->w, 1, m->w, k, tmp);
        for (int x = 0; x < m->w; x++)
            box_line(m->cov + x, (size_t)m->w, m->h, k, tmp);
        rc = rs_tick(ctx, (uint64_t)m->w * (uint64_t)m->h * 2);
    }
    rs_free(ctx, tmp);
    return rc;
}

/* Write the mask onto the canvas with paint p (threshold 50% unless aa). */
static int mask_plot(RsCtx *ctx, RsCanvas *c, const Mask *m, const RsPaint *p, bool aa)
{
    for (int r = 0; r < m->h; r++) {
        const uint8_t *row = m->cov + (size_t)r * m->w;
        for (int x = 0; x < m->w; x++) {
            int v = row[x];
            if (!aa)
                v = v >= 128 ? 255 : 0;
            if (v)
                rs_plot_cov(c, m->x0 + x, m->y0 + r, p, v);
        }
        if (rs_tick(ctx, (uint64_t)m->w) != RS_OK)
            return RS_STOP;
    }
    return RS_OK;
}

/* {====== Drawing ======} */

/* A drawing pass: the text (and its outline) or its shadow. */
typedef struct Pass {
    double dx, dy; /* offset of the anchor (shadow offset, or 0) */
    int margin;    /* extra pixels around the ink (blur reach) */
    bool shadow;   /* one mask for fill and outline together */
} Pass;

/* The pixel rectangle a pass needs: ink + outline + margin, within the
 * clip grown by the margin. false if it is empty. */
static bool pass_region(const Placed *P, const TxtStyle *st, const RsCanvas *c,
                        const Pass *ps, int *x0, int *y0, int *w, int *h)
{
    Box u;
    if (!ink_union(P, st->outline + ps->margin + 1.0, &u))
        return false;
    double cx0 = (double)c->cx0 - ps->margin, cy0 = (double)c->cy0 - ps->margin;
    double cx1 = (double)c->cx1 + 1 + ps->margin, cy1 = (double)c->cy1 + 1 + ps->margin;
    double rx0 = fmax(floor(u.x0 + ps->dx), cx0), ry0 = fmax(floor(u.y0 + ps->dy), cy0);
    double rx1 = fmin(ceil(u.x1 + ps->dx), cx1), ry1 = fmin(ceil(u.y1 + ps->dy), cy1);
    if (!(rx1 > rx0 && ry1 > ry0))
        return false;
    *x0 = (int)rx0;
    *y0 = (int)ry0;
    *w = (int)(rx1 - rx0);
    *h = (int)(ry1 - ry0);
    return true;
}

/* Does glyph box b (grown by pad, shifted by the pass) touch mask m? */
static bool box_hits(const Box *b, const Pass *ps, double pad, const Mask *m)
{
    return b->ink && b->x1 + ps->dx + pad >= m->x0 && b->x0 + ps->dx - pad <= m->x0 + m->w &&
           b->y1 + ps->dy + pad >= m->y0 && b->y0 + ps->dy - pad <= m->y0 + m->h;
}

/* Render glyph i into the fill mask and, stroked, into the outline mask. */
static int render_glyph(RsCtx *ctx, const Placed *P, const TxtStyle *st, size_t i, double ax,
                        double ay, Mask *fill, Mask *line, FT_Stroker stroker)
{
    FT_Library lib = st->face->fonts->lib;
    double ox, oy;
    glyph_origin(&P->L, st, i, ax, ay, &ox, &oy);
    FT_Glyph g;
    int rc = glyph_outline(ctx, &P->L, st, P->L.g[i].gi, ox, oy, fill->x0,
                           (double)fill->y0 + fill->h, &g);
    if (rc != RS_OK || !g)
        return rc;
    rc = mask_render(ctx, lib, fill, &((FT_OutlineGlyph)g)->outline);
    if (rc == RS_OK && stroker) {
        FT_Error err = FT_Glyph_Stroke(&g, stroker, 1);
        if (err)
            rc = ft_fail(ctx, err, "cannot stroke a glyph outline");
        else
            rc = mask_render(ctx, lib, line, &((FT_OutlineGlyph)g)->outline);
    }
    FT_Done_Glyph(g);
    if (rc == RS_OK)
        rc = rs_tick(ctx, (uint64_t)(P->boxes[i].x1 - P->boxes[i].x0 + 1) *
                              (uint64_t)(P->boxes[i].y1 - P->boxes[i].y0 + 1));
    return rc;
}

static int make_stroker(RsCtx *ctx, const TxtStyle *st, FT_Stroker *out)
{
    *out = NULL;
    if (st->outline <= 0.0)
        return RS_OK;
    FT_Error err = FT_Stroker_New(st->face->fonts->lib, out);
    if (err) {
        *out = NULL;
        return ft_fail(ctx, err, "cannot make an outline stroker");
    }
    FT_Stroker_Set(*out, (FT_Fixed)floor(st->outline * 64.0 + 0.5), FT_STROKER_LINECAP_ROUND,
                   FT_STROKER_LINEJOIN_ROUND, 0);
    return RS_OK;
}

/* Render every glyph of the pass into fill (and line) masks. */
static int render_pass(RsCtx *ctx, const Placed *P, const TxtStyle *st, double ax, double ay,
                       const Pass *ps, Mask *fill, Mask *line)
{
    FT_Stroker stroker;
    int rc = make_stroker(ctx, st, &stroker);
    for (size_t i = 0; i < P->L.n && rc == RS_OK; i++)
        if (box_hits(&P->boxes[i], ps, st->outline + 1.0, fill))
            rc = render_glyph(ctx, P, st, i, ax + ps->dx, ay + ps->dy, fill, line, stroker);
    if (stroker)
        FT_Stroker_Done(stroker);
    return rc;
}

/* Box radius k for a blur sigma: the nearest integer to the root of
 * k (k + 1) = sigma^2, i.e. round(sqrt(sigma^2 + 1/4) - 1/2). */
static int blur_radius(double sigma)
{
    if (sigma <= 0.0)
        return 0;
    return (int)floor(sqrt(sigma * sigma + 0.25));
}

/* Shadow pass: fill and outline coverage, blurred, in the shadow colour. */
static int draw_shadow(RsCtx *ctx, RsCanvas *c, const Placed *P, const TxtStyle *st, double ax,
                       double ay)
{
    int k = blur_radius(st->shadow_blur);
    Pass ps = {st->shadow_dx, st->shadow_dy, 3 * k, true};
    Mask m;
    int x0, y0, w, h;
    if (!pass_region(P, st, c, &ps, &x0, &y0, &w, &h))
        return RS_OK;
    if (mask_new(ctx, &m, x0, y0, w, h) != RS_OK)
        return RS_ERR;
    int rc = render_pass(ctx, P, st, ax, ay, &ps, &m, &m);
    if (rc == RS_OK)
        rc = mask_blur(ctx, &m, k);
    if (rc == RS_OK)
        rc = mask_plot(ctx, c, &m, &st->shadow_paint, st->antialias);
    rs_free(ctx, m.cov);
    return rc;
}

/* Main pass: the outline under the fill. */
static int draw_main(RsCtx *ctx, RsCanvas *c, const Placed *P, const TxtStyle *st, double ax,
                     double ay)
{
    Pass ps = {0.0, 0.0, 0, false};
    Mask fill, line = {0, 0, 0, 0, NULL};
    int x0, y0, w, h;
    if (!pass_region(P, st, c, &ps, &x0, &y0, &w, &h))
        return RS_OK;
    if (mask_new(ctx, &fill, x0, y0, w, h) != RS_OK)
        return RS_ERR;
    int rc = st->outline > 0.0 ? mask_new(ctx, &line, x0, y0, w, h) : RS_OK;
    if (rc == RS_OK)
        rc = render_pass(ctx, P, st, ax, ay, &ps, &fill, &line);
    if (rc == RS_OK && line.cov)
        rc = mask_plot(ctx, c, &line, &st->outline_paint, st->antialias);
    if (rc == RS_OK)
        rc = mask_plot(ctx, c, &fill, &st->paint, st->antialias);
    rs_free(ctx, fill.cov);
    rs_free(ctx, line.cov);
    return rc;
}

int txt_draw(RsCtx *ctx, RsCanvas *c, double x, double y, const char *s, const TxtStyle *st)
{
    if (!isfinite(x) || !isfinite(y) || fabs(x) > 1e9 || fabs(y) > 1e9)
        return rs_fail(ctx, "text position (%g, %g) is not a finite coordinate", x, y);
    Placed P;
    int rc = place_text(ctx, s, st, x, y, &P);
    if (rc != RS_OK)
        return rc;
    if (st->shadow)
        rc = draw_shadow(ctx, c, &P, st, x, y);
    if (rc == RS_OK)
        rc = draw_main(ctx, c, &P, st, x, y);
    placed_free(ctx, &P);
    return rc;
}

/* {====== BGI stroked fonts ======} */

enum { BGI_SMALL_FONT = 2, BGI_VERT_DIR = 1 };

/* textheight per charsize 1..10 (SDL_bgi's measurements of Borland's fonts). */
static const int bgi_height_triplex[10] = {18, 20, 23, 31, 41, 51, 62, 77, 93, 124};
static const int bgi_height_small[10] = {5, 6, 6, 9, 12, 15, 18, 22, 27, 36};

static int bgi_check(RsCtx *ctx, const TxtBgiText *t)
{
    if (t->font < 1 || t->font > 10)
        return rs_fail(ctx, "BGI font %d has no outline font (1..10 are the stroked fonts)",
                       t->font);
    if (t->direction != 0 && t->direction != BGI_VERT_DIR)
        return rs_fail(ctx, "BGI text direction %d is neither HORIZ_DIR nor VERT_DIR",
                       t->direction);
    if (t->charsize < 0 || t->charsize > 10)
        return rs_fail(ctx, "BGI charsize %d is out of range 0..10", t->charsize);
    if (t->horiz < 0 || t->horiz > 2 || t->vert < 0 || t->vert > 2)
        return rs_fail(ctx, "BGI text justification (%d, %d) is out of range 0..2", t->horiz,
                       t->vert);
    return RS_OK;
}

/* A user ratio a/b, or 1 when either is not positive. */
static double bgi_ratio(int a, int b)
{
    return a > 0 && b > 0 ? (double)a / b : 1.0;
}

/* textheight in (fractional) pixels and the horizontal stretch. */
static void bgi_size(const TxtBgiText *t, double *height, double *xs)
{
    const int *tab = t->font == BGI_SMALL_FONT ? bgi_height_small : bgi_height_triplex;
    if (t->charsize == 0) {
        double ry = bgi_ratio(t->my, t->dy), rx = bgi_ratio(t->mx, t->dx);
        *height = tab[3] * ry;
        *xs = rx / ry;
        return;
    }
    *height = tab[t->charsize - 1];
    *xs = 1.0;
}

static int bgi_round(double v)
{
    int h = (int)floor(v + 0.5);
    return h < 1 ? 1 : h;
}

/* A style for BGI text: pixel size so that cap height + descent = textheight. */
static int bgi_style(RsCtx *ctx, TxtFonts *fonts, const TxtBgiText *t, const RsPaint *p,
                     TxtStyle *st, int *height)
{
    if (bgi_check(ctx, t) != RS_OK)
        return RS_ERR;
    TxtFace *face = txt_font_bgi(ctx, fonts, t->font);
    if (!face)
        return RS_ERR;
    double h, xs;
    bgi_size(t, &h, &xs);
    FT_Face ft = face->file->face;
    double units = (double)face->file->cap - ft->descender;
    if (units <= 0.0)
        units = ft->units_per_EM;
    static const uint8_t white[4] = {255, 255, 255, 255};
    RsPaint paint = p ? *p : rs_paint_rgba(white, RS_OP_COPY);
    txt_style_init(st, face, h * ft->units_per_EM / units, paint);
    st->xscale = xs;
    st->kerning = false;
    st->antialias = t->antialias;
    *height = bgi_round(h);
    return txt_style_check(ctx, st);
}

/* Advance width of s rounded to whole pixels. */
static int bgi_width(RsCtx *ctx, const char *s, const TxtStyle *st)
{
    Layout L;
    st->face->fonts->ctx = ctx;
    int rc = layout(ctx, s ? s : "", st, &L);
    if (rc != RS_OK)
        return rc;
    double w = 0.0;
    for (int i = 0; i < L.nlines; i++)
        w = fmax(w, L.lw[i]);
    layout_free(ctx, &L);
    return (int)floor(w + 0.5);
}

int txt_bgi_width(RsCtx *ctx, TxtFonts *fonts, const char *s, const TxtBgiText *t)
{
    TxtStyle st;
    int h;
    if (bgi_style(ctx, fonts, t, NULL, &st, &h) != RS_OK)
        return RS_ERR;
    return bgi_width(ctx, s, &st);
}

int txt_bgi_height(RsCtx *ctx, TxtFonts *fonts, const char *s, const TxtBgiText *t)
{
    (void)fonts;
    (void)s;
    if (bgi_check(ctx, t) != RS_OK)
        return RS_ERR;
    double h, xs;
    bgi_size(t, &h, &xs);
    return bgi_round(h);
}

int txt_bgi_draw_m(RsCtx *ctx, TxtFonts *fonts, RsCanvas *c, const double m[6], double x,
                   double y, const char *s, const TxtBgiText *t, const RsPaint *p)
{
    TxtStyle st;
    int h;
    if (bgi_style(ctx, fonts, t, p, &st, &h) != RS_OK)
        return RS_ERR;
    int w = bgi_width(ctx, s, &st);
    if (w < 0)
        return w;
    /* offsets as in the TP7-compatible Graph unit: along x by width (HORIZ)
     * or height (VERT), along y by height (HORIZ) or width (VERT) */
    int along = t->direction == BGI_VERT_DIR ? h : w;
    int across = t->direction == BGI_VERT_DIR ? w : h;
    int xpos = t->horiz == 1 ? along / 2 : t->horiz == 2 ? along : 0;
    int ypos = t->vert == 1 ? across / 2 : t->vert == 2 ? across : 0;
    double ux = x - xpos, uy = y + ypos;
    if (t->direction == BGI_VERT_DIR) {
        ux += h; /* the baseline is textheight to the right of the left edge */
        st.angle = 90.0;
    }
    static const double id[6] = {1, 0, 0, 1, 0, 0};
    if (!m)
        m = id;
    for (int i = 0; i < 4; i++)
        st.xform[i] = m[i];
    double cx = m[0] * ux + m[2] * uy + m[4], cy = m[1] * ux + m[3] * uy + m[5];
    return txt_draw(ctx, c, cx, cy, s ? s : "", &st);
}

int txt_bgi_draw(RsCtx *ctx, TxtFonts *fonts, RsCanvas *c, int x, int y, const char *s,
                 const TxtBgiText *t, const RsPaint *p)
{
    return txt_bgi_draw_m(ctx, fonts, c, NULL, x, y, s, t, p);
}
