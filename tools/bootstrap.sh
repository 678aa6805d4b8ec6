#!/usr/bin/env bash
# Installs the Debian packages ogmp builds with (when missing) and builds Release into build/.
# Sourced by tools/ogmp and tools/test; safe to run again: it only does what is missing.
# OGMP_BOOTSTRAP_ONLY=packages: the packages (and three.js) only, no build (.ci/run times the
# two apart).
set -euo pipefail

OGMP_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OGMP_BUILD="${OGMP_BUILD:-$OGMP_ROOT/build}"

ogmp_packages=(
  build-essential cmake pkg-config ccache
  libeigen3-dev libtbb-dev catch2
  libbullet-dev liburdfdom-dev libtinyxml-dev libassimp-dev valgrind
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  libdnnl-dev    # oneDNN: learner.gemm = "onednn" and bf16 (optional: ogmp builds without it)
  libmujoco-dev  # `ogmp bench mujoco` and `ogmp eval --physics mujoco` (optional: ogmp builds without it)
  zlib1g-dev     # the replay viewer's PNG writer
  ffmpeg         # `--video` (optional: only videos need it) and its test (ctest -L viewer)
  chromium       # headless, for keyframe pictures and the replay page's tests (ctest -L viewer)
  libonnx-dev libprotobuf-dev  # `ogmp export`, `--policy FILE.onnx` (optional: interop/)
  libopenmpi-dev openmpi-bin  # `mpirun -np R ogmp train` (optional: ogmp builds without MPI)
  python3-onnx  # the tests check exports with onnx.checker (skipped without it)
  clang libclang-rt-14-dev  # fuzz/run.sh: clang with libFuzzer and its ASan/UBSan runtimes
)
# npm fetches three.js for the replay pages (optional: only `--html`/`--png`/`--video` need it).
# A machine whose Node.js comes with its own npm keeps it; Debian's is a package of its own.
command -v npm >/dev/null 2>&1 || ogmp_packages+=(npm)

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
    local launcher=()
    # A compiler cache, where installed, makes a rebuild of an unchanged file free.
    command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    # shellcheck disable=SC2086  # OGMP_CMAKE_ARGS is a list of flags (CI: -DOGMP_WERROR=ON)
    cmake -S "$OGMP_ROOT" -B "$OGMP_BUILD" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" ${OGMP_CMAKE_ARGS:-} >&2
  fi
  cmake --build "$OGMP_BUILD" -j "$(nproc)" >&2
}

# three.js (npm package `three`) into the build folder, where ogmp inlines it into replay pages;
# no copy of it is in the repository. A failure leaves ogmp without --html, not broken.
ogmp_three_version="0.187.0"
ogmp_install_three() {
  local dir="$OGMP_BUILD/viewer"
  if [[ -f "$dir/node_modules/three/package.json" ]] &&
     grep -q "\"version\": \"$ogmp_three_version\"" "$dir/node_modules/three/package.json"; then
    return 0
  fi
  command -v npm >/dev/null 2>&1 || { echo "ogmp: npm missing: replay pages (--html) unavailable" >&2; return 0; }
  echo "ogmp: installing three@$ogmp_three_version into $dir (for replay pages)" >&2
  mkdir -p "$dir"
  npm install --prefix "$dir" --no-audit --no-fund --loglevel=error "three@$ogmp_three_version" >&2 ||
    echo "ogmp: npm could not install three; replay pages (--html) unavailable" >&2
}

ogmp_install_packages
ogmp_install_three
[[ "${OGMP_BOOTSTRAP_ONLY:-}" == packages ]] || ogmp_build
