/* bi_text: scalable text through FreeType (DejaVu by default): font() sets
 * the current font and size, text() draws with the current colour and
 * transform, text_size() and text_metrics() measure. The 8x8 BGI font and
 * Borland's stroked fonts are drawn by outtextxy (bi_draw.c). */
#include "bi_image.h"
#include "builtins.h"

#include <math.h>
#include <string.h>

/* The current face, loaded on first use (font names are resolved then). */
static TxtFace *current_face(Interp *I)
{
    GState *gs = &I->gs;
    if (!gs->text.face) {
        TxtFace *f = txt_font(&I->rs, bi_fonts(I), gs->font_name);
        if (!f)
            interp_rs_fail(I, RS_ERR);
        gs->text.face = f;
    }
    if (gs->text.size <= 0)
        gs->text.size = 16;
    return gs->text.face;
}

/* The font name in argument i: no family has a NUL or a control character
 * in its name, and no file can be named with one. */
static const char *font_name_arg(Interp *I, BiArgs *a, int i)
{
    const char *flaw = bi_name_flaw(AS_STR(a->v[i]));
    if (flaw)
        bi_arg_error(I, a, i, "%s", flaw);
    return bi_str(a, i);
}

/* A font that cannot be had: a file that cannot be read is an I/O error
 * (74), anything else (an unknown family, not a font) a bad argument. */
_Noreturn static void font_fail(Interp *I, BiArgs *a, int i)
{
    if (strncmp(I->rs.err, "cannot read font file", 21) == 0)
        bi_io_fail(I, a->node[i] ? a->node[i] : a->call);
    bi_arg_error(I, a, i, "%s", I->rs.err);
}

/* font(name, size): a family ("sans", "serif", "mono", "sans-bold", ...,
 * or a BGI name such as "triplex") or a font file path. */
static Value bi_font(Interp *I, BiArgs *a)
{
    const char *name = font_name_arg(I, a, 0);
    if (!name[0])
        bi_arg_error(I, a, 0, "font name must not be empty");
    TxtFace *f = txt_font(&I->rs, bi_fonts(I), name);
    if (!f)
        font_fail(I, a, 0);
    if (a->given[1]) {
        double size = bi_num(a, 1);
        if (!(size > 0 && size <= TXT_MAX_SIZE))
            bi_arg_error(I, a, 1, "font size must be above 0 and at most %g, got %g",
                         TXT_MAX_SIZE, size);
        I->gs.text.size = size;
    }
    I->gs.text.face = f;
    I->gs.font_name = txt_face_family(f);
    return val_nil();
}

static int parse_halign(Interp *I, BiArgs *a, int i)
{
    static const char *const names[] = {"left", "center", "right"};
    for (int k = 0; k < 3; k++)
        if (strcmp(bi_str(a, i), names[k]) == 0)
            return k;
    if (strcmp(bi_str(a, i), "centre") == 0)
        return TXT_CENTER;
    bi_arg_error(I, a, i, "alignment must be \"left\", \"center\" or \"right\", got \"%s\"",
                 bi_str(a, i));
}

static int parse_valign(Interp *I, BiArgs *a, int i)
{
    static const char *const names[] = {"top", "middle", "baseline", "bottom"};
    for (int k = 0; k < 4; k++)
        if (strcmp(bi_str(a, i), names[k]) == 0)
            return k;
    bi_arg_error(I, a, i,
                 "vertical alignment must be \"top\", \"middle\", \"baseline\" or \"bottom\", got \"%s\"",
                 bi_str(a, i));
}

static RsPaint paint_for(Interp *I, BgiColor c)
{
    return bgi_paint(interp_doc(I), c, RS_OP_COPY);
}

/* The options of text() and of text_size() are the same list, after the
 * position and string (text) or the string alone (text_size): option k is
 * argument base + k. */
enum { P_SIZE, P_COLOR, P_ALIGN, P_VALIGN, P_ANGLE, P_SPACING, P_OUTLINE, P_OUTLINE_COLOR,
       P_SHADOW, P_SHADOW_COLOR, P_SHADOW_BLUR, P_FONT, P_AA };

static void style_from_args(Interp *I, BiArgs *a, int base, TxtStyle *st)
{
    if (a->given[base + P_FONT]) {
        TxtFace *f = txt_font(&I->rs, bi_fonts(I), font_name_arg(I, a, base + P_FONT));
        if (!f)
            font_fail(I, a, base + P_FONT);
        st->face = f;
    }
    if (a->given[base + P_SIZE])
        st->size = bi_num(a, base + P_SIZE);
    if (a->given[base + P_ALIGN])
        st->halign = (TxtHAlign)parse_halign(I, a, base + P_ALIGN);
    if (a->given[base + P_VALIGN])
        st->valign = (TxtVAlign)parse_valign(I, a, base + P_VALIGN);
    st->angle += bi_num(a, base + P_ANGLE);
    st->spacing = a->given[base + P_SPACING] ? bi_num(a, base + P_SPACING) : st->spacing;
    st->outline = a->given[base + P_OUTLINE] ? bi_num(a, base + P_OUTLINE) : st->outline;
    st->antialias = a->given[base + P_AA] ? bi_bool(a, base + P_AA) : true;
}

static void shadow_from_args(Interp *I, BiArgs *a, int base, TxtStyle *st)
{
    Value s = a->v[base + P_SHADOW];
    if (s.type == VAL_BOOL) {
        st->shadow = s.as.b;
    } else if (a->given[base + P_SHADOW]) {
        double dx, dy;
        bi_point(a, base + P_SHADOW, &dx, &dy);
        st->shadow = true;
        st->shadow_dx = dx;
        st->shadow_dy = dy;
    }
    if (a->given[base + P_SHADOW_COLOR])
        st->shadow_paint = paint_for(I, bi_to_bgi(bi_color(a, base + P_SHADOW_COLOR)));
    if (a->given[base + P_SHADOW_BLUR])
        st->shadow_blur = bi_num(a, base + P_SHADOW_BLUR);
}

/* The style for this call: the state's, the colour, the arguments, and the
 * linear part of the current transform. */
static void make_style(Interp *I, BiArgs *a, int base, TxtStyle *st)
{
    current_face(I);
    *st = I->gs.text;
    BgiColor c = a->given[base + P_COLOR] ? bi_to_bgi(bi_color(a, base + P_COLOR)) : I->gs.bgi.color;
    st->paint = paint_for(I, c);
    st->outline_paint = a->given[base + P_OUTLINE_COLOR]
                            ? paint_for(I, bi_to_bgi(bi_color(a, base + P_OUTLINE_COLOR)))
                            : paint_for(I, bgi_color_index(0));
    style_from_args(I, a, base, st);
    shadow_from_args(I, a, base, st);
    const double *m = I->gs.xf;
    st->xform[0] = m[0], st->xform[1] = m[3], st->xform[2] = m[1], st->xform[3] = m[4];
    if (txt_style_check(&I->rs, st) != RS_OK)
        bi_error(I, "%s", I->rs.err);
}

static Value bi_text(Interp *I, BiArgs *a)
{
    bi_need_2d(I);
    TxtStyle st;
    make_style(I, a, 3, &st);
    const double *m = I->gs.xf;
    double x = bi_num(a, 0), y = bi_num(a, 1);
    if (!isfinite(x) || !isfinite(y))
        bi_error(I, "the position must be finite");
    double px = m[0] * x + m[1] * y + m[2], py = m[3] * x + m[4] * y + m[5];
    RsCanvas c;
    bgi_canvas(&I->gs.bgi, interp_doc(I), &c);
    px += I->gs.bgi.vp_left;
    py += I->gs.bgi.vp_top;
    int rc = txt_draw(&I->rs, &c, px, py, bi_str(a, 2), &st);
    if (rc != RS_OK)
        interp_rs_fail(I, rc);
    return val_nil();
}

static Value bi_text_size(Interp *I, BiArgs *a)
{
    TxtStyle st;
    make_style(I, a, 1, &st);
    TxtMetrics m;
    if (txt_measure(&I->rs, bi_str(a, 0), &st, &m) != RS_OK)
        interp_rs_fail(I, RS_ERR);
    return val_point(I, m.width, m.height);
}

static Value bi_text_metrics(Interp *I, BiArgs *a)
{
    TxtStyle st;
    make_style(I, a, 1, &st);
    TxtMetrics m;
    if (txt_measure(&I->rs, bi_str(a, 0), &st, &m) != RS_OK)
        interp_rs_fail(I, RS_ERR);
    static const char *const names[] = {"width", "height", "ascent", "descent",
                                        "line_height", "lines"};
    Value v[6] = {val_num(m.width), val_num(m.height), val_num(m.ascent), val_num(m.descent),
                  val_num(m.line_height), val_num(m.lines)};
    return val_record(I, 6, names, v);
}

#define TEXT_OPTS                                                                          \
    "size:num?, color:color?, align:str?, valign:str?, angle:num=0, spacing:num?, "        \
    "outline:num?, outline_color:color?, shadow:bool|point?, shadow_color:color?, "        \
    "shadow_blur:num?, font:str?, antialias:bool?"

const Builtin bi_text_table[] = {
    {"font", bi_font, "name:str=\"sans\", size:num?",
     "Set the font: a family (\"sans\", \"serif\", \"mono\", \"sans-bold\", ...) or a font file, and its pixel size."},
    {"text", bi_text, "x:num, y:num, s:str, " TEXT_OPTS,
     "Draw text with the current font and colour at (x, y) (the baseline by default); "
     "align, rotate (angle, degrees counter-clockwise), space, outline and shadow it."},
    {"text_size", bi_text_size, "s:str, " TEXT_OPTS,
     "(width, height) of s in pixels with the current font (and the same options as text)."},
    {"text_metrics", bi_text_metrics, "s:str, " TEXT_OPTS,
     "{width, height, ascent, descent, line_height, lines} of s."},
    {NULL, NULL, NULL, NULL},
};
