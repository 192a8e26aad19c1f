#!/usr/bin/env bash
# Renders README's images from the scripts in docs/images/scripts/ (each script's first line says
# its size): run after a change to the look, then open every image before committing it.
#   docs/images/render.sh [BUILD_DIR]        (default build)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
demo=$(cd "$here/../.." && pwd)/${1:-build}/src/gimbal-demo
for script in "$here"/scripts/*.txt; do
  name=$(basename "$script" .txt)
  size=$(sed -n '1s/^# size \([0-9]*x[0-9]*\).*/\1/p' "$script")
  [ -n "$size" ] || { echo "$script: the first line must be '# size WxH: ...'" >&2; exit 1; }
  "$demo" --headless --size "$size" --script "$script" --out "$here/$name.png"
  echo "wrote docs/images/$name.png ($size)"
done
