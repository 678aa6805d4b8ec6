#include "rl/ppo.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "rl/gaussian.hpp"

namespace ogmp::rl {

Ppo::Ppo(ActorCritic& model, const PpoConfig& cfg, uint64_t seed, const EnvBlocks& blocks,
         Communicator* comm)
    : model_(model),
      cfg_(cfg),
      seed_(seed),
      lr_(cfg.learning_rate),
      adam_(model.params().size()),
      blocks_(blocks),
      comm_(comm) {
  // PpoConfig carries no defaults: a config left unset is refused here, not trained on.
  if (!(cfg.learning_rate > 0.0f)) throw Error("ppo.learning_rate must be positive");
  if (cfg.adaptive_lr && !(cfg.min_lr > 0.0f && cfg.max_lr >= cfg.min_lr))
    throw Error("ppo.min_learning_rate must be positive and at most ppo.max_learning_rate");
  if (cfg.num_learning_epochs < 1) throw Error("ppo.num_learning_epochs must be >= 1");
  if (cfg.num_mini_batches < 1) throw Error("ppo.num_mini_batches must be >= 1");
  if (cfg.chunk_size < 1) throw Error("ppo.chunk_size must be >= 1");
}

float Ppo::adapt_learning_rate(float lr, double kl, const PpoConfig& cfg) {
  if (kl > 2.0 * cfg.desired_kl) return std::max(cfg.min_lr, lr / 1.5f);
  if (kl > 0.0 && kl < 0.5 * cfg.desired_kl) return std::min(cfg.max_lr, lr * 1.5f);
  return lr;
}

void Ppo::gather_sample(Chunk& c, const RolloutBuffer& b, Eigen::Index i, Eigen::Index j) {
  c.obs.col(j) = b.obs.col(i);
  c.actions.col(j) = b.actions.col(i);
  c.mu_old.col(j) = b.mu.col(i);
  c.log_prob_old[j] = b.log_prob[i];
  c.value_old[j] = b.values[i];
  c.returns[j] = b.returns[i];
  c.advantages[j] = b.advantages[i];
}

void Ppo::chunk_losses(Chunk& c, const RolloutBuffer& b, Eigen::Index m, const Eigen::MatrixXf& mu,
                       const Eigen::MatrixXf& v, float scale) {
  const int a_dim = model_.spec().action_dim;
  const float clip = cfg_.clip_param;
  const Eigen::VectorXf log_std = model_.log_std(model_.params().data());
  const Eigen::ArrayXf inv_std = (-log_std.array()).exp();
  const float log_norm = -log_std.sum() - static_cast<float>(a_dim) * kHalfLog2Pi;

  c.dmu.resize(a_dim, m);
  c.dv.resize(1, m);
  c.log_std_grad = Eigen::VectorXf::Zero(a_dim);
  PpoLosses& l = c.partial;
  l = PpoLosses{};
  for (Eigen::Index j = 0; j < m; ++j) {
    // Clipped surrogate: max(-A r, -A clip(r, 1-eps, 1+eps)), r = exp(log p - log p_old).
    const Eigen::ArrayXf z = (c.actions.col(j) - mu.col(j)).array() * inv_std;
    const float log_prob = -0.5f * z.square().sum() + log_norm;
    const float ratio = std::exp(log_prob - c.log_prob_old[j]);
    const float adv = c.advantages[j];
    const float s1 = -adv * ratio;
    const float s2 = -adv * std::clamp(ratio, 1.0f - clip, 1.0f + clip);
    // d/d(log p) of the active branch; the clipped branch is flat in the parameters.
    const float g_log_prob = (s1 >= s2 ? -adv * ratio : 0.0f) * scale;
    l.surrogate += std::max(s1, s2);
    l.clip_fraction += std::abs(ratio - 1.0f) > clip ? 1.0 : 0.0;
    // d log p / d mu = z / sigma;  d log p / d log sigma = z^2 - 1.
    c.dmu.col(j) = (g_log_prob * z * inv_std).matrix();
    c.log_std_grad += (g_log_prob * (z.square() - 1.0f)).matrix();

    // Clipped value loss: max((V - R)^2, (V_old + clip(V - V_old) - R)^2).
    const float value = v(0, j);
    const float ret = c.returns[j];
    const float diff = value - c.value_old[j];
    const float clipped = c.value_old[j] + std::clamp(diff, -clip, clip);
    const float l1 = (value - ret) * (value - ret);
    const float l2 = (clipped - ret) * (clipped - ret);
    float g_value;
    if (!cfg_.use_clipped_value_loss || l1 >= l2) {
      l.value += l1;
      g_value = 2.0f * (value - ret);
    } else {
      l.value += l2;
      g_value = std::abs(diff) < clip ? 2.0f * (clipped - ret) : 0.0f;
    }
    c.dv(0, j) = cfg_.value_loss_coef * g_value * scale;

    l.kl += gaussian_kl(c.mu_old.col(j), b.log_std, mu.col(j), log_std);
  }
}

void Ppo::run_chunk(Chunk& c, const RolloutBuffer& b, const Eigen::Index* idx, Eigen::Index m,
                    double inv_batch) {
  const int a_dim = model_.spec().action_dim;
  const float* p = model_.params().data();

  // Gather this chunk's samples into contiguous columns.
  c.obs.resize(b.obs.rows(), m);
  c.actions.resize(a_dim, m);
  c.mu_old.resize(a_dim, m);
  c.log_prob_old.resize(m);
  c.value_old.resize(m);
  c.returns.resize(m);
  c.advantages.resize(m);
  for (Eigen::Index j = 0; j < m; ++j) gather_sample(c, b, idx[j], j);

  const Eigen::MatrixXf& mu = model_.actor_forward(p, c.obs, c.ws);
  const Eigen::MatrixXf& v = model_.critic_forward(p, c.obs, c.ws);
  chunk_losses(c, b, m, mu, v, static_cast<float>(inv_batch));

  c.grad.setZero(model_.params().size());
  model_.actor_backward(p, c.ws, c.dmu, c.grad.data());
  model_.critic_backward(p, c.ws, c.dv, c.grad.data());
  c.grad.segment(model_.log_std_offset(), a_dim) += c.log_std_grad;
}

void Ppo::run_recurrent_chunk(Chunk& c, const RolloutBuffer& b, int env_begin, int k,
                              double inv_batch) {
  const int a_dim = model_.spec().action_dim;
  const float* p = model_.params().data();
  const int steps = b.steps;
  const Eigen::Index m = static_cast<Eigen::Index>(steps) * k;

  // Gather the chunk's envs as sequences: step t of env env_begin + j into column t*k + j.
  c.obs.resize(b.obs.rows(), m);
  c.actions.resize(a_dim, m);
  c.mu_old.resize(a_dim, m);
  c.log_prob_old.resize(m);
  c.value_old.resize(m);
  c.returns.resize(m);
  c.advantages.resize(m);
  c.reset.assign(static_cast<size_t>(m), 0);
  for (int t = 0; t < steps; ++t) {
    for (int j = 0; j < k; ++j) {
      const Eigen::Index col = static_cast<Eigen::Index>(t) * k + j;
      gather_sample(c, b, b.index(t, env_begin + j), col);
      // The rollout zeroed the state after a done; the memory does the same here.
      if (t > 0 && b.dones[b.index(t - 1, env_begin + j)]) c.reset[static_cast<size_t>(col)] = 1;
    }
  }
  // The states stored before step 0 (carried over from the previous rollout), as data.
  c.actor_state = b.actor_state.middleCols(env_begin, k);
  c.critic_state = b.critic_state.middleCols(env_begin, k);

  const Eigen::MatrixXf& mu =
      model_.actor_forward(p, c.obs, c.ws, {k, c.actor_state.data(), c.reset.data()});
  const Eigen::MatrixXf& v =
      model_.critic_forward(p, c.obs, c.ws, {k, c.critic_state.data(), c.reset.data()});
  chunk_losses(c, b, m, mu, v, static_cast<float>(inv_batch));

  c.grad.setZero(model_.params().size());
  model_.actor_backward(p, c.ws, c.dmu, c.grad.data());
  model_.critic_backward(p, c.ws, c.dv, c.grad.data());
  c.grad.segment(model_.log_std_offset(), a_dim) += c.log_std_grad;
}

void Ppo::resize_chunks(Eigen::Index num_chunks) {
  if (static_cast<Eigen::Index>(chunks_.size()) < num_chunks)
    chunks_.resize(static_cast<size_t>(num_chunks));
}

Communicator& Ppo::comm() {
  return comm_ != nullptr ? *comm_ : single_;
}

PpoLosses Ppo::blocks_gradient(const RolloutBuffer& b, const std::vector<BlockShare>& shares,
                               bool recurrent, double inv_batch, Eigen::VectorXf& grad) {
  // Each block's share in chunks (a chunk never spans two blocks): chunk_size samples, or
  // chunk_size / T whole envs (at least one).
  struct Task {
    size_t block;
    Eigen::Index begin, count;
  };
  std::vector<Task> tasks;
  const Eigen::Index step = recurrent ? std::max(1, cfg_.chunk_size / b.steps) : cfg_.chunk_size;
  for (size_t j = 0; j < shares.size(); ++j) {
    const Eigen::Index n =
        recurrent ? shares[j].env_count : static_cast<Eigen::Index>(shares[j].indices.size());
    for (Eigen::Index begin = 0; begin < n; begin += step)
      tasks.push_back({j, begin, std::min(step, n - begin)});
  }
  resize_chunks(static_cast<Eigen::Index>(tasks.size()));
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, tasks.size(), 1),
      [&](const tbb::blocked_range<size_t>& r) {
        for (size_t k = r.begin(); k < r.end(); ++k) {
          const Task& task = tasks[k];
          const BlockShare& share = shares[task.block];
          if (recurrent) {
            run_recurrent_chunk(chunks_[k], b, share.env_begin + static_cast<int>(task.begin),
                                static_cast<int>(task.count), inv_batch);
          } else {
            run_chunk(chunks_[k], b, share.indices.data() + task.begin, task.count, inv_batch);
          }
        }
      },
      tbb::simple_partitioner());

  // Fixed-order reduction: chunks in order within each block, then the blocks in order (of
  // every rank, by the communicator).
  const auto blocks = static_cast<Eigen::Index>(shares.size());
  block_grads_.setZero(model_.params().size(), blocks);
  block_losses_.setZero(4, blocks);
  for (size_t k = 0; k < tasks.size(); ++k) {
    const Chunk& c = chunks_[k];
    const auto j = static_cast<Eigen::Index>(tasks[k].block);
    block_grads_.col(j) += c.grad;
    block_losses_(0, j) += c.partial.surrogate;
    block_losses_(1, j) += c.partial.value;
    block_losses_(2, j) += c.partial.kl;
    block_losses_(3, j) += c.partial.clip_fraction;
  }
  Eigen::VectorXd sum;
  comm().ordered_sum(block_grads_, grad);
  comm().ordered_sum(block_losses_, sum);

  PpoLosses mean;
  mean.surrogate = sum[0] * inv_batch;
  mean.value = sum[1] * inv_batch;
  mean.kl = sum[2] * inv_batch;
  mean.clip_fraction = sum[3] * inv_batch;
  const Eigen::VectorXf log_std = model_.log_std(model_.params().data());
  mean.entropy = gaussian_entropy(log_std);
  // The entropy bonus -c_e * H has gradient -c_e with respect to every log sigma.
  grad.segment(model_.log_std_offset(), log_std.size()).array() -= cfg_.entropy_coef;
  mean.total =
      mean.surrogate + cfg_.value_loss_coef * mean.value - cfg_.entropy_coef * mean.entropy;
  return mean;
}

PpoLosses Ppo::minibatch_gradient(const RolloutBuffer& b, const Eigen::Index* indices,
                                  Eigen::Index count, Eigen::VectorXf& grad) {
  std::vector<BlockShare> one(1);
  one[0].indices.assign(indices, indices + count);
  return blocks_gradient(b, one, false, 1.0 / static_cast<double>(count), grad);
}

PpoLosses Ppo::recurrent_minibatch_gradient(const RolloutBuffer& b, int env_begin, int env_count,
                                            Eigen::VectorXf& grad) {
  std::vector<BlockShare> one(1);
  one[0].env_begin = env_begin;
  one[0].env_count = env_count;
  return blocks_gradient(b, one, true, 1.0 / (static_cast<double>(env_count) * b.steps), grad);
}

UpdateStats Ppo::update(const RolloutBuffer& b) {
  const bool recurrent = model_.recurrent();
  const EnvBlocks blocks = blocks_.total_envs > 0 ? blocks_ : EnvBlocks::whole(b.envs, b.envs);
  const long long total = blocks.total_envs;
  Eigen::Index mb = 0;
  int mb_envs = 0;  // recurrent: envs per minibatch over all blocks of all ranks
  if (recurrent) {
    // rsl_rl's recurrent generator (whole envs in env order, the remainder left out), on each
    // block: minibatch k takes the k-th slice of every block.
    const int full = blocks.total_envs / blocks.block_envs;
    mb_envs = full * (blocks.block_envs / cfg_.num_mini_batches) +
              (blocks.total_envs % blocks.block_envs) / cfg_.num_mini_batches;
    if (mb_envs < 1) {
      throw Error("ppo.num_mini_batches (" + std::to_string(cfg_.num_mini_batches) +
                  ") exceeds the number of envs (" + std::to_string(blocks.total_envs) +
                  ") of a recurrent policy");
    }
  } else {
    // One permutation of the whole run's samples per update, shared by its epochs (as rsl_rl
    // does); sample (t, e) of the whole run is t * total + e.
    const Eigen::Index n = static_cast<Eigen::Index>(total) * b.steps;
    permutation_.resize(static_cast<size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) permutation_[static_cast<size_t>(i)] = i;
    Rng rng = Rng::stream(seed_, StreamFamily::kMinibatch, updates_);
    for (Eigen::Index i = n - 1; i > 0; --i) {
      const auto j = static_cast<Eigen::Index>(rng.below(static_cast<uint32_t>(i + 1)));
      std::swap(permutation_[static_cast<size_t>(i)], permutation_[static_cast<size_t>(j)]);
    }
    mb = n / cfg_.num_mini_batches;
  }
  // This rank's blocks' shares of minibatch k.
  const auto share_minibatch = [&](int k) {
    shares_.resize(static_cast<size_t>(blocks.local_blocks()));
    for (int blk = 0; blk < blocks.local_blocks(); ++blk) {
      BlockShare& s = shares_[static_cast<size_t>(blk)];
      s.indices.clear();
      if (recurrent) {
        const int per = blocks.block_size(blk) / cfg_.num_mini_batches;
        s.env_begin = blocks.block_begin(blk) + k * per;
        s.env_count = per;
      }
    }
    if (recurrent) return;
    for (Eigen::Index i = k * mb; i < (k + 1) * mb; ++i) {
      const Eigen::Index g = permutation_[static_cast<size_t>(i)];
      const auto e = static_cast<int>(g % total);
      if (!blocks.holds(e)) continue;
      const int local = e - blocks.first_env;
      shares_[static_cast<size_t>(blocks.block_of(local))].indices.push_back(
          b.index(static_cast<int>(g / total), local));
    }
  };
  const double inv_batch =
      recurrent ? 1.0 / (static_cast<double>(mb_envs) * b.steps) : 1.0 / static_cast<double>(mb);

  UpdateStats stats;
  int steps = 0;
  for (int epoch = 0; epoch < cfg_.num_learning_epochs; ++epoch) {
    for (int k = 0; k < cfg_.num_mini_batches; ++k) {
      share_minibatch(k);
      const PpoLosses l = blocks_gradient(b, shares_, recurrent, inv_batch, grad_);
      if (cfg_.adaptive_lr) lr_ = adapt_learning_rate(lr_, l.kl, cfg_);
      // As rsl_rl: the actor's and the critic's gradients are clipped separately, so a large
      // value gradient does not shrink the policy step.
      const Eigen::Index split = model_.critic_offset();
      auto actor_grad = grad_.head(split);
      auto critic_grad = grad_.tail(grad_.size() - split);
      stats.grad_norm += clip_grad_norm(actor_grad, cfg_.max_grad_norm);
      clip_grad_norm(critic_grad, cfg_.max_grad_norm);
      adam_.step(model_.params().values(), grad_, lr_);
      stats.mean.surrogate += l.surrogate;
      stats.mean.value += l.value;
      stats.mean.entropy += l.entropy;
      stats.mean.kl += l.kl;
      stats.mean.clip_fraction += l.clip_fraction;
      stats.mean.total += l.total;
      ++steps;
    }
  }
  const double inv = 1.0 / std::max(1, steps);
  stats.mean.surrogate *= inv;
  stats.mean.value *= inv;
  stats.mean.entropy *= inv;
  stats.mean.kl *= inv;
  stats.mean.clip_fraction *= inv;
  stats.mean.total *= inv;
  stats.grad_norm *= inv;
  stats.learning_rate = lr_;
  ++updates_;
  return stats;
}

}  // namespace ogmp::rl
