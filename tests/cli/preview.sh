# Pictures in the terminal, protocol by protocol (GFXLAB_PREVIEW forces one
# even when the output is not a terminal, which then counts as 80 x 24
# cells of 8 x 16 pixels): a sixel image that ImageMagick decodes to the
# canvas enlarged by a whole factor, an iTerm2 image whose PNG is the same,
# kitty's keys for its size in pixels and cells, half-blocks shrunk to fit;
# and a terminal that answers no query costs a moment, not a hang.
. "$(dirname "$0")/lib.sh"
ESC=$(printf '\033')
BEL=$(printf '\007')
printf 'canvas(6, 4)\nbackground(BLUE)\nputpixel(1, 1, RED)\n:save pic.png\n' > draw.txt

# sixel: 6x4 enlarged 53 times (the largest whole factor within 320 pixels)
GFXLAB_PREVIEW=sixel "$GFX" -i -q -o o < draw.txt > six.out
LC_ALL=C grep -ao "${ESC}P[^$ESC]*$ESC\\\\" six.out | tail -n 1 > last.six
check 'grep -q "^${ESC}P0;1;0q\"1;1;318;212#" last.six' "sixel raster attributes: 318x212"
convert sixel:last.six six.png 2>/dev/null
convert o/pic.png -scale 5300% big.png
check '[ "$(compare -metric AE -fuzz 1% six.png big.png null: 2>&1)" = 0 ]' \
    "the sixel image decodes (ImageMagick) to the canvas enlarged 53 times"

# iTerm2: a PNG of the enlarged canvas, shown over 40 x 14 cells
GFXLAB_PREVIEW=iterm "$GFX" -i -q -o o < draw.txt > iterm.out
LC_ALL=C grep -ao "${ESC}]1337;File=[^$BEL]*" iterm.out | tail -n 1 > last.iterm
check 'grep -q ";width=40;height=14;preserveAspectRatio=1:" last.iterm' "iTerm2 size in cells"
sed 's/^[^:]*://' last.iterm | base64 -d > iterm.png 2>/dev/null
check '[ "$(compare -metric AE iterm.png big.png null: 2>&1)" = 0 ]' "the iTerm2 PNG is the enlarged canvas"

# kitty: the pixel size, the cells it covers, the cursor left in place
GFXLAB_PREVIEW=kitty "$GFX" -i -q -o o < draw.txt > kitty.out
check 'LC_ALL=C grep -aq "${ESC}_Ga=T,f=32,o=z,q=2,C=1,s=318,v=212,c=40,r=14" kitty.out' "kitty keys"

# half-blocks, shrunk: 2000x1000 into 80 columns and 2 x 22 pixel rows
printf 'canvas(2000, 1000)\nbackground(RED)\n' > big.txt
GFXLAB_PREVIEW=blocks "$GFX" -i -q < big.txt > blocks.out
half_block_cells < blocks.out | tail -n 20 > cells.txt
check '[ "$(wc -l < cells.txt)" = 20 ] && [ "$(head -n 1 cells.txt | wc -w)" = 80 ]' \
    "2000x1000 shrinks to 80x40 pixels: 20 lines of 80 cells"
check '[ "$(tr " " "\n" < cells.txt | sort -u)" = "170,0,0/170,0,0" ]' "every cell red"

# the frames of a timeline play in place, one picture after the other
printf 'canvas(2, 2)\nframes(3, delay: 2) { background(frame + 1) }\n' > anim.txt
GFXLAB_PREVIEW=blocks "$GFX" -i -q < anim.txt > anim.out
half_block_cells < anim.out > cells.txt
expect_file cells.txt "0,0,0/0,0,0 0,0,0/0,0,0
0,0,170/0,0,170 0,0,170/0,0,170
0,170,0/0,170,0 0,170,0/0,170,0
0,170,170/0,170,170 0,170,170/0,170,170"
check 'LC_ALL=C grep -aq "${ESC}\[1A" anim.out' "each frame goes back over the one before"

# none: no escape sequences at all
GFXLAB_PREVIEW=none "$GFX" -i -q < draw.txt > none.out
check '! grep -q "$ESC" none.out' "GFXLAB_PREVIEW=none sends no pictures"
# --no-preview wins over the terminal
GFXLAB_PREVIEW=blocks "$GFX" -i -q --no-preview < draw.txt > nop.out
check '! grep -q "$ESC" nop.out' "--no-preview sends no pictures"

# a terminal that answers nothing (script's pty): the REPL starts after the
# query's timeout and uses half-blocks
if command -v script >/dev/null; then
    (sleep 1; printf ':size\n'; sleep 0.5) |
        script -qec "env -u GFXLAB_PREVIEW -u TMUX TERM=xterm '$GFX' -q" /dev/null > mute.out
    check 'grep -q "pictures in the terminal: blocks (no answer from the terminal)" mute.out' \
        "no answer: half-blocks"
fi
finish
