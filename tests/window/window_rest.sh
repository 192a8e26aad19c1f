#!/usr/bin/env bash
# A lecture that waits: scene 6 stopped at its rates peak (step 4, "outer and inner peaked near
# 375 deg/s") shows the same pixels 15 s later (the plot's history moves only with scene time),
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
start_demo --size 640x360 --scene 6
# Each step comes after its animations play out (wait 2 and spin 2 s; spin 0.8 s; 0.2 s; spin 3 s
# and wait 1): the sleeps leave twice that, so each PgDn finds the scene resting at a step.
sleep 8
press Next; sleep 3
press Next; sleep 2
press Next; sleep 9
shoot; same "$shot" step4.png "scene 6 at step 4"
echo "ok: scene 6 at step 4 ($shot) is the headless step 4"

# 15 s of waiting: the window's own pixels do not change (nor does the plot's history). First
# the screenshot's "wrote ..." line goes (after 4 s; the stage then takes its room back).
sleep 5
"$grab" grab "$wid" rest-a.png || fail "cannot grab the window"
sleep 15
"$grab" grab "$wid" rest-b.png || fail "cannot grab the window"
changed=$("$grab" changed rest-a.png rest-b.png)
[ "$changed" = 0 ] || fail "the window changed while the lecture waited 15 s: $changed"
shoot; same "$shot" step4.png "scene 6 at step 4, 15 s later"
echo "ok: 15 s at step 4: the window unchanged, $shot still the headless step 4"
sleep 5  # the "wrote" line goes

# Blank, then PgDn: the picture comes back at the same step; the next PgDn moves on.
press b; sleep 0.5
"$grab" grab "$wid" blank.png || fail "cannot grab the window"
read -r n _ <<<"$("$grab" changed rest-b.png blank.png)"
[ "$n" -gt 1000 ] || fail "B did not blank the screen ($n pixels changed)"
press Next; sleep 3  # a note B may have shown goes too (2.5 s)
"$grab" grab "$wid" back.png || fail "cannot grab the window"
[ "$("$grab" changed rest-b.png back.png)" = 0 ] ||
  fail "after blank and PgDn the window is not step 4's: $("$grab" changed rest-b.png back.png)"
shoot; same "$shot" step4.png "blank then PgDn"
sleep 5  # the "wrote" line goes
press Next; sleep 1
shoot; same "$shot" end.png "the next PgDn"
echo "ok: blank + PgDn shows step 4 again; the next PgDn goes on to the end"
quit_demo
exit 0
