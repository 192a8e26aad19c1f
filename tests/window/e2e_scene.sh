#!/usr/bin/env bash
# End-to-end test of scenes in the real window: steps are absolute, PgUp goes back to exactly the
# previous step's picture, stray keys before a step do not change it, an edited --script file
# reloads at its step, and the help overlay is opaque (the same pixels inside it over two
# different scenes). Each screenshot is compared with a headless render of the same step.
#
#   e2e_scene.sh DEMO COMPARE WORKDIR TOLERANCE MAX_SHARE MAX_MEAN
#
# Exit 0 pass, 1 fail, 77 skipped (no Xvfb or xdotool).
set -u
demo=$1 compare=$2 work=$3 tolerance=$4 max_share=$5 max_mean=$6

demo=$(realpath -m "$demo") compare=$(realpath -m "$compare") work=$(realpath -m "$work")
. "$(dirname "$0")/lib.sh"
need Xvfb xdotool
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"
start_xvfb 1280x800x24

# A scene of two steps; the second comes after an animation.
write_scene() {
  printf '%s\n' "caption Step one: b = 20" "euler 10 20 0" "step" "caption $1" \
    "animate 0.4 turn outer 40" "step" "caption Three" "turn inner 30" > scene.txt
}
write_scene "Step two: a = 50"
# The headless picture of the scene up to its Nth step (every line before it).
expect() {
  awk -v n="$1" '/^step$/ { if (++s == n) exit } { print }' scene.txt > "upto$1.txt"
  "$demo" --headless --size 640x360 --script "upto$1.txt" --out "$2" || fail "headless render of step $1"
}

# GIMBAL_FRAME_STATS=1: at_rest (lib.sh) waits until an animation has played out.
GIMBAL_FRAME_STATS=1 start_demo --size 640x360 --script scene.txt
expect 1 step1.png
expect 2 step2.png
shoot; a1=$shot; same "$a1" step1.png "step 1"
xdotool key --window "$wid" space; at_rest 1
shoot; b1=$shot; same "$b1" step2.png "step 2 after Space"
# PgUp: exactly step 1's picture.
xdotool key --window "$wid" Prior  # P, an event after it, shows its result
shoot; a2=$shot; same "$a2" step1.png "step 1 after PgUp"
# Stray keys, then PgDn: step 2's picture all the same.
xdotool key --window "$wid" --delay 30 w w a o shift+e
xdotool key --window "$wid" Next; at_rest 2
shoot; b2=$shot; same "$b2" step2.png "step 2 after stray keys and PgDn"
# The file edited: it reloads at step 2 (the viewer looks four times a second).
write_scene "Step two, edited: a = 50"
expect 2 edited2.png
for _ in $(seq 40); do grep -q "reloaded" demo.out && break; sleep 0.1; done
grep -q "reloaded" demo.out || fail "the edited scene was not reloaded"
sleep 0.3
shoot; c=$shot; same "$c" edited2.png "step 2 of the edited scene"
# The help overlay over two different pictures: the same pixels inside its panel.
"$demo" --print-layout --size 640x360 --script <(printf 'help on\n') > help.json 2>&1 ||
  "$demo" --print-layout --size 640x360 --script "$(printf 'help on\n' > help.txt; echo help.txt)" > help.json
rect=$(sed -n 's/.*"name": "help", "rect": \[\([0-9, -]*\)\].*/\1/p' help.json | tr -d ' ')
[ -n "$rect" ] || fail "no help panel in the layout: $(cat help.json)"
xdotool key --window "$wid" h; sleep 0.3
shoot; h1=$shot
xdotool key --window "$wid" h 2; sleep 1.5  # close it, start lecture scene 2
xdotool key --window "$wid" h; sleep 0.3
shoot; h2=$shot
"$compare" "$h1" "$h2" diff-help.png --tolerance 0 --max-share 0 --max-mean 0 --region "$rect" \
  >/dev/null || fail "the help panel ($rect) shows what is behind it: $h1 vs $h2"
"$compare" "$h1" "$h2" diff-whole.png --tolerance 0 --max-share 0 --max-mean 0 >/dev/null &&
  fail "the two pictures behind the help are the same: the test would prove nothing"
quit_demo
echo "window scene e2e: steps, PgUp, stray keys, reload and an opaque help all checked"
exit 0
