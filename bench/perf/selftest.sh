#!/usr/bin/env bash
# Self-test of the instruction-count check: on the cheapest workload, a baseline 10% below the
# measured count must fail with a message naming the workload and the change, and the measured
# count itself must pass. Reuses the perf build of check.sh (run that first; CI does).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
workload=oracle-reach-manipulate-detach
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

count=$(sed -n "s/^ *\"$workload\": *\([0-9]*\).*/\1/p" "$root/bench/perf/baseline.json")
[[ -n "$count" ]] || { echo "perf selftest: no baseline for $workload" >&2; exit 1; }

# A baseline 10% cheaper than the committed one: the check must fail and say so.
printf '{\n  "%s": %d\n}\n' "$workload" $((count * 9 / 10)) > "$tmp/low.json"
if OGMP_PERF_BASELINE="$tmp/low.json" OGMP_PERF_ONLY=$workload "$root/bench/perf/check.sh" > "$tmp/low.log" 2>&1; then
  cat "$tmp/low.log" >&2
  echo "perf selftest: FAILED: a 10% regression of $workload passed the check" >&2
  exit 1
fi
grep -q "FAILED: $workload costs +1[01]\.[0-9]*% instructions over its baseline (tolerance 3%)" "$tmp/low.log" || {
  cat "$tmp/low.log" >&2
  echo "perf selftest: FAILED: the check failed without naming $workload and its change" >&2
  exit 1
}

# The committed baseline: the same workload passes.
OGMP_PERF_ONLY=$workload "$root/bench/perf/check.sh" > "$tmp/ok.log" 2>&1 || {
  cat "$tmp/ok.log" >&2
  echo "perf selftest: FAILED: $workload does not pass against the committed baseline" >&2
  exit 1
}
echo "perf selftest: a 10% regression fails naming the workload; the baseline passes"
