#!/usr/bin/env bash
# gimbal-demo --headless --batch through the real binary: a folder, a list file, standard input,
# and every kind of bad list: each bad entry gets one line, the batch goes on, the summary is the
# last line and the exit status says whether anything failed. Exit 77 (skip) with no GL context.
#   batch_test.sh DEMO
set -u
demo=$(realpath "$1")
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
ok() { echo "ok: $*"; }
work=$(mktemp -d) && trap 'rm -rf "$work"' EXIT

if ! "$demo" --headless --size 8x8 --out "$work/probe.png" >/dev/null 2>&1; then
  echo "skip: no headless GL context here"
  exit 77
fi

# 1. A folder: every *.txt in name order, to --out-dir/NAME.png, with NAME.json beside it.
mkdir -p "$work/scenes"
echo 'euler 30 90 0' >"$work/scenes/b_lock.txt"
echo 'mode quaternion' >"$work/scenes/a_quat.txt"
echo 'not a script' >"$work/scenes/notes.md"
out=$("$demo" --headless --size 64x36 --batch "$work/scenes" --out-dir "$work/out" \
  --print-state 2>"$work/err")
rc=$?
[ $rc -eq 0 ] && [ "$out" = "2 rendered, 0 failed" ] && [ ! -s "$work/err" ] &&
  ok "folder: 2 rendered" || fail "folder: exit $rc, stdout '$out', stderr $(cat "$work/err")"
for n in a_quat b_lock; do
  [ -s "$work/out/$n.png" ] && [ -s "$work/out/$n.json" ] || fail "folder: no $n.png / $n.json"
done
grep -q '"angles_deg": \[30, 90, 0\]' "$work/out/b_lock.json" && ok "folder: b_lock.json state" ||
  fail "folder: b_lock.json does not hold the script's state"
grep -q '"mode": "quaternion"' "$work/out/a_quat.json" || fail "folder: a_quat.json mode"
[ -z "$(ls "$work/out" | grep -v -E '^(a_quat|b_lock)\.(png|json)$')" ] ||
  fail "folder: stray files in --out-dir: $(ls "$work/out")"
err=$("$demo" --headless --batch "$work/scenes" 2>&1 >/dev/null)
[ "$err" = "gimbal-demo: $work/scenes: a folder of scripts needs --out-dir DIR for its images" ] &&
  ok "folder without --out-dir" || fail "folder without --out-dir: '$err'"

# --print-layout with --print-state: one object, its layout the one-shot --print-layout's.
out=$("$demo" --headless --size 320x180 --batch "$work/scenes" --out-dir "$work/out_pl" \
  --print-state --print-layout 2>&1)
"$demo" --print-layout --size 320x180 --script "$work/scenes/b_lock.txt" >"$work/layout.json"
python3 - "$work/out_pl/b_lock.json" "$work/layout.json" <<'PY' && ok "state + layout JSON" ||
import json, sys
both, alone = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
sys.exit(0 if both["layout"] == alone and both["state"]["angles_deg"] == [30, 90, 0] else 1)
PY
  fail "--print-state --print-layout: $out; $(head -c 300 "$work/out_pl/b_lock.json")"

# 2. A list with bad lines among good ones: one line each, the good ones render, exit 1.
printf 'euler 10 20 30\nfrobnicate\n' >"$work/bad_line.txt"
cat >"$work/list.txt" <<LIST
# comment
scenes/b_lock.txt lock.png 32x18
missing.txt missing.png
scenes/a_quat.txt quat.png 0x5
bad_line.txt bad.png
scenes/a_quat.txt quat.jpg
scenes/a_quat.txt quat.png
LIST
out=$("$demo" --headless --batch "$work/list.txt" --out-dir "$work/out2" 2>"$work/err")
rc=$?
[ $rc -eq 1 ] && [ "$(echo "$out" | tail -n 1)" = "2 rendered, 4 failed" ] &&
  ok "list: 2 rendered, 4 failed, exit 1" || fail "list: exit $rc, stdout '$out'"
expect_err() {  # WHAT PATTERN
  grep -q -- "$2" "$work/err" && ok "$1" || fail "$1: no line like '$2' in: $(cat "$work/err")"
}
expect_err "missing script" "^$work/list.txt:3: $work/missing.txt: cannot open script file"
expect_err "bad size" "^$work/list.txt:4: size '0x5': each side must be from 1 to 8192 pixels$"
expect_err "bad script line" "^$work/bad_line.txt:2: unknown command 'frobnicate'"
expect_err "not a .png" "^$work/list.txt:6: image 'quat.jpg': the file name must end in .png$"
[ "$(wc -l <"$work/err")" -eq 4 ] || fail "list: not one line per bad entry: $(cat "$work/err")"
[ -s "$work/out2/lock.png" ] && [ -s "$work/out2/quat.png" ] && [ ! -e "$work/out2/bad.png" ] &&
  [ ! -e "$work/out2/missing.png" ] && ok "list: good images only" || fail "list: $(ls "$work/out2")"
python3 - "$work/out2/lock.png" <<'PY' || fail "list: lock.png is not 32x18"
import struct, sys
d = open(sys.argv[1], 'rb').read(24)
sys.exit(0 if struct.unpack('>II', d[16:24]) == (32, 18) else 1)
PY

# 3. The same list on standard input: paths from the current folder.
out=$(cd "$work" && printf 'scenes/b_lock.txt stdin.png 16x16\n' |
  "$demo" --headless --batch - --out-dir out3 2>&1)
[ $? -eq 0 ] && [ "$out" = "1 rendered, 0 failed" ] && [ -s "$work/out3/stdin.png" ] &&
  ok "list on stdin" || fail "list on stdin: '$out'"

# 4. An --out-dir that cannot be made: one line, exit 1, before any rendering.
touch "$work/a_file"
err=$("$demo" --headless --batch "$work/list.txt" --out-dir "$work/a_file/sub" 2>&1 >/dev/null)
rc=$?
[ $rc -eq 1 ] && [ "$(echo "$err" | wc -l)" -eq 1 ] &&
  [[ "$err" == "gimbal-demo: $work/a_file/sub: cannot make the --out-dir folder ("* ]] &&
  ok "unwritable --out-dir" || fail "unwritable --out-dir: exit $rc, '$err'"

# 5. A list of 10^6 lines, and /dev/zero: refused whole, at once, in one line.
python3 -c "
import sys
with open(sys.argv[1], 'w') as f:
    f.write('scenes/b_lock.txt x.png\n' * 1000000)" "$work/huge.txt"
start=$(date +%s)
err=$(timeout 60 "$demo" --headless --batch "$work/huge.txt" --out-dir "$work/out4" 2>&1 >/dev/null)
rc=$?
[ $rc -eq 1 ] &&
  [ "$err" = "gimbal-demo: $work/huge.txt: the list is larger than 16 MiB; a batch takes at most 10000 entries" ] &&
  [ ! -e "$work/out4" ] && ok "10^6-line list refused" || fail "10^6-line list: exit $rc, '$err'"
head -n 10001 "$work/huge.txt" >"$work/over.txt"
err=$(timeout 60 "$demo" --headless --batch "$work/over.txt" --out-dir "$work/out4" 2>&1 >/dev/null)
[ "$err" = "gimbal-demo: $work/over.txt:10001: more than 10000 entries; a batch takes at most that many (split the list)" ] &&
  ok "10001 entries refused" || fail "10001 entries: '$err'"
err=$(timeout 20 "$demo" --headless --batch /dev/zero --out-dir "$work/out4" 2>&1 >/dev/null)
rc=$?
[ $rc -eq 1 ] && [[ "$err" == "gimbal-demo: /dev/zero: the list is larger than"* ]] &&
  ok "/dev/zero refused" || fail "/dev/zero: exit $rc, '$err'"
[ $(( $(date +%s) - start )) -lt 30 ] || fail "refusing the big lists took over 30 s"

# 6. A script that would run for hours: stopped at its line by --time-limit, the next one renders.
# One `repeat` line alone is 10^8 products (seconds): the limit stops it inside the line, too.
{ echo 'mode quaternion'; for _ in $(seq 1000); do echo 'repeat 100000000 rotate y 1'; done; } \
  >"$work/loops.txt"
printf 'loops.txt loops.png 16x16\nscenes/b_lock.txt after.png 16x16\n' >"$work/loop_list.txt"
start=$(date +%s)
out=$(timeout 120 "$demo" --headless --batch "$work/loop_list.txt" --out-dir "$work/out5" \
  --time-limit 1 2>"$work/err")
rc=$?
[ $rc -eq 1 ] && [ "$(echo "$out" | tail -n 1)" = "1 rendered, 1 failed" ] &&
  grep -q "^$work/loops.txt:2: still running after 1 s, the time limit for one script (--time-limit)$" \
    "$work/err" && [ -s "$work/out5/after.png" ] && [ ! -e "$work/out5/loops.png" ] &&
  ok "a looping script stopped, the batch went on" ||
  fail "looping script: exit $rc, '$out', $(cat "$work/err")"
[ $(( $(date +%s) - start )) -lt 30 ] || fail "the time limit did not stop the script in time"

[ -z "$(find "$work" -name '*.tmp-*')" ] || fail "temporary files left: $(find "$work" -name '*.tmp-*')"
[ $fails -eq 0 ] && echo "all batch cases passed" || echo "$fails batch case(s) failed"
[ $fails -eq 0 ]
