#!/usr/bin/env bash
# Instruction-count regression check (deterministic, unlike wall time): runs every workload of
# ogmp_perf under callgrind and compares its instruction count with bench/perf/baseline.json.
# Fails, naming the workload and the change, when one costs more than the tolerance over its
# baseline.
#
#   bench/perf/check.sh                 check (CI runs this)
#   bench/perf/check.sh --update        measure and rewrite the baseline after an intended change
#   OGMP_PERF_TOLERANCE=0.05 bench/perf/check.sh
#   OGMP_PERF_ONLY=ppo-minibatch bench/perf/check.sh     one workload (not with --update)
#   OGMP_PERF_BASELINE=FILE bench/perf/check.sh         another baseline file (selftest.sh)
#   OGMP_PERF_BUILD=DIR bench/perf/check.sh   count with ogmp_perf of an existing Release build
#                                   configured with -DOGMP_ARCH= (CI: its build/, no second build)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${OGMP_PERF_BUILD:-$root/build-perf}"
baseline="${OGMP_PERF_BASELINE:-$root/bench/perf/baseline.json}"
tolerance="${OGMP_PERF_TOLERANCE:-0.03}"
update=0
[[ "${1:-}" == "--update" ]] && update=1

command -v valgrind >/dev/null || { echo "perf check: valgrind is missing (tools/bootstrap.sh installs it)" >&2; exit 1; }
# Portable code generation: valgrind cannot decode AVX-512, and counts must not depend on the
# host's vector unit. The own build-perf/ is configured every time, so it cannot keep another
# instruction set (OGMP_ARCH defaults to native). A build given by OGMP_PERF_BUILD is not
# reconfigured (that would rebuild someone's build for another instruction set): it must already
# be a Release build with the compiler's default instruction set, as the baseline's.
if [[ -n "${OGMP_PERF_BUILD:-}" ]]; then
  cache="$build/CMakeCache.txt"
  [[ -f "$cache" ]] || { echo "perf check: OGMP_PERF_BUILD=$build has no CMakeCache.txt (configure it first)" >&2; exit 1; }
  grep -qx 'OGMP_ARCH:STRING=' "$cache" && grep -qx 'CMAKE_BUILD_TYPE:STRING=Release' "$cache" &&
    ! grep -qx 'CMAKE_UNITY_BUILD:BOOL=ON' "$cache" || {
    echo "perf check: OGMP_PERF_BUILD=$build must be configured with -DCMAKE_BUILD_TYPE=Release -DOGMP_ARCH= and no unity build (it has $(grep -E '^(OGMP_ARCH|CMAKE_BUILD_TYPE|CMAKE_UNITY_BUILD):' "$cache" | tr '\n' ' '))" >&2
    exit 1
  }
else
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DOGMP_ARCH= -DOGMP_BUILD_TESTS=OFF >/dev/null
fi
cmake --build "$build" -j "$(nproc)" --target ogmp_perf >&2

# The workloads run the learner on Eigen (learner.gemm's default). oneDNN, where a workload or a
# changed default reaches it, picks its instruction set at run time: capped here at AVX2, which
# valgrind executes, so that a count never depends on the host's AVX-512 or AMX.
export ONEDNN_MAX_CPU_ISA=AVX2

out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
declare -A measured
workloads=$("$build/bin/ogmp_perf" --list)
if [[ -n "${OGMP_PERF_ONLY:-}" ]]; then
  ((update)) && { echo "perf check: --update measures every workload; unset OGMP_PERF_ONLY" >&2; exit 2; }
  grep -qx "$OGMP_PERF_ONLY" <<<"$workloads" || { echo "perf check: unknown workload '$OGMP_PERF_ONLY'" >&2; exit 2; }
  workloads="$OGMP_PERF_ONLY"
fi
# One workload per core at once (each runs one thread under valgrind; the counts do not depend
# on what runs beside them).
pids=()
for w in $workloads; do
  while (($(jobs -rp | wc -l) >= $(nproc))); do wait -n || true; done
  valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$out/$w.out" \
    "$build/bin/ogmp_perf" "$w" > "$out/$w.log" 2>&1 &
  pids+=($!)
done
i=0
for w in $workloads; do
  wait "${pids[$i]}" || { cat "$out/$w.log" >&2; echo "perf check: workload $w failed" >&2; exit 1; }
  i=$((i + 1))
  measured[$w]=$(awk '/^totals:/ {print $2; exit}' "$out/$w.out")
  echo "  measured $w: ${measured[$w]} instructions" >&2
done

if ((update)); then
  {
    echo "{"
    first=1
    for w in $(printf '%s\n' "${!measured[@]}" | sort); do
      ((first)) || echo ","
      printf '  "%s": %s' "$w" "${measured[$w]}"
      first=0
    done
    echo ""
    echo "}"
  } > "$baseline"
  echo "perf check: wrote $baseline"
  exit 0
fi

[[ -f "$baseline" ]] || { echo "perf check: no baseline at $baseline; run bench/perf/check.sh --update" >&2; exit 1; }
status=0
printf '%-34s %16s %16s %9s\n' workload baseline measured change
for w in $(printf '%s\n' "${!measured[@]}" | sort); do
  base=$(sed -n "s/^ *\"$w\": *\([0-9]*\).*/\1/p" "$baseline")
  if [[ -z "$base" ]]; then
    echo "perf check: workload $w has no baseline; run bench/perf/check.sh --update" >&2
    status=1
    continue
  fi
  change=$(awk -v m="${measured[$w]}" -v b="$base" 'BEGIN { printf "%+.2f%%", 100 * (m - b) / b }')
  printf '%-34s %16s %16s %9s\n' "$w" "$base" "${measured[$w]}" "$change"
  if awk -v m="${measured[$w]}" -v b="$base" -v t="$tolerance" 'BEGIN { exit !(m > b * (1 + t)) }'; then
    echo "perf check: FAILED: $w costs $change instructions over its baseline (tolerance $(awk -v t="$tolerance" 'BEGIN{printf "%.0f%%", 100*t}'))" >&2
    status=1
  fi
done
((status == 0)) && echo "perf check: all workloads within tolerance"
exit $status
