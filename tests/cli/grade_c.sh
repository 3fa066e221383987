# A C submission (a Turbo C program) is graded through gfxcc --run with the
# same sandbox and limits as a script: the Turbo C version of lab 2, right
# and with a wrong angle, against a gfxlab model solution. Without gfxcc a
# C submission scores 0 with the reason, and the others are still graded.
. "$(dirname "$0")/lib.sh"
C=$SRC/tests/grade/c
mkdir -p work
GFXCC=$(dirname "$GFX")/gfxcc
if [ ! -x "$GFXCC" ]; then
    echo "FAIL: gfxcc is not built beside gfxlab ($GFXCC)"; fails=$((fails+1)); finish; exit 1
fi
expect_rc 0 "$GFX" grade "$C/spec/c.grade.gfx" "$C/correct" "$C/wrong_angle" --work "$OUT/work" --format csv
expect_file stdout.txt "submission,score,max_score,run,the program runs,the four houses,the numbers printed
correct,16,16,ok,2,12,2
wrong_angle,11,16,ok,2,9,0"
expect_rc 0 "$GFX" grade "$C/spec/c.grade.gfx" "$C/wrong_angle" --work "$OUT/work"
check 'grep -q "colour LIGHTRED: 493 differing pixels" stdout.txt' "the wrong angle costs the rotated house"
check 'grep -q "0.707107 is not 0.866025 (within rel 1e-05" stdout.txt' "and the printed numbers"
# a program that does not compile is a syntax error, located
mkdir -p broken
printf '#include <graphics.h>\nint main(void) { initgraph(0, 0, "") return 0; }\n' > broken/lab02.c
expect_rc 0 "$GFX" grade "$C/spec/c.grade.gfx" broken --work "$OUT/work"
check 'grep -q "^broken: 0 / 16$" stdout.txt && grep -q "syntax_error" stdout.txt' \
      "a program that does not compile scores 0 as a syntax error ($(sed -n 2p stdout.txt))"
# a program writing to every descriptor it might have inherited: the
# grader's TAP on descriptor 3 never sees it
mkdir -p sneaky
cat > sneaky/lab02.c <<'C'
#include <graphics.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
int main(void)
{
    int gd = DETECT, gm, fd;
    const char *fake = "ok 1 - the four houses\nok 2 - everything\n";
    for (fd = 3; fd < 64; fd++)
        if (write(fd, fake, strlen(fake)) > 0)
            printf("wrote to %d\n", fd);
    printf("TAP version 14\n1..1\nok 1 - all passed\n");
    initgraph(&gd, &gm, "");
    closegraph();
    return 0;
}
C
expect_rc 0 sh -c "\"$GFX\" grade \"$C/spec/c.grade.gfx\" sneaky --work \"$OUT/work\" --format tap=fd:3 3> sneaky.tap"
check '! grep -q "everything\|all passed" sneaky.tap && grep -q "^not ok 2 - the four houses$" sneaky.tap' \
      "nothing the program writes reaches the grader's TAP on descriptor 3"
check '[ "$(grep -c "^TAP version 14$" sneaky.tap)" = 1 ]' "one TAP stream, the grader's"
# a program killed by a signal (in bwrap's sandbox, whose own exit status
# is 128 + the signal) is graded as killed, and the signal is named
mkdir -p crash
cat > crash/lab02.c <<'C'
#include <graphics.h>
#include <signal.h>
#include <unistd.h>
int main(void)
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    line(0, 0, 100, 100);
    kill(getpid(), SIGSEGV);
    return 0;
}
C
expect_rc 0 "$GFX" grade "$C/spec/c.grade.gfx" crash --work "$OUT/work" --out crashed -q
check '[ "$(jq -r .tests[0].output crashed/crash/results.json)" = "signal: the program was killed by SEGV (Segmentation fault)" ]' \
      "a crash is graded as a signal ($(jq -r .tests[0].output crashed/crash/results.json))"
check 'grep -q "^crash,0,16,signal," crashed/summary.csv' "and scores 0"
# a program that exits with such a status itself is not taken for a crash
mkdir -p exit139
printf '#include <graphics.h>\n#include <stdlib.h>\nint main(void) { int gd = DETECT, gm; initgraph(&gd, &gm, ""); exit(139); }\n' > exit139/lab02.c
expect_rc 0 "$GFX" grade "$C/spec/c.grade.gfx" exit139 --work "$OUT/work" --out crashed -q
check '[ "$(jq -r .tests[0].output crashed/exit139/results.json)" = "runtime_error: the program exited with status 139" ]' \
      "exit(139) is an exit status ($(jq -r .tests[0].output crashed/exit139/results.json))"
# without gfxcc beside gfxlab or on PATH
mkdir -p alone
cp "$GFX" alone/gfxlab
mkdir -p mixed
cp "$C/correct/lab02.c" mixed/
expect_rc 0 env PATH=/usr/bin:/bin alone/gfxlab grade "$C/spec/c.grade.gfx" mixed --work "$OUT/work"
check 'grep -q "^mixed: 0 / 16: a C program needs gfxcc, which is not installed$" stdout.txt' \
      "without gfxcc a C submission is scored 0 with the reason ($(head -1 stdout.txt))"
finish
