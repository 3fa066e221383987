# The CPU limit reaches inside one long builtin: a PNG save of a large
# noisy picture with optimize: true (many seconds of trials; the quick save
# of it, through libdeflate, takes less than the limit)
# stops within 10% of the limit, by gfxlab's own check (not the system's
# backstop, which comes later), and leaves no file, not even a temporary.
. "$(dirname "$0")/lib.sh"
rm -rf o
expect_rc 70 "$GFX" -q --max-cpu 1 --report save.json -o o -e 'canvas(1500, 1000)
add_noise(40)
save("big.png", optimize: true)'
check 'grep -q "^<-e>:3:1: error: CPU time limit of 1 second reached (raise it with --max-cpu)$" stderr.txt' \
      "the save stops at the CPU limit: $(head -1 stderr.txt)"
check '[ "$(jq -c "[.status, .limit, .outputs]" save.json)" = "[\"limit\",{\"name\":\"cpu_time\",\"value\":1},[]]" ]' \
      "the report names the limit and lists no output"
check '[ "$(jq ".cpu_seconds <= 1.1" save.json)" = true ]' \
      "stopped within 10% of the limit ($(jq .cpu_seconds save.json) s)"
check '[ -z "$(ls -A o)" ]' "nothing is left in the output folder"
# the quick save of a 4000x3000 noisy picture (seconds of deflate in
# pieces that cannot stop part way; the noise itself takes about a second)
# stops before the piece that would pass the limit: never more than 10%
# after it
# (a sanitized build's leak check at exit is not the save's time: off here)
rm -rf o
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
    expect_rc 70 "$GFX" -q --max-cpu 2 --report quick.json -o o -e 'canvas(4000, 3000)
add_noise(40)
save("big.png")'
check '[ "$(jq -c "[.status, .limit.name, .outputs]" quick.json)" = "[\"limit\",\"cpu_time\",[]]" ]' \
      "the quick save stops at the CPU limit ($(jq -c .error.message quick.json))"
# (a sanitized build also spends a few tenths of a second freeing the
# 48 MB canvas through its allocator after the stop: 20% there)
bound=2.2
grep -q __asan_init "$GFX" && bound=2.4
check '[ "$(jq ".cpu_seconds <= $bound" quick.json)" = true ]' \
      "the quick save stopped within 10% of the limit ($(jq .cpu_seconds quick.json) s, bound $bound)"
check '[ -z "$(ls -A o)" ]' "nothing is left after the quick save either"
finish
