#ifndef GFX_TEXT_BGI_H
#define GFX_TEXT_BGI_H
/*
 * text_bgi: plugs text's FreeType renderer for Borland's stroked fonts
 * (txt_bgi_*) into bgi's outline-font hook, BgiOutlineFont, so that
 * TRIPLEX_FONT .. BOLD_FONT are drawn with DejaVu outlines instead of the
 * scaled 8x8 font:
 *
 *     TxtBgiHook hook;
 *     txt_bgi_hook_init(&hook, ctx, fonts);
 *     state.outline = &hook.hook;
 *
 * Sizes, justification and font mapping are those of text.h.
 *
 * Ownership: a TxtBgiHook borrows the context and the font cache; it must
 * outlive every BgiState that points to it. The hook's measure callback has
 * no context of its own, so it uses the one given here (and reports 0 x 0 if
 * measuring fails).
 */
#include "bgi.h"
#include "text/text.h"

typedef struct TxtBgiHook {
    BgiOutlineFont hook; /* what BgiState.outline points to; hook.ud = this */
    TxtFonts *fonts;     /* borrowed font cache */
    RsCtx *ctx;          /* borrowed context for measure */
} TxtBgiHook;

/* Fill h so that h->hook draws and measures with fonts. */
void txt_bgi_hook_init(TxtBgiHook *h, RsCtx *ctx, TxtFonts *fonts);

/* The BGI text settings as text.h's TxtBgiText, with anti-aliasing aa. */
TxtBgiText txt_bgi_from_style(const BgiTextStyle *ts, bool aa);

#endif
