#!/usr/bin/env bash
# A screenshot that cannot be written, from the P key and from a script's screenshot line: one
# line on stderr, the same message on screen (top right, for 4 s, then gone), no file left
# behind, and the viewer goes on. The current folder is a 64 KiB tmpfs filled to its last
# block, then the same tmpfs remounted read-only (root passes every permission check, so a
# chmod would not do). Needs root to mount; skipped with the reason otherwise.
#
#   window_full_disk.sh DEMO GRAB WORKDIR
set -u
demo=$(realpath -m "$1") grab=$(realpath -m "$2") work=$(realpath -m "$3")
. "$(dirname "$0")/lib.sh"
need Xvfb xdotool
[ -d "$work/full" ] && umount -l "$work/full" 2>/dev/null
rm -rf "$work" && mkdir -p "$work/full" && cd "$work" || fail "cannot make $work"
mounted=''
trap 'window_cleanup; [ -n "$mounted" ] && umount -l "$work/full"' EXIT
mount -t tmpfs -o size=64k tmpfs full 2>mount.err ||
  skip "cannot mount a tmpfs for a full disk ($(tr -d '\n' <mount.err)): this test needs root"
mounted=1
dd if=/dev/zero of=full/filler bs=4k 2>/dev/null
[ "$(df --output=avail full | tail -n1 | tr -d ' ')" = 0 ] || fail "the tmpfs is not full"

# grab_stable NAME: the window's pixels once two grabs 0.3 s apart agree.
grab_stable() {
  "$grab" grab "$wid" "$1" || fail "cannot grab the window"
  for _ in $(seq 20); do
    sleep 0.3
    "$grab" grab "$wid" next.png || fail "cannot grab the window"
    [ "$("$grab" changed "$1" next.png)" = 0 ] && return 0
    mv next.png "$1"
  done
  fail "the window does not settle"
}
files_left() { ls -A full | grep -vx filler; }

start_xvfb 1280x800x24
# in_full ARGS...: the viewer started in the full folder.
in_full() {
  cd full || fail "cannot enter full/"
  start_demo --size 640x360 "$@"
  cd .. || fail "cannot leave full/"
}

# 1. The script's screenshot line (a viewer of its own: part 2 starts with no message on screen).
printf 'caption A full disk\nwait 1\nscreenshot scripted.png\n' >script.txt
in_full --script ../script.txt
wait_for_line demo.err "gimbal-demo: scripted.png: cannot write (No space left on device)" 20 ||
  fail "no message for the script's screenshot on a full disk"
echo "ok: script screenshot on a full disk: $(tail -n1 demo.err)"
quit_demo
[ "$(wc -l <demo.err)" -eq 1 ] || fail "stderr should hold exactly the script's message"
[ -z "$(files_left)" ] || fail "left behind on the full disk: $(files_left)"

# 2. The P key: stderr and the screen (top right), then the message goes after 4 s.
printf 'caption A full disk\n' >still.txt
in_full --script ../still.txt
grab_stable before.png
press p
wait_for_line demo.err "gimbal-demo: gimbal-demo-0001.png: cannot write (No space left on device)" 20 ||
  fail "no message for the P key on a full disk"
sleep 0.5
"$grab" grab "$wid" during.png || fail "cannot grab the window"
# At the top right (the stage may move aside for it: the layout test checks that it covers
# nothing that teaches).
read -r n x0 y0 x1 y1 <<<"$("$grab" changed before.png during.png 320 0 639 40)"
[ "$n" -ge 50 ] ||
  fail "the message is not on screen at the top right (changed: $n pixels in $x0,$y0-$x1,$y1)"
echo "ok: P on a full disk: $(tail -n1 demo.err); on screen: $n pixels changed in $x0,$y0-$x1,$y1"
sleep 4.5
grab_stable after.png
[ "$("$grab" changed before.png after.png)" = 0 ] || fail "the message stayed on screen after 4 s"
[ -z "$(files_left)" ] || fail "left behind on the full disk: $(files_left)"
alive || fail "the viewer ended"
echo "ok: the message went after 4 s; nothing left on the disk; the viewer runs"

# 3. A read-only folder.
mount -o remount,ro "$work/full" || fail "cannot remount the tmpfs read-only"
press p
wait_for_line demo.err "gimbal-demo: gimbal-demo-0001.png: cannot write (Read-only file system)" 20 ||
  fail "no message for the P key in a read-only folder"
echo "ok: P in a read-only folder: $(tail -n1 demo.err)"
quit_demo
[ "$(wc -l <demo.err)" -eq 2 ] || fail "stderr should hold exactly the two P messages"
exit 0
