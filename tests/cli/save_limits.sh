# A limit reached while a PNG is being written stops the save there: a
# located error naming the limit, exit 70, and no file (nor a temporary one)
# left; a file that existed before stays as it was.
. "$(dirname "$0")/lib.sh"
printf 'canvas(3000, 2000)\ngradient((0, 0), (3000, 2000), RED, BLUE)\nsave("big.png")\n' > plain.gfx
expect_rc 70 "$GFX" -q --max-steps 500000 plain.gfx
expect_file stderr.txt 'plain.gfx:3:1: error: step limit of 500000 reached (raise it with --max-steps)
    3 | save("big.png")
      | ^~~~~~~~~~~~~~~'
check '[ "$(ls)" = "$(printf "expected.txt\nplain.gfx\nstderr.txt\nstdout.txt")" ]' \
      "a stopped plain save leaves no file: $(ls | tr '\n' ' ')"
# the same with optimize: true, over an older file of the same name
printf 'canvas(600, 400)\nadd_noise(20)\nsave("big.png", optimize: true)\n' > opt.gfx
printf 'old' > big.png
expect_rc 70 "$GFX" -q --max-steps 150000 opt.gfx
check 'grep -q "^opt.gfx:3:1: error: step limit of 150000 reached" stderr.txt' "optimized save stopped"
check '[ "$(cat big.png)" = old ]' "the older file is untouched"
check '[ -z "$(ls | grep tmp)" ]' "no temporary file left: $(ls | tr '\n' ' ')"
# and without the limit both saves finish
expect_rc 0 "$GFX" -q plain.gfx
expect_rc 0 "$GFX" -q opt.gfx
check '[ "$(head -c 4 big.png | tail -c 3)" = PNG ]' "the optimized save finishes"
finish
