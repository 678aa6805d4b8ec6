#!/usr/bin/env bash
# Scaling sweep: WorldPool env steps/s against env count (64, 256, 1024, 4096) and threads
# (1, 2) for each robot, with `ogmp bench engine` (each call times the pool on 1 thread and on
# 2 threads, interleaved, on the same worlds). Each phase simulates about the same number of
# env steps (ENV_STEPS), so large env counts run fewer steps, but never fewer than MIN_STEPS:
# every phase starts from the reset pose, 1-2 cm above the ground, and the first env step or
# two (the drop onto the feet, few contacts) are cheaper than standing. The whole sweep takes
# about 5-8 minutes on 2 cores. Writes docs/scaling.csv and docs/scaling.svg.
#
#   bench/scaling/run_scaling.sh [BUILD_DIR]      (default: build)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../bench_script.sh" run_scaling.sh "${1:-}" ogmp_plot_scaling
PLOT="$BUILD/bin/ogmp_plot_scaling"
ROBOTS="${ROBOTS:-hector_v1 berkeley_humanoid unitree_g1 unitree_h1}"
ENVS="${ENVS:-64 256 1024 4096}"
ENV_STEPS="${ENV_STEPS:-8192}"
MIN_STEPS="${MIN_STEPS:-6}"
ROUNDS="${ROUNDS:-2}"
CSV="${CSV:-$ROOT/docs/scaling.csv}"
SVG="${SVG:-${CSV%.csv}.svg}"
echo "robot,envs,steps,threads,env_steps_per_s,us_per_substep_per_env,thread_scaling,load_average_1min" > "$tmp/sweep.csv"
for robot in $ROBOTS; do
  for n in $ENVS; do
    steps=$(( ENV_STEPS / n )); (( steps < MIN_STEPS )) && steps=$MIN_STEPS
    load="$(load_average)"
    "$OGMP" bench engine --robot "$robot" --envs "$n" --steps "$steps" --rounds "$ROUNDS" --threads 2 \
      --json "$tmp/run.json" > /dev/null 2> "$tmp/log" || { cat "$tmp/log" >&2; exit 1; }
    python3 - "$tmp/run.json" "$load" >> "$tmp/sweep.csv" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
env_steps = j["envs"] * j["steps"]
dec = j["decimation"]
t1, t2 = j["seconds"]["pool_1_thread"], j["seconds"]["pool_k_threads"]
for threads, t in ((1, t1), (2, t2)):
    print(f'{j["robot"]},{j["envs"]},{j["steps"]},{threads},{env_steps / t:.1f},'
          f'{t * 1e6 / (env_steps * dec):.2f},{t1 / t2:.3f},{sys.argv[2]}')
PY
    tail -n 2 "$tmp/sweep.csv" >&2
  done
done
cp "$tmp/sweep.csv" "$CSV"
"$PLOT" "$CSV" "$SVG"
echo "Wrote $CSV and $SVG"
