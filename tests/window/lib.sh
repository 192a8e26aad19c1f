# Shared by the window tests (source it after setting `work`, an empty folder, and `demo`): our
# own Xvfb, the viewer under it, waiting for windows, files and lines. Exit codes: 0 pass,
# 1 fail, 77 skipped (a tool is missing or the machine forbids what the test needs).

skip() { echo "SKIPPED: $*"; exit 77; }
fail() {
  echo "FAIL: $*"
  for f in demo.out demo.err; do [ -s "$work/$f" ] && sed "s/^/  $f: /" "$work/$f"; done
  exit 1
}
need() { for t; do command -v "$t" >/dev/null 2>&1 || skip "$t is not installed"; done; }

xvfb_pid='' demo_pid='' wid=''
window_cleanup() {
  [ -n "$demo_pid" ] && kill "$demo_pid" 2>/dev/null
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null
  wait 2>/dev/null
}
trap window_cleanup EXIT

# start_xvfb [SCREEN]: our own X server. -displayfd makes Xvfb pick a free display itself and
# write it once it accepts connections; -noreset keeps root-window properties (Xft.dpi) when
# the last client leaves.
start_xvfb() {
  rm -f "$work/display.txt"
  Xvfb -displayfd 3 -screen 0 "${1:-1280x800x24}" -nolisten tcp -noreset \
    3>"$work/display.txt" >"$work/xvfb.log" 2>&1 &
  xvfb_pid=$!
  for _ in $(seq 200); do
    [ -s "$work/display.txt" ] && break
    kill -0 "$xvfb_pid" 2>/dev/null || break
    sleep 0.05
  done
  [ -s "$work/display.txt" ] || fail "Xvfb did not start: $(cat "$work/xvfb.log")"
  export DISPLAY=":$(head -n1 "$work/display.txt")"
  unset WAYLAND_DISPLAY
}

# start_demo ARGS...: the viewer in the current folder, stdout and stderr to $work/demo.out and
# demo.err; sets demo_pid and wid (its window).
start_demo() {
  "$demo" "$@" >"$work/demo.out" 2>"$work/demo.err" &
  demo_pid=$!
  wid=$(timeout 30 xdotool search --sync --onlyvisible --name '^gimbal-demo$' 2>/dev/null | head -n1)
  [ -n "$wid" ] || fail "no gimbal-demo window appeared on $DISPLAY"
}

alive() { kill -0 "$demo_pid" 2>/dev/null; }

# wait_for_file FILE [SECONDS]
wait_for_file() {
  local n=$(( ${2:-15} * 20 ))
  for _ in $(seq "$n"); do [ -e "$1" ] && return 0; alive || return 1; sleep 0.05; done
  return 1
}

# wait_for_line FILE TEXT [SECONDS]: a line of FILE contains TEXT (fixed string).
wait_for_line() {
  local n=$(( ${3:-15} * 20 ))
  for _ in $(seq "$n"); do grep -qF -- "$2" "$1" && return 0; alive || break; sleep 0.05; done
  grep -qF -- "$2" "$1"
}

# at_rest N: the viewer (started with GIMBAL_FRAME_STATS=1) has printed N "frames ..." lines,
# one each time scene time stops passing after two frames or more were drawn in it (an
# animation, a plot that moves while a scene waits): the scene rests at a step, whatever this
# machine's speed. A wait over a still picture draws one frame and prints none. Fails after 30 s.
at_rest() {
  local n=0
  for _ in $(seq 600); do
    n=$(grep -c '^gimbal-demo: frames ' "$work/demo.out")
    [ "$n" -ge "$1" ] && return 0
    alive || break
    sleep 0.05
  done
  fail "the scene did not come to rest $1 time(s) within 30 s (rests seen: $n)"
}

# png_size FILE: "WIDTHxHEIGHT" from the IHDR chunk.
png_size() {
  od -An -tu1 -j16 -N8 "$1" |
    awk '{ printf "%dx%d", (($1 * 256 + $2) * 256 + $3) * 256 + $4, (($5 * 256 + $6) * 256 + $7) * 256 + $8 }'
}

# press KEYS...: real key presses to the viewer's window.
press() {
  xdotool key --window "$wid" --delay 40 "$@" 2>"$work/xdotool.err" ||
    fail "xdotool could not send $* to $wid: $(cat "$work/xdotool.err")"
}

# quit_demo: Esc, then exit status 0 within 20 s. (xdotool may report BadWindow for the key
# release after the window has gone; that is harmless.)
quit_demo() {
  xdotool key --window "$wid" Escape 2>/dev/null
  for _ in $(seq 400); do alive || break; sleep 0.05; done
  alive && fail "Esc did not close the window within 20 s"
  wait "$demo_pid"
  local rc=$?
  demo_pid=''
  [ $rc -eq 0 ] || fail "gimbal-demo exited with status $rc after Esc"
}

# shoot: the screenshot key (P), then wait for its numbered file; sets $shot to the file's name.
shots=0 shot=''
shoot() {
  shots=$((shots + 1))
  shot=$(printf 'gimbal-demo-%04d.png' "$shots")
  press p
  for _ in $(seq 200); do [ -e "$shot" ] && break; sleep 0.05; done
  [ -e "$shot" ] || fail "no $shot"
}

# same ACTUAL EXPECTED WHAT: compare_png within the suite's thresholds (the caller sets compare,
# tolerance, max_share and max_mean), else fail naming WHAT and the diff image.
same() {
  "$compare" "$1" "$2" "diff-$1" --tolerance "$tolerance" --max-share "$max_share" \
    --max-mean "$max_mean" >/dev/null || fail "$3: $1 differs from $2 (diff-$1)"
}
