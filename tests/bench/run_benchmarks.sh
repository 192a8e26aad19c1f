#!/usr/bin/env bash
# Runs every benchmark of tests/bench against an existing build and prints one table of figures and
# ratios (each ratio against a baseline measured in the same run). Builds nothing.
#
#   tests/bench/run_benchmarks.sh BUILD_DIR
#
# Environment: BENCH_REPS (default 7) repetitions for frames and one-shot processes, medians
# reported; BENCH_GOLDEN_REPS (default 3) runs of the golden suite; BENCH_SIZE_ONESHOT (default
# 1280x720). Needs: the build's gimbal-demo and tests/bench programs; for the f3d comparison f3d
# and Xvfb (apt-get install -y f3d xvfb), skipped with a note when absent. About 2-3 minutes on
# 2 cores.
set -euo pipefail

if [[ $# -ne 1 || ! -d $1 ]]; then
  echo "usage: $0 BUILD_DIR" >&2
  exit 2
fi
BUILD=$(cd "$1" && pwd)
SRC=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
REPS=${BENCH_REPS:-7}
GOLDEN_REPS=${BENCH_GOLDEN_REPS:-3}
ONESHOT=${BENCH_SIZE_ONESHOT:-1280x720}
DEMO=$BUILD/src/gimbal-demo
BENCH=$BUILD/tests/bench
for exe in "$DEMO" "$BENCH/frame_bench" "$BENCH/bench_floor_process" "$BENCH/bench_spawn" \
           "$BENCH/accumulate_bench" "$BENCH/motion_bench"; do
  if [[ ! -x $exe ]]; then
    echo "$0: $exe is missing: build first (cmake --build $BUILD)" >&2
    exit 1
  fi
done

TMP=$(mktemp -d "${TMPDIR:-/tmp}/gimbal-bench.XXXXXX")
XVFB_PID=""
cleanup() {
  if [[ -n $XVFB_PID ]]; then kill "$XVFB_PID" 2>/dev/null || true; wait "$XVFB_PID" 2>/dev/null || true; fi
  rm -rf "$TMP"
}
trap cleanup EXIT

now() { date +%s.%N; }
T_START=$(now)
section() { printf '\n==== %s ====\n' "$1"; }

# ---------------------------------------------------------------------------------------------
section "machine"
NPROC=$(nproc)
CPU=$(awk -F': *' '/^model name/ {print $2; exit}' /proc/cpuinfo)
LOAD_START=$(cut -d' ' -f1-3 /proc/loadavg)
echo "nproc $NPROC, CPU $CPU, load average at start $LOAD_START"

# ---------------------------------------------------------------------------------------------
section "steady-state frames (frame_bench)"
frame_rc=0
"$BENCH/frame_bench" --reps "$REPS" --breakdown | tee "$TMP/frame.txt" || frame_rc=$?
if [[ $frame_rc -eq 77 ]]; then
  echo "(no headless GL backend makes a context here: no frame or one-shot figures)"
elif [[ $frame_rc -ne 0 ]]; then
  echo "$0: frame_bench failed (exit $frame_rc)" >&2
  exit 1
fi

# ---------------------------------------------------------------------------------------------
section "one-shot processes at $ONESHOT (bench_spawn: wall time, peak RSS of the child via wait4)"
W=${ONESHOT%x*}
H=${ONESHOT#*x}
backends=$(awk '$1 == "@gl" {print $2}' "$TMP/frame.txt")
cmds=()
for b in $backends; do
  cmds+=("ours-$b=$DEMO --headless --backend $b --size $ONESHOT --out $TMP/ours-$b.png")
  cmds+=("floor-$b=$BENCH/bench_floor_process --backend $b --size $ONESHOT --out $TMP/floor-$b.png")
done
F3D_NOTE=""
if command -v f3d >/dev/null && command -v Xvfb >/dev/null; then
  # One Xvfb for the whole run, started here and outside f3d's timing: each f3d process is timed
  # with DISPLAY set, from fork to exit. (-displayfd: Xvfb picks a free display and reports it.)
  Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp 3>"$TMP/display" >"$TMP/xvfb.log" 2>&1 &
  XVFB_PID=$!
  for _ in $(seq 100); do [[ -s $TMP/display ]] && break; sleep 0.05; done
  if [[ ! -s $TMP/display ]]; then
    echo "Xvfb did not start:" >&2
    cat "$TMP/xvfb.log" >&2
    exit 1
  fi
  DISP=:$(head -n1 "$TMP/display")
  # --dry-run: no configuration file, f3d's defaults; same asset, same size.
  cmds+=("f3d=DISPLAY=$DISP f3d --dry-run --quiet --output $TMP/f3d.png --resolution $W,$H $SRC/assets/aircraft.glb")
  F3D_NOTE="f3d $(f3d --version 2>/dev/null | awk '/^f3d/ {print $2; exit}'), Xvfb $DISP started once outside the timing"
else
  F3D_NOTE="f3d or Xvfb not installed (apt-get install -y f3d xvfb): no f3d comparison"
fi
echo "$F3D_NOTE"
: >"$TMP/spawn.txt"
if [[ ${#cmds[@]} -gt 0 ]]; then
  "$BENCH/bench_spawn" --reps "$REPS" --warmup 1 "${cmds[@]}" | tee "$TMP/spawn.txt"
fi
if [[ -n $XVFB_PID ]]; then
  # For reference: f3d the usual way, `xvfb-run -a f3d ...`, Xvfb's start and stop inside.
  if command -v xvfb-run >/dev/null; then
    "$BENCH/bench_spawn" --reps 3 --warmup 0 \
      "f3d-xvfb-run=xvfb-run -a f3d --dry-run --quiet --output $TMP/f3d-run.png --resolution $W,$H $SRC/assets/aircraft.glb" \
      | tee "$TMP/spawn_xvfb.txt"
  fi
  kill "$XVFB_PID" 2>/dev/null || true
  wait "$XVFB_PID" 2>/dev/null || true
  XVFB_PID=""
fi

# ---------------------------------------------------------------------------------------------
section "golden suite (ctest -L golden -j2, $GOLDEN_REPS runs)"
golden_times=()
golden_cpu=()
golden_tests=0
for i in $(seq "$GOLDEN_REPS"); do
  t0=$(now)
  # CPU: user + system of ctest and everything it ran (all of it is waited for).
  if ! /usr/bin/env time -f "%U %S" -o "$TMP/golden.cpu" ctest --test-dir "$BUILD" -L golden -j2 \
       >"$TMP/golden.txt" 2>&1; then
    tail -n 30 "$TMP/golden.txt" >&2
    echo "$0: the golden suite failed" >&2
    exit 1
  fi
  t1=$(now)
  golden_times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.2f", b - a}')")
  golden_cpu+=("$(awk '{printf "%.2f", $1 + $2}' "$TMP/golden.cpu")")
  golden_tests=$(awk '/tests passed/ {for (i = 1; i <= NF; ++i) if ($i == "of") print $(i + 1)}' "$TMP/golden.txt")
  echo "run $i: ${golden_times[-1]} s wall, ${golden_cpu[-1]} s CPU ($(grep -E 'tests passed' "$TMP/golden.txt"))"
done

# ---------------------------------------------------------------------------------------------
section "accumulation steps (Google Benchmark, median of 5 repetitions)"
"$BENCH/accumulate_bench" --benchmark_min_time=0.1 --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_out="$TMP/acc.csv" \
  --benchmark_out_format=csv 2>&1 | grep -E '_median|^Run on|^CPU|^Load' || true

# ---------------------------------------------------------------------------------------------
section "plot history per tick and plot panel per frame (Google Benchmark, median of 5)"
"$BENCH/motion_bench" --benchmark_min_time=0.1 --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true 2>&1 | grep -E '_median' | tee "$TMP/motion.txt" || true
# The history's share of a spin tick, in the same run.
awk '/BM_SpinTick\/0_median/ {s0 = $2} /BM_HistoryTick\/0_median/ {h0 = $2}
     /BM_SpinTick\/1_median/ {s1 = $2} /BM_HistoryTick\/1_median/ {h1 = $2}
     END { if (s0 > 0 && s1 > 0)
             printf "history / spin tick: euler %.2f, quaternion %.2f\n", h0 / s0, h1 / s1 }' \
  "$TMP/motion.txt"

T_END=$(now)
LOAD_END=$(cut -d' ' -f1-3 /proc/loadavg)

# ---------------------------------------------------------------------------------------------
# The table.
verdict() {  # value op limit -> "ok" / "MISS"
  awk -v v="$1" -v l="$3" -v op="$2" 'BEGIN {
    ok = (op == "<=") ? (v <= l) : (v < l); print ok ? "ok" : "MISS" }'
}
spawn_field() {  # file name field(2=median ms, 5=median rss kb)
  awk -v n="$2" -v f="$3" '$1 == "@spawn" && $2 == n {print $(f + 1)}' "$1"
}
div() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "n/a" }'; }

echo
echo "================================================================================================"
echo "gimbal-demo benchmarks ($(date -u +%Y-%m-%dT%H:%MZ))"
echo "machine: nproc $NPROC; CPU $CPU; load average $LOAD_START at start, $LOAD_END at end"
awk '$1 == "@gl" {b = $2; $1 = ""; $2 = ""; sub(/^  /, ""); printf "GL %-7s %s\n", b, $0}' "$TMP/frame.txt"
echo "medians of $REPS repetitions; ratios against baselines measured in this same run"
echo
echo "1. Steady-state frame (build_frame + draw + glReadPixels + gl_check) vs floor (clear + glReadPixels + gl_check), same context"
echo "   (wall time is the figure; process CPU time, all threads, beside it moves less when the machine is shared)"
printf '   %-7s %-10s %-8s %9s %9s %7s  %-11s | %9s %9s %7s\n' backend size scene "frame ms" "floor ms" ratio "target <=2x" "frame CPU" "floor CPU" ratio
while read -r _ b size scene ms floor cpu floor_cpu; do
  r=$(div "$ms" "$floor")
  printf '   %-7s %-10s %-8s %9.2f %9.2f %7s  %-11s | %9.2f %9.2f %7s\n' "$b" "$size" "$scene" "$ms" "$floor" "$r" \
    "$(verdict "$r" "<=" 2)" "$cpu" "$floor_cpu" "$(div "$cpu" "$floor_cpu")"
done < <(grep '^@frame' "$TMP/frame.txt")
echo "   where a frame's time goes (frame_bench --breakdown: FrameData prebuilt, parts left out; wall / CPU ms):"
awk '$1 == "@breakdown" {k = $2 " " $3 " " $4; if (!(k in seen)) {seen[k] = 1; order[++n] = k}
       line[k] = line[k] sprintf(" %s %.1f/%.1f", $5, $6, $7)}
     END {for (i = 1; i <= n; ++i) printf "   %-22s%s\n", order[i] ":", line[order[i]]}' "$TMP/frame.txt"
echo
echo "2. One-shot gimbal-demo --headless --out at $ONESHOT: whole process, fork to exit (wall ms, peak RSS MiB, CPU ms)"
echo "   ($F3D_NOTE)"
F3D_MS=$(spawn_field "$TMP/spawn.txt" f3d 2)
F3D_RSS=$(spawn_field "$TMP/spawn.txt" f3d 5)
printf '   %-7s %9s %9s %9s %7s %7s  %-9s | %8s %8s %8s %7s %7s  %-6s | %8s %8s %8s\n' backend "ours ms" "floor ms" "f3d ms" \
  "/floor" "/f3d" "targets" "ours MiB" "floor" "f3d" "/floor" "/f3d" "<f3d" "ours CPU" "floor" "f3d"
F3D_CPU=$(spawn_field "$TMP/spawn.txt" f3d 7)
for b in $backends; do
  o=$(spawn_field "$TMP/spawn.txt" "ours-$b" 2)
  f=$(spawn_field "$TMP/spawn.txt" "floor-$b" 2)
  orss=$(spawn_field "$TMP/spawn.txt" "ours-$b" 5)
  frss=$(spawn_field "$TMP/spawn.txt" "floor-$b" 5)
  ocpu=$(spawn_field "$TMP/spawn.txt" "ours-$b" 7)
  fcpu=$(spawn_field "$TMP/spawn.txt" "floor-$b" 7)
  rf=$(div "$o" "$f")
  r3=n/a; r3rss=n/a; v3=n/a; v3rss=n/a
  if [[ -n $F3D_MS ]]; then
    r3=$(div "$o" "$F3D_MS"); v3=$(verdict "$r3" "<=" 0.2)
    r3rss=$(div "$orss" "$F3D_RSS"); v3rss=$(verdict "$r3rss" "<" 1)
  fi
  printf '   %-7s %9.1f %9.1f %9s %7s %7s  %-9s | %8.1f %8.1f %8s %7s %7s  %-6s | %8.1f %8.1f %8s\n' "$b" "$o" "$f" \
    "${F3D_MS:-n/a}" "$rf" "$r3" "$(verdict "$rf" "<=" 1.3)/$v3" \
    "$(div "$orss" 1024)" "$(div "$frss" 1024)" "$( [[ -n $F3D_RSS ]] && div "$F3D_RSS" 1024 || echo n/a)" \
    "$(div "$orss" "$frss")" "$r3rss" "$v3rss" "$ocpu" "$fcpu" "${F3D_CPU:-n/a}"
done
echo "   targets: ours/floor <= 1.3 / ours/f3d <= 0.2 (wall); peak RSS below f3d's (f3d's excludes Xvfb's own memory)"
if [[ -f $TMP/spawn_xvfb.txt ]]; then
  XR=$(spawn_field "$TMP/spawn_xvfb.txt" f3d-xvfb-run 2)
  echo "   for reference, 'xvfb-run -a f3d ...' with Xvfb's start inside: median of 3 ${XR} ms"
fi
echo "   where a one-shot's time goes inside the process (frame_bench, fresh context; wall/CPU ms):"
awk '$1 == "@phase" {printf "   %-6s %s:", $2, $3; for (i = 4; i <= NF; ++i) {split($i, kv, "="); printf " %s %s", kv[1], kv[2]}; print ""}' "$TMP/frame.txt"
echo
GOLDEN_MED=$(printf '%s\n' "${golden_times[@]}" | sort -n | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')
GOLDEN_CPU_MED=$(printf '%s\n' "${golden_cpu[@]}" | sort -n | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')
echo "3. Golden suite: ctest -L golden -j2, $golden_tests tests, median of $GOLDEN_REPS runs ($(IFS=,; echo "${golden_times[*]}") s)"
printf '   %.2f s wall   target < 10 s on 2 cores: %s\n' "$GOLDEN_MED" "$(verdict "$GOLDEN_MED" "<" 10)"
printf '   %.2f s CPU (user + system, all processes): %.2f s of work per core; wall above that is waiting for a core\n' \
  "$GOLDEN_CPU_MED" "$(awk -v c="$GOLDEN_CPU_MED" -v n="$NPROC" 'BEGIN {print c / (n < 2 ? n : 2)}')"
echo
echo "4. Accumulation, per step (Google Benchmark, median of 5; 'Step' = rotate(dq, frame), 'Axis' = rotate(axis, degrees, frame))"
printf '   %-24s %-7s %-20s %10s %10s\n' benchmark frame setting "real ns" "CPU ns"
awk -F, '/_median"?,/ {
    name = $1; gsub(/"/, "", name); sub(/_median$/, "", name)
    split(name, p, "/"); kind = p[1]; sub(/^BM_/, "", kind)
    frame = (p[2] == "local:1") ? "local" : "global"
    flag = (kind ~ /^Quaternion/) ? "renormalise" : "orthonormalise"
    flag = flag ((p[3] == "on:1") ? " on" : " off")
    printf "   %-24s %-7s %-20s %10.2f %10.2f\n", kind, frame, flag, $3, $4
  }' "$TMP/acc.csv"
echo
printf 'whole run: %.0f s\n' "$(awk -v a="$T_START" -v b="$T_END" 'BEGIN {print b - a}')"
echo "================================================================================================"
