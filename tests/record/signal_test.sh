#!/usr/bin/env bash
# Ctrl-C in the middle of a recording: exit 1, one line on stderr, and nothing left behind: no
# video and no temporary file (for an MP4 where the build has FFmpeg, and for a PNG folder).
#
#   signal_test.sh DEMO WORK
set -u
demo=$(realpath -m "$1") work=$(realpath -m "$2")
. "$(dirname "$0")/common.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"
printf 'caption ten minutes of scene time\nwait 600\n' >long.txt

pid=''
trap '[ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null' EXIT

interrupt() {  # OUTPUT: start a recording, wait until it is writing, SIGINT, check
  local name=$1
  rm -rf out && mkdir out
  "$demo" --headless --script long.txt --size 640x360 --record "out/$name" 2>err.txt &
  pid=$!
  # The temporary file (or folder) appears once the encoder is open; then frames are flowing.
  for _ in $(seq 600); do
    ls out | grep -q '\.tmp-' && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.05
  done
  if ! ls out | grep -q '\.tmp-'; then
    wait $pid
    skip_without_context err.txt
    grep -q "this build has no video encoder" err.txt && return 0
    fail "$name: no temporary file appeared: $(cat err.txt)"
  fi
  sleep 0.5
  kill -INT $pid
  wait $pid
  local rc=$?
  pid=''
  echo "$name: exit $rc, stderr: $(cat err.txt)"
  [ $rc -eq 1 ] || fail "$name: exit $rc after SIGINT, want 1"
  expect_one_line err.txt "gimbal-demo: out/$name: interrupted by SIGINT; the partial recording was removed"
  expect_only out
}

interrupt clip.mp4
interrupt frames/
echo "PASS"
