#!/usr/bin/env bash
# A write that fails half way (a file-size limit, `ulimit -f`, stands in for a full disk: the
# write gets EFBIG where a full disk gives ENOSPC, through the same error path): exit 1, one line,
# no file and no temporary file.
#
#   disk_full_test.sh DEMO SCENE WORK
set -u
demo=$(realpath -m "$1") scene=$(realpath -m "$2") work=$(realpath -m "$3")
. "$(dirname "$0")/common.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || fail "cannot make $work"

limited() {  # OUTPUT KIB: record SCENE with files limited to KIB KiB
  rm -rf out && mkdir out
  # SIGXFSZ ignored, so that the write fails with EFBIG instead of killing the process.
  (trap '' XFSZ; ulimit -f "$2"; exec "$demo" --headless --script "$scene" --size 640x360 \
    --record "out/$1") 2>err.txt
  local rc=$?
  skip_without_context err.txt
  grep -q "this build has no video encoder" err.txt && return 0
  echo "$1 limited to $2 KiB: exit $rc, stderr: $(cat err.txt)"
  [ $rc -eq 1 ] || fail "$1: exit $rc, want 1"
  expect_one_line err.txt "gimbal-demo: out/$1: cannot write (File too large)"
  expect_only out
}

limited clip.mp4 200    # the clip is about 1 MB: it fails after some hundred frames
limited clip.gif 200
limited frames/ 20      # one 640x360 frame is more than 20 KiB (about 50 KiB)
echo "PASS"
