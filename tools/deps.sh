#!/usr/bin/env bash
# Installs the Debian 12 packages fxrt builds and tests with, when any is missing.
# Used by tools/demo.sh and tools/test.sh; safe to run again (it only installs what is absent).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  glslang-dev glslang-tools spirv-tools spirv-cross libspirv-cross-c-shared-dev
  libosmesa6-dev libegl-dev libegl1-mesa-dev libgl-dev libgles-dev mesa-utils
  libglfw3-dev libglm-dev nlohmann-json3-dev libstb-dev libimgui-dev libfmt-dev
  libboost-wave-dev libgoogle-perftools-dev libtinyobjloader-dev libtinygltf-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-jsonschema python3-junitparser python3-yaml libxml2-utils
  xvfb xauth
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "tools/deps.sh: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "tools/deps.sh: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/fxrt-apt.log 2>&1 || { tail -20 /tmp/fxrt-apt.log >&2; exit 1; }
