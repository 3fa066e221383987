# For graders: --sandbox confines files to the input and output folders,
# --report writes a machine-readable summary whatever happens.
. "$(dirname "$0")/lib.sh"
mkdir -p in out
printf 'canvas(4, 4)\nputpixel(1, 1, RED)\nsave("ok.png")\n' > in/good.gfx
expect_rc 0 "$GFX" -q --sandbox --report good.json -o out in/good.gfx
sed -E 's/"peak_memory_bytes": [0-9]+/"peak_memory_bytes": PEAK/; s/"seconds": [0-9.]+/"seconds": SECS/' good.json > good.norm
expect_file good.norm '{"script": "in/good.gfx", "status": "ok", "exit_code": 0, "error": null, "outputs": ["out/ok.png"], "steps": 3, "peak_memory_bytes": PEAK, "seconds": SECS}'
printf 'canvas(4, 4)\nsave("../escape.png")\n' > in/up.gfx
expect_rc 70 "$GFX" -q --sandbox -o out in/up.gfx
expect_file stderr.txt "in/up.gfx:2:1: error: save: '../escape.png' is outside the output folder (the sandbox allows relative paths without '..')
    2 | save(\"../escape.png\")
      | ^~~~~~~~~~~~~~~~~~~~~"
check '[ ! -e escape.png ]' "nothing escapes the output folder"
printf 'canvas(4, 4)\nsave("/tmp/abs-gfx-escape.png")\n' > in/abs.gfx
expect_rc 70 "$GFX" -q --sandbox -o out in/abs.gfx
check 'grep -q "is outside the output folder" stderr.txt' "absolute paths are refused"
mkdir -p real_outside
ln -s ../real_outside out/link
printf 'canvas(4, 4)\nsave("link/x.png")\n' > in/link.gfx
expect_rc 70 "$GFX" -q --sandbox -o out in/link.gfx
check 'grep -q "leads outside the output folder (through a link)" stderr.txt' "links out are refused"
check '[ -z "$(ls real_outside)" ]' "nothing written through the link"
# without --sandbox the same paths are allowed
expect_rc 0 "$GFX" -q -o out in/link.gfx
check '[ -f real_outside/x.png ]' "no sandbox: links are followed"
# a failing script still gets a report, with the error's location
printf 'let x = 1\nprint(x / 0)\n' > in/bad.gfx
expect_rc 70 "$GFX" -q --report bad.json in/bad.gfx
check 'grep -q "\"status\": \"runtime_error\", \"exit_code\": 70, \"error\": {\"message\": \"division by zero\", \"file\": \"in/bad.gfx\", \"line\": 2, \"column\": 7}" bad.json' "the report locates the error"
printf 'let = 1\n' > in/syn.gfx
expect_rc 65 "$GFX" -q --report syn.json in/syn.gfx
check 'grep -q "\"status\": \"syntax_error\"" syn.json' "syntax errors are reported"
# a script printing fake report text cannot change the report
printf 'print("{\\"status\\": \\"ok\\"}")\nerror("fail")\n' > in/fake.gfx
expect_rc 70 "$GFX" -q --report fake.json in/fake.gfx
check 'grep -q "\"status\": \"runtime_error\"" fake.json' "the report comes from the interpreter, not the script"
finish
