#!/usr/bin/env bash
# Data-parallel training under mpirun (issue 18), one case per ctest entry:
#   reach_avoid_bitwise | soccer_kick_bitwise  2 ranks x N envs against 1 rank x 2N envs: the same
#       metrics.csv (timing columns aside) and byte-identical checkpoints, iteration by iteration
#       (the normaliser, the advantages, every gradient and the adaptive learning rate included)
#       (soccer-kick: metrics only, since a loco checkpoint keeps each rank's share of the
#       Bullet worlds as that rank saved it)
#   soccer_kick_resume_two_ranks  2 ranks stopped at iteration 2 and resumed on 2 ranks: the
#       same metrics and byte-identical checkpoints as the uninterrupted 2-rank run (each
#       rank's worlds replayed exactly)
#   rank0_writes        only rank 0 writes: the other rank leaves no file behind and prints nothing
#   resume_in_one_rank  a 2-rank run's checkpoint resumed by 1 rank continues as the 2-rank run does
#   rank_killed         a rank killed mid-run ends the job naming it; the last checkpoint resumes
#   rank_hangs          a rank that stops answering ends the job within train.rank_timeout_s,
#                       named by rank 0; the last checkpoint resumes
# Exits 77 (ctest: skipped) where mpirun is missing.
set -euo pipefail
case_name="$1"
bin="$(cd "$2" && pwd)/ogmp"
mpirun="${3:-mpirun}"
command -v "$mpirun" >/dev/null 2>&1 || { echo "mpirun not found: skipped"; exit 77; }

work="$(mktemp -d "${TMPDIR:-/tmp}/ogmp-mpi-test.XXXXXX")"
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Oversubscribed ranks must yield the core when they wait (2 ranks on 2 shared cores).
export OMPI_MCA_mpi_yield_when_idle=1 OMPI_MCA_rmaps_base_oversubscribe=1
mpi() { "$mpirun" --oversubscribe -np "$@"; }
fail() { echo "FAIL: $*" >&2; exit 1; }

# metrics.csv without its wall-time columns.
untimed() {
  python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
keep = [i for i, h in enumerate(rows[0]) if not (h == "steps_per_s" or h.startswith("seconds_"))]
for r in rows:
    print(",".join(r[i] for i in keep))
PY
}

same_run() {  # $1 $2: run directories that must hold the same training; $3=metrics: only those
  diff <(untimed "$1/metrics.csv") <(untimed "$2/metrics.csv") >/dev/null ||
    { diff <(untimed "$1/metrics.csv") <(untimed "$2/metrics.csv") | head -20 >&2; fail "metrics differ: $1 $2"; }
  if [[ "${3:-}" == metrics ]]; then
    echo "same metrics: $1 $2"
    return
  fi
  local n=0
  for c in "$1"/checkpoints/iter_*.ckpt; do
    cmp "$c" "$2/checkpoints/$(basename "$c")" || fail "checkpoint $(basename "$c") differs"
    n=$((n + 1))
  done
  ((n > 0)) || fail "no checkpoints in $1"
  echo "same metrics and $n identical checkpoints: $1 $2"
}

reach=(--task reach-avoid --threads 1 --seed 3 --no-eval --set train.checkpoint_every=1)
soccer=(--task soccer-kick --robot berkeley_humanoid --threads 1 --seed 3 --no-eval
        --set train.checkpoint_every=1 --set train.steps_per_env=8)

case "$case_name" in
  reach_avoid_bitwise)
    "$bin" train "${reach[@]}" --envs 512 --iterations 3 --out "$work/one" >/dev/null
    mpi 2 "$bin" train "${reach[@]}" --envs 512 --iterations 3 --out "$work/two" >/dev/null
    same_run "$work/one" "$work/two"
    ;;
  soccer_kick_bitwise)
    "$bin" train "${soccer[@]}" --envs 512 --iterations 2 --out "$work/one" >/dev/null
    mpi 2 "$bin" train "${soccer[@]}" --envs 512 --iterations 2 --out "$work/two" >/dev/null
    same_run "$work/one" "$work/two" metrics
    ;;
  soccer_kick_resume_two_ranks)
    mpi 2 "$bin" train "${soccer[@]}" --envs 512 --iterations 4 --out "$work/two" >/dev/null
    mpi 2 "$bin" train "${soccer[@]}" --envs 512 --iterations 2 --out "$work/mixed" >/dev/null
    mpi 2 "$bin" train --resume "$work/mixed" --iterations 4 --no-eval >"$work/log" 2>&1 ||
      { cat "$work/log"; fail "the 2-rank resume failed"; }
    ! grep -q "start new episodes" "$work/log" || { cat "$work/log"; fail "the resume was not exact"; }
    rm "$work/mixed"/checkpoints/iter_00000[12].ckpt
    same_run "$work/mixed" "$work/two"
    ;;
  rank0_writes)
    # Rank 1 runs in its own empty directory with a relative --out: had it written, the files
    # would be there.
    mkdir -p "$work/rank0" "$work/rank1"
    out="$work/rank0/run"
    mpi 1 -wdir "$work/rank0" "$bin" train "${reach[@]}" --envs 512 --iterations 2 --out run : \
      -np 1 -wdir "$work/rank1" "$bin" train "${reach[@]}" --envs 512 --iterations 2 --out run \
      >"$work/log" 2>&1 || { cat "$work/log"; fail "the 2-rank run failed"; }
    [[ -f "$out/metrics.csv" && -f "$out/checkpoints/latest.ckpt" ]] || fail "rank 0 wrote no run"
    [[ -z "$(ls -A "$work/rank1")" ]] || { ls -R "$work/rank1"; fail "rank 1 wrote files"; }
    [[ $(grep -c '^\[' "$work/log") -eq 2 ]] || { cat "$work/log"; fail "not one progress line per iteration"; }
    grep -q 'ranks [0-9]* [0-9]* steps/s' "$work/log" || { cat "$work/log"; fail "no per-rank steps/s"; }
    echo "only rank 0 wrote; one progress line per iteration, with both ranks' rates"
    ;;
  resume_in_one_rank)
    mpi 2 "$bin" train "${reach[@]}" --envs 512 --iterations 4 --out "$work/two" >/dev/null
    mpi 2 "$bin" train "${reach[@]}" --envs 512 --iterations 2 --out "$work/mixed" >/dev/null
    "$bin" train --resume "$work/mixed" --iterations 4 --no-eval >/dev/null
    # The first sitting's checkpoints store its train.iterations (2): compare the resumed ones.
    rm "$work/mixed"/checkpoints/iter_00000[12].ckpt
    same_run "$work/mixed" "$work/two"
    ;;
  rank_killed | rank_hangs)
    # Rank 1 kills (or stops) itself once the run has its second checkpoint.
    signal=KILL
    [[ $case_name == rank_hangs ]] && signal=STOP
    cat >"$work/rank.sh" <<SH
#!/usr/bin/env bash
if [[ \${OMPI_COMM_WORLD_RANK:-0} == 1 ]]; then
  ( while [[ ! -f "$work/run/checkpoints/iter_000002.ckpt" ]]; do sleep 0.05; done
    kill -$signal \$\$ ) &
fi
exec "$bin" train ${reach[*]} --envs 512 --iterations 100000 --out "$work/run" \
  --set train.rank_timeout_s=5
SH
    chmod +x "$work/rank.sh"
    status=0
    mpi 2 "$work/rank.sh" >"$work/log" 2>&1 || status=$?
    cat "$work/log" | tail -20
    ((status != 0)) || fail "the job did not fail"
    if [[ $case_name == rank_killed ]]; then
      grep -Eiq 'rank 1 .*(signal|killed|exited)|process rank 1' "$work/log" || fail "the message does not name rank 1"
    else
      grep -q 'no answer within 5.* s (train.rank_timeout_s) from rank 1' "$work/log" ||
        fail "rank 0 did not name rank 1 as silent"
    fi
    # The last checkpoint is whole: one rank resumes from it and trains one more iteration.
    last=$("$bin" train --resume "$work/run" --iterations 1 --no-eval 2>&1 | head -1 || true)
    echo "$last"
    it=$(sed -n 's/.*at iteration \([0-9]*\).*/\1/p' <<<"$last")
    [[ -n "$it" ]] || fail "no checkpoint to resume"
    "$bin" train --resume "$work/run" --iterations $((it + 1)) --no-eval >"$work/resumed" 2>&1 ||
      { cat "$work/resumed"; fail "the last checkpoint did not resume"; }
    echo "job ended with status $status; resumed from iteration $it"
    ;;
  *) fail "unknown case $case_name" ;;
esac
