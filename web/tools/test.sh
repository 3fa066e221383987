#!/bin/sh
# test.sh: the playground's test in headless Chromium (web/tools/test.mjs).
#
#   sh web/tools/test.sh GFXLAB [SITE-DIR] [EXAMPLE.gfx ...]
#
# GFXLAB is the native gfxlab to compare with; SITE-DIR the built site
# (default $GFX_WEB_BUILD/site, else build/web/site: web/tools/build.sh).
# The test needs Debian's chromium, node, the page's npm packages in
# web/node_modules (playwright-core and pngjs, which build.sh installs) and a
# site at least as new as the sources. When one of them is missing it says
# which and how to get it, and exits 77 (ctest counts that as skipped):
# the suite never downloads anything or builds the site itself.
set -u
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
GFX=${1:?usage: sh web/tools/test.sh GFXLAB [SITE-DIR] [EXAMPLE.gfx ...]}
shift
SITE=${GFX_WEB_BUILD:-$ROOT/build/web}/site
case ${1:-} in ""|*.gfx) ;; *) SITE=$1; shift ;; esac
CHROME=${GFX_CHROMIUM:-/usr/bin/chromium}

skip() { echo "skip: the playground test did not run: $*"; exit 77; }
[ -x "$CHROME" ] || skip "no Chromium at $CHROME (Debian: apt-get install chromium)"
command -v node >/dev/null 2>&1 || skip "no node (Debian: apt-get install nodejs)"
for p in playwright-core pngjs; do
    [ -f "$ROOT/web/node_modules/$p/package.json" ] ||
        skip "web/node_modules has no $p (sh web/tools/build.sh installs the page's npm packages)"
done
[ -f "$SITE/index.html" ] && [ -f "$SITE/gfxlab.wasm" ] ||
    skip "no site in $SITE (sh web/tools/build.sh builds it)"
newer=$(find "$ROOT/web/src" "$ROOT/web/wasm" "$ROOT/web/index.html" "$ROOT/interp" "$ROOT/runtime" \
             "$ROOT/grammar" "$ROOT/examples" -type f -newer "$SITE/gfxlab.wasm" 2>/dev/null | head -1)
[ -z "$newer" ] || skip "the site in $SITE is older than ${newer#"$ROOT"/} (sh web/tools/build.sh rebuilds it)"
exec node "$ROOT/web/tools/test.mjs" "$GFX" "$SITE" "$@"
