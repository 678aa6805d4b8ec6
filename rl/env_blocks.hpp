#pragma once
// Which envs this process holds of a run, and the fixed blocks of envs that every reduction of
// the learner runs over. A reduction sums within each block, then over the blocks in order, so
// its result depends on the blocks alone: not on the thread count, and not on how the blocks
// are shared among the ranks of a data-parallel run (each rank holds whole, consecutive blocks).
#include <algorithm>

namespace ogmp::rl {

struct EnvBlocks {
  int total_envs = 0;  // the whole run's
  int first_env = 0;   // global index of this process's env 0
  int local_envs = 0;  // this process's
  int block_envs = 1;  // envs per block

  // One process holding every env.
  static EnvBlocks whole(int envs, int block_envs) { return {envs, 0, envs, block_envs}; }
  int local_blocks() const { return (local_envs + block_envs - 1) / block_envs; }
  int block_begin(int b) const { return b * block_envs; }  // local env index of block b's first
  int block_size(int b) const { return std::min(block_envs, local_envs - b * block_envs); }
  int block_of(int local_env) const { return local_env / block_envs; }
  bool holds(int global_env) const {
    return global_env >= first_env && global_env < first_env + local_envs;
  }

  // Rank `rank`'s share of `total` envs over `ranks` ranks: whole blocks, as evenly as they
  // go, the last block (which may be short) with the last rank.
  static EnvBlocks rank_share(int total, int block_envs, int rank, int ranks) {
    const long long blocks = (total + block_envs - 1) / block_envs;
    const int first_block = static_cast<int>(blocks * rank / ranks);
    const int end_block = static_cast<int>(blocks * (rank + 1) / ranks);
    EnvBlocks b;
    b.total_envs = total;
    b.block_envs = block_envs;
    b.first_env = first_block * block_envs;
    b.local_envs = std::min(total, end_block * block_envs) - b.first_env;
    return b;
  }
};

}  // namespace ogmp::rl
