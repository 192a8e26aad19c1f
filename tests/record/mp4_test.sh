#!/usr/bin/env bash
# A bundled scene recorded to MP4 and checked from outside: ffprobe (Debian's ffmpeg) reports
# h264, yuv420p, the asked size and frame rate, the frame count and a duration equal to the
# scene's time (from its script lines) to within one frame; the last frame, decoded by ffmpeg,
# matches the --out PNG of the same scene within the lossy-codec tolerance below, and the first
# frame does not (so the tolerance can tell states apart).
#
#   mp4_test.sh DEMO COMPARE SCENE WORK
#
# Exit 0 pass, 1 fail, 77 skipped (no ffprobe/ffmpeg, no FFmpeg in the build, no GL context).
set -u
demo=$(realpath -m "$1") compare=$(realpath -m "$2") scene=$(realpath -m "$3") work=$(realpath -m "$4")
. "$(dirname "$0")/common.sh"
command -v ffprobe >/dev/null && command -v ffmpeg >/dev/null ||
  skip "ffprobe/ffmpeg not installed (apt-get install ffmpeg)"
rm -rf "$work" && mkdir -p "$work/out" && cd "$work" || fail "cannot make $work"

# 640x360 at 8 fps keeps the test short (256 frames, 3.3 s here; 24 fps took 9.7 s); 8 is not a
# divisor of the 60 ticks a second, so the frame times are sampled, not copied.
w=640 h=360 fps=8 hold=1
"$demo" --headless --script "$scene" --size ${w}x$h --fps $fps --step-hold $hold \
  --record out/scene.mp4 2>err.txt
rc=$?
skip_without_context err.txt
grep -q "this build has no video encoder" err.txt && skip "built without FFmpeg: $(cat err.txt)"
[ $rc -eq 0 ] || fail "exit $rc: $(cat err.txt)"
[ -s err.txt ] && fail "stderr not empty: $(cat err.txt)"
expect_only out scene.mp4

# 1. The stream, as ffprobe sees it.
ffprobe -v error -select_streams v:0 -count_frames \
  -show_entries stream=codec_name,pix_fmt,width,height,r_frame_rate,nb_read_frames \
  -show_entries format=duration -of default=noprint_wrappers=1 out/scene.mp4 >probe.txt ||
  fail "ffprobe cannot read out/scene.mp4"
cat probe.txt
field() { awk -F= -v k="$1" '$1 == k {print $2; exit}' probe.txt; }
[ "$(field codec_name)" = h264 ] || fail "codec $(field codec_name), want h264"
[ "$(field pix_fmt)" = yuv420p ] || fail "pixel format $(field pix_fmt), want yuv420p"
[ "$(field width)x$(field height)" = ${w}x$h ] || fail "size $(field width)x$(field height)"
[ "$(field r_frame_rate)" = $fps/1 ] || fail "frame rate $(field r_frame_rate), want $fps/1"
want_s=$(scene_seconds "$scene" $hold)
want_frames=$(awk -v s="$want_s" -v f=$fps 'BEGIN { n = s * f; printf "%d\n", (n == int(n)) ? n : int(n) + 1 }')
frames=$(field nb_read_frames)
[ "$frames" = "$want_frames" ] || fail "$frames frames, want $want_frames ($want_s s at $fps fps)"
awk -v d="$(field duration)" -v s="$want_s" -v f=$fps 'BEGIN { e = d - s; if (e < 0) e = -e; exit !(e <= 1 / f) }' ||
  fail "duration $(field duration) s, want $want_s s within one frame (1/$fps s)"
echo "scene $want_s s: $frames frames, duration $(field duration) s"

# 2. The last frame against the still of the final state.
"$demo" --headless --script "$scene" --size ${w}x$h --out final.png 2>>err.txt || fail "--out: $(cat err.txt)"
ffmpeg -v error -i out/scene.mp4 -vf "select=eq(n\,$((frames - 1)))+eq(n\,0)" -vsync 0 frame%d.png ||
  fail "ffmpeg cannot decode out/scene.mp4"
# frame1.png is frame 0, frame2.png the last frame.
# Tolerance for H.264 in yuv420p at crf 20, measured on this scene at these settings: yuv420p
# keeps one colour sample per 2x2 pixels, so coloured one-pixel edges (rings, axes, HUD text)
# lose up to half their colour. That alone (final.png to yuv420p and back, no codec) gives a mean
# absolute error of 1.17 levels, 0.32% of pixels beyond 48 levels and a worst channel off by
# 147; with x264 at 8 fps the last frame measured mean 1.39, 0.54%, 154 (1.57, 0.38%, 146 at 24
# fps). Bounds: 48 levels, 1% of pixels beyond them, mean 2.5. They still tell one frame of
# motion apart: the frame before the final hold (1/8 s earlier) measured 2.57% beyond 48 and
# mean 3.34, and fails; the first frame measured 14.3% and 14.0.
tolerance=48 max_share=0.01 max_mean=2.5
"$compare" frame2.png final.png diff_last.png --tolerance $tolerance --max-share $max_share \
  --max-mean $max_mean || fail "the last frame does not match the --out image"
if "$compare" frame1.png final.png diff_first.png --tolerance $tolerance --max-share $max_share \
  --max-mean $max_mean >/dev/null 2>&1; then
  fail "the first frame matches the final state too: the tolerance tells nothing apart"
fi
echo "PASS"
