#!/usr/bin/env bash
# Data-parallel overhead on one machine: the same training (same seed, same total env count,
# hence the same numbers) as 1 rank x 2 threads and as 2 ranks x 1 thread, alternated ROUNDS
# times so that a shared machine's load falls on both alike. Prints each run's env steps/s
# (the mean of metrics.csv's steps_per_s after the first iteration, which builds the worlds'
# caches), their ratio, and the bytes each rank sent per iteration (`ogmp train` prints them).
#
#   bench/mpi/compare_ranks.sh [BUILD_DIR]     (TASK, ROBOT, ENVS, ITERATIONS, ROUNDS to change)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../bench_script.sh" compare_ranks.sh "${1:-}"
TASK="${TASK:-soccer-kick}"
ROBOT="${ROBOT:-berkeley_humanoid}"
ENVS="${ENVS:-512}"
ITERATIONS="${ITERATIONS:-4}"
ROUNDS="${ROUNDS:-2}"
command -v mpirun >/dev/null || { echo "compare_ranks.sh: mpirun not found (apt-get install openmpi-bin)" >&2; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1
args=(train --task "$TASK" --envs "$ENVS" --iterations "$ITERATIONS" --no-eval --seed 1)
[[ $TASK == reach-avoid ]] || args+=(--robot "$ROBOT")

rate() {  # mean steps_per_s after iteration 1
  python3 - "$1/metrics.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))[1:]
print(sum(float(r["steps_per_s"]) for r in rows) / len(rows))
PY
}
[[ $TASK == reach-avoid ]] && ROBOT=""
echo "task $TASK${ROBOT:+ ($ROBOT)}, $ENVS envs, $ITERATIONS iterations, load average $(load_average 1-3)"
for round in $(seq "$ROUNDS"); do
  "$OGMP" "${args[@]}" --threads 2 --out "$tmp/one-$round" > "$tmp/one.log"
  mpirun --oversubscribe -np 2 "$OGMP" "${args[@]}" --threads 1 --out "$tmp/two-$round" > "$tmp/two.log"
  one=$(rate "$tmp/one-$round")
  two=$(rate "$tmp/two-$round")
  bytes=$(sed -n 's/^MPI traffic: //p' "$tmp/two.log")
  # The same training: every metric but the wall-time ones agrees (the checkpoints differ only
  # in the stored train.threads).
  same=$(python3 - "$tmp/one-$round/metrics.csv" "$tmp/two-$round/metrics.csv" <<'PY'
import csv, sys
def untimed(f):
    rows = list(csv.DictReader(open(f)))
    return [{k: v for k, v in r.items() if k != "steps_per_s" and not k.startswith("seconds_")} for r in rows]
print("same metrics" if untimed(sys.argv[1]) == untimed(sys.argv[2]) else "METRICS DIFFER")
PY
)
  python3 -c "print(f'round $round: 1 rank x 2 threads {float($one):9.0f} steps/s | 2 ranks x 1 thread {float($two):9.0f} steps/s | ratio {float($two)/float($one):.3f} | $bytes | $same')"
done
