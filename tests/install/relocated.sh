#!/usr/bin/env bash
# relocated.sh CMAKE BUILD_DIR WORK_DIR HAVE_MAN
# Installs BUILD_DIR into WORK_DIR/prefix, moves that to WORK_DIR/moved, and checks that the moved
# program finds its data there (and nowhere else) when run from WORK_DIR/elsewhere.
set -euo pipefail
cmake=$1 build=$2 work=$3 have_man=$4
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work/elsewhere"
"$cmake" --install "$build" --prefix "$work/prefix" >"$work/install.log"
mv "$work/prefix" "$work/moved"
p=$work/moved
unset GIMBAL_ASSET_DIR
cd "$work/elsewhere"

# What the install holds (GNUInstallDirs places).
for f in bin/gimbal-demo share/gimbal-demo/aircraft.glb share/gimbal-demo/scenes/01-gimbal-lock.txt \
         share/doc/gimbal-demo/README.md share/doc/gimbal-demo/docs/lecture.md \
         share/doc/gimbal-demo/assets/README.md share/applications/gimbal-demo.desktop \
         share/icons/hicolor/scalable/apps/gimbal-demo.svg; do
  [ -f "$p/$f" ] || fail "$f is not installed"
done
if [ "$have_man" = ON ]; then
  [ -f "$p/share/man/man1/gimbal-demo.1.gz" ] || fail "the man page is not installed"
  zcat "$p/share/man/man1/gimbal-demo.1.gz" | grep -q -- '--scene' || fail "man page without --scene"
fi
if command -v desktop-file-validate >/dev/null; then
  desktop-file-validate "$p/share/applications/gimbal-demo.desktop" || fail "desktop entry invalid"
fi

# The moved program, headless, from another folder.
"$p/bin/gimbal-demo" --headless --size 320x180 --out x.png || fail "headless render: exit $?"
[ "$(head -c 8 x.png | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "x.png is no PNG"

# A bundled lecture scene by number: scene 2 ends in example 3.1's local result, Rz(+90).
"$p/bin/gimbal-demo" --headless --size 320x180 --scene 2 --out scene2.png || fail "--scene 2: exit $?"
[ -s scene2.png ] || fail "--scene 2 wrote no image"
state=$("$p/bin/gimbal-demo" --scene 2 --print-state)
grep -qF '"matrix": [[0, -1, 0], [1, 0, 0], [0, 0, 1]]' <<<"$state" || fail "scene 2 state: $state"

# The scenes come from the moved prefix: a scene added there is played by its number.
# It sorts last, so its number is the count of scenes there.
printf '# Added after the move\nmode matrix\nrotate x 90\n' >"$p/share/gimbal-demo/scenes/98-added.txt"
scenes=$(ls "$p/share/gimbal-demo/scenes/"*.txt | wc -l)
state=$("$p/bin/gimbal-demo" --scene "$scenes" --print-state)
grep -qF '"matrix": [[1, 0, 0], [0, 0, -1], [0, 1, 0]]' <<<"$state" || fail "scene $scenes state: $state"

# A scene number with no scene: one line naming the scenes folder, exit 1.
set +e
err=$("$p/bin/gimbal-demo" --headless --scene 99 --out none.png 2>&1 >/dev/null)
rc=$?
set -e
[ "$rc" = 1 ] || fail "--scene 99: exit $rc ($err)"
grep -qF -e "--scene 99: $p/share/gimbal-demo/scenes has $scenes lecture scenes" <<<"$err" || fail "message: $err"
[ ! -e none.png ] || fail "none.png was written"

# The program alone, without its data: one line naming the file it looked for, exit 1, no image.
mkdir -p "$work/lonely/bin"
cp "$p/bin/gimbal-demo" "$work/lonely/bin/"
set +e
err=$("$work/lonely/bin/gimbal-demo" --headless --size 32x18 --out lonely.png 2>&1 >/dev/null)
rc=$?
set -e
[ "$rc" = 1 ] || fail "program without data: exit $rc ($err)"
grep -qF "$work/lonely/share/gimbal-demo/aircraft.glb" <<<"$err" || fail "message: $err"
[ ! -e lonely.png ] || fail "lonely.png was written"
echo "install.relocated: OK ($p)"
