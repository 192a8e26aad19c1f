#!/usr/bin/env bash
# Recording benchmark (issue 13): encoding speed at 1280x720 30 fps as a multiple of real time
# (the video's length over the wall time of the whole gimbal-demo --record process), and peak
# memory for a 10 s and a 60 s scene (the same within 10% when frames are streamed). Prints a
# table; run_benchmarks.sh runs it as its last section. Builds nothing.
#
#   tests/bench/record_bench.sh BUILD_DIR
#
# Environment: BENCH_RECORD_REPS (default 3) runs of each, medians reported. Needs a build with
# FFmpeg (GIMBAL_WITH_FFMPEG) and a headless GL context; about 3 minutes on 2 idle cores.
set -euo pipefail
if [[ $# -ne 1 || ! -d $1 ]]; then
  echo "usage: $0 BUILD_DIR" >&2
  exit 2
fi
BUILD=$(cd "$1" && pwd)
SRC=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
REPS=${BENCH_RECORD_REPS:-3}
DEMO=$BUILD/src/gimbal-demo
SPAWN=$BUILD/tests/bench/bench_spawn
for exe in "$DEMO" "$SPAWN"; do
  [[ -x $exe ]] || { echo "$0: $exe is missing: build first" >&2; exit 1; }
done
TMP=$(mktemp -d "${TMPDIR:-/tmp}/gimbal-record-bench.XXXXXX")
trap 'rm -rf "$TMP"' EXIT

# Scenes in motion for their whole length but the final 2 s hold: the aircraft yaws at 45 deg/s.
printf 'animate 8 nudge y 360\n' >"$TMP/s10.txt"
printf 'animate 58 nudge y 2610\n' >"$TMP/s60.txt"
LOCK=$SRC/assets/scenes/01-gimbal-lock.txt
if ! "$DEMO" --headless --size 64x36 --record "$TMP/probe.mp4" 2>"$TMP/probe.err"; then
  echo "recording benchmark skipped: $(cat "$TMP/probe.err")"
  exit 0
fi
LOAD_START=$(cut -d' ' -f1-3 /proc/loadavg)
rec() { echo "$1=$DEMO --headless --script $2 --size 1280x720 --fps 30 --record $TMP/$1.$3"; }
"$SPAWN" --reps "$REPS" --warmup 0 "$(rec lock "$LOCK" mp4)" "$(rec s10 "$TMP/s10.txt" mp4)" \
  "$(rec s60 "$TMP/s60.txt" mp4)" "$(rec lockwebm "$LOCK" webm)" "$(rec lockgif "$LOCK" gif)" \
  | tee "$TMP/spawn.txt"
LOAD_END=$(cut -d' ' -f1-3 /proc/loadavg)

field() { awk -v n="$1" -v f="$2" '$1 == "@spawn" && $2 == n {print $(f + 1)}' "$TMP/spawn.txt"; }
length_s() {  # the video's length, from ffprobe where present, else from the frame count rule
  if command -v ffprobe >/dev/null; then
    ffprobe -v error -show_entries format=duration -of csv=p=0 "$1"
  else
    echo "$2"
  fi
}
echo
echo "================================================================================================"
echo "recording at 1280x720, 30 fps (gimbal-demo --headless --record), median of $REPS runs"
echo "machine: nproc $(nproc); load average $LOAD_START at start, $LOAD_END at end"
printf '   %-36s %8s %9s %10s %9s %9s  %s\n' scene "video s" "wall s" "x realtime" "CPU s" "peak MiB" "target"
row() {  # NAME LABEL FILE SECONDS
  local ms cpu rss len
  ms=$(field "$1" 2); cpu=$(field "$1" 7); rss=$(field "$1" 5); len=$(length_s "$3" "$4")
  awk -v l="$2" -v len="$len" -v ms="$ms" -v cpu="$cpu" -v rss="$rss" -v t="$5" 'BEGIN {
    x = len / (ms / 1000); v = (t == "") ? "" : ((x >= 2) ? "ok (>= 2x)" : "MISS (>= 2x)")
    printf "   %-36s %8.1f %9.2f %10.2f %9.2f %9.1f  %s\n", l, len, ms / 1000, x, cpu / 1000, rss / 1024, v }'
}
row lock "gimbal lock scene, MP4 (H.264)" "$TMP/lock.mp4" 34.5 target
row s10 "10 s in motion, MP4" "$TMP/s10.mp4" 10 target
row s60 "60 s in motion, MP4" "$TMP/s60.mp4" 60 target
row lockwebm "gimbal lock scene, WebM (VP9)" "$TMP/lockwebm.webm" 34.5 ""
row lockgif "gimbal lock scene, GIF" "$TMP/lockgif.gif" 34.5 ""
awk -v a="$(field s10 5)" -v b="$(field s60 5)" 'BEGIN {
  r = b / a; printf "   peak memory, 60 s / 10 s scene: %.3f  target within 10%%: %s\n", r,
  (r <= 1.10 && r >= 0.90) ? "ok" : "MISS" }'
echo "================================================================================================"
