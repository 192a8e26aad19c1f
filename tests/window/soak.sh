#!/usr/bin/env bash
# Soak: the real window driven for SECONDS with random keys from the whole key table (read from
# the program, `gimbal-demo --key-table`, so keys added later are pressed too; all but Esc and
# Shift+P, record), 20 a second, after a tour of every mode, panel and scene (3a below), trails
# on at the start, lecture scenes started and left, screenshots taken, and GIMBAL_GL_DEBUG=1, so
# any GL error stops the viewer inside the failing call. Checks: the viewer runs throughout; its resident memory grows less than 5 MiB from 30 s (10 s in a short
# soak) to the end; no GL error; the last screenshot, taken after keys that set a known state (HUD to its smallest,
# then lecture scene N played to its end with Space, then P followed at once by more keys),
# matches a headless render of that state. Prints the RSS at 30 s and at the end.
#
#   soak.sh DEMO COMPARE WORKDIR START_SCRIPT SCENE_NUMBER SCENE_FILE SECONDS TOLERANCE MAX_SHARE MAX_MEAN
#
# SECONDS is CI's length: .ci/run sets GIMBAL_TEST_FULL=1. Without it (the README's test command)
# the soak runs 20 s with the same checks; memory is then compared from 10 s on (from 30 s in a
# soak of a minute or more).
# GIMBAL_SOAK_SECONDS overrides both (the long run: 1800, see tests/window/README.md); GIMBAL_SOAK_SEED repeats a run's key sequence (it prints its seed);
# GIMBAL_SOAK_NO_MEMORY_CHECK=REASON reports the memory figures without judging them (the
# sanitizer build).
set -u
demo=$(realpath -m "$1") compare=$(realpath -m "$2") work=$(realpath -m "$3")
start=$(realpath -m "$4") scene_number=$5 scene_file=$(realpath -m "$6")
seconds=$7 tolerance=$8 max_share=$9 max_mean=${10}
[ "${GIMBAL_TEST_FULL:-0}" = 1 ] || [ "$seconds" -le 20 ] || seconds=20
seconds=${GIMBAL_SOAK_SECONDS:-$seconds}
. "$(dirname "$0")/lib.sh"
need Xvfb xdotool
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"
# Memory is compared from `from` s on, between the floors of two windows of `window` s: the first
# after `from`, the last before the keys end.
from=30 window=30
[ "$seconds" -ge 90 ] || window=10
[ "$seconds" -ge 60 ] || from=10 window=5
[ "$seconds" -ge $((from + 2 * window)) ] ||
  fail "a soak of $seconds s is too short to compare memory from $from s on over ${window}-s windows"

readonly kMaxGrowthKiB=5120
seed=${GIMBAL_SOAK_SEED:-$(( $(date +%s) % 32768 ))}
RANDOM=$seed

# 1. The key table, as xdotool key names. A key name this list lacks fails the test: add it.
keysym() {
  case "$1" in
    [A-Z]) printf '%s' "$1" | tr A-Z a-z ;;
    [0-9] | F[0-9] | F1[0-2] | Home | End | Tab) printf '%s' "$1" ;;
    Space) echo space ;;
    Enter) echo Return ;;
    Esc) echo Escape ;;
    +) echo equal ;;  # the viewer takes '=' (unshifted '+') and keypad + as +
    -) echo minus ;;
    PgUp) echo Prior ;;
    PgDn) echo Next ;;
    .) echo period ;;
    *) return 1 ;;
  esac
}
plain=() scenes=()
while IFS=$'\t' read -r key shift text; do
  sym=$(keysym "$key") || fail "no xdotool name for key '$key' (add it to keysym in soak.sh)"
  [ "$shift" = shift ] && sym="shift+$sym"
  case "$text" in
    quit) ;;
    record*) ;;  # an encoder running holds memory on purpose: window.record tests recording
    scene* | "leave the scene" | "next scene" | "previous scene") scenes+=("$sym") ;;
    *) plain+=("$sym") ;;
  esac
done < <("$demo" --key-table)
[ ${#plain[@]} -ge 20 ] && [ ${#scenes[@]} -ge 5 ] || fail "the key table looks wrong"
echo "soak: ${seconds} s, seed $seed, ${#plain[@]} keys + ${#scenes[@]} scene keys: ${plain[*]} ${scenes[*]}"

# 2. The viewer, and its resident memory once a second.
start_xvfb 1280x800x24
export GIMBAL_GL_DEBUG=1
start_demo --size 640x360 --script "$start"
began=$(date +%s)
( while kill -0 "$demo_pid" 2>/dev/null; do
    echo "$(( $(date +%s) - began )) $(awk '/^VmRSS:/ { print $2 }' "/proc/$demo_pid/status" 2>/dev/null)"
    sleep 1
  done ) >rss.log &
sampler=$!

# 3a. A tour first: every mode with each plot, the forms and vector panels, the help and the
#    detail HUD, the HUD from its largest to its smallest, and every lecture scene started. What a
#    state needs the first time it is drawn (llvmpipe's compiled shader variants for it, a text
#    atlas, a panel's buffers) stays allocated; first seen after the memory baseline, it read as
#    growth (seed 28742 in CI: +6.9 MiB in one step at 81 s, flat for the 100 s after it). A leak
#    still grows from the baseline on.
tour=()
for _ in 1 2 3 4 5; do  # M cycles through the five modes
  tour+=(k k k k i x k k k k i x h h v v m)
done
for _ in $(seq 8); do tour+=(equal); done
for _ in $(seq 12); do tour+=(minus); done
for n in 1 2 3 4 5 6 7 8 9; do tour+=("$n" space space); done
tour+=(0)
echo "0 tour: ${tour[*]}" >>keys.log
press "${tour[@]}"

# 3b. Random keys, twenty a batch (30 ms apart, so with xdotool's own start about 20 a second);
#    a scene key one time in twelve, so that what a scene sets up lasts long enough to be played
#    with.
sent=0 shots_before=0
while [ $(( $(date +%s) - began )) -lt "$seconds" ]; do
  batch=()
  for _ in $(seq 20); do
    if [ $((RANDOM % 12)) -eq 0 ]; then batch+=("${scenes[RANDOM % ${#scenes[@]}]}")
    else batch+=("${plain[RANDOM % ${#plain[@]}]}"); fi
  done
  alive || fail "the viewer ended during the soak, after $sent keys"
  # keys.log: each batch with the second it was sent in, beside rss.log's samples.
  echo "$(( $(date +%s) - began )) ${batch[*]}" >>keys.log
  xdotool key --window "$wid" --delay 30 "${batch[@]}" 2>/dev/null ||
    fail "xdotool could not send keys"
  sent=$((sent + 20))
  # Screenshots pile up (about one a second); keep the folder small on long runs.
  [ $((sent % 400)) -eq 0 ] && find . -maxdepth 1 -name 'gimbal-demo-*.png' -mmin +1 -delete
done
ended=$(( $(date +%s) - began ))
shots=$(grep -c '^gimbal-demo: wrote ' demo.out)

# 4. A known state: the HUD at its smallest (12 steps down from anywhere), lecture scene N from
#    its start to its end (Space skips each wait, animation and step), then P and at once more
#    keys, which must not reach the screenshot.
minus=() spaces=()
for _ in $(seq 12); do minus+=(minus); done
# Scene 3 needs 14 (9 animations, 3 waits, 2 steps); twice that, and more do nothing at its end.
for _ in $(seq 30); do spaces+=(space); done
press "${minus[@]}" "$scene_number"
xdotool key --window "$wid" --delay 150 "${spaces[@]}" || fail "xdotool could not send Space"
sleep 1
wrote=$(grep -c '^gimbal-demo: wrote ' demo.out)
press p w w w m g
for _ in $(seq 600); do
  [ "$(grep -c '^gimbal-demo: wrote ' demo.out)" -gt "$wrote" ] && break
  alive || break
  sleep 0.05
done
final=$(grep '^gimbal-demo: wrote ' demo.out | sed -n "$((wrote + 1))s/^gimbal-demo: wrote //p")
[ -n "$final" ] && [ -f "$final" ] || fail "no final screenshot"
mv "$final" final-window.png
quit_demo
kill "$sampler" 2>/dev/null

# 5. The checks.
grep -q "GL error\|GL_DEBUG\|KHR_debug" demo.err && fail "a GL error was reported"
# RSS moves by a few MiB from frame to frame (screenshot buffers, llvmpipe's per-frame memory),
# and by several MiB with the state shown: a mode with more text and geometry holds more while
# it is on screen, and the random keys can rest in one for 15 s (a CI run: 121 MiB throughout,
# 127 MiB from 160 to 179 s in complex mode with the forms panel, 122 MiB again after). So each
# end is the floor, the lowest one-second sample, of a window (see `from` and `window` above):
# the first after `from`, and the last of the random keys. A leak raises the floor; a state's
# working set raises only the samples taken while it is shown.
floor() { awk -v a="$1" -v b="$2" '$1 >= a && $1 < b && $2 != "" { print $2 }' rss.log |
  sort -n | head -n 1; }
rss30=$(floor "$from" $((from + window)))
rss_end=$(floor $((ended - window)) "$ended")
rss_max=$(awk -v a="$from" -v e="$ended" '$1 >= a && $1 < e && $2 > m { m = $2 } END { print m + 0 }' rss.log)
[ -n "$rss30" ] && [ -n "$rss_end" ] || fail "no memory figures (rss.log: $(tail -n3 rss.log))"
growth=$((rss_end - rss30))
printf 'soak: %d keys in %d s (%d a second), %d screenshots; RSS (lowest of %d s) %d KiB from %d s, %d KiB at the end: %+d KiB (limit %d); highest after %d s %d KiB\n' \
  "$sent" "$ended" $((sent / ended)) "$shots" "$window" "$rss30" "$from" "$rss_end" "$growth" "$kMaxGrowthKiB" "$from" "$rss_max"
if [ -n "${GIMBAL_SOAK_NO_MEMORY_CHECK:-}" ]; then
  echo "soak: memory growth not checked here: $GIMBAL_SOAK_NO_MEMORY_CHECK"
else
  [ "$growth" -lt "$kMaxGrowthKiB" ] || fail "resident memory grew by $growth KiB after $from s"
fi
{ for _ in $(seq 12); do echo "hud smaller"; done; cat "$scene_file"; } >final.txt
"$demo" --headless --size 640x360 --script final.txt --out final-headless.png ||
  fail "the headless render of the final state failed"
"$compare" final-window.png final-headless.png final-diff.png --tolerance "$tolerance" \
  --max-share "$max_share" --max-mean "$max_mean" ||
  fail "the last screenshot differs from the headless render of the same state (final-diff.png)"
echo "ok: the last screenshot matches the headless render of the same state"
exit 0
