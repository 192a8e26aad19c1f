# Shared by the recording tests: sourced after `set -u`, with $work set.
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }

# scene_seconds SCRIPT STEP_HOLD: the scene's length from its lines alone (waits, animations and
# interpolations take their seconds, each step the hold), plus the final 2 s.
scene_seconds() {
  awk -v hold="$2" '$1 == "wait" || $1 == "animate" || $1 == "interpolate" { t += $2 }
                    $1 == "step" { t += hold }
                    END { printf "%.6f\n", t + 2 }' "$1"
}

# A headless run that found no GL context prints "gimbal-demo: egl: ..." (or osmesa, auto).
skip_without_context() {  # FILE_WITH_STDERR
  grep -qE '^gimbal-demo: (egl|osmesa|auto): ' "$1" && skip "no headless GL context: $(cat "$1")"
  return 0
}

# expect_one_line FILE TEXT: FILE is exactly one line and contains TEXT.
expect_one_line() {
  [ "$(wc -l <"$1")" -eq 1 ] || fail "stderr is not one line: $(cat "$1")"
  grep -qF -- "$2" "$1" || fail "stderr does not say '$2': $(cat "$1")"
}

# expect_only DIR NAME...: DIR holds exactly these names (none: empty).
expect_only() {
  local dir=$1
  shift
  local have want
  have=$(ls -A "$dir" | sort | tr '\n' ' ')
  want=$(printf '%s\n' "$@" | sed '/^$/d' | sort | tr '\n' ' ')
  [ "$have" = "$want" ] || fail "$dir holds '$have', want '$want'"
}
