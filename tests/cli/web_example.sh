# examples/lab12_web.gfx: what it prints, the files it writes and golden
# hashes of its picture (lab12_web.png, looked at: the photo steps, the
# quantized portraits and the flow drawing) and of its page (index.html,
# looked at in Chromium). The page's browser checks are in web_page.sh.
. "$(dirname "$0")/lib.sh"
expect_rc 0 "$GFX" -q -o out "$SRC/examples/lab12_web.gfx"
expect_file stdout.txt 'banner <image 600x338> face <image 240x280> thumb <image 120x140> boxed <image 200x140>
PSNR of 16 colours: 29 dB; dithered: 28 dB
drawing: 595x75 palette 4-bit, 7 colours, 703 bytes, chunks ["IHDR", "PLTE", "IDAT", "IEND"]
300x169 espresso-on-a-wooden-300.png 32860 B; 2x: espresso-on-a-wooden-600.png 120694 B; original: 811200 B
256x256 astronaut-256.png 33007 B; 2x: astronaut-512.png 120521 B; original: 791555 B
120x140 the-astronaut-s-face-120.png 10834 B; 2x: the-astronaut-s-face-240.png 39149 B; original: 268800 B
595x75 lab12_drawing-595.png 703 B; no 2x (it would be upscaled); original: 703 B'
for f in index.html lab12_web.png lab12_drawing.png astronaut-256.png astronaut-512.png \
         espresso-on-a-wooden-300.png espresso-on-a-wooden-600.png the-astronaut-s-face-120.png \
         the-astronaut-s-face-240.png lab12_drawing-595.png; do
    check "[ -s out/$f ]" "the example wrote $f"
done
golden() {
    got=$(sha256sum "out/$1" | cut -d' ' -f1)
    check "[ '$got' = '$2' ]" "golden hash of $1 (got $got)"
}
golden lab12_web.png f502050016292ea5bec535edec58a68345669d81d9d03d238e1bd342455eec72
golden index.html 42cc2b896b703c24ed16bba8fb60827afff7f9376d859e3ba8606ceb4c7a41c6
if command -v tidy >/dev/null 2>&1; then
    check 'tidy -q -e out/index.html >tidy.txt 2>&1' "the page is valid HTML5: $(cat tidy.txt 2>/dev/null)"
fi
finish
