#!/usr/bin/env bash
# The X server goes away under the viewer (killed): the viewer ends within 2 s with one line on
# stderr and exit status 1, not a signal (no crash, no core) and no hang. Three moments: idle
# (asleep in the event queue), while an animation draws 60 frames a second, and while a large
# frame (3000x3000) is being drawn; SIGTERM and SIGKILL for the server.
#
#   window_lost_display.sh DEMO WORKDIR
set -u
demo=$(realpath -m "$1") work=$(realpath -m "$2")
. "$(dirname "$0")/lib.sh"
need Xvfb xdotool
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"
printf 'animate 600 nudge y 36000\n' >spin.txt

# lose_display NAME SIGNAL: kill our Xvfb, then check how the viewer ended.
lose_display() {
  local began ended rc
  began=$(date +%s%N)
  kill "-$2" "$xvfb_pid"
  for _ in $(seq 100); do alive || break; sleep 0.05; done
  ended=$(date +%s%N)
  if alive; then
    kill -9 "$demo_pid"
    fail "$1: the viewer still runs 5 s after the X server was killed"
  fi
  wait "$demo_pid"
  rc=$?
  demo_pid=''
  wait "$xvfb_pid" 2>/dev/null
  xvfb_pid=''
  local ms=$(( (ended - began) / 1000000 ))
  [ "$ms" -le 2000 ] || fail "$1: the viewer took $ms ms to end (limit 2000)"
  [ $rc -eq 1 ] || fail "$1: exit status $rc, want 1 (128+N is a signal)"
  [ "$(wc -l <demo.err)" -eq 1 ] || fail "$1: stderr is not one line"
  grep -qx "gimbal-demo: lost the display $DISPLAY (the X server closed the connection)" demo.err ||
    fail "$1: stderr does not say the display was lost"
  ls core* >/dev/null 2>&1 && fail "$1: a core file was left"
  echo "ok: $1: exit 1 after $ms ms: $(cat demo.err)"
}

start_xvfb && start_demo --size 640x360 && sleep 1
lose_display "idle, SIGTERM" TERM
start_xvfb && start_demo --size 640x360 --script spin.txt && sleep 1
lose_display "animating, SIGKILL" KILL
start_xvfb && start_demo --size 640x360 --script spin.txt
xdotool windowsize "$wid" 3000 3000 && sleep 1.5
lose_display "drawing 3000x3000 frames, SIGKILL" KILL
exit 0
