#!/usr/bin/env bash
# Issue 14: the installed glow works with its build and source out of reach.
#   installed_render_test.sh BUILD_DIR SOURCE_DIR
# 1. `cmake --install` into a staging prefix, then moves the prefix (relocatable: nothing points
#    back into the build).
# 2. In a private mount namespace, hides the build and the source tree under empty tmpfs mounts,
#    so any path compiled into the binary fails to open; then runs the installed `glow --version`
#    and renders the installed default scene, and checks the EXR's layers; exports its volume
#    (the OpenVDB module, found beside the executable).
# 3. `cpack -G DEB` builds the .deb; its contents are unpacked and render the same way.
# Needs root (unshare --mount); exits 77 (ctest: skipped, with the reason) otherwise.
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "$2")
if [[ $(id -u) -ne 0 ]] || ! unshare --mount true 2> /dev/null; then
  echo "SKIPPED: needs root for a private mount namespace (unshare --mount) to hide $build and $source"
  exit 77
fi
work=$(mktemp -d /tmp/glow_install_test.XXXXXX)
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/stage" > "$work/install.log"
mv "$work/stage" "$work/moved"
test -x "$work/moved/bin/glow" || { echo "FAIL: no bin/glow installed"; exit 1; }
test -f "$work/moved/share/glow/default.json" || { echo "FAIL: no share/glow/default.json installed"; exit 1; }
test -f "$work/moved/share/doc/glow/docs/cli.md" || { echo "FAIL: no share/doc/glow/docs/cli.md installed"; exit 1; }

# Renders the installed default scene with PREFIX's glow, build and source hidden.
render_hidden() {
  local prefix=$1 out=$2
  unshare --mount bash -euo pipefail -c '
    mount -t tmpfs none "$1"; mount -t tmpfs none "$2"  # the build first: it may lie inside the source
    if ls "$1"/* > /dev/null 2>&1 || ls "$2"/* > /dev/null 2>&1; then echo "FAIL: the tree is still visible"; exit 1; fi
    cd "$4"
    "$3/bin/glow" --version
    "$3/bin/glow" render "$3/share/glow/default.json" --resolution 48x27 --spp 2 -o "$4/out.exr" --png "$4/out.png" --json > "$4/summary.json"
    "$3/bin/glow" export-vdb "$3/share/glow/default.json" -o "$4/glow.vdb" --voxel 0.03 --quiet  # the OpenVDB module in lib/glow
  ' hide "$build" "$source" "$prefix" "$out"
  test -s "$out/glow.vdb" || { echo "FAIL: no volume written"; exit 1; }
  grep -q '"ok": true' "$out/summary.json" || { echo "FAIL: no successful summary"; cat "$out/summary.json"; exit 1; }
  test -s "$out/out.exr" && test -s "$out/out.png" || { echo "FAIL: no image written"; exit 1; }
  # Every channel is in the view layer (the EXR conventions).
  oiiotool --info -v "$out/out.exr" > "$out/info.txt"
  grep -q "ViewLayer.Combined.R" "$out/info.txt" || { echo "FAIL: no ViewLayer.Combined in the EXR"; cat "$out/info.txt"; exit 1; }
}

# Without its module beside it, export-vdb says what it could not load and where it looked.
mkdir -p "$work/alone/bin" "$work/out1" "$work/out2"
cp "$work/moved/bin/glow" "$work/alone/bin/"
if "$work/alone/bin/glow" export-vdb "$work/moved/share/glow/default.json" -o "$work/alone/g.vdb" --voxel 0.03 > "$work/alone.log" 2>&1 ||
   ! grep -q "cannot load the OpenVDB writer libglow_vdb.so; looked at:" "$work/alone.log"; then
  echo "FAIL: export-vdb without lib/glow/libglow_vdb.so:"; cat "$work/alone.log"; exit 1
fi
render_hidden "$work/moved" "$work/out1"
echo "installed prefix: rendered the default scene with $build and $source hidden"

(cd "$work" && cpack -G DEB -B "$work/pkg" --config "$build/CPackConfig.cmake" > "$work/cpack.log") ||
  { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/pkg/*.deb)
dpkg-deb -c "$deb" > "$work/contents.txt"  # listed first: grep -q would stop dpkg-deb with SIGPIPE
grep -q '\./usr/bin/glow$' "$work/contents.txt" || { echo "FAIL: $deb has no /usr/bin/glow"; cat "$work/contents.txt"; exit 1; }
depends=$(dpkg-deb -f "$deb" Depends)
# dpkg-shlibdeps found the libraries glow writes its files with; OpenImageIO, which only the
# tests use, is not among them (it would load 260 libraries at every start, issue 15).
[[ "$depends" == *libopenexr* && "$depends" == *libpng* ]] || { echo "FAIL: $deb depends on '$depends', not on OpenEXR and libpng"; exit 1; }
[[ "$depends" != *libopenimageio* ]] || { echo "FAIL: $deb depends on OpenImageIO: '$depends'"; exit 1; }
dpkg-deb -x "$deb" "$work/deb"
render_hidden "$work/deb/usr" "$work/out2"
echo "package $(basename "$deb"): rendered the default scene from its files; Depends: $depends"
