#!/usr/bin/env bash
# Recording the window: a script's `record start FILE` / `record stop` around a 1 s animation
# gives an H.264 yuv420p MP4 at the window's size, 30 fps, about 1 s long; Shift+P starts and
# stops a numbered gimbal-demo-NNNN.mp4; closing the window while recording keeps the file;
# a frame of another size (the window resized) ends the recording and leaves no file. A Shift+P
# recording leaves out the viewer's own lines ("recording the window to ...", the status), as a
# screenshot does: its first frame's top right is a headless render's.
#
#   window_record.sh DEMO WORKDIR COMPARE
set -u
demo=$(realpath -m "$1") work=$(realpath -m "$2") compare=$(realpath -m "$3")
. "$(dirname "$0")/lib.sh"
need Xvfb xdotool ffprobe ffmpeg
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"
"$demo" --help | grep -q -- "--record" || skip "built without recording"

probe() {  # FILE: "codec width height pix_fmt fps duration" (ffprobe's order)
  ffprobe -v error -select_streams v:0 -show_entries stream=codec_name,pix_fmt,width,height,r_frame_rate \
    -show_entries format=duration -of default=noprint_wrappers=1:nokey=1 "$1" | tr '\n' ' '
}

printf 'record start clip.mp4\nanimate 1 turn outer 90\nrecord stop\n' >script.txt
start_xvfb
start_demo --size 640x360 --script script.txt
wait_for_line demo.out "wrote clip.mp4" 20 || fail "no 'wrote clip.mp4' after the scripted recording"
read -r codec w h fmt fps duration <<<"$(probe clip.mp4)"
[ "$codec $fmt ${w}x$h $fps" = "h264 yuv420p 640x360 30/1" ] ||
  fail "clip.mp4 is $codec $fmt ${w}x$h $fps, want h264 yuv420p 640x360 30/1"
# The video runs from the first frame drawn after `record start` to `record stop` at the end of
# the 1 s animation: about 1 s on an idle machine (0.967 s measured). Loaded, or under the
# sanitizers, the first frame comes late (the video is shorter: 0.867 s under ASan) and frames
# stall (the animation takes longer in the window: the viewer never jumps more than 0.25 s ahead).
awk -v d="$duration" 'BEGIN { exit !(d >= 0.5 && d <= 4) }' ||
  fail "clip.mp4 lasts $duration s, want about 1 s (0.5 to 4 under load)"
echo "ok: record start/stop in a script: $codec $fmt ${w}x$h $fps, $duration s"

press shift+p
wait_for_line demo.out "recording the window to gimbal-demo-0001.mp4" 10 || fail "Shift+P did not start"
press w w w
sleep 1
press shift+p
wait_for_line demo.out "wrote gimbal-demo-0001.mp4" 10 || fail "the second Shift+P did not stop it"
read -r codec w h fmt fps duration <<<"$(probe gimbal-demo-0001.mp4)"
awk -v d="$duration" 'BEGIN { exit !(d >= 0.5) }' || fail "gimbal-demo-0001.mp4 lasts $duration s"
echo "ok: Shift+P twice: gimbal-demo-0001.mp4, $duration s"
# Its first frame shows the state the script left (outer at 90) without the line "recording the
# window to gimbal-demo-0001.mp4" that the window showed at the top right meanwhile. H.264's
# rounding of a still frame stays well under 48 levels; the line's text is 100 and more.
printf 'animate 1 turn outer 90\n' >state.txt
"$demo" --headless --size 640x360 --script state.txt --out state.png || fail "headless render"
ffmpeg -v error -i gimbal-demo-0001.mp4 -frames:v 1 first.png || fail "cannot decode the first frame"
"$compare" first.png state.png diff-first.png --tolerance 48 --max-share 0.001 --max-mean 4 \
  --region 320,0,639,60 >compare.out || fail "the recording shows the viewer's notices: $(cat compare.out)"
echo "ok: the Shift+P recording's first frame has no notice at the top right: $(cat compare.out)"

press shift+p
wait_for_line demo.out "recording the window to gimbal-demo-0002.mp4" 10 || fail "Shift+P did not start again"
xdotool windowsize "$wid" 500 300 || fail "cannot resize"
wait_for_line demo.err "the window changed size while recording" 10 || fail "no message for the resize"
ls gimbal-demo-0002.mp4* >/dev/null 2>&1 && fail "a file was left by the recording the resize ended"
echo "ok: a resize ends the recording, nothing left: $(tail -n1 demo.err)"

press shift+p
wait_for_line demo.out "recording the window to gimbal-demo-0002.mp4" 10 || fail "no third recording"
sleep 0.5
quit_demo
grep -q "wrote gimbal-demo-0002.mp4" demo.out || fail "closing the window did not finish the file"
[ -n "$(probe gimbal-demo-0002.mp4)" ] || fail "gimbal-demo-0002.mp4 does not read back"
echo "ok: Esc while recording keeps the file"
[ "$(wc -l <demo.err)" -eq 1 ] || fail "stderr should hold only the resize message"
exit 0
