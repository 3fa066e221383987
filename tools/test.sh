#!/bin/sh
# test.sh: install what is missing, build, and run the whole test suite
# (unit tests, language tests, CLI tests, examples) with ctest.
# Besides the build's packages the tests use headless Chromium (the web
# page and grading report tests), tidy (HTML5 validation), ImageMagick (an
# independent GIF and sixel reader, screenshots), jq (reads the JSON reports),
# GNU parallel (grading shards), xmllint (JUnit XML), python3 (JSON checks),
# tmux (the REPL and --watch on a real terminal), Xvfb with xdotool and
# xwininfo (the --window test) and man-db (the manual pages must render
# without a warning), installed here when missing.
# The playground's test (web/playground) runs once `sh web/tools/build.sh`
# has built the site and its npm packages; without them it is skipped with
# the reason.
set -eu
. "$(dirname "$0")/setup.sh"
need_pkgs chromium /usr/bin/chromium  tidy tidy  imagemagick identify  jq jq \
    parallel parallel  libxml2-utils xmllint  python3 python3 \
    tmux tmux  xvfb Xvfb  xdotool xdotool  x11-utils xwininfo  man-db man
cd "$GFX_BUILD"
ctest --output-on-failure -j "$JOBS" "$@"
