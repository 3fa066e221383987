#ifndef GFX_DOS_H
#define GFX_DOS_H
/*
 * dos.h: the DOS calls Turbo C lab programs use. delay and sleep run on
 * the virtual clock (they do not wait unless gfxcc --real-time); sound and
 * nosound are silent; int86 answers the mouse (int 33h: no mouse), the
 * keyboard (int 16h: the key script) and ignores video mode changes.
 * far, near and huge are accepted and mean nothing.
 */
#ifdef __cplusplus
extern "C" {
#endif

#ifndef far
#define far
#endif
#ifndef near
#define near
#endif
#ifndef huge
#define huge
#endif

struct WORDREGS { unsigned short ax, bx, cx, dx, si, di, cflag, flags; };
struct BYTEREGS { unsigned char al, ah, bl, bh, cl, ch, dl, dh; };
union REGS { struct WORDREGS x; struct BYTEREGS h; };
struct SREGS { unsigned short es, cs, ss, ds; };
struct REGPACK { unsigned short r_ax, r_bx, r_cx, r_dx, r_bp, r_si, r_di, r_ds, r_es, r_flags; };
struct time { unsigned char ti_min, ti_hour, ti_hund, ti_sec; };
struct date { int da_year; char da_day; char da_mon; };

void delay(unsigned milliseconds);
/* Turbo C's sleep(seconds), on the virtual clock. */
#define sleep gfx_tc_sleep
unsigned gfx_tc_sleep(unsigned seconds);
void sound(unsigned frequency);
void nosound(void);
int int86(int intno, union REGS *inregs, union REGS *outregs);
int int86x(int intno, union REGS *inregs, union REGS *outregs, struct SREGS *segregs);
int intdos(union REGS *inregs, union REGS *outregs);
void segread(struct SREGS *segp);
unsigned char inportb(int portid);
void outportb(int portid, unsigned char value);
#define inport(p) ((int)inportb(p))
#define outport(p, v) outportb((p), (unsigned char)(v))
void gettime(struct time *timep);
/* Turbo C's getdate (POSIX has another one) */
#define getdate gfx_tc_getdate
void gfx_tc_getdate(struct date *datep);
#define enable() ((void)0)
#define disable() ((void)0)
#define MK_FP(seg, ofs) ((void *)(((unsigned long)(seg) << 4) + (unsigned long)(ofs)))
#define FP_SEG(fp) ((unsigned)0)
#define FP_OFF(fp) ((unsigned)(unsigned long)(fp))

#ifdef __cplusplus
}
#endif
#endif
