#!/usr/bin/env bash
# Installs every Debian package Glow needs to build, test and run (DESIGN.md "Dependencies").
# Idempotent; uses sudo when not root. OpenColorIO (colour management) and OpenVDB (glow export-vdb;
# its CMake module needs Boost.Iostreams) are issue 14's. Debian's blender is used by the checks in
# scripts/blender/ only, never by the build or CI, so it is not installed here.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libembree-dev libopenexr-dev libpng-dev libfreetype-dev
  # The tests' independent image reader and writer (glow itself does not link it); its CMake
  # config names OpenCV's include folder.
  libopenimageio-dev openimageio-tools libopencv-dev
  libopenmesh-dev libimgui-dev libglfw3-dev libglm-dev libtbb-dev
  nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev googletest libbenchmark-dev
  libgl1-mesa-dev libgl1-mesa-dri xvfb xauth x11-utils fonts-dejavu-core
  libopencolorio-dev libopenvdb-dev libboost-iostreams-dev python3-jsonschema
  file  # CPack's .deb generator (dpkg-shlibdeps) finds the executables with it
  # The fuzzers (tests/fuzz): clang 14, whose libFuzzer runtime is in libclang-rt-14-dev;
  # util-linux for the failure-injection tests' private mounts (unshare).
  clang libclang-rt-14-dev llvm util-linux
  python3 python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
  slurm-wlm munge
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo_cmd=(); [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
