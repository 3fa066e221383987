/* bi_color: colour values beyond the 16 BGI names — the CSS named colours,
 * gray(), colour names as strings, and the (r, g, b) forms of the state
 * calls that p5.js users write (fill(255, 0, 0), background(0, 0, 80)).
 *
 * The BGI names (RED, LIGHTGRAY, ...) come first everywhere: a CSS name
 * that is also a BGI name (red, blue, lightgray, ...) is the BGI palette
 * colour, and so are the spellings DARKGREY and LIGHTGREY. */
#include "builtins.h"
#include "core/canvas.h"

#include <ctype.h>
#include <math.h>
#include <string.h>

#define CSS(name, rgb)                                                                  \
    {name,                                                                              \
     {.type = VAL_COLOR,                                                                \
      .as.color = {(rgb) >> 16, ((rgb) >> 8) & 0xFF, (rgb) & 0xFF, 255, COLOR_RGB}},    \
     "CSS colour names (the BGI names above take precedence)"}

/* The CSS Color Module's named colours, except those that are BGI names. */
const BiConst bi_color_consts[] = {
    CSS("ALICEBLUE", 0xF0F8FF), CSS("ANTIQUEWHITE", 0xFAEBD7), CSS("AQUA", 0x00FFFF),
    CSS("AQUAMARINE", 0x7FFFD4), CSS("AZURE", 0xF0FFFF), CSS("BEIGE", 0xF5F5DC),
    CSS("BISQUE", 0xFFE4C4), CSS("BLANCHEDALMOND", 0xFFEBCD), CSS("BLUEVIOLET", 0x8A2BE2),
    CSS("BURLYWOOD", 0xDEB887), CSS("CADETBLUE", 0x5F9EA0), CSS("CHARTREUSE", 0x7FFF00),
    CSS("CHOCOLATE", 0xD2691E), CSS("CORAL", 0xFF7F50), CSS("CORNFLOWERBLUE", 0x6495ED),
    CSS("CORNSILK", 0xFFF8DC), CSS("CRIMSON", 0xDC143C), CSS("DARKBLUE", 0x00008B),
    CSS("DARKCYAN", 0x008B8B), CSS("DARKGOLDENROD", 0xB8860B), CSS("DARKGREEN", 0x006400),
    CSS("DARKKHAKI", 0xBDB76B), CSS("DARKMAGENTA", 0x8B008B), CSS("DARKOLIVEGREEN", 0x556B2F),
    CSS("DARKORANGE", 0xFF8C00), CSS("DARKORCHID", 0x9932CC), CSS("DARKRED", 0x8B0000),
    CSS("DARKSALMON", 0xE9967A), CSS("DARKSEAGREEN", 0x8FBC8F), CSS("DARKSLATEBLUE", 0x483D8B),
    CSS("DARKSLATEGRAY", 0x2F4F4F), CSS("DARKSLATEGREY", 0x2F4F4F),
    /* the BGI grays in British spelling are the BGI colours */
    {"DARKGREY", {.type = VAL_COLOR, .as.color = {0x55, 0x55, 0x55, 255, 8}},
     "CSS colour names (the BGI names above take precedence)"},
    CSS("DARKTURQUOISE", 0x00CED1), CSS("DARKVIOLET", 0x9400D3), CSS("DEEPPINK", 0xFF1493),
    CSS("DEEPSKYBLUE", 0x00BFFF), CSS("DIMGRAY", 0x696969), CSS("DIMGREY", 0x696969),
    CSS("DODGERBLUE", 0x1E90FF), CSS("FIREBRICK", 0xB22222), CSS("FLORALWHITE", 0xFFFAF0),
    CSS("FORESTGREEN", 0x228B22), CSS("FUCHSIA", 0xFF00FF), CSS("GAINSBORO", 0xDCDCDC),
    CSS("GHOSTWHITE", 0xF8F8FF), CSS("GOLD", 0xFFD700), CSS("GOLDENROD", 0xDAA520),
    CSS("GRAY", 0x808080), CSS("GREENYELLOW", 0xADFF2F), CSS("GREY", 0x808080),
    CSS("HONEYDEW", 0xF0FFF0), CSS("HOTPINK", 0xFF69B4), CSS("INDIANRED", 0xCD5C5C),
    CSS("INDIGO", 0x4B0082), CSS("IVORY", 0xFFFFF0), CSS("KHAKI", 0xF0E68C),
    CSS("LAVENDER", 0xE6E6FA), CSS("LAVENDERBLUSH", 0xFFF0F5), CSS("LAWNGREEN", 0x7CFC00),
    CSS("LEMONCHIFFON", 0xFFFACD), CSS("LIGHTCORAL", 0xF08080),
    CSS("LIGHTGOLDENRODYELLOW", 0xFAFAD2),
    {"LIGHTGREY", {.type = VAL_COLOR, .as.color = {0xAA, 0xAA, 0xAA, 255, 7}},
     "CSS colour names (the BGI names above take precedence)"},
    CSS("LIGHTPINK", 0xFFB6C1),
    CSS("LIGHTSALMON", 0xFFA07A), CSS("LIGHTSEAGREEN", 0x20B2AA), CSS("LIGHTSKYBLUE", 0x87CEFA),
    CSS("LIGHTSLATEGRAY", 0x778899), CSS("LIGHTSLATEGREY", 0x778899),
    CSS("LIGHTSTEELBLUE", 0xB0C4DE), CSS("LIGHTYELLOW", 0xFFFFE0), CSS("LIME", 0x00FF00),
    CSS("LIMEGREEN", 0x32CD32), CSS("LINEN", 0xFAF0E6), CSS("MAROON", 0x800000),
    CSS("MEDIUMAQUAMARINE", 0x66CDAA), CSS("MEDIUMBLUE", 0x0000CD),
    CSS("MEDIUMORCHID", 0xBA55D3), CSS("MEDIUMPURPLE", 0x9370DB),
    CSS("MEDIUMSEAGREEN", 0x3CB371), CSS("MEDIUMSLATEBLUE", 0x7B68EE),
    CSS("MEDIUMSPRINGGREEN", 0x00FA9A), CSS("MEDIUMTURQUOISE", 0x48D1CC),
    CSS("MEDIUMVIOLETRED", 0xC71585), CSS("MIDNIGHTBLUE", 0x191970), CSS("MINTCREAM", 0xF5FFFA),
    CSS("MISTYROSE", 0xFFE4E1), CSS("MOCCASIN", 0xFFE4B5), CSS("NAVAJOWHITE", 0xFFDEAD),
    CSS("NAVY", 0x000080), CSS("OLDLACE", 0xFDF5E6), CSS("OLIVE", 0x808000),
    CSS("OLIVEDRAB", 0x6B8E23), CSS("ORANGE", 0xFFA500), CSS("ORANGERED", 0xFF4500),
    CSS("ORCHID", 0xDA70D6), CSS("PALEGOLDENROD", 0xEEE8AA), CSS("PALEGREEN", 0x98FB98),
    CSS("PALETURQUOISE", 0xAFEEEE), CSS("PALEVIOLETRED", 0xDB7093), CSS("PAPAYAWHIP", 0xFFEFD5),
    CSS("PEACHPUFF", 0xFFDAB9), CSS("PERU", 0xCD853F), CSS("PINK", 0xFFC0CB),
    CSS("PLUM", 0xDDA0DD), CSS("POWDERBLUE", 0xB0E0E6), CSS("PURPLE", 0x800080),
    CSS("REBECCAPURPLE", 0x663399), CSS("ROSYBROWN", 0xBC8F8F), CSS("ROYALBLUE", 0x4169E1),
    CSS("SADDLEBROWN", 0x8B4513), CSS("SALMON", 0xFA8072), CSS("SANDYBROWN", 0xF4A460),
    CSS("SEAGREEN", 0x2E8B57), CSS("SEASHELL", 0xFFF5EE), CSS("SIENNA", 0xA0522D),
    CSS("SILVER", 0xC0C0C0), CSS("SKYBLUE", 0x87CEEB), CSS("SLATEBLUE", 0x6A5ACD),
    CSS("SLATEGRAY", 0x708090), CSS("SLATEGREY", 0x708090), CSS("SNOW", 0xFFFAFA),
    CSS("SPRINGGREEN", 0x00FF7F), CSS("STEELBLUE", 0x4682B4), CSS("TAN", 0xD2B48C),
    CSS("TEAL", 0x008080), CSS("THISTLE", 0xD8BFD8), CSS("TOMATO", 0xFF6347),
    CSS("TURQUOISE", 0x40E0D0), CSS("VIOLET", 0xEE82EE), CSS("WHEAT", 0xF5DEB3),
    CSS("WHITESMOKE", 0xF5F5F5), CSS("YELLOWGREEN", 0x9ACD32),
    {NULL, {0}, NULL},
};

/* {====== Names ======} */

static int hexdigit(int c)
{
    return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10
                                         : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
}

/* "#rgb", "#rgba", "#rrggbb" or "#rrggbbaa", as the colour literals. */
static bool hex_color(const char *s, Color *out)
{
    size_t n = strlen(s);
    if (s[0] != '#' || !(n == 4 || n == 5 || n == 7 || n == 9))
        return false;
    for (size_t i = 1; i < n; i++)
        if (hexdigit(s[i]) < 0)
            return false;
    uint8_t ch[4] = {0, 0, 0, 255};
    int per = n <= 5 ? 1 : 2;
    for (size_t i = 0; i < (n - 1) / (size_t)per; i++)
        ch[i] = (uint8_t)(per == 1 ? hexdigit(s[1 + i]) * 17
                                   : hexdigit(s[1 + 2 * i]) * 16 + hexdigit(s[2 + 2 * i]));
    *out = (Color){ch[0], ch[1], ch[2], ch[3], COLOR_RGB};
    return true;
}

bool bi_color_name(Interp *I, const char *name, Color *out)
{
    if (hex_color(name, out))
        return true;
    char up[32];
    size_t n = strlen(name);
    if (n == 0 || n >= sizeof up)
        return false;
    for (size_t i = 0; i <= n; i++)
        up[i] = (char)toupper((unsigned char)name[i]);
    const BiConst *c = bi_lookup_const(I, up);
    if (!c || c->value.type != VAL_COLOR)
        return false;
    *out = c->value.as.color;
    return true;
}

/* {====== Numbers as colours ======} */

void bi_color_number_hint(char *buf, size_t cap, double x)
{
    char num[32];
    val_format_num(num, sizeof num, x);
    if (x >= 0 && x <= 255 && x == floor(x))
        snprintf(buf, cap,
                 "%s is not a BGI palette number 0..15: for a gray write gray(%s), for red, "
                 "green and blue rgb(%s, %s, %s), or a name such as ORANGE",
                 num, num, num, num, num);
    else
        snprintf(buf, cap,
                 "%s is not a BGI palette number 0..15: a colour is a palette number, a name "
                 "(RED, ORANGE), #rrggbb, gray(v) or rgb(r, g, b) with 0..255 levels",
                 num);
}

static uint8_t level(Interp *I, BiArgs *a, int i)
{
    double x = bi_num(a, i);
    if (!(x >= 0 && x <= 255))
        bi_arg_error(I, a, i, "colour levels are 0..255, got %g", x);
    return (uint8_t)lround(x);
}

Color bi_color_arg(Interp *I, BiArgs *a, int i)
{
    Value v = a->v[i];
    bool rgb = i + 2 < a->n && (a->given[i + 1] || a->given[i + 2]);
    if (v.type == VAL_COLOR) {
        if (rgb)
            bi_arg_error(I, a, i + 1, "give one colour, or three numbers r, g, b");
        return v.as.color;
    }
    if (rgb) {
        if (!a->given[i + 1] || !a->given[i + 2])
            bi_arg_error(I, a, a->given[i + 1] ? i + 1 : i + 2,
                         "red, green and blue come together: (r, g, b) or (r, g, b, alpha); a "
                         "gray with alpha is gray(level, alpha)");
        Color c = {level(I, a, i), level(I, a, i + 1), level(I, a, i + 2), 255, COLOR_RGB};
        if (i + 3 < a->n && a->given[i + 3])
            c.a = level(I, a, i + 3);
        return c;
    }
    double x = bi_num(a, i);
    if (!(x >= 0 && x < 16 && x == floor(x))) {
        char hint[300];
        bi_color_number_hint(hint, sizeof hint, x);
        bi_arg_error(I, a, i, "%s", hint);
    }
    uint8_t rgbv[3];
    rs_default_rgb((int)x, rgbv);
    return (Color){rgbv[0], rgbv[1], rgbv[2], 255, (uint8_t)x};
}

/* {====== Builtins ======} */

static Value bi_gray(Interp *I, BiArgs *a)
{
    uint8_t g = level(I, a, 0);
    Color c = {g, g, g, 255, COLOR_RGB};
    if (a->given[1])
        c.a = level(I, a, 1);
    return val_color(c);
}

const Builtin bi_color_table[] = {
    {"gray", bi_gray, "level:num, a:num?",
     "A gray from 0 (black) to 255 (white), with alpha a: gray(128) is rgb(128, 128, 128)."},
    {"grey", bi_gray, "level:num, a:num?", "The same as gray()."},
    {NULL, NULL, NULL, NULL},
};
