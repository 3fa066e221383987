#ifndef GFX_BIOS_H
#define GFX_BIOS_H
/* bios.h: bioskey(0) reads a key (scan code << 8 for extended keys, else
 * the character), bioskey(1) says whether one is waiting, bioskey(2) the
 * shift state (always 0). Keys come from the key script (conio.h). */
#ifdef __cplusplus
extern "C" {
#endif
int bioskey(int cmd);
#ifdef __cplusplus
}
#endif
#endif
