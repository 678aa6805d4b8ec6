#!/bin/sh
# Runs `ogmp bench ppo --peer`: ours and the PyTorch peer on the same sizes and thread count,
# printing ours over theirs. Usage: bench/peers/run_ppo_peer.sh [BUILD_DIR] [extra bench flags]
# Default sizes: 1024 envs x 32 steps (the peer's update takes ~7 s per round on one core of
# these 2-core machines; 4096 envs would take minutes per round).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
[ $# -gt 0 ] && shift
/usr/bin/python3 -c "import torch" 2>/dev/null || "$here/setup_torch.sh"
exec "$build/bin/ogmp" bench ppo --envs 1024 --steps 32 --peer "$@"
