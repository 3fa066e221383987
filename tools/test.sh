#!/bin/sh
# test.sh: install what is missing, build, and run the whole test suite
# (unit tests, language tests, CLI tests, examples) with ctest.
set -eu
. "$(dirname "$0")/setup.sh"
cd "$GFX_BUILD"
ctest --output-on-failure -j "$JOBS" "$@"
