#!/usr/bin/env bash
# Builds the libFuzzer harnesses with clang into build-asan/ (ASan + UBSan; the build the
# sanitized unit tests use, tools/sanitizer_build.sh) and runs each for a bounded time on its
# committed seed corpus (fuzz/corpus/<name>/; new inputs it finds go to
# build-asan/fuzz/corpus/<name>/, not into the repository). A crash, leak, sanitizer report,
# hang (-timeout) or out-of-memory (-rss_limit_mb) fails the script and leaves the input in
# build-asan/fuzz/artifacts/<name>/; turn each into a regular test (tests/engine, tests/common,
# tests/rl) before fixing it.
#   fuzz/run.sh [seconds per harness, default 60] [harness ...]
#   (default harnesses: urdf config assets checkpoint onnx; OGMP_JOBS=N for the build)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source tools/sanitizer_build.sh
seconds="${1:-60}"
shift || true
harnesses=("$@")
((${#harnesses[@]})) || harnesses=(urdf config assets checkpoint onnx)

ogmp_configure_asan
targets=()
for h in "${harnesses[@]}"; do targets+=("${h}_fuzz"); done
cmake --build build-asan -j "$ogmp_sanitizer_jobs" --target "${targets[@]}"

out=build-asan/fuzz
# One harness per core at once (libFuzzer itself runs one thread): OGMP_JOBS harnesses side by
# side, each for the full time.
fuzz_one() {  # fuzz_one HARNESS: runs it; its exit status says whether it held the contract
  local h="$1"
  mkdir -p "$out/corpus/$h" "$out/artifacts/$h"
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ASAN_OPTIONS=detect_leaks=1 \
    "$out/${h}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$out/artifacts/$h/" \
    "$out/corpus/$h" "fuzz/corpus/$h" > "$out/$h.log" 2>&1
}
pids=()
for h in "${harnesses[@]}"; do
  while (($(jobs -rp | wc -l) >= ogmp_sanitizer_jobs)); do wait -n || true; done
  echo "fuzz: $h for ${seconds}s" >&2
  fuzz_one "$h" &
  pids+=($!)
done
status=0
for i in "${!harnesses[@]}"; do
  h="${harnesses[$i]}"
  if ! wait "${pids[$i]}"; then
    echo "fuzz: $h FAILED; its log: $out/$h.log, the input: $out/artifacts/$h/" >&2
    tail -40 "$out/$h.log" >&2
    status=1
  else
    grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$out/$h.log" | sed "s/^/fuzz: $h /" >&2
  fi
done
exit $status
