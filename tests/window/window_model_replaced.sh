#!/usr/bin/env bash
# The --model file replaced while the viewer runs. A broken file in its place: one line on
# stderr, the message on screen, and the model on screen stays (the screenshot still matches a
# headless render with the first model). A valid model in its place: reloaded and drawn (the
# screenshot matches a headless render with the new model). The file removed: a message, and
# the model stays. The viewer keeps running throughout and quits with Esc, status 0.
#
#   window_model_replaced.sh DEMO COMPARE GRAB WORKDIR FIRST.glb SECOND.glb TOLERANCE MAX_SHARE MAX_MEAN
set -u
demo=$(realpath -m "$1") compare=$(realpath -m "$2") grab=$(realpath -m "$3")
work=$(realpath -m "$4") first=$(realpath -m "$5") second=$(realpath -m "$6")
tolerance=$7 max_share=$8 max_mean=$9
. "$(dirname "$0")/lib.sh"
need Xvfb xdotool
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"

matches() {  # SHOT MODEL
  "$demo" --headless --size 640x360 --model "$2" --out "ref-$(basename "$2").png" ||
    fail "headless render with $2 failed"
  "$compare" "$1" "ref-$(basename "$2").png" "diff-$1" --tolerance "$tolerance" \
    --max-share "$max_share" --max-mean "$max_mean" || fail "$1 is not the render with $2"
}
# replace_with SOURCE: a new file under the model's name, as an editor or exporter saves it.
replace_with() { cp "$1" model.tmp && mv -f model.tmp model.glb; }
shot=0 name=''
screenshot() {  # P, then the numbered screenshot's name in $name
  shot=$((shot + 1))
  name=$(printf 'gimbal-demo-%04d.png' "$shot")
  press p
  wait_for_file "$name" 30 || fail "no screenshot $name"
}

cp "$first" model.glb
start_xvfb
start_demo --size 640x360 --model model.glb
sleep 1
"$grab" grab "$wid" before.png || fail "cannot grab the window"

printf 'solid cube\nfacet normal 0 0 1\n' >broken.glb
replace_with broken.glb
wait_for_line demo.err "gimbal-demo: model.glb: not a glTF file" 10 ||
  fail "no message for a broken model file"
grep -q "; the model on screen stays$" demo.err ||
  fail "the message does not say the model on screen stays"
sleep 0.3
"$grab" grab "$wid" during.png || fail "cannot grab the window"
# The status line is right-aligned at the top (the stage may move aside for it: the layout test
# checks that it covers nothing that teaches).
read -r n x0 y0 x1 y1 <<<"$("$grab" changed before.png during.png 320 0 639 40)"
[ "$n" -ge 50 ] && [ "$x1" -ge 560 ] ||
  fail "the message is not on screen at the top right (changed: $n pixels in $x0,$y0-$x1,$y1)"
screenshot && matches "$name" "$first"
echo "ok: a broken file replaced the model: $(tail -n1 demo.err); on screen; the first model stays"

replace_with "$second"
wait_for_line demo.out "model.glb: the model file changed on disk: reloaded" 10 ||
  fail "the valid new model was not reloaded"
screenshot && matches "$name" "$second"
echo "ok: a valid model replaced it: reloaded and drawn"

rm model.glb
wait_for_line demo.err "model.glb: the model file was removed or renamed; the model on screen stays" 10 ||
  fail "no message for a removed model file"
screenshot && matches "$name" "$second"
echo "ok: the file removed: $(tail -n1 demo.err)"
quit_demo
[ "$(wc -l <demo.err)" -eq 2 ] || fail "stderr should hold exactly the two messages"
exit 0
