#!/bin/sh
# serve.sh: the playground on http://127.0.0.1:8080/ (after web/tools/build.sh).
#   sh web/tools/serve.sh [--port N] [--host ADDR] [SITE-DIR]
exec node "$(dirname "$0")/serve.mjs" "$@"
