#!/usr/bin/env bash
# The other outputs of --record: VP9 in WebM and an animated GIF (ffprobe: codec, size, frame
# count), and a folder of numbered PNGs, whose last frame is exactly the --out image (PNG is
# lossless and both come from the same renderer).
#
#   formats_test.sh DEMO COMPARE SCENE WORK
set -u
demo=$(realpath -m "$1") compare=$(realpath -m "$2") scene=$(realpath -m "$3") work=$(realpath -m "$4")
. "$(dirname "$0")/common.sh"
rm -rf "$work" && mkdir -p "$work/out" && cd "$work" || fail "cannot make $work"

w=320 h=180 fps=10 hold=0.5
want_s=$(scene_seconds "$scene" $hold)
want_frames=$(awk -v s="$want_s" -v f=$fps 'BEGIN { n = s * f; printf "%d\n", (n == int(n)) ? n : int(n) + 1 }')
record() {
  "$demo" --headless --script "$scene" --size ${w}x$h --fps $fps --step-hold $hold --record "$1" 2>err.txt
  local rc=$?
  skip_without_context err.txt
  [ $rc -eq 0 ] || fail "$1: exit $rc: $(cat err.txt)"
  [ -s err.txt ] && fail "$1: stderr not empty: $(cat err.txt)"
  return 0
}

# 1. Numbered PNGs: no FFmpeg needed.
record out/frames/
n=$(ls out/frames | wc -l)
[ "$n" -eq "$want_frames" ] || fail "$n PNGs, want $want_frames"
[ -f out/frames/frame-000001.png ] || fail "no out/frames/frame-000001.png"
last=$(printf 'out/frames/frame-%06d.png' "$want_frames")
"$demo" --headless --script "$scene" --size ${w}x$h --out final.png || fail "--out failed"
"$compare" "$last" final.png diff.png --tolerance 0 --max-share 0 --max-mean 0 ||
  fail "the last PNG differs from the --out image"
echo "frames/: $n PNGs, the last equal to --out"

# 2. WebM and GIF, where the build and the machine have FFmpeg.
command -v ffprobe >/dev/null || { echo "PASS (ffprobe not installed: WebM and GIF unchecked)"; exit 0; }
"$demo" --headless --size ${w}x$h --record out/probe.gif 2>err.txt
if grep -q "this build has no video encoder" err.txt; then
  echo "PASS (built without FFmpeg: WebM and GIF unchecked)"
  exit 0
fi
for f in clip.webm:vp9 clip.gif:gif; do
  name=${f%%:*} codec=${f#*:}
  record "out/$name"
  got=$(ffprobe -v error -select_streams v:0 -count_frames \
    -show_entries stream=codec_name,width,height,nb_read_frames -of csv=p=0 "out/$name")
  echo "$name: $got"
  [ "$got" = "$codec,$w,$h,$want_frames" ] || fail "$name: '$got', want '$codec,$w,$h,$want_frames'"
done
expect_only out frames probe.gif clip.webm clip.gif
echo "PASS"
