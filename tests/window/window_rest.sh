#!/usr/bin/env bash
# A lecture that waits: scene 6 stopped at its rates peak (step 4, "outer and inner peaked near
# 375 deg/s") shows the same pixels 15 s later in CI, 5 s in a plain ctest run (the plot's
# history moves only with scene time),
# and a presenter's blank then PgDn brings that step back rather than the next one. Each
# screenshot is compared with a headless render of the scene up to that step.
#
#   window_rest.sh DEMO COMPARE GRAB SCENE WORKDIR TOLERANCE MAX_SHARE MAX_MEAN
set -u
demo=$(realpath -m "$1") compare=$(realpath -m "$2") grab=$(realpath -m "$3")
scene=$(realpath -m "$4") work=$(realpath -m "$5") tolerance=$6 max_share=$7 max_mean=$8
. "$(dirname "$0")/lib.sh"
need Xvfb xdotool
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"
start_xvfb 1280x800x24

# The headless picture of the scene up to its Nth step (every line before it).
expect() {
  awk -v n="$1" '/^step$/ { if (++s == n) exit } { print }' "$scene" > "upto$1.txt"
  "$demo" --headless --size 640x360 --script "upto$1.txt" --out "$2" || fail "headless render of step $1"
}

expect 4 step4.png
expect 5 end.png
# GIMBAL_FRAME_STATS=1 (at_rest, lib.sh): each PgDn is pressed at a resting step however fast
# this machine runs.
GIMBAL_FRAME_STATS=1 start_demo --size 640x360 --scene 6
at_rest 1
press Next; at_rest 2
press Next; at_rest 3
press Next; at_rest 4
sleep 0.3  # the resting frame is presented before its line is printed; a margin all the same

# Waiting: the window's own pixels do not change (nor does the plot's history). 15 s in CI
# (GIMBAL_TEST_FULL=1), 5 s in a plain ctest run: a history that moved with the clock would have
# scrolled half its width by then.
wait_s=5
[ "${GIMBAL_TEST_FULL:-0}" = 1 ] && wait_s=15
"$grab" grab "$wid" rest-a.png || fail "cannot grab the window"
sleep "$wait_s"
"$grab" grab "$wid" rest-b.png || fail "cannot grab the window"
changed=$("$grab" changed rest-a.png rest-b.png)
[ "$changed" = 0 ] || fail "the window changed while the lecture waited $wait_s s: $changed"
echo "ok: $wait_s s at step 4: the window unchanged"

# Blank, then PgDn: the picture comes back at the same step; the next PgDn moves on.
press b; sleep 0.5
"$grab" grab "$wid" blank.png || fail "cannot grab the window"
read -r n _ <<<"$("$grab" changed rest-b.png blank.png)"
[ "$n" -gt 1000 ] || fail "B did not blank the screen ($n pixels changed)"
# A note B may have shown goes too (2.5 s): the window must be step 4's again within 5 s (the
# next step, or the blank, never is).
press Next
for _ in $(seq 25); do
  sleep 0.2
  "$grab" grab "$wid" back.png || fail "cannot grab the window"
  [ "$("$grab" changed rest-b.png back.png)" = 0 ] && break
done
[ "$("$grab" changed rest-b.png back.png)" = 0 ] ||
  fail "5 s after blank and PgDn the window is not step 4's: $("$grab" changed rest-b.png back.png)"
# The screenshots leave out the viewer's own lines ("wrote ..."), so the second needs no wait.
shoot; same "$shot" step4.png "scene 6 at step 4, after the wait, blank and PgDn"
echo "ok: $shot is the headless step 4; blank + PgDn showed step 4 again"
press Next; sleep 1
shoot; same "$shot" end.png "the next PgDn"
echo "ok: the next PgDn goes on to the end"
quit_demo
exit 0
