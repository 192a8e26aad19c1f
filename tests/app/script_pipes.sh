#!/usr/bin/env bash
# --script from anywhere a shell can give it: standard input (-), a pipe (<(...)), a FIFO, and
# an endless device or pipe, which is refused by the same caps as a file.
#   script_pipes.sh DEMO
set -u
demo=$1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
want_angles() {  # NAME OUTPUT
  case "$2" in
    *'"angles_deg": [30, 90, 0]'*) echo "ok: $1" ;;
    *) fail "$1 printed no state with angles 30 90 0: $2" ;;
  esac
}

out=$(echo 'euler 30 90 0' | "$demo" --script - --print-state 2>&1) || fail "stdin: exit $?"
want_angles "echo ... | --script -" "$out"
out=$("$demo" --script <(echo 'euler 30 90 0') --print-state 2>&1) || fail "<(...): exit $?"
want_angles "--script <(...)" "$out"

work=$(mktemp -d) && trap 'rm -rf "$work"' EXIT
mkfifo "$work/fifo"
(sleep 0.3; echo 'euler 30 90 0' >"$work/fifo") &
out=$(timeout 10 "$demo" --script "$work/fifo" --print-state 2>&1) || fail "FIFO: exit $?"
want_angles "--script FIFO (the writer comes later)" "$out"
wait

err=$(echo 'frobnicate' | "$demo" --script - --print-state 2>&1 >/dev/null)
rc=$?
[ $rc -eq 1 ] && [ "$err" = "gimbal-demo: <stdin>:1: unknown command 'frobnicate' (known: $(
  "$demo" --commands | cut -d' ' -f1 | tr '\n' ' ' | sed 's/ $//'))" ] &&
  echo "ok: a bad line on stdin names <stdin>:1" || fail "bad stdin line: exit $rc, '$err'"

err=$(timeout 20 bash -c "yes reset | '$demo' --script - --print-state" 2>&1 >/dev/null)
rc=$?
[ $rc -eq 1 ] && [ "$err" = "gimbal-demo: <stdin>: script file is larger than 4 MiB" ] &&
  echo "ok: an endless pipe stops at 4 MiB" || fail "endless pipe: exit $rc, '$err'"

err=$(timeout 20 "$demo" --script /dev/zero --print-state 2>&1 >/dev/null)
rc=$?
[ $rc -eq 1 ] && [ "$err" = "gimbal-demo: /dev/zero:1: not a text file (NUL byte)" ] &&
  echo "ok: /dev/zero is refused" || fail "/dev/zero: exit $rc, '$err'"
exit $((fails > 0))
