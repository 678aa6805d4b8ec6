#!/usr/bin/env bash
# The sanitizer job: the unit tests under AddressSanitizer + UndefinedBehaviorSanitizer, and the
# threading tests (the world pool, PPO gradients, training on 1 and 2 threads) under
# ThreadSanitizer. Each build has its own directory (build-asan/, build-tsan/; configured by
# tools/sanitizer_build.sh), so the Release build/ is left alone.
#   tools/sanitize.sh [asan|tsan|all]     (default all; OGMP_JOBS=N for the build parallelism)
#   OGMP_SANITIZE_TARGETS="common_tests rl_tests" tools/sanitize.sh asan
#                                         builds and runs only those test executables
# Any sanitizer report fails the test that triggered it (halt_on_error / exitcode).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source tools/sanitizer_build.sh
mode="${1:-all}"
jobs="$ogmp_sanitizer_jobs"

run_asan() {
  ogmp_configure_asan
  local targets=()
  [[ -n "${OGMP_SANITIZE_TARGETS:-}" ]] && read -r -a targets <<< "$OGMP_SANITIZE_TARGETS"
  # ogmp_tests: every test executable and the `ogmp` command some of them run.
  if ((${#targets[@]})); then
    cmake --build build-asan -j "$jobs" --target "${targets[@]}"
  else
    cmake --build build-asan -j "$jobs" --target ogmp_tests
  fi
  (cd build-asan &&
    export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 &&
    if ((${#targets[@]})); then  # ctest names do not say their executable: run each directly
      for t in "${targets[@]}"; do "tests/$t" "~[slow]~[integration]"; done
    else
      ctest -L unit -j "$jobs" --output-on-failure
    fi)
}

run_tsan() {
  ogmp_configure_tsan
  # threading_tests: the threading test sources of engine_tests, rl_tests and tasks_tests.
  cmake --build build-tsan -j "$jobs" --target threading_tests
  # oneTBB is built with TSan (ogmp_tsan_tbb), so its synchronisation is seen; tools/tsan.supp
  # covers only what uninstrumented libraries do with their own memory.
  (cd build-tsan &&
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/../tools/tsan.supp" &&
    tests/threading_tests "[pool]~[slow]" &&
    tests/threading_tests "*thread count*" &&
    tests/threading_tests "*bitwise identical on 1 and 2 threads")
}

case "$mode" in
  asan) run_asan ;;
  tsan) run_tsan ;;
  all) run_asan && run_tsan ;;
  *) echo "usage: tools/sanitize.sh [asan|tsan|all]" >&2; exit 2 ;;
esac
