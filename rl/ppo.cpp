#include "rl/ppo.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "rl/gaussian.hpp"

namespace ogmp::rl {

Ppo::Ppo(ActorCritic& model, const PpoConfig& cfg, uint64_t seed)
    : model_(model), cfg_(cfg), seed_(seed), lr_(cfg.learning_rate), adam_(model.params().size()) {
  // PpoConfig carries no defaults: a config left unset is refused here, not trained on.
  if (!(cfg.learning_rate > 0.0f)) throw Error("ppo.learning_rate must be positive");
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

PpoLosses Ppo::reduce_chunks(Eigen::Index num_chunks, double inv_batch, Eigen::VectorXf& grad) {
  // Fixed-order reduction.
  grad.setZero(model_.params().size());
  PpoLosses sum;
  for (Eigen::Index k = 0; k < num_chunks; ++k) {
    const Chunk& c = chunks_[static_cast<size_t>(k)];
    grad += c.grad;
    sum.surrogate += c.partial.surrogate;
    sum.value += c.partial.value;
    sum.kl += c.partial.kl;
    sum.clip_fraction += c.partial.clip_fraction;
  }
  PpoLosses mean;
  mean.surrogate = sum.surrogate * inv_batch;
  mean.value = sum.value * inv_batch;
  mean.kl = sum.kl * inv_batch;
  mean.clip_fraction = sum.clip_fraction * inv_batch;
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
  const Eigen::Index cs = cfg_.chunk_size;
  const Eigen::Index num_chunks = (count + cs - 1) / cs;
  resize_chunks(num_chunks);
  const double inv_batch = 1.0 / static_cast<double>(count);
  tbb::parallel_for(
      tbb::blocked_range<Eigen::Index>(0, num_chunks, 1),
      [&](const tbb::blocked_range<Eigen::Index>& r) {
        for (Eigen::Index k = r.begin(); k < r.end(); ++k) {
          const Eigen::Index begin = k * cs;
          run_chunk(chunks_[static_cast<size_t>(k)], b, indices + begin,
                    std::min(cs, count - begin), inv_batch);
        }
      },
      tbb::simple_partitioner());
  return reduce_chunks(num_chunks, inv_batch, grad);
}

PpoLosses Ppo::recurrent_minibatch_gradient(const RolloutBuffer& b, int env_begin, int env_count,
                                            Eigen::VectorXf& grad) {
  // A chunk holds whole envs: chunk_size samples' worth, at least one env.
  const int ce = std::max(1, cfg_.chunk_size / b.steps);
  const Eigen::Index num_chunks = (env_count + ce - 1) / ce;
  resize_chunks(num_chunks);
  const double inv_batch = 1.0 / (static_cast<double>(env_count) * b.steps);
  tbb::parallel_for(
      tbb::blocked_range<Eigen::Index>(0, num_chunks, 1),
      [&](const tbb::blocked_range<Eigen::Index>& r) {
        for (Eigen::Index k = r.begin(); k < r.end(); ++k) {
          const int begin = static_cast<int>(k) * ce;
          run_recurrent_chunk(chunks_[static_cast<size_t>(k)], b, env_begin + begin,
                              std::min(ce, env_count - begin), inv_batch);
        }
      },
      tbb::simple_partitioner());
  return reduce_chunks(num_chunks, inv_batch, grad);
}

UpdateStats Ppo::update(const RolloutBuffer& b) {
  const bool recurrent = model_.recurrent();
  const Eigen::Index n = b.size();
  Eigen::Index mb = 0;
  int mb_envs = 0;
  if (recurrent) {
    // rsl_rl's recurrent generator: whole envs in env order, the remainder left out.
    mb_envs = b.envs / cfg_.num_mini_batches;
    if (mb_envs < 1) {
      throw Error("ppo.num_mini_batches (" + std::to_string(cfg_.num_mini_batches) +
                  ") exceeds the number of envs (" + std::to_string(b.envs) +
                  ") of a recurrent policy");
    }
  } else {
    // One permutation per update, shared by its epochs (as rsl_rl does).
    permutation_.resize(static_cast<size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) permutation_[static_cast<size_t>(i)] = i;
    Rng rng = Rng::stream(seed_, StreamFamily::kMinibatch, updates_);
    for (Eigen::Index i = n - 1; i > 0; --i) {
      const auto j = static_cast<Eigen::Index>(rng.below(static_cast<uint32_t>(i + 1)));
      std::swap(permutation_[static_cast<size_t>(i)], permutation_[static_cast<size_t>(j)]);
    }
    mb = n / cfg_.num_mini_batches;
  }

  UpdateStats stats;
  int steps = 0;
  for (int epoch = 0; epoch < cfg_.num_learning_epochs; ++epoch) {
    for (int k = 0; k < cfg_.num_mini_batches; ++k) {
      const PpoLosses l = recurrent
                              ? recurrent_minibatch_gradient(b, k * mb_envs, mb_envs, grad_)
                              : minibatch_gradient(b, permutation_.data() + k * mb, mb, grad_);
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
