#!/usr/bin/env bash
# Without a display the viewer says so in one line, points to --headless, and exits 1.
#   no_display.sh DEMO
set -u
out=$(env -u DISPLAY -u WAYLAND_DISPLAY "$1" 2>&1 </dev/null)
rc=$?
lines=$(printf '%s\n' "$out" | wc -l)
echo "exit $rc: $out"
[ $rc -eq 1 ] || { echo "FAIL: exit status $rc, want 1"; exit 1; }
[ "$lines" -eq 1 ] || { echo "FAIL: $lines lines, want one"; exit 1; }
case "$out" in
  "gimbal-demo: no display ("*"): use --headless --out FILE.png") ;;
  *) echo "FAIL: message does not say 'no display (...)' and point to --headless"; exit 1 ;;
esac
