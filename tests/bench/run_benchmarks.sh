#!/usr/bin/env bash
# Runs every benchmark of tests/bench against an existing build and prints one table of figures and
# ratios (each ratio against a baseline measured in the same run). Builds nothing.
#
#   tests/bench/run_benchmarks.sh BUILD_DIR
#
# Environment: BENCH_REPS (default 7) repetitions for frames and one-shot processes, medians
# reported; BENCH_GOLDEN_REPS (default 3) runs of the golden suite; BENCH_SIZE_ONESHOT (default
# 1280x720); BENCH_WINDOW_REPS (default 3) viewer runs per window figure; BENCH_SCALE_REPS
# (default 3) runs per scale figure. Needs: the build's gimbal-demo and tests/bench programs; for
# the window figures Xvfb and xdotool, for the f3d comparison f3d and Xvfb (apt-get install -y
# f3d xvfb xdotool), each skipped with a note when absent. About 4-6 minutes on 2 cores, then the
# recording benchmark (tests/bench/record_bench.sh, BENCH_RECORD_REPS) about 3 more.
set -euo pipefail

if [[ $# -ne 1 || ! -d $1 ]]; then
  echo "usage: $0 BUILD_DIR" >&2
  exit 2
fi
BUILD=$(cd "$1" && pwd)
SRC=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
REPS=${BENCH_REPS:-7}
GOLDEN_REPS=${BENCH_GOLDEN_REPS:-3}
WINDOW_REPS=${BENCH_WINDOW_REPS:-3}
SCALE_REPS=${BENCH_SCALE_REPS:-3}
ONESHOT=${BENCH_SIZE_ONESHOT:-1280x720}
DEMO=$BUILD/src/gimbal-demo
BENCH=$BUILD/tests/bench
for exe in "$DEMO" "$BENCH/frame_bench" "$BENCH/bench_floor_process" "$BENCH/bench_spawn" \
           "$BENCH/accumulate_bench" "$BENCH/scale_bench" "$BENCH/bench_make_sphere" \
           "$BENCH/motion_bench" "$BENCH/batch_baseline"; do
  if [[ ! -x $exe ]]; then
    echo "$0: $exe is missing: build first (cmake --build $BUILD)" >&2
    exit 1
  fi
done

TMP=$(mktemp -d "${TMPDIR:-/tmp}/gimbal-bench.XXXXXX")
XVFB_PID=""
VIEWER_PID=""
cleanup() {
  if [[ -n $VIEWER_PID ]]; then kill "$VIEWER_PID" 2>/dev/null || true; wait "$VIEWER_PID" 2>/dev/null || true; fi
  if [[ -n $XVFB_PID ]]; then kill "$XVFB_PID" 2>/dev/null || true; wait "$XVFB_PID" 2>/dev/null || true; fi
  rm -rf "$TMP"
}
trap cleanup EXIT
median() { sort -g | awk '{a[NR] = $1} END {if (NR == 0) print ""; else print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

# One Xvfb for the whole run (window figures and f3d), started outside every timing. -displayfd:
# Xvfb picks a free display and reports it.
DISP=""
if command -v Xvfb >/dev/null; then
  Xvfb -displayfd 3 -screen 0 2048x1200x24 -nolisten tcp 3>"$TMP/display" >"$TMP/xvfb.log" 2>&1 &
  XVFB_PID=$!
  for _ in $(seq 100); do [[ -s $TMP/display ]] && break; sleep 0.05; done
  if [[ ! -s $TMP/display ]]; then
    echo "Xvfb did not start:" >&2
    cat "$TMP/xvfb.log" >&2
    exit 1
  fi
  DISP=:$(head -n1 "$TMP/display")
fi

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
# Cold: MESA_SHADER_CACHE_DISABLE=true, as on a fresh machine (llvmpipe JIT-compiles every shader
# variant the frame needs); warm: Mesa's shader cache as the warm-up round left it.
COLD=MESA_SHADER_CACHE_DISABLE=true
cmds=()
for b in $backends; do
  cmds+=("ours-$b=$DEMO --headless --backend $b --size $ONESHOT --out $TMP/ours-$b.png")
  cmds+=("cold-$b=$COLD $DEMO --headless --backend $b --size $ONESHOT --out $TMP/cold-$b.png")
  cmds+=("floor-$b=$BENCH/bench_floor_process --backend $b --size $ONESHOT --out $TMP/floor-$b.png")
  cmds+=("nopng-$b=$BENCH/bench_floor_process --backend $b --size $ONESHOT --no-png")
  cmds+=("nopngcold-$b=$COLD $BENCH/bench_floor_process --backend $b --size $ONESHOT --no-png")
done
F3D_NOTE=""
HAVE_F3D=""
if command -v f3d >/dev/null && [[ -n $DISP ]]; then
  HAVE_F3D=1
  # --dry-run: no configuration file, f3d's defaults; same asset, same size; DISPLAY is the Xvfb
  # started above, outside f3d's timing.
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
if [[ -n $HAVE_F3D ]] && command -v xvfb-run >/dev/null; then
  # For reference: f3d the usual way, `xvfb-run -a f3d ...`, Xvfb's start and stop inside.
  "$BENCH/bench_spawn" --reps 3 --warmup 0 \
    "f3d-xvfb-run=xvfb-run -a f3d --dry-run --quiet --output $TMP/f3d-run.png --resolution $W,$H $SRC/assets/aircraft.glb" \
    | tee "$TMP/spawn_xvfb.txt"
fi

# ---------------------------------------------------------------------------------------------
section "the viewer's window under Xvfb (GIMBAL_FRAME_STATS=1: frames presented while animating)"
# Each run plays one 4-second animation from the first frame, reads the viewer's frame line when
# it ends, and closes the window with Esc. The floor is bench_window_floor in the same Xvfb:
# clear + swap as fast as the stack allows.
: >"$TMP/window.txt"
WINDOW_NOTE=""
if [[ -z $DISP ]] || ! command -v xdotool >/dev/null || [[ ! -x $BENCH/bench_window_floor ]]; then
  WINDOW_NOTE="no window figures: needs Xvfb, xdotool and a build with GLFW"
  echo "$WINDOW_NOTE"
else
  printf 'animate 4 nudge y 360\n' >"$TMP/anim-default.txt"
  # Near lock (middle gimbal at 80 degrees): the lock halos are drawn all the time.
  printf 'euler 30 80 10\nanimate 4 turn outer 360\n' >"$TMP/anim-nearlock.txt"
  for size in 1280x720 1920x1080; do
    DISPLAY=$DISP "$BENCH/bench_window_floor" --size "$size" --seconds 2 | tee -a "$TMP/window.txt"
    for scene in default nearlock; do
      for r in $(seq "$WINDOW_REPS"); do
        log=$TMP/viewer-$size-$scene-$r.log
        DISPLAY=$DISP GIMBAL_FRAME_STATS=1 "$DEMO" --size "$size" --script "$TMP/anim-$scene.txt" >"$log" 2>&1 &
        VIEWER_PID=$!
        for _ in $(seq 400); do grep -q "frames" "$log" && break; kill -0 "$VIEWER_PID" 2>/dev/null || break; sleep 0.05; done
        wid=$(DISPLAY=$DISP xdotool search --all --pid "$VIEWER_PID" --name '^gimbal-demo$' 2>/dev/null | head -n1 || true)
        [[ -n $wid ]] && DISPLAY=$DISP xdotool key --window "$wid" Escape 2>/dev/null || true
        for _ in $(seq 100); do kill -0 "$VIEWER_PID" 2>/dev/null || break; sleep 0.05; done
        kill "$VIEWER_PID" 2>/dev/null || true
        wait "$VIEWER_PID" 2>/dev/null || true
        VIEWER_PID=""
        line=$(grep -m1 "frames" "$log" || true)
        if [[ -z $line ]]; then
          echo "$0: the viewer reported no frames ($size $scene):" >&2
          cat "$log" >&2
          exit 1
        fi
        echo "$size $scene run $r: ${line#gimbal-demo: }"
        # frames N in S s: F per second, gaps ms median M max X
        echo "$line" | awk -v s="$size" -v c="$scene" '{print "@window", s, c, $3, $5, $7, $13, $15}' >>"$TMP/window.txt"
      done
    done
  done
fi

# ---------------------------------------------------------------------------------------------
section "scale: generated spheres (scale_bench in one process; bench_spawn for whole processes)"
: >"$TMP/scale.txt"
: >"$TMP/scale_spawn.txt"
scale_models=()
for n in 10000 100000 1000000; do
  for kind in plain normals; do
    m=$TMP/sphere-$n-$kind.glb
    "$BENCH/bench_make_sphere" --triangles "$n" $([[ $kind == normals ]] && echo --normals) "$m" >/dev/null
    scale_models+=("$m")
  done
done
SCALE_BACKEND=$(echo "$backends" | head -n1)
if [[ -z $SCALE_BACKEND ]]; then
  echo "(no headless GL backend: no scale figures)"
else
  for m in "${scale_models[@]}"; do
    name=$(basename "$m" .glb)
    for r in $(seq "$SCALE_REPS"); do
      "$BENCH/scale_bench" --model "$m" --backend "$SCALE_BACKEND" --size "$ONESHOT" | tee -a "$TMP/scale.txt" | grep -v '^@'
    done
    scmds=("ours-$name=$DEMO --headless --backend $SCALE_BACKEND --size $ONESHOT --model $m --out $TMP/$name.png")
    [[ -n $HAVE_F3D ]] && scmds+=("f3d-$name=DISPLAY=$DISP f3d --dry-run --quiet --output $TMP/f3d-$name.png --resolution $W,$H $m")
    "$BENCH/bench_spawn" --reps "$SCALE_REPS" --warmup 1 "${scmds[@]}" | tee -a "$TMP/scale_spawn.txt" | grep -v '^@'
  done
fi

# ---------------------------------------------------------------------------------------------
# --batch: the golden scenes, twice (66 scripts today), at $ONESHOT in one process, against what each image
# needs at the least: its own steady frame and its PNG (batch_baseline: each script's final state
# drawn warm, as the batch draws it, and its PNG written); the default scene's frame (frame_bench)
# and its PNG beside it, for reference.
section "batch of the golden scenes, twice, at $ONESHOT (bench_spawn, one process each run)"
: >"$TMP/batch60.txt"
for rep in 1 2; do
  for f in "$SRC"/tests/golden/scenes/*.txt; do
    n=$(basename "$f" .txt)
    args=$(sed -n 's/^# golden-args:[ ]*//p' "$f" | sed "s|@SAMPLES@|$SRC/tests/data/gltf-samples|")
    echo "$f $n-$rep.png $ONESHOT $args" >>"$TMP/batch60.txt"
  done
done
BATCH_COUNT=$(wc -l <"$TMP/batch60.txt")
bcmds=()
for b in $backends; do
  bcmds+=("batch-$b=$DEMO --headless --backend $b --batch $TMP/batch60.txt --out-dir $TMP/batch-$b")
done
: >"$TMP/batch_spawn.txt"
if [[ ${#bcmds[@]} -gt 0 ]]; then
  "$BENCH/bench_spawn" --reps 3 --warmup 1 "${bcmds[@]}" | tee "$TMP/batch_spawn.txt"
fi
# The baseline over each golden once (the list's second half repeats the first).
grep -- '-1\.png ' "$TMP/batch60.txt" >"$TMP/batch_once.txt"
: >"$TMP/batch_baseline.txt"
for b in $backends; do
  "$BENCH/batch_baseline" --backend "$b" "$TMP/batch_once.txt" | sed "s/^@\(baseline[a-z_]*\)/@\1 $b/" \
    >>"$TMP/batch_baseline.txt" || echo "   batch_baseline $b failed"
done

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
verdict() {  # value op limit -> "ok" / "MISS" ("n/a" without a value)
  awk -v v="$1" -v l="$3" -v op="$2" 'BEGIN {
    if (v == "" || v == "n/a") { print "n/a"; exit }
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
echo "2. One-shot gimbal-demo --headless --out at $ONESHOT: whole process, fork to exit (wall ms; peak RSS MiB)"
echo "   cold = MESA_SHADER_CACHE_DISABLE=true (a fresh machine: llvmpipe JIT-compiles every shader variant);"
echo "   floors: bench_floor_process, context + clear + readback, with the PNG and without it (no-PNG)"
printf '   %-7s %9s %9s %9s %9s %9s %8s  %-18s | %8s %8s %8s %7s\n' backend "warm ms" "cold ms" "no-PNG" "no-PNG c" "floor" "warm/nP" \
  "targets" "ours MiB" "floor" "f3d" "/f3d"
F3D_MS=$(spawn_field "$TMP/spawn.txt" f3d 2)
F3D_RSS=$(spawn_field "$TMP/spawn.txt" f3d 5)
for b in $backends; do
  o=$(spawn_field "$TMP/spawn.txt" "ours-$b" 2)
  c=$(spawn_field "$TMP/spawn.txt" "cold-$b" 2)
  np=$(spawn_field "$TMP/spawn.txt" "nopng-$b" 2)
  npc=$(spawn_field "$TMP/spawn.txt" "nopngcold-$b" 2)
  f=$(spawn_field "$TMP/spawn.txt" "floor-$b" 2)
  orss=$(spawn_field "$TMP/spawn.txt" "ours-$b" 5)
  frss=$(spawn_field "$TMP/spawn.txt" "floor-$b" 5)
  rw=$(div "$o" "$np")
  printf '   %-7s %9.1f %9.1f %9.1f %9.1f %9.1f %8s  %-18s | %8.1f %8.1f %8s %7s\n' "$b" "$o" "$c" "$np" "$npc" "$f" "$rw" \
    "cold<=150 $(verdict "$c" "<=" 150), <=1.6 $(verdict "$rw" "<=" 1.6)" \
    "$(div "$orss" 1024)" "$(div "$frss" 1024)" "$( [[ -n $F3D_RSS ]] && div "$F3D_RSS" 1024 || echo n/a)" \
    "$( [[ -n $F3D_RSS ]] && div "$orss" "$F3D_RSS" || echo n/a)"
done
echo "   targets: cold <= 150 ms wall; warm <= 1.6 x the no-PNG floor (same backend, same run)"
# Issue 21's: cold <= 2x the cold floor process, warm <= 0.2x f3d's wall on the same model and size.
for b in $backends; do
  c=$(spawn_field "$TMP/spawn.txt" "cold-$b" 2)
  npc=$(spawn_field "$TMP/spawn.txt" "nopngcold-$b" 2)
  rc=$(div "$c" "$npc")
  line="   $b: cold / cold no-PNG floor $rc (<= 2x: $(verdict "$rc" "<=" 2))"
  if [[ -n $F3D_MS ]]; then
    rf=$(div "$(spawn_field "$TMP/spawn.txt" "ours-$b" 2)" "$F3D_MS")
    line+="; warm / f3d $rf (<= 0.2x: $(verdict "$rf" "<=" 0.2))"
  fi
  echo "$line"
done
echo "   f3d: ${F3D_MS:-n/a} ms wall for the same asset and size ($F3D_NOTE)"
if [[ -f $TMP/spawn_xvfb.txt ]]; then
  XR=$(spawn_field "$TMP/spawn_xvfb.txt" f3d-xvfb-run 2)
  echo "   for reference, 'xvfb-run -a f3d ...' with Xvfb's start inside: median of 3 ${XR} ms"
fi
echo "   where a one-shot's time goes inside the process (frame_bench, fresh context, warm cache; wall/CPU ms):"
awk '$1 == "@phase" {printf "   %-6s %s:", $2, $3; for (i = 4; i <= NF; ++i) {split($i, kv, "="); printf " %s %s", kv[1], kv[2]}; print ""}' "$TMP/frame.txt"
echo
echo "3. The viewer's window under Xvfb: frames presented while a 4 s animation plays (GIMBAL_FRAME_STATS=1),"
echo "   median of $WINDOW_REPS runs; floor: bench_window_floor, a window that only clears and swaps, same Xvfb"
if [[ -n $WINDOW_NOTE ]]; then
  echo "   ($WINDOW_NOTE)"
else
  printf '   %-10s %-9s %9s %11s %11s %10s  %-14s\n' size scene "frames/s" "median gap" "max gap" "floor /s" "target"
  for size in 1280x720 1920x1080; do
    floor=$(awk -v s="$size" '$1 == "@window_floor" && $2 == s {print $5}' "$TMP/window.txt")
    goal=60; [[ $size == 1920x1080 ]] && goal=40
    for scene in default nearlock; do
      fps=$(awk -v s="$size" -v c="$scene" '$1 == "@window" && $2 == s && $3 == c {print $6}' "$TMP/window.txt" | median)
      gap=$(awk -v s="$size" -v c="$scene" '$1 == "@window" && $2 == s && $3 == c {print $7}' "$TMP/window.txt" | median)
      mx=$(awk -v s="$size" -v c="$scene" '$1 == "@window" && $2 == s && $3 == c {print $8}' "$TMP/window.txt" | median)
      # 60 a second with ticks at 60 Hz: allow the rounding of the rate over a 4 s run (59.5).
      lim=$goal; [[ $goal == 60 ]] && lim=59.5
      printf '   %-10s %-9s %9.1f %8.1f ms %8.1f ms %10.1f  >= %-3s %s\n' "$size" "$scene" "$fps" "$gap" "$mx" "$floor" "$goal" \
        "$(awk -v v="$fps" -v l="$lim" 'BEGIN {print (v >= l) ? "ok" : "MISS"}')"
    done
  done
  echo "   (the animation ticks at 60 Hz, so 60 a second is the most a frame can show; Xvfb has no vsync, the"
  echo "   presenting of every refresh on a vsync'd display is covered by tests/window: FrameClock)"
fi
echo
echo "4. Scale: generated UV spheres, positions + u32 indices (plain: flat-shaded) or with normals, at $ONESHOT"
echo "   in-process phases (scale_bench, $SCALE_BACKEND, medians of $SCALE_REPS runs): load, upload, first frame, steady frame, peak"
echo "   whole process (bench_spawn, median of $SCALE_REPS): ours gimbal-demo --headless, f3d --output, same model and size"
printf '   %-24s %9s %8s %8s %8s %8s %8s | %9s %9s %7s | %8s %8s %7s\n' model triangles "load ms" "upload" "first" "steady" "peak MiB" \
  "ours ms" "f3d ms" "/f3d" "ours MiB" "f3d MiB" "/f3d"
for m in "${scale_models[@]}"; do
  name=$(basename "$m" .glb)
  [[ -s $TMP/scale.txt ]] || break
  field() { awk -v m="$m" -v f="$1" '$1 == "@scale" && $2 == m {print $f}' "$TMP/scale.txt" | median; }
  tri=$(field 3)
  ow=$(spawn_field "$TMP/scale_spawn.txt" "ours-$name" 2)
  orss=$(spawn_field "$TMP/scale_spawn.txt" "ours-$name" 5)
  fw=$(spawn_field "$TMP/scale_spawn.txt" "f3d-$name" 2)
  frss=$(spawn_field "$TMP/scale_spawn.txt" "f3d-$name" 5)
  printf '   %-24s %9d %8.1f %8.1f %8.1f %8.1f %8.1f | %9.1f %9s %7s | %8.1f %8s %7s\n' "$name" "$tri" "$(field 4)" "$(field 5)" \
    "$(field 6)" "$(field 7)" "$(div "$(field 8)" 1024)" "$ow" "${fw:-n/a}" "$( [[ -n $fw ]] && div "$ow" "$fw" || echo n/a)" \
    "$(div "$orss" 1024)" "$( [[ -n $frss ]] && div "$frss" 1024 || echo n/a)" "$( [[ -n $frss ]] && div "$orss" "$frss" || echo n/a)"
done
if [[ -s $TMP/scale.txt ]]; then
  for kind in plain normals; do
    small=sphere-10000-$kind big=sphere-1000000-$kind
    ts=$(awk -v m="$TMP/$small.glb" '$1 == "@scale" && $2 == m {print $3; exit}' "$TMP/scale.txt")
    tb=$(awk -v m="$TMP/$big.glb" '$1 == "@scale" && $2 == m {print $3; exit}' "$TMP/scale.txt")
    per() {  # bytes per triangle between the 10k and the 1M model, from peak RSS (kB)
      awk -v a="$1" -v b="$2" -v ta="$ts" -v tb="$tb" 'BEGIN { if (a > 0 && b > 0) printf "%.0f", (b - a) * 1024 / (tb - ta); else print "n/a" }'
    }
    ow=$(spawn_field "$TMP/scale_spawn.txt" "ours-$big" 2)
    orss=$(spawn_field "$TMP/scale_spawn.txt" "ours-$big" 5)
    fw=$(spawn_field "$TMP/scale_spawn.txt" "f3d-$big" 2)
    frss=$(spawn_field "$TMP/scale_spawn.txt" "f3d-$big" 5)
    line="   1M $kind: bytes per triangle (peak RSS, 10k -> 1M) ours $(per "$(spawn_field "$TMP/scale_spawn.txt" "ours-$small" 5)" "$orss")"
    if [[ -n $fw ]]; then
      rw=$(div "$ow" "$fw"); rm=$(div "$orss" "$frss")
      line="$line, f3d $(per "$(spawn_field "$TMP/scale_spawn.txt" "f3d-$small" 5)" "$frss"); wall $rw x f3d (<= 0.5: $(verdict "$rw" "<=" 0.5)), peak $rm x f3d (<= 0.8: $(verdict "$rm" "<=" 0.8))"
    else
      line="$line; no f3d here: the 0.5 x wall and 0.8 x peak targets are not checked"
    fi
    echo "$line"
  done
fi
echo
GOLDEN_MED=$(printf '%s\n' "${golden_times[@]}" | sort -n | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')
GOLDEN_CPU_MED=$(printf '%s\n' "${golden_cpu[@]}" | sort -n | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')
echo "5. Golden suite: ctest -L golden -j2, $golden_tests tests, median of $GOLDEN_REPS runs ($(IFS=,; echo "${golden_times[*]}") s)"
printf '   %.2f s wall   target <= 4 s on 2 cores: %s\n' "$GOLDEN_MED" "$(verdict "$GOLDEN_MED" "<=" 4)"
printf '   %.2f s CPU (user + system, all processes): %.2f s of work per core; wall above that is waiting for a core\n' \
  "$GOLDEN_CPU_MED" "$(awk -v c="$GOLDEN_CPU_MED" -v n="$NPROC" 'BEGIN {print c / (n < 2 ? n : 2)}')"
echo "   batch (--batch, $BATCH_COUNT scripts at $ONESHOT, one process, median of 3): per image against each image's own"
echo "   steady frame + its PNG (batch_baseline: the script's final state drawn warm, median of 5, mean over the"
echo "   scripts); the scripts' own work (drift, repeats) and the process's start are inside the batch's figure."
echo "   For reference, the default scene's steady frame + its PNG (frame_bench, same run) and the ratio to it"
for b in $backends; do
  bt=$(spawn_field "$TMP/batch_spawn.txt" "batch-$b" 2)
  own=$(awk -v b="$b" '$1 == "@baseline_mean" && $2 == b {print $4; exit}' "$TMP/batch_baseline.txt")
  fr=$(awk -v b="$b" -v s="$ONESHOT" '$1 == "@frame" && $2 == b && $3 == s && $4 == "default" {print $5; exit}' "$TMP/frame.txt")
  png=$(awk -v b="$b" -v s="$ONESHOT" '$1 == "@phase" && $2 == b && $3 == s {for (i = 4; i <= NF; ++i) if ($i ~ /^png=/) {split(substr($i, 5), v, "/"); print v[1]}}' "$TMP/frame.txt")
  if [[ -z $bt || -z $own || -z $fr || -z $png ]]; then
    echo "   $b: no figures (batch '$bt', own frames '$own', frame '$fr', png '$png')"
    continue
  fi
  per=$(awk -v t="$bt" -v n="$BATCH_COUNT" 'BEGIN {printf "%.1f", t / n}')
  base=$(awk -v a="$fr" -v p="$png" 'BEGIN {printf "%.1f", a + p}')
  r=$(div "$per" "$own")
  printf '   %-7s %.0f ms in all, %s ms an image; own frame + PNG %.1f ms; ratio %s  target <= 1.3x: %s\n' \
    "$b" "$bt" "$per" "$own" "$r" "$(verdict "$r" "<=" 1.3)"
  printf '           (default scene: frame %s + PNG %s = %s ms, ratio %s)\n' "$fr" "$png" "$base" "$(div "$per" "$base")"
done
echo
echo "6. Accumulation, per step (Google Benchmark, median of 5; 'Step' = rotate(dq, frame), 'Axis' = rotate(axis, degrees, frame))"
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

# ---------------------------------------------------------------------------------------------
section "recording (tests/bench/record_bench.sh)"
bash "$SRC/tests/bench/record_bench.sh" "$BUILD"
