#!/usr/bin/env bash
# Any window size keeps the viewer running: 1x1, unmapped and mapped again (without a window
# manager the nearest X11 has to minimised; a 0x0 framebuffer, which X11 never reports, is
# tests/window/viewer_test.cpp's RenderSize.*), 9000x9000 (drawn at 8192x8192, the cap, and
# scaled), back to 640x360 (the screenshot then matches a headless render), and a HiDPI screen
# (Xft.dpi 192: the window and its framebuffer are 1280x720 for --size 640x360).
#
#   window_sizes.sh DEMO COMPARE WORKDIR START_SCRIPT TOLERANCE MAX_SHARE MAX_MEAN
set -u
demo=$(realpath -m "$1") compare=$(realpath -m "$2") work=$(realpath -m "$3")
start=$(realpath -m "$4") tolerance=$5 max_share=$6 max_mean=$7
. "$(dirname "$0")/lib.sh"
need Xvfb xdotool xprop
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"

same_as_headless() {  # SHOT WxH
  "$demo" --headless --size "$2" --script "$start" --out "ref-$2.png" ||
    fail "headless render at $2 failed"
  "$compare" "$1" "ref-$2.png" "diff-$2.png" --tolerance "$tolerance" --max-share "$max_share" \
    --max-mean "$max_mean" || fail "$1 differs from the headless render at $2 (diff-$2.png)"
}

start_xvfb 1280x800x24
start_demo --size 640x360 --script "$start"

xdotool windowsize "$wid" 1 1 || fail "cannot resize to 1x1"
sleep 0.5
press p
wait_for_file gimbal-demo-0001.png || fail "no screenshot at 1x1"
[ "$(png_size gimbal-demo-0001.png)" = 1x1 ] || fail "the 1x1 screenshot is $(png_size gimbal-demo-0001.png)"
echo "ok: 1x1 window, 1x1 screenshot"

xdotool windowunmap --sync "$wid" && sleep 0.5 && alive || fail "the viewer ended when its window was unmapped"
xdotool windowmap --sync "$wid" && xdotool windowfocus --sync "$wid" || fail "cannot map the window again"
echo "ok: unmapped and mapped again"

xdotool windowsize "$wid" 9000 9000 || fail "cannot resize to 9000x9000"
wait_for_line demo.out "drawing at 8192x8192, scaled to the 9000x9000 window" 120 ||
  fail "no note that the 9000x9000 window is drawn at 8192x8192"
press p
wait_for_file gimbal-demo-0002.png 180 || fail "no screenshot at 9000x9000"
[ "$(png_size gimbal-demo-0002.png)" = 8192x8192 ] ||
  fail "the 9000x9000 window's screenshot is $(png_size gimbal-demo-0002.png), want 8192x8192"
echo "ok: 9000x9000 window drawn at 8192x8192 and scaled; screenshot 8192x8192"

xdotool windowsize "$wid" 640 360 || fail "cannot resize to 640x360"
sleep 0.5
press p
wait_for_file gimbal-demo-0003.png 60 || fail "no screenshot after resizing back"
[ "$(png_size gimbal-demo-0003.png)" = 640x360 ] || fail "screenshot is $(png_size gimbal-demo-0003.png)"
same_as_headless gimbal-demo-0003.png 640x360
echo "ok: back at 640x360, the screenshot matches the headless render"
quit_demo
grep -q "GL error" demo.err && fail "a GL error was reported"
[ -s demo.err ] && fail "unexpected lines on stderr"

# HiDPI: GLFW reads Xft.dpi and scales the window (GLFW_SCALE_TO_MONITOR): 96 dpi is 1.
mkdir hidpi && cd hidpi || fail "cannot make hidpi/"
xprop -root -f RESOURCE_MANAGER 8s -set RESOURCE_MANAGER "Xft.dpi:	192" ||
  fail "cannot set Xft.dpi"
start_demo --size 640x360 --script "$start"
geometry=$(xwininfo -id "$wid" | awk '/Width:/ { w = $2 } /Height:/ { h = $2 } END { print w "x" h }')
[ "$geometry" = 1280x720 ] || fail "at Xft.dpi 192 the window is $geometry, want 1280x720"
press p
wait_for_file gimbal-demo-0001.png 60 || fail "no screenshot on the HiDPI screen"
[ "$(png_size gimbal-demo-0001.png)" = 1280x720 ] || fail "HiDPI screenshot is $(png_size gimbal-demo-0001.png)"
same_as_headless gimbal-demo-0001.png 1280x720
quit_demo
echo "ok: HiDPI (Xft.dpi 192): 1280x720 framebuffer, the screenshot matches the headless render"
exit 0
