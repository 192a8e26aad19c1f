#!/usr/bin/env bash
# The web build's figures (README, "In a browser"): size and gzip size of the one-file page, then
# tests/bench/web_bench.mjs in headless Chromium (first frame, fps at 1280x720, heap).
#   tests/bench/web_bench.sh [WEB_BUILD_DIR]      (default build-web; bash .ci/web builds it)
set -euo pipefail
SRC=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
WEB=${1:-$SRC/build-web}
page=$WEB/gimbal-demo.html
[ -f "$page" ] || { echo "web_bench: $page not found (bash .ci/web)" >&2; exit 2; }
size=$(stat -c %s "$page")
gz=$(gzip -9 -c "$page" | wc -c)
echo "gimbal-demo.html                  $(awk -v b="$size" 'BEGIN{printf "%.2f MB", b/1048576}')"
echo "gimbal-demo.html, gzip -9         $(awk -v b="$gz" 'BEGIN{printf "%.2f MB", b/1048576}')"
GIMBAL_NODE_TOOLS=$SRC/build-tools node "$SRC/tests/bench/web_bench.mjs" "$page"
