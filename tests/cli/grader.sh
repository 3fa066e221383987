# For graders: --report runs the script supervised and writes a JSON report
# however the run ends (jq checks that it parses and reads its fields).
. "$(dirname "$0")/lib.sh"
mkdir -p in out
# field FILE FILTER EXPECTED: jq's compact output of FILTER on FILE
field() {
    got=$(jq -c -a "$2" "$1" 2>&1)
    if [ "$got" != "$3" ]; then
        echo "FAIL: $1 $2 is $got, expected $3"; fails=$((fails+1))
    fi
}
printf 'canvas(4, 4)\nputpixel(1, 1, RED)\nsave("ok.png")\nprint("hi")\n' > in/good.gfx
expect_rc 0 "$GFX" -q --sandbox --report good.json -o out in/good.gfx
expect_file stdout.txt "hi"
field good.json 'del(.peak_memory_bytes, .cpu_seconds, .seconds)' \
'{"gfxlab":"0.1.0","script":"in/good.gfx","sandboxed":true,"status":"ok","exit_code":0,"error":null,"limit":null,"signal":null,"limits":{"cpu_seconds":10,"wall_seconds":100,"steps":100000000,"memory_bytes":268435456,"depth":1000,"max_side":16384,"max_pixel_bytes":268435456,"stdout_bytes":1048576,"output_files":256,"output_bytes":67108864},"outputs":[{"path":"ok.png","kind":"png","bytes":89,"width":4,"height":4,"sha256":"3a33537bb5d66e9b5a71696c083f77953a444369fc85aaf71816b016e19b06ba","implicit":false}],"stdout":{"bytes":3,"kept":3,"truncated":false,"sha256":"98ea6e4f216f2fb4b69fff9b3a44842c38686ca685f3f55dc48c5d3fb1107be4","text":"hi\n"},"steps":6}'
field good.json '[.cpu_seconds, .seconds, .peak_memory_bytes] | map(type)' '["number","number","number"]'
check '[ "$(sha256sum out/ok.png | cut -c1-64)" = "$(jq -r ".outputs[0].sha256" good.json)" ]' \
      "the report's SHA-256 is the file's"
# without --sandbox: the limits not set are null
expect_rc 0 "$GFX" -q --report plain.json -e 'print(1)'
field plain.json '[.sandboxed, .script, .limits.cpu_seconds, .limits.wall_seconds, .limits.output_files, .limits.stdout_bytes]' \
      '[false,"<-e>",null,null,null,1048576]'
# a failing script: the located error
printf 'let x = 1\nprint(x / 0)\n' > in/bad.gfx
expect_rc 70 "$GFX" -q --report bad.json in/bad.gfx
field bad.json '[.status, .exit_code, .error, .limit]' \
      '["runtime_error",70,{"message":"division by zero","file":"in/bad.gfx","line":2,"column":7},null]'
printf 'let = 1\n' > in/syn.gfx
expect_rc 65 "$GFX" -q --report syn.json in/syn.gfx
field syn.json '[.status, .exit_code, .error.line]' '["syntax_error",65,1]'
# a script printing fake report text cannot change the report
printf 'print("{\\"status\\": \\"ok\\"}")\nerror("fail")\n' > in/fake.gfx
expect_rc 70 "$GFX" -q --report fake.json in/fake.gfx
field fake.json '[.status, .stdout.text]' '["runtime_error","{\"status\": \"ok\"}\n"]'
# a usage error, a missing script, an output folder that cannot be made
expect_rc 64 "$GFX" --report usage.json --no-such-option in/good.gfx
field usage.json '[.status, .exit_code, .error.message]' '["usage_error",64,"unknown option '"'"'--no-such-option'"'"'"]'
expect_rc 74 "$GFX" -q --report missing.json in/nope.gfx
field missing.json '[.status, .exit_code, .error.message]' \
      '["io_error",74,"cannot open '"'"'in/nope.gfx'"'"': No such file or directory"]'
: > afile
expect_rc 74 "$GFX" -q --report nodir.json -o afile/x in/good.gfx
field nodir.json '[.status, .exit_code, .error.message, .outputs]' \
      '["io_error",74,"cannot create output directory '"'"'afile/x'"'"': Not a directory",[]]'
# a report that cannot be written is a non-zero exit
expect_rc 74 "$GFX" -q --report afile/r.json -o out in/good.gfx
check 'grep -q "cannot write the report" stderr.txt' "an unwritable report is said"
# a run killed by a signal (SIGKILL: a sanitizer build turns SIGSEGV into
# SIGABRT): the report names it (the endless loop gets a step limit far
# past the default, which a fast build reaches in half a second)
printf 'while true { }\n' > in/spin.gfx
"$GFX" -q --max-steps 1000000000000 --report sig.json in/spin.gfx > /dev/null 2>&1 &
parent=$!
child=""
for i in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20; do
    child=$(ps -o pid= --ppid "$parent" 2>/dev/null | tr -d ' ')
    [ -n "$child" ] && break
    sleep 0.1
done
sleep 0.2
kill -KILL "$child"
wait "$parent"
check '[ $? -eq 70 ]' "a killed run exits 70"
field sig.json '[.status, .exit_code, .signal, .error.message]' \
      '["signal",70,{"number":9,"name":"SIGKILL"},"the run was killed by signal 9 (SIGKILL)"]'
# SIGTERM to gfxlab reaches the run, and the report is still written
"$GFX" -q --max-steps 1000000000000 --report term.json in/spin.gfx > /dev/null 2>&1 &
parent=$!
sleep 0.5
kill -TERM "$parent"
wait "$parent"
field term.json '[.status, .signal.name]' '["signal","SIGTERM"]'
# invalid UTF-8 in a message and in a file name stays valid JSON
printf 'print("\\xff\\xfe")\nsave("\\xff.png")\n' > in/utf.gfx
expect_rc 0 "$GFX" -q --report utf.json -o out in/utf.gfx
field utf.json '[.stdout.text, .outputs[0].path]' '["\ufffd\ufffd\n","\ufffd.png"]'
# every file webpage() writes is listed
printf 'canvas(40, 20)\nbackground(RED)\nwebpage("w/page.html", images: [snapshot()], optimize: false)\n' > in/web.gfx
mkdir -p out/w
expect_rc 0 "$GFX" -q --report web.json -o out in/web.gfx
field web.json '[.outputs[] | [.path, .kind, .width]]' '[["w/image-1-20.png","png",20],["w/image-1-40.png","png",40],["w/page.html","html",null],["web.png","png",40]]'
# the implicit output is flagged; a GIF lists its frames
printf 'canvas(8, 8)\nframes(3) { putpixel(frame, 0, WHITE) }\n' > in/anim.gfx
expect_rc 0 "$GFX" -q --report anim.json -o out in/anim.gfx
field anim.json '.outputs' \
      '[{"path":"anim.gif","kind":"gif","bytes":'"$(wc -c < out/anim.gif)"',"width":8,"height":8,"frames":3,"sha256":"'"$(sha256sum out/anim.gif | cut -c1-64)"'","implicit":true}]'
# a limit reached inside the implicit save is that limit
printf 'canvas(4000, 3000)\nadd_noise(40)\nadd_noise(40)\n' > in/slow.gfx
expect_rc 70 "$GFX" -q --report slow.json --max-steps 700000 -o out in/slow.gfx
field slow.json '[.status, .exit_code, .limit, .error.message]' \
      '["limit",70,{"name":"steps","value":700000},"step limit of 700000 reached (raise it with --max-steps)"]'
check '[ ! -e out/slow.png ]' "no implicit file past the limit"
finish
