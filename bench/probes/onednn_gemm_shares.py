#!/usr/bin/env python3
"""Where the PPO update's oneDNN products spend their time, shape by shape.

Usage:
  ONEDNN_VERBOSE=1 build/bin/ogmp bench ppo --threads 1 --envs 1024 --rounds 1 \
      --products onednn-bf16 > verbose.txt
  bench/probes/onednn_gemm_shares.py verbose.txt --rounds-run 2

oneDNN prints one `onednn_verbose,exec,...` line per matmul call with its problem
(`MxK:KxN:MxN`, row-major) and its execution time in ms. This sums them per problem and layout,
leaves out the rollout inference's products (their batch is `--inference-rows`, 256 by default:
the runner's inference chunk), and divides by the update rounds the bench ran (the warm-up plus
`--rounds`). The bench's own `update` line, printed in the same file, is the wall time of one
round; the difference is the time outside oneDNN (elementwise passes, bf16 rounding, the
losses, Adam), plus what printing the verbose lines costs, so it is an upper bound.
"""
import argparse
import collections
import re
import sys

PROBLEM = re.compile(r"^(\d+)x(\d+):(\d+)x(\d+)")
UPDATE = re.compile(r"^  update\s+[0-9.]+ s")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("verbose_file")
    parser.add_argument("--rounds-run", type=int, default=2,
                        help="update rounds in the file: warm-up + --rounds (default 2)")
    parser.add_argument("--inference-rows", type=int, default=256,
                        help="the batch of rollout inference's products, left out (default 256)")
    parser.add_argument("--top", type=int, default=15, help="problems listed (default 15)")
    args = parser.parse_args()

    seconds = collections.defaultdict(float)
    flops = collections.defaultdict(float)
    calls = collections.Counter()
    update_line = None
    with open(args.verbose_file) as f:
        for line in f:
            if update_line is None and UPDATE.match(line):
                update_line = line.strip()
            if not line.startswith("onednn_verbose,exec,"):
                continue
            fields = line.rstrip("\n").split(",")
            problem, ms = fields[-2], float(fields[-1])
            match = PROBLEM.match(problem)
            if match is None:
                continue
            m, k, _, n = map(int, match.groups())
            if m == args.inference_rows:
                continue
            layouts = " ".join(x.split("::blocked:")[0] + ":" + x.split("::blocked:")[1].split(":")[0]
                               for x in fields[6].split() if "::blocked:" in x)
            key = (problem, layouts)
            seconds[key] += ms / 1000.0
            flops[key] += 2.0 * m * k * n
            calls[key] += 1
    if not seconds:
        print(f"{args.verbose_file}: no oneDNN exec lines (was ONEDNN_VERBOSE=1 set?)",
              file=sys.stderr)
        return 1
    total = sum(seconds.values()) / args.rounds_run
    total_flop = sum(flops.values()) / args.rounds_run
    print(f"oneDNN products per update round: {total:.3f} s, {total_flop / 1e9:.1f} GFLOP, "
          f"{total_flop / total / 1e9:.1f} GFLOP/s")
    if update_line:
        print(f"bench: {update_line}")
    print(f"{'s/round':>8} {'share':>6} {'calls':>7} {'GFLOP/s':>8}  problem (row-major), layouts")
    for key, s in sorted(seconds.items(), key=lambda kv: -kv[1])[: args.top]:
        per_round = s / args.rounds_run
        print(f"{per_round:8.3f} {100 * per_round / total:5.1f}% {calls[key] // args.rounds_run:7d} "
              f"{flops[key] / s / 1e9:8.1f}  {key[0]}  {key[1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
