#!/usr/bin/env bash
# Installs the Debian packages ogmp builds with (when missing) and builds Release into build/.
# Sourced by tools/ogmp and tools/test; safe to run again: it only does what is missing.
set -euo pipefail

OGMP_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OGMP_BUILD="${OGMP_BUILD:-$OGMP_ROOT/build}"

ogmp_packages=(
  build-essential cmake pkg-config
  libeigen3-dev libtbb-dev catch2
  libbullet-dev liburdfdom-dev libtinyxml-dev libassimp-dev valgrind
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  libmujoco-dev  # the MuJoCo peer of `ogmp bench mujoco` (optional: ogmp builds without it)
  clang libclang-rt-14-dev  # fuzz/run.sh: clang with libFuzzer and its ASan/UBSan runtimes
)

ogmp_install_packages() {
  local missing=()
  for p in "${ogmp_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]} == 0)) && return 0
  echo "ogmp: installing Debian packages: ${missing[*]}" >&2
  local sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
}

ogmp_build() {
  if [[ ! -f "$OGMP_BUILD/CMakeCache.txt" ]]; then
    cmake -S "$OGMP_ROOT" -B "$OGMP_BUILD" -DCMAKE_BUILD_TYPE=Release >&2
  fi
  cmake --build "$OGMP_BUILD" -j "$(nproc)" >&2
}

ogmp_install_packages
ogmp_build
