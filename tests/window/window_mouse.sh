#!/usr/bin/env bash
# Real mouse events in the window (xdotool mousedown, mousemove, mouseup): a ring dragged in
# euler mode, the aircraft dragged (the arcball) in quaternion mode, then a ring of split view's
# stack half. The window's points are
# read off the headless layout's `drag_squares` (where a script's drag points 0..1 lie), so a
# pixel (X, Y) is the script point ((X - l) / (r - l), (Y - t) / (b - t)). Each drag is checked
# three ways:
#   - the script with the same `drag` line grabs what the test meant (--print-state: its target,
#     and in euler mode only that gimbal's angle moves);
#   - the window's screenshot after the drag is the headless render of that script;
#   - it is not the picture before the drag (so a drag that did nothing fails).
# The cursor moves in several steps between press and release, which must not matter: each move
# is computed from the drag's start.
#
#   window_mouse.sh DEMO COMPARE WORKDIR TOLERANCE MAX_SHARE MAX_MEAN
set -u
demo=$(realpath -m "$1") compare=$(realpath -m "$2") work=$(realpath -m "$3")
tolerance=$4 max_share=$5 max_mean=$6
. "$(dirname "$0")/lib.sh"
need Xvfb xdotool python3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"
size=640x360

# The drag square in the layout of a script: "l t r b".
square() {
  "$demo" --headless --size "$size" --script "$1" --print-layout >layout.json ||
    fail "--print-layout of $1"
  python3 -c 'import json; print(*json.load(open("layout.json"))["drag_squares"][0])' ||
    fail "no drag square in the layout of $1"
}
# A window pixel as a script point: "u v", to 12 places (the cursor's point, to float precision).
point() {  # point X Y L T R B
  python3 -c 'import sys; x, y, l, t, r, b = map(float, sys.argv[1:])
print("%.12f %.12f" % ((x - l) / (r - l), (y - t) / (b - t)))' "$@"
}
# A field of --print-state's JSON for a script (a Python expression on `s`).
state_of() {  # state_of SCRIPT EXPR
  "$demo" --script "$1" --print-state >state.json || fail "--print-state of $1"
  python3 -c 'import json, sys; s = json.load(open("state.json")); print(eval(sys.argv[1]))' "$2"
}
render() {  # render SCRIPT OUT.png
  "$demo" --headless --size "$size" --script "$1" --out "$2" || fail "headless render of $1"
}
differs() {  # differs ACTUAL OTHER WHAT
  "$compare" "$1" "$2" "diff-not-$1" --tolerance "$tolerance" --max-share "$max_share" \
    --max-mean "$max_mean" >/dev/null && fail "$3: $1 is still $2"
  return 0
}
# drag_window X0 Y0 X1 Y1: press at (X0, Y0), four moves to (X1, Y1), release, then the cursor
# off the stage (bottom left corner), so that no ring is highlighted under it. The screenshot
# key that follows is an event after these, so its frame shows their end.
drag_window() {
  local steps=() k
  for k in 1 2 3 4; do
    steps+=(mousemove --window "$wid" $(( $1 + ($3 - $1) * k / 4 )) $(( $2 + ($4 - $2) * k / 4 ))
            sleep 0.1)
  done
  xdotool mousemove --window "$wid" "$1" "$2" sleep 0.2 mousedown 1 sleep 0.1 "${steps[@]}" \
    mouseup 1 sleep 0.2 mousemove --window "$wid" 3 357 2>"$work/xdotool.err" ||
    fail "xdotool could not drag in $wid: $(cat "$work/xdotool.err")"
}

# 1. Euler mode (the default YXZ at rest): the middle ring (X, orange, drawn flat) at the bottom
#    of its ellipse, dragged down: the middle gimbal alone turns.
: >start.txt
square start.txt >square.txt || exit 1
read -r l t r b <square.txt
read -r ml mt mr mb <<<"$(python3 -c '
import json
items = json.load(open("layout.json"))["items"]
print(*next(i["rect"] for i in items if i["name"] == "ring middle"))')"
x0=$(( (ml + mr) / 2 )) y0=$(( mb - 2 )) x1=$(( (ml + mr) / 2 )) y1=$(( mb + 40 ))
read -r u0 v0 <<<"$(point $x0 $y0 $l $t $r $b)"
read -r u1 v1 <<<"$(point $x1 $y1 $l $t $r $b)"
{ cat start.txt; printf 'drag %s %s %s %s\n' "$u0" "$v0" "$u1" "$v1"; } >ring.txt
[ "$(state_of ring.txt 's["drag"]["target"]')" = "ring middle" ] ||
  fail "($x0, $y0) is not on the middle ring: the script's drag grabs $(state_of ring.txt 's["drag"]["target"]')"
read -r a bb c <<<"$(state_of ring.txt '" ".join("%.3f" % v for v in s["angles_deg"])')"
[ "$a" = 0.000 ] && [ "$c" = 0.000 ] && [ "$bb" != 0.000 ] ||
  fail "the ring drag's script turned a b c = $a $bb $c, not b alone"
render start.txt before.png
render ring.txt ring.png

start_xvfb 1280x800x24
# No --script: a script would leave its status line ("script start.txt | end") on the window,
# which in split view sits under the halves and moves them; screenshots leave it out.
start_demo --size "$size"
sleep 1
drag_window $x0 $y0 $x1 $y1
shoot; same "$shot" ring.png "the middle ring dragged from ($x0, $y0) to ($x1, $y1)"
differs "$shot" before.png "the middle ring dragged"
echo "ok: a real drag of the middle ring turns it alone, b = $bb (the script 'drag $u0 $v0 $u1 $v1')"

# 2. Quaternion mode, global frame: the arcball, from the aircraft's nose side up and right.
press m; sleep 0.5
{ cat ring.txt; echo "mode quaternion"; } >quat_start.txt
square quat_start.txt >square.txt || exit 1
read -r l t r b <square.txt
read -r x0 y0 x1 y1 <<<"$(python3 -c 'import sys; l, t, r, b = map(float, sys.argv[1:])
print(*(round(v) for v in (l + 0.45 * (r - l), t + 0.55 * (b - t), l + 0.7 * (r - l), t + 0.3 * (b - t))))' $l $t $r $b)"
read -r u2 v2 <<<"$(point $x0 $y0 $l $t $r $b)"
read -r u3 v3 <<<"$(point $x1 $y1 $l $t $r $b)"
{ cat quat_start.txt; printf 'drag %s %s %s %s\n' "$u2" "$v2" "$u3" "$v3"; } >arcball.txt
[ "$(state_of arcball.txt 's["drag"]["target"]')" = "arcball" ] ||
  fail "the quaternion-mode drag's script grabs $(state_of arcball.txt 's["drag"]["target"]'), not the arcball"
render quat_start.txt quat_before.png
render arcball.txt arcball.png
shoot; same "$shot" quat_before.png "quaternion mode after the ring drag"
drag_window $x0 $y0 $x1 $y1
shoot; same "$shot" arcball.png "the arcball dragged from ($x0, $y0) to ($x1, $y1)"
differs "$shot" quat_before.png "the arcball dragged"
echo "ok: a real drag in quaternion mode is the arcball of 'drag $u2 $v2 $u3 $v3'"

# 3. Split view (M twice more: matrix, split): the middle ring of the stack half (left), whose
#    square is the layout's first; the quaternion half stays as it was.
#    The note the key leaves ("mode: split", 2.5 s) sits under the halves and moves them up
#    (the window grabs what it shows): the drag waits until it is gone, to have the layout the
#    headless render has.
press m; sleep 0.3; press m; sleep 2.8
{ cat arcball.txt; echo "mode split"; } >split_start.txt
square split_start.txt >square.txt || exit 1
read -r l t r b <square.txt
read -r ml mt mr mb <<<"$(python3 -c '
import json
items = json.load(open("layout.json"))["items"]
print(*next(i["rect"] for i in items if i["name"] == "euler: ring middle"))')"
# The ring is seen nearly edge-on: its front, a quarter of its half-width left of the centre,
# where the inner ring (upright through the centre) is not near.
read -r x0 y0 <<<"$(python3 -c 'import sys; l, t, r, b = map(float, sys.argv[1:])
print(round((l + r) / 2 - (r - l) / 8), round((t + b) / 2 + 0.968 * (b - t) / 2))' $ml $mt $mr $mb)"
x1=$x0 y1=$(( y0 + 30 ))
read -r u4 v4 <<<"$(point $x0 $y0 $l $t $r $b)"
read -r u5 v5 <<<"$(point $x1 $y1 $l $t $r $b)"
{ cat split_start.txt; printf 'drag %s %s %s %s\n' "$u4" "$v4" "$u5" "$v5"; } >split.txt
[ "$(state_of split.txt 's["drag"]["target"]')" = "ring middle" ] ||
  fail "($x0, $y0) is not on the stack half's middle ring: the script grabs $(state_of split.txt 's["drag"]["target"]')"
q_before=$(state_of split_start.txt '" ".join("%.6f" % v for v in [s["quaternion"][k] for k in "wxyz"])')
q_after=$(state_of split.txt '" ".join("%.6f" % v for v in [s["quaternion"][k] for k in "wxyz"])')
[ "$q_before" = "$q_after" ] || fail "the split view's ring drag moved the quaternion: $q_before -> $q_after"
render split_start.txt split_before.png
render split.txt split.png
# No screenshot before this drag: its "wrote ..." line (4 s) would sit under the halves too.
drag_window $x0 $y0 $x1 $y1
shoot; same "$shot" split.png "the stack half's middle ring dragged from ($x0, $y0) to ($x1, $y1)"
differs "$shot" split_before.png "the stack half's middle ring dragged"
echo "ok: in split view a real drag turns the stack half's middle ring; q stays $q_after"

quit_demo
exit 0
