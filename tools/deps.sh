#!/usr/bin/env bash
# Installs the Debian 12 packages fxrt builds and tests with, when any is missing.
# Used by tools/demo.sh and tools/test.sh; safe to run again (it only installs what is absent).
#
#   tools/deps.sh          everything: the library, CLI, showcase, browser, tests, benchmarks,
#                          the sanitizer/fuzz pass (clang) and the test-only tools
#   tools/deps.sh --build  only what configuring with tests and benchmarks off and building the
#                          library, the CLI, the showcase and the browser needs (tools/demo.sh:
#                          a first picture should not wait for clang, Xvfb and the test tools)
set -euo pipefail

# glslang-tools belongs here: glslang-dev's CMake package names /usr/bin/glslangValidator, so
# find_package(glslang) fails without it (seen configuring in a fresh debootstrap of bookworm).
build_packages=(
  build-essential cmake ninja-build pkg-config
  glslang-dev glslang-tools spirv-tools spirv-cross libspirv-cross-c-shared-dev
  libosmesa6-dev libegl-dev libegl1-mesa-dev libgl-dev libgles-dev
  libglfw3-dev libglm-dev nlohmann-json3-dev libstb-dev libimgui-dev libfmt-dev
  libboost-wave-dev libgoogle-perftools-dev libtinyobjloader-dev libtinygltf-dev
)
test_packages=(
  git mesa-utils
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-jsonschema python3-junitparser python3-yaml libxml2-utils python3-glad
  xvfb xauth
  clang libclang-rt-14-dev
)
case "${1:-}" in
  "") packages=("${build_packages[@]}" "${test_packages[@]}") ;;
  --build) packages=("${build_packages[@]}") ;;
  *) echo "tools/deps.sh: unknown argument '$1' (none, or --build)" >&2; exit 2 ;;
esac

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
