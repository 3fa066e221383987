# Every limit is configurable and reaching one is a located runtime error.
. "$(dirname "$0")/lib.sh"
expect_rc 70 "$GFX" --max-steps 5000 -e 'let i = 0
while true { i++ }'
check 'grep -q "^<-e>:2:14: error: step limit of 5000 reached" stderr.txt' "step limit"
expect_rc 70 "$GFX" --max-depth 50 -e 'fn f(n) { return f(n + 1) }
f(0)'
check 'grep -q "more than 50 nested calls" stderr.txt' "depth limit"
expect_rc 0 "$GFX" --max-depth 20000 -e 'fn f(n) { if n == 0 { return 0 } return 1 + f(n - 1) }
print(f(19000))'
expect_file stdout.txt "19000"
expect_rc 70 "$GFX" --max-time 0.2 -e 'while true { }'
check 'grep -q "time limit of 0.2 seconds reached" stderr.txt' "time limit"
expect_rc 70 "$GFX" --max-memory 16 -e 'let l = []
while true { push(l, "some text that takes memory") }'
check 'grep -q "out of memory: the script needs more than the 16 MiB limit" stderr.txt' "memory limit"
expect_rc 70 "$GFX" -e 'canvas(16385, 10)'
expect_file stderr.txt "<-e>:1:1: error: canvas: size 16385x10 exceeds the limit of 16384 pixels per side
    1 | canvas(16385, 10)
      | ^~~~~~~~~~~~~~~~~"
expect_rc 70 "$GFX" -e 'canvas(8192, 8193)'
check 'grep -q "exceeds the limit of 256 MiB of pixels" stderr.txt' "pixel-bytes limit"
expect_rc 70 "$GFX" --max-side 100 -e 'canvas(101, 10)'
check 'grep -q "limit of 100 pixels per side" stderr.txt' "--max-side lowers the side limit"
expect_rc 70 "$GFX" -e 'canvas(0, 10)'
check 'grep -q "size 0x10 is empty" stderr.txt' "empty canvas refused"
expect_rc 0 "$GFX" -q -e 'canvas(8192, 8192)'
# every limit at its value passes, one past it stops with the limit's name
# and value in the message (and in the report, checked with jq)
reason() { jq -c -a '[.status, .exit_code, .limit]' "$1"; }
expect_rc 0 "$GFX" -q --max-side 100 -e 'canvas(100, 10)'
expect_rc 70 "$GFX" -q --max-pixels 1 --report px.json -e 'canvas(512, 513)'
check 'grep -q "size 512x513 exceeds the limit of 1 MiB of pixels" stderr.txt' "--max-pixels"
expect_file px.json.reason "$(reason px.json > px.json.reason; echo '["limit",70,{"name":"canvas_pixels","value":1048576}]')"
expect_rc 0 "$GFX" -q --max-pixels 1 -e 'canvas(512, 512)'
expect_rc 70 "$GFX" -q --report side.json -e 'canvas(16385, 1)'
expect_file side.json.reason "$(reason side.json > side.json.reason; echo '["limit",70,{"name":"canvas_side","value":16384}]')"
expect_rc 0 "$GFX" -q -e 'canvas(16384, 1)'
# CPU time and wall time: a loop that never ends, and a short run under each
expect_rc 70 "$GFX" --max-cpu 0.3 --report cpu.json -e 'let i = 0
while true { i++ }'
check 'grep -q "^<-e>:2:14: error: CPU time limit of 0.3 seconds reached (raise it with --max-cpu)" stderr.txt' "CPU limit: $(head -1 stderr.txt)"
expect_file cpu.json.reason "$(reason cpu.json > cpu.json.reason; echo '["limit",70,{"name":"cpu_time","value":0.3}]')"
expect_rc 0 "$GFX" -q --max-cpu 30 -e 'print(1)'
expect_rc 70 "$GFX" --max-time 0.3 --report wall.json -e 'while true { }'
check 'grep -q "wall time limit of 0.3 seconds reached (raise it with --max-time)" stderr.txt' "wall limit"
expect_file wall.json.reason "$(reason wall.json > wall.json.reason; echo '["limit",70,{"name":"wall_time","value":0.3}]')"
expect_rc 0 "$GFX" -q --max-time 30 -e 'print(1)'
# inside one long builtin: a filter on a large canvas stops part way (2 s:
# a sanitized build spends most of a second starting and making the canvas)
expect_rc 70 "$GFX" --max-cpu 2 -e 'canvas(4000, 3000)
while true { add_noise(30) }'
check 'grep -q "^<-e>:2:14: error: CPU time limit of 2 seconds reached" stderr.txt' "CPU limit inside add_noise: $(head -1 stderr.txt)"
expect_rc 70 "$GFX" --max-steps 2000 -e 'canvas(400, 300)
fillpoly([(0, 0), (399, 0), (399, 299), (0, 299)])'
check 'grep -q "step limit of 2000 reached" stderr.txt' "BGI pixels count as steps (1 per 64)"
expect_rc 0 "$GFX" -q --max-steps 100000 -e 'canvas(400, 300)
fillpoly([(0, 0), (399, 0), (399, 299), (0, 299)])'
# memory: a run under the limit passes
expect_rc 0 "$GFX" -q --max-memory 64 --report mem.json -e 'let l = []
for i in 0..1000 { push(l, "x") }'
expect_rc 70 "$GFX" --max-memory 16 --report mem.json -e 'canvas(2048, 2048)'
check 'grep -q "out of memory: the script needs more than the 16 MiB limit" stderr.txt' "memory limit in the runtime"
expect_file mem.json.reason "$(reason mem.json > mem.json.reason; echo '["limit",70,{"name":"memory","value":16777216}]')"
# layers: 1000 in all, then no more
expect_rc 0 "$GFX" -q -e 'canvas(2, 2)
for i in 0..999 { layer("l" + i) { } }
print(len(layers()))'
expect_file stdout.txt "1000"
expect_rc 70 "$GFX" -q --report layers.json -e 'canvas(2, 2)
for i in 0..1000 { layer("l" + i) { } }'
check 'grep -q "layer: the document has 1000 layers, the most it may have" stderr.txt' "layer limit: $(head -1 stderr.txt)"
expect_file layers.json.reason "$(reason layers.json > layers.json.reason; echo '["limit",70,{"name":"layers","value":1000}]')"
# frames: 10000 per animation
expect_rc 0 "$GFX" -q -o o -e 'canvas(1, 1)
frames(10000) { }'
expect_rc 70 "$GFX" -q --report frames.json -o o -e 'canvas(1, 1)
frames(5000) { }
frames(5001) { }'
check 'grep -q "frames: 5001 more frames would make the animation 10001 frames long, past the limit of 10000 frames" stderr.txt' "frame limit"
expect_file frames.json.reason "$(reason frames.json > frames.json.reason; echo '["limit",70,{"name":"frames","value":10000}]')"
# output files: --max-files N allows N distinct files (writing one again is no new file)
rm -rf o; mkdir o
expect_rc 0 "$GFX" -q --max-files 2 -o o -e 'canvas(2, 2)
save("a.png"); save("b.png"); save("a.png")'
expect_rc 70 "$GFX" -q --max-files 2 --report files.json -o o2 -e 'canvas(2, 2)
save("a.png"); save("b.png"); save("c.png")'
check 'grep -q "save: output file limit of 2 files reached" stderr.txt' "file-count limit: $(head -1 stderr.txt)"
check '[ ! -e o2/c.png ] && [ -z "$(ls -A o2 | grep -v "^[ab].png$")" ]' "no third file, no temporary"
expect_file files.json.reason "$(reason files.json > files.json.reason; echo '["limit",70,{"name":"output_files","value":2}]')"
# output bytes: exactly the size of two files passes, one byte less does not
total=$(( $(wc -c < o/a.png) + $(wc -c < o/b.png) ))
mib=$(awk "BEGIN { printf \"%.17g\", $total / 1048576 }")
mib1=$(awk "BEGIN { printf \"%.17g\", ($total - 1) / 1048576 }")
expect_rc 0 "$GFX" -q --max-file-mib "$mib" -o o3 -e 'canvas(2, 2)
save("a.png"); save("b.png")'
expect_rc 70 "$GFX" -q --max-file-mib "$mib1" --report bytes.json -o o4 -e 'canvas(2, 2)
save("a.png"); save("b.png")'
check 'grep -q "save: output size limit of .* MiB reached" stderr.txt' "output-size limit: $(head -1 stderr.txt)"
check '[ "$(ls -A o4)" = "a.png" ]' "the file past the size limit is not left"
expect_file bytes.json.limit "$(jq -r .limit.name bytes.json > bytes.json.limit; echo output_bytes)"
# printed output: kept up to --max-stdout bytes, the rest dropped (not an error)
expect_rc 0 "$GFX" -q --max-stdout 4 -e 'print("abc")'
expect_file stdout.txt "abc"
expect_rc 0 "$GFX" --max-stdout 4 -e 'print("abcdef")'
check '[ "$(cat stdout.txt)" = "abcd" ]' "stdout cut at 4 bytes"
check 'grep -q "printed output past 4 bytes was dropped (7 bytes in all)" stderr.txt' "the cut is said"
expect_rc 0 "$GFX" -q --max-stdout 4 --report out.json -e 'print("abcdef")'
expect_file out.json.stdout "$(jq -c -a .stdout out.json > out.json.stdout; echo '{"bytes":7,"kept":4,"truncated":true,"sha256":"88d4266fd4e6338d13b845fcf289579d209c897823b9217da3e161936f031589","text":"abcd"}')"
# a limit reached while saving leaves no file and no temporary file
rm -rf o5
expect_rc 70 "$GFX" -q --max-steps 300000 -o o5 -e 'canvas(4000, 3000)
add_noise(20)
save("big.png")'
check '[ -z "$(ls -A o5)" ]' "nothing left by a save stopped at a limit"
# a stale temporary file of a killed run is removed by the next write there
mkdir -p o6
: > o6/.gfxlab-tmp-1-stale
touch -d '1 hour ago' o6/.gfxlab-tmp-1-stale
: > o6/.gfxlab-tmp-2-fresh
expect_rc 0 "$GFX" -q -o o6 -e 'canvas(2, 2)
save("x.png")'
check '[ ! -e o6/.gfxlab-tmp-1-stale ] && [ -e o6/.gfxlab-tmp-2-fresh ]' "stale temporaries go, a fresh one stays"
# --sandbox lowers the defaults (the report lists them)
expect_rc 0 "$GFX" -q --sandbox --report sb.json -e 'print(1)'
expect_file sb.json.limits "$(jq -c .limits sb.json > sb.json.limits; echo '{"cpu_seconds":10,"wall_seconds":100,"steps":100000000,"memory_bytes":268435456,"depth":1000,"max_side":16384,"max_pixel_bytes":268435456,"stdout_bytes":1048576,"output_files":256,"output_bytes":67108864}')"
finish
