#!/usr/bin/env bash
# Builds the libFuzzer harnesses with clang (ASan + UBSan, into build-fuzz/) and runs each for a
# bounded time on its committed seed corpus (fuzz/corpus/<name>/; new inputs it finds go to
# build-fuzz/corpus/<name>/, not into the repository). A crash, leak, sanitizer report, hang
# (-timeout) or out-of-memory (-rss_limit_mb) fails the script and leaves the input in
# build-fuzz/artifacts/<name>/; turn each into a regular test (tests/engine, tests/common,
# tests/rl) before fixing it.
#   fuzz/run.sh [seconds per harness, default 60] [harness ...]   (default: urdf config checkpoint)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds="${1:-60}"
shift || true
harnesses=("$@")
((${#harnesses[@]})) || harnesses=(urdf config checkpoint)
jobs="${OGMP_JOBS:-$(nproc)}"
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" \
  -DOGMP_FUZZ=ON -DOGMP_BUILD_TESTS=OFF -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" > /dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=("${h}_fuzz"); done
cmake --build build-fuzz -j "$jobs" --target "${targets[@]}"

status=0
for h in "${harnesses[@]}"; do
  mkdir -p "build-fuzz/corpus/$h" "build-fuzz/artifacts/$h"
  echo "fuzz: $h for ${seconds}s" >&2
  if ! UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ASAN_OPTIONS=detect_leaks=1 \
    "build-fuzz/fuzz/${h}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$h/" \
    "build-fuzz/corpus/$h" "fuzz/corpus/$h" > "build-fuzz/$h.log" 2>&1; then
    echo "fuzz: $h FAILED; its log: build-fuzz/$h.log, the input: build-fuzz/artifacts/$h/" >&2
    tail -40 "build-fuzz/$h.log" >&2
    status=1
  else
    grep -E "^stat::number_of_executed_units|^stat::new_units_added" "build-fuzz/$h.log" | sed "s/^/fuzz: $h /" >&2
  fi
done
exit $status
