#!/usr/bin/env bash
# The sanitizer job: the unit tests under AddressSanitizer + UndefinedBehaviorSanitizer, and the
# threading tests (world pool, PPO gradients, training on 1 and 2 threads) under ThreadSanitizer.
# Each build has its own directory (build-asan/, build-tsan/), so the Release build/ is left alone.
#   tools/sanitize.sh [asan|tsan|all]     (default all; OGMP_JOBS=N for the build parallelism;
#   OGMP_SANITIZE_TARGETS="common_tests rl_tests" builds and runs only those test executables)
# Any sanitizer report fails the test that triggered it (halt_on_error / exitcode).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mode="${1:-all}"
jobs="${OGMP_JOBS:-$(nproc)}"
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

configure() {  # configure DIR FLAGS
  cmake -S . -B "$1" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
    -DCMAKE_CXX_FLAGS="$2 -fno-omit-frame-pointer" \
    -DCMAKE_EXE_LINKER_FLAGS="$2" -DCMAKE_SHARED_LINKER_FLAGS="$2" > /dev/null
}

run_asan() {
  configure build-asan "-fsanitize=address,undefined -fno-sanitize-recover=undefined"
  local targets=()
  [[ -n "${OGMP_SANITIZE_TARGETS:-}" ]] && read -r -a targets <<< "$OGMP_SANITIZE_TARGETS"
  cmake --build build-asan -j "$jobs" ${targets[@]:+--target "${targets[@]}"}
  (cd build-asan &&
    export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 &&
    if ((${#targets[@]})); then  # ctest names do not say their executable: run each directly
      for t in "${targets[@]}"; do "tests/$t" "~[slow]"; done
    else
      ctest -LE slow -j "$jobs" --output-on-failure
    fi)
}

run_tsan() {
  configure build-tsan "-fsanitize=thread"
  cmake --build build-tsan -j "$jobs" --target engine_tests rl_tests tasks_tests
  # oneTBB is not built with TSan: its own synchronisation is invisible to it, so the
  # reports inside TBB's scheduler are suppressed (tools/tsan.supp); ours are not.
  (cd build-tsan &&
    TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/../tools/tsan.supp" \
    ctest -R "thread" -j "$jobs" --output-on-failure)
}

case "$mode" in
  asan) run_asan ;;
  tsan) run_tsan ;;
  all) run_asan && run_tsan ;;
  *) echo "usage: tools/sanitize.sh [asan|tsan|all]" >&2; exit 2 ;;
esac
