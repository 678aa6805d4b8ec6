#pragma once
// Proximal Policy Optimisation (Schulman et al. 2017) as rsl_rl's PPO computes it:
// clipped surrogate, clipped value loss, entropy bonus, gradient-norm clip (by the global norm
// of the actor's and of the critic's gradients, separately, as rsl_rl does), Adam, and
// the adaptive-KL learning rate applied per minibatch.
//
// Threads: a minibatch is cut into fixed-size chunks (cfg.chunk_size samples); oneTBB runs
// the chunks' forward/backward in parallel, each into its own gradient buffer, and the
// buffers are summed in chunk order. The chunking depends only on the batch, never on the
// thread count, so results are bitwise identical on 1 or K threads.
//
// Recurrent policies (rsl_rl's recurrent generator): a minibatch is num_envs / num_mini_batches
// whole envs, in env order, with all T steps each; a chunk is chunk_size / T whole envs. The
// memory runs over each env's column from the state stored at step 0, reset after every done,
// which is rsl_rl's split-pad-unpad computation without the padding (rl/trajectories.hpp; the
// equivalence is tested). BPTT is truncated at the rollout length and no gradient reaches the
// stored states.
//
// Blocks and ranks (rl/env_blocks.hpp): a minibatch's samples are grouped by the block of envs
// they came from (in minibatch order within a block), chunked within their block, summed chunk
// by chunk within the block, and the blocks' sums are summed in block order. The gradient is
// therefore the same whether one process holds every block or R ranks hold R shares of them
// (data parallelism, common/communicator.hpp): each rank computes its blocks' sums and the
// communicator adds them up in order. The minibatches are those of the whole run: one
// permutation of all ranks' samples (feedforward), or the same share of every block's envs
// (recurrent: minibatch k is the k-th of num_mini_batches slices of each block).
#include <vector>

#include "common/communicator.hpp"
#include "rl/actor_critic.hpp"
#include "rl/adam.hpp"
#include "rl/env_blocks.hpp"
#include "rl/rollout_buffer.hpp"

namespace ogmp::rl {

// The PPO settings, rsl_rl's names. Value-initialised on purpose: the defaults live in the task
// TOML's [ppo] section (app::ppo_config_from), and a test or benchmark sets what it uses. Only
// the adaptive schedule's bounds, which no config names, keep rsl_rl's values.
struct PpoConfig {
  float clip_param = 0.0f;
  float gamma = 0.0f;
  float lam = 0.0f;
  float value_loss_coef = 0.0f;
  float entropy_coef = 0.0f;
  float learning_rate = 0.0f;
  bool adaptive_lr = false;  // rsl_rl schedule "adaptive"
  float desired_kl = 0.0f;
  float min_lr = 0.0f;  // the adaptive schedule's floor and cap
  float max_lr = 0.0f;
  float max_grad_norm = 0.0f;
  bool use_clipped_value_loss = false;
  int num_learning_epochs = 0;
  int num_mini_batches = 0;
  int chunk_size = 0;  // samples per thread task; recurrent: chunk_size / T whole envs
};

struct PpoLosses {
  double surrogate = 0, value = 0, entropy = 0, kl = 0, clip_fraction = 0;
  double total = 0;  // surrogate + c_v value - c_e entropy
};

struct UpdateStats {
  PpoLosses mean;        // averaged over all minibatch steps of the update
  double grad_norm = 0;  // actor gradient norm before clipping, averaged
  float learning_rate = 0;
};

class Ppo {
 public:
  // `blocks` and `comm` default to one process holding the buffer's envs in one block.
  Ppo(ActorCritic& model, const PpoConfig& cfg, uint64_t seed, const EnvBlocks& blocks = {},
      Communicator* comm = nullptr);

  // Runs the epochs x minibatches update on a collected rollout (advantages computed).
  UpdateStats update(const RolloutBuffer& buffer);

  // Loss and its gradient (into grad, size P) on the samples `indices[0..count)`.
  PpoLosses minibatch_gradient(const RolloutBuffer& buffer, const Eigen::Index* indices,
                               Eigen::Index count, Eigen::VectorXf& grad);
  // Recurrent policies: the same on the whole envs [env_begin, env_begin + env_count).
  PpoLosses recurrent_minibatch_gradient(const RolloutBuffer& buffer, int env_begin, int env_count,
                                         Eigen::VectorXf& grad);

  // rsl_rl's rule: KL > 2 target -> lr / 1.5 (floor min_lr); 0 < KL < target / 2 -> lr * 1.5 (cap
  // max_lr).
  static float adapt_learning_rate(float lr, double kl, const PpoConfig& cfg);

  float learning_rate() const { return lr_; }
  void set_learning_rate(float lr) { lr_ = lr; }
  Adam& optimizer() { return adam_; }
  uint64_t& updates_done() { return updates_; }
  const PpoConfig& config() const { return cfg_; }

 private:
  struct Chunk {
    ActorCritic::Workspace ws;
    Eigen::VectorXf grad, log_std_grad;
    Eigen::MatrixXf obs, actions, mu_old, dmu, dv;
    Eigen::VectorXf log_prob_old, value_old, returns, advantages;
    Eigen::MatrixXf actor_state, critic_state;  // recurrent: states entering step 0 (S x envs)
    std::vector<uint8_t> reset;                 // recurrent: state zeroed before (t, env)
    PpoLosses partial;
  };
  void run_chunk(Chunk& c, const RolloutBuffer& b, const Eigen::Index* indices, Eigen::Index count,
                 double inv_batch);
  void run_recurrent_chunk(Chunk& c, const RolloutBuffer& b, int env_begin, int env_count,
                           double inv_batch);
  // Gathers sample i of the buffer into column j of the chunk.
  static void gather_sample(Chunk& c, const RolloutBuffer& b, Eigen::Index i, Eigen::Index j);
  // Surrogate, value loss and KL of the chunk's m samples; d loss / d (mu, V) into c.dmu, c.dv.
  void chunk_losses(Chunk& c, const RolloutBuffer& b, Eigen::Index m, const Eigen::MatrixXf& mu,
                    const Eigen::MatrixXf& v, float scale);
  // One block's share of a minibatch: sample indices (feedforward) or whole envs (recurrent).
  struct BlockShare {
    std::vector<Eigen::Index> indices;
    int env_begin = 0, env_count = 0;
  };
  // The minibatch's gradient (into grad) and mean losses from this rank's block shares and the
  // other ranks': within a block chunk by chunk, then block by block in order.
  PpoLosses blocks_gradient(const RolloutBuffer& b, const std::vector<BlockShare>& shares,
                            bool recurrent, double inv_batch, Eigen::VectorXf& grad);
  void resize_chunks(Eigen::Index num_chunks);
  Communicator& comm();

  ActorCritic& model_;
  PpoConfig cfg_;
  uint64_t seed_;
  float lr_;
  Adam adam_;
  uint64_t updates_ = 0;
  EnvBlocks blocks_;  // total_envs == 0: the buffer's envs, one block
  Communicator* comm_;
  SingleProcess single_;
  std::vector<Chunk> chunks_;
  std::vector<BlockShare> shares_;
  Eigen::MatrixXf block_grads_;   // P x local blocks
  Eigen::MatrixXd block_losses_;  // (surrogate, value, kl, clip fraction) x local blocks
  std::vector<Eigen::Index> permutation_;
  Eigen::VectorXf grad_;
};

}  // namespace ogmp::rl
