#!/usr/bin/env bash
# Fails when a library includes a layer it must not (README, "Layout"): the dependency
# direction is common <- {engine, oracle} ; common <- rl ; {engine, oracle, rl} <- tasks ;
# everything below <- app, bench, tools. interop/ reads and writes policy files (rl only) and,
# in run_deployment, joins them to a task and robot (so it may use engine and tasks, as app
# does). engine_mujoco/ implements the engine's pool interface on MuJoCo (common and engine
# only; the engine knows nothing of it). A folder not listed here may include anything.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

declare -A allowed=(
  [common]="common"
  [engine]="common engine"
  [engine_mujoco]="common engine engine_mujoco"
  [oracle]="common oracle"
  [rl]="common rl"
  [report]="common report"
  [interop]="common engine rl tasks interop"
  [viewer]="common engine viewer"
  [tasks]="common engine oracle rl tasks"
)
layers="common engine engine_mujoco oracle rl report interop viewer tasks app bench tools"

status=0
for dir in "${!allowed[@]}"; do
  [[ -d "$dir" ]] || continue
  while IFS= read -r line; do
    file="${line%%:*}"
    rest="${line#*:}"
    lineno="${rest%%:*}"
    inc="$(sed -E 's/.*#include +"([^/"]+)\/.*/\1/' <<<"$rest")"
    [[ " $layers " == *" $inc "* ]] || continue        # not one of ours (e.g. a system header)
    if [[ " ${allowed[$dir]} " != *" $inc "* ]]; then
      echo "layer check: $file:$lineno: $dir/ must not include $inc/ (allowed: ${allowed[$dir]})" >&2
      status=1
    fi
  done < <(grep -rnE '^[[:space:]]*#include +"[a-z_]+/' "$dir" --include='*.hpp' --include='*.cpp' --include='*.h' || true)
done
((status == 0)) && echo "layer check: every library includes only the layers below it"
exit $status
