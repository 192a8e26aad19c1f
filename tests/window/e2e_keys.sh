#!/usr/bin/env bash
# End-to-end test of the real window: our own Xvfb (GLX on Mesa llvmpipe), the windowed binary,
# real key presses from xdotool, a screenshot taken with the screenshot key and compared with a
# golden by compare_png (the headless suite's comparison), then Esc and exit status 0.
#
#   e2e_keys.sh DEMO COMPARE GOLDEN WORKDIR START_SCRIPT TOLERANCE MAX_SHARE MAX_MEAN
#
# Exit 0 pass, 1 fail, 77 skipped (no Xvfb or xdotool). GIMBAL_UPDATE_GOLDENS=1 copies the
# screenshot over GOLDEN instead of comparing (look at it before committing it).
set -u
demo=$1 compare=$2 golden=$3 work=$4 start=$5 tolerance=$6 max_share=$7 max_mean=$8

skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAIL: $*"; [ -f "$work/demo.log" ] && sed 's/^/  demo: /' "$work/demo.log"; exit 1; }
command -v Xvfb >/dev/null 2>&1 || skip "Xvfb is not installed (apt-get install xvfb)"
command -v xdotool >/dev/null 2>&1 || skip "xdotool is not installed (apt-get install xdotool)"

began=$(date +%s.%N)
# Absolute paths: the test runs inside its work folder (where the screenshot is written).
demo=$(realpath -m "$demo") compare=$(realpath -m "$compare") golden=$(realpath -m "$golden")
start=$(realpath -m "$start") work=$(realpath -m "$work")
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"

xvfb_pid='' demo_pid=''
cleanup() {
  [ -n "$demo_pid" ] && kill "$demo_pid" 2>/dev/null
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null
  wait 2>/dev/null
}
trap cleanup EXIT

# 1. Our own X server. -displayfd makes Xvfb pick a free display number itself and write it once
#    it accepts connections: no lock-file race with another test or a desktop session.
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>display.txt >xvfb.log 2>&1 &
xvfb_pid=$!
for _ in $(seq 200); do [ -s display.txt ] && break; kill -0 $xvfb_pid 2>/dev/null || break; sleep 0.05; done
[ -s display.txt ] || fail "Xvfb did not start: $(cat xvfb.log)"
export DISPLAY=":$(head -n1 display.txt)"
unset WAYLAND_DISPLAY

# 2. The real windowed binary, a fixed size, a fixed starting script. A file already called
#    gimbal-demo-0001.png must survive: the screenshot key never overwrites.
echo "not a screenshot" > gimbal-demo-0001.png
"$demo" --size 640x360 --script "$start" >demo.log 2>&1 &
demo_pid=$!
wid=$(timeout 20 xdotool search --sync --onlyvisible --name '^gimbal-demo$' 2>/dev/null | head -n1)
[ -n "$wid" ] || fail "no gimbal-demo window appeared on $DISPLAY"
window_at=$(date +%s.%N)

# 3. Real key presses: turn gimbals (W S A D Q E in Euler mode), change mode (M), toggle the
#    frame (G), a fine step (Shift+E), then split view and the screenshot key (P). The result is
#    described in tests/window/README.md.
xdotool key --window "$wid" --delay 40 w w w a a shift+e m g q q q m m d p ||
  fail "xdotool could not send keys to window $wid"
shot=gimbal-demo-0002.png
for _ in $(seq 300); do [ -e "$shot" ] && break; kill -0 $demo_pid 2>/dev/null || break; sleep 0.05; done
[ -e "$shot" ] || fail "the screenshot key wrote no $shot"
grep -q "^not a screenshot$" gimbal-demo-0001.png || fail "gimbal-demo-0001.png was overwritten"
grep -q "wrote $shot" demo.log || fail "the viewer did not report writing $shot"
shot_at=$(date +%s.%N)

# 4. Compare with the golden: the headless suite's tool and thresholds. The screenshot is drawn
#    into the same kind of framebuffer object as --headless, and llvmpipe through GLX rasterises
#    like llvmpipe through EGL, so on one machine the image is exact; the
#    tolerances (passed in from tests/golden) absorb LLVM's rounding differences across CPUs.
if [ "${GIMBAL_UPDATE_GOLDENS:-0}" = 1 ]; then
  cp "$shot" "$golden" && echo "updated $golden: open it and check it shows what tests/window/README.md says"
else
  "$compare" "$shot" "$golden" diff.png --tolerance "$tolerance" --max-share "$max_share" \
    --max-mean "$max_mean" || fail "the screenshot $work/$shot differs from $golden (diff: $work/diff.png)"
fi

# 5. Esc quits with exit status 0. (xdotool may report BadWindow for the key release after the
#    window has gone; that is harmless.)
xdotool key --window "$wid" Escape 2>/dev/null
for _ in $(seq 200); do kill -0 $demo_pid 2>/dev/null || break; sleep 0.05; done
kill -0 $demo_pid 2>/dev/null && fail "Esc did not close the window within 10 s"
wait $demo_pid
rc=$?
demo_pid=''
[ $rc -eq 0 ] || fail "gimbal-demo exited with status $rc after Esc"

ended=$(date +%s.%N)
awk -v b="$began" -v w="$window_at" -v s="$shot_at" -v e="$ended" \
  -v gl="$(sed -n 's/^gimbal-demo: \(GLFW window[^;]*\);.*/\1/p' demo.log)" \
  'BEGIN { printf "window e2e: window after %.2f s, screenshot after %.2f s, total %.2f s (%s)\n", w - b, s - b, e - b, gl }'
exit 0
